// Unit tests of the hierarchical CSC features: determinism across thread counts, thin volumes,
// the padded boundary, dictionaries fed back, bad input, the memory estimate, progress/cancel.

#include "csc/DictionaryLearning.h"
#include "csc/FamilyChoice.h"
#include "csc/HierarchicalCSC.h"
#include "csc/LevelMessages.h"
#include "features/GaussianSmoothing.h"
#include "forest/SliceValidation.h"
#include "scenes/SyntheticScenes.h"

#include "CSCTestData.h"

#include "common/Errors.h"
#include "common/Parallel.h"
#include "common/Progress.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::csc;

namespace
{
std::vector<float> scene(scenes::SceneKind kind, int nx, int ny, int nz)
{
  return csctest::scene(kind, Extent::fromDimensions(nx, ny, nz));
}

using csctest::Features;

HierarchicalParameters small()
{
  HierarchicalParameters p;
  p.levels = 2;
  p.atoms = 12;
  p.filterSizes = { 5, 9 };
  p.learningIterations = 8;
  p.codingIterations = 10;
  return p;
}

std::string messageOf(HierarchicalCSC& h, const std::vector<float>& v, const Extent& e)
{
  Features f(h.parameters().levels * h.parameters().atoms, e.count());
  try
  {
    h.run(v.data(), e, f.pointers, ProgressRange(nullptr));
  }
  catch (const InputError& error)
  {
    return error.what();
  }
  return "";
}

class Recorder : public Progress
{
public:
  explicit Recorder(int cancelAfter = -1)
    : CancelAfter(cancelAfter)
  {
  }
  void report(double f) override { this->Fractions.push_back(f); }
  bool cancelRequested() override
  {
    return this->CancelAfter >= 0 && static_cast<int>(this->Fractions.size()) >= this->CancelAfter;
  }
  std::vector<double> Fractions;
  int CancelAfter;
};
} // namespace

TEST(CSCHierarchy, FeatureNamesAndPositions)
{
  EXPECT_EQ(featureName(1, 0), "CSC_L1_00");
  EXPECT_EQ(featureName(3, 23), "CSC_L3_23");
  const Extent whole(10, 14, 0, 4, 3, 3);
  const Extent piece(12, 14, 0, 4, 3, 3);
  std::vector<float> x(piece.count()), y(piece.count()), z(piece.count());
  writePositions(piece, whole, x.data(), y.data(), z.data());
  EXPECT_FLOAT_EQ(x[piece.index(12, 0, 3)], 0.5f);
  EXPECT_FLOAT_EQ(x[piece.index(14, 2, 3)], 1.0f);
  EXPECT_FLOAT_EQ(y[piece.index(13, 4, 3)], 1.0f);
  EXPECT_FLOAT_EQ(y[piece.index(13, 1, 3)], 0.25f);
  EXPECT_FLOAT_EQ(z[piece.index(13, 1, 3)], 0.0f); // one slice
}

// Same seed, one or two threads: the same dictionaries and features, bit for bit, both when
// learning on the whole grid and on a mosaic of sub-volumes.
TEST(CSCHierarchy, IdenticalResultsForOneAndTwoThreads)
{
  const int n = 40;
  const std::vector<float> v = scene(scenes::SceneKind::BallsAndRods, n, n, n);
  const Extent e = Extent::fromDimensions(n, n, n);
  for (std::size_t learningVoxels : { std::size_t(n * n * n), std::size_t(24 * 24 * 24) })
  {
    HierarchicalParameters p = small();
    p.learningVoxels = learningVoxels;
    std::vector<Features> results;
    std::vector<std::vector<Dictionary>> dictionaries;
    for (int threads : { 1, 2 })
    {
      ScopedThreadCount scope(threads);
      HierarchicalCSC h(p);
      results.emplace_back(p.levels * p.atoms, e.count());
      h.run(v.data(), e, results.back().pointers, ProgressRange(nullptr));
      dictionaries.push_back(h.dictionaries());
      if (learningVoxels < e.count())
      {
        EXPECT_EQ(h.reports()[0].learningGrid, (std::array<int, 3>{ 32, 32, 32 })); // a sampled cell
      }
    }
    for (int l = 0; l < p.levels; ++l)
    {
      EXPECT_EQ(dictionaries[0][static_cast<std::size_t>(l)].atoms, dictionaries[1][static_cast<std::size_t>(l)].atoms);
    }
    for (std::size_t a = 0; a < results[0].arrays.size(); ++a)
    {
      ASSERT_EQ(results[0].arrays[a], results[1].arrays[a]) << "feature " << a << ", learning voxels " << learningVoxels;
    }
  }
}

