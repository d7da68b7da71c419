#pragma once
// The resampling behind LevelResolution Pyramid (csc/HierarchicalCSC.h): a level m (from 0) is
// coded on its input reduced m times by 2, and its responses are interpolated back to the
// volume's grid.
//
// reduce: the binomial filter [1 4 6 4 1] / 16 along every axis longer than one voxel, then every
// other sample (coarse voxel i sits at fine voxel 2i), the Gaussian pyramid's step (Burt and
// Adelson): the filter's gain cos^4(w/2) is 1/4 at the new Nyquist frequency w = pi/2 and
// falls to 0 at the old one, so what the coarse grid cannot hold is mostly removed before it
// folds over. Beyond the ends the line continues by point reflection (v[-k] = 2 v[0] - v[k]),
// so that a constant and a linear ramp are reduced exactly, up to the faces.
//
// expand: trilinear interpolation of a grid reduced `factor` times (coarse voxel i at fine voxel
// factor * i); fine voxels past the last coarse one are extrapolated linearly from the last two,
// so a linear ramp survives the round trip exactly, faces included.
//
// Both work on a window of the grid as well as on all of it (blockwise coding, csc/BlockwiseCoding.h):
// the coarse grid of a volume `whole` is a box with the same low corner, coarse voxel c standing
// for fine voxel lo + factor (c - lo) of the WHOLE volume, so a block's coarse voxels are the
// ones the whole-volume pyramid has there, whatever the block's origin; a window is computed
// exactly as the whole grid is at those voxels when it is given the support named below.

#include "common/Extent.h"

#include <array>
#include <cstddef>

namespace sparsevr
{
namespace csc
{

// The grid reduce() makes of `dims`: (d + 1) / 2 per axis (an axis of one voxel stays one).
std::array<int, 3> reducedDims(const std::array<int, 3>& dims);
// `dims` reduced `times` times.
std::array<int, 3> reducedDims(const std::array<int, 3>& dims, int times);

// The grid of `whole` reduced `times` times, as a box with whole's low corner.
Extent reducedExtent(const Extent& whole, int times);
// The voxels of reducedExtent(whole, times) that stand for voxels of `box` (inside whole): boxes
// that tile the volume give coarse boxes that tile the coarse grid (some may be empty).
Extent coarseVoxelsOf(const Extent& box, const Extent& whole, int times);
// The coarse voxels (of reducedExtent(whole, times)) expand() reads to interpolate the fine
// voxels of `box`: those below and above every fine voxel, one beyond the box's coarse voxels.
Extent expansionSupport(const Extent& box, const Extent& whole, int times);
// The voxels of `whole` reduce() reads for the voxels `coarse` of reducedExtent(whole, 1): the
// filter's two on either side of each, within the volume (beyond it the line is reflected).
Extent reductionSupport(const Extent& coarse, const Extent& whole);

// Filters and decimates `in` (dims, x fastest) into `out` (reducedDims(dims) voxels).
void reduce(const float* in, const std::array<int, 3>& dims, float* out);
// The voxels `outBox` of reducedExtent(whole, 1), from `in` laid out over `inBox`, which holds
// reductionSupport(outBox, whole); out is laid out over outBox.
void reduce(const float* in, const Extent& inBox, const Extent& whole, const Extent& outBox, float* out);

// Interpolates `coarse` (coarseDims, the grid `fineDims` reduced so that coarse voxel i lies at
// fine voxel factor * i) onto `fine` (fineDims voxels).
void expand(const float* coarse, const std::array<int, 3>& coarseDims, int factor, const std::array<int, 3>& fineDims,
  float* fine);
// The fine voxels `fineBox` (laid out over it) from `coarse`, laid out over `coarseBox`, a box of
// the coarse grid `coarseWhole` (coarse voxel c at fine voxel lo + factor (c - lo)) that holds the
// expansion support of fineBox.
void expand(const float* coarse, const Extent& coarseBox, const Extent& coarseWhole, int factor, const Extent& fineBox,
  float* fine);

} // namespace csc
} // namespace sparsevr
