// The compositor against an independent evaluation of the paper's Eq. 8-9 (double precision,
// tables read as piecewise-linear functions), its options, its probability checks and the
// default transfer functions.
#include "common/Errors.h"
#include "common/Parallel.h"
#include "common/Random.h"
#include "common/ClassNames.h"
#include "common/ProbabilityBytes.h"
#include "compositor/ClassDefaults.h"
#include "compositor/ProbabilisticCompositor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::compositor;

namespace
{

struct Volume
{
  std::vector<std::vector<float>> probabilities; // [class][voxel]
  std::vector<const float*> pointers() const
  {
    std::vector<const float*> p;
    for (const auto& a : this->probabilities)
      p.push_back(a.data());
    return p;
  }
};

// Random probabilities summing to 1 per voxel; some voxels are one-hot (p exactly 0 and 1) and
// some are ties, so table ends and the top-two search are exercised.
Volume randomProbabilities(std::size_t classes, std::size_t count, std::uint64_t seed)
{
  Rng rng(seed);
  Volume v;
  v.probabilities.assign(classes, std::vector<float>(count, 0.0f));
  for (std::size_t i = 0; i < count; ++i)
  {
    if (i % 17 == 0)
    {
      v.probabilities[rng.below(classes)][i] = 1.0f;
      continue;
    }
    if (i % 23 == 0 && classes >= 2)
    {
      v.probabilities[0][i] = 0.5f;
      v.probabilities[1][i] = 0.5f;
      continue;
    }
    std::vector<double> w(classes);
    double s = 0.0;
    for (auto& x : w)
    {
      x = -std::log(1.0 - rng.uniform()); // exponential weights: a flat Dirichlet draw
      s += x;
    }
    for (std::size_t n = 0; n < classes; ++n)
      v.probabilities[n][i] = static_cast<float>(w[n] / s);
  }
  return v;
}

ClassTable randomTable(Rng& rng, std::size_t samples)
{
  ClassTable t;
  t.rgba.resize(4 * samples);
  for (auto& x : t.rgba)
    x = static_cast<float>(rng.uniform());
  return t;
}

// TableColor / TableAlpha at p, from the table as a piecewise-linear function (in double).
void evaluate(const ClassTable& t, double p, double out[4])
{
  const std::size_t samples = t.size();
  const double x = p * static_cast<double>(samples - 1);
  std::size_t i = static_cast<std::size_t>(std::floor(x));
  if (i >= samples - 1)
    i = samples - 2;
  const double f = x - static_cast<double>(i);
  for (int c = 0; c < 4; ++c)
    out[c] = (1.0 - f) * t.rgba[4 * i + c] + f * t.rgba[4 * (i + 1) + c];
}

// Eq. 8-9 (and the documented options) for one voxel, in double.
void reference(const Volume& vol, const std::vector<ClassTable>& tables, std::size_t i,
  const float* uncertainty, const CompositionOptions& o, double rgba[4])
{
  double color[3] = { 0, 0, 0 }, alpha = 0, weighted[3] = { 0, 0, 0 };
  std::vector<double> ps;
  for (std::size_t n = 0; n < tables.size(); ++n)
  {
    const double p = vol.probabilities[n][i];
    ps.push_back(p);
    double tf[4];
    evaluate(tables[n], p, tf);
    for (int c = 0; c < 3; ++c)
    {
      color[c] += tf[c] * p;
      weighted[c] += tf[c] * tf[3] * p;
    }
    alpha += tf[3] * p;
  }
  if (o.opacityWeightedColor && alpha > 0)
    for (int c = 0; c < 3; ++c)
      color[c] = weighted[c] / alpha;
  if (o.uncertaintyDisplay != UncertaintyDisplay::Off)
  {
    std::sort(ps.begin(), ps.end(), std::greater<double>());
    const double u = uncertainty ? uncertainty[i] : 1.0 - (ps[0] - (ps.size() > 1 ? ps[1] : 0.0));
    const double t = o.uncertaintyStrength * u;
    if (o.uncertaintyDisplay == UncertaintyDisplay::Fade)
      alpha *= 1.0 - t;
    else
    {
      const double lum = 0.2126 * color[0] + 0.7152 * color[1] + 0.0722 * color[2];
      for (int c = 0; c < 3; ++c)
        color[c] += t * (lum - color[c]);
    }
  }
  for (int c = 0; c < 3; ++c)
    rgba[c] = color[c];
  rgba[3] = alpha;
}

// Largest difference, in 8-bit steps, between the kernel's bytes and 255 * reference.
double maxByteError(const Volume& vol, const std::vector<ClassTable>& tables,
  const float* uncertainty, const CompositionOptions& o, const std::vector<std::uint8_t>& rgba)
{
  double worst = 0.0;
  const std::size_t count = vol.probabilities[0].size();
  for (std::size_t i = 0; i < count; ++i)
  {
    double ref[4];
    reference(vol, tables, i, uncertainty, o, ref);
    for (int c = 0; c < 4; ++c)
      worst = std::max(worst, std::fabs(rgba[4 * i + c] - 255.0 * std::clamp(ref[c], 0.0, 1.0)));
  }
  return worst;
}

std::vector<std::uint8_t> compose(const Volume& vol, const std::vector<ClassTable>& tables,
  const float* uncertainty, const CompositionOptions& o)
{
  std::vector<std::uint8_t> rgba(4 * vol.probabilities[0].size());
  composeRGBA(vol.pointers(), vol.probabilities[0].size(), tables, uncertainty, o, rgba.data());
  return rgba;
}

} // namespace

