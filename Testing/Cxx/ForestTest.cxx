#include "common/Errors.h"
#include "common/FloatSort.h"
#include "common/Parallel.h"
#include "common/ProbabilityBytes.h"
#include "common/Random.h"
#include "forest/DistributedForest.h"
#include "forest/FeatureQuantiser.h"
#include "forest/ForestModel.h"
#include "forest/ForestSerialisation.h"
#include "forest/ForestTrainer.h"
#include "forest/SliceValidation.h"
#include "forest/StridedCodes.h"
#include "forest/TrainingSample.h"

#include "PieceSplit.h"
#include "ThreadCommunicator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::forest;

namespace
{
// A "volume" of n voxels with F features: features [0, informative) have class-dependent means
// (class c: mean `separation` * (c + 1) on feature c % informative, 0 elsewhere), the rest are
// noise; unit Gaussian noise everywhere. Class of voxel v is v % L + 1 unless `labels` given.
struct Problem
{
  std::size_t n = 0;
  int F = 0;
  int L = 0;
  std::vector<std::vector<float>> columns;
  std::vector<int> truth; // 1..L
  std::vector<std::string> names;
  FeatureQuantiser quantiser;
  std::vector<std::uint8_t> codes;

  std::vector<FeatureColumn> featureColumns() const
  {
    std::vector<FeatureColumn> c(static_cast<std::size_t>(F));
    for (int f = 0; f < F; ++f)
    {
      c[static_cast<std::size_t>(f)].f32 = columns[static_cast<std::size_t>(f)].data();
    }
    return c;
  }
  void quantise()
  {
    const auto c = featureColumns();
    quantiser = FeatureQuantiser::fit(c, names, n);
    codes.resize(n * static_cast<std::size_t>(F));
    quantiser.encode(c, 0, n, codes.data());
  }
  // seeds: every `stride`-th voxel (offset) is labeled with its true class
  std::vector<int> seeds(std::size_t stride, std::size_t offset = 0) const
  {
    std::vector<int> s(n, 0);
    for (std::size_t v = offset; v < n; v += stride)
    {
      s[v] = truth[v];
    }
    return s;
  }
};

Problem gaussianProblem(std::size_t n, int F, int L, int informative, double separation, std::uint64_t seed)
{
  Problem p;
  p.n = n;
  p.F = F;
  p.L = L;
  p.columns.assign(static_cast<std::size_t>(F), std::vector<float>(n));
  p.truth.resize(n);
  for (int f = 0; f < F; ++f)
  {
    p.names.push_back("feature" + std::to_string(f));
  }
  for (std::size_t v = 0; v < n; ++v)
  {
    const int c = static_cast<int>(v % static_cast<std::size_t>(L));
    p.truth[v] = c + 1;
    for (int f = 0; f < F; ++f)
    {
      double x = hashNormal(seed + static_cast<std::uint64_t>(f), v);
      if (informative > 0 && f < informative && c % informative == f)
      {
        x += separation * (1 + c / informative);
      }
      p.columns[static_cast<std::size_t>(f)][v] = static_cast<float>(x);
    }
  }
  p.quantise();
  return p;
}

struct Prediction
{
  std::vector<std::vector<float>> probability;
  std::vector<int> label;
  std::vector<float> confidence, uncertainty;
};

// Every output of n voxels whose codes start at `codes`.
Prediction predictCodes(const ForestModel& model, const std::uint8_t* codes, std::size_t n)
{
  Prediction r;
  r.probability.assign(static_cast<std::size_t>(model.numberOfClasses), std::vector<float>(n));
  r.label.resize(n);
  r.confidence.resize(n);
  r.uncertainty.resize(n);
  PredictionOutput out;
  for (auto& a : r.probability)
  {
    out.probability.push_back(a.data());
  }
  out.label = r.label.data();
  out.confidence = r.confidence.data();
  out.uncertainty = r.uncertainty.data();
  predict(model, codes, n, out);
  return r;
}

Prediction predictAll(const ForestModel& model, const Problem& p)
{
  return predictCodes(model, p.codes.data(), p.n);
}

double accuracy(const Prediction& r, const Problem& p, const std::vector<int>& seeds, bool onSeeds)
{
  std::size_t counted = 0, correct = 0;
  for (std::size_t v = 0; v < p.n; ++v)
  {
    if ((seeds[v] != 0) == onSeeds)
    {
      ++counted;
      correct += r.label[v] == p.truth[v];
    }
  }
  return counted ? static_cast<double>(correct) / static_cast<double>(counted) : 0.0;
}

ForestModel trainOn(const Problem& p, const std::vector<int>& seeds, const ForestParameters& params)
{
  const SeedSet s = gatherSeeds(p.codes.data(), p.n, p.F, seeds.data());
  return train(p.quantiser, s, params, {});
}

template <class F>
std::string errorOf(F&& f)
{
  try
  {
    f();
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(FeatureQuantiser, RadixSortOrdersAsStdSort)
{
  // the quantiser's sample sort: every value class a feature can hold, against std::sort
  Rng rng(7, 1);
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<std::vector<float>> cases;
  std::vector<float> normal(70000), sparse(65536), small{ 3.0f, -1.0f, 2.0f }, empty, constant(5000, -2.5f);
  for (float& x : normal)
  {
    x = static_cast<float>(rng.normal() * 1e3);
  }
  for (std::size_t i = 0; i < sparse.size(); ++i)
  {
    // sparse codes: mostly exact zeros (of both signs), a few responses, infinities, denormals
    const double u = rng.uniform();
    sparse[i] = u < 0.6 ? 0.0f : (u < 0.7 ? -0.0f : (u < 0.72 ? (u < 0.71 ? inf : -inf)
      : (u < 0.74 ? 1e-42f * static_cast<float>(rng.normal()) : static_cast<float>(rng.normal()))));
  }
  cases = { normal, sparse, small, empty, constant };
  for (std::vector<float> values : cases)
  {
    std::vector<float> expected = values;
    std::sort(expected.begin(), expected.end());
    sortFloats(values);
    ASSERT_EQ(values.size(), expected.size());
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      ASSERT_EQ(values[i], expected[i]) << "at " << i << " of " << values.size(); // -0 == +0
    }
    for (std::size_t i = 1; i < values.size(); ++i)
    {
      // equal values in a run: -0 before +0
      const bool positiveZeroFirst = values[i - 1] == 0.0f && !std::signbit(values[i - 1]) && values[i] == 0.0f &&
        std::signbit(values[i]);
      ASSERT_FALSE(positiveZeroFirst) << "at " << i;
    }
  }
}

TEST(FeatureQuantiser, CodesAreRanksAndThresholdsHaveValues)
{
  const std::size_t n = 50000;
  std::vector<float> x(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    x[v] = static_cast<float>(hashNormal(7, v) * 3.0);
  }
  std::vector<FeatureColumn> c(1);
  c[0].f32 = x.data();
  const auto q = FeatureQuantiser::fit(c, { "x" }, n);
  ASSERT_EQ(q.edges[0].size(), 254u); // 127 at quantiles, 127 evenly spaced in value
  std::vector<std::uint8_t> codes(n);
  q.encode(c, 0, n, codes.data());
  std::vector<std::size_t> perCode(256, 0);
  for (std::size_t v = 0; v < n; ++v)
  {
    // the grid lookup equals the definition: number of edges <= value
    const auto expected = std::upper_bound(q.edges[0].begin(), q.edges[0].end(), x[v]) - q.edges[0].begin();
    ASSERT_EQ(codes[v], expected) << "voxel " << v;
    ASSERT_EQ(codes[v], q.code(0, x[v]));
    // code <= t  <=>  value < edgeValue(t), for the thresholds a node may use
    const int t = static_cast<int>(v % 255);
    ASSERT_EQ(codes[v] <= t, x[v] < q.edgeValue(0, t));
    ++perCode[codes[v]];
  }
  // the quantile edges split the voxels into 128 equal parts and the value edges split those
  // further: no code holds more than n / 128 voxels (the sample is 65536 >= n here: all voxels)
  for (std::size_t b = 0; b < 255; ++b)
  {
    EXPECT_LE(static_cast<double>(perCode[b]), n / 128.0 + 1.0) << "bin " << b;
  }
}

TEST(FeatureQuantiser, NoiseFreeVolumesKeepValueResolution)
{
  // A derivative of a volume without noise: 95% of the voxels hold rounding noise around 0, 5%
  // (a thin structure and its edges) spread over [0, 1]. Quantile edges alone gave those 5% about
  // 13 codes, so a threshold between two classes' strokes could fall 0.08 from the middle of
  // their gap; every value step must be at most 1/128 of the range.
  const std::size_t n = 60000;
  std::vector<float> x(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    x[v] = v % 20 == 0 ? static_cast<float>((v / 20) % 1000) / 999.0f : static_cast<float>(1e-7 * hashNormal(9, v));
  }
  std::vector<FeatureColumn> c(1);
  c[0].f32 = x.data();
  const auto q = FeatureQuantiser::fit(c, { "derivative" }, n);
  const std::vector<float>& e = q.edges[0];
  ASSERT_GE(e.size(), 2u);
  const float lo = *std::min_element(x.begin(), x.end());
  const float hi = *std::max_element(x.begin(), x.end());
  const double step = (static_cast<double>(hi) - lo) / 128.0 * (1.0 + 1e-5);
  EXPECT_LE(e.front() - lo, step);
  EXPECT_LE(hi - e.back(), step);
  for (std::size_t k = 1; k < e.size(); ++k)
  {
    EXPECT_LE(e[k] - e[k - 1], step) << "between edges " << k - 1 << " and " << k;
  }
  // and the crowd around 0 still gets codes of its own (the quantile half)
  EXPECT_GT(q.code(0, 1e-7), q.code(0, -1e-7));
}

TEST(FeatureQuantiser, EdgeValuesAndInfinitiesMapExactly)
{
  // values exactly on edges, just below, infinities, denormals: the grid must agree with
  // upper_bound on every one
  std::vector<float> x;
  for (int i = 0; i < 3000; ++i)
  {
    x.push_back(static_cast<float>(std::exp(hashNormal(3, static_cast<std::uint64_t>(i)) * 4.0)));
  }
  std::vector<FeatureColumn> c(1);
  c[0].f32 = x.data();
  const auto q = FeatureQuantiser::fit(c, { "lognormal" }, x.size());
  std::vector<float> probes = { -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
    0.0f, std::numeric_limits<float>::denorm_min(), -1.0f, 1e30f };
  for (float e : q.edges[0])
  {
    probes.push_back(e);
    probes.push_back(std::nextafter(e, -std::numeric_limits<float>::infinity()));
    probes.push_back(std::nextafter(e, std::numeric_limits<float>::infinity()));
  }
  std::vector<std::uint8_t> codes(probes.size());
  c[0].f32 = probes.data();
  q.encode(c, 0, probes.size(), codes.data());
  for (std::size_t i = 0; i < probes.size(); ++i)
  {
    const auto expected = std::upper_bound(q.edges[0].begin(), q.edges[0].end(), probes[i]) - q.edges[0].begin();
    EXPECT_EQ(codes[i], expected) << "value " << probes[i];
  }
}

TEST(FeatureQuantiser, HeavyValuesGetTheirOwnCodeAndConstantsNone)
{
  // 60% exact zeros (sparse codes), the rest spread: zero must not share a code with small values
  const std::size_t n = 40000;
  std::vector<float> sparse(n), constant(n, 2.5f), few(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    sparse[v] = v % 5 < 3 ? 0.0f : static_cast<float>(1e-4 + std::fabs(hashNormal(5, v)));
    few[v] = static_cast<float>(v % 7);
  }
  std::vector<FeatureColumn> c(3);
  c[0].f32 = sparse.data();
  c[1].f32 = constant.data();
  c[2].f32 = few.data();
  const auto q = FeatureQuantiser::fit(c, { "sparse", "constant", "few" }, n);
  float smallest = 1e30f;
  for (float v : sparse)
  {
    smallest = v > 0.0f ? std::min(smallest, v) : smallest;
  }
  EXPECT_LT(q.code(0, 0.0), q.code(0, smallest));
  EXPECT_EQ(q.code(0, 0.0), 0);
  EXPECT_TRUE(q.edges[1].empty());
  EXPECT_EQ(q.code(1, 2.5), 0);
  ASSERT_EQ(q.edges[2].size(), 6u); // 7 distinct values: one code each
  for (int k = 0; k < 7; ++k)
  {
    EXPECT_EQ(q.code(2, k), k);
  }
}

TEST(FeatureQuantiser, SampleDoesNotAliasWithTheGrid)
{
  // 64^3 voxels, more than the 65536 sampled: every x position must still be seen, so that a
  // position feature keeps one code per slice (a stride of 4 voxels would see 16 of the 64)
  const int n = 64;
  const std::size_t N = static_cast<std::size_t>(n) * n * n;
  std::vector<float> x(N);
  for (std::size_t v = 0; v < N; ++v)
  {
    x[v] = static_cast<float>(v % n) / (n - 1);
  }
  std::vector<FeatureColumn> c(1);
  c[0].f32 = x.data();
  const auto q = FeatureQuantiser::fit(c, { "Position_X" }, N);
  ASSERT_EQ(q.edges[0].size(), static_cast<std::size_t>(n - 1));
  for (int i = 0; i < n; ++i)
  {
    EXPECT_EQ(q.code(0, static_cast<float>(i) / (n - 1)), i);
  }
  // the sample is deterministic, inside the volume and one voxel per run
  std::size_t previous = 0;
  for (std::size_t s = 0; s < 65536; ++s)
  {
    const std::size_t v = FeatureQuantiser::sampleVoxel(s, 65536, N);
    ASSERT_EQ(v, FeatureQuantiser::sampleVoxel(s, 65536, N));
    ASSERT_LT(v, N);
    ASSERT_GE(v, s * 4);
    ASSERT_LT(v, s * 4 + 4);
    ASSERT_TRUE(s == 0 || v > previous);
    previous = v;
  }
}

TEST(FeatureQuantiser, NaNIsRefusedWithItsVoxel)
{
  std::vector<float> x(5000, 1.0f), y(5000);
  for (std::size_t v = 0; v < y.size(); ++v)
  {
    y[v] = static_cast<float>(v);
  }
  y[3210] = std::numeric_limits<float>::quiet_NaN();
  std::vector<FeatureColumn> c(2);
  c[0].f32 = x.data();
  c[1].f32 = y.data();
  const auto q = FeatureQuantiser::fit(c, { "ok", "broken" }, x.size());
  std::vector<std::uint8_t> codes(x.size() * 2);
  const std::string error = errorOf([&] { q.encode(c, 0, x.size(), codes.data()); });
  EXPECT_NE(error.find("'broken' is NaN at voxel 3210"), std::string::npos) << error;
}

namespace
{
// Values a lookup table could get wrong for edges e: every edge, its float neighbours, the
// extremes of float, signed zeros, denormals, infinities, and values drawn around the edges.
std::vector<float> adversarialValues(const std::vector<float>& e, std::uint64_t seed)
{
  const float inf = std::numeric_limits<float>::infinity();
  const float special[] = { -inf, inf, 0.0f, -0.0f, std::numeric_limits<float>::denorm_min(),
    -std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::min(),
    -std::numeric_limits<float>::min(), std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
    1.0f, -1.0f, 1e-30f, -1e-30f, 1e30f, -1e30f };
  std::vector<float> x(std::begin(special), std::end(special));
  for (float edge : e)
  {
    x.push_back(edge);
    x.push_back(std::nextafter(edge, -inf));
    x.push_back(std::nextafter(edge, inf));
    x.push_back(std::nextafter(std::nextafter(edge, -inf), -inf));
    x.push_back(-edge);
  }
  const double lo = e.empty() ? -1.0 : std::max<double>(e.front(), -1e30);
  const double hi = e.empty() ? 1.0 : std::min<double>(e.back(), 1e30);
  for (std::uint64_t i = 0; i < 3000; ++i)
  {
    const double u = hashUniform(seed, i);
    const float between = static_cast<float>(lo + (hi - lo) * (1.2 * u - 0.1));
    const float nearEdge = e.empty() ? between : e[static_cast<std::size_t>(i % e.size())] * static_cast<float>(1.0 + 1e-6 * hashNormal(seed + 1, i));
    x.push_back(i % 2 ? between : nearEdge);
  }
  return x;
}

// encode() of every feature's values, as float and as double columns, whole and over a part
// [begin, end) that starts and ends inside blocks, on 1 and 2 threads, against code().
void expectEncodeAsCode(const FeatureQuantiser& q, std::vector<std::vector<float>> values)
{
  const std::size_t F = values.size();
  std::size_t n = 0;
  for (const auto& v : values)
  {
    n = std::max(n, v.size());
  }
  n = std::max<std::size_t>(n, 2100); // more than two blocks
  std::vector<std::vector<double>> wide(F);
  for (std::size_t f = 0; f < F; ++f)
  {
    const std::size_t own = values[f].size();
    for (std::size_t v = own; v < n; ++v)
    {
      values[f].push_back(values[f][(v * 7919) % own]);
    }
    wide[f].assign(values[f].begin(), values[f].end());
    // doubles between floats (they round to an edge or its neighbour) and beyond float's range
    for (std::size_t v = 0; v < n; v += 3)
    {
      wide[f][v] = static_cast<double>(values[f][v]) * (1.0 + (v % 2 ? 3e-8 : -3e-8));
    }
    wide[f][1] = 1e300;
    wide[f][4] = -1e300;
    wide[f][7] = 1e-300;
  }
  for (int asDouble = 0; asDouble < 2; ++asDouble)
  {
    std::vector<FeatureColumn> c(F);
    for (std::size_t f = 0; f < F; ++f)
    {
      if (asDouble)
        c[f].f64 = wide[f].data();
      else
        c[f].f32 = values[f].data();
    }
    for (int threads = 1; threads <= 2; ++threads)
    {
      const ScopedThreadCount scoped(threads);
      const std::size_t parts[2][2] = { { 0, n }, { 13, n - 5 } };
      for (const auto& part : parts)
      {
        const std::size_t begin = part[0], end = part[1];
        std::vector<std::uint8_t> codes((end - begin) * F, 0xAB);
        q.encode(c, begin, end, codes.data());
        for (std::size_t v = begin; v < end; ++v)
        {
          for (std::size_t f = 0; f < F; ++f)
          {
            ASSERT_EQ(codes[(v - begin) * F + f], q.code(static_cast<int>(f), c[f].at(v)))
              << q.names[f] << " value " << c[f].at(v) << " at voxel " << v << (asDouble ? " (double)" : " (float)")
              << ", " << threads << " threads, from voxel " << begin;
          }
        }
      }
    }
  }
}
} // namespace

TEST(FeatureQuantiser, EncodeEqualsCodeOnFittedFeatures)
{
  // the distributions of filter responses, fitted as the classifier does; 11 features, so that
  // the voxel rows are not a whole number of 8-byte words
  const std::size_t n = 70000;
  std::vector<std::vector<float>> x(11, std::vector<float>(n));
  for (std::size_t v = 0; v < n; ++v)
  {
    const double a = hashNormal(21, v), b = hashNormal(22, v);
    x[0][v] = static_cast<float>(a);                           // Gaussian around 0
    x[1][v] = static_cast<float>(1000.0 + 0.01 * a);           // narrow, far from 0
    x[2][v] = static_cast<float>(a > 0.8 ? a - 0.8 : 0.0);     // 79% exact zeros
    x[3][v] = static_cast<float>(std::exp(4.0 * a));           // log-normal
    x[4][v] = static_cast<float>(a * std::exp(1.5 * b));       // heavy symmetric tails
    x[5][v] = static_cast<float>(a / (std::fabs(b) + 1e-3));   // Cauchy-like
    x[6][v] = static_cast<float>(v % 7);                       // 6 edges
    x[7][v] = -2.5f;                                           // no edges
    x[8][v] = static_cast<float>(a * 1e-39);                   // denormals
    x[9][v] = static_cast<float>(a > 0.0 ? a * 1e37 : -1e-37 * a); // spans 77 decades
    x[10][v] = static_cast<float>(std::floor(a * 3.0) / 3.0 + 1e-4 * b); // clusters
  }
  std::vector<FeatureColumn> c(x.size());
  std::vector<std::string> names;
  for (std::size_t f = 0; f < x.size(); ++f)
  {
    c[f].f32 = x[f].data();
    names.push_back("f" + std::to_string(f));
  }
  const auto q = FeatureQuantiser::fit(c, names, n);
  EXPECT_EQ(q.edges[6].size(), 6u);
  EXPECT_TRUE(q.edges[7].empty());
  std::vector<std::vector<float>> values;
  for (std::size_t f = 0; f < x.size(); ++f)
  {
    values.push_back(adversarialValues(q.edges[f], 30 + f));
    values.back().insert(values.back().end(), x[f].begin(), x[f].begin() + 5000);
  }
  expectEncodeAsCode(q, values);
}

TEST(FeatureQuantiser, EncodeEqualsCodeOnHandMadeEdges)
{
  // edges no fit produces but a saved model could hold, each defeating one grid: most of them
  // closer than any cell of a span of 1e40, signed zeros and denormals as edges, a span that
  // overflows float, infinities, a single edge
  const float inf = std::numeric_limits<float>::infinity();
  const float tiny = std::numeric_limits<float>::denorm_min();
  std::vector<float> clustered;
  float x = 1.0f;
  for (int i = 0; i < 200; ++i)
  {
    clustered.push_back(x);
    x = std::nextafter(x, inf);
  }
  for (int i = 0; i < 55; ++i)
  {
    clustered.push_back(static_cast<float>((i % 2 ? 1.0 : -1.0) * std::pow(10.0, -20.0 + 40.0 * i / 54.0)));
  }
  std::sort(clustered.begin(), clustered.end());
  clustered.erase(std::unique(clustered.begin(), clustered.end()), clustered.end());
  // a logarithmic grid whose cell boundary falls between -0 and +0 if the two had different keys
  // (the first edge's key 3 * 2^22 below +0's, 2^22 per cell), a denormal edge between them
  const std::uint32_t belowZeroBits = 0x80BFFFFFu;
  float belowZero;
  std::memcpy(&belowZero, &belowZeroBits, sizeof belowZero);
  FeatureQuantiser q;
  q.edges = { clustered, { belowZero, -tiny, 0.0f, 1.0f, 3e38f },
    { -std::numeric_limits<float>::min(), -tiny, -0.0f, tiny, 3 * tiny, std::numeric_limits<float>::min(), 1.0f },
    { -tiny, 0.0f, 1e-3f },
    { -std::numeric_limits<float>::max(), -1.0f, 0.0f, 1.0f, std::numeric_limits<float>::max() },
    { -inf, 0.0f, inf },
    { 0.5f } };
  for (std::size_t f = 0; f < q.edges.size(); ++f)
  {
    ASSERT_TRUE(std::is_sorted(q.edges[f].begin(), q.edges[f].end()));
    ASSERT_LE(q.edges[f].size(), static_cast<std::size_t>(FeatureQuantiser::MaxEdges));
    q.names.push_back("edges" + std::to_string(f));
  }
  std::vector<std::vector<float>> values;
  for (std::size_t f = 0; f < q.edges.size(); ++f)
  {
    values.push_back(adversarialValues(q.edges[f], 50 + f));
  }
  expectEncodeAsCode(q, values);
  // encode() keeps its tables between calls: edges changed afterwards, in the quantiser or in a
  // copy, must be used (here each feature takes another's edges, and -0 becomes +0)
  FeatureQuantiser copy = q;
  std::rotate(copy.edges.begin(), copy.edges.begin() + 1, copy.edges.end());
  expectEncodeAsCode(copy, values);
  expectEncodeAsCode(q, values);
  q.edges[1][2] = 0.0f;
  expectEncodeAsCode(q, values);
}

TEST(FeatureQuantiser, NaNIsRefusedAtTheFirstVoxelThenFeature)
{
  // several NaNs in several blocks, of float and double columns: the first voxel wins, then the
  // first feature at that voxel, whatever the thread count or the part encoded
  const std::size_t n = 9000, F = 10;
  std::vector<std::vector<float>> x(F, std::vector<float>(n));
  std::vector<double> wide(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    for (std::size_t f = 0; f < F; ++f)
    {
      x[f][v] = static_cast<float>(hashNormal(40 + f, v));
    }
    wide[v] = hashNormal(60, v);
  }
  std::vector<FeatureColumn> c(F + 1);
  std::vector<std::string> names;
  for (std::size_t f = 0; f < F; ++f)
  {
    c[f].f32 = x[f].data();
    names.push_back("f" + std::to_string(f));
  }
  c[F].f64 = wide.data();
  names.push_back("wide");
  const auto q = FeatureQuantiser::fit(c, names, n);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  x[9][8999] = nan;
  x[2][6000] = -nan;
  x[7][4321] = nan;
  wide[4321] = std::numeric_limits<double>::quiet_NaN();
  x[8][4321] = nan;
  x[4][4322] = nan;
  std::vector<std::uint8_t> codes(n * (F + 1));
  for (int threads = 1; threads <= 2; ++threads)
  {
    const ScopedThreadCount scoped(threads);
    std::string error = errorOf([&] { q.encode(c, 0, n, codes.data()); });
    EXPECT_NE(error.find("'f7' is NaN at voxel 4321."), std::string::npos) << error;
    error = errorOf([&] { q.encode(c, 4322, n, codes.data()); });
    EXPECT_NE(error.find("'f4' is NaN at voxel 4322."), std::string::npos) << error;
    error = errorOf([&] { q.encode(c, 6001, n, codes.data()); });
    EXPECT_NE(error.find("'f9' is NaN at voxel 8999."), std::string::npos) << error;
    x[7][4321] = x[8][4321] = 0.5f;
    error = errorOf([&] { q.encode(c, 0, n, codes.data()); });
    EXPECT_NE(error.find("'wide' is NaN at voxel 4321."), std::string::npos) << error;
    EXPECT_EQ(errorOf([&] { q.encode(c, 0, 4321, codes.data()); }), "");
    x[7][4321] = x[8][4321] = nan;
  }
}

TEST(Forest, SeparableDataIsLearnedPerfectly)
{
  // class = which of 3 intervals feature 0 falls in; 4 noise features
  Problem p = gaussianProblem(6000, 5, 3, 0, 0.0, 11);
  for (std::size_t v = 0; v < p.n; ++v)
  {
    const float x = p.columns[0][v];
    p.truth[v] = x < -0.5f ? 1 : (x < 0.7f ? 2 : 3);
  }
  p.quantise();
  const auto seeds = p.seeds(10);
  ForestParameters params;
  params.numberOfTrees = 20;
  const ForestModel model = trainOn(p, seeds, params);
  const Prediction r = predictAll(model, p);
  // thresholds lie on bin edges, so voxels within a bin of a class boundary may go either way;
  // all others are right
  std::size_t wrong = 0;
  for (std::size_t v = 0; v < p.n; ++v)
  {
    wrong += r.label[v] != p.truth[v];
  }
  EXPECT_EQ(accuracy(r, p, seeds, true), 1.0);
  EXPECT_LE(wrong, 2 * p.n / 256) << "errors beyond the quantisation of the two boundaries";
  // an out-of-bag seed can sit in a gap of its tree's bootstrap sample, where the threshold is
  // placed mid-gap; measured 0.988
  EXPECT_GT(model.oobAccuracy, 0.98);
}

TEST(Forest, ThresholdsSitInTheMiddleOfGapsBetweenSeeds)
{
  // two classes of seeds far apart on feature 0 (interior strokes): the voxels in between are
  // shared out evenly instead of all going to the class above the gap
  Problem p = gaussianProblem(20000, 1, 2, 0, 0.0, 13);
  for (std::size_t v = 0; v < p.n; ++v)
  {
    p.truth[v] = p.columns[0][v] < 0.0f ? 1 : 2;
  }
  p.quantise();
  std::vector<int> seeds(p.n, 0);
  for (std::size_t v = 0; v < p.n; v += 7)
  {
    const float x = p.columns[0][v];
    seeds[v] = x < -1.0f ? 1 : (x > 1.0f ? 2 : 0);
  }
  ForestParameters params;
  params.numberOfTrees = 10;
  const ForestModel model = trainOn(p, seeds, params);
  const Prediction r = predictAll(model, p);
  std::size_t between = 0, first = 0;
  for (std::size_t v = 0; v < p.n; ++v)
  {
    const float x = p.columns[0][v];
    if (x > -1.0f && x < 1.0f)
    {
      ++between;
      first += r.label[v] == 1;
    }
  }
  const double share = static_cast<double>(first) / static_cast<double>(between);
  EXPECT_NEAR(share, 0.5, 0.1) << "share of the gap's voxels given to the class below it";
}

TEST(Forest, ThresholdsSitAtTheMidpointOfValuesNotOfVoxelRanks)
{
  // a rare bright class (5 % of the voxels, values 0.6-1) in a background (0-0.4), seeded only
  // in their interiors (below 0.2 and above 0.8): a threshold at the middle quantile code of the
  // gap would lie near 0.3, inside the background's values, and give it a quarter of them; the
  // midpoint of the values (0.5) separates the two classes
  Problem p = gaussianProblem(40000, 1, 2, 0, 0.0, 17);
  Rng rng(5, 0);
  std::vector<int> seeds(p.n, 0);
  for (std::size_t v = 0; v < p.n; ++v)
  {
    const bool bright = v % 20 == 0;
    const double u = rng.uniform();
    p.columns[0][v] = static_cast<float>(bright ? 0.6 + 0.4 * u : 0.4 * u);
    p.truth[v] = bright ? 2 : 1;
    if (v % 5 == 0 || bright)
    {
      seeds[v] = p.columns[0][v] < 0.2f ? 1 : (p.columns[0][v] > 0.8f ? 2 : 0);
    }
  }
  p.quantise();
  ForestParameters params;
  params.numberOfTrees = 10;
  const ForestModel model = trainOn(p, seeds, params);
  const Prediction r = predictAll(model, p);
  std::size_t wrong = 0;
  for (std::size_t v = 0; v < p.n; ++v)
  {
    wrong += r.label[v] != p.truth[v];
  }
  // only the one bin that straddles the empty range between the classes (0.4-0.6, it holds the
  // background's top values) may go either way: at most 1/256 of the voxels, where a
  // middle-code threshold gave about a quarter of the background (9,500 voxels) to the bright class
  EXPECT_LE(wrong, p.n / 256) << "voxels between the seeds given to the wrong side of the value midpoint";
}

TEST(Forest, ImportanceRanksTheInformativeFeatureFirst)
{
  // only feature 3 carries the class
  Problem p = gaussianProblem(8000, 8, 2, 0, 0.0, 21);
  for (std::size_t v = 0; v < p.n; ++v)
  {
    p.columns[3][v] += p.truth[v] == 2 ? 1.5f : 0.0f;
  }
  p.quantise();
  ForestParameters params;
  params.numberOfTrees = 30;
  const ForestModel model = trainOn(p, p.seeds(3), params);
  const auto best = std::max_element(model.importance.begin(), model.importance.end()) - model.importance.begin();
  EXPECT_EQ(best, 3);
  double sum = 0.0;
  for (double v : model.importance)
  {
    EXPECT_GE(v, 0.0);
    sum += v;
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  // noise features still get splits at full depth, but much less than the informative one
  for (int f = 0; f < p.F; ++f)
  {
    if (f != 3)
    {
      EXPECT_LT(model.importance[static_cast<std::size_t>(f)], 0.5 * model.importance[3]);
    }
  }
}

TEST(Forest, FeaturesPerSplitPerTree)
{
  EXPECT_EQ(featuresPerSplitOfTree(0, 122, 0), 11); // floor(sqrt(F))
  EXPECT_EQ(featuresPerSplitOfTree(0, 122, 1), 11);
  EXPECT_EQ(featuresPerSplitOfTree(7, 122, 3), 7);
  EXPECT_EQ(featuresPerSplitOfTree(500, 122, 3), 122);
  EXPECT_EQ(featuresPerSplitOfTree(MixedFeaturesPerSplit, 122, 0), 2);
  EXPECT_EQ(featuresPerSplitOfTree(MixedFeaturesPerSplit, 122, 1), 30);
  EXPECT_EQ(featuresPerSplitOfTree(MixedFeaturesPerSplit, 122, 4), 2);
  EXPECT_EQ(featuresPerSplitOfTree(MixedFeaturesPerSplit, 5, 1), 2);
  EXPECT_EQ(featuresPerSplitOfTree(MixedFeaturesPerSplit, 1, 0), 1);
  EXPECT_EQ(featuresPerSplitOfTree(MixedFeaturesPerSplit, 1, 1), 1);
}

TEST(Forest, MixedDrawGrowsTheTreesOfBothDraws)
{
  // Tree t draws its bootstrap and features from its own streams, so in the mixed forest the
  // even trees are those of a forest drawing 2 features per split and the odd trees those of one
  // drawing F/4 (here 10), node for node.
  Problem p = gaussianProblem(3000, 40, 3, 3, 0.8, 5);
  ForestParameters params;
  params.numberOfTrees = 6;
  params.featuresPerSplit = MixedFeaturesPerSplit;
  const ForestModel mixed = trainOn(p, p.seeds(4), params);
  params.featuresPerSplit = 2;
  const ForestModel few = trainOn(p, p.seeds(4), params);
  params.featuresPerSplit = 10;
  const ForestModel many = trainOn(p, p.seeds(4), params);
  auto tree = [](const ForestModel& m, int t) {
    std::vector<std::pair<int, int>> nodes;
    for (std::uint32_t k = m.treeBegin[t]; k < m.treeBegin[t + 1]; ++k)
    {
      nodes.emplace_back(static_cast<int>(m.nodes[k].feature), m.nodes[k].leaf ? -1 : static_cast<int>(m.nodes[k].threshold));
    }
    return nodes;
  };
  for (int t = 0; t < params.numberOfTrees; ++t)
  {
    EXPECT_EQ(tree(mixed, t), tree(t % 2 == 0 ? few : many, t)) << "tree " << t;
    EXPECT_NE(tree(few, t), tree(many, t)) << "tree " << t << ": the two draws must grow different trees here";
  }
}

namespace
{
// `trees` trees of default parameters on the seeds of every 7th voxel
ForestModel trainTrees(const Problem& p, int trees)
{
  ForestParameters params;
  params.numberOfTrees = trees;
  return trainOn(p, p.seeds(7), params);
}
} // namespace

TEST(Forest, ProbabilitiesAreDistributionsAndSummariesAgree)
{
  const Problem p = gaussianProblem(20000, 12, 4, 4, 1.2, 31);
  const ForestModel model = trainTrees(p, 25);
  const Prediction r = predictAll(model, p);
  for (std::size_t v = 0; v < p.n; ++v)
  {
    float sum = 0.0f, p1 = -1.0f, p2 = -1.0f;
    int best = 0;
    for (int c = 0; c < p.L; ++c)
    {
      const float q = r.probability[static_cast<std::size_t>(c)][v];
      ASSERT_GE(q, 0.0f);
      ASSERT_LE(q, 1.0f);
      sum += q;
      if (q > p1)
      {
        p2 = p1;
        p1 = q;
        best = c;
      }
      else if (q > p2)
      {
        p2 = q;
      }
    }
    ASSERT_NEAR(sum, 1.0f, 1e-5f) << "voxel " << v;
    ASSERT_EQ(r.label[v], best + 1);
    ASSERT_EQ(r.confidence[v], p1);
    ASSERT_FLOAT_EQ(r.uncertainty[v], 1.0f - (p1 - p2));
    ASSERT_GE(r.uncertainty[v], 0.0f);
    ASSERT_LE(r.uncertainty[v], 1.0f);
  }
  // the blocked lock-step predictor gives exactly what a plain walk of each tree gives
  for (std::size_t v = 0; v < p.n; v += 37)
  {
    const auto one = predictOne(model, p.codes.data() + v * static_cast<std::size_t>(p.F));
    for (int c = 0; c < p.L; ++c)
    {
      ASSERT_EQ(one[static_cast<std::size_t>(c)], r.probability[static_cast<std::size_t>(c)][v]);
    }
  }
}

// 8-bit outputs (ProbabilityPrecision 8-bit): each byte is round(255 p) of the float value, and
// the label, taken from the floats before rounding, is the float prediction's. Near-ties are
// where a label taken from the bytes would differ: this problem's overlapping classes have many.
TEST(Forest, ByteOutputsAreTheRoundedFloatsAndTheLabelIsTheFloatArgmax)
{
  const Problem p = gaussianProblem(20000, 12, 4, 4, 0.6, 37);
  const ForestModel model = trainTrees(p, 25);
  const Prediction floats = predictAll(model, p);
  std::vector<std::vector<std::uint8_t>> bytes(static_cast<std::size_t>(p.L), std::vector<std::uint8_t>(p.n));
  std::vector<std::uint8_t> confidence(p.n), uncertainty(p.n);
  std::vector<int> label(p.n);
  PredictionOutput out;
  for (auto& b : bytes)
  {
    out.probabilityBytes.push_back(b.data());
  }
  out.label = label.data();
  out.confidenceBytes = confidence.data();
  out.uncertaintyBytes = uncertainty.data();
  predict(model, p.codes.data(), p.n, out);
  std::size_t tiedBytes = 0; // voxels whose two largest bytes are equal
  for (std::size_t v = 0; v < p.n; ++v)
  {
    ASSERT_EQ(label[v], floats.label[v]) << "voxel " << v;
    std::uint8_t b1 = 0, b2 = 0;
    for (int c = 0; c < p.L; ++c)
    {
      const float q = floats.probability[static_cast<std::size_t>(c)][v];
      const std::uint8_t b = bytes[static_cast<std::size_t>(c)][v];
      ASSERT_EQ(b, static_cast<std::uint8_t>(std::lrint(q * 255.0f))) << "voxel " << v << " class " << c;
      ASSERT_LE(std::fabs(sparsevr::probabilityOfByte(b) - q), 0.5f / 255.0f + 1e-7f);
      b2 = std::max(b2, std::min(b1, b));
      b1 = std::max(b1, b);
    }
    tiedBytes += b1 == b2 ? 1 : 0;
    ASSERT_EQ(confidence[v], static_cast<std::uint8_t>(std::lrint(floats.confidence[v] * 255.0f)));
    ASSERT_EQ(uncertainty[v], static_cast<std::uint8_t>(std::lrint(floats.uncertainty[v] * 255.0f)));
  }
  // the case the label must not be taken from the bytes: it is present in this problem
  EXPECT_GT(tiedBytes, 0u);
}

// A forest built by hand, of shapes training rarely grows: every tree has a spine of splits to
// depth `depth` (its side drawn at each level) whose other children split on with probability
// `branching`; tree 0 is a single leaf. Leaf distributions are arbitrary positive floats, so
// the order of the additions shows in the last bits.
namespace
{
ForestModel handBuiltForest(int F, int L, int trees, int depth, double branching, std::uint64_t seed)
{
  ForestModel model;
  model.numberOfClasses = L;
  for (int f = 0; f < F; ++f)
  {
    model.quantiser.names.push_back("feature" + std::to_string(f));
  }
  Rng rng(seed, 7);
  model.treeBegin.push_back(0);
  for (int t = 0; t < trees; ++t)
  {
    std::vector<FlatNode> nodes(1);
    int deepest = 0;
    // (node, depth, on the spine)
    std::vector<std::tuple<std::uint32_t, int, bool>> open{ { 0u, 0, t > 0 } };
    while (!open.empty())
    {
      const auto [k, d, spine] = open.back();
      open.pop_back();
      deepest = std::max(deepest, d);
      const bool split = d < depth && (spine || rng.uniform() < branching);
      if (!split)
      {
        nodes[k] = FlatNode{ 0, 255, 1, k };
        continue;
      }
      const std::uint32_t child = static_cast<std::uint32_t>(nodes.size());
      nodes[k] = FlatNode{ static_cast<std::uint16_t>(rng.below(static_cast<std::uint64_t>(F))),
        static_cast<std::uint8_t>(rng.below(255)), 0, child };
      nodes.resize(nodes.size() + 2);
      const bool spineRight = rng.uniform() < 0.5;
      open.emplace_back(child, d + 1, spine && !spineRight);
      open.emplace_back(child + 1, d + 1, spine && spineRight);
    }
    for (std::uint32_t k = 0; k < nodes.size(); ++k)
    {
      model.nodes.push_back(nodes[k]);
      model.leafValue.push_back(static_cast<std::uint32_t>(model.leafValues.size()));
      if (nodes[k].leaf)
      {
        for (int c = 0; c < L; ++c)
        {
          model.leafValues.push_back(static_cast<float>(rng.uniform() * (c + 1)));
        }
      }
    }
    model.treeBegin.push_back(static_cast<std::uint32_t>(model.nodes.size()));
    model.treeDepth.push_back(static_cast<std::uint16_t>(deepest));
  }
  return model;
}
} // namespace

TEST(Forest, PredictorMatchesThePlainWalkOnAnyForestShape)
{
  // The predictor walks its own copy of the nodes, eight voxels in lock-step, on codes repacked
  // in rows of F rounded up to 16 bytes (compiled per stride up to 256 features, at run time
  // beyond), adds leaves padded to 4 or 8 classes (any number beyond) and learns from each
  // group of eight voxels how many steps the next may take untested. Every feature count,
  // class count, depth and voxel count here must give predictOne's bits: 1 class, 9 and 12
  // classes, 16 / 17 / 256 / 300 features, trees 1 to 40 deep, voxel counts that are not a
  // multiple of 8 nor of the block.
  struct Case
  {
    int F, L, trees, depth;
    double branching;
    std::size_t n;
  };
  const std::vector<Case> cases = { { 1, 1, 3, 4, 0.5, 1 }, { 3, 2, 5, 40, 0.1, 9 }, { 16, 4, 12, 6, 0.9, 2049 },
    { 17, 5, 12, 25, 0.3, 4103 }, { 75, 6, 20, 16, 0.6, 70001 }, { 50, 8, 8, 12, 0.5, 1023 },
    { 256, 9, 6, 30, 0.2, 3001 }, { 300, 12, 6, 20, 0.4, 2500 }, { 40, 3, 30, 3, 1.0, 777 } };
  for (const Case& c : cases)
  {
    const ForestModel model = handBuiltForest(c.F, c.L, c.trees, c.depth, c.branching, 1000u + static_cast<std::uint64_t>(c.F));
    const std::size_t F = static_cast<std::size_t>(c.F);
    std::vector<std::uint8_t> codes(c.n * F);
    for (std::size_t v = 0; v < c.n; ++v)
    {
      for (std::size_t f = 0; f < F; ++f)
      {
        // runs of equal rows (the voxels of a run take one path, so the untested steps are
        // learnt) of 1 to 64 voxels, between which paths change
        const std::size_t run = v / (1 + (v / 64) % 64);
        codes[v * F + f] = static_cast<std::uint8_t>(hashUniform(c.F * 31u + f, (v / 64) * 4096 + run % 4096) * 256.0);
      }
    }
    for (int threads : { 1, 2 })
    {
      ScopedThreadCount scoped(threads);
      const Prediction r = predictCodes(model, codes.data(), c.n);
      for (std::size_t v = 0; v < c.n; ++v)
      {
        const auto one = predictOne(model, codes.data() + v * F);
        for (int k = 0; k < c.L; ++k)
        {
          ASSERT_EQ(one[static_cast<std::size_t>(k)], r.probability[static_cast<std::size_t>(k)][v])
            << c.F << " features, " << c.L << " classes, depth " << c.depth << ", " << threads << " threads: voxel " << v << " of " << c.n
            << ", class " << k;
        }
        ASSERT_EQ(r.confidence[v], *std::max_element(one.begin(), one.end()));
      }
    }
  }
}

TEST(Forest, PiecesPredictExactlyAsTheWholeVolume)
{
  // The block size and stages follow the voxel count and thread count; a streamed piece (any
  // offset, any length, one voxel included) must still give the whole volume's bits.
  const Problem p = gaussianProblem(70001, 8, 3, 3, 1.0, 43);
  ForestParameters params;
  params.numberOfTrees = 12;
  const ForestModel model = trainOn(p, p.seeds(7), params);
  const Prediction whole = predictAll(model, p);
  const std::size_t F = static_cast<std::size_t>(p.F);
  for (int threads : { 1, 2 })
  {
    ScopedThreadCount scoped(threads);
    for (const auto& piece : std::vector<std::pair<std::size_t, std::size_t>>{ { 0, 1 }, { 5, 7 }, { 13, 4099 }, { 4112, 65889 } })
    {
      const std::size_t begin = piece.first, count = piece.second;
      const Prediction r = predictCodes(model, p.codes.data() + begin * F, count);
      for (std::size_t v = 0; v < count; ++v)
      {
        ASSERT_EQ(r.label[v], whole.label[begin + v]) << "piece at " << begin << ", voxel " << v;
        ASSERT_EQ(r.confidence[v], whole.confidence[begin + v]) << "piece at " << begin << ", voxel " << v;
        ASSERT_EQ(r.uncertainty[v], whole.uncertainty[begin + v]) << "piece at " << begin << ", voxel " << v;
        for (int c = 0; c < p.L; ++c)
        {
          ASSERT_EQ(r.probability[static_cast<std::size_t>(c)][v], whole.probability[static_cast<std::size_t>(c)][begin + v]);
        }
      }
    }
  }
}

TEST(Forest, IdenticalForAnyThreadCount)
{
  const Problem p = gaussianProblem(30000, 10, 3, 3, 1.0, 41);
  const auto seeds = p.seeds(5);
  ForestParameters params;
  params.numberOfTrees = 16;
  params.balanceClasses = true;
  ForestModel one, two;
  Prediction r1, r2;
  {
    ScopedThreadCount threads(1);
    one = trainOn(p, seeds, params);
    r1 = predictAll(one, p);
  }
  {
    ScopedThreadCount threads(2);
    two = trainOn(p, seeds, params);
    r2 = predictAll(two, p);
  }
  ASSERT_EQ(one.nodes.size(), two.nodes.size());
  for (std::size_t k = 0; k < one.nodes.size(); ++k)
  {
    ASSERT_EQ(one.nodes[k].feature, two.nodes[k].feature);
    ASSERT_EQ(one.nodes[k].threshold, two.nodes[k].threshold);
    ASSERT_EQ(one.nodes[k].child, two.nodes[k].child);
  }
  EXPECT_EQ(one.leafValues, two.leafValues);
  EXPECT_EQ(one.importance, two.importance);
  EXPECT_EQ(one.oobAccuracy, two.oobAccuracy);
  EXPECT_EQ(r1.probability, r2.probability);
  EXPECT_EQ(r1.label, r2.label);
  // and another seed gives another forest
  params.seed = 1;
  const ForestModel other = trainOn(p, seeds, params);
  EXPECT_NE(other.leafValues, one.leafValues);
}

TEST(Forest, OutOfBagAccuracyEstimatesHeldOutAccuracy)
{
  // overlapping classes: accuracy well below 1, so the estimate has something to estimate
  const Problem p = gaussianProblem(60000, 10, 3, 3, 1.0, 51);
  const auto seeds = p.seeds(7);
  ForestParameters params;
  params.numberOfTrees = 60;
  params.minSamplesLeaf = 3;
  const ForestModel model = trainOn(p, seeds, params);
  const Prediction r = predictAll(model, p);
  const double heldOut = accuracy(r, p, seeds, false);
  EXPECT_GT(heldOut, 0.6);
  EXPECT_LT(heldOut, 0.95);
  EXPECT_NEAR(model.oobAccuracy, heldOut, 0.02) << "held-out " << heldOut;
}

TEST(Forest, AutomaticSizeStopsWhenOutOfBagAccuracyAndLabelsSettle)
{
  const Problem p = gaussianProblem(20000, 10, 3, 3, 1.0, 61);
  ForestParameters params;
  params.numberOfTrees = 0;
  params.batchTrees = 5;
  params.maxTrees = 200;
  params.oobTolerance = 0.002;
  params.probeTolerance = 0.02;
  const ForestModel model = trainOn(p, p.seeds(5), params);
  ASSERT_GE(model.oobCurve.size(), 2u);
  ASSERT_EQ(model.probeChangeCurve.size(), model.oobCurve.size());
  EXPECT_EQ(model.numberOfTrees() % 5, 0);
  EXPECT_LT(model.numberOfTrees(), 200);
  EXPECT_EQ(static_cast<std::size_t>(model.numberOfTrees()), 5 * model.oobCurve.size());
  const std::size_t last = model.oobCurve.size() - 1;
  EXPECT_LT(model.oobCurve[last] - model.oobCurve[last - 1], 0.002);
  EXPECT_LT(model.probeChangeCurve[last], 0.02);
  for (std::size_t b = 1; b < last; ++b)
  {
    EXPECT_TRUE(model.oobCurve[b] - model.oobCurve[b - 1] >= 0.002 || model.probeChangeCurve[b] >= 0.02)
      << "both rules held at batch " << b << ", so it should have stopped there";
  }
  EXPECT_EQ(model.probeChangeCurve[0], 1.0) << "every probe gets its first class";
  EXPECT_EQ(model.oobAccuracy, model.oobCurve[last]);
}

TEST(Forest, AutomaticSizeWaitsForTheVoxelsBetweenStrokes)
{
  // Classes overlap (separation 0.6), but the seeds are only voxels far from the class boundary,
  // as eroded strokes are: their out-of-bag accuracy levels off at once, while the voxels
  // between them keep changing class as trees are added.
  const Problem p = gaussianProblem(40000, 6, 2, 2, 0.6, 67);
  std::vector<int> seeds(p.n, 0);
  for (std::size_t v = 0; v < p.n; v += 3)
  {
    const float margin = p.columns[static_cast<std::size_t>(p.truth[v] - 1)][v] -
      p.columns[static_cast<std::size_t>(2 - p.truth[v])][v];
    if (margin > 1.5f)
    {
      seeds[v] = p.truth[v];
    }
  }
  ForestParameters params;
  params.numberOfTrees = 0;
  params.probeTolerance = 1.0; // the out-of-bag rule alone
  const ForestModel oobOnly = trainOn(p, seeds, params);
  params.probeTolerance = 0.02;
  const ForestModel settled = trainOn(p, seeds, params);
  params.numberOfTrees = 200;
  const ForestModel large = trainOn(p, seeds, params);
  EXPECT_GT(oobOnly.oobAccuracy, 0.99) << "the seeds should be easy";
  EXPECT_GT(settled.numberOfTrees(), oobOnly.numberOfTrees());
  // the settled forest labels the unlabeled voxels more like a large forest does
  const Prediction a = predictAll(oobOnly, p), b = predictAll(settled, p), c = predictAll(large, p);
  std::size_t agreeOobOnly = 0, agreeSettled = 0, unlabeled = 0;
  for (std::size_t v = 0; v < p.n; ++v)
  {
    if (seeds[v] == 0)
    {
      ++unlabeled;
      agreeOobOnly += a.label[v] == c.label[v];
      agreeSettled += b.label[v] == c.label[v];
    }
  }
  EXPECT_GT(agreeSettled, agreeOobOnly);
  std::printf("trees: OOB rule alone %d, with settled labels %d; agreement with 200 trees %.4f -> %.4f\n",
    oobOnly.numberOfTrees(), settled.numberOfTrees(), static_cast<double>(agreeOobOnly) / unlabeled,
    static_cast<double>(agreeSettled) / unlabeled);
}

TEST(Forest, DepthAndLeafLimitsHold)
{
  const Problem p = gaussianProblem(20000, 10, 3, 3, 0.8, 71);
  const auto seeds = p.seeds(2);
  ForestParameters params;
  params.numberOfTrees = 8;
  params.maxDepth = 6;
  const ForestModel shallow = trainOn(p, seeds, params);
  for (auto d : shallow.treeDepth)
  {
    EXPECT_LE(d, 6);
  }
  EXPECT_LE(shallow.numberOfLeaves(), 8u * 64u);
  params.maxDepth = 0;
  params.minSamplesLeaf = 50;
  const ForestModel coarse = trainOn(p, seeds, params);
  // each leaf holds at least 50 distinct in-bag seeds of the ~6300 a tree draws
  EXPECT_LE(coarse.numberOfLeaves(), 8u * 6400u / 50u);
  params.minSamplesLeaf = 1;
  const ForestModel full = trainOn(p, seeds, params);
  EXPECT_GT(full.numberOfLeaves(), 4 * coarse.numberOfLeaves());
}

TEST(Forest, BalancingRaisesTheRareClassRecall)
{
  // class 2 is rare among the seeds (1 in 20) and overlaps class 1
  Problem p = gaussianProblem(40000, 6, 2, 1, 0.0, 81);
  std::vector<int> seeds(p.n, 0);
  for (std::size_t v = 0; v < p.n; ++v)
  {
    p.truth[v] = v % 2 ? 2 : 1;
    p.columns[0][v] += p.truth[v] == 2 ? 1.0f : 0.0f;
    if (v % 4 == 0 || v % 40 == 1)
    {
      seeds[v] = p.truth[v];
    }
  }
  p.quantise();
  auto recall = [&](bool balance) {
    ForestParameters params;
    params.numberOfTrees = 30;
    params.minSamplesLeaf = 20;
    params.balanceClasses = balance;
    const Prediction r = predictAll(trainOn(p, seeds, params), p);
    std::size_t rare = 0, found = 0;
    for (std::size_t v = 0; v < p.n; ++v)
    {
      if (p.truth[v] == 2)
      {
        ++rare;
        found += r.label[v] == 2;
      }
    }
    return static_cast<double>(found) / static_cast<double>(rare);
  };
  const double plain = recall(false), balanced = recall(true);
  EXPECT_GT(balanced, plain + 0.3) << "plain " << plain << ", balanced " << balanced;
}

TEST(Forest, SavedModelGivesIdenticalProbabilities)
{
  const Problem p = gaussianProblem(10000, 9, 3, 3, 1.0, 91);
  ForestParameters params;
  params.numberOfTrees = 12;
  ForestModel model = trainOn(p, p.seeds(4), params);
  model.classNames = { "background", "a b", "c" };
  const std::string file = testing::TempDir() + "forest-roundtrip.svrf";
  saveModel(model, file);
  const ForestModel loaded = loadModel(file);
  EXPECT_EQ(loaded.quantiser.names, model.quantiser.names);
  EXPECT_EQ(loaded.quantiser.edges, model.quantiser.edges);
  EXPECT_EQ(loaded.classNames, model.classNames);
  EXPECT_EQ(loaded.importance, model.importance);
  EXPECT_EQ(loaded.oobAccuracy, model.oobAccuracy);
  EXPECT_EQ(loaded.parameters.numberOfTrees, 12);
  const Prediction a = predictAll(model, p), b = predictAll(loaded, p);
  EXPECT_EQ(a.probability, b.probability);
  EXPECT_EQ(a.label, b.label);

  // a truncated file and a foreign file are refused, not crashed on
  std::ifstream in(file, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t cut : { std::size_t(10), bytes.size() / 2, bytes.size() - 1 })
  {
    std::ofstream(file, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(cut));
    EXPECT_NE(errorOf([&] { loadModel(file); }).find("not a valid SparseVR forest"), std::string::npos) << cut;
  }
  std::ofstream(file, std::ios::trunc) << "# vtk DataFile Version 3.0\n";
  EXPECT_NE(errorOf([&] { loadModel(file); }).find("not a valid SparseVR forest"), std::string::npos);
  // a corrupted child index is caught
  std::string corrupt = bytes;
  for (std::size_t k = bytes.size() / 2; k < bytes.size() / 2 + 64; ++k)
  {
    corrupt[k] = static_cast<char>(0xFF);
  }
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(corrupt.data(), static_cast<std::streamsize>(corrupt.size()));
  EXPECT_NE(errorOf([&] { loadModel(file); }), "");
  EXPECT_NE(errorOf([&] { loadModel(file + ".missing"); }).find("Cannot open"), std::string::npos);
  std::remove(file.c_str());
}

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), bit by bit: an independent check of the
// checksum the model file carries.
std::uint32_t crc32Bitwise(const std::string& bytes)
{
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char byte : bytes)
  {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit)
    {
      crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
  }
  return ~crc;
}

// The format of version 2: the header, the payload's length, the payload, and the CRC-32 of all
// that before it (README, "Forest Classifier"). Every single-bit flip, every truncation and an
// appended byte are refused naming the file; a version-1 file (no checksum) is refused with what
// to do. Before the checksum, 298 of 400 random byte flips of a forest's file loaded.
TEST(Forest, DamagedModelFilesAreRefused)
{
  EXPECT_EQ(crc32Bitwise("123456789"), 0xCBF43926u); // the standard check value
  const Problem p = gaussianProblem(3000, 4, 3, 2, 1.0, 17);
  ForestParameters params;
  params.numberOfTrees = 3;
  ForestModel model = trainOn(p, p.seeds(5), params);
  model.classNames = { "background", "a", "b" };
  const std::string bytes = modelBytes(model);
  ASSERT_GT(bytes.size(), 36u);
  const auto u32At = [&](std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  std::uint64_t payload = 0;
  std::memcpy(&payload, bytes.data() + 20, 8);
  EXPECT_EQ(u32At(16), 2u);
  EXPECT_EQ(payload + 32, bytes.size());
  EXPECT_EQ(u32At(bytes.size() - 4), crc32Bitwise(bytes.substr(0, bytes.size() - 4)));

  const std::string origin = "flipped.svrf";
  std::size_t checksums = 0;
  for (std::size_t k = 0; k < bytes.size(); ++k)
  {
    std::string flipped = bytes;
    flipped[k] = static_cast<char>(flipped[k] ^ (1 << (k % 8)));
    const std::string e = errorOf([&] { modelFromBytes(flipped, origin); });
    ASSERT_NE(e.find("'flipped.svrf'"), std::string::npos) << "byte " << k << " of " << bytes.size() << ": " << e;
    checksums += e.find("checksum") != std::string::npos;
  }
  // every flip after the header's length field is caught by the checksum itself
  EXPECT_GE(checksums, bytes.size() - 28);
  for (std::size_t cut = 0; cut < bytes.size(); ++cut)
  {
    ASSERT_NE(errorOf([&] { modelFromBytes(bytes.substr(0, cut), origin); }).find("'flipped.svrf'"),
      std::string::npos) << cut;
  }
  const std::string appended = errorOf([&] { modelFromBytes(bytes + "x", origin); });
  EXPECT_NE(appended.find("1 byte after the model"), std::string::npos) << appended;
  const std::string truncated = errorOf([&] { modelFromBytes(bytes.substr(0, bytes.size() - 9), origin); });
  EXPECT_NE(truncated.find("truncated"), std::string::npos) << truncated;
  EXPECT_EQ(errorOf([&] { modelFromBytes(bytes, origin); }), "");

  // and from a file: the header is checked before the rest is read, the checksum after
  const std::string file = testing::TempDir() + "forest-damaged.svrf";
  std::string flipped = bytes;
  flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 0x10);
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(flipped.data(), static_cast<std::streamsize>(flipped.size()));
  const std::string damaged = errorOf([&] { loadModel(file); });
  EXPECT_NE(damaged.find("'" + file + "' is not a valid SparseVR forest model (its CRC-32 checksum does not match"),
    std::string::npos) << damaged;
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size() - 9));
  EXPECT_NE(errorOf([&] { loadModel(file); }).find("truncated"), std::string::npos);
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  EXPECT_EQ(errorOf([&] { loadModel(file); }), "");
  std::remove(file.c_str());

  // version 1 was this layout without the length and the checksum
  std::string v1 = bytes.substr(0, 16) + std::string("\x01\0\0\0", 4) + bytes.substr(28, bytes.size() - 32);
  const std::string old = errorOf([&] { modelFromBytes(v1, "old.svrf"); });
  EXPECT_NE(old.find("'old.svrf' is a SparseVR forest model of format version 1"), std::string::npos) << old;
  EXPECT_NE(old.find("Train the forest again"), std::string::npos) << old;
}

