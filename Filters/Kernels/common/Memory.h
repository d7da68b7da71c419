#pragma once
// Memory figures for the memory guards (refuse before allocating what the machine does not have)
// and for benchmarks (peak resident set size).

#include <cstddef>
#include <string>

namespace sparsevr
{

// Bytes the kernel may still allocate: MemAvailable from /proc/meminfo, bounded by a cgroup
// limit if one applies. Returns 0 when unknown.
std::size_t availableMemoryBytes();

// Peak resident set size of this process so far (VmHWM), 0 when unknown.
std::size_t peakResidentBytes();

// Current resident set size (VmRSS), 0 when unknown.
std::size_t currentResidentBytes();

// "1.50 GiB", "312.0 MiB": for messages a user reads.
std::string formatBytes(double bytes);

} // namespace sparsevr