// Rounding to the nearest byte is off by at most 0.5 step; float arithmetic adds far less than
// another 0.05 step, so 0.55 separates "exactly Eq. 8-9, quantised" from any real mistake (a
// wrong sample, a missing factor p, which are off by many steps on random tables).
constexpr double QuantisationBound = 0.55;

TEST(ProbabilisticCompositor, MatchesEquations8And9OnRandomTables)
{
  Rng rng(7);
  for (std::size_t classes : { 1u, 2u, 3u, 6u, 9u })
  {
    const Volume vol = randomProbabilities(classes, 20000, 100 + classes);
    std::vector<ClassTable> tables;
    const std::size_t sizes[] = { 2, 5, 256, 1024, 3 };
    for (std::size_t n = 0; n < classes; ++n)
      tables.push_back(randomTable(rng, sizes[n % 5]));
    const CompositionOptions eq89;
    EXPECT_LE(maxByteError(vol, tables, nullptr, eq89, compose(vol, tables, nullptr, eq89)),
      QuantisationBound)
      << classes << " classes";
  }
}

TEST(ProbabilisticCompositor, OneHotVoxelTakesItsClassTableAtProbabilityOne)
{
  Volume vol;
  vol.probabilities = { { 1.0f, 0.0f }, { 0.0f, 1.0f } };
  std::vector<ClassTable> tables = { ClassTable::constantColor(1.0f, 0.0f, 0.0f, 0.8f),
    ClassTable::constantColor(0.0f, 0.0f, 1.0f, 0.0f) };
  const auto rgba = compose(vol, tables, nullptr, CompositionOptions());
  const std::vector<std::uint8_t> expected = { 255, 0, 0, 204, 0, 0, 255, 0 };
  EXPECT_EQ(rgba, expected);
}

TEST(ProbabilisticCompositor, HalfAndHalfMixesColoursAndRampsAlpha)
{
  // p = 0.5 each: colour = 0.5 red + 0.5 blue; alpha = TA(0.5) * 0.5 = (0.5 * 1) * 0.5 = 0.25
  Volume vol;
  vol.probabilities = { { 0.5f }, { 0.5f } };
  std::vector<ClassTable> tables = { ClassTable::constantColor(1.0f, 0.0f, 0.0f, 1.0f),
    ClassTable::constantColor(0.0f, 0.0f, 1.0f, 0.0f) };
  EXPECT_EQ(compose(vol, tables, nullptr, CompositionOptions()),
    (std::vector<std::uint8_t>{ 128, 0, 128, 64 }));
  // weighted by opacity as well, the transparent blue class no longer tints the colour
  CompositionOptions weighted;
  weighted.opacityWeightedColor = true;
  EXPECT_EQ(compose(vol, tables, nullptr, weighted), (std::vector<std::uint8_t>{ 255, 0, 0, 64 }));
}

TEST(ProbabilisticCompositor, OpacityWeightedColourMatchesReference)
{
  Rng rng(11);
  const Volume vol = randomProbabilities(5, 10000, 5);
  std::vector<ClassTable> tables;
  for (int n = 0; n < 5; ++n)
    tables.push_back(randomTable(rng, 64));
  CompositionOptions o;
  o.opacityWeightedColor = true;
  EXPECT_LE(maxByteError(vol, tables, nullptr, o, compose(vol, tables, nullptr, o)),
    QuantisationBound);
}