TEST(Forest, MismatchedFeaturesAreRefused)
{
  const Problem p = gaussianProblem(4000, 4, 2, 2, 1.0, 101);
  ForestParameters params;
  params.numberOfTrees = 4;
  const ForestModel model = trainOn(p, p.seeds(3), params);
  EXPECT_NO_THROW(model.checkFeatures(p.names));
  const std::string fewer = errorOf([&] { model.checkFeatures({ "feature0", "feature1", "feature2" }); });
  EXPECT_NE(fewer.find("trained on 4 features but the input offers 3"), std::string::npos) << fewer;
  EXPECT_NE(fewer.find("Missing (1): feature3"), std::string::npos) << fewer;
  const std::string renamed = errorOf([&] { model.checkFeatures({ "feature0", "feature1", "feature2", "other" }); });
  EXPECT_NE(renamed.find("Not in the model (1): other"), std::string::npos) << renamed;
  const std::string reordered = errorOf([&] { model.checkFeatures({ "feature1", "feature0", "feature2", "feature3" }); });
  EXPECT_NE(reordered.find("in another order"), std::string::npos) << reordered;
  // the quantiser refuses another number of columns too
  std::vector<FeatureColumn> three(3);
  for (int f = 0; f < 3; ++f)
  {
    three[static_cast<std::size_t>(f)].f32 = p.columns[static_cast<std::size_t>(f)].data();
  }
  std::vector<std::uint8_t> codes(p.n * 4);
  EXPECT_NE(errorOf([&] { model.quantiser.encode(three, 0, p.n, codes.data()); }).find("made for 4 features"), std::string::npos);
}

