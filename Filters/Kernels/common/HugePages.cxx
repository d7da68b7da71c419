#include "common/HugePages.h"

#include <cstdlib>
#include <new>

#include <sys/mman.h>

namespace sparsevr
{
namespace
{
constexpr std::size_t HugePage = std::size_t(2) << 20;
// what releaseHugePages needs, kept just before the buffer (64 bytes keep it cache-line aligned)
struct Header
{
  std::size_t bytes;
  bool mapped;
};
constexpr std::size_t HeaderBytes = 64;
static_assert(sizeof(Header) <= HeaderBytes, "the header fits its room");
}

void* allocateOnHugePages(std::size_t bytes)
{
  if (bytes == 0)
  {
    return nullptr;
  }
  const std::size_t total = bytes + HeaderBytes;
  const bool mapped = total >= HugePage;
  void* base = nullptr;
  if (mapped)
  {
    base = mmap(nullptr, total, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (base == MAP_FAILED)
    {
      throw std::bad_alloc();
    }
    madvise(base, total, MADV_HUGEPAGE); // advice only: without it, 4 KiB pages
  }
  else if (!(base = std::malloc(total)))
  {
    throw std::bad_alloc();
  }
  *static_cast<Header*>(base) = Header{ total, mapped };
  return static_cast<char*>(base) + HeaderBytes;
}

void releaseHugePages(void* buffer)
{
  if (!buffer)
  {
    return;
  }
  void* base = static_cast<char*>(buffer) - HeaderBytes;
  const Header header = *static_cast<const Header*>(base);
  if (header.mapped)
  {
    munmap(base, header.bytes);
  }
  else
  {
    std::free(base);
  }
}

} // namespace sparsevr