TEST(ProbabilisticCompositor, UncertaintyFadesOrDesaturates)
{
  Rng rng(13);
  const Volume vol = randomProbabilities(4, 10000, 9);
  std::vector<ClassTable> tables;
  for (int n = 0; n < 4; ++n)
    tables.push_back(randomTable(rng, 16));
  std::vector<float> given(10000);
  for (auto& u : given)
    u = static_cast<float>(rng.uniform());
  for (auto display : { UncertaintyDisplay::Fade, UncertaintyDisplay::Desaturate })
    for (float strength : { 1.0f, 0.4f })
      for (const float* u : { static_cast<const float*>(nullptr), static_cast<const float*>(given.data()) })
      {
        CompositionOptions o;
        o.uncertaintyDisplay = display;
        o.uncertaintyStrength = strength;
        EXPECT_LE(maxByteError(vol, tables, u, o, compose(vol, tables, u, o)), QuantisationBound)
          << "display " << static_cast<int>(display) << " strength " << strength
          << (u ? " given" : " computed");
      }

  // a tie between two classes has uncertainty 1: Fade at full strength makes it transparent
  Volume tie;
  tie.probabilities = { { 0.5f }, { 0.5f } };
  std::vector<ClassTable> opaque = { ClassTable::constantColor(1, 0, 0, 1),
    ClassTable::constantColor(0, 1, 0, 1) };
  CompositionOptions fade;
  fade.uncertaintyDisplay = UncertaintyDisplay::Fade;
  EXPECT_EQ(compose(tie, opaque, nullptr, fade)[3], 0);
  EXPECT_EQ(compose(tie, opaque, nullptr, CompositionOptions())[3], 128);
}

TEST(ProbabilisticCompositor, SameBytesForAnyThreadCount)
{
  Rng rng(17);
  const Volume vol = randomProbabilities(6, 50000, 3);
  std::vector<ClassTable> tables;
  for (int n = 0; n < 6; ++n)
    tables.push_back(randomTable(rng, 1024));
  CompositionOptions o;
  o.uncertaintyDisplay = UncertaintyDisplay::Desaturate;
  std::vector<std::uint8_t> one, two;
  {
    ScopedThreadCount threads(1);
    one = compose(vol, tables, nullptr, o);
  }
  {
    ScopedThreadCount threads(2);
    two = compose(vol, tables, nullptr, o);
  }
  EXPECT_EQ(one, two);
}

// The Forest Classifier's 8-bit probabilities (round(255 p)) composed in place give exactly the
// bytes of composing the floats b / 255 they stand for: every option, computed and given
// uncertainty, the SIMD groups and the scalar tail (a count not a multiple of 4), and the
// returned range.
TEST(ProbabilisticCompositor, BytesComposeAsTheFloatsTheyStandFor)
{
  Rng rng(29);
  const std::size_t count = 20003;
  const std::size_t classes = 5;
  const Volume vol = randomProbabilities(classes, count, 21);
  std::vector<std::vector<std::uint8_t>> bytes(classes, std::vector<std::uint8_t>(count));
  Volume asFloats;
  asFloats.probabilities.assign(classes, std::vector<float>(count));
  for (std::size_t n = 0; n < classes; ++n)
    for (std::size_t i = 0; i < count; ++i)
    {
      bytes[n][i] = probabilityByte(vol.probabilities[n][i]);
      asFloats.probabilities[n][i] = static_cast<float>(bytes[n][i]) / 255.0f;
    }
  std::vector<std::uint8_t> uncertaintyBytes(count);
  std::vector<float> uncertaintyFloats(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    uncertaintyBytes[i] = static_cast<std::uint8_t>(rng.below(256));
    uncertaintyFloats[i] = static_cast<float>(uncertaintyBytes[i]) / 255.0f;
  }
  std::vector<const std::uint8_t*> pointers;
  for (const auto& b : bytes)
    pointers.push_back(b.data());
  std::vector<ClassTable> tables;
  for (std::size_t n = 0; n < classes; ++n)
    tables.push_back(randomTable(rng, n == 0 ? 2 : 1024));
  std::size_t differentFromFloat = 0; // the quantisation shows against the unrounded floats
  for (bool weighted : { false, true })
    for (auto display : { UncertaintyDisplay::Off, UncertaintyDisplay::Fade, UncertaintyDisplay::Desaturate })
      for (bool given : { false, true })
      {
        CompositionOptions o;
        o.opacityWeightedColor = weighted;
        o.uncertaintyDisplay = display;
        o.uncertaintyStrength = 0.7f;
        std::vector<std::uint8_t> fromBytes(4 * count), fromFloats(4 * count);
        const ComposedRange byteRange = composeRGBA(
          pointers, count, tables, given ? uncertaintyBytes.data() : nullptr, o, fromBytes.data());
        const ComposedRange floatRange = composeRGBA(asFloats.pointers(), count, tables,
          given ? uncertaintyFloats.data() : nullptr, o, fromFloats.data());
        ASSERT_EQ(fromBytes, fromFloats) << "weighted " << weighted << " display " << static_cast<int>(display)
                                         << (given ? " given" : " computed") << " uncertainty";
        EXPECT_EQ(byteRange.min, floatRange.min);
        EXPECT_EQ(byteRange.max, floatRange.max);
        differentFromFloat += fromBytes != compose(vol, tables, nullptr, o) ? 1 : 0;
      }
  EXPECT_GT(differentFromFloat, 0u);
}

