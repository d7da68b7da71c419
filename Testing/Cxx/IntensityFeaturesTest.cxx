#include "common/Errors.h"
#include "features/IntensityFeatures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::features;

namespace
{
struct Field
{
  Extent whole;
  std::array<double, 3> spacing{ 1, 1, 1 };
  std::array<double, 3> origin{ 0, 0, 0 };
  std::vector<float> values;
};

Field sample(const Extent& whole, const std::array<double, 3>& spacing,
  const std::function<double(double, double, double)>& f)
{
  Field r;
  r.whole = whole;
  r.spacing = spacing;
  r.origin = { -3.0, 1.0, 0.5 };
  r.values.resize(whole.count());
  for (int k = whole.lo(2); k <= whole.hi(2); ++k)
    for (int j = whole.lo(1); j <= whole.hi(1); ++j)
      for (int i = whole.lo(0); i <= whole.hi(0); ++i)
      {
        r.values[whole.index(i, j, k)] = static_cast<float>(
          f(r.origin[0] + i * spacing[0], r.origin[1] + j * spacing[1], r.origin[2] + k * spacing[2]));
      }
  return r;
}

std::vector<std::vector<float>> compute(IntensityMethod method, const Field& field, const Extent& out)
{
  const auto names = featureNames(method);
  std::vector<std::vector<float>> arrays(names.size(), std::vector<float>(out.count()));
  std::vector<float*> outputs;
  for (auto& a : arrays)
  {
    outputs.push_back(a.data());
  }
  computeIntensityFeatures(method, field.values.data(), field.whole, field.whole, out, field.spacing, outputs);
  return arrays;
}
} // namespace

TEST(IntensityFeatures, NamesAreTheDocumentedOnes)
{
  EXPECT_EQ(featureNames(IntensityMethod::Tzeng11),
    (std::vector<std::string>{ "Tzeng11_Intensity", "Tzeng11_GradientMagnitude", "Tzeng11_NeighborXMinus",
      "Tzeng11_NeighborXPlus", "Tzeng11_NeighborYMinus", "Tzeng11_NeighborYPlus", "Tzeng11_NeighborZMinus",
      "Tzeng11_NeighborZPlus", "Position_X", "Position_Y", "Position_Z" }));
  EXPECT_EQ(featureNames(IntensityMethod::Kniss3),
    (std::vector<std::string>{ "Kniss3_Intensity", "Kniss3_GradientMagnitude", "Kniss3_SecondDerivative" }));
}

TEST(IntensityFeatures, LinearRampHasConstantGradientAndNoSecondDerivative)
{
  const Extent whole(0, 9, 0, 7, 0, 5);
  const std::array<double, 3> spacing{ 0.5, 1.0, 2.0 };
  const Field field = sample(whole, spacing, [](double x, double y, double z) { return 3.0 * x - 2.0 * y + 0.5 * z + 1.0; });
  const auto kniss = compute(IntensityMethod::Kniss3, field, whole);
  const double expected = std::sqrt(9.0 + 4.0 + 0.25);
  for (std::size_t v = 0; v < whole.count(); ++v)
  {
    ASSERT_EQ(kniss[0][v], field.values[v]);
    ASSERT_NEAR(kniss[1][v], expected, 2e-4) << "voxel " << v << " (borders included)";
    ASSERT_NEAR(kniss[2][v], 0.0, 2e-3) << "voxel " << v;
  }
}

TEST(IntensityFeatures, QuadraticSecondDerivativeAlongTheGradientIsExact)
{
  // f = x^2 + 2 y^2 + 0.5 z^2 + x y: H = [[2,1,0],[1,4,0],[0,0,1]], g = (2x + y, x + 4y, z)
  const Extent whole(0, 8, 0, 9, 0, 7);
  const std::array<double, 3> spacing{ 0.5, 0.25, 1.0 };
  const Field field = sample(whole, spacing, [](double x, double y, double z) { return x * x + 2 * y * y + 0.5 * z * z + x * y; });
  const auto kniss = compute(IntensityMethod::Kniss3, field, whole);
  for (int k = whole.lo(2); k <= whole.hi(2); ++k)
    for (int j = whole.lo(1); j <= whole.hi(1); ++j)
      for (int i = whole.lo(0); i <= whole.hi(0); ++i)
      {
        const double x = field.origin[0] + i * spacing[0], y = field.origin[1] + j * spacing[1],
                     z = field.origin[2] + k * spacing[2];
        const double g[3] = { 2 * x + y, x + 4 * y, z };
        const double H[3][3] = { { 2, 1, 0 }, { 1, 4, 0 }, { 0, 0, 1 } };
        double g2 = 0, gHg = 0;
        for (int r = 0; r < 3; ++r)
        {
          g2 += g[r] * g[r];
          for (int c = 0; c < 3; ++c)
            gHg += g[r] * H[r][c] * g[c];
        }
        const std::size_t v = whole.index(i, j, k);
        ASSERT_NEAR(kniss[1][v], std::sqrt(g2), 1e-3 * (1 + std::sqrt(g2))) << i << " " << j << " " << k;
        if (g2 > 1e-6)
        {
          ASSERT_NEAR(kniss[2][v], gHg / g2, 2e-3 * (1 + std::fabs(gHg / g2))) << i << " " << j << " " << k;
        }
      }
}