TEST(CSCHierarchy, DictionaryFedBackReproducesTheFeatures)
{
  const int n = 32;
  const std::vector<float> v = scene(scenes::SceneKind::Tubes, n, n, n);
  const Extent e = Extent::fromDimensions(n, n, n);
  HierarchicalParameters p = small();
  HierarchicalCSC learn(p);
  Features first(p.levels * p.atoms, e.count());
  learn.run(v.data(), e, first.pointers, ProgressRange(nullptr));
  EXPECT_TRUE(learn.reports()[0].learned);

  HierarchicalCSC reuse(p);
  reuse.setDictionaries(learn.dictionaries());
  Features second(p.levels * p.atoms, e.count());
  reuse.run(v.data(), e, second.pointers, ProgressRange(nullptr));
  EXPECT_FALSE(reuse.reports()[0].learned);
  for (std::size_t a = 0; a < first.arrays.size(); ++a)
  {
    ASSERT_EQ(first.arrays[a], second.arrays[a]) << "feature " << a;
  }
}

// Hierarchical off: every level codes the volume itself, so level 2 of a two-level run is exactly
// a one-level run of the volume with level 2's atoms; on, level 2 codes something else.
TEST(CSCHierarchy, NonHierarchicalLevelsCodeTheVolumeItself)
{
  const int n = 32;
  const std::vector<float> v = scene(scenes::SceneKind::Tubes, n, n, n);
  const Extent e = Extent::fromDimensions(n, n, n);
  HierarchicalParameters p = small();
  p.hierarchical = false;
  HierarchicalCSC flat(p);
  Features multi(p.levels * p.atoms, e.count());
  flat.run(v.data(), e, multi.pointers, ProgressRange(nullptr));
  ASSERT_EQ(flat.reports().size(), 2u);
  EXPECT_DOUBLE_EQ(flat.reports()[1].inputMean, flat.reports()[0].inputMean);
  EXPECT_DOUBLE_EQ(flat.reports()[1].inputScale, flat.reports()[0].inputScale);

  HierarchicalParameters one = p;
  one.levels = 1;
  one.filterSizes = { p.filterSizes[1] };
  HierarchicalCSC single(one);
  single.setDictionaries({ flat.dictionaries()[1] });
  Features level2(p.atoms, e.count());
  single.run(v.data(), e, level2.pointers, ProgressRange(nullptr));
  for (int k = 0; k < p.atoms; ++k)
  {
    ASSERT_EQ(level2.arrays[static_cast<std::size_t>(k)], multi.arrays[static_cast<std::size_t>(p.atoms + k)]) << "atom " << k;
  }

  HierarchicalParameters h = p;
  h.hierarchical = true;
  HierarchicalCSC stacked(h);
  stacked.setDictionaries(flat.dictionaries());
  Features chained(h.levels * h.atoms, e.count());
  stacked.run(v.data(), e, chained.pointers, ProgressRange(nullptr));
  EXPECT_NE(stacked.reports()[1].inputScale, flat.reports()[1].inputScale);
  EXPECT_NE(chained.arrays[static_cast<std::size_t>(p.atoms)], multi.arrays[static_cast<std::size_t>(p.atoms)]);
}

// One slice: 2D atoms, no padding or transform along z, finite and informative features.
TEST(CSCHierarchy, OneSliceVolumeCodesWithFlatAtoms)
{
  const std::vector<float> v = scene(scenes::SceneKind::Alphabet, 48, 40, 1);
  const Extent e = Extent::fromDimensions(48, 40, 1);
  for (Boundary b : { Boundary::Circular, Boundary::Padded })
  {
    HierarchicalParameters p = small();
    p.filterSizes = { 7, 15 };
    p.boundary = b;
    HierarchicalCSC h(p);
    Features f(p.levels * p.atoms, e.count());
    h.run(v.data(), e, f.pointers, ProgressRange(nullptr));
    EXPECT_EQ(h.reports()[0].support, (std::array<int, 3>{ 7, 7, 1 }));
    EXPECT_EQ(h.reports()[1].support, (std::array<int, 3>{ 15, 15, 1 }));
    EXPECT_EQ(h.dictionaries()[1].support, (std::array<int, 3>{ 15, 15, 1 }));
    for (const LevelReport& r : h.reports())
    {
      EXPECT_EQ(r.codingGrid[2], 1);
      if (b == Boundary::Padded)
      {
        EXPECT_GE(r.codingGrid[0], 48 + r.support[0] - 1);
        EXPECT_GE(r.codingGrid[1], 40 + r.support[1] - 1);
      }
    }
    double energy = 0.0;
    for (const auto& a : f.arrays)
      for (float x : a)
      {
        ASSERT_TRUE(std::isfinite(x));
        energy += static_cast<double>(x) * x;
      }
    EXPECT_GT(energy, 0.0);
  }
}

