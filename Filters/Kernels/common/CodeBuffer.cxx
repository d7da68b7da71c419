#include "common/CodeBuffer.h"

#include <cstdlib>
#include <new>
#include <utility>

#include <sys/mman.h>

namespace sparsevr
{
namespace
{
constexpr std::size_t HugePage = std::size_t(2) << 20;
}

CodeBuffer::~CodeBuffer()
{
  this->release();
}

CodeBuffer::CodeBuffer(CodeBuffer&& other) noexcept
  : Bytes(std::exchange(other.Bytes, nullptr))
  , Size(std::exchange(other.Size, 0))
{
}

CodeBuffer& CodeBuffer::operator=(CodeBuffer&& other) noexcept
{
  if (this != &other)
  {
    this->release();
    this->Bytes = std::exchange(other.Bytes, nullptr);
    this->Size = std::exchange(other.Size, 0);
  }
  return *this;
}

void CodeBuffer::release()
{
  std::free(this->Bytes);
  this->Bytes = nullptr;
  this->Size = 0;
}

void CodeBuffer::resize(std::size_t bytes)
{
  this->release();
  if (bytes == 0)
  {
    return;
  }
  // huge-page alignment for large buffers, so that the kernel can back them with huge pages
  const bool large = bytes >= HugePage;
  const std::size_t rounded = large ? (bytes + HugePage - 1) / HugePage * HugePage : bytes;
  void* p = large ? std::aligned_alloc(HugePage, rounded) : std::malloc(bytes);
  if (!p)
  {
    throw std::bad_alloc();
  }
  if (large)
  {
    madvise(p, rounded, MADV_HUGEPAGE); // advice only: without it, 4 KiB pages
  }
  this->Bytes = static_cast<std::uint8_t*>(p);
  this->Size = bytes;
}

} // namespace sparsevr
