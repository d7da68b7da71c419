// Unit tests of LevelResolution Pyramid: the resampling (csc/Pyramid.h) keeps a constant, a
// linear ramp and a band-limited signal through the round trip and removes what the coarse grid
// cannot hold; the hierarchy codes its coarse levels on the reduced grids with atoms of the
// reduced size and expands their responses; a window of the pyramid (blockwise coding's) is the
// whole grid's at its voxels.

#include "common/Errors.h"
#include "common/Parallel.h"
#include "csc/HierarchicalCSC.h"
#include "csc/Pyramid.h"
#include "scenes/SyntheticScenes.h"

#include "CSCTestData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::csc;

namespace
{
using Dims = std::array<int, 3>;
constexpr double Pi = 3.14159265358979323846;

std::size_t countOf(const Dims& d)
{
  return static_cast<std::size_t>(d[0]) * static_cast<std::size_t>(d[1]) * static_cast<std::size_t>(d[2]);
}

std::vector<float> sampled(const Dims& d, const std::function<double(int, int, int)>& f)
{
  std::vector<float> v(countOf(d));
  std::size_t i = 0;
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x)
        v[i++] = static_cast<float>(f(x, y, z));
  return v;
}

// `v` reduced `times` times and expanded back onto dims
std::vector<float> roundTrip(const std::vector<float>& v, const Dims& dims, int times)
{
  std::vector<float> current = v;
  Dims d = dims;
  for (int t = 0; t < times; ++t)
  {
    std::vector<float> next(countOf(reducedDims(d)));
    reduce(current.data(), d, next.data());
    current.swap(next);
    d = reducedDims(d);
  }
  std::vector<float> back(countOf(dims));
  expand(current.data(), d, 1 << times, dims, back.data());
  return back;
}

// largest |a - b| over the voxels at least `margin` voxels from every face (an axis of one
// voxel counts whole)
double largestDifference(const std::vector<float>& a, const std::vector<float>& b, const Dims& d, int margin)
{
  double worst = 0.0;
  std::size_t i = 0;
  auto inside = [&](int c, int n) { return n == 1 || (c >= margin && c < n - margin); };
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x, ++i)
        if (inside(x, d[0]) && inside(y, d[1]) && inside(z, d[2]))
          worst = std::max(worst, std::fabs(static_cast<double>(a[i]) - b[i]));
  return worst;
}

std::vector<float> scene(scenes::SceneKind kind, int n)
{
  return csctest::scene(kind, Extent::fromDimensions(n, n, n));
}

using csctest::Features;

// `run` throws an InputError whose text holds every fragment
void expectInputError(const std::function<void()>& run, const std::vector<std::string>& fragments)
{
  try
  {
    run();
    ADD_FAILURE() << "no InputError";
  }
  catch (const InputError& error)
  {
    for (const std::string& fragment : fragments)
    {
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
    }
  }
}

HierarchicalParameters pyramid()
{
  HierarchicalParameters p;
  p.levels = 3;
  p.atoms = 6;
  p.filterSizes = { 5, 9, 17 };
  p.learningIterations = 6;
  p.codingIterations = 8;
  p.levelResolution = LevelResolution::Pyramid;
  return p;
}

HierarchicalParameters twoLevels()
{
  HierarchicalParameters p = pyramid();
  p.levels = 2;
  p.filterSizes = { 5, 9 };
  return p;
}
} // namespace

// The sizes: (d + 1) / 2 per axis, one voxel stays one.
TEST(CSCPyramid, ReducedDimsHalveEveryAxisRoundingUp)
{
  EXPECT_EQ(reducedDims(Dims{ 64, 33, 1 }), (Dims{ 32, 17, 1 }));
  EXPECT_EQ(reducedDims(Dims{ 64, 33, 1 }, 2), (Dims{ 16, 9, 1 }));
  EXPECT_EQ(reducedDims(Dims{ 2, 3, 5 }, 3), (Dims{ 1, 1, 1 }));
}