TEST(Forest, BadSeedsGiveClearErrors)
{
  const Problem p = gaussianProblem(3000, 4, 3, 3, 1.0, 111);
  std::vector<int> seeds(p.n, 0);
  EXPECT_NE(errorOf([&] { gatherSeeds(p.codes.data(), p.n, p.F, seeds.data()); }).find("labels no voxel"), std::string::npos);
  seeds[10] = 2;
  seeds[20] = 2;
  EXPECT_NE(errorOf([&] { gatherSeeds(p.codes.data(), p.n, p.F, seeds.data()); }).find("only one class (2, 2 voxels)"), std::string::npos);
  seeds[30] = -1;
  EXPECT_NE(errorOf([&] { gatherSeeds(p.codes.data(), p.n, p.F, seeds.data()); }).find("label -1 at voxel 30"), std::string::npos);
  seeds[30] = 256;
  EXPECT_NE(errorOf([&] { gatherSeeds(p.codes.data(), p.n, p.F, seeds.data()); }).find("label 256 at voxel 30"), std::string::npos);
}

// Two SeedSets alike: the same seeds (voxels, labels, per-class counts, codes) and probes.
void expectSameSeeds(const SeedSet& s, const SeedSet& expected)
{
  EXPECT_EQ(s.n, expected.n);
  EXPECT_EQ(s.voxels, expected.voxels);
  EXPECT_EQ(s.labels, expected.labels);
  EXPECT_EQ(s.perClass, expected.perClass);
  EXPECT_EQ(s.numberOfClasses, expected.numberOfClasses);
  EXPECT_EQ(s.codes, expected.codes);
  EXPECT_EQ(s.probeCount, expected.probeCount);
  EXPECT_EQ(s.probeRows, expected.probeRows);
}

