#include "common/Errors.h"
#include "scenes/SyntheticScenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::scenes;

namespace
{
struct Volume
{
  std::vector<float> intensity;
  std::vector<int> labels;
};

Volume generate(SceneKind kind, std::array<int, 3> dims, double noise, std::uint64_t seed)
{
  SceneParameters p;
  p.kind = kind;
  p.dims = dims;
  p.noise = noise;
  p.seed = seed;
  Volume v;
  const Extent whole = Extent::fromDimensions(dims[0], dims[1], dims[2]);
  v.intensity.resize(whole.count());
  v.labels.resize(whole.count());
  generateScene(p, whole, v.intensity.data(), v.labels.data());
  return v;
}

class EveryScene : public ::testing::TestWithParam<int>
{
};
} // namespace

TEST_P(EveryScene, EveryClassIsPresentAndLabelsAreInRange)
{
  const auto kind = static_cast<SceneKind>(GetParam());
  const Volume v = generate(kind, { 48, 48, 48 }, 0.0, 3);
  const int L = static_cast<int>(classNames(kind).size());
  std::map<int, std::size_t> counts;
  for (int c : v.labels)
  {
    ASSERT_GE(c, 1);
    ASSERT_LE(c, L);
    ++counts[c];
  }
  EXPECT_EQ(static_cast<int>(counts.size()), L) << sceneName(kind);
  for (const auto& kv : counts)
  {
    // no class is a handful of stray voxels: each covers at least 0.2 % of the grid
    EXPECT_GT(kv.second, v.labels.size() / 500) << sceneName(kind) << " class " << kv.first;
  }
  EXPECT_EQ(classNames(kind)[0], "background");
}

TEST_P(EveryScene, NoiselessIntensityIsZeroOutsideOneInsideAndPartialAtBoundaries)
{
  const auto kind = static_cast<SceneKind>(GetParam());
  if (kind == SceneKind::Textures)
  {
    GTEST_SKIP() << "Textures fills every region, background included, with texture (TexturesDifferOnlyInTexture)";
  }
  const Volume v = generate(kind, { 40, 40, 40 }, 0.0, 1);
  std::size_t partial = 0;
  for (std::size_t i = 0; i < v.labels.size(); ++i)
  {
    ASSERT_GE(v.intensity[i], 0.0f);
    ASSERT_LE(v.intensity[i], 1.0f);
    if (v.intensity[i] > 0.0f && v.intensity[i] < 1.0f)
    {
      ++partial;
    }
    // a voxel's centre decides its label, so its coverage is at least a little on that side
    if (v.labels[i] == 1)
    {
      ASSERT_LT(v.intensity[i], 1.0f);
    }
    else
    {
      ASSERT_GT(v.intensity[i], 0.0f);
    }
  }
  EXPECT_GT(partial, 0u) << "boundaries should be partial-volume voxels";
}

TEST_P(EveryScene, NoiseHasTheRequestedStandardDeviation)
{
  const auto kind = static_cast<SceneKind>(GetParam());
  const Volume clean = generate(kind, { 40, 40, 40 }, 0.0, 5);
  const Volume noisy = generate(kind, { 40, 40, 40 }, 0.4, 5);
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < clean.intensity.size(); ++i)
  {
    const double d = noisy.intensity[i] - clean.intensity[i];
    sum += d;
    sum2 += d * d;
  }
  const double n = static_cast<double>(clean.intensity.size());
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(sd, 0.4, 0.01);
}

TEST_P(EveryScene, IsDeterministicAndSeedChangesOnlyTheRandomParts)
{
  const auto kind = static_cast<SceneKind>(GetParam());
  const Volume a = generate(kind, { 32, 32, 32 }, 0.3, 11);
  const Volume b = generate(kind, { 32, 32, 32 }, 0.3, 11);
  const Volume c = generate(kind, { 32, 32, 32 }, 0.3, 12);
  EXPECT_EQ(a.intensity, b.intensity);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_NE(a.intensity, c.intensity);
  if (kind != SceneKind::BallsAndRods)
  {
    EXPECT_EQ(a.labels, c.labels) << "only BallsAndRods places shapes at random";
  }
  else
  {
    EXPECT_NE(a.labels, c.labels);
  }
}

TEST_P(EveryScene, APieceEqualsTheSameVoxelsOfTheWholeGrid)
{
  const auto kind = static_cast<SceneKind>(GetParam());
  const std::array<int, 3> dims{ 30, 34, 26 };
  const Volume whole = generate(kind, dims, 0.2, 9);
  SceneParameters p;
  p.kind = kind;
  p.dims = dims;
  p.noise = 0.2;
  p.seed = 9;
  const Extent piece(5, 20, 10, 33, 3, 12);
  std::vector<float> intensity(piece.count());
  std::vector<int> labels(piece.count());
  generateScene(p, piece, intensity.data(), labels.data());
  const Extent all = Extent::fromDimensions(dims[0], dims[1], dims[2]);
  for (int k = piece.lo(2); k <= piece.hi(2); ++k)
    for (int j = piece.lo(1); j <= piece.hi(1); ++j)
      for (int i = piece.lo(0); i <= piece.hi(0); ++i)
      {
        ASSERT_EQ(intensity[piece.index(i, j, k)], whole.intensity[all.index(i, j, k)]);
        ASSERT_EQ(labels[piece.index(i, j, k)], whole.labels[all.index(i, j, k)]);
      }
}

INSTANTIATE_TEST_SUITE_P(SyntheticScenes, EveryScene, ::testing::Range(0, NumberOfScenes),
  [](const ::testing::TestParamInfo<int>& info) { return std::string(sceneName(static_cast<SceneKind>(info.param))); });

