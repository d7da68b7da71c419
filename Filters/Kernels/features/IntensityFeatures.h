#pragma once
// The intensity-based feature sets the paper compares against (Sec. 5.2), so that they can be
// fed to the same forest as the CSC features:
// - Tzeng11 (Tzeng et al.; used with a random forest by Soundararajan & Schultz): intensity,
//   gradient magnitude, the six face-neighbour intensities and the voxel position, 11 features;
// - Kniss3 (the axes of Kniss et al.'s 3D transfer function): intensity, gradient magnitude and
//   the second directional derivative along the gradient, g^T H g / |g|^2.
//
// Derivatives are finite differences in world units (spacing): central in the interior and
// second-order one-sided at the borders of the whole extent, so they are exact for quadratic
// fields everywhere (the unit tests check a ramp and a quadratic). An axis one voxel thick has
// zero derivatives; two voxels thick, first-order one-sided first derivatives and zero second
// derivatives. Face neighbours outside the whole extent are clamped to the border voxel (its own
// value). Positions are the voxel index normalised to [0, 1] over the whole extent (0 on an axis
// one voxel thick).

#include "common/Extent.h"
#include "common/Progress.h"

#include <array>
#include <string>
#include <vector>

namespace sparsevr
{
namespace features
{

enum class IntensityMethod : int
{
  Tzeng11 = 0,
  Kniss3 = 1,
};

const char* methodName(IntensityMethod method);

/// Output array names, in the order computeIntensityFeatures writes them.
std::vector<std::string> featureNames(IntensityMethod method);

/// Ghost layers the computation reads beyond the output extent (inside the whole extent).
constexpr int GhostLayers = 2;

/**
 * Computes the method's features for the voxels of `outExtent`. `intensity` is laid out over
 * `dataExtent`, which must contain outExtent grown by GhostLayers (clipped to `wholeExtent`).
 * outputs[k] (one per feature name) is laid out over outExtent. Parallel over z slices.
 * Throws InputError on inconsistent extents.
 */
void computeIntensityFeatures(IntensityMethod method, const float* intensity, const Extent& dataExtent,
  const Extent& wholeExtent, const Extent& outExtent, const std::array<double, 3>& spacing,
  const std::vector<float*>& outputs, const ProgressRange& progress = ProgressRange(nullptr));

} // namespace features
} // namespace sparsevr
