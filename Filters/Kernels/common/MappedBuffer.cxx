#include "common/MappedBuffer.h"

#include "common/Errors.h"
#include "common/Memory.h"

#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/statvfs.h>
#include <unistd.h>

namespace sparsevr
{
namespace
{
std::mutex registryMutex;
std::map<void*, std::size_t>& registry()
{
  static std::map<void*, std::size_t> detached;
  return detached;
}
} // namespace

MappedBuffer::MappedBuffer(const std::string& folder, std::size_t bytes)
  : Bytes(bytes)
{
  if (bytes == 0)
  {
    return;
  }
  std::string pattern = (folder.empty() ? std::string(".") : folder) + "/sparsevr-features-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0)
  {
    throw InputError("Cannot create a feature file in the folder '" + folder + "' (" + std::strerror(errno) +
      "): give a folder that exists and is writable.");
  }
  unlink(name.data()); // the space returns when the mapping goes
  if (posix_fallocate(fd, 0, static_cast<off_t>(bytes)) != 0)
  {
    close(fd);
    throw InputError("The folder '" + folder + "' has no room for " + formatBytes(static_cast<double>(bytes)) +
      " of feature arrays (" + formatBytes(static_cast<double>(freeBytes(folder))) + " free): give a folder on a larger disk.");
  }
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  close(fd);
  if (p == MAP_FAILED)
  {
    throw InputError(std::string("Cannot map the feature file in '") + folder + "' (" + std::strerror(errno) + ").");
  }
  this->Data = p;
}

MappedBuffer::~MappedBuffer()
{
  if (this->Data)
  {
    munmap(this->Data, this->Bytes);
  }
}

void MappedBuffer::release() const
{
  if (this->Data)
  {
    madvise(this->Data, this->Bytes, MADV_DONTNEED);
  }
}

void* MappedBuffer::detach()
{
  void* p = this->Data;
  if (p)
  {
    std::lock_guard<std::mutex> lock(registryMutex);
    registry()[p] = this->Bytes;
  }
  this->Data = nullptr;
  this->Bytes = 0;
  return p;
}

bool MappedBuffer::free(void* pointer)
{
  std::size_t bytes = 0;
  {
    std::lock_guard<std::mutex> lock(registryMutex);
    auto it = registry().find(pointer);
    if (it == registry().end())
    {
      return false;
    }
    bytes = it->second;
    registry().erase(it);
  }
  munmap(pointer, bytes);
  return true;
}

void MappedBuffer::release(void* pointer)
{
  std::size_t bytes = 0;
  {
    std::lock_guard<std::mutex> lock(registryMutex);
    auto it = registry().find(pointer);
    if (it == registry().end())
    {
      return;
    }
    bytes = it->second;
  }
  madvise(pointer, bytes, MADV_DONTNEED);
}

std::size_t MappedBuffer::freeBytes(const std::string& folder)
{
  struct statvfs s;
  if (statvfs(folder.empty() ? "." : folder.c_str(), &s) != 0)
  {
    return 0;
  }
  return static_cast<std::size_t>(s.f_bavail) * static_cast<std::size_t>(s.f_frsize);
}

} // namespace sparsevr