// A constant is the filter's fixed point (weights summing to 16 / 16, exact in float) and
// interpolation between equal values returns them: exact, faces included, on odd and even sizes
// and a one-voxel axis.
TEST(CSCPyramid, ConstantSurvivesTheRoundTripExactly)
{
  for (const Dims& d : { Dims{ 20, 17, 9 }, Dims{ 16, 16, 1 }, Dims{ 2, 3, 33 } })
  {
    const std::vector<float> v(countOf(d), 3.25f);
    for (int times : { 1, 2, 3 })
    {
      EXPECT_EQ(roundTrip(v, d, times), v) << d[0] << "x" << d[1] << "x" << d[2] << ", " << times << " reductions";
    }
  }
}

// A linear ramp: the symmetric filter keeps it, the point reflection continues it beyond the
// faces, and linear interpolation (extrapolation past the last coarse voxel) reproduces it, so
// only float rounding remains: 1e-5 of the ramp's range (values up to ~60, float's epsilon 1.2e-7,
// a few dozen operations), faces included.
TEST(CSCPyramid, LinearRampSurvivesTheRoundTrip)
{
  for (const Dims& d : { Dims{ 24, 19, 10 }, Dims{ 33, 8, 1 } })
  {
    const std::vector<float> v = sampled(d, [](int x, int y, int z) { return 1.0 + 0.75 * x - 0.5 * y + 2.0 * z; });
    for (int times : { 1, 2 })
    {
      const double range = 0.75 * d[0] + 0.5 * d[1] + 2.0 * d[2];
      EXPECT_LT(largestDifference(roundTrip(v, d, times), v, d, 0), 1e-5 * range)
        << d[0] << "x" << d[1] << "x" << d[2] << ", " << times << " reductions";
    }
  }
}

// A band-limited signal (a sinusoid along each axis, amplitude 1 each, 16 coarse voxels per
// period): what it loses is bounded by the filter's gain at its frequency w, cos^4(w 2^r / 2) at
// reduction r, and by linear interpolation between coarse samples h = 2^R apart, at most
// h^2 w^2 / 8 per unit amplitude. Checked on the voxels at least 3 h from the faces, where the
// point reflection (exact only for ramps) does not reach.
TEST(CSCPyramid, BandLimitedSignalSurvivesWithinItsAnalyticBound)
{
  const Dims d{ 64, 64, 64 };
  for (int times : { 1, 2 })
  {
    const int h = 1 << times;
    const double period = 16.0 * h, w = 2.0 * Pi / period;
    const std::vector<float> v = sampled(d, [&](int x, int y, int z) {
      return std::sin(w * x + 0.3) + std::sin(w * y + 1.1) + std::sin(w * z + 2.0);
    });
    double gain = 1.0;
    for (int r = 0; r < times; ++r)
    {
      gain *= std::pow(std::cos(w * (1 << r) / 2.0), 4.0);
    }
    const double bound = 3.0 * ((1.0 - gain) + h * h * w * w / 8.0);
    const double error = largestDifference(roundTrip(v, d, times), v, d, 3 * h);
    EXPECT_LT(error, bound) << times << " reductions";
    // and the bound is not loose by orders of magnitude: the loss is real and of that size
    EXPECT_GT(error, 0.25 * bound) << times << " reductions";
  }
}

// Anti-aliasing: a sinusoid of period 3 voxels is above the coarse grid's Nyquist frequency
// (period 4); the filter's gain there is cos^4(pi / 3) = 1/16, so the reduced signal keeps at
// most 1/16 of it, where plain decimation would fold it into an alias of amplitude 0.87.
TEST(CSCPyramid, ReductionRemovesWhatTheCoarseGridCannotHold)
{
  const Dims d{ 48, 1, 1 };
  const std::vector<float> v = sampled(d, [](int x, int, int) { return std::sin(2.0 * Pi * x / 3.0 + 0.4); });
  std::vector<float> coarse(countOf(reducedDims(d)));
  reduce(v.data(), d, coarse.data());
  const std::vector<float> zero(coarse.size(), 0.0f);
  EXPECT_LT(largestDifference(coarse, zero, reducedDims(d), 2), 1.0 / 16.0 + 1e-5);
  double decimated = 0.0;
  for (int x = 0; x < d[0]; x += 2)
  {
    decimated = std::max(decimated, std::fabs(static_cast<double>(v[static_cast<std::size_t>(x)])));
  }
  EXPECT_GT(decimated, 0.8);
}

