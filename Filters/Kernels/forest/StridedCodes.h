#pragma once
// The coarse preview of a classification: the voxels whose indices are multiples of a stride on
// every axis, so that a forest predicts 1/s^3 of a volume and shows the whole of it first. The
// coarse grid keeps the volume's origin and takes s times its spacing: coarse voxel (i, j, k) is
// voxel (s i, s j, s k), and its prediction is that voxel's, bit for bit, since a voxel's
// prediction depends on its own codes only.

#include "common/Extent.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sparsevr
{
namespace forest
{

/// The coarse grid's extent for `box` at `stride`: the indices c with c * stride in box, per axis
/// (empty when some axis holds no multiple of the stride).
Extent stridedExtent(const Extent& box, int stride);

/// The smallest stride at which the coarse grid of `box` has at most `budget` voxels (1 when
/// the box itself has; 0 for a budget of 0: no preview).
int strideForBudget(const Extent& box, std::size_t budget);

/// The indices, in an array over `box`, of the coarse grid's voxels, in the coarse grid's order.
std::vector<std::size_t> stridedIndices(const Extent& box, int stride);

/// The codes (voxel-major, F per voxel) of the coarse grid's voxels, from codes over `box`.
std::vector<std::uint8_t> stridedCodes(const std::uint8_t* codes, const Extent& box, int stride, std::size_t F);

} // namespace forest
} // namespace sparsevr
