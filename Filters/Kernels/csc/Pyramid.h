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

// Filters and decimates `in` (dims, x fastest) into `out` (reducedDims(dims) voxels).
void reduce(const float* in, const std::array<int, 3>& dims, float* out);

// Interpolates `coarse` (coarseDims, the grid `fineDims` reduced so that coarse voxel i lies at
// fine voxel factor * i) onto `fine` (fineDims voxels).
void expand(const float* coarse, const std::array<int, 3>& coarseDims, int factor, const std::array<int, 3>& fineDims,
  float* fine);

} // namespace csc
} // namespace sparsevr
