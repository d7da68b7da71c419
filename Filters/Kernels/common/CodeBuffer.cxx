#include "common/CodeBuffer.h"
#include "common/HugePages.h"

#include <utility>

namespace sparsevr
{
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
  releaseHugePages(this->Bytes);
  this->Bytes = nullptr;
  this->Size = 0;
}

void CodeBuffer::resize(std::size_t bytes)
{
  this->release();
  this->Bytes = static_cast<std::uint8_t*>(allocateOnHugePages(bytes));
  this->Size = bytes;
}

} // namespace sparsevr