TEST(SyntheticScenes, OneSliceGridIsTheMiddleSliceOfTheScene)
{
  const Volume slice = generate(SceneKind::Alphabet, { 64, 64, 1 }, 0.0, 0);
  const Volume volume = generate(SceneKind::Alphabet, { 64, 64, 64 }, 0.0, 0);
  std::map<int, int> classes;
  for (int c : slice.labels)
  {
    ++classes[c];
  }
  EXPECT_EQ(classes.size(), 5u) << "all four letters cross the middle slice";
  // The slice grid is centred at the cube's centre, between volume slices 31 and 32 ...
  std::size_t agree = 0;
  const Extent whole = Extent::fromDimensions(64, 64, 64);
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i)
    {
      agree += slice.labels[static_cast<std::size_t>(j * 64 + i)] == volume.labels[whole.index(i, j, 32)];
    }
  // ... and the letters are extruded along z, so the labels match slice 32 of the volume.
  EXPECT_EQ(agree, 64u * 64u);
}

TEST(SyntheticScenes, ScalesWithResolution)
{
  // The same scene at twice the resolution has about eight times the voxels per class.
  const Volume small = generate(SceneKind::NoisySpiral, { 32, 32, 32 }, 0.0, 0);
  const Volume large = generate(SceneKind::NoisySpiral, { 64, 64, 64 }, 0.0, 0);
  auto count = [](const Volume& v) {
    std::size_t n = 0;
    for (int c : v.labels)
    {
      n += c == 2;
    }
    return static_cast<double>(n);
  };
  EXPECT_NEAR(count(large) / count(small), 8.0, 0.8);
}

TEST(SyntheticScenes, TubesHaveOneIntensityButTwoThicknesses)
{
  const Volume v = generate(SceneKind::Tubes, { 64, 64, 64 }, 0.0, 0);
  std::size_t trunk = 0, branches = 0;
  double trunkSum = 0, branchSum = 0;
  std::size_t trunkPure = 0, branchPure = 0;
  for (std::size_t i = 0; i < v.labels.size(); ++i)
  {
    if (v.labels[i] == 2)
    {
      ++trunk;
      if (v.intensity[i] == 1.0f)
      {
        trunkSum += v.intensity[i];
        ++trunkPure;
      }
    }
    if (v.labels[i] == 3)
    {
      ++branches;
      if (v.intensity[i] == 1.0f)
      {
        branchSum += v.intensity[i];
        ++branchPure;
      }
    }
  }
  ASSERT_GT(trunkPure, 0u);
  ASSERT_GT(branchPure, 0u);
  EXPECT_DOUBLE_EQ(trunkSum / trunkPure, branchSum / branchPure);
  // thin branches: a much larger share of their voxels sits on the boundary
  EXPECT_LT(static_cast<double>(branchPure) / branches, 0.75 * static_cast<double>(trunkPure) / trunk);
}

TEST(SyntheticScenes, TexturesDifferOnlyInTexture)
{
  // Every region has mean 0.5 and standard deviation 0.25 (within sampling error), so neither
  // intensity nor its spread tells them apart; the typical difference between x neighbours does.
  const std::array<int, 3> dims{ 64, 64, 64 };
  const Volume v = generate(SceneKind::Textures, dims, 0.0, 0);
  const Extent whole = Extent::fromDimensions(dims[0], dims[1], dims[2]);
  double sum[5] = {}, sum2[5] = {}, step[5] = {};
  std::size_t count[5] = {};
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i + 1 < dims[0]; ++i)
      {
        const std::size_t o = whole.index(i, j, k);
        const int c = v.labels[o];
        if (c != v.labels[o + 1])
        {
          continue;
        }
        sum[c] += v.intensity[o];
        sum2[c] += static_cast<double>(v.intensity[o]) * v.intensity[o];
        step[c] += std::fabs(v.intensity[o + 1] - v.intensity[o]);
        ++count[c];
      }
  double roughness[5] = {};
  for (int c = 1; c <= 4; ++c)
  {
    ASSERT_GT(count[c], 1000u);
    const double n = static_cast<double>(count[c]);
    const double mean = sum[c] / n;
    EXPECT_NEAR(mean, 0.5, 0.04) << "class " << c;
    EXPECT_NEAR(std::sqrt(sum2[c] / n - mean * mean), 0.25, 0.04) << "class " << c;
    roughness[c] = step[c] / n;
  }
  // fine (3-voxel waves) is rougher than coarse (9 voxels); stripes (6 voxels along x) in between
  EXPECT_GT(roughness[2], 2.0 * roughness[3]);
  EXPECT_GT(roughness[4], roughness[3]);
  EXPECT_GT(roughness[2], roughness[4]);
}

TEST(SyntheticScenes, RejectsBadInput)
{
  SceneParameters p;
  std::vector<float> intensity(8);
  std::vector<int> labels(8);
  p.dims = { 2, 2, 2 };
  EXPECT_THROW(generateScene(p, Extent(0, 2, 0, 1, 0, 1), intensity.data(), labels.data()), InputError);
  p.dims = { 0, 2, 2 };
  EXPECT_THROW(generateScene(p, Extent(0, 1, 0, 1, 0, 1), intensity.data(), labels.data()), InputError);
  p.dims = { 2, 2, 2 };
  p.noise = -1;
  EXPECT_THROW(generateScene(p, Extent(0, 1, 0, 1, 0, 1), intensity.data(), labels.data()), InputError);
  p.noise = std::nan("");
  EXPECT_THROW(generateScene(p, Extent(0, 1, 0, 1, 0, 1), intensity.data(), labels.data()), InputError);
  EXPECT_THROW(sceneFromName("Spiral"), InputError);
  EXPECT_EQ(sceneFromName("Tubes"), SceneKind::Tubes);
}
