// Unit tests of convolutional dictionary learning: recovery of a planted dictionary, the
// blackout rule and its effect on atom usage, and blackout off being plain CSC learning.

#include "csc/DictionaryLearning.h"
#include "csc/DictionaryUpdate.h"
#include "csc/SparseCoding.h"
#include "scenes/SyntheticScenes.h"

#include "common/Progress.h"
#include "common/Random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::csc;

namespace
{
// Largest |<a, shift(b)>| over all relative shifts of the two atoms' supports (both unit norm):
// 1 when b holds a copy of a, anywhere and with either sign.
double bestShiftedMatch(const Dictionary& a, int i, const Dictionary& b, int j)
{
  const int s = a.support[0], t = b.support[0];
  double best = 0.0;
  for (int dz = -s + 1; dz < t; ++dz)
    for (int dy = -s + 1; dy < t; ++dy)
      for (int dx = -s + 1; dx < t; ++dx)
      {
        double d = 0.0;
        for (int z = 0; z < s; ++z)
          for (int y = 0; y < s; ++y)
            for (int x = 0; x < s; ++x)
            {
              const int X = x + dx, Y = y + dy, Z = z + dz;
              if (X < 0 || Y < 0 || Z < 0 || X >= t || Y >= t || Z >= t)
              {
                continue;
              }
              d += static_cast<double>(a.atom(i)[(z * s + y) * s + x]) * b.atom(j)[(Z * t + Y) * t + X];
            }
        best = std::max(best, std::fabs(d));
      }
  return best;
}

std::vector<float> standardisedScene(scenes::SceneKind kind, int n)
{
  scenes::SceneParameters p;
  p.kind = kind;
  p.dims = { n, n, n };
  p.noise = 0.25;
  const Extent e = Extent::fromDimensions(n, n, n);
  std::vector<float> v(e.count());
  std::vector<int> labels(e.count());
  scenes::generateScene(p, e, v.data(), labels.data());
  double s = 0.0, s2 = 0.0;
  for (float x : v)
  {
    s += x;
    s2 += static_cast<double>(x) * x;
  }
  const double mean = s / v.size(), sd = std::sqrt(s2 / v.size() - mean * mean);
  for (float& x : v)
  {
    x = static_cast<float>((x - mean) / sd);
  }
  return v;
}
} // namespace

// A signal made of 4 random 5^3 atoms placed sparsely: learning 4 atoms of 7^3 (room for any
// shift of a 5^3 pattern) from random ones recovers every planted atom up to shift and sign.
TEST(CSCLearning, PlantedDictionaryIsRecovered)
{
  const Shape g(32, 32, 32);
  const int K = 4;
  const Dictionary planted = randomDictionary(K, { 5, 5, 5 }, 77, 0);
  SparseCoder synth(g, K);
  synth.setDictionary(planted);
  Rng rng(2, 2);
  std::vector<std::vector<float>> maps(K, std::vector<float>(g.count(), 0.0f));
  for (auto& m : maps)
  {
    for (int s = 0; s < 30; ++s)
    {
      const double v = 0.5 + rng.uniform();
      m[static_cast<std::size_t>(rng.below(g.count()))] = static_cast<float>(rng.uniform() < 0.5 ? -v : v);
    }
  }
  std::vector<const float*> mp;
  for (const auto& m : maps)
    mp.push_back(m.data());
  std::vector<float> s(g.count());
  synthesize(synth.dictionarySpectra(), mp, s.data());
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    s[i] += static_cast<float>(0.01 * hashNormal(9, i));
  }

  SparseCoder coder(g, K);
  coder.setSignal(s.data());
  LearningOptions o;
  o.iterations = 300;
  o.coding = CodingOptions::learningDefaults(0.05);
  o.blackoutFraction = 0.0;
  LearningHistory history;
  const Dictionary learned =
    learnDictionary(coder, s.data(), randomDictionary(K, { 7, 7, 7 }, 5, 0), o, ProgressRange(nullptr), &history);
  ASSERT_EQ(history.coding.size(), 300u);
  EXPECT_LT(history.coding.back().objective, 0.5 * history.coding.front().objective);
  for (int i = 0; i < K; ++i)
  {
    double best = 0.0;
    for (int j = 0; j < K; ++j)
    {
      best = std::max(best, bestShiftedMatch(planted, i, learned, j));
    }
    EXPECT_GT(best, 0.98) << "planted atom " << i;
  }
}

