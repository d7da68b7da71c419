#pragma once
// The one-dimensional passes of separable Gaussian derivative filtering on float volumes laid
// out over extents (x fastest), with scipy.ndimage's 'reflect' border: the volume continues as
// its mirror image with the face voxel repeated (d c b a | a b c d | d c b a), periodically, so
// that a kernel longer than the axis is defined as scipy defines it.
//
// A pass applies up to three kernels of the same radius (orders 0, 1 and 2 of one sigma) at
// once: the source rows they read are loaded once, and even and odd kernels use the sum and the
// difference of the two rows at +m and -m (half the multiplications of a plain convolution).
// Along z and y a "row" is a contiguous run of x, so every tap is a vector operation across x;
// along x the line is first copied, mirrored at the faces, into a padded buffer whose shifted
// views are the rows. Each output voxel is computed by the same operations in the same order
// whatever the extent, the piece or the thread count, so results are bitwise reproducible and a
// piece computed with ghost layers equals the same voxels of the whole.

#include "common/Extent.h"
#include "features/GaussianKernel.h"

#include <vector>

namespace sparsevr
{
namespace features
{

/// Index t mirrored into [lo, hi] the way scipy's 'reflect' mode extends a line.
inline int reflectIndex(int t, int lo, int hi)
{
  const int n = hi - lo + 1;
  if (t >= lo && t <= hi)
  {
    return t;
  }
  const int period = 2 * n;
  int u = (t - lo) % period;
  if (u < 0)
  {
    u += period;
  }
  return lo + (u < n ? u : period - 1 - u);
}

/// Up to three kernels sharing one radius, applied in one pass; output s uses kernels[s].
using PassKernels = std::vector<const GaussianKernel*>;

/**
 * Convolves `src` (laid out over srcExtent) along `axis` (1 = y or 2 = z) with each of `kernels`,
 * writing dst[s] (laid out over dstExtent) for every voxel of dstExtent. Taps outside `whole`
 * along the axis are mirrored into it; srcExtent must contain dstExtent across the axis and,
 * along it, every mirrored tap. Parallel over rows (OpenMP).
 */
void convolveRows(int axis, const float* src, const Extent& srcExtent, const Extent& whole,
  const PassKernels& kernels, const std::vector<float*>& dst, const Extent& dstExtent);

/// One source and its kernels and outputs, for passes run together (one parallel region).
struct RowPass
{
  const float* src = nullptr;
  PassKernels kernels;
  std::vector<float*> dst;
};

/// Several passes along the same axis, over the same source and output extents, at once.
void convolveRows(int axis, const std::vector<RowPass>& passes, const Extent& srcExtent, const Extent& whole,
  const Extent& dstExtent);

/**
 * Convolves one x line along x: `row` holds the line's values for x in [rowX0, rowX0 + rowLength),
 * and out[s][x - x0] is written for x in [x0, x1]. Taps outside [wholeX0, wholeX1] are mirrored
 * into it and must fall inside the row. `pad` is scratch (reused between calls).
 */
void convolveLineX(const float* row, int rowX0, int rowLength, int wholeX0, int wholeX1, const PassKernels& kernels,
  float* const* out, int x0, int x1, std::vector<float>& pad);

} // namespace features
} // namespace sparsevr