// A blob touching the low x face: with the periodic (Circular) boundary its atoms' responses
// wrap to the high x face; with Padded the high face sees only its own mirror image.
TEST(CSCHierarchy, PaddedBoundaryDoesNotWrapAround)
{
  const int n = 32;
  std::vector<float> v(static_cast<std::size_t>(n) * n * n, 0.0f);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
      {
        const double r2 = x * x + (y - 16.0) * (y - 16.0) + (z - 16.0) * (z - 16.0);
        v[(static_cast<std::size_t>(z) * n + y) * n + x] = static_cast<float>(std::exp(-r2 / 8.0));
      }
  const Extent e = Extent::fromDimensions(n, n, n);
  Dictionary blob(1, { 7, 7, 7 });
  for (int c = 0; c < 7; ++c)
    for (int b = 0; b < 7; ++b)
      for (int a = 0; a < 7; ++a)
        blob.atom(0)[(c * 7 + b) * 7 + a] = static_cast<float>(std::exp(-((a - 3.0) * (a - 3.0) + (b - 3.0) * (b - 3.0) + (c - 3.0) * (c - 3.0)) / 4.0));
  double highFace[2] = { 0.0, 0.0 }, total[2] = { 0.0, 0.0 };
  for (Boundary b : { Boundary::Circular, Boundary::Padded })
  {
    HierarchicalParameters p;
    p.levels = 1;
    p.atoms = 1;
    p.filterSizes = { 7 };
    p.lambda = 0.01;
    p.normalize = false;
    p.codingIterations = 60;
    p.boundary = b;
    HierarchicalCSC h(p);
    h.setDictionaries({ blob });
    Features f(1, e.count());
    h.run(v.data(), e, f.pointers, ProgressRange(nullptr));
    const int i = b == Boundary::Padded ? 1 : 0;
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
        {
          const double r = f.arrays[0][(static_cast<std::size_t>(z) * n + y) * n + x];
          total[i] += r * r;
          if (x >= n - 3)
          {
            highFace[i] += r * r;
          }
        }
  }
  EXPECT_GT(highFace[0], 1e-3 * total[0]); // wrapped
  EXPECT_LT(highFace[1], 1e-6 * total[1]); // not
}

TEST(CSCHierarchy, BadInputIsRejectedWithClearMessages)
{
  const int n = 24;
  const std::vector<float> v = scene(scenes::SceneKind::BallsAndRods, n, n, n);
  const Extent e = Extent::fromDimensions(n, n, n);
  {
    HierarchicalParameters p = small();
    p.filterSizes = { 5 };
    HierarchicalCSC h(p);
    EXPECT_NE(messageOf(h, v, e).find("Levels is 2 but FilterSizes lists 1"), std::string::npos);
  }
  {
    HierarchicalCSC h(small());
    const std::vector<float> flat(e.count(), 3.0f);
    EXPECT_NE(messageOf(h, flat, e).find("constant"), std::string::npos);
  }
  {
    HierarchicalCSC h(small());
    std::vector<float> bad = v;
    bad[100] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_NE(messageOf(h, bad, e).find("non-finite value"), std::string::npos);
  }
  {
    HierarchicalParameters p = small();
    p.levels = 1;
    p.filterSizes = { 3 };
    p.atoms = 30;
    HierarchicalCSC h(p);
    const Extent tiny = Extent::fromDimensions(5, 5, 1);
    const std::vector<float> t = scene(scenes::SceneKind::Alphabet, 5, 5, 1);
    EXPECT_NE(messageOf(h, t, tiny).find("more than the 25 voxels"), std::string::npos);
  }
  {
    HierarchicalParameters p = small();
    p.lambda = 1e4;
    HierarchicalCSC h(p);
    const std::string m = messageOf(h, v, e);
    EXPECT_NE(m.find("lambda_max"), std::string::npos) << m;
  }
  {
    HierarchicalParameters p = small();
    p.lambda = -1.0;
    HierarchicalCSC h(p);
    EXPECT_NE(messageOf(h, v, e).find("Lambda must be positive"), std::string::npos);
  }
  {
    HierarchicalCSC h(small());
    h.setDictionaries({ Dictionary(12, { 5, 5, 5 }) });
    EXPECT_NE(messageOf(h, v, e).find("Dictionary input has 1 level(s) but Levels is 2"), std::string::npos);
    h.setDictionaries({ Dictionary(12, { 5, 5, 5 }), Dictionary(12, { 7, 7, 7 }) });
    EXPECT_NE(messageOf(h, v, e).find("Dictionary level 2 has atoms of 7x7x7 voxels"), std::string::npos);
    h.setDictionaries({ Dictionary(10, { 5, 5, 5 }), Dictionary(10, { 9, 9, 9 }) });
    EXPECT_NE(messageOf(h, v, e).find("has 10 atoms but AtomsPerLevel is 12"), std::string::npos);
    h.setDictionaries({ Dictionary(12, { 5, 5, 5 }), Dictionary(12, { 9, 9, 9 }) });
    EXPECT_NE(messageOf(h, v, e).find("atom 0 is zero everywhere"), std::string::npos);
  }
}

