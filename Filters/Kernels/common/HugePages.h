#pragma once
// Large buffers on transparent huge pages. A freshly allocated buffer is faulted in page by page
// at its first touch; through 4 KiB pages that cost more than the work that fills it: the first
// touch of 839 MB took 2.9-3.1 s on this project's machine against 0.4-1.4 s on huge pages
// (QuantiserBenchmark prints both), and in a streamed classification page faults were 17% of
// the time (perf, 256^3 in slabs) because every slab's feature arrays are new. The kernel's
// policy here (and Debian's default) is "madvise": huge pages only where asked for. Buffers of
// 2 MiB or more are mapped on their own and unmapped when released, so their memory goes back to
// the system at once (from the heap, freed slabs stayed resident: peak RSS +40% at 256^3).

#include <cstddef>

namespace sparsevr
{

/// `bytes` uninitialised bytes (64-byte aligned) for releaseHugePages to free; buffers of at
/// least 2 MiB are advised onto huge pages. Throws std::bad_alloc when the memory cannot be had;
/// 0 bytes gives nullptr.
void* allocateOnHugePages(std::size_t bytes);

/// As allocateOnHugePages, but zero-filled, and never taken from nor given to a HugePageReuse
/// scope: a large one is always a fresh mapping, whose pages the kernel hands out zeroed at their
/// first touch, so it is not cleared here (clearing the CSC coder's 0.3 GB at 128^3 with memset,
/// then faulting it in, took 16% of a run's samples). A stream's kept slabs are left alone by
/// such allocations (CSC codes the whole volume inside the Forest Classifier's stream).
void* allocateZeroedOnHugePages(std::size_t bytes);

/// Frees a buffer of allocateOnHugePages (nullptr is ignored). Its signature is the one VTK's
/// arrays take for user-defined memory (vtkAbstractArray::VTK_DATA_ARRAY_USER_DEFINED).
void releaseHugePages(void* buffer);

/**
 * While one of these lives, released buffers of 2 MiB or more are kept and handed out again to
 * allocations of nearly their size (within 1/8), instead of unmapped: a stream of equal slabs
 * then reuses the previous slab's pages. An allocation that no kept buffer fits unmaps them all
 * (the pattern changed, and they would only add to the peak). A fresh mapping is zeroed by the kernel at its first
 * touch, and on this project's (virtual) machine that was 16% of a 512^3 streamed
 * classification's CPU time (perf: clear_page under the bank's first writes). At most half of
 * the available memory is kept; when the last one is destroyed, everything kept is unmapped.
 */
class HugePageReuse
{
public:
  HugePageReuse();
  ~HugePageReuse();
  HugePageReuse(const HugePageReuse&) = delete;
  HugePageReuse& operator=(const HugePageReuse&) = delete;

  /// Bytes kept for reuse now (for tests and reports).
  static std::size_t keptBytes();
};

/// The deleter of allocateOnHugePages' buffers held by a std::unique_ptr.
struct FreeMemory
{
  void operator()(void* p) const noexcept { releaseHugePages(p); }
};

} // namespace sparsevr
