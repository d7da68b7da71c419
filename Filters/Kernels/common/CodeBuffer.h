#pragma once
// An uninitialised byte buffer on transparent huge pages (common/HugePages.h), for the 8-bit
// feature codes of a whole volume: encode() writes every byte, so zero-filling first is wasted,
// and through 4 KiB pages the first touch of 839 MB (256^3 voxels, 50 features) took longer
// than coding them (1.8 s).

#include <cstddef>
#include <cstdint>

namespace sparsevr
{

class CodeBuffer
{
public:
  CodeBuffer() = default;
  ~CodeBuffer();
  CodeBuffer(const CodeBuffer&) = delete;
  CodeBuffer& operator=(const CodeBuffer&) = delete;
  CodeBuffer(CodeBuffer&& other) noexcept;
  CodeBuffer& operator=(CodeBuffer&& other) noexcept;

  /// `bytes` bytes, their values undefined (the old contents are not kept); throws
  /// std::bad_alloc when they cannot be had.
  void resize(std::size_t bytes);
  std::uint8_t* data() const { return this->Bytes; }
  std::size_t size() const { return this->Size; }
  bool empty() const { return this->Size == 0; }

private:
  std::uint8_t* Bytes = nullptr;
  std::size_t Size = 0;
  void release();
};

} // namespace sparsevr
