#include "common/Memory.h"

#include "common/Errors.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <locale>
#include <mutex>
#include <set>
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

// SPARSEVR_MEMORY_LIMIT in bytes, 0 when unset or unreadable (then warned about, once per value:
// the guards run several times per update, and a test may set several values in turn)
std::size_t environmentLimitBytes()
{
  const char* text = std::getenv("SPARSEVR_MEMORY_LIMIT");
  if (!text || !*text)
  {
    return 0;
  }
  std::string problem;
  const std::size_t bytes = parseMemoryLimit(text, problem);
  if (!problem.empty())
  {
    static std::mutex guard;
    static std::set<std::string> warned;
    const std::lock_guard<std::mutex> lock(guard);
    if (warned.insert(text).second)
    {
      std::cerr << "SparseVR warning: SPARSEVR_MEMORY_LIMIT=\"" << text << "\" is ignored: " << problem
                << ". Give bytes, or a number with K, M, G or T (powers of 1024), e.g. 512M, 1.5G or \"2 T\"."
                << std::endl;
    }
  }
  return bytes;
}
} // namespace

std::size_t parseMemoryLimit(const std::string& text, std::string& problem)
{
  // the classic locale: "1.5G" must not depend on the user's decimal separator
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  double value = 0.0;
  if (!(in >> value) || !std::isfinite(value))
  {
    problem = "it is not a number";
    return 0;
  }
  std::string unit;
  in >> unit;
  std::string rest;
  if (in >> rest)
  {
    problem = "'" + rest + "' follows the size";
    return 0;
  }
  std::string upper = unit;
  for (char& ch : upper)
  {
    ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  }
  static const char* const prefixes = "KMGT";
  double scale = 1.0;
  if (!upper.empty() && upper != "B")
  {
    const char* at = std::strchr(prefixes, upper[0]);
    const std::string suffix = upper.substr(1);
    if (!at || !(suffix.empty() || suffix == "B" || suffix == "IB"))
    {
      problem = "'" + unit + "' is not a unit (K, M, G or T)";
      return 0;
    }
    scale = std::ldexp(1.0, 10 * static_cast<int>(at - prefixes + 1));
  }
  value *= scale;
  if (!(value >= 1.0))
  {
    problem = "a limit must be at least 1 byte";
    return 0;
  }
  problem.clear();
  return value >= 1.8e19 ? std::numeric_limits<std::size_t>::max() : static_cast<std::size_t>(value);
}

std::size_t availableMemoryBytes(std::size_t reclaimable)
{
  std::size_t available = readKiBField("/proc/meminfo", "MemAvailable:");
  available = available == 0 ? 0 : addBytes(available, reclaimable);
  const std::size_t budget = environmentLimitBytes();
  if (budget > 0 && (available == 0 || budget < available))
  {
    available = budget;
  }
  const std::size_t limit = cgroupLimitBytes();
  if (limit > 0)
  {
    const std::size_t resident = currentResidentBytes();
    const std::size_t used = resident > reclaimable ? resident - reclaimable : 0;
    const std::size_t left = limit > used ? limit - used : 0;
    if (available == 0 || left < available)
    {
      available = left;
    }
  }
  return available;
}

std::size_t bytesFor(std::size_t count, std::size_t bytesEach)
{
  if (bytesEach != 0 && count > std::numeric_limits<std::size_t>::max() / bytesEach)
  {
    return std::numeric_limits<std::size_t>::max();
  }
  return count * bytesEach;
}

std::size_t addBytes(std::size_t a, std::size_t b)
{
  return a > std::numeric_limits<std::size_t>::max() - b ? std::numeric_limits<std::size_t>::max() : a + b;
}

std::size_t checkedVoxelCount(long long nx, long long ny, long long nz, const std::string& what)
{
  constexpr unsigned long long limit = 1ull << 62;
  if (nx < 1 || ny < 1 || nz < 1)
  {
    throw InputError(what + " has " + std::to_string(nx) + " x " + std::to_string(ny) + " x " +
      std::to_string(nz) + " voxels: every axis needs at least one voxel.");
  }
  const unsigned long long x = static_cast<unsigned long long>(nx), y = static_cast<unsigned long long>(ny),
                           z = static_cast<unsigned long long>(nz);
  if (x > limit / y || x * y > limit / z || x * y * z > static_cast<unsigned long long>(std::numeric_limits<std::size_t>::max()))
  {
    throw InputError(what + " has " + std::to_string(nx) + " x " + std::to_string(ny) + " x " +
      std::to_string(nz) + " voxels, more than a voxel index can count (2^62).");
  }
  return static_cast<std::size_t>(x * y * z);
}

void requireMemory(std::size_t bytes, const std::string& what, const std::string& detail, const std::string& advice)
{
  const std::size_t available = availableMemoryBytes();
  if (available == 0 || bytes <= available)
  {
    return;
  }
  const std::string need = bytes == std::numeric_limits<std::size_t>::max()
    ? std::string("more than 16 EiB")
    : "about " + formatBytes(static_cast<double>(bytes));
  throw InputError(what + " needs " + need + (detail.empty() ? std::string() : " (" + detail + ")") +
    " but only " + formatBytes(static_cast<double>(available)) + " of memory is available." +
    (advice.empty() ? std::string() : " " + advice));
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