// The Forest Classifier reads only the box the Seed Editor's strokes changed (LABELED_EXTENT): the
// seeds found there, in voxel order, with their codes and the probes over the whole volume, are
// those of the whole scan, and so are its errors (voxels counted over the whole layout).
TEST(Forest, SeedsInALabeledBoxAreTheWholeScans)
{
  const Extent layout(2, 21, 0, 14, 3, 19); // not at the origin
  const Problem p = gaussianProblem(layout.count(), 5, 3, 3, 1.5, 131);
  std::vector<int> seeds(p.n, 0);
  const Extent box(6, 15, 4, 9, 10, 12);
  for (int k = box.lo(2); k <= box.hi(2); ++k)
    for (int j = box.lo(1); j <= box.hi(1); ++j)
      for (int i = box.lo(0); i <= box.hi(0); i += 2)
      {
        seeds[layout.index(i, j, k)] = 1 + (i + j + k) % 3;
      }
  seeds[layout.index(box.hi(0), box.hi(1), box.hi(2))] = 3; // the box's last voxel
  const SeedSet whole = gatherSeeds(p.codes.data(), p.n, p.F, seeds.data(), 200);
  for (const Extent given : { box, Extent(0, 40, -5, 9, 10, 30), layout })
  {
    expectSameSeeds(gatherSeedsInBox(p.codes.data(), layout, given, p.F, seeds.data(), 200), whole);
  }
  EXPECT_NE(errorOf([&] { gatherSeedsInBox(p.codes.data(), layout, Extent(), p.F, seeds.data()); }).find("labels no voxel"),
    std::string::npos);
  const std::size_t bad = layout.index(box.lo(0), box.lo(1), box.lo(2));
  seeds[bad] = 256;
  EXPECT_NE(errorOf([&] { gatherSeedsInBox(p.codes.data(), layout, box, p.F, seeds.data()); })
              .find("label 256 at voxel " + std::to_string(bad)),
    std::string::npos);
}

