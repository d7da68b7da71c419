// Unit tests of the Auto model size: filter sizes follow the thickness of the structures, thin
// scenes get fewer levels than extended ones, the probe counts the atoms that carry the code,
// and the choice is deterministic and explained.

#include "csc/ModelChoice.h"
#include "scenes/SyntheticScenes.h"

#include "common/Errors.h"
#include "common/Random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::csc;

namespace
{
std::vector<float> scene(scenes::SceneKind kind, int n, double noise)
{
  scenes::SceneParameters p;
  p.kind = kind;
  p.dims = { n, n, n };
  p.noise = noise;
  const Extent e = Extent::fromDimensions(n, n, n);
  std::vector<float> v(e.count());
  std::vector<int> labels(e.count());
  scenes::generateScene(p, e, v.data(), labels.data());
  return v;
}

// Balls of radius r (intensity 1) on a lattice of spacing 4 r, in a 0 background.
std::vector<float> balls(int n, int r)
{
  std::vector<float> v(static_cast<std::size_t>(n) * n * n, 0.0f);
  const int spacing = 4 * r;
  auto near = [&](int x) {
    const int d = (x % spacing) - spacing / 2;
    return d * d;
  };
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
      {
        v[(static_cast<std::size_t>(z) * n + y) * n + x] = near(x) + near(y) + near(z) <= r * r ? 1.0f : 0.0f;
      }
  return v;
}

ModelChoice choose(const std::vector<float>& v, int n)
{
  return chooseModel(v.data(), Extent::fromDimensions(n, n, n), HierarchicalParameters(), ModelChoiceOptions(),
    ProgressRange(nullptr));
}
} // namespace

// Small balls need small atoms and one level; large ones larger atoms and more levels.
TEST(CSCModelChoice, FilterSizesFollowTheThicknessOfTheStructures)
{
  const ModelChoice thin = choose(balls(64, 2), 64);
  const ModelChoice thick = choose(balls(64, 7), 64);
  EXPECT_LT(thin.lagTenth, thick.lagTenth);
  EXPECT_LT(thin.parameters.filterSizes.back(), thick.parameters.filterSizes.back());
  EXPECT_LT(thin.parameters.levels, thick.parameters.levels);
  EXPECT_LE(thin.parameters.levels, 2);
  EXPECT_LE(thin.parameters.filterSizes.back(), 13); // balls 5 voxels across, with context
  EXPECT_EQ(thick.parameters.filterSizes.back(), 31);
}

// White noise has no structure beyond a voxel: one level of the smallest atoms.
TEST(CSCModelChoice, NoiseAloneGetsOneLevelOfSmallAtoms)
{
  std::vector<float> v(32 * 32 * 32);
  Rng rng(7, 0);
  for (float& x : v)
  {
    x = static_cast<float>(rng.normal());
  }
  const ModelChoice c = choose(v, 32);
  EXPECT_EQ(c.parameters.levels, 1);
  EXPECT_EQ(c.parameters.filterSizes, std::vector<int>{ 5 });
  EXPECT_NE(c.reasons[0].find("no more alike than noise"), std::string::npos) << c.reasons[0];
}

// On every scene: odd sizes that double from level to level, at most half the axis, an even
// atom count below the probe's, explained, and the same choice twice.
TEST(CSCModelChoice, ChoicesAreConsistentExplainedAndDeterministic)
{
  for (auto kind : { scenes::SceneKind::NoisySpiral, scenes::SceneKind::Alphabet, scenes::SceneKind::OverlappingAlphabet,
         scenes::SceneKind::Tubes, scenes::SceneKind::BallsAndRods })
  {
    const std::vector<float> v = scene(kind, 48, 0.4);
    const ModelChoice c = choose(v, 48);
    const HierarchicalParameters& p = c.parameters;
    ASSERT_GE(p.levels, 1);
    ASSERT_LE(p.levels, 3);
    ASSERT_EQ(static_cast<int>(p.filterSizes.size()), p.levels);
    for (std::size_t m = 0; m < p.filterSizes.size(); ++m)
    {
      EXPECT_EQ(p.filterSizes[m] % 2, 1);
      EXPECT_GE(p.filterSizes[m], 5);
      EXPECT_LE(p.filterSizes[m], 24);
      if (m > 0)
      {
        EXPECT_NEAR(p.filterSizes[m], 2 * p.filterSizes[m - 1] + 1, 2);
      }
    }
    EXPECT_GE(p.atoms, 4);
    EXPECT_LE(p.atoms, ModelChoiceOptions().probeAtoms);
    EXPECT_EQ(p.atoms % 2, 0);
    ASSERT_EQ(c.reasons.size(), 3u);
    EXPECT_NE(c.reasons[2].find("AtomsPerLevel " + std::to_string(p.atoms)), std::string::npos) << c.reasons[2];
    double sum = 0.0;
    for (std::size_t k = 0; k < c.probeEnergyShares.size(); ++k)
    {
      sum += c.probeEnergyShares[k];
      if (k > 0)
      {
        EXPECT_LE(c.probeEnergyShares[k], c.probeEnergyShares[k - 1]);
      }
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
    const ModelChoice again = choose(v, 48);
    EXPECT_EQ(again.parameters.filterSizes, p.filterSizes);
    EXPECT_EQ(again.parameters.atoms, p.atoms);
  }
}

TEST(CSCModelChoice, RefusesWhatItCannotMeasure)
{
  const std::vector<float> flat(16 * 16 * 16, 2.0f);
  EXPECT_THROW(choose(flat, 16), InputError);
  std::vector<float> tiny(4 * 4);
  for (std::size_t i = 0; i < tiny.size(); ++i)
  {
    tiny[i] = static_cast<float>(i % 3);
  }
  EXPECT_THROW(chooseModel(tiny.data(), Extent::fromDimensions(4, 4, 1), HierarchicalParameters(), ModelChoiceOptions(),
                 ProgressRange(nullptr)),
    InputError);
}
