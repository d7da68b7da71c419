#include "common/Memory.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace sparsevr
{
namespace
{
std::size_t readKiBField(const char* path, const std::string& key)
{
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.compare(0, key.size(), key) == 0)
    {
      std::istringstream fields(line.substr(key.size()));
      std::size_t kib = 0;
      fields >> kib;
      return kib * 1024;
    }
  }
  return 0;
}

std::size_t cgroupLimitBytes()
{
  for (const char* path : { "/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes" })
  {
    std::ifstream in(path);
    std::string value;
    if (in >> value && value != "max")
    {
      try
      {
        const unsigned long long limit = std::stoull(value);
        // cgroup v1 reports "unlimited" as a huge number
        if (limit > 0 && limit < (1ull << 50))
        {
          return static_cast<std::size_t>(limit);
        }
      }
      catch (...)
      {
      }
    }
  }
  return 0;
}
} // namespace

std::size_t availableMemoryBytes()
{
  std::size_t available = readKiBField("/proc/meminfo", "MemAvailable:");
  const std::size_t limit = cgroupLimitBytes();
  if (limit > 0)
  {
    const std::size_t used = currentResidentBytes();
    const std::size_t left = limit > used ? limit - used : 0;
    if (available == 0 || left < available)
    {
      available = left;
    }
  }
  return available;
}

std::size_t peakResidentBytes()
{
  return readKiBField("/proc/self/status", "VmHWM:");
}

std::size_t currentResidentBytes()
{
  return readKiBField("/proc/self/status", "VmRSS:");
}

std::string formatBytes(double bytes)
{
  const char* units[] = { "B", "KiB", "MiB", "GiB", "TiB" };
  int u = 0;
  while (bytes >= 1024.0 && u < 4)
  {
    bytes /= 1024.0;
    ++u;
  }
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), u == 0 ? "%.0f %s" : "%.2f %s", bytes, units[u]);
  return buffer;
}

} // namespace sparsevr
