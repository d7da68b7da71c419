#include "features/IntensityFeatures.h"

#include "common/Errors.h"
#include "common/Parallel.h"
#include "features/ValueRange.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sparsevr
{
namespace features
{
namespace
{
// First- and second-derivative weights along one axis at index i of the whole range [w0, w1].
struct AxisStencil
{
  int count = 0;
  int offset[3] = { 0, 0, 0 };
  double first[3] = { 0, 0, 0 };
  double second[3] = { 0, 0, 0 };
};

AxisStencil axisStencil(int i, int w0, int w1, double h)
{
  AxisStencil s;
  const int n = w1 - w0 + 1;
  if (n == 1)
  {
    return s;
  }
  if (n == 2)
  {
    s.count = 2;
    s.offset[0] = i == w0 ? 0 : -1;
    s.offset[1] = s.offset[0] + 1;
    s.first[0] = -1.0 / h;
    s.first[1] = 1.0 / h;
    return s;
  }
  s.count = 3;
  const double h2 = h * h;
  if (i == w0)
  {
    s.offset[0] = 0, s.offset[1] = 1, s.offset[2] = 2;
    s.first[0] = -1.5 / h, s.first[1] = 2.0 / h, s.first[2] = -0.5 / h;
  }
  else if (i == w1)
  {
    s.offset[0] = -2, s.offset[1] = -1, s.offset[2] = 0;
    s.first[0] = 0.5 / h, s.first[1] = -2.0 / h, s.first[2] = 1.5 / h;
  }
  else
  {
    s.offset[0] = -1, s.offset[1] = 0, s.offset[2] = 1;
    s.first[0] = -0.5 / h, s.first[1] = 0.0, s.first[2] = 0.5 / h;
  }
  s.second[0] = 1.0 / h2, s.second[1] = -2.0 / h2, s.second[2] = 1.0 / h2;
  return s;
}
} // namespace

const char* methodName(IntensityMethod method)
{
  return method == IntensityMethod::Kniss3 ? "Kniss3" : "Tzeng11";
}

std::vector<std::string> featureNames(IntensityMethod method)
{
  const std::string p = std::string(methodName(method)) + "_";
  if (method == IntensityMethod::Kniss3)
  {
    return { p + "Intensity", p + "GradientMagnitude", p + "SecondDerivative" };
  }
  return { p + "Intensity", p + "GradientMagnitude", p + "NeighborXMinus", p + "NeighborXPlus",
    p + "NeighborYMinus", p + "NeighborYPlus", p + "NeighborZMinus", p + "NeighborZPlus",
    "Position_X", "Position_Y", "Position_Z" };
}

void computeIntensityFeatures(IntensityMethod method, const float* intensity, const Extent& dataExtent,
  const Extent& wholeExtent, const Extent& outExtent, const std::array<double, 3>& spacing,
  const std::vector<float*>& outputs, const ProgressRange& progress)
{
  const auto names = featureNames(method);
  if (outputs.size() != names.size())
  {
    throw InputError("internal: one output array per intensity feature is needed");
  }
  if (outExtent.empty())
  {
    return;
  }
  Extent needed = outExtent;
  for (int a = 0; a < 3; ++a)
  {
    needed.e[2 * a] -= GhostLayers;
    needed.e[2 * a + 1] += GhostLayers;
  }
  needed = needed.intersect(wholeExtent);
  if (!wholeExtent.contains(outExtent) || !dataExtent.contains(needed))
  {
    throw InputError("internal: the intensity's extent must cover the output extent plus " +
      std::to_string(GhostLayers) + " ghost layers inside the whole extent");
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!(spacing[static_cast<std::size_t>(a)] > 0.0))
    {
      throw InputError("Intensity Features needs a positive voxel spacing on every axis.");
    }
  }
  const bool kniss = method == IntensityMethod::Kniss3;
  const int k0 = outExtent.lo(2), k1 = outExtent.hi(2);
  auto at = [&](int i, int j, int k) { return static_cast<double>(intensity[dataExtent.index(i, j, k)]); };
  auto clampAxis = [&](int v, int a) { return std::min(std::max(v, wholeExtent.lo(a)), wholeExtent.hi(a)); };
  auto position = [&](int v, int a) {
    const int n = wholeExtent.hi(a) - wholeExtent.lo(a);
    return n > 0 ? static_cast<float>(static_cast<double>(v - wholeExtent.lo(a)) / n) : 0.0f;
  };
  const int slices = k1 - k0 + 1;
  // the largest squared gradient and second derivative, in double: derivatives in world units
  // grow as 1 / spacing, and a float feature array holds at most 3.4e38; and the input's largest
  // finite magnitude, which a refusal names beside the feature's (the user sees the input, not
  // the feature)
  double steepest = 0.0, curviest = 0.0, loudest = 0.0;
  // progress checkpoints between parallel regions, each with a few slices per thread
  const int stages = std::max(1, std::min(16, slices / (4 * maxThreads())));
  for (int stage = 0; stage < stages; ++stage)
  {
    const int s0 = k0 + slices * stage / stages, s1 = k0 + slices * (stage + 1) / stages;
#pragma omp parallel for schedule(dynamic, 1) reduction(max : steepest, curviest, loudest)
    for (int k = s0; k < s1; ++k)
    {
      const AxisStencil sz = axisStencil(k, wholeExtent.lo(2), wholeExtent.hi(2), spacing[2]);
      for (int j = outExtent.lo(1); j <= outExtent.hi(1); ++j)
      {
        const AxisStencil sy = axisStencil(j, wholeExtent.lo(1), wholeExtent.hi(1), spacing[1]);
        for (int i = outExtent.lo(0); i <= outExtent.hi(0); ++i)
        {
          const AxisStencil sx = axisStencil(i, wholeExtent.lo(0), wholeExtent.hi(0), spacing[0]);
          const std::size_t o = outExtent.index(i, j, k);
          const double f = at(i, j, k);
          loudest = std::isfinite(f) ? std::max(loudest, std::fabs(f)) : loudest;
          double g[3] = { 0, 0, 0 };
          for (int a = 0; a < sx.count; ++a)
            g[0] += sx.first[a] * at(i + sx.offset[a], j, k);
          for (int a = 0; a < sy.count; ++a)
            g[1] += sy.first[a] * at(i, j + sy.offset[a], k);
          for (int a = 0; a < sz.count; ++a)
            g[2] += sz.first[a] * at(i, j, k + sz.offset[a]);
          const double g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
          steepest = std::max(steepest, g2);
          outputs[0][o] = static_cast<float>(f);
          outputs[1][o] = static_cast<float>(std::sqrt(g2));
          if (kniss)
          {
            double h[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
            for (int a = 0; a < sx.count; ++a)
              h[0][0] += sx.second[a] * at(i + sx.offset[a], j, k);
            for (int a = 0; a < sy.count; ++a)
              h[1][1] += sy.second[a] * at(i, j + sy.offset[a], k);
            for (int a = 0; a < sz.count; ++a)
              h[2][2] += sz.second[a] * at(i, j, k + sz.offset[a]);
            // mixed derivatives: tensor products of the first-derivative stencils
            for (int a = 0; a < sx.count; ++a)
              for (int b = 0; b < sy.count; ++b)
                h[0][1] += sx.first[a] * sy.first[b] * at(i + sx.offset[a], j + sy.offset[b], k);
            for (int a = 0; a < sx.count; ++a)
              for (int b = 0; b < sz.count; ++b)
                h[0][2] += sx.first[a] * sz.first[b] * at(i + sx.offset[a], j, k + sz.offset[b]);
            for (int a = 0; a < sy.count; ++a)
              for (int b = 0; b < sz.count; ++b)
                h[1][2] += sy.first[a] * sz.first[b] * at(i, j + sy.offset[a], k + sz.offset[b]);
            h[1][0] = h[0][1], h[2][0] = h[0][2], h[2][1] = h[1][2];
            double gHg = 0.0;
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c)
                gHg += g[r] * h[r][c] * g[c];
            const double second = g2 > 0.0 ? gHg / g2 : 0.0;
            curviest = std::max(curviest, std::fabs(second));
            outputs[2][o] = static_cast<float>(second);
          }
          else
          {
            outputs[2][o] = static_cast<float>(at(clampAxis(i - 1, 0), j, k));
            outputs[3][o] = static_cast<float>(at(clampAxis(i + 1, 0), j, k));
            outputs[4][o] = static_cast<float>(at(i, clampAxis(j - 1, 1), k));
            outputs[5][o] = static_cast<float>(at(i, clampAxis(j + 1, 1), k));
            outputs[6][o] = static_cast<float>(at(i, j, clampAxis(k - 1, 2)));
            outputs[7][o] = static_cast<float>(at(i, j, clampAxis(k + 1, 2)));
            outputs[8][o] = position(i, 0);
            outputs[9][o] = position(j, 1);
            outputs[10][o] = position(k, 2);
          }
        }
      }
    }
    progress.reportAndCheck(static_cast<double>(stage + 1) / stages);
  }
  // the gradient magnitude and the second derivative (the other features copy the input)
  const double peaks[2] = { std::sqrt(steepest), curviest };
  int worst = -1;
  double factor = 1.0;
  for (int f = 0; f < (kniss ? 2 : 1); ++f)
  {
    if (peaks[f] > largestFloat())
    {
      worst = worst < 0 || peaks[f] > peaks[worst] ? f : worst;
      factor = std::min(factor, remedyFactor(peaks[f], 1));
    }
  }
  if (worst >= 0)
  {
    std::ostringstream msg;
    msg << names[static_cast<std::size_t>(worst + 1)] << " reaches " << formatMagnitude(peaks[worst])
        << " on this input, beyond the largest float (" << formatMagnitude(largestFloat())
        << ") a feature array holds: the intensities reach " << formatMagnitude(loudest)
        << " and derivatives are per world unit (the spacing is " << spacing[0] << " " << spacing[1] << " "
        << spacing[2] << "). Multiply the intensities (IntensityArray) by " << formatFactor(factor)
        << " or less first (e.g. with the Calculator), or give the image its real spacing if it is larger.";
    throw InputError(msg.str());
  }
}

} // namespace features
} // namespace sparsevr
