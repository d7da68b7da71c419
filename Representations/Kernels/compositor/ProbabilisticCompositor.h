#pragma once
// The probabilistic transfer function of the paper (section 4.5, Eq. 8-9). With p_n the
// probability of class n at a voxel and TableColor(n, .), TableAlpha(n, .) the user's 1D transfer
// functions of class n over p in [0, 1]:
//   colour = sum_n TableColor(n, p_n) * p_n        (Eq. 8)
//   alpha  = sum_n TableAlpha(n, p_n) * p_n        (Eq. 9)
// composed per voxel into 8-bit RGBA, which a volume mapper then composites front to back along
// each ray (Eq. 6-7). Since sum_n p_n = 1 and the tables lie in [0, 1], so do colour and alpha.
//
// The composition is per voxel, before the mapper's trilinear interpolation (pre-classification):
// a GPU ray caster fetches at most 4 components per sample, so classifying N > 4 interpolated
// probabilities per sample would need the mapper's private shader internals.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sparsevr
{
namespace compositor
{

// One class's transfer functions sampled at T >= 2 evenly spaced probabilities p_t = t / (T - 1):
// rgba[4t .. 4t+3] = TableColor(p_t) as r, g, b and TableAlpha(p_t), each in [0, 1] (values
// outside are clamped). Between samples both functions are linear.
struct ClassTable
{
  std::vector<float> rgba;

  std::size_t size() const { return this->rgba.size() / 4; }
  // A constant colour and the opacity ramp TableAlpha(p) = maxAlpha * p: the paper's default.
  static ClassTable constantColor(float r, float g, float b, float maxAlpha);
};

enum class UncertaintyDisplay
{
  Off = 0,
  // alpha *= 1 - strength * u: uncertain voxels turn transparent, so the confident part of each
  // class stands out and the gaps show where the classifier hesitates.
  Fade = 1,
  // colour moves towards its own luminance by strength * u: uncertain voxels turn grey.
  Desaturate = 2
};

struct CompositionOptions
{
  // false (default): colour exactly as Eq. 8. true: colour = sum_n TC_n TA_n p_n / sum_n TA_n p_n,
  // i.e. each class's colour is also weighted by its opacity, so a transparent class (e.g. the
  // background) does not tint the fringe of the visible ones. Alpha is Eq. 9 either way.
  bool opacityWeightedColor = false;
  UncertaintyDisplay uncertaintyDisplay = UncertaintyDisplay::Off;
  float uncertaintyStrength = 1.0f; // in [0, 1]
};

// Smallest and largest byte of each component (r, g, b, a) of a composite.
struct ComposedRange
{
  std::array<std::uint8_t, 4> min{ { 0, 0, 0, 0 } };
  std::array<std::uint8_t, 4> max{ { 0, 0, 0, 0 } };
};

/**
 * Composes one RGBA voxel per entry: probabilities[n] points to `count` probabilities of class n
 * and tables[n] is its transfer-function table. `uncertainty` is null or points to `count`
 * values in [0, 1] (the forest's Uncertainty = 1 - (p_first - p_second)); when null and an
 * uncertainty display is on, the same measure is computed from the given classes. Probabilities
 * are clamped to [0, 1] and NaN counts as 0. `rgba` receives 4 * count bytes, each the composed
 * value times 255 rounded to nearest. Returns each component's byte range, which a volume mapper
 * would otherwise compute in another pass over the composite (VTK's texture upload asks for it).
 * Parallel (OpenMP) and identical for any thread count.
 * Throws InputError when the numbers of arrays and tables differ or a table has fewer than 2
 * samples.
 */
ComposedRange composeRGBA(const std::vector<const float*>& probabilities, std::size_t count,
  const std::vector<ClassTable>& tables, const float* uncertainty,
  const CompositionOptions& options, std::uint8_t* rgba);

/**
 * The same from 8-bit probabilities and uncertainty (the Forest Classifier's ProbabilityPrecision
 * 8-bit): byte b stands for b / 255 (common/ProbabilityBytes.h), read in place with no float
 * copy. The RGBA bytes are those composeRGBA gives for the floats probabilityOfByte(b), bit for
 * bit (the same arithmetic, only the load differs).
 */
ComposedRange composeRGBA(const std::vector<const std::uint8_t*>& probabilities, std::size_t count,
  const std::vector<ClassTable>& tables, const std::uint8_t* uncertainty,
  const CompositionOptions& options, std::uint8_t* rgba);

// What checkProbabilities found; voxel indices are offsets into the arrays.
struct ProbabilityCheck
{
  std::size_t voxels = 0;
  std::size_t outOfRange = 0; // values below -tolerance, above 1 + tolerance, or not finite
  std::size_t firstOutOfRangeVoxel = 0;
  int firstOutOfRangeClass = -1; // index into the probability arrays
  float firstOutOfRangeValue = 0.0f;
  std::size_t sumOff = 0; // voxels whose probabilities sum to more than `tolerance` away from 1
  std::size_t worstSumVoxel = 0; // the voxel whose sum is furthest from 1 (first such voxel)
  double worstSum = 1.0;

  bool valuesInRange() const { return this->outOfRange == 0; }
  bool sumsToOne() const { return this->sumOff == 0; }
};

// Checks that each value lies in [0, 1] and each voxel's values sum to 1, both within
// `tolerance`. Parallel; the result is identical for any thread count.
ProbabilityCheck checkProbabilities(
  const std::vector<const float*>& probabilities, std::size_t count, double tolerance);
// The same for 8-bit probabilities (b / 255). Their values are in [0, 1] by construction; each
// is off its float by up to 0.5/255, so a voxel's sum may be off 1 by up to L * 0.5/255 (0.0059
// for 3 classes, 0.0157 for 8): the caller widens `tolerance` by that.
ProbabilityCheck checkProbabilities(
  const std::vector<const std::uint8_t*>& probabilities, std::size_t count, double tolerance);

} // namespace compositor
} // namespace sparsevr