// The refusals of a level with nothing to code, worded once for the whole-volume, blockwise and
// slab coders: each names the level, the values, and what to change.
TEST(CSCHierarchy, LevelRefusalsNameTheValuesAndTheRemedy)
{
  EXPECT_EQ(zeroSolutionMessage(1, 3.0, 0.5),
    "At level 2, Lambda (3) is at least lambda_max (0.5) of the level's input for its atoms, so every sparse map is zero "
    "and the features would be empty: use a Lambda well below 0.5.");
  HierarchicalParameters p = small();
  p.lambda = 0.2;
  p.rho = 0.0;
  EXPECT_EQ(constantInputMessage(0, 3.0, p, 0.0),
    "The volume is constant (every voxel is 3): CSC features describe structure, and there is none to describe.");
  EXPECT_EQ(constantInputMessage(1, 0.0, p, 0.15),
    "Level 1's reconstruction is constant, so level 2 has nothing to code: its sparse maps stayed zero. Either Lambda (0.2) "
    "is too large for this volume (level 1's lambda_max was 0.15); try a smaller Lambda, fewer Levels, or Hierarchical off.");
  p.rho = 50.0;
  p.codingIterations = 30;
  EXPECT_EQ(constantInputMessage(1, 0.0, p, 0.15),
    "Level 1's reconstruction is constant, so level 2 has nothing to code: its sparse maps stayed zero. Either Lambda (0.2) "
    "is too large for this volume (level 1's lambda_max was 0.15) or the fixed Rho (50) is too far from the problem's scale "
    "for 30 coding iterations to move the maps (set Rho to 0 for the adaptive penalty); try a smaller Lambda, fewer Levels, "
    "or Hierarchical off.");
}

TEST(CSCHierarchy, MemoryEstimateMeetsTheTargetsAndSuggestsWhatFits)
{
  HierarchicalParameters defaults;
  const MemoryEstimate big = HierarchicalCSC(defaults).estimateMemory({ 256, 256, 256 });
  EXPECT_EQ(big.features, std::size_t(72) * 256 * 256 * 256 * 4);
  EXPECT_LT(big.total(), std::size_t(10) << 30) << big.work;
  const MemoryEstimate mid = HierarchicalCSC(defaults).estimateMemory({ 128, 128, 128 });
  EXPECT_LT(mid.total(), std::size_t(2) << 30) << mid.work;
  // whole-volume coding needs a few (atoms x volume) float copies at most
  EXPECT_LT(big.work, std::size_t(4) * 24 * 256 * 256 * 256 * 4);

  HierarchicalParameters padded = defaults;
  padded.boundary = Boundary::Padded;
  const MemoryEstimate p = HierarchicalCSC(padded).estimateMemory({ 256, 256, 256 });
  EXPECT_GT(p.work, big.work);
  const std::string advice = HierarchicalCSC(padded).settingsThatFit({ 256, 256, 256 }, big.total());
  EXPECT_NE(advice.find("Boundary Circular"), std::string::npos) << advice;
  HierarchicalParameters fewer = defaults;
  fewer.atoms = 12;
  const std::size_t budget = HierarchicalCSC(fewer).estimateMemory({ 256, 256, 256 }).total();
  const std::string a2 = HierarchicalCSC(defaults).settingsThatFit({ 256, 256, 256 }, budget);
  EXPECT_NE(a2.find("AtomsPerLevel 12"), std::string::npos) << a2;
}

