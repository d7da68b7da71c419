#pragma once
// The mosaic a level's dictionary is learned from when the level input is larger than
// LearningVoxels: cells of the input, the most varied among random candidates, side by side.
// HierarchicalCSC builds it from a whole volume, BlockwiseCoding gathers it from the ranks'
// pieces; both use the plan, the candidates and the order here, so that N ranks learn from the
// mosaic one process learns from.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sparsevr
{
namespace csc
{

struct MosaicPlan
{
  std::array<int, 3> cell{ 0, 0, 0 };  // voxels of a cell per axis
  std::array<int, 3> grid{ 1, 1, 1 };  // cells per axis
  std::array<int, 3> shape{ 0, 0, 0 }; // the mosaic's voxels per axis
  int cells() const { return grid[0] * grid[1] * grid[2]; }
};

/// Cells of max(32, 2 s) voxels per axis (FFT-friendly, at most the axis), as many as fit in
/// about `budget` voxels (at least one), arranged in a near-cubic grid over the axes the cells do
/// not already span. The budget alone bounds the learning cost: also asking for as many voxels
/// as the dictionary has coefficients (24 x 31^3) made the level-3 mosaic of a 128^3 volume four
/// 63^3 cells, 4x the work of one.
MosaicPlan planMosaic(const std::array<int, 3>& dims, const std::array<int, 3>& support, std::size_t budget);

/// The 2 x cells candidate cells' corners (voxel offsets in a volume of `dims`), drawn from the
/// random stream of (seed, stream).
std::vector<std::array<int, 3>> mosaicCandidates(
  const MosaicPlan& plan, const std::array<int, 3>& dims, std::uint64_t seed, std::uint64_t stream);

/// The candidates by decreasing variance (ties in candidate order): the first cells() fill the
/// mosaic, x fastest over the grid.
std::vector<int> mosaicOrder(const std::vector<double>& variance);

} // namespace csc
} // namespace sparsevr