// Level m codes the grid reduced m times with atoms of FilterSizes[m] / 2^m (rounded up); level
// 1 is Full's, bit for bit; the coarse levels' responses fill the volume's grid.
TEST(CSCPyramid, CoarseLevelsCodeReducedGridsWithReducedAtoms)
{
  const int n = 32;
  const std::vector<float> v = scene(scenes::SceneKind::BallsAndRods, n);
  const Extent e = Extent::fromDimensions(n, n, n);
  HierarchicalParameters p = pyramid();
  HierarchicalCSC coarse(p);
  EXPECT_EQ(coarse.levelGrid({ 64, 64, 30 }, 2), (Dims{ 16, 16, 8 }));
  EXPECT_EQ(coarse.levelSupport({ 64, 64, 30 }, 2), (Dims{ 5, 5, 5 }));
  EXPECT_EQ(coarse.levelSupport({ 64, 64, 1 }, 1), (Dims{ 5, 5, 1 }));
  Features pf(p.levels * p.atoms, e.count());
  coarse.run(v.data(), e, pf.pointers, ProgressRange(nullptr));
  const Dims grids[] = { { 32, 32, 32 }, { 16, 16, 16 }, { 8, 8, 8 } };
  for (int m = 0; m < 3; ++m)
  {
    EXPECT_EQ(coarse.reports()[static_cast<std::size_t>(m)].codingGrid, grids[m]) << "level " << m + 1;
    EXPECT_EQ(coarse.reports()[static_cast<std::size_t>(m)].support, (Dims{ 5, 5, 5 })) << "level " << m + 1;
    EXPECT_EQ(coarse.dictionaries()[static_cast<std::size_t>(m)].support, (Dims{ 5, 5, 5 }));
  }
  HierarchicalParameters full = p;
  full.levelResolution = LevelResolution::Full;
  HierarchicalCSC fine(full);
  Features ff(full.levels * full.atoms, e.count());
  fine.run(v.data(), e, ff.pointers, ProgressRange(nullptr));
  for (int k = 0; k < p.atoms; ++k)
  {
    ASSERT_EQ(pf.arrays[static_cast<std::size_t>(k)], ff.arrays[static_cast<std::size_t>(k)]) << "level 1, atom " << k;
  }
  for (int a = p.atoms; a < p.levels * p.atoms; ++a)
  {
    double energy = 0.0;
    bool finite = true;
    for (float x : pf.arrays[static_cast<std::size_t>(a)])
    {
      energy += static_cast<double>(x) * x;
      finite = finite && std::isfinite(x);
    }
    EXPECT_TRUE(finite) << "array " << a;
    EXPECT_GT(energy, 0.0) << "array " << a;
  }
}

// Hierarchical off: level 2 is exactly a one-level run on the volume reduced once, with level
// 2's dictionary, expanded by 2; so the plumbing (reduction, standardisation, coding, expansion)
// is the one-level path's.
TEST(CSCPyramid, NonHierarchicalCoarseLevelIsTheReducedVolumeCodedAndExpanded)
{
  const int n = 32;
  const std::vector<float> v = scene(scenes::SceneKind::Tubes, n);
  const Extent e = Extent::fromDimensions(n, n, n);
  HierarchicalParameters p = twoLevels();
  p.hierarchical = false;
  HierarchicalCSC two(p);
  Features multi(p.levels * p.atoms, e.count());
  two.run(v.data(), e, multi.pointers, ProgressRange(nullptr));

  const Dims coarseDims = reducedDims(e.dims());
  std::vector<float> coarseVolume(countOf(coarseDims));
  reduce(v.data(), e.dims(), coarseVolume.data());
  HierarchicalParameters one = p;
  one.levels = 1;
  one.filterSizes = { 5 };
  one.levelResolution = LevelResolution::Full;
  HierarchicalCSC single(one);
  single.setDictionaries({ two.dictionaries()[1] });
  Features level2(p.atoms, countOf(coarseDims));
  single.run(coarseVolume.data(), Extent::fromDimensions(coarseDims[0], coarseDims[1], coarseDims[2]), level2.pointers,
    ProgressRange(nullptr));
  std::vector<float> expanded(e.count());
  for (int k = 0; k < p.atoms; ++k)
  {
    expand(level2.arrays[static_cast<std::size_t>(k)].data(), coarseDims, 2, e.dims(), expanded.data());
    ASSERT_EQ(expanded, multi.arrays[static_cast<std::size_t>(p.atoms + k)]) << "atom " << k;
  }
}

