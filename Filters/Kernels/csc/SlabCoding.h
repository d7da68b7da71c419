#pragma once
// One level of hierarchical CSC coded whole on several ranks: the level's coding grid (the
// volume, or its mirror-padded grid with Boundary Padded: what one process codes) split in
// z-slabs over the ranks (csc/SlabFFT.h), coded by the slab mode of the ADMM coder. The result is
// whole-volume coding's, whatever the number of ranks (up to float rounding in the transforms):
// no halos, no block faces. Memory per rank: 1/P of the coder's state, the rank's feature
// arrays, and a few boxes of one volume's size over its piece.
//
// BlockwiseCoding runs it in place of its blocks when BlockwiseOptions::slabs is set: the
// statistics, the dictionary and the level inputs' exchanges are BlockwiseCoding's.

#include "common/Communicator.h"
#include "common/Extent.h"
#include "common/HaloExchange.h"
#include "common/PieceLayout.h"
#include "common/Progress.h"
#include "csc/Dictionary.h"
#include "csc/HierarchicalCSC.h"

#include <array>
#include <functional>

namespace sparsevr
{
namespace csc
{

// The grid one process codes level m on (HierarchicalCSC's coding grid): the volume's
// dimensions, extended by support - 1 (rounded up to an FFT-friendly size) along every axis
// whose atoms are longer than one voxel with Boundary Padded.
std::array<int, 3> levelCodingGrid(const std::array<int, 3>& volume, const std::array<int, 3>& support, Boundary boundary);

// The virtual box (whole-volume indices continued beyond the faces, see HaloExchange.h) of the
// z-planes rank `rank` of `ranks` codes on a coding grid `grid` of the volume `whole`.
Extent slabBox(const std::array<int, 3>& grid, const Extent& whole, int rank, int ranks);

struct SlabLevel
{
  const HierarchicalParameters* parameters = nullptr; // the hierarchy's settings
  int level = 0;
  // the level's atoms on the grid it is coded on, layout.whole() (HierarchicalCSC::levelSupport:
  // with Pyramid the reduced grid's)
  std::array<int, 3> support{ 0, 0, 0 };
  Dictionary dictionary;
  LevelStatistics statistics;
  // the level input over a box holding this rank's slab box, filled by an exchange with the
  // coding grid's periods (beyond the faces: the periodic volume or its padded grid)
  const HaloBox* input = nullptr;
  // this rank's outputs over its piece (dense over it): K raw and/or K pooled responses (null
  // when not asked for), and the reconstruction written into `next` over the piece
  float* const* raw = nullptr;
  float* const* pooled = nullptr;
  HaloBox* next = nullptr;
};

/// A collective: every rank calls it with its piece (possibly empty). Fills `report`'s coding
/// fields (grid, iterations, histories, convergence, lambda_max, final objective), the same on
/// every rank. Throws InputError on every rank alike, Cancelled when `abortRequested` said so
/// on some rank.
void codeLevelInSlabs(const SlabLevel& level, const Extent& piece, const PieceLayout& layout, Communicator& comm,
  LevelReport& report, const ProgressRange& progress, const std::function<bool()>& abortRequested);

/// Bytes one rank needs for codeLevelInSlabs beyond the feature arrays and the level inputs.
std::size_t slabLevelBytes(const HierarchicalParameters& parameters, int level, const Extent& whole, const Extent& piece, int ranks);

} // namespace csc
} // namespace sparsevr