TEST(CSCHierarchy, ReportsProgressAndHonoursCancel)
{
  const int n = 24;
  const std::vector<float> v = scene(scenes::SceneKind::BallsAndRods, n, n, n);
  const Extent e = Extent::fromDimensions(n, n, n);
  HierarchicalParameters p = small();
  {
    Recorder r;
    HierarchicalCSC h(p);
    Features f(p.levels * p.atoms, e.count());
    h.run(v.data(), e, f.pointers, ProgressRange(&r));
    ASSERT_GT(r.Fractions.size(), 20u);
    for (std::size_t i = 1; i < r.Fractions.size(); ++i)
    {
      EXPECT_GE(r.Fractions[i], r.Fractions[i - 1] - 1e-12);
    }
    EXPECT_NEAR(r.Fractions.back(), 1.0, 1e-9);
  }
  {
    Recorder r(5);
    HierarchicalCSC h(p);
    Features f(p.levels * p.atoms, e.count());
    EXPECT_THROW(h.run(v.data(), e, f.pointers, ProgressRange(&r)), Cancelled);
    EXPECT_LE(r.Fractions.size(), 6u);
  }
}

// Pooled responses are |raw| smoothed at a quarter of the atom's size per axis (clamped atoms
// on thin axes), and asking for them does not change the raw ones.
TEST(CSCHierarchy, PooledResponsesAreSmoothedMagnitudesOfTheRawOnes)
{
  const int nx = 24, ny = 20, nz = 6; // level 2's atoms (9) are clamped to the 6-slice axis
  const Extent e = Extent::fromDimensions(nx, ny, nz);
  const std::vector<float> v = scene(scenes::SceneKind::Tubes, nx, ny, nz);
  HierarchicalParameters raw = small();
  HierarchicalCSC rawOnly(raw);
  Features r(raw.levels * raw.atoms, e.count());
  rawOnly.run(v.data(), e, r.pointers, ProgressRange(nullptr));
  HierarchicalParameters both = small();
  both.responses = Responses::RawAndPooled;
  HierarchicalCSC withPooled(both);
  ASSERT_EQ(withPooled.outputsPerLevel(), 2 * both.atoms);
  Features f(both.levels * withPooled.outputsPerLevel(), e.count());
  withPooled.run(v.data(), e, f.pointers, ProgressRange(nullptr));
  const std::vector<std::string> names = featureNames(both);
  ASSERT_EQ(names.size(), f.arrays.size());
  EXPECT_EQ(names[0], "CSC_L1_00");
  EXPECT_EQ(names[static_cast<std::size_t>(both.atoms)], "CSC_L1_00_Pooled");
  std::vector<float> work, expected(e.count()), magnitude(e.count());
  for (int m = 0; m < both.levels; ++m)
  {
    const std::array<int, 3> support = HierarchicalCSC::supportFor({ nx, ny, nz }, both.filterSizes[static_cast<std::size_t>(m)]);
    for (int k = 0; k < both.atoms; ++k)
    {
      const auto& rawMap = f.arrays[static_cast<std::size_t>(m * 2 * both.atoms + k)];
      EXPECT_EQ(rawMap, r.arrays[static_cast<std::size_t>(m * both.atoms + k)]) << "raw responses changed, level " << m + 1;
      for (std::size_t i = 0; i < magnitude.size(); ++i)
      {
        magnitude[i] = std::fabs(rawMap[i]);
      }
      features::gaussianSmooth(magnitude.data(), { nx, ny, nz },
        { 0.25 * support[0], 0.25 * support[1], 0.25 * support[2] }, expected.data(), work);
      EXPECT_EQ(f.arrays[static_cast<std::size_t>(m * 2 * both.atoms + both.atoms + k)], expected)
        << "level " << m + 1 << " atom " << k;
    }
  }
}