TEST(Forest, SingleVoxelClassesAndUnseededClassesAreDocumentedBehaviour)
{
  // class 3 has one seed voxel, class 2 none: the forest trains; class 2 gets probability 0
  // everywhere and class 3 a small but valid share
  const Problem p = gaussianProblem(5000, 5, 3, 3, 2.0, 121);
  std::vector<int> seeds(p.n, 0);
  for (std::size_t v = 0; v < p.n; v += 3)
  {
    seeds[v] = 1; // v % 3 == 0 is class 1
  }
  seeds[2] = 3;
  const SeedSet s = gatherSeeds(p.codes.data(), p.n, p.F, seeds.data());
  ASSERT_EQ(s.numberOfClasses, 3);
  EXPECT_EQ(s.perClass, (std::vector<std::size_t>{ (p.n + 2) / 3, 0, 1 }));
  for (bool balance : { false, true })
  {
    ForestParameters params;
    params.numberOfTrees = 20;
    params.balanceClasses = balance;
    const ForestModel model = train(p.quantiser, s, params, {});
    const Prediction r = predictAll(model, p);
    float maxThird = 0.0f;
    for (std::size_t v = 0; v < p.n; ++v)
    {
      ASSERT_EQ(r.probability[1][v], 0.0f);
      ASSERT_NEAR(r.probability[0][v] + r.probability[2][v], 1.0f, 1e-5f);
      maxThird = std::max(maxThird, r.probability[2][v]);
    }
    // trees that drew the single seed give it a leaf of its own
    EXPECT_GT(maxThird, 0.3f);
    EXPECT_EQ(r.label[2], 3) << "the seed voxel itself";
  }
}