// The same features at any thread count, and a dictionary fed back reproduces them.
TEST(CSCPyramid, DeterministicAndReproducedFromItsDictionary)
{
  const int n = 32;
  const std::vector<float> v = scene(scenes::SceneKind::Alphabet, n);
  const Extent e = Extent::fromDimensions(n, n, n);
  HierarchicalParameters p = pyramid();
  p.responses = Responses::RawAndPooled;
  std::vector<Features> results;
  std::vector<Dictionary> learned;
  for (int threads : { 1, 2 })
  {
    ScopedThreadCount scope(threads);
    HierarchicalCSC h(p);
    results.emplace_back(p.levels * h.outputsPerLevel(), e.count());
    h.run(v.data(), e, results.back().pointers, ProgressRange(nullptr));
    learned = h.dictionaries();
  }
  HierarchicalCSC reuse(p);
  reuse.setDictionaries(learned);
  results.emplace_back(p.levels * reuse.outputsPerLevel(), e.count());
  reuse.run(v.data(), e, results.back().pointers, ProgressRange(nullptr));
  for (std::size_t a = 0; a < results[0].arrays.size(); ++a)
  {
    ASSERT_EQ(results[0].arrays[a], results[1].arrays[a]) << "feature " << a << ", 1 against 2 threads";
    ASSERT_EQ(results[0].arrays[a], results[2].arrays[a]) << "feature " << a << ", dictionary fed back";
  }
}

// A dictionary learned with the other LevelResolution is refused by name.
TEST(CSCPyramid, DictionaryOfTheOtherResolutionIsRefusedByName)
{
  const int n = 32;
  const std::vector<float> v = scene(scenes::SceneKind::Tubes, n);
  const Extent e = Extent::fromDimensions(n, n, n);
  HierarchicalParameters full = twoLevels();
  full.levelResolution = LevelResolution::Full;
  HierarchicalCSC learn(full);
  Features f(full.levels * full.atoms, e.count());
  learn.run(v.data(), e, f.pointers, ProgressRange(nullptr));
  HierarchicalParameters p = full;
  p.levelResolution = LevelResolution::Pyramid;
  HierarchicalCSC reuse(p);
  reuse.setDictionaries(learn.dictionaries());
  expectInputError([&]() { reuse.validate(e.dims()); },
    { "Dictionary level 2 has atoms of 9x9x9 voxels, the size LevelResolution Full codes that level with, but "
      "LevelResolution is Pyramid (atoms of 5x5x5)",
      "set LevelResolution Full" });
}