TEST(CSCLearning, BlackoutDropsTheMostUsedHalfAndRandomOthers)
{
  std::vector<double> energy = { 5.0, 1.0, 9.0, 0.5, 7.0, 3.0, 2.0, 8.0 };
  Rng rng(1, 1);
  EXPECT_TRUE(blackoutSelection(energy, 0.0, rng).empty());
  EXPECT_TRUE(blackoutSelection(energy, 0.05, rng).empty()); // round(0.4) = 0
  // q = 1/8 of 8: one map, the most used
  EXPECT_EQ(blackoutSelection(energy, 0.125, rng), std::vector<int>({ 2 }));
  // three maps: the two most used (9 and 8) and one other at random
  int hits[8] = {};
  for (int trial = 0; trial < 400; ++trial)
  {
    const std::vector<int> d = blackoutSelection(energy, 3.0 / 8.0, rng);
    ASSERT_EQ(d.size(), 3u);
    ASSERT_TRUE(std::find(d.begin(), d.end(), 2) != d.end());
    ASSERT_TRUE(std::find(d.begin(), d.end(), 7) != d.end());
    for (int k : d)
    {
      ++hits[k];
    }
  }
  for (int k : { 0, 1, 3, 4, 5, 6 })
  {
    EXPECT_GT(hits[k], 30) << "atom " << k << " is drawn at random too"; // expected 400/6
  }
  // never all of them
  EXPECT_EQ(blackoutSelection(energy, 0.99, rng).size(), 7u);
}

// With blackout off, learnDictionary is exactly the plain alternation of one CBPDN and one CCMOD
// iteration (SPORCO's ConvBPDNDictLearn), bit for bit.
TEST(CSCLearning, NoBlackoutIsPlainConvolutionalDictionaryLearning)
{
  const std::vector<float> s = standardisedScene(scenes::SceneKind::BallsAndRods, 24);
  const Shape g(24, 24, 24);
  const int K = 6;
  const Dictionary initial = randomDictionary(K, { 5, 5, 5 }, 3, 0);
  LearningOptions o;
  o.iterations = 15;
  o.coding = CodingOptions::learningDefaults(0.1);
  o.blackoutFraction = 0.0;
  SparseCoder a(g, K);
  a.setSignal(s.data());
  const Dictionary viaLearner = learnDictionary(a, s.data(), initial, o, ProgressRange(nullptr));

  SparseCoder b(g, K);
  b.setSignal(s.data());
  b.setOptions(o.coding);
  DictionaryUpdater update(g, s.data(), initial, o.update);
  b.setDictionary(update.dictionary());
  std::vector<const float*> maps;
  for (int k = 0; k < K; ++k)
    maps.push_back(b.code(k));
  const std::vector<char> all(K, 1);
  for (int j = 0; j < o.iterations; ++j)
  {
    b.iterate();
    update.setCoefficients(maps, all);
    update.iterate();
    b.setDictionary(update.dictionary());
  }
  EXPECT_EQ(viaLearner.atoms, update.dictionary().atoms);
  for (int k = 0; k < K; ++k)
  {
    EXPECT_TRUE(std::equal(a.code(k), a.code(k) + g.count(), b.code(k))) << "map " << k;
  }
}

// Where plain learning lets a few atoms carry most of the signal (16 atoms, a large lambda),
// blackout spreads the work: the share of the response energy of the most used atom falls.
TEST(CSCLearning, BlackoutSpreadsAtomUsage)
{
  const int n = 24, K = 16;
  const Shape g(n, n, n);
  const std::vector<float> s = standardisedScene(scenes::SceneKind::Alphabet, n);
  auto meanTopShare = [&](double q) {
    double total = 0.0;
    for (int seed = 0; seed < 4; ++seed)
    {
      SparseCoder learner(g, K);
      learner.setSignal(s.data());
      LearningOptions o;
      o.iterations = 60;
      o.coding = CodingOptions::learningDefaults(0.5);
      o.blackoutFraction = q;
      o.seed = static_cast<std::uint64_t>(seed);
      const Dictionary d = learnDictionary(learner, s.data(), randomDictionary(K, { 5, 5, 5 }, seed, 0), o,
        ProgressRange(nullptr));
      SparseCoder coder(g, K);
      coder.setSignal(s.data());
      coder.setDictionary(d);
      coder.setOptions(CodingOptions::codingDefaults(0.5));
      for (int i = 0; i < 40; ++i)
      {
        coder.iterate();
      }
      std::vector<std::vector<float>> r(K, std::vector<float>(g.count()));
      std::vector<float*> rp;
      for (auto& v : r)
        rp.push_back(v.data());
      coder.responses(rp, nullptr);
      std::vector<double> energy(K, 0.0);
      for (int k = 0; k < K; ++k)
        for (float v : r[static_cast<std::size_t>(k)])
          energy[static_cast<std::size_t>(k)] += static_cast<double>(v) * v;
      total += *std::max_element(energy.begin(), energy.end()) / std::accumulate(energy.begin(), energy.end(), 0.0);
    }
    return total / 4.0;
  };
  const double plain = meanTopShare(0.0);
  const double blackout = meanTopShare(0.25);
  // measured: 0.23 without, 0.15 with q = 0.25 (4 of 16 maps dropped per iteration)
  EXPECT_LT(blackout, 0.8 * plain) << "plain " << plain << ", blackout " << blackout;
}