namespace
{
// asks to stop once `allowed` progress reports have been made
class StopAfter : public Progress
{
public:
  explicit StopAfter(int allowed)
    : Allowed(allowed)
  {
  }
  void report(double fraction) override
  {
    ++this->Reports;
    this->Last = fraction;
  }
  bool cancelRequested() override { return this->Reports > this->Allowed; }
  int Reports = 0;
  double Last = -1.0;

private:
  int Allowed;
};
} // namespace

TEST(Forest, ProgressIsReportedAndCancelStopsEveryStage)
{
  const Problem p = gaussianProblem(300000, 6, 3, 3, 1.0, 131);
  const auto seeds = p.seeds(11);
  const SeedSet s = gatherSeeds(p.codes.data(), p.n, p.F, seeds.data());
  ForestParameters params;
  params.numberOfTrees = 40;
  // uninterrupted: progress runs to 1
  StopAfter never(1 << 30);
  const ForestModel model = train(p.quantiser, s, params, {}, ProgressRange(&never));
  EXPECT_GT(never.Reports, 1);
  EXPECT_EQ(never.Last, 1.0);
  // interrupted after the first checkpoint of each stage
  StopAfter early(1);
  EXPECT_THROW(train(p.quantiser, s, params, {}, ProgressRange(&early)), Cancelled);
  EXPECT_LT(early.Last, 1.0);
  PredictionOutput out;
  std::vector<int> label(p.n);
  out.label = label.data();
  StopAfter predictEarly(0);
  EXPECT_THROW(predict(model, p.codes.data(), p.n, out, ProgressRange(&predictEarly)), Cancelled);
  EXPECT_LT(predictEarly.Last, 1.0) << "stopped at the first checkpoint, not after the last";
  StopAfter encodeEarly(0);
  std::vector<std::uint8_t> codes(p.n * static_cast<std::size_t>(p.F));
  EXPECT_THROW(p.quantiser.encode(p.featureColumns(), 0, p.n, codes.data(), ProgressRange(&encodeEarly)), Cancelled);
}

