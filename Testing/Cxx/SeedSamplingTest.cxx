#include "common/Errors.h"
#include "seeds/SeedSampling.h"

#include "ObliqueGrid.h"
#include "PieceSplit.h"
#include "ThreadCommunicator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::seeds;

namespace
{
// Background (1) with a box of class 2 and a thin plate of class 3 (2 voxels thick, along x).
std::vector<int> boxAndPlate(const Extent& e)
{
  std::vector<int> labels(e.count(), 1);
  for (int k = e.lo(2); k <= e.hi(2); ++k)
    for (int j = e.lo(1); j <= e.hi(1); ++j)
      for (int i = e.lo(0); i <= e.hi(0); ++i)
      {
        int c = 1;
        if (i >= 4 && i <= 15 && j >= 4 && j <= 15 && k >= 6 && k <= 25)
        {
          c = 2;
        }
        if (i >= 20 && i <= 21 && j >= 2 && j <= 28 && k >= 10 && k <= 20)
        {
          c = 3;
        }
        labels[e.index(i, j, k)] = c;
      }
  return labels;
}

bool interiorAtRadius(const std::vector<int>& labels, const Extent& e, int i, int j, int k, int r)
{
  const int c = labels[e.index(i, j, k)];
  for (int z = std::max(e.lo(2), k - r); z <= std::min(e.hi(2), k + r); ++z)
    for (int y = std::max(e.lo(1), j - r); y <= std::min(e.hi(1), j + r); ++y)
      for (int x = std::max(e.lo(0), i - r); x <= std::min(e.hi(0), i + r); ++x)
        if (labels[e.index(x, y, z)] != c)
        {
          return false;
        }
  return true;
}
} // namespace

TEST(SeedsFromLabels, SeedsLieOnTheChosenSlicesInsideTheirClass)
{
  const Extent e(0, 31, 0, 31, 0, 31);
  const auto labels = boxAndPlate(e);
  SeedSamplingParameters p;
  p.axis = 2;
  p.numberOfSlices = 3;
  p.erosionRadius = 2;
  p.fraction = 1.0;
  p.maxPerClassAndSlice = 0;
  std::vector<int> seeds(e.count(), -7);
  const auto result = seedsFromLabels(labels.data(), e, p, seeds.data());

  ASSERT_EQ(result.slices.size(), 3u);
  ASSERT_EQ(result.numberOfClasses, 3);
  EXPECT_TRUE(result.classesWithoutSeeds.empty());
  // all three classes appear only on slices 10..20: the slices are spread over that range
  for (int s : result.slices)
  {
    EXPECT_GE(s, 10);
    EXPECT_LE(s, 20);
  }
  EXPECT_EQ(std::set<int>(result.slices.begin(), result.slices.end()).size(), 3u);

  std::vector<std::size_t> counted(3, 0);
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i)
      {
        const int s = seeds[e.index(i, j, k)];
        ASSERT_GE(s, 0) << "every voxel is written";
        if (s == 0)
        {
          continue;
        }
        ++counted[static_cast<std::size_t>(s - 1)];
        ASSERT_NE(std::find(result.slices.begin(), result.slices.end(), k), result.slices.end());
        ASSERT_EQ(s, labels[e.index(i, j, k)]) << "a seed carries its voxel's class";
        if (s != 3)
        {
          ASSERT_TRUE(interiorAtRadius(labels, e, i, j, k, 2));
        }
      }
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_EQ(counted[static_cast<std::size_t>(c)], result.seedsPerClass[static_cast<std::size_t>(c)]);
    EXPECT_GT(counted[static_cast<std::size_t>(c)], 0u);
  }
  // box interior at radius 2 on one slice: (12 - 4)^2 voxels; fraction 1 keeps all of them
  EXPECT_EQ(result.seedsPerClass[1], 3u * 8u * 8u);
  // the plate is 2 voxels thick: too thin for radius 2, so it keeps its deepest voxels (depth 0
  // across the plate), i.e. every plate voxel on the slice: 2 x 27 per slice
  EXPECT_EQ(result.seedsPerClass[2], 3u * 2u * 27u);
}