// Atoms started from patches of the volume depend on the volume only: without learning, two
// random seeds give the same features; the patches are the volume's, at its most energetic places.
TEST(CSCHierarchy, PatchInitialisationDependsOnTheVolumeNotTheSeed)
{
  const int n = 24;
  const Extent e = Extent::fromDimensions(n, n, n);
  const std::vector<float> v = scene(scenes::SceneKind::BallsAndRods, n, n, n);
  auto features = [&](std::uint64_t seed, bool patches) {
    HierarchicalParameters p = small();
    p.learningIterations = 0;
    p.patchInitialisation = patches;
    p.seed = seed;
    HierarchicalCSC h(p);
    Features f(p.levels * p.atoms, e.count());
    h.run(v.data(), e, f.pointers, ProgressRange(nullptr));
    return f.arrays;
  };
  EXPECT_EQ(features(1, true), features(2, true));
  EXPECT_NE(features(1, false), features(2, false));
  // a patch is the signal around a peak of its local energy, unit norm
  const csc::Shape shape(n, n, n);
  const Dictionary d = patchDictionary(4, { 5, 5, 5 }, v.data(), shape, 0, 0);
  for (int k = 0; k < d.count; ++k)
  {
    double norm = 0.0;
    for (std::size_t i = 0; i < d.supportCount(); ++i)
    {
      norm += static_cast<double>(d.atom(k)[i]) * d.atom(k)[i];
    }
    EXPECT_NEAR(norm, 1.0, 1e-5);
  }
  // the first atom is the patch around the largest smoothed energy, found by brute force here
  std::vector<float> energy(v.size()), work;
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    energy[i] = v[i] * v[i];
  }
  features::gaussianSmooth(energy.data(), { n, n, n }, { 1.25, 1.25, 1.25 }, energy.data(), work);
  const std::size_t peak = static_cast<std::size_t>(std::max_element(energy.begin(), energy.end()) - energy.begin());
  const int pi = static_cast<int>(peak % n), pj = static_cast<int>(peak / n % n), pk = static_cast<int>(peak / (n * n));
  double dot = 0.0, norm = 0.0;
  std::size_t o = 0;
  for (int c = -2; c <= 2; ++c)
    for (int b = -2; b <= 2; ++b)
      for (int a = -2; a <= 2; ++a, ++o)
      {
        const float value = v[e.index((pi + a + n) % n, (pj + b + n) % n, (pk + c + n) % n)];
        dot += static_cast<double>(value) * d.atom(0)[o];
        norm += static_cast<double>(value) * value;
      }
  EXPECT_NEAR(dot / std::sqrt(norm), 1.0, 1e-5);
}

// Seeds of two classes on the z slices 2, 6 and 10 of a 20 x 20 x 12 volume, split by the sign of
// a normal signal, and a second feature: independent noise (unrelated to the classes) or the
// signal plus as much noise (related, imperfectly).
struct SeedsBySign
{
  Extent e = Extent::fromDimensions(20, 20, 12);
  std::vector<float> signal, other;
  std::vector<int> seeds;
  explicit SeedsBySign(bool related)
    : signal(e.count())
    , other(e.count())
    , seeds(e.count(), 0)
  {
    Rng rng(9, 0);
    for (std::size_t v = 0; v < e.count(); ++v)
    {
      signal[v] = static_cast<float>(rng.normal());
      other[v] = (related ? signal[v] : 0.0f) + static_cast<float>(rng.normal());
    }
    for (int k : { 2, 6, 10 })
      for (int j = 0; j < 20; ++j)
        for (int i = 0; i < 20; ++i)
        {
          const std::size_t v = e.index(i, j, k);
          seeds[v] = signal[v] < 0.0f ? 1 : 2;
        }
  }
  // seeds of both classes on one row of one slice: nothing can be left out to validate
  std::vector<int> oneSlice() const
  {
    std::vector<int> one(e.count(), 0);
    for (int i = 0; i < 20; ++i)
    {
      one[e.index(i, 3, 5)] = 1 + i % 2;
    }
    return one;
  }
};

