#pragma once
// Hierarchical CSC features of a volume coded block by block: the blocks of one process whose
// memory cannot hold the whole coding, or the pieces of a volume split over MPI ranks, each
// coded with HierarchicalCSC on the block plus a halo, and cropped back.
//
// Level by level, on every rank together:
// - statistics: the level input's mean and standard deviation over the whole volume (sums over
//   the voxels each rank owns, reduced), so every block is standardised alike; level m+1's input
//   is level m's reconstruction, so its statistics are global too;
// - dictionary: one for all blocks, learned by HierarchicalCSC on rank 0 from what one process
//   would learn from: the whole level input when it has at most learningVoxels voxels, else the
//   mosaic of the most varied cells among the same random candidates (their variances reduced
//   over the ranks, the chosen cells gathered), and broadcast; a given dictionary is used as is;
// - coding: each block's grid is the block, `halo` voxels more on every side along axes it does
//   not span (the largest atom of the level by default), rounded up to an FFT-friendly size; the
//   block sits at the grid's origin so that the solver's crop returns it. The halo holds the
//   level input around the block: the neighbouring blocks' values, from other ranks through the
//   communicator, and beyond the volume's faces what whole-volume coding sees there (the
//   periodic continuation for Boundary Circular, the mirror image for Padded). An axis the block
//   and its halos span whole is coded exactly as the whole volume is (periodically, or mirror
//   padded), so a volume smaller than about twice the halo gives the whole-volume features.
//   A level whose coding grid for the whole piece is no larger than the largest block grid of
//   any level (the memory the blocks need anyway) and smaller than its blocks' grids together
//   codes the piece as one block (halos that span most of a level's grid).
// - reconstruction: each block's cropped reconstruction is the next level's input there, and
//   the halos are exchanged again before the next level.
// - LevelResolution Pyramid: level m's grid is the volume reduced levelShift(m) times
//   (csc/Pyramid.h), and its statistics, dictionary, blocks' grids, halos (haloFactor coarse
//   atoms, in coarse voxels) and codes live there. Its voxels are those of the whole volume's
//   pyramid, whatever the blocks' origins: a block codes the coarse voxels its expansion reads
//   (those standing for its voxels and one beyond), its responses are interpolated onto its
//   voxels, and its reconstruction over the coarse voxels standing for its own is the next
//   input there; between grids each rank reduces its voxels, reading two more of its
//   neighbours' on every side (the binomial filter's support). Slabs code the level's grid whole
//   over the ranks (csc/SlabCoding.h) and give each rank the coarse voxels its piece's expansion
//   reads.
// Memory per rank: the feature arrays of the rank's piece, two level inputs over the piece and
// its halo (on each level's grid; between grids the reduction's box too), and one block's coding
// (HierarchicalCSC::estimateMemory of its grid, plus its K response volumes, the assembled
// signal and, on a coarse grid, its windows).

#include "common/Communicator.h"
#include "common/Extent.h"
#include "common/PieceLayout.h"
#include "common/Progress.h"
#include "csc/HierarchicalCSC.h"
#include "csc/ModelChoice.h"

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace sparsevr
{
namespace csc
{

struct BlockwiseOptions
{
  // halo of level m per side, in units of its atom size (1 = one atom width; with Pyramid in
  // coarse voxels of the level's grid, around its coarse atoms); the tests and the
  // README's measurements give the trade-off between halo and agreement with whole coding
  double haloFactor = 1.0;
  // largest block, in voxels of the block itself (0 = the whole piece); see planBlocks()
  std::size_t maxBlockVoxels = 0;
  // called after each block's features are written (e.g. to release file-backed pages)
  std::function<void()> blockWritten;
  // code every level whole, its coding grid split in z-slabs over the ranks (csc/SlabCoding.h),
  // instead of the pieces' blocks with halos: one process's features on any number of ranks,
  // and 1/P of the coder's memory per rank; haloFactor and maxBlockVoxels are then unused
  bool slabs = false;
};

class BlockwiseCoding
{
public:
  BlockwiseCoding(const HierarchicalParameters& parameters, const BlockwiseOptions& options = BlockwiseOptions());

  void setDictionaries(std::vector<Dictionary> dictionaries) { this->Given = std::move(dictionaries); }

  // The blocks `piece` is cut into (at most maxBlockVoxels voxels each, as cubic as the axes
  // allow), tiling it.
  std::vector<Extent> planBlocks(const Extent& piece) const;

  // Bytes one block's coding needs at its costliest level (grid, coder, responses, signal,
  // coarse windows), for the largest block grid of `piece` in a volume of extent `whole`.
  std::size_t blockBytes(const Extent& whole, const Extent& piece) const;
  // Bytes of the rest: the two level inputs over the piece and its halo (every block's grid), at
  // the level that holds most, the reduction between two Pyramid grids included.
  std::size_t inputBytes(const Extent& whole, const Extent& piece) const;

  // The largest maxBlockVoxels (a power of two times 4096, at least 32^3) whose blockBytes fit
  // in `budget`, 0 when none does.
  std::size_t blockVoxelsFor(const Extent& whole, const Extent& piece, std::size_t budget) const;

  /**
   * Codes this rank's `piece` (a box inside layout.whole(), the piece of this rank's output; the
   * pieces of all ranks cover the volume) and writes features[m * atoms + k] (dense over
   * `piece`). `data` is laid out over `dataExtent`, which contains the piece's voxels this rank
   * owns (layout). A collective: every rank calls it. `abortRequested` is asked on every rank
   * between levels (its answers are combined, so all stop together, with Cancelled).
   * Throws InputError on every rank alike.
   */
  void run(const float* data, const Extent& dataExtent, const Extent& piece, const PieceLayout& layout,
    Communicator& comm, const std::vector<float*>& features, const ProgressRange& progress,
    const std::function<bool()>& abortRequested = nullptr);

  const std::vector<Dictionary>& dictionaries() const { return this->Dictionaries; }
  const std::vector<LevelReport>& reports() const { return this->Reports; }
  // Blocks this rank's piece is cut into (a level whose grid for the whole piece is no larger
  // than the largest block grid of any level codes the piece as one block).
  int blocks() const { return this->BlockCount; }

  // Halo of level m per side along axis a of a volume of `wholeDims` (0 where atoms are flat), in
  // voxels of the level's grid (HierarchicalCSC::levelGrid).
  std::array<int, 3> halo(int level, const std::array<int, 3>& wholeDims) const;

private:
  HierarchicalParameters Parameters;
  BlockwiseOptions Options;
  std::vector<Dictionary> Given;
  std::vector<Dictionary> Dictionaries;
  std::vector<LevelReport> Reports;
  int BlockCount = 0;
};

/**
 * Auto's model choice (chooseModel) for a distributed volume: rank 0 chooses from the whole
 * volume gathered when it has at most `maxVoxels` voxels (so the choice is the one a single
 * process makes), else from the central block of that many voxels; every rank gets the choice.
 * A collective; errors are thrown on every rank alike.
 */
ModelChoice chooseModelAcrossRanks(const float* data, const Extent& dataExtent, const PieceLayout& layout,
  const HierarchicalParameters& base, const ModelChoiceOptions& options, Communicator& comm,
  const ProgressRange& progress, std::size_t maxVoxels = std::size_t(1) << 24);

} // namespace csc
} // namespace sparsevr
