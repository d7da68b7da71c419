#pragma once
// The standard multi-scale 3D filter bank of pixel classification (ilastik's feature families):
// at every scale sigma (voxels),
//   Gaussian smoothing             G = g_s * v
//   Laplacian of Gaussian          Gzz + Gyy + Gxx
//   Gaussian gradient magnitude    sqrt(Gz^2 + Gy^2 + Gx^2)
//   difference of Gaussians        G(s) - G(0.66 s)
//   structure-tensor eigenvalues   of g_{2s} * (grad G)(grad G)^T, gradients at s
//   Hessian eigenvalues            of the second derivatives of G at s (mixed ones by 1,1)
// which is exactly the reference pipeline (scipy.ndimage, mode 'reflect', truncate 4) the team
// compares with; eigenvalues ascending (component 0 the smallest). Where ilastik (VIGRA) differs,
// and why these definitions were kept, is in the README ("Filter Bank Features").
//
// Cost and layout: per scale, z is filtered once with orders 0/1/2, y then x from those (19 line
// passes give G, the 3 first and the 6 second derivatives, each pass sharing the rows it loads
// between its orders), and the x pass is fused with everything computed per voxel (LoG, gradient
// magnitude, Hessian eigenvalues, DoG, the structure tensor's products); the tensor's six
// products are smoothed by 18 more passes, fused with its eigenvalues. The z, y and x passes of
// a stage run one z slice at a time in per-thread planes, so no derivative volume is stored and a
// scale costs three barriers (DoG's inner Gaussian, the derivatives, the tensor). z and y passes
// vectorise across contiguous x; kernels are applied by halves (symmetry). Work memory: the
// tensor's six product volumes of the computed region plus its ghost layers, and a few planes
// per thread.
//
// Range: features are float, and the structure tensor grows as the square of the input. An input
// block whose largest magnitude lies outside [2^-40, 2^40] is filtered as a copy scaled by a power of
// two into [1, 2) and its features scaled back: power-of-two scaling is exact in floating point,
// so these are the features of the input itself, bit for bit, as long as they are normal floats
// (values more than 2^126 below the block's largest become denormal or zero in the copy); a
// feature that float cannot hold (the tensor of an input near 1e30 reaches 1e60) is refused,
// naming it, its magnitude and the factor that would fit. Inputs inside that range are filtered as
// they are: their largest intermediate, the tensor's products, stays below 2^90.
//
// Pieces: the input block may be a piece of a larger volume plus ghost layers. Mirroring applies
// only at the faces of the whole extent; inside it the ghost voxels are used, so a piece equals the
// same voxels of the whole computation bit for bit (ghostLayers() says how many layers to read).