TEST(IntensityFeatures, TzengNeighboursArePlainAndClampedAtBorders)
{
  const Extent whole(0, 5, 0, 4, 0, 3);
  const Field field = sample(whole, { 1, 1, 1 }, [](double x, double y, double z) { return 100 * z + 10 * y + x; });
  const auto t = compute(IntensityMethod::Tzeng11, field, whole);
  auto at = [&](int i, int j, int k) { return field.values[whole.index(i, j, k)]; };
  for (int k = 0; k <= 3; ++k)
    for (int j = 0; j <= 4; ++j)
      for (int i = 0; i <= 5; ++i)
      {
        const std::size_t v = whole.index(i, j, k);
        EXPECT_EQ(t[0][v], at(i, j, k));
        EXPECT_EQ(t[2][v], at(std::max(i - 1, 0), j, k));
        EXPECT_EQ(t[3][v], at(std::min(i + 1, 5), j, k));
        EXPECT_EQ(t[4][v], at(i, std::max(j - 1, 0), k));
        EXPECT_EQ(t[5][v], at(i, std::min(j + 1, 4), k));
        EXPECT_EQ(t[6][v], at(i, j, std::max(k - 1, 0)));
        EXPECT_EQ(t[7][v], at(i, j, std::min(k + 1, 3)));
        EXPECT_FLOAT_EQ(t[8][v], i / 5.0f);
        EXPECT_FLOAT_EQ(t[9][v], j / 4.0f);
        EXPECT_FLOAT_EQ(t[10][v], k / 3.0f);
        EXPECT_NEAR(t[1][v], std::sqrt(1.0 + 100.0 + 10000.0), 1e-2);
      }
}

TEST(IntensityFeatures, APieceWithGhostLayersEqualsTheWholeComputation)
{
  const Extent whole(0, 15, 0, 11, 0, 9);
  const Field field = sample(whole, { 1, 0.5, 2 }, [](double x, double y, double z) { return std::sin(x) * std::cos(0.7 * y) + 0.1 * z * z; });
  for (auto method : { IntensityMethod::Tzeng11, IntensityMethod::Kniss3 })
  {
    const auto all = compute(method, field, whole);
    for (const Extent piece : { Extent(0, 0, 0, 11, 0, 9), Extent(4, 9, 3, 3, 8, 9), Extent(15, 15, 11, 11, 9, 9) })
    {
      Extent data = piece;
      for (int a = 0; a < 3; ++a)
      {
        data.e[2 * a] -= GhostLayers;
        data.e[2 * a + 1] += GhostLayers;
      }
      data = data.intersect(whole);
      std::vector<float> values(data.count());
      for (int k = data.lo(2); k <= data.hi(2); ++k)
        for (int j = data.lo(1); j <= data.hi(1); ++j)
          for (int i = data.lo(0); i <= data.hi(0); ++i)
            values[data.index(i, j, k)] = field.values[whole.index(i, j, k)];
      const auto names = featureNames(method);
      std::vector<std::vector<float>> arrays(names.size(), std::vector<float>(piece.count()));
      std::vector<float*> outputs;
      for (auto& a : arrays)
        outputs.push_back(a.data());
      computeIntensityFeatures(method, values.data(), data, whole, piece, field.spacing, outputs);
      for (std::size_t f = 0; f < names.size(); ++f)
        for (int k = piece.lo(2); k <= piece.hi(2); ++k)
          for (int j = piece.lo(1); j <= piece.hi(1); ++j)
            for (int i = piece.lo(0); i <= piece.hi(0); ++i)
              ASSERT_EQ(arrays[f][piece.index(i, j, k)], all[f][whole.index(i, j, k)]) << names[f];
    }
  }
}

