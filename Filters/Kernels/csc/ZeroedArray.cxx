#include "csc/ZeroedArray.h"

#include <cstring>
#include <new>

#include <fftw3.h>
#include <sys/mman.h>

namespace sparsevr
{
namespace csc
{
namespace
{
constexpr std::size_t HugePage = std::size_t(1) << 21;

std::size_t roundUp(std::size_t v, std::size_t to)
{
  return (v + to - 1) / to * to;
}
} // namespace

void* allocateZeroed(std::size_t bytes, std::size_t* mappedBytes)
{
  *mappedBytes = 0;
  if (bytes < HugePage)
  {
    void* p = fftwf_malloc(bytes);
    if (!p)
    {
      throw std::bad_alloc();
    }
    std::memset(p, 0, bytes);
    return p;
  }
  // one page more than needed, then the unaligned head and the tail unmapped
  const std::size_t length = roundUp(bytes, HugePage);
  void* raw = ::mmap(nullptr, length + HugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED)
  {
    throw std::bad_alloc();
  }
  char* first = static_cast<char*>(raw);
  char* start = reinterpret_cast<char*>(roundUp(reinterpret_cast<std::uintptr_t>(first), HugePage));
  if (start > first)
  {
    ::munmap(first, static_cast<std::size_t>(start - first));
  }
  char* end = first + length + HugePage;
  if (end > start + length)
  {
    ::munmap(start + length, static_cast<std::size_t>(end - (start + length)));
  }
  ::madvise(start, length, MADV_HUGEPAGE); // advice only: without THP the pages are 4 KiB
  *mappedBytes = length;
  return start;
}

void releaseZeroed(void* data, std::size_t mappedBytes)
{
  if (mappedBytes > 0)
  {
    ::munmap(data, mappedBytes);
  }
  else
  {
    fftwf_free(data);
  }
}

} // namespace csc
} // namespace sparsevr