TEST(ProbabilityCheck, BytesAreCheckedAsTheFloatsTheyStandFor)
{
  // 3 classes of 1/3 each: 85 + 85 + 85 = 255, exact; 0.5/0.25/0.25 rounds to 128 + 64 + 64 = 256,
  // off 1 by 1/255, inside 3 * 0.5/255
  std::vector<std::uint8_t> a = { 85, 128, 0 }, b = { 85, 64, 0 }, c = { 85, 64, 100 };
  const ProbabilityCheck check = checkProbabilities({ a.data(), b.data(), c.data() }, 3, 1.5 / 255.0);
  EXPECT_TRUE(check.valuesInRange());
  EXPECT_EQ(check.sumOff, 1u); // the third voxel sums to 100/255
  EXPECT_EQ(check.worstSumVoxel, 2u);
  EXPECT_NEAR(check.worstSum, 100.0 / 255.0, 1e-6);
}

TEST(ProbabilisticCompositor, ReturnsTheByteRangeOfEachComponent)
{
  Rng rng(19);
  for (std::size_t count : { 0u, 3u, 4u, 1001u, 40000u })
  {
    const Volume vol = count ? randomProbabilities(3, count, count) : Volume{ { {}, {}, {} } };
    std::vector<ClassTable> tables;
    for (int n = 0; n < 3; ++n)
      tables.push_back(randomTable(rng, 8));
    for (bool weighted : { false, true })
    {
      CompositionOptions o;
      o.opacityWeightedColor = weighted;
      std::vector<std::uint8_t> rgba(4 * count);
      const ComposedRange r = composeRGBA(vol.pointers(), count, tables, nullptr, o, rgba.data());
      for (int c = 0; c < 4; ++c)
      {
        std::uint8_t lo = count ? 255 : 0, hi = 0;
        for (std::size_t i = 0; i < count; ++i)
        {
          lo = std::min(lo, rgba[4 * i + c]);
          hi = std::max(hi, rgba[4 * i + c]);
        }
        EXPECT_EQ(r.min[c], lo) << count << " voxels, component " << c;
        EXPECT_EQ(r.max[c], hi) << count << " voxels, component " << c;
      }
    }
  }
}

TEST(ProbabilisticCompositor, OutOfRangeAndNaNProbabilitiesAreClamped)
{
  Volume vol;
  vol.probabilities = { { -0.5f, 2.0f, std::numeric_limits<float>::quiet_NaN() } };
  std::vector<ClassTable> tables = { ClassTable::constantColor(1, 1, 1, 1) };
  // clamped to p = 0, 1, 0
  EXPECT_EQ(compose(vol, tables, nullptr, CompositionOptions()),
    (std::vector<std::uint8_t>{ 0, 0, 0, 0, 255, 255, 255, 255, 0, 0, 0, 0 }));
}

TEST(ProbabilisticCompositor, RejectsMismatchedTables)
{
  Volume vol = randomProbabilities(2, 10, 1);
  std::vector<std::uint8_t> rgba(40);
  std::vector<ClassTable> one = { ClassTable::constantColor(1, 0, 0, 1) };
  EXPECT_THROW(composeRGBA(vol.pointers(), 10, one, nullptr, {}, rgba.data()), InputError);
  std::vector<ClassTable> tooShort = { ClassTable::constantColor(1, 0, 0, 1), ClassTable() };
  tooShort[1].rgba = { 1, 0, 0, 1 };
  EXPECT_THROW(composeRGBA(vol.pointers(), 10, tooShort, nullptr, {}, rgba.data()), InputError);
}

TEST(ProbabilityCheck, AcceptsProperProbabilities)
{
  const Volume vol = randomProbabilities(6, 100000, 21);
  const ProbabilityCheck c = checkProbabilities(vol.pointers(), 100000, 1e-4);
  EXPECT_EQ(c.voxels, 100000u);
  EXPECT_TRUE(c.valuesInRange());
  EXPECT_TRUE(c.sumsToOne());
}