TEST(SeedsFromLabels, FractionAndMaximumThinTheSeeds)
{
  const Extent e(0, 31, 0, 31, 0, 31);
  const auto labels = boxAndPlate(e);
  SeedSamplingParameters p;
  p.numberOfSlices = 2;
  p.erosionRadius = 1;
  p.fraction = 0.25;
  p.maxPerClassAndSlice = 0;
  std::vector<int> seeds(e.count());
  auto result = seedsFromLabels(labels.data(), e, p, seeds.data());
  // box interior at radius 1: 10 x 10 per slice; a quarter of it, rounded up
  EXPECT_EQ(result.seedsPerClass[1], 2u * 25u);

  p.fraction = 1.0;
  p.maxPerClassAndSlice = 7;
  result = seedsFromLabels(labels.data(), e, p, seeds.data());
  for (std::size_t c : result.seedsPerClass)
  {
    EXPECT_EQ(c, 14u);
  }
}

TEST(SeedsFromLabels, IsDeterministicForASeedAndVariesWithIt)
{
  const Extent e(0, 31, 0, 31, 0, 31);
  const auto labels = boxAndPlate(e);
  SeedSamplingParameters p;
  p.fraction = 0.3;
  std::vector<int> a(e.count()), b(e.count()), c(e.count());
  seedsFromLabels(labels.data(), e, p, a.data());
  seedsFromLabels(labels.data(), e, p, b.data());
  p.seed = 99;
  seedsFromLabels(labels.data(), e, p, c.data());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(SeedsFromLabels, ReportsClassesThatNoSliceHolds)
{
  // class 2 only on z = 0..3, class 3 only on z = 10..15: no z slice holds both
  const Extent e(0, 15, 0, 15, 0, 15);
  std::vector<int> labels(e.count(), 1);
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i)
      {
        if (k <= 3 && i < 8)
          labels[e.index(i, j, k)] = 2;
        if (k >= 10 && i >= 8)
          labels[e.index(i, j, k)] = 3;
      }
  SeedSamplingParameters p;
  p.numberOfSlices = 1;
  p.erosionRadius = 0;
  std::vector<int> seeds(e.count());
  const auto one = seedsFromLabels(labels.data(), e, p, seeds.data());
  ASSERT_EQ(one.classesWithoutSeeds.size(), 1u) << "one z slice holds class 2 or 3, never both";
  // with more slices, the slices holding the most classes are shared out and all are seeded
  p.numberOfSlices = 2;
  const auto two = seedsFromLabels(labels.data(), e, p, seeds.data());
  EXPECT_TRUE(two.classesWithoutSeeds.empty());
  ASSERT_EQ(two.slices.size(), 2u);
  EXPECT_LE(two.slices[0], 3);
  EXPECT_GE(two.slices[1], 10);
  // every y slice holds all classes
  p.numberOfSlices = 1;
  p.axis = 1;
  const auto alongY = seedsFromLabels(labels.data(), e, p, seeds.data());
  EXPECT_TRUE(alongY.classesWithoutSeeds.empty());
}

TEST(SeedsFromLabels, UnknownLabelsAreNeverSeededAndBadParametersAreRefused)
{
  const Extent e(0, 7, 0, 7, 0, 7);
  std::vector<int> labels(e.count(), 0);
  std::vector<int> seeds(e.count());
  SeedSamplingParameters p;
  EXPECT_THROW(seedsFromLabels(labels.data(), e, p, seeds.data()), InputError);
  labels[e.index(3, 3, 3)] = 2;
  p.erosionRadius = 0;
  const auto result = seedsFromLabels(labels.data(), e, p, seeds.data());
  EXPECT_EQ(result.seedsPerClass[1], 1u);
  EXPECT_EQ(std::count(seeds.begin(), seeds.end(), 0), static_cast<long>(e.count() - 1));
  p.axis = 3;
  EXPECT_THROW(seedsFromLabels(labels.data(), e, p, seeds.data()), InputError);
  p.axis = 2;
  p.fraction = 0.0;
  EXPECT_THROW(seedsFromLabels(labels.data(), e, p, seeds.data()), InputError);
  p.fraction = 1.0;
  p.numberOfSlices = 0;
  EXPECT_THROW(seedsFromLabels(labels.data(), e, p, seeds.data()), InputError);
}

