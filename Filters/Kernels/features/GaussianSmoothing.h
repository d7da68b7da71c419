#pragma once
// Gaussian smoothing of one whole volume with a standard deviation per axis, by the filter
// bank's separable passes (features/SeparableConvolution.h: scipy.ndimage's 'reflect' border
// and kernels, bitwise independent of the thread count). Used where a kernel needs a smooth
// local average of a map, e.g. the pooled CSC responses.

#include <array>
#include <vector>

namespace sparsevr
{
namespace features
{

/**
 * out = g_sigma * in over a dense volume of `dims` voxels (x fastest). sigma[a] is in voxels
 * along axis a; an axis of one voxel, or a sigma below 1/8 voxel (scipy's kernel radius 0), is
 * not filtered. `in` and `out` may be the same array. `work` is scratch, grown as needed and
 * reusable between calls (two volumes).
 */
void gaussianSmooth(const float* in, const std::array<int, 3>& dims, const std::array<double, 3>& sigma,
  float* out, std::vector<float>& work);

} // namespace features
} // namespace sparsevr