// A volume split over 2, 3 and 5 ranks (pieces sharing layers, some with ghost layers) gives rank
// 0 the seeds and probes of one process, every rank the bins of one process, and after the
// broadcast every rank the model one process trains.
TEST(DistributedForest, RanksReproduceTheSingleProcessForest)
{
  const Extent whole(0, 23, 0, 17, 0, 20);
  const Problem p = gaussianProblem(whole.count(), 6, 3, 3, 1.5, 11);
  std::vector<int> seeds = p.seeds(37, 5);
  seeds[whole.index(3, 4, 5)] = 0;
  const SeedSet expected = gatherSeeds(p.codes.data(), p.n, p.F, seeds.data(), 300);
  ForestParameters params;
  params.numberOfTrees = 0; // the automatic size uses the probes
  params.maxTrees = 30;
  const ForestModel model = train(p.quantiser, expected, params, { "a", "b", "c" });
  const Prediction reference = predictAll(model, p);
  for (int ranks : { 2, 3, 5 })
  {
    multirank::runRanks(ranks, [&](Communicator& comm) {
      const Extent piece = multirank::translatorPiece(whole, comm.rank(), ranks);
      const Extent data = multirank::translatorPiece(whole, comm.rank(), ranks, comm.rank() % 2);
      const PieceLayout layout = PieceLayout::gather(comm, whole, piece);
      std::vector<std::vector<float>> columns;
      std::vector<FeatureColumn> local;
      for (int f = 0; f < p.F; ++f)
      {
        columns.push_back(multirank::cropTo(p.columns[static_cast<std::size_t>(f)], whole, data));
      }
      for (const auto& c : columns)
      {
        FeatureColumn column;
        column.f32 = c.data();
        local.push_back(column);
      }
      const FeatureQuantiser q = fitAcrossRanks(local, p.names, data, layout, comm);
      EXPECT_EQ(q.edges, p.quantiser.edges);
      std::vector<std::uint8_t> codes(data.count() * static_cast<std::size_t>(p.F));
      q.encode(local, 0, data.count(), codes.data());
      const std::vector<int> localSeeds = multirank::cropTo(seeds, whole, data);
      const SeedSet s = gatherSeedsAcrossRanks(codes.data(), localSeeds.data(), data, layout, p.F, comm, 300);
      EXPECT_EQ(s.n, expected.n);
      EXPECT_EQ(s.perClass, expected.perClass);
      EXPECT_EQ(s.numberOfClasses, expected.numberOfClasses);
      ForestModel trained;
      if (comm.rank() == 0)
      {
        EXPECT_EQ(s.voxels, expected.voxels);
        EXPECT_EQ(s.codes, expected.codes);
        EXPECT_EQ(s.labels, expected.labels);
        EXPECT_EQ(s.probeCount, expected.probeCount);
        EXPECT_EQ(s.probeRows, expected.probeRows);
        trained = train(q, s, params, { "a", "b", "c" });
      }
      broadcastModel(trained, comm);
      EXPECT_EQ(trained.numberOfTrees(), model.numberOfTrees());
      EXPECT_EQ(trained.probeChangeCurve, model.probeChangeCurve);
      std::vector<int> label(data.count());
      PredictionOutput out;
      out.label = label.data();
      predict(trained, codes.data(), data.count(), out);
      EXPECT_EQ(label, multirank::cropTo(reference.label, whole, data)) << ranks << " ranks, rank " << comm.rank();
    });
  }
}

// A complete training sample gives the whole volume's bins and the SeedSet gatherSeeds gives.
void expectWholeVolumeTraining(const TrainingSample& sample, const FeatureQuantiser& q, const SeedSet& expected)
{
  ASSERT_TRUE(sample.complete());
  const FeatureQuantiser streamed = sample.quantiser();
  EXPECT_EQ(streamed.edges, q.edges);
  expectSameSeeds(sample.seeds(streamed), expected);
}

// The streamed classification on N ranks: every rank adds its part of each z-slab (the part
// VTK's extent translator gives it of that slab), and rank 0's sample, completed with the others'
// values, gives the bins and seeds of the whole volume; the other ranks' samples keep their own.
TEST(TrainingSample, PartsOnRanksCompleteTheSampleOnRankZero)
{
  const Extent whole(0, 23, 0, 17, 0, 20);
  Problem p = gaussianProblem(whole.count(), 4, 3, 3, 1.5, 29);
  const std::vector<FeatureColumn> columns = p.featureColumns();
  const std::size_t sampleSize = 1000;
  const FeatureQuantiser q = FeatureQuantiser::fit(columns, p.names, p.n, sampleSize);
  std::vector<std::uint8_t> codes(p.n * static_cast<std::size_t>(p.F));
  q.encode(columns, 0, p.n, codes.data());
  std::vector<int> seeds = p.seeds(41, 5);
  const SeedSet expected = gatherSeeds(codes.data(), p.n, p.F, seeds.data(), 300);
  for (int ranks : { 2, 3 })
  {
    multirank::runRanks(ranks, [&](Communicator& comm) {
      TrainingSample sample(seeds.data(), whole, p.names, sampleSize, 300);
      for (int z = 0; z <= whole.hi(2); z += 4)
      {
        const Extent slab(0, whole.hi(0), 0, whole.hi(1), z, std::min(whole.hi(2), z + 3));
        const Extent part = multirank::translatorPiece(slab, comm.rank(), ranks);
        if (part.empty())
        {
          continue;
        }
        std::vector<std::vector<float>> cropped;
        std::vector<FeatureColumn> local(static_cast<std::size_t>(p.F));
        for (int f = 0; f < p.F; ++f)
        {
          cropped.push_back(multirank::cropTo(p.columns[static_cast<std::size_t>(f)], whole, part));
        }
        for (int f = 0; f < p.F; ++f)
        {
          local[static_cast<std::size_t>(f)].f32 = cropped[static_cast<std::size_t>(f)].data();
        }
        sample.add(local, part);
      }
      EXPECT_FALSE(sample.complete()) << "rank " << comm.rank() << " holds its parts only";
      const std::size_t missing = sample.missingVoxels();
      gatherSampleOnRoot(sample, comm);
      if (comm.rank() != 0)
      {
        EXPECT_EQ(sample.missingVoxels(), missing);
        return;
      }
      expectWholeVolumeTraining(sample, q, expected);
    });
  }
}

TEST(TrainingSample, SlabsInAnyOrderGiveTheWholeVolumesBinsAndSeeds)
{
  const Extent whole(0, 23, 0, 17, 0, 20);
  Problem p = gaussianProblem(whole.count(), 5, 3, 3, 1.5, 23);
  // one feature held as doubles that a float would round: the codes must come from the doubles
  std::vector<double> doubles(p.n);
  for (std::size_t v = 0; v < p.n; ++v)
  {
    doubles[v] = static_cast<double>(p.columns[4][v]) + 1e-9 * static_cast<double>(v % 7);
  }
  std::vector<FeatureColumn> columns = p.featureColumns();
  columns[4] = FeatureColumn();
  columns[4].f64 = doubles.data();
  const std::size_t sampleSize = 1000; // fewer than the voxels: the stratified sample's positions count
  const FeatureQuantiser q = FeatureQuantiser::fit(columns, p.names, p.n, sampleSize);
  std::vector<std::uint8_t> codes(p.n * static_cast<std::size_t>(p.F));
  q.encode(columns, 0, p.n, codes.data());
  std::vector<int> seeds = p.seeds(37, 5);
  const SeedSet expected = gatherSeeds(codes.data(), p.n, p.F, seeds.data(), 300);
  ASSERT_GT(expected.probeCount, 0u);

  // z-slabs of 1 to 5 planes, overlapping by one plane where the thickness is odd, in a shuffled order
  std::vector<Extent> slabs;
  for (int z = 0; z <= whole.hi(2);)
  {
    const int thick = 1 + static_cast<int>(slabs.size() % 5);
    slabs.emplace_back(0, whole.hi(0), 0, whole.hi(1), std::max(0, z - thick % 2), std::min(whole.hi(2), z + thick - 1));
    z += thick;
  }
  std::reverse(slabs.begin(), slabs.end());
  std::swap(slabs[0], slabs[slabs.size() / 2]);
  TrainingSample sample(seeds.data(), whole, p.names, sampleSize, 300);
  EXPECT_EQ(sample.seedVoxels().voxels, expected.voxels);
  for (const Extent& slab : slabs)
  {
    EXPECT_FALSE(sample.complete());
    std::vector<std::vector<float>> cropped;
    std::vector<double> croppedDoubles;
    for (int f = 0; f < 4; ++f)
    {
      cropped.push_back(multirank::cropTo(p.columns[static_cast<std::size_t>(f)], whole, slab));
    }
    croppedDoubles = multirank::cropTo(doubles, whole, slab);
    std::vector<FeatureColumn> local(5);
    for (int f = 0; f < 4; ++f)
    {
      local[static_cast<std::size_t>(f)].f32 = cropped[static_cast<std::size_t>(f)].data();
    }
    local[4].f64 = croppedDoubles.data();
    sample.add(local, slab);
    EXPECT_FALSE(sample.wants(slab));
  }
  expectWholeVolumeTraining(sample, q, expected);

  // one more seed voxel: carried over, only the slab holding it and the moved probes are wanted
  std::vector<int> more = seeds;
  const int z = 7;
  more[whole.index(5, 6, z)] = more[whole.index(5, 6, z)] == 0 ? 2 : 0;
  TrainingSample next(more.data(), whole, p.names, sampleSize, 300);
  next.carryOver(sample);
  EXPECT_FALSE(next.complete());
  EXPECT_TRUE(next.wants(Extent(0, whole.hi(0), 0, whole.hi(1), z, z)));
  {
    std::vector<int> moreCodesLabels = more;
    const SeedSet nextExpected = gatherSeeds(codes.data(), p.n, p.F, moreCodesLabels.data(), 300);
    for (int k = 0; k <= whole.hi(2); ++k)
    {
      const Extent plane(0, whole.hi(0), 0, whole.hi(1), k, k);
      if (!next.wants(plane))
      {
        continue;
      }
      std::vector<std::vector<float>> cropped;
      std::vector<FeatureColumn> local(5);
      for (int f = 0; f < 4; ++f)
      {
        cropped.push_back(multirank::cropTo(p.columns[static_cast<std::size_t>(f)], whole, plane));
      }
      const std::vector<double> croppedDoubles = multirank::cropTo(doubles, whole, plane);
      for (int f = 0; f < 4; ++f)
      {
        local[static_cast<std::size_t>(f)].f32 = cropped[static_cast<std::size_t>(f)].data();
      }
      local[4].f64 = croppedDoubles.data();
      next.add(local, plane);
    }
    ASSERT_TRUE(next.complete());
    const SeedSet n2 = next.seeds(next.quantiser());
    EXPECT_EQ(n2.voxels, nextExpected.voxels);
    EXPECT_EQ(n2.codes, nextExpected.codes);
    EXPECT_EQ(n2.probeRows, nextExpected.probeRows);
  }

  // bad seeds are refused before any feature is read, with gatherSeeds' words
  std::vector<int> oneClass(p.n, 0);
  oneClass[3] = oneClass[9] = 2;
  EXPECT_NE(errorOf([&] { TrainingSample(oneClass.data(), whole, p.names); }).find("only one class (2, 2 voxels)"),
    std::string::npos);
}