// A window of the pyramid, as blockwise coding computes it (csc/Pyramid.h): the reduction of a
// box of odd origin, given its filter support, and the expansion of a box, given its coarse
// support, are the whole grid's at those voxels, bit for bit; the box reduced alone, as a volume
// of its own, samples other voxels (every other one from ITS origin) and differs.
TEST(CSCPyramid, WindowsOfOddOriginAreTheWholeGridsVoxels)
{
  const Extent whole(3, 33, 0, 26, 5, 27); // 31 x 27 x 23, not at the origin
  const Dims dims = whole.dims();
  const std::vector<float> v = sampled(dims, [](int x, int y, int z) {
    return std::sin(0.7 * x + 0.3 * y) + 0.5 * std::cos(0.9 * z - 0.4 * x) + 0.01 * x * y;
  });
  std::vector<float> reduced(countOf(reducedDims(dims)));
  reduce(v.data(), dims, reduced.data());
  const Extent coarseWhole = reducedExtent(whole, 1);
  ASSERT_EQ(coarseWhole.dims(), reducedDims(dims));
  ASSERT_EQ(coarseWhole.lo(0), whole.lo(0));
  auto fineValues = [&](const Extent& box) {
    std::vector<float> out;
    for (int k = box.lo(2); k <= box.hi(2); ++k)
      for (int j = box.lo(1); j <= box.hi(1); ++j)
        for (int i = box.lo(0); i <= box.hi(0); ++i)
          out.push_back(v[whole.index(i, j, k)]);
    return out;
  };
  // blocks of odd and even origins, inside and at the faces
  for (const Extent& block : { Extent(8, 18, 3, 11, 10, 20), Extent(3, 9, 0, 4, 21, 27), Extent(27, 33, 19, 26, 5, 5) })
  {
    const Extent coarse = coarseVoxelsOf(block, whole, 1);
    const Extent support = reductionSupport(coarse, whole);
    const std::vector<float> in = fineValues(support);
    std::vector<float> out(coarse.count());
    reduce(in.data(), support, whole, coarse, out.data());
    std::size_t o = 0;
    for (int k = coarse.lo(2); k <= coarse.hi(2); ++k)
      for (int j = coarse.lo(1); j <= coarse.hi(1); ++j)
        for (int i = coarse.lo(0); i <= coarse.hi(0); ++i, ++o)
          ASSERT_EQ(out[o], reduced[coarseWhole.index(i, j, k)]) << "reduced at " << i << " " << j << " " << k;
    // expanded: twice reduced, back onto the block's voxels
    const Extent coarse2 = reducedExtent(whole, 2);
    std::vector<float> twice(coarse2.count());
    reduce(reduced.data(), coarseWhole.dims(), twice.data());
    std::vector<float> fine(whole.count());
    expand(twice.data(), coarse2.dims(), 4, dims, fine.data());
    const Extent read = expansionSupport(block, whole, 2);
    std::vector<float> window;
    for (int k = read.lo(2); k <= read.hi(2); ++k)
      for (int j = read.lo(1); j <= read.hi(1); ++j)
        for (int i = read.lo(0); i <= read.hi(0); ++i)
          window.push_back(twice[coarse2.index(i, j, k)]);
    std::vector<float> blockFine(block.count()), expected;
    expand(window.data(), read, coarse2, 4, block, blockFine.data());
    for (int k = block.lo(2); k <= block.hi(2); ++k)
      for (int j = block.lo(1); j <= block.hi(1); ++j)
        for (int i = block.lo(0); i <= block.hi(0); ++i)
          expected.push_back(fine[whole.index(i, j, k)]);
    EXPECT_EQ(blockFine, expected) << "expanded block from " << block.lo(0) << " " << block.lo(1) << " " << block.lo(2);
  }
  // the coarse voxels of blocks that tile the volume tile the coarse grid
  std::size_t covered = 0;
  for (int x0 : { 3, 14, 15, 26 })
  {
    const int x1 = x0 == 3 ? 13 : x0 == 14 ? 14 : x0 == 15 ? 25 : 33;
    covered += coarseVoxelsOf(Extent(x0, x1, 0, 26, 5, 27), whole, 2).count();
  }
  EXPECT_EQ(covered, reducedExtent(whole, 2).count());
  // the odd-origin block reduced as a volume of its own samples its own every other voxel
  const Extent block(8, 18, 3, 11, 10, 20);
  const std::vector<float> alone = fineValues(block);
  std::vector<float> aloneReduced(countOf(reducedDims(block.dims())));
  reduce(alone.data(), block.dims(), aloneReduced.data());
  const Extent coarse = coarseVoxelsOf(block, whole, 1);
  EXPECT_NE(aloneReduced[0], reduced[coarseWhole.index(coarse.lo(0), coarse.lo(1), coarse.lo(2))]);
}