// Each rank's piece of the seed volume equals the same voxels of the single-process result, and
// every rank reports the whole volume's slices and counts: for 2, 3 (uneven, split over two
// axes) and 5 ranks, pieces with the erosion radius as ghost layers, random thinning on.
TEST(SeedsFromLabels, PiecesOfManyRanksMakeTheSingleProcessSeeds)
{
  const Extent e(0, 31, 0, 30, 0, 29);
  const auto labels = boxAndPlate(e);
  for (int axis = 0; axis < 3; ++axis)
  {
    SeedSamplingParameters p;
    p.axis = axis;
    p.numberOfSlices = 3;
    p.erosionRadius = 2;
    p.fraction = 0.4;
    p.maxPerClassAndSlice = 25;
    p.seed = 7;
    std::vector<int> reference(e.count());
    const auto expected = seedsFromLabels(labels.data(), e, p, reference.data());
    for (int ranks : { 2, 3, 5 })
    {
      multirank::runRanks(ranks, [&](Communicator& comm) {
        const Extent piece = multirank::translatorPiece(e, comm.rank(), ranks);
        const Extent data = multirank::translatorPiece(e, comm.rank(), ranks, p.erosionRadius);
        const auto local = multirank::cropTo(labels, e, data);
        const PieceLayout layout = PieceLayout::gather(comm, e, piece);
        std::vector<int> seeds(piece.count(), -1);
        const auto result = seedsFromLabels(local.data(), data, piece, layout, p, comm, seeds.data());
        EXPECT_EQ(result.slices, expected.slices);
        EXPECT_EQ(result.seedsPerClass, expected.seedsPerClass);
        EXPECT_EQ(result.classesWithoutSeeds, expected.classesWithoutSeeds);
        EXPECT_EQ(seeds, multirank::cropTo(reference, e, piece)) << ranks << " ranks, rank " << comm.rank();
      });
    }
  }
}

TEST(SeedsFromLabels, RanksWithEmptyPiecesTakePartAndRefuseTogether)
{
  // 2 x 2 x 1 voxels on 6 ranks: the translator leaves some pieces empty
  const Extent e(0, 1, 0, 1, 0, 0);
  std::vector<int> labels{ 1, 2, 1, 2 };
  SeedSamplingParameters p;
  p.erosionRadius = 0;
  p.axis = 0;
  std::vector<int> reference(e.count());
  const auto expected = seedsFromLabels(labels.data(), e, p, reference.data());
  int failures = 0;
  std::mutex m;
  multirank::runRanks(6, [&](Communicator& comm) {
    const Extent piece = multirank::translatorPiece(e, comm.rank(), 6);
    const auto local = piece.empty() ? std::vector<int>() : multirank::cropTo(labels, e, piece);
    const PieceLayout layout = PieceLayout::gather(comm, e, piece);
    std::vector<int> seeds(piece.count());
    const auto result = seedsFromLabels(local.data(), piece, piece, layout, p, comm, seeds.data());
    EXPECT_EQ(result.seedsPerClass, expected.seedsPerClass);
    // no class at all: every rank throws, none waits for the others
    std::vector<int> none(local.size(), 0);
    try
    {
      seedsFromLabels(none.data(), piece, piece, layout, p, comm, seeds.data());
    }
    catch (const InputError&)
    {
      std::lock_guard<std::mutex> lock(m);
      ++failures;
    }
  });
  EXPECT_EQ(failures, 6);
}

TEST(PieceLayout, EveryVoxelHasOneOwnerWhateverTheOverlap)
{
  const Extent e(0, 20, 0, 9, 0, 13);
  for (int ranks : { 1, 2, 3, 4, 7 })
  {
    std::vector<Extent> pieces;
    for (int r = 0; r < ranks; ++r)
    {
      pieces.push_back(multirank::translatorPiece(e, r, ranks, r % 2));
    }
    std::vector<int> owners(e.count(), 0);
    std::uint64_t total = 0;
    for (int r = 0; r < ranks; ++r)
    {
      const PieceLayout layout(e, pieces, r);
      layout.forEachOwnedRun(e, [&](int j, int k, int x0, int x1) {
        for (int x = x0; x <= x1; ++x)
        {
          ++owners[e.index(x, j, k)];
          EXPECT_EQ(layout.owner(x, j, k), r);
        }
      });
      total += layout.ownedCount();
    }
    EXPECT_EQ(total, e.count());
    EXPECT_EQ(std::count(owners.begin(), owners.end(), 1), static_cast<long>(e.count()));
    EXPECT_TRUE(PieceLayout(e, pieces, 0).coversWhole());
  }
  // the whole volume on every rank: rank 0 owns it all
  const PieceLayout everywhere(e, { e, e, e }, 2);
  EXPECT_EQ(everywhere.ownedCount(), 0u);
  EXPECT_FALSE(PieceLayout(e, { Extent(0, 20, 0, 9, 0, 5) }, 0).coversWhole());
}

