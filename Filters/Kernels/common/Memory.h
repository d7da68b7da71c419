#pragma once
// Memory figures for the memory guards (refuse before allocating what the machine does not have)
// and for benchmarks (peak resident set size).

#include <cstddef>
#include <string>

namespace sparsevr
{

// Bytes the kernel may still allocate: MemAvailable from /proc/meminfo, bounded by a cgroup
// limit if one applies and by the environment variable SPARSEVR_MEMORY_LIMIT (see
// parseMemoryLimit: what one filter may allocate on a shared machine, and how tests exercise the
// guards). A value that is not a size is ignored with a warning on the standard error, once per
// value. Returns 0 when unknown. `reclaimable`: bytes this process holds that the caller is
// about to free (they count as available for MemAvailable and a cgroup limit, not beyond the
// environment's limit, which bounds what a filter allocates whatever is in use).
std::size_t availableMemoryBytes(std::size_t reclaimable = 0);

// A memory size as SPARSEVR_MEMORY_LIMIT gives it: a number of bytes, optionally followed (spaces
// allowed) by a unit K, M, G or T, powers of 1024 (KB, KiB, ... and a lone B are accepted too):
// "2000000", "512M", "1.5G", "2 T". Returns 0 and says why in `problem` when the text is not a
// size of at least one byte.
std::size_t parseMemoryLimit(const std::string& text, std::string& problem);

// count * bytesEach, saturating at SIZE_MAX instead of wrapping around (estimates of absurd
// requests must stay absurd, not become small).
std::size_t bytesFor(std::size_t count, std::size_t bytesEach);
std::size_t addBytes(std::size_t a, std::size_t b);

// Voxels of an nx x ny x nz grid. Throws InputError naming `what` when an axis is below 1 or
// the count exceeds what voxel indices hold (2^62: vtkIdType and the kernels' 64-bit indices).
std::size_t checkedVoxelCount(long long nx, long long ny, long long nz, const std::string& what);

// The memory guard of every filter that allocates per voxel, called before allocating: throws
// InputError "<what> needs about <bytes> (<detail>) but only <available> of memory is
// available. <advice>" when `bytes` does not fit. Does nothing when the available memory is
// unknown.
void requireMemory(std::size_t bytes, const std::string& what, const std::string& detail,
  const std::string& advice);

// Peak resident set size of this process so far (VmHWM), 0 when unknown.
std::size_t peakResidentBytes();

// Current resident set size (VmRSS), 0 when unknown.
std::size_t currentResidentBytes();

// "1.50 GiB", "312.0 MiB": for messages a user reads.
std::string formatBytes(double bytes);

} // namespace sparsevr
