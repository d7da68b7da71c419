#pragma once
// Memory backed by a file instead of RAM, for outputs larger than the machine's memory (the
// feature arrays of a volume coded block by block): a temporary file in a folder, mapped shared
// and unlinked at once, so the disk space returns when the mapping goes. Pages written are
// released from this process after each block (release()): the kernel writes them back and
// reads them again on access, so the resident memory stays that of one block.

#include <cstddef>
#include <string>

namespace sparsevr
{

class MappedBuffer
{
public:
  /// Maps `bytes` of a new temporary file in `folder`; throws InputError naming the folder when
  /// it cannot (missing, not writable, not enough space).
  MappedBuffer(const std::string& folder, std::size_t bytes);
  ~MappedBuffer();
  MappedBuffer(const MappedBuffer&) = delete;
  MappedBuffer& operator=(const MappedBuffer&) = delete;

  void* data() const { return this->Data; }
  std::size_t size() const { return this->Bytes; }

  /// Drops the mapped pages from this process's memory (their contents stay in the file).
  void release() const;

  /// Takes the mapping out of this object: free(pointer) unmaps it later (for arrays that own
  /// their memory, e.g. VTK's with a user-defined free function).
  void* detach();
  /// Unmaps a detached mapping; false when `pointer` is none.
  static bool free(void* pointer);
  /// release() of a detached mapping.
  static void release(void* pointer);

  /// Free bytes in `folder`'s file system (0 when unknown).
  static std::size_t freeBytes(const std::string& folder);

private:
  void* Data = nullptr;
  std::size_t Bytes = 0;
};

} // namespace sparsevr