TEST(RasterizeStrokes, ThinLineMarksExactlyTheVoxelsAlongIt)
{
  const GridGeometry g(Extent(0, 19, 0, 9, 0, 9), { -1.0, 0.0, 0.0 }, { 0.5, 1.0, 1.0 });
  std::vector<int> seeds(g.whole().count(), 0);
  Stroke s;
  s.label = 2;
  // from x = 0 (i = 2) to x = 4 (i = 10) along row j = 3, k = 4
  s.points = { { 0.0, 3.0, 4.0 }, { 4.0, 3.0, 4.0 } };
  const auto covered = rasterizeStrokes({ s }, 0.0, g, g.whole(), seeds.data());
  ASSERT_EQ(covered.size(), 1u);
  // radius 0 becomes half the smallest spacing (0.25): only the row itself
  EXPECT_EQ(covered[0], 9u);
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 20; ++i)
      {
        const bool onLine = j == 3 && k == 4 && i >= 2 && i <= 10;
        EXPECT_EQ(seeds[g.whole().index(i, j, k)], onLine ? 2 : 0) << i << " " << j << " " << k;
      }
}

TEST(RasterizeStrokes, BallBrushLaterStrokesWinAndZeroErases)
{
  const GridGeometry g(Extent(0, 20, 0, 20, 0, 20), { 0.0, 0.0, 0.0 }, { 1.0, 1.0, 1.0 });
  std::vector<int> seeds(g.whole().count(), 0);
  Stroke dot;
  dot.label = 3;
  dot.points = { { 10.0, 10.0, 10.0 } };
  Stroke line;
  line.label = 4;
  line.points = { { 12.0, 0.0, 10.0 }, { 12.0, 20.0, 10.0 } };
  const auto covered = rasterizeStrokes({ dot, line }, 2.0, g, g.whole(), seeds.data());
  int ballOutsideLine = 0;
  for (int dz = -2; dz <= 2; ++dz)
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx)
        if (dx * dx + dy * dy + dz * dz <= 4 && (dx - 2) * (dx - 2) + dz * dz > 4)
          ++ballOutsideLine;
  // the ball of radius 2 around a voxel centre covers 33 voxel centres
  EXPECT_EQ(covered[0], 33u);
  // a cylinder of radius 2 along y: 13 voxels per cross-section, 21 cross-sections
  EXPECT_EQ(covered[1], 21u * 13u);
  EXPECT_EQ(seeds[g.whole().index(10, 10, 10)], 4) << "the later stroke wins";
  EXPECT_EQ(seeds[g.whole().index(9, 10, 10)], 3);
  EXPECT_EQ(std::count(seeds.begin(), seeds.end(), 3), ballOutsideLine);
  EXPECT_GT(ballOutsideLine, 10);

  Stroke eraser;
  eraser.label = 0;
  eraser.points = { { 11.0, 0.0, 10.0 }, { 11.0, 20.0, 10.0 } };
  rasterizeStrokes({ eraser }, 5.0, g, g.whole(), seeds.data());
  EXPECT_EQ(std::count(seeds.begin(), seeds.end(), 0), static_cast<long>(g.whole().count()));
}

TEST(RasterizeStrokes, StrokesOutsideThePieceTouchNothing)
{
  const GridGeometry g(Extent(0, 9, 0, 9, 0, 9), { 0.0, 0.0, 0.0 }, { 1.0, 1.0, 1.0 });
  std::vector<int> seeds(g.whole().count(), 0);
  Stroke far;
  far.points = { { 50, 50, 50 }, { 60, 50, 50 } };
  const auto covered = rasterizeStrokes({ far }, 1.0, g, g.whole(), seeds.data());
  EXPECT_EQ(covered[0], 0u);
  EXPECT_EQ(std::count(seeds.begin(), seeds.end(), 0), 1000);
  EXPECT_THROW(rasterizeStrokes({ far }, -1.0, g, g.whole(), seeds.data()), InputError);
}