TEST(DistributedForest, SeedErrorsReachEveryRank)
{
  const Extent whole(0, 9, 0, 9, 0, 9);
  const Problem p = gaussianProblem(whole.count(), 3, 2, 2, 2.0, 3);
  std::vector<int> oneClass(p.n, 0);
  oneClass[whole.index(1, 1, 1)] = 2;
  oneClass[whole.index(8, 8, 8)] = 2;
  std::vector<int> badLabel(p.n, 0);
  badLabel[whole.index(8, 8, 9)] = 300; // on the last rank only
  std::vector<std::string> errors(3);
  multirank::runRanks(3, [&](Communicator& comm) {
    const Extent piece = multirank::translatorPiece(whole, comm.rank(), 3);
    const PieceLayout layout = PieceLayout::gather(comm, whole, piece);
    std::vector<std::uint8_t> rows; // the piece's code rows, 3 bytes per voxel
    for (int k = piece.lo(2); k <= piece.hi(2); ++k)
      for (int j = piece.lo(1); j <= piece.hi(1); ++j)
        for (int i = piece.lo(0); i <= piece.hi(0); ++i)
          for (int f = 0; f < 3; ++f)
            rows.push_back(p.codes[whole.index(i, j, k) * 3 + static_cast<std::size_t>(f)]);
    const auto one = multirank::cropTo(oneClass, whole, piece);
    const auto bad = multirank::cropTo(badLabel, whole, piece);
    std::string text;
    try
    {
      gatherSeedsAcrossRanks(rows.data(), one.data(), piece, layout, 3, comm);
    }
    catch (const InputError& e)
    {
      text = e.what();
    }
    try
    {
      gatherSeedsAcrossRanks(rows.data(), bad.data(), piece, layout, 3, comm);
    }
    catch (const InputError& e)
    {
      text += std::string(" | ") + e.what();
    }
    errors[static_cast<std::size_t>(comm.rank())] = text;
  });
  EXPECT_NE(errors[0].find("only one class"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("Rank 2 of 3: The seed array holds the label 300 at voxel 988"), std::string::npos) << errors[0];
  EXPECT_EQ(errors[0], errors[1]);
  EXPECT_EQ(errors[0], errors[2]);
}

TEST(SliceValidation, FoldsAreTheSeededSlicesAlongTheAxisWithFewestRuns)
{
  // seeds on z slices 2, 3 (one stroke across two slices) and 7, spread in x and y
  const Extent e = Extent::fromDimensions(10, 8, 10);
  std::vector<int> seeds(e.count(), 0);
  for (int k : { 2, 3, 7 })
    for (int i = 1; i < 9; ++i)
    {
      seeds[e.index(i, 4, k)] = 1 + (i % 2);
    }
  const SliceFolds f = sliceFolds(seeds.data(), e);
  EXPECT_EQ(f.axis, 2);
  ASSERT_EQ(f.folds(), 2);
  EXPECT_EQ(f.firstSlice[0], 2);
  EXPECT_EQ(f.lastSlice[0], 3);
  EXPECT_EQ(f.firstSlice[1], 7);
  EXPECT_EQ(f.seeds.size(), 24u);
  // one seeded slice on every axis: nothing to validate
  std::vector<int> one(e.count(), 0);
  one[e.index(3, 3, 3)] = 1;
  one[e.index(4, 3, 3)] = 2;
  EXPECT_EQ(sliceFolds(one.data(), e).axis, -1) << "one run of slices on every axis";
}

TEST(SliceValidation, InformativeFeaturesScoreHighAndNoiseLow)
{
  // class = sign of feature 0 everywhere; feature 1 is noise; seeds on 4 z slices
  const Extent e = Extent::fromDimensions(24, 24, 16);
  Rng rng(3, 0);
  std::vector<float> informative(e.count()), noise(e.count());
  std::vector<int> seeds(e.count(), 0);
  for (std::size_t v = 0; v < e.count(); ++v)
  {
    informative[v] = static_cast<float>(rng.normal());
    noise[v] = static_cast<float>(rng.normal());
  }
  for (int k : { 1, 5, 9, 13 })
    for (int j = 0; j < 24; j += 2)
      for (int i = 0; i < 24; i += 2)
      {
        const std::size_t v = e.index(i, j, k);
        seeds[v] = informative[v] < 0.0f ? 1 : 2;
      }
  const SliceFolds f = sliceFolds(seeds.data(), e);
  ASSERT_EQ(f.folds(), 4);
  ForestParameters params;
  params.numberOfTrees = 20;
  FeatureColumn good, bad;
  good.f32 = informative.data();
  bad.f32 = noise.data();
  const SliceValidation withSignal = validateAcrossSlices({ good, bad }, f, params);
  const SliceValidation noiseOnly = validateAcrossSlices({ bad }, f, params);
  ASSERT_TRUE(withSignal.valid && noiseOnly.valid);
  EXPECT_EQ(withSignal.foldScores.size(), 4u);
  EXPECT_GT(withSignal.score, 0.95);
  EXPECT_LT(noiseOnly.score, 0.65) << "noise should score near chance (0.5)";
  // the same for any thread count
  ScopedThreadCount one(1);
  const SliceValidation single = validateAcrossSlices({ good, bad }, f, params);
  EXPECT_EQ(single.score, withSignal.score);
}

// The mean probability of the held-out seeds' own class keeps falling where the F1 has
// saturated: noise columns beside a feature that labels every held-out seed right leave the F1
// at 1 but send some of the trees' splits astray, so the held-out seeds' leaves are less pure.
TEST(SliceValidation, OwnClassProbabilityFallsWhereTheScoreSaturates)
{
  const Extent e = Extent::fromDimensions(24, 24, 16);
  Rng rng(5, 0);
  std::vector<float> informative(e.count());
  std::vector<std::vector<float>> noise(8, std::vector<float>(e.count()));
  std::vector<int> seeds(e.count(), 0);
  for (std::size_t v = 0; v < e.count(); ++v)
  {
    informative[v] = static_cast<float>(rng.normal());
    for (std::vector<float>& n : noise)
    {
      n[v] = static_cast<float>(rng.normal());
    }
  }
  // seeds well away from the class boundary (|feature| > 0.5), as strokes are interior voxels
  for (int k : { 1, 5, 9, 13 })
    for (int j = 0; j < 24; j += 2)
      for (int i = 0; i < 24; i += 2)
      {
        const std::size_t v = e.index(i, j, k);
        if (std::abs(informative[v]) > 0.5f)
        {
          seeds[v] = informative[v] < 0.0f ? 1 : 2;
        }
      }
  const SliceFolds f = sliceFolds(seeds.data(), e);
  ForestParameters params;
  params.numberOfTrees = 20;
  std::vector<FeatureColumn> clean(1), noisy(1 + noise.size());
  clean[0].f32 = informative.data();
  noisy[0].f32 = informative.data();
  for (std::size_t c = 0; c < noise.size(); ++c)
  {
    noisy[c + 1].f32 = noise[c].data();
  }
  const SliceValidation alone = validateAcrossSlices(clean, f, params);
  const SliceValidation diluted = validateAcrossSlices(noisy, f, params);
  ASSERT_TRUE(alone.valid && diluted.valid);
  EXPECT_EQ(alone.score, 1.0);
  EXPECT_GE(diluted.score, 0.99) << "the F1 is (nearly) saturated with the noise columns too";
  EXPECT_GT(alone.trueProbability, 0.99);
  EXPECT_LT(diluted.trueProbability, alone.trueProbability - 0.03) << diluted.score;
  EXPECT_GT(diluted.trueProbability, 0.5) << "still the right class on average";
}

TEST(StridedCodes, CoarseGridHoldsTheMultiplesOfTheStrideAndTheirCodes)
{
  using sparsevr::Extent;
  namespace f = sparsevr::forest;
  // per axis the indices c with c * stride inside the box, negative and uneven bounds included
  EXPECT_EQ(f::stridedExtent(Extent(0, 27, 0, 23, 0, 29), 3), Extent(0, 9, 0, 7, 0, 9));
  EXPECT_EQ(f::stridedExtent(Extent(-5, 5, 1, 7, 2, 2), 2), Extent(-2, 2, 1, 3, 1, 1));
  EXPECT_TRUE(f::stridedExtent(Extent(1, 1, 0, 3, 0, 3), 2).empty());
  // the smallest stride within the budget; 1 when the box is; 0 for no budget
  EXPECT_EQ(f::strideForBudget(Extent::fromDimensions(512, 512, 512), 2097152), 4);
  EXPECT_EQ(f::strideForBudget(Extent::fromDimensions(256, 256, 256), 2097152), 2);
  EXPECT_EQ(f::strideForBudget(Extent::fromDimensions(103, 94, 161), 2097152), 1);
  EXPECT_EQ(f::strideForBudget(Extent::fromDimensions(28, 24, 30), 1000), 3);
  EXPECT_EQ(f::strideForBudget(Extent::fromDimensions(28, 24, 30), 0), 0);
  // the codes of voxel (s i, s j, s k), F per voxel, in the coarse grid's order
  const Extent box(-1, 4, 0, 3, 2, 6);
  const std::size_t F = 2;
  std::vector<std::uint8_t> codes(box.count() * F);
  for (int k = box.lo(2); k <= box.hi(2); ++k)
    for (int j = box.lo(1); j <= box.hi(1); ++j)
      for (int i = box.lo(0); i <= box.hi(0); ++i)
      {
        codes[box.index(i, j, k) * F] = static_cast<std::uint8_t>(10 * (i + 1) + j);
        codes[box.index(i, j, k) * F + 1] = static_cast<std::uint8_t>(k);
      }
  const Extent coarse = f::stridedExtent(box, 2);
  ASSERT_EQ(coarse, Extent(0, 2, 0, 1, 1, 3));
  const std::vector<std::uint8_t> strided = f::stridedCodes(codes.data(), box, 2, F);
  ASSERT_EQ(strided.size(), coarse.count() * F);
  for (int k = coarse.lo(2); k <= coarse.hi(2); ++k)
    for (int j = coarse.lo(1); j <= coarse.hi(1); ++j)
      for (int i = coarse.lo(0); i <= coarse.hi(0); ++i)
      {
        EXPECT_EQ(strided[coarse.index(i, j, k) * F], 10 * (2 * i + 1) + 2 * j);
        EXPECT_EQ(strided[coarse.index(i, j, k) * F + 1], 2 * k);
      }
}
