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

#include <cstddef>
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
 * One z slice of a pass along z: dst[s] row j (x0..x1, rows j0..j1, row j at dst[s] + (j - j0) *
 * dstRowStride) = kernels[s] along z at slice k of `src` (laid out over srcExtent). Taps outside
 * `whole` are mirrored into it and must fall inside srcExtent. `taps` is scratch. Sequential: the
 * caller runs slices in parallel.
 */
void convolvePlaneZ(const float* src, const Extent& srcExtent, const Extent& whole, const PassKernels& kernels, int k,
  int x0, int x1, int j0, int j1, float* const* dst, std::size_t dstRowStride, std::vector<const float*>& taps);

/**
 * A pass along y within one plane: `src` holds rows srcJ0..srcJ1 of n values each (row j at
 * src + (j - srcJ0) * srcRowStride); dst[s] rows j0..j1 are written. Taps outside
 * [wholeJ0, wholeJ1] are mirrored into it and must fall inside [srcJ0, srcJ1]. Sequential.
 */
void convolvePlaneY(const float* src, std::size_t srcRowStride, int srcJ0, int srcJ1, int wholeJ0, int wholeJ1,
  const PassKernels& kernels, int n, int j0, int j1, float* const* dst, std::size_t dstRowStride,
  std::vector<const float*>& taps);

/**
 * A whole-volume pass along `axis` (1 = y or 2 = z), parallel over slices: dst[s] (laid out
 * over dstExtent) = kernels[s] along the axis of `src` (laid out over srcExtent). Used where a
 * pass is not fused with others (and by the tests).
 */
void convolveRows(int axis, const float* src, const Extent& srcExtent, const Extent& whole,
  const PassKernels& kernels, const std::vector<float*>& dst, const Extent& dstExtent);

/**
 * Convolves one x line along x: `row` holds the line's values for x in [rowX0, rowX0 + rowLength),
 * and out[s][x - x0] is written for x in [x0, x1]. Taps outside [wholeX0, wholeX1] are mirrored
 * into it and must fall inside the row. `pad` is scratch (reused between calls).
 */
void convolveLineX(const float* row, int rowX0, int rowLength, int wholeX0, int wholeX1, const PassKernels& kernels,
  float* const* out, int x0, int x1, std::vector<float>& pad);

} // namespace features
} // namespace sparsevr