TEST(ProbabilityCheck, FindsValuesOutsideTheUnitIntervalAndBadSums)
{
  Volume vol = randomProbabilities(3, 100000, 22);
  vol.probabilities[0][40000] = 0.0f;
  vol.probabilities[1][40000] = 1.5f; // out of range, and its voxel sums to 1.5
  vol.probabilities[2][40000] = 0.0f;
  vol.probabilities[2][70000] = -0.25f; // out of range
  vol.probabilities[0][90000] += 0.3f;  // in range (maybe), sum off by 0.3
  vol.probabilities[0][95000] = std::numeric_limits<float>::quiet_NaN();
  const ProbabilityCheck c = checkProbabilities(vol.pointers(), 100000, 1e-3);
  EXPECT_EQ(c.firstOutOfRangeVoxel, 40000u);
  EXPECT_EQ(c.firstOutOfRangeClass, 1);
  EXPECT_FLOAT_EQ(c.firstOutOfRangeValue, 1.5f);
  EXPECT_GE(c.outOfRange, 3u); // 40000, 70000, the NaN (and 90000 if it went above 1)
  EXPECT_EQ(c.sumOff, 4u);
  EXPECT_EQ(c.worstSumVoxel, 95000u); // a NaN sum is the worst
  EXPECT_TRUE(std::isnan(c.worstSum));

  vol.probabilities[0][95000] = 0.0f; // sums to 0 now: off by 1, more than voxel 40000's 0.5
  vol.probabilities[1][95000] = 0.0f;
  vol.probabilities[2][95000] = 0.0f;
  const ProbabilityCheck d = checkProbabilities(vol.pointers(), 100000, 1e-3);
  EXPECT_EQ(d.sumOff, 4u);
  EXPECT_EQ(d.worstSumVoxel, 95000u);
  EXPECT_DOUBLE_EQ(d.worstSum, 0.0);
  ProbabilityCheck e;
  {
    ScopedThreadCount threads(1);
    e = checkProbabilities(vol.pointers(), 100000, 1e-3);
  }
  EXPECT_EQ(e.worstSumVoxel, d.worstSumVoxel);
  EXPECT_EQ(e.sumOff, d.sumOff);
  EXPECT_EQ(e.outOfRange, d.outOfRange);
}

TEST(ClassDefaults, BackgroundNamesAndClassOneWhenUnnamed)
{
  EXPECT_TRUE(sparsevr::isBackgroundName("background"));
  EXPECT_TRUE(sparsevr::isBackgroundName(" Background "));
  EXPECT_TRUE(sparsevr::isBackgroundName("OUTSIDE"));
  EXPECT_TRUE(sparsevr::isBackgroundName("other"));
  EXPECT_FALSE(sparsevr::isBackgroundName("spiral"));
  EXPECT_FALSE(sparsevr::isBackgroundName("backgrounds"));

  const auto named = defaultClassTransferFunctions({ "tissue", "background", "lesion" }, true);
  EXPECT_FALSE(named[0].background);
  EXPECT_TRUE(named[1].background);
  EXPECT_EQ(named[1].maxOpacity, 0.0f);
  EXPECT_FALSE(named[2].background);
  EXPECT_EQ(named[2].maxOpacity, 1.0f);

  const auto unnamed = defaultClassTransferFunctions({ "class 1", "class 2", "class 3" }, false);
  EXPECT_TRUE(unnamed[0].background);
  EXPECT_FALSE(unnamed[1].background);
  const auto placeholder = defaultClassTransferFunctions({ "class 1", "a", "g" }, true);
  EXPECT_TRUE(placeholder[0].background);
  const auto air = defaultClassTransferFunctions({ "air", "bone" }, true);
  EXPECT_FALSE(air[0].background); // a real name that is not a background name stays visible
}

TEST(ClassDefaults, ForegroundColoursAreDistinct)
{
  std::vector<std::string> names;
  for (int i = 0; i < 11; ++i)
    names.push_back("c" + std::to_string(i));
  const auto d = defaultClassTransferFunctions(names, true);
  std::set<std::array<float, 3>> colours;
  for (int i = 0; i < 10; ++i)
    colours.insert(d[i].color);
  EXPECT_EQ(colours.size(), 10u);
  EXPECT_EQ(d[10].color, d[0].color); // the palette cycles after 10 classes
  EXPECT_EQ(d[0].color, foregroundColor(0));
  // background classes do not use up palette colours
  const auto withBackground = defaultClassTransferFunctions({ "background", "a", "b" }, true);
  EXPECT_EQ(withBackground[0].color, backgroundColor());
  EXPECT_EQ(withBackground[1].color, foregroundColor(0));
  EXPECT_EQ(withBackground[2].color, foregroundColor(1));
}