// Auto's choice of families: present features that label every left-out slice need no CSC; weak
// ones get CSC.
TEST(CSCFamilyChoice, CheapestChoiceWithinTheMargin)
{
  const SeedsBySign data(false);
  const Extent& e = data.e;
  const std::vector<float>& signal = data.signal;
  const std::vector<float>& noise = data.other;
  const forest::SliceFolds folds = forest::sliceFolds(data.seeds.data(), e);
  auto column = [](const std::vector<float>& a) {
    forest::FeatureColumn c;
    c.f32 = a.data();
    return c;
  };
  FamilyChoiceOptions options;
  const FamilyChoice good = chooseBeforeCoding({ column(signal) }, folds, options, ProgressRange(nullptr));
  EXPECT_EQ(good.decision, FamilyChoice::WithoutCSC);
  EXPECT_GE(good.scoreWithout, 0.99);
  const FamilyChoice weak = chooseBeforeCoding({ column(noise) }, folds, options, ProgressRange(nullptr));
  EXPECT_EQ(weak.decision, FamilyChoice::WithCSC);
  EXPECT_LT(weak.scoreWithout, 0.7);
  EXPECT_NE(weak.reasons.back().find("below a perfect 1"), std::string::npos) << weak.reasons.back();
  // nothing to validate with: no present features, or seeds on one slice
  EXPECT_EQ(chooseBeforeCoding({}, folds, options, ProgressRange(nullptr)).decision, FamilyChoice::WithCSC);
  const std::vector<int> oneSlice = data.oneSlice();
  const FamilyChoice blind =
    chooseBeforeCoding({ column(signal) }, forest::sliceFolds(oneSlice.data(), e), options, ProgressRange(nullptr));
  EXPECT_EQ(blind.decision, FamilyChoice::WithCSC);
  EXPECT_NE(blind.reasons[0].find("one run of slices"), std::string::npos);
}

// Auto's cheapest models: the level resolution of the CSC computed follows the present features'
// validation score (Full below options.fullBelow, Pyramid from it), Full when no score exists;
// without chooseResolution the caller's resolution is left alone (Full, the field's default).
TEST(CSCFamilyChoice, LevelResolutionFromTheValidationScore)
{
  FamilyChoiceOptions options;
  std::string reason;
  EXPECT_EQ(chooseResolution(options.fullBelow - 0.05, options, reason), LevelResolution::Full);
  EXPECT_NE(reason.find("LevelResolution Full: the input's features score"), std::string::npos) << reason;
  EXPECT_EQ(chooseResolution(options.fullBelow, options, reason), LevelResolution::Pyramid);
  EXPECT_NE(reason.find("LevelResolution Pyramid"), std::string::npos) << reason;
  EXPECT_EQ(chooseResolution(0.999, options, reason), LevelResolution::Pyramid);
  EXPECT_EQ(chooseResolution(-1.0, options, reason), LevelResolution::Full);
  EXPECT_NE(reason.find("no validation score"), std::string::npos) << reason;

  // through the choice before coding: weak present features, the threshold on either side of
  // their score
  const SeedsBySign data(true);
  const Extent& e = data.e;
  const forest::SliceFolds folds = forest::sliceFolds(data.seeds.data(), e);
  forest::FeatureColumn column;
  column.f32 = data.other.data();
  const FamilyChoice unchosen = chooseBeforeCoding({ column }, folds, options, ProgressRange(nullptr));
  ASSERT_EQ(unchosen.decision, FamilyChoice::WithCSC);
  EXPECT_EQ(unchosen.reasons.size(), 1u);
  const double score = unchosen.scoreWithout;
  ASSERT_GT(score, 0.55);
  ASSERT_LT(score, 0.95);
  options.chooseResolution = true;
  options.fullBelow = score + 0.01;
  const FamilyChoice full = chooseBeforeCoding({ column }, folds, options, ProgressRange(nullptr));
  EXPECT_EQ(full.decision, FamilyChoice::WithCSC);
  EXPECT_EQ(full.resolution, LevelResolution::Full);
  ASSERT_EQ(full.reasons.size(), 2u);
  EXPECT_NE(full.reasons[1].find("LevelResolution Full"), std::string::npos) << full.reasons[1];
  options.fullBelow = score - 0.01;
  const FamilyChoice pyramid = chooseBeforeCoding({ column }, folds, options, ProgressRange(nullptr));
  EXPECT_EQ(pyramid.resolution, LevelResolution::Pyramid);
  ASSERT_EQ(pyramid.reasons.size(), 2u);
  EXPECT_NE(pyramid.reasons[1].find("LevelResolution Pyramid"), std::string::npos) << pyramid.reasons[1];
  // seeds on one slice: nothing validated, so Full
  const std::vector<int> oneSlice = data.oneSlice();
  const FamilyChoice blind =
    chooseBeforeCoding({ column }, forest::sliceFolds(oneSlice.data(), e), options, ProgressRange(nullptr));
  EXPECT_EQ(blind.decision, FamilyChoice::WithCSC);
  EXPECT_EQ(blind.resolution, LevelResolution::Full);
  ASSERT_EQ(blind.reasons.size(), 2u);
  EXPECT_NE(blind.reasons[1].find("no validation score"), std::string::npos) << blind.reasons[1];
}