#include "common/Extent.h"
#include "common/Progress.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace sparsevr
{
namespace features
{

enum class FilterFamily : int
{
  GaussianSmoothing = 0,
  LaplacianOfGaussian = 1,
  GradientMagnitude = 2,
  DifferenceOfGaussians = 3,
  StructureTensorEigenvalues = 4,
  HessianEigenvalues = 5,
};
constexpr int FilterFamilyCount = 6;

/// The family's part of the array names: Gaussian, LaplacianOfGaussian, GradientMagnitude,
/// DifferenceOfGaussians, StructureTensorEigenvalues, HessianEigenvalues.
const char* familyArrayName(FilterFamily family);
/// 1, or 3 for the eigenvalue families
int familyComponents(FilterFamily family);

/// DoG's inner scale relative to sigma, and the structure tensor's outer (product smoothing)
/// scale relative to its gradient scale: the reference pipeline's (ilastik: see README).
constexpr double DoGInnerRatio = 0.66;
constexpr double StructureTensorOuterRatio = 2.0;
/// Smallest scale of the derivative families (below it scipy's sampled second-derivative kernel
/// no longer sums to ~0: at 0.5 it answers -0.57 to a constant; ilastik's limit is the same), and
/// of smoothing alone (0.3, ilastik's limit for Gaussian smoothing).
constexpr double MinimumDerivativeScale = 0.7;
constexpr double MinimumSmoothingScale = 0.3;

struct FilterBankSettings
{
  std::vector<double> scales{ 0.7, 1.0, 1.6, 3.5, 5.0 };
  std::array<bool, FilterFamilyCount> families{ { true, true, true, true, true, true } };
  /// sigma along axis a = scale * axisScale[a], and derivatives along a are per 1/axisScale[a]
  /// voxels. {1,1,1}: scales in voxels on every axis (ilastik's and scipy's convention). For
  /// scales in units of the smallest spacing use axisScalesForSpacing(); an axis on which a
  /// kernel's sigma falls below 0.7 voxels is then left unfiltered by that kernel.
  std::array<double, 3> axisScale{ { 1.0, 1.0, 1.0 } };

  bool enabled(FilterFamily f) const { return this->families[static_cast<std::size_t>(f)]; }
};

/// {s_min / s_x, s_min / s_y, s_min / s_z}: scales in units of the smallest spacing. Throws
/// InputError, naming the spacing and what would work, when an axis's spacing is not positive.
std::array<double, 3> axisScalesForSpacing(const std::array<double, 3>& spacing);

/// "0.7", "1", "1.6", "12.25": the scale as array names show it (at most 3 decimals, trailing
/// zeros dropped).
std::string formatScale(double sigma);

/// Output array names in the order computeFilterBank writes them: scale by scale, families in
/// enum order, FB_<family>_<sigma> or FB_<family>_<sigma>_<k> for eigenvalue k (0 = smallest).
std::vector<std::string> featureNames(const FilterBankSettings& settings);

/// Throws InputError, naming the value and what would work, for settings the volume (its whole
/// extent) cannot take: no scale or family, scales that are not finite, not positive, below the
/// minimum, equal once formatted, or whose Gaussian (radius int(4 sigma + 0.5)) is longer than
/// every axis of more than one voxel. A one-voxel axis is not filtered (2D features), and neither
/// is, at one scale, an axis of more voxels that the scale's Gaussian is longer than: that
/// scale's features are computed per slice across it (thinAxesNote names them).
void validateFilterBank(const FilterBankSettings& settings, const Extent& whole);

/// Empty, or the sentences naming the scales whose features are computed per slice across an
/// axis too thin for their Gaussian (for a warning).
std::string thinAxesNote(const FilterBankSettings& settings, const Extent& whole);

/// Voxels the computation reads beyond the output extent along each axis (inside the whole
/// extent): the Gaussian radius at sigma plus, with the structure tensor, the radius of its outer
/// smoothing at 2 sigma; 0 on an axis one voxel long. Never throws (invalid settings give a
/// bound that validateFilterBank then refuses).
std::array<int, 3> ghostLayers(const FilterBankSettings& settings, const Extent& whole);

struct FilterBankMemory
{
  std::size_t outputs = 0; ///< the feature arrays themselves
  std::size_t work = 0;    ///< intermediate volumes and line buffers
  std::size_t total() const { return outputs + work; }
};

/// Whether an input whose values reach `largestMagnitude` (the largest |value|) is filtered as a
/// scaled copy (see Range above).
bool needsRangeScaling(double largestMagnitude);

/// Bytes computeFilterBank needs for this output extent (before it allocates anything);
/// `rangeScaling`: the input needs a scaled copy (needsRangeScaling).
FilterBankMemory estimateFilterBankMemory(
  const FilterBankSettings& settings, const Extent& whole, const Extent& outExtent, bool rangeScaling = false);

/**
 * Computes the features for the voxels of `outExtent`. `input` is laid out over `dataExtent`,
 * which must contain outExtent grown by ghostLayers() (clipped to `wholeExtent`). outputs[f] (one
 * per featureNames() entry) is laid out over outExtent. Parallel (OpenMP); results are the same
 * for any thread count. Throws InputError on invalid settings or extents and on features beyond
 * float's range (see Range above), Cancelled on abort.
 */
void computeFilterBank(const FilterBankSettings& settings, const float* input, const Extent& dataExtent,
  const Extent& wholeExtent, const Extent& outExtent, const std::vector<float*>& outputs,
  const ProgressRange& progress = ProgressRange(nullptr));

} // namespace features
} // namespace sparsevr