TEST(IntensityFeatures, ThinAxesHaveDocumentedDerivatives)
{
  // one slice: no z derivative; two voxels along x: one-sided difference
  const Extent whole(0, 1, 0, 6, 0, 0);
  const Field field = sample(whole, { 2, 1, 1 }, [](double x, double y, double) { return 4 * x + y * y; });
  const auto kniss = compute(IntensityMethod::Kniss3, field, whole);
  for (int j = 0; j <= 6; ++j)
    for (int i = 0; i <= 1; ++i)
    {
      const double y = field.origin[1] + j;
      const std::size_t v = whole.index(i, j, 0);
      EXPECT_NEAR(kniss[1][v], std::sqrt(16.0 + 4 * y * y), 1e-3);
      // gHg / |g|^2 with f_xx = 0 (two voxels), f_yy = 2, f_xy = 0
      const double g2 = 16.0 + 4 * y * y;
      EXPECT_NEAR(kniss[2][v], 2.0 * 4 * y * y / g2, 1e-3);
    }
  const auto tzeng = compute(IntensityMethod::Tzeng11, field, whole);
  for (std::size_t v = 0; v < whole.count(); ++v)
  {
    EXPECT_EQ(tzeng[10][v], 0.0f) << "Position_Z on a single slice";
    EXPECT_EQ(tzeng[6][v], field.values[v]);
  }
}

TEST(IntensityFeatures, BadExtentsAndSpacingAreRefused)
{
  const Extent whole(0, 7, 0, 7, 0, 7);
  const Field field = sample(whole, { 1, 1, 1 }, [](double x, double, double) { return x; });
  std::vector<std::vector<float>> arrays(3, std::vector<float>(whole.count()));
  std::vector<float*> outputs{ arrays[0].data(), arrays[1].data(), arrays[2].data() };
  // the data lacks the ghost layers of the requested piece
  EXPECT_THROW(computeIntensityFeatures(IntensityMethod::Kniss3, field.values.data(), Extent(0, 7, 0, 7, 0, 3), whole,
                 Extent(0, 7, 0, 7, 0, 3), { 1, 1, 1 }, outputs),
    InputError);
  EXPECT_THROW(computeIntensityFeatures(IntensityMethod::Kniss3, field.values.data(), whole, whole, whole, { 1, 0, 1 }, outputs),
    InputError);
  EXPECT_THROW(computeIntensityFeatures(IntensityMethod::Tzeng11, field.values.data(), whole, whole, whole, { 1, 1, 1 }, outputs),
    InputError);
}

TEST(IntensityFeatures, HugeValuesGiveFiniteFeaturesOrARefusalNamingTheRange)
{
  // values near 1e30 keep finite features (derivatives are
  // computed in double); with a spacing of 1e-10 the gradient (1e40) is beyond float: refused,
  // naming it, and the proposed factor works
  const Extent whole(0, 9, 0, 8, 0, 7);
  auto input = [&](const std::array<double, 3>& spacing, double scale) {
    return sample(whole, spacing, [&](double x, double y, double z) {
      return scale * (std::sin(x / spacing[0]) + 0.5 * std::cos(y / spacing[1] + z / spacing[2]));
    });
  };
  auto features = [&](const std::array<double, 3>& spacing, double scale, IntensityMethod method) {
    return compute(method, input(spacing, scale), whole);
  };
  auto finite = [](const std::vector<std::vector<float>>& arrays) {
    for (const auto& a : arrays)
      for (float x : a)
        if (!std::isfinite(x))
          return false;
    return true;
  };
  for (IntensityMethod method : { IntensityMethod::Tzeng11, IntensityMethod::Kniss3 })
  {
    EXPECT_TRUE(finite(features({ 1, 1, 1 }, 1.9e30, method)));
    std::string message;
    try
    {
      features({ 1e-10, 1e-10, 1e-10 }, 1.9e30, method);
    }
    catch (const InputError& e)
    {
      message = e.what();
    }
    // Kniss3: the second derivative grows as 1 / spacing^2, the larger of the two
    const std::string gradient =
      std::string(methodName(method)) + (method == IntensityMethod::Kniss3 ? "_SecondDerivative" : "_GradientMagnitude") + " reaches ";
    EXPECT_EQ(message.rfind(gradient, 0), 0u) << message;
    // the message names the input's range too (the user knows the input, not the feature): the
    // largest magnitude of the intensities, as the fuzz harness's extreme kind checks
    float loudest = 0.0f;
    for (float v : input({ 1e-10, 1e-10, 1e-10 }, 1.9e30).values)
      loudest = std::max(loudest, std::fabs(v));
    char range[32];
    std::snprintf(range, sizeof(range), "%.3g", static_cast<double>(loudest));
    EXPECT_NE(message.find(std::string("beyond the largest float (3.4e+38) a feature array holds: the intensities reach ") +
                range + " and derivatives are per world unit (the spacing is 1e-10 1e-10 1e-10). Multiply the "
                        "intensities (IntensityArray) by 1e-"),
      std::string::npos)
      << message;
    const std::string key = "Multiply the intensities (IntensityArray) by ";
    const std::size_t at = message.find(key);
    ASSERT_NE(at, std::string::npos);
    const double factor = std::stod(message.substr(at + key.size()));
    EXPECT_TRUE(finite(features({ 1e-10, 1e-10, 1e-10 }, 1.9e30 * factor, method)));
  }
}