// Auto's cheapest models at a saturated score: the present features alone only while their
// validation forests give the held-out seeds' own class a mean probability of at least
// options.bankAloneConfidence, else CSC at Pyramid; Auto Model size (no chooseResolution) keeps
// the bank alone at that score whatever the probability.
TEST(CSCFamilyChoice, SaturatedScoreNeedsConfidenceForTheFeaturesAlone)
{
  const SeedsBySign data(false);
  const forest::SliceFolds folds = forest::sliceFolds(data.seeds.data(), data.e);
  forest::FeatureColumn column;
  column.f32 = data.signal.data();
  FamilyChoiceOptions options;
  options.chooseResolution = true;
  const FamilyChoice measured = chooseBeforeCoding({ column }, folds, options, ProgressRange(nullptr));
  ASSERT_GE(measured.scoreWithout, 1.0 - options.margin);
  const double confidence = measured.confidenceWithout;
  ASSERT_GT(confidence, 0.5);
  ASSERT_LE(confidence, 1.0);

  char shown[32];
  std::snprintf(shown, sizeof(shown), "%.3f", confidence);
  options.bankAloneConfidence = confidence - 0.01;
  const FamilyChoice alone = chooseBeforeCoding({ column }, folds, options, ProgressRange(nullptr));
  EXPECT_EQ(alone.decision, FamilyChoice::WithoutCSC);
  ASSERT_EQ(alone.reasons.size(), 1u);
  EXPECT_NE(alone.reasons[0].find(std::string("with a mean probability of their own class of ") + shown),
    std::string::npos)
    << alone.reasons[0];

  options.bankAloneConfidence = confidence + 0.01;
  const FamilyChoice coded = chooseBeforeCoding({ column }, folds, options, ProgressRange(nullptr));
  EXPECT_EQ(coded.decision, FamilyChoice::WithCSC);
  EXPECT_EQ(coded.resolution, LevelResolution::Pyramid);
  ASSERT_EQ(coded.reasons.size(), 2u);
  EXPECT_NE(coded.reasons[0].find("but gives the left-out seeds their own class with a mean probability of"),
    std::string::npos)
    << coded.reasons[0];
  EXPECT_NE(coded.reasons[1].find("LevelResolution Pyramid"), std::string::npos) << coded.reasons[1];

  options.chooseResolution = false;
  const FamilyChoice modelSize = chooseBeforeCoding({ column }, folds, options, ProgressRange(nullptr));
  EXPECT_EQ(modelSize.decision, FamilyChoice::WithoutCSC);
  EXPECT_EQ(modelSize.reasons[0].find("mean probability"), std::string::npos) << modelSize.reasons[0];
}

// Seeds that cannot validate anything for a reason other than their slices: none at all, or one
// class only. The reason names that, not the slices (which are fine here: three of them).
TEST(CSCFamilyChoice, ReasonForSeedsOfOneClassOrNone)
{
  const Extent e = Extent::fromDimensions(12, 12, 12);
  std::vector<float> values(e.count());
  for (std::size_t v = 0; v < e.count(); ++v)
  {
    values[v] = static_cast<float>(v % 7);
  }
  forest::FeatureColumn column;
  column.f32 = values.data();
  std::vector<int> none(e.count(), 0), oneClass(e.count(), 0);
  for (int k : { 2, 6, 10 })
    for (int i = 0; i < 12; ++i)
    {
      oneClass[e.index(i, 4, k)] = 2;
    }
  const FamilyChoiceOptions options;
  const FamilyChoice empty =
    chooseBeforeCoding({ column }, forest::sliceFolds(none.data(), e), options, ProgressRange(nullptr));
  EXPECT_EQ(empty.decision, FamilyChoice::WithCSC);
  ASSERT_EQ(empty.reasons.size(), 1u);
  EXPECT_NE(empty.reasons[0].find("label no voxel"), std::string::npos) << empty.reasons[0];
  const FamilyChoice single =
    chooseBeforeCoding({ column }, forest::sliceFolds(oneClass.data(), e), options, ProgressRange(nullptr));
  EXPECT_EQ(single.decision, FamilyChoice::WithCSC);
  ASSERT_EQ(single.reasons.size(), 1u);
  EXPECT_NE(single.reasons[0].find("one class only (class 2, 36 voxels)"), std::string::npos) << single.reasons[0];
  EXPECT_EQ(single.reasons[0].find("slices"), std::string::npos) << single.reasons[0];
}