// Scribble on a volume rotated 30 degrees about z painted beside the stroke (it
// read origin and spacing, not the direction); item 7: a segment from inside the volume to
// x = 3e9 painted nothing (its voxel range overflowed an int).
TEST(RasterizeStrokes, ObliqueGridsAndFarSegments)
{
  const GridGeometry g = obliqueGrid(Extent::fromDimensions(20, 16, 8), { 1.0, 2.0, 3.0 }, { 1.0, 1.2, 1.5 }, 30.0);
  std::vector<int> seeds(g.whole().count(), 0);
  Stroke dot;
  dot.points = { g.point(10, 5, 4) };
  const auto covered = rasterizeStrokes({ dot }, 0.0, g, g.whole(), seeds.data());
  EXPECT_EQ(covered[0], 1u);
  EXPECT_EQ(seeds[g.whole().index(10, 5, 4)], 1);

  const GridGeometry cube(Extent::fromDimensions(16, 16, 16), { 0.0, 0.0, 0.0 }, { 1.0, 1.0, 1.0 });
  std::vector<int> far(cube.whole().count(), 0), near(cube.whole().count(), 0);
  Stroke outwards, inside;
  outwards.points = { { 8.0, 8.0, 8.0 }, { 3e9, 8.0, 8.0 } };
  inside.points = { { 8.0, 8.0, 8.0 }, { 40.0, 8.0, 8.0 } };
  // a tube of radius 1 (5 voxel centres per cross-section) from i = 8 to 15, and voxel 7 at its cap
  EXPECT_EQ(rasterizeStrokes({ outwards }, 1.0, cube, cube.whole(), far.data())[0], 8u * 5u + 1u);
  rasterizeStrokes({ inside }, 1.0, cube, cube.whole(), near.data());
  EXPECT_EQ(far, near);
}

// The fuzz harness's far_strokes (seed 11): Scribble segments from inside the volume to a point
// far outside along several axes at once painted nothing.
TEST(RasterizeStrokes, SegmentsFromInsideToFarOnSeveralAxesPaintTheirPartInside)
{
  struct Case
  {
    std::array<int, 3> dims;
    std::array<double, 3> spacing;
    std::array<double, 3> inside, far;
    double radius;
  };
  const Case cases[] = {
    { { 16, 8, 16 }, { 1.0, 1.0, 1.0 }, { 9.42672692134989, 2.300952274489647, 9.513821515245361 },
      { 1e30, 2.5e9, -3e9 }, 0.0 }, // case 376
    { { 16, 16, 16 }, { 1e-12, 1.0, 1.0 }, { 1.2629481659844771e-11, 6.7484189278968625, 2.8134286703692797 },
      { -1e300, 1e300, 3e9 }, 1e-300 }, // case 539
    { { 8, 8, 4 }, { 1e-12, 1.0, 1.0 }, { 3.592844587642405e-12, 0.1440208284670187, 1.66638565604578 },
      { 1e300, 0.1440208284670187, 1.66638565604578 }, 1e-300 }, // case 27, first stroke
    { { 16, 4, 8 }, { 1e-12, 1.0, 1.0 }, { 1.1949054961925179e-11, 0.37212527999579637, 1.1886185699120078 },
      { 1.1949054961925179e-11, 0.37212527999579637, 1e30 }, 0.0 }, // case 474, first stroke
  };
  for (const Case& c : cases)
  {
    const GridGeometry g(Extent::fromDimensions(c.dims[0], c.dims[1], c.dims[2]), { 0.0, 0.0, 0.0 }, c.spacing);
    std::vector<int> seeds(g.whole().count(), 0);
    Stroke s;
    s.points = { c.inside, c.far };
    const auto covered = rasterizeStrokes({ s }, c.radius, g, g.whole(), seeds.data());
    EXPECT_GT(covered[0], 0u) << "from (" << c.inside[0] << ", " << c.inside[1] << ", " << c.inside[2] << ") to ("
                              << c.far[0] << ", " << c.far[1] << ", " << c.far[2] << ")";
  }
}
