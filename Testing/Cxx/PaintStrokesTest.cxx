#include "common/Errors.h"
#include "seeds/LabelCounts.h"
#include "seeds/PaintStrokes.h"

#include "ObliqueGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::seeds;

namespace
{
const std::vector<std::string> ThreeClasses = { "background", "cell", "membrane" };

GridGeometry makeGrid(int nx, int ny, int nz, std::array<double, 3> spacing = { 1, 1, 1 },
  std::array<double, 3> origin = { 0, 0, 0 })
{
  return GridGeometry(Extent::fromDimensions(nx, ny, nz), origin, spacing);
}

// kind, class, radius, axis, points...
std::vector<double> stroke(int kind, int label, double radius, int axis,
  const std::vector<std::array<double, 3>>& points)
{
  std::vector<double> v = { double(kind), double(label), radius, double(axis), double(points.size()) };
  for (const auto& p : points)
  {
    v.insert(v.end(), p.begin(), p.end());
  }
  return v;
}

std::vector<double> grow(int label, int axis, std::array<double, 3> p, double tolerance, double maxRadius)
{
  std::vector<double> v = stroke(2, label, 0.0, axis, { p });
  v.push_back(tolerance);
  v.push_back(maxRadius);
  return v;
}

std::vector<double> concat(std::initializer_list<std::vector<double>> parts)
{
  std::vector<double> all;
  for (const auto& p : parts)
  {
    all.insert(all.end(), p.begin(), p.end());
  }
  return all;
}

std::vector<int> paint(const std::vector<double>& list, const GridGeometry& g, PaintResult* result = nullptr,
  const float* intensity = nullptr, double sd = 0.0)
{
  const StrokeList parsed = parseStrokes(list, ThreeClasses);
  EXPECT_TRUE(parsed.problems.empty()) << (parsed.problems.empty() ? "" : parsed.problems[0].message);
  std::vector<int> seeds(g.whole().count(), 0);
  PaintResult r = paintStrokes(parsed.strokes, g, g.whole(), seeds.data(), intensity, sd);
  if (result)
  {
    *result = r;
  }
  return seeds;
}

// voxel indices (i, j, k) that hold `label`
std::vector<std::array<int, 3>> voxelsOf(const std::vector<int>& seeds, const Extent& e, int label)
{
  std::vector<std::array<int, 3>> out;
  for (int k = e.lo(2); k <= e.hi(2); ++k)
    for (int j = e.lo(1); j <= e.hi(1); ++j)
      for (int i = e.lo(0); i <= e.hi(0); ++i)
        if (seeds[e.index(i, j, k)] == label)
        {
          out.push_back({ i, j, k });
        }
  return out;
}

// index of the voxel whose cell holds coordinate x along axis d (of an axis-aligned grid)
int cellOf(const GridGeometry& g, int d, double x)
{
  return static_cast<int>(std::floor(static_cast<double>(g.toIndex({ x, x, x })[d]) + 0.5));
}

// True when the voxels form one 8-connected set in their (single) slice normal to `axis`.
bool connectedInSlice(const std::vector<std::array<int, 3>>& voxels, int axis)
{
  if (voxels.empty())
  {
    return false;
  }
  std::set<std::array<int, 3>> left(voxels.begin(), voxels.end());
  std::vector<std::array<int, 3>> stack = { *left.begin() };
  left.erase(left.begin());
  while (!stack.empty())
  {
    const auto v = stack.back();
    stack.pop_back();
    for (auto it = left.begin(); it != left.end();)
    {
      bool near = true;
      for (int d = 0; d < 3; ++d)
      {
        near = near && std::abs((*it)[d] - v[d]) <= (d == axis ? 0 : 1);
      }
      if (near)
      {
        stack.push_back(*it);
        it = left.erase(it);
      }
      else
      {
        ++it;
      }
    }
  }
  return left.empty();
}
} // namespace

TEST(PaintStrokes, BrushPaintsOnlyTheNearestSliceAtSeveralPositions)
{
  const GridGeometry g = makeGrid(24, 20, 16);
  for (double z : { 0.0, 3.2, 7.49, 7.51, 11.0, 15.4 })
  {
    const auto seeds = paint(stroke(0, 2, 1.5, 2, { { 3, 4, z }, { 15, 12, z } }), g);
    const auto voxels = voxelsOf(seeds, g.whole(), 2);
    ASSERT_FALSE(voxels.empty()) << "z " << z;
    const int expected = static_cast<int>(std::lround(z));
    for (const auto& v : voxels)
    {
      EXPECT_EQ(v[2], expected) << "z " << z;
    }
    EXPECT_TRUE(connectedInSlice(voxels, 2));
  }
}

TEST(PaintStrokes, DiscIsTheInPlaneDistanceOrTheCellUnderThePoint)
{
  const GridGeometry g = makeGrid(21, 21, 21);
  const std::array<double, 3> c = { 10.3, 9.6, 4.8 }; // slice 5
  const double r = 3.2;
  for (int axis = 0; axis < 3; ++axis)
  {
    const auto seeds = paint(stroke(0, 3, r, axis, { c }), g);
    std::size_t expected = 0;
    const int slice = cellOf(g, axis, c[axis]);
    for (int k = 0; k < 21; ++k)
      for (int j = 0; j < 21; ++j)
        for (int i = 0; i < 21; ++i)
        {
          const int ijk[3] = { i, j, k };
          double d2 = 0.0;
          bool under = true;
          for (int d = 0; d < 3; ++d)
          {
            if (d != axis)
            {
              d2 += (ijk[d] - c[d]) * (ijk[d] - c[d]);
              under = under && ijk[d] == cellOf(g, d, c[d]);
            }
          }
          const bool in = ijk[axis] == slice && (d2 <= r * r || under);
          expected += in;
          EXPECT_EQ(seeds[g.whole().index(i, j, k)] == 3, in) << i << " " << j << " " << k << " axis " << axis;
        }
    EXPECT_GT(expected, 25u);
  }
}

TEST(PaintStrokes, RadiusZeroCoversTheVoxelsUnderTheStrokeOnAnAnisotropicGrid)
{
  // The case that lost strokes before: spacing 1.62 x 1.48 x 2.54, a stroke between voxel planes.
  const GridGeometry g = makeGrid(30, 28, 20, { 1.62, 1.48, 2.54 }, { -3.0, 2.0, 10.0 });
  for (int axis = 0; axis < 3; ++axis)
  {
    for (double offset : { 0.0, 0.3, 0.49, 0.51, 0.9 }) // fraction of a spacing past slice 7's plane
    {
      const double plane = g.point(7, 7, 7)[axis] + offset * g.voxelSize(axis);
      std::array<double, 3> a = { 2.0, 6.0, 17.0 }, b = { 38.0, 36.0, 55.0 }, m = { 20.0, 20.0, 30.0 };
      a[axis] = b[axis] = m[axis] = plane;
      for (double radius : { 0.0, 0.2 })
      {
        const auto seeds = paint(stroke(0, 1, radius, axis, { a, m, b }), g);
        const auto voxels = voxelsOf(seeds, g.whole(), 1);
        ASSERT_FALSE(voxels.empty());
        const int slice = offset < 0.5 ? 7 : 8;
        for (const auto& v : voxels)
        {
          ASSERT_EQ(v[axis], slice) << "axis " << axis << " offset " << offset;
        }
        EXPECT_TRUE(connectedInSlice(voxels, axis)) << "axis " << axis << " offset " << offset;
        // every point of the polyline lies in a painted voxel's cell
        for (int q = 0; q <= 200; ++q)
        {
          const double t = q / 200.0;
          const auto& p0 = t < 0.5 ? a : m;
          const auto& p1 = t < 0.5 ? m : b;
          const double u = t < 0.5 ? 2 * t : 2 * t - 1;
          int ijk[3];
          for (int d = 0; d < 3; ++d)
          {
            ijk[d] = d == axis ? slice : cellOf(g, d, p0[d] + u * (p1[d] - p0[d]));
          }
          if (g.whole().contains(ijk[0], ijk[1], ijk[2]))
          {
            EXPECT_EQ(seeds[g.whole().index(ijk[0], ijk[1], ijk[2])], 1) << "axis " << axis << " t " << t;
          }
        }
      }
    }
  }
}

TEST(PaintStrokes, ThreeDimensionalStrokeIsABallAroundThePolyline)
{
  const GridGeometry g = makeGrid(16, 16, 16, { 1.0, 1.0, 2.0 });
  const std::array<double, 3> c = { 7.2, 8.1, 15.3 };
  const double r = 3.1;
  const auto seeds = paint(stroke(0, 2, r, -1, { c }), g);
  std::size_t expected = 0;
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i)
      {
        const auto x = g.point(i, j, k);
        const double d2 = (x[0] - c[0]) * (x[0] - c[0]) + (x[1] - c[1]) * (x[1] - c[1]) + (x[2] - c[2]) * (x[2] - c[2]);
        const bool under = i == cellOf(g, 0, c[0]) && j == cellOf(g, 1, c[1]) && k == cellOf(g, 2, c[2]);
        const bool in = d2 <= r * r || under;
        expected += in;
        EXPECT_EQ(seeds[g.whole().index(i, j, k)] == 2, in);
      }
  std::set<int> slices;
  for (const auto& v : voxelsOf(seeds, g.whole(), 2))
  {
    slices.insert(v[2]);
  }
  EXPECT_GE(slices.size(), 3u); // a 3D stroke spans slices
  EXPECT_GT(expected, 30u);
}

TEST(PaintStrokes, LaterStrokesWinAndEraseClearsAllOrOneClass)
{
  const GridGeometry g = makeGrid(20, 20, 5);
  const auto a = stroke(0, 2, 2.0, 2, { { 3, 10, 2 }, { 16, 10, 2 } });
  const auto b = stroke(0, 3, 2.0, 2, { { 10, 3, 2 }, { 10, 16, 2 } });
  const auto both = paint(concat({ a, b }), g);
  EXPECT_EQ(both[g.whole().index(10, 10, 2)], 3);
  EXPECT_EQ(both[g.whole().index(4, 10, 2)], 2);

  const auto eraseAll = paint(concat({ a, b, stroke(1, 0, 3.0, 2, { { 10, 10, 2 } }) }), g);
  EXPECT_EQ(eraseAll[g.whole().index(10, 10, 2)], 0);
  EXPECT_EQ(eraseAll[g.whole().index(8, 10, 2)], 0);
  EXPECT_EQ(eraseAll[g.whole().index(4, 10, 2)], 2);

  const auto eraseCells = paint(concat({ a, b, stroke(1, 2, 20.0, 2, { { 10, 10, 2 } }) }), g);
  EXPECT_TRUE(voxelsOf(eraseCells, g.whole(), 2).empty());
  EXPECT_EQ(voxelsOf(eraseCells, g.whole(), 3).size(), voxelsOf(both, g.whole(), 3).size());

  // erasing on another slice changes nothing
  const auto elsewhere = paint(concat({ a, b, stroke(1, 0, 20.0, 2, { { 10, 10, 3 } }) }), g);
  EXPECT_EQ(elsewhere, both);
}

TEST(PaintStrokes, RegionGrowStaysInItsSliceOrGrowsIn3D)
{
  const GridGeometry g = makeGrid(20, 20, 10);
  std::vector<float> intensity(g.whole().count(), 0.0f);
  // a bright box 5..12 x 5..12 x 2..7, a bright bar elsewhere not connected to it
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 20; ++i)
      {
        const bool box = i >= 5 && i <= 12 && j >= 5 && j <= 12 && k >= 2 && k <= 7;
        const bool bar = i >= 16 && j >= 2 && j <= 17;
        intensity[g.whole().index(i, j, k)] = (box || bar) ? 1.0f : 0.02f * ((i + j + k) % 3);
      }
  const double sd = standardDeviation(intensity.data(), intensity.size());
  ASSERT_GT(sd, 0.3);

  const auto slice = paint(grow(2, 2, { 8.2, 9.0, 4.1 }, 0.2, 0.0), g, nullptr, intensity.data(), sd);
  const auto inSlice = voxelsOf(slice, g.whole(), 2);
  EXPECT_EQ(inSlice.size(), 64u);
  for (const auto& v : inSlice)
  {
    EXPECT_EQ(v[2], 4);
    EXPECT_TRUE(v[0] >= 5 && v[0] <= 12 && v[1] >= 5 && v[1] <= 12);
  }

  const auto volume = paint(grow(3, -1, { 8.2, 9.0, 4.1 }, 0.2, 0.0), g, nullptr, intensity.data(), sd);
  EXPECT_EQ(voxelsOf(volume, g.whole(), 3).size(), 8u * 8u * 6u);

  // maxRadius bounds the grow (world distance from the point, in the slice)
  const auto bounded = paint(grow(2, 2, { 8.0, 8.0, 4.0 }, 0.2, 2.0), g, nullptr, intensity.data(), sd);
  for (const auto& v : voxelsOf(bounded, g.whole(), 2))
  {
    EXPECT_LE((v[0] - 8) * (v[0] - 8) + (v[1] - 8) * (v[1] - 8), 4);
  }
  EXPECT_EQ(voxelsOf(bounded, g.whole(), 2).size(), 13u);

  // a large tolerance takes the dark background too, but not across another slice
  const auto loose = paint(grow(1, 2, { 1.0, 1.0, 0.0 }, 0.5, 0.0), g, nullptr, intensity.data(), sd);
  for (const auto& v : voxelsOf(loose, g.whole(), 1))
  {
    EXPECT_EQ(v[2], 0);
  }
  EXPECT_EQ(voxelsOf(loose, g.whole(), 1).size(), 20u * 20u - 4u * 16u);
}

TEST(PaintStrokes, PiecesPaintTheirPartOfTheWhole)
{
  const GridGeometry g = makeGrid(24, 20, 12);
  const auto list = concat({ stroke(0, 2, 2.5, 2, { { 1, 1, 6 }, { 22, 18, 6 } }),
    stroke(0, 3, 1.0, 0, { { 11, 2, 1 }, { 11, 18, 10 } }), stroke(0, 1, 3.0, -1, { { 12, 10, 6 } }),
    stroke(1, 0, 1.0, 2, { { 12, 10, 6 } }) });
  const auto whole = paint(list, g);
  const StrokeList parsed = parseStrokes(list, ThreeClasses);
  for (const Extent piece : { Extent(0, 11, 0, 19, 0, 11), Extent(12, 23, 0, 9, 0, 5), Extent(5, 17, 3, 15, 6, 6) })
  {
    std::vector<int> seeds(piece.count(), 0);
    const PaintResult r = paintStrokes(parsed.strokes, g, piece, seeds.data());
    EXPECT_TRUE(r.problems.empty());
    for (int k = piece.lo(2); k <= piece.hi(2); ++k)
      for (int j = piece.lo(1); j <= piece.hi(1); ++j)
        for (int i = piece.lo(0); i <= piece.hi(0); ++i)
          ASSERT_EQ(seeds[piece.index(i, j, k)], whole[g.whole().index(i, j, k)]);
  }
}

TEST(PaintStrokes, StrokesOutsideTheVolumeAreReportedByIndexAndChangeNothing)
{
  const GridGeometry g = makeGrid(10, 10, 10, { 1, 1, 1 }, { 5, 5, 5 });
  const auto list = concat({ stroke(0, 2, 1.0, 2, { { 8, 8, 9 } }), stroke(0, 2, 1.0, 2, { { 8, 8, 30 } }),
    stroke(0, 3, 1.0, -1, { { 40, 40, 40 }, { 60, 40, 40 } }), stroke(0, 3, 1.0, 2, { { 8, 12, 9 } }) });
  const StrokeList parsed = parseStrokes(list, ThreeClasses);
  ASSERT_EQ(parsed.strokes.size(), 4u);
  std::vector<int> seeds(g.whole().count(), 0);
  const PaintResult r = paintStrokes(parsed.strokes, g, g.whole(), seeds.data());
  ASSERT_EQ(r.problems.size(), 2u);
  EXPECT_EQ(r.problems[0].stroke, 1u);
  EXPECT_NE(r.problems[0].message.find("stroke 1 (brush) lies outside the volume: it is on slice 25 along z"),
    std::string::npos)
    << r.problems[0].message;
  EXPECT_EQ(r.problems[1].stroke, 2u);
  EXPECT_NE(r.problems[1].message.find("bounds 5..14"), std::string::npos) << r.problems[1].message;
  EXPECT_EQ(seeds[g.whole().index(3, 3, 4)], 2);
  EXPECT_EQ(seeds[g.whole().index(3, 7, 4)], 3);

  // a piece that misses a stroke inside the volume reports nothing
  const Extent piece(0, 9, 0, 9, 0, 1);
  std::vector<int> part(piece.count(), 0);
  const PaintResult rp = paintStrokes({ parsed.strokes[0] }, g, piece, part.data());
  EXPECT_TRUE(rp.problems.empty());

  // region grow outside
  std::vector<float> intensity(g.whole().count(), 1.0f);
  const StrokeList outside = parseStrokes(grow(2, 2, { 0, 0, 9 }, 1, 0), ThreeClasses);
  std::vector<int> s2(g.whole().count(), 0);
  const PaintResult rg = paintStrokes(outside.strokes, g, g.whole(), s2.data(), intensity.data(), 0.0);
  ASSERT_EQ(rg.problems.size(), 1u);
  EXPECT_NE(rg.problems[0].message.find("stroke 0 (region grow) starts at"), std::string::npos);
}

TEST(PaintStrokes, MalformedListsNameTheStrokeAndKeepTheValidOnes)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto good = stroke(0, 2, 1.0, 2, { { 1, 1, 1 } });
  struct Case
  {
    std::vector<double> list;
    std::size_t valid;
    std::size_t badStroke;
    std::string text;
  };
  std::vector<double> nanCoordinate = stroke(0, 2, 1.0, 2, { { 1, nan, 1 } });
  std::vector<double> twoPointGrow = stroke(2, 2, 0.0, 2, { { 1, 1, 1 }, { 2, 2, 2 } });
  twoPointGrow.push_back(1.0);
  twoPointGrow.push_back(0.0);
  const std::vector<Case> cases = {
    { concat({ good, nanCoordinate, good }), 2, 1, "stroke 1 (brush) holds nan at its value 6" },
    { concat({ good, stroke(0, 4, 1.0, 2, { { 1, 1, 1 } }), good }), 2, 1,
      "stroke 1 (brush) has class 4, but ClassNames names 3 classes (1 background, 2 cell, 3 membrane): add a "
      "name for class 4" },
    { concat({ good, stroke(0, 0, 1.0, 2, { { 1, 1, 1 } }), good }), 2, 1, "has class 0" },
    { concat({ good, stroke(0, 2, -1.0, 2, { { 1, 1, 1 } }), good }), 2, 1, "has radius -1" },
    { concat({ good, stroke(0, 2, 1.0, 3, { { 1, 1, 1 } }), good }), 2, 1, "has axis 3" },
    { concat({ good, { 0, 2.5, 1, 2, 1, 1, 1, 1 }, good }), 2, 1, "has class 2.5" },
    { concat({ good, twoPointGrow, good }), 2, 1, "has 2 points; a region grow has exactly one" },
    { concat({ good, stroke(7, 2, 1.0, 2, { { 1, 1, 1 } }), good }), 1, 1,
      "stroke 1 has kind 7; a kind is 0 (brush), 1 (erase) or 2 (region grow). Strokes from 1 on are ignored" },
    { concat({ good, { 0, 2, 1, 2, 3, 1, 1, 1, 2, 2 } }), 1, 1,
      "stroke 1 (brush, 3 points) needs 14 values but the list has only 10 left" },
    { concat({ good, { 0, 2, 1, 2, nan, 1, 1, 1 } }), 1, 1, "has nan as its number of points" },
    { concat({ good, good, { 0, 2, 1 } }), 2, 2, "stroke 2 has only 3 of the 5 values" },
  };
  for (const Case& c : cases)
  {
    const StrokeList parsed = parseStrokes(c.list, ThreeClasses);
    EXPECT_EQ(parsed.strokes.size(), c.valid) << c.text;
    ASSERT_EQ(parsed.problems.size(), 1u) << c.text;
    EXPECT_EQ(parsed.problems[0].stroke, c.badStroke) << c.text;
    EXPECT_NE(parsed.problems[0].message.find(c.text), std::string::npos)
      << "expected '" << c.text << "' in: " << parsed.problems[0].message;
    for (const auto& s : parsed.strokes)
    {
      EXPECT_NE(s.index, c.badStroke);
    }
  }
}

TEST(PaintStrokes, ClassesWithoutNamesAndRepeatedNames)
{
  const std::vector<std::string> names = { "background", " ", "cell", "cell" };
  const auto problems = checkClassNames(names);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].message.find("class 2 has no name in ClassNames"), std::string::npos);
  EXPECT_NE(problems[1].message.find("classes 3 and 4 are both named 'cell'"), std::string::npos);
  const StrokeList parsed = parseStrokes(
    concat({ stroke(0, 2, 1.0, 2, { { 1, 1, 1 } }), stroke(0, 3, 1.0, 2, { { 1, 1, 1 } }) }), names);
  EXPECT_EQ(parsed.strokes.size(), 1u);
  ASSERT_EQ(parsed.problems.size(), 1u);
  EXPECT_NE(parsed.problems[0].message.find("stroke 0 (brush) has class 2, which has no name in ClassNames"),
    std::string::npos)
    << parsed.problems[0].message;
}

TEST(PaintStrokes, StandardDeviationIgnoresNonFiniteValues)
{
  std::vector<float> v = { 1, 2, 3, 4, std::numeric_limits<float>::quiet_NaN(), 5 };
  EXPECT_NEAR(standardDeviation(v.data(), v.size()), std::sqrt(2.0), 1e-12);
  EXPECT_EQ(standardDeviation(v.data(), 0), 0.0);
}

// ---- the second audit: oblique grids, far and huge strokes -------------------------------------

// On a volume rotated 30 degrees about z a stroke at the world position of
// voxel (10, 5, 4) painted voxel (6, 8, 4): origin and spacing were read, the direction not.
TEST(PaintStrokes, ObliqueGridPaintsTheVoxelsUnderTheStroke)
{
  const GridGeometry g = obliqueGrid(Extent::fromDimensions(20, 16, 8), { 1.0, 2.0, 3.0 }, { 1.0, 1.2, 1.5 }, 30.0);
  const auto at = g.point(10, 5, 4);
  for (int axis : { 2, 0, -1 })
  {
    const auto seeds = paint(stroke(0, 1, 0.0, axis, { at }), g);
    const auto voxels = voxelsOf(seeds, g.whole(), 1);
    ASSERT_EQ(voxels.size(), 1u) << "axis " << axis;
    EXPECT_EQ(voxels[0], (std::array<int, 3>{ 10, 5, 4 })) << "axis " << axis;
  }
  // a slice stroke along the image's x axis paints that row of voxels, on the image's slice
  const auto row = voxelsOf(paint(stroke(0, 2, 0.0, 2, { g.point(3, 7, 2), g.point(15, 7, 2) }), g), g.whole(), 2);
  ASSERT_EQ(row.size(), 13u);
  for (const auto& v : row)
  {
    EXPECT_TRUE(v[1] == 7 && v[2] == 2 && v[0] >= 3 && v[0] <= 15) << v[0] << " " << v[1] << " " << v[2];
  }
}

// The radius is in world units whatever the direction: a 3D dab, a slice stroke and a region grow
// on the oblique grid paint the voxels they paint on the same grid without the rotation.
TEST(PaintStrokes, ObliqueGridKeepsWorldRadii)
{
  const Extent whole = Extent::fromDimensions(20, 16, 8);
  const GridGeometry oblique = obliqueGrid(whole, { 1.0, 2.0, 3.0 }, { 1.0, 1.2, 1.5 }, 30.0);
  const GridGeometry straight = makeGrid(20, 16, 8, { 1.0, 1.2, 1.5 }, { 1.0, 2.0, 3.0 });
  for (int axis : { -1, 2, 1 })
  {
    const auto a = voxelsOf(paint(stroke(0, 1, 2.6, axis, { oblique.point(9, 8, 4), oblique.point(12, 6, 4) }), oblique),
      whole, 1);
    const auto b = voxelsOf(
      paint(stroke(0, 1, 2.6, axis, { straight.point(9, 8, 4), straight.point(12, 6, 4) }), straight), whole, 1);
    EXPECT_GT(a.size(), 20u) << "axis " << axis;
    EXPECT_EQ(a, b) << "axis " << axis;
    // the wand (a region grow) starts at the voxel under its point and keeps maxRadius in world units
    const std::vector<float> flat(whole.count(), 1.0f);
    const auto ga = voxelsOf(paint(grow(1, axis, oblique.point(10, 8, 4), 1.0, 3.1), oblique, nullptr, flat.data(), 1.0),
      whole, 1);
    const auto gb = voxelsOf(
      paint(grow(1, axis, straight.point(10, 8, 4), 1.0, 3.1), straight, nullptr, flat.data(), 1.0), whole, 1);
    EXPECT_GT(ga.size(), 10u) << "axis " << axis;
    EXPECT_EQ(ga, gb) << "axis " << axis;
  }
}

// Item 7: a dab at x = 3e9 on a 16^3 volume ran 45-48 s (a 3D dab of radius 2 > 120 s) before it
// was reported, and the report printed overflowed numbers.
TEST(PaintStrokes, FarStrokesAreReportedWithTheirRealCoordinates)
{
  const GridGeometry g = makeGrid(16, 16, 16);
  for (int axis : { 2, -1 })
  {
    PaintResult r;
    const auto seeds = paint(stroke(0, 1, 2.0, axis, { { 3e9, 5, 5 } }), g, &r);
    EXPECT_TRUE(voxelsOf(seeds, g.whole(), 1).empty());
    ASSERT_EQ(r.problems.size(), 1u) << "axis " << axis;
    const std::string& m = r.problems[0].message;
    EXPECT_NE(m.find("lies outside the volume"), std::string::npos) << m;
    EXPECT_NE(m.find("3e+09"), std::string::npos) << m;
    EXPECT_EQ(m.find("-1294967296"), std::string::npos) << m;
    EXPECT_EQ(m.find("2e+09"), std::string::npos) << m;
  }
  // a slice stroke on a slice far away: the slice as it is, not clamped to 2e9
  PaintResult r;
  paint(stroke(0, 1, 1.0, 2, { { 5, 5, 3e9 } }), g, &r);
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_NE(r.problems[0].message.find("it is on slice 3e+09 along z, but the volume has slices 0..15"),
    std::string::npos)
    << r.problems[0].message;
  // a region grow far away
  std::vector<float> intensity(g.whole().count(), 1.0f);
  const StrokeList grows = parseStrokes(grow(2, -1, { 3e9, 5, 5 }, 1, 0), ThreeClasses);
  std::vector<int> seeds(g.whole().count(), 0);
  const PaintResult rg = paintStrokes(grows.strokes, g, g.whole(), seeds.data(), intensity.data(), 1.0);
  ASSERT_EQ(rg.problems.size(), 1u);
  EXPECT_NE(rg.problems[0].message.find("voxel (3e+09, 5, 5)"), std::string::npos) << rg.problems[0].message;
}

// A script's slice stroke whose points are not on one slice (the fuzz harness's far_strokes, seed
// 3 case 239: a z stroke from z 5.79 to z 2.5e9) is painted on the slice nearest to their mean,
// 1.25e9: the message printed "on slice 1.25e+09", a number nobody gave. It now names the
// points' slices, where the slice comes from and what would work.
TEST(PaintStrokes, SliceStrokeOffItsPointsSlicesNamesThemAndTheMean)
{
  const GridGeometry g = makeGrid(8, 16, 8);
  PaintResult r;
  const auto seeds = paint(stroke(0, 1, 1.0, 2, { { 3, 4, 5.79 }, { 3, 4, 2.5e9 } }), g, &r);
  EXPECT_TRUE(voxelsOf(seeds, g.whole(), 1).empty());
  ASSERT_EQ(r.problems.size(), 1u);
  const std::string& m = r.problems[0].message;
  EXPECT_NE(m.find("stroke 0 (brush) lies outside the volume: its points are on slices 6..2.5e+09 along z, and a "
                   "stroke on axis 2 paints the one slice nearest to their mean, 1.25e+09, but the volume has "
                   "slices 0..7 (bounds 0..7 x 0..15 x 0..7); it changed nothing: give its points one z inside "
                   "the volume, or axis -1 for a 3D stroke."),
    std::string::npos)
    << m;
  // points on one slice keep the short form
  PaintResult one;
  paint(stroke(0, 1, 1.0, 2, { { 3, 4, 30 }, { 5, 6, 30.2 } }), g, &one);
  ASSERT_EQ(one.problems.size(), 1u);
  EXPECT_NE(one.problems[0].message.find("it is on slice 30 along z, but the volume has slices 0..7 (bounds"),
    std::string::npos)
    << one.problems[0].message;
}

// Item 7: a segment from inside the volume to x = 3e9 painted nothing; item 6: a 3D stroke with
// ends at +-1e300 lost its radius (only the voxels its line crosses). Both paint what their
// part inside the volume paints.
TEST(PaintStrokes, StrokesReachingFarOutsidePaintTheirPartInside)
{
  const GridGeometry g = makeGrid(16, 16, 16);
  const auto half = voxelsOf(paint(stroke(0, 1, 0.0, 2, { { 8, 8, 8 }, { 3e9, 8, 8 } }), g), g.whole(), 1);
  EXPECT_EQ(half.size(), 8u);
  const auto inside = voxelsOf(paint(stroke(0, 1, 0.0, 2, { { 8, 8, 8 }, { 40, 8, 8 } }), g), g.whole(), 1);
  EXPECT_EQ(half, inside);

  const auto huge = voxelsOf(paint(stroke(0, 1, 3.0, -1, { { -1e300, 8, 8 }, { 1e300, 8, 8 } }), g), g.whole(), 1);
  const auto tube = voxelsOf(paint(stroke(0, 1, 3.0, -1, { { -40, 8, 8 }, { 40, 8, 8 } }), g), g.whole(), 1);
  EXPECT_EQ(tube.size(), 16u * 29u) << "a tube of radius 3 covers 29 voxel centres per cross-section";
  EXPECT_EQ(huge, tube);
}

// Item 7: an x-spacing of 1e-30 ran 41 s; it now paints the voxels under the stroke.
TEST(PaintStrokes, TinySpacingPaintsTheVoxelsUnderTheStroke)
{
  const GridGeometry g = makeGrid(16, 16, 16, { 1e-30, 1.0, 1.0 });
  const auto voxels = voxelsOf(paint(stroke(0, 1, 0.0, 2, { { 3e-30, 4, 5 } }), g), g.whole(), 1);
  ASSERT_EQ(voxels.size(), 1u);
  EXPECT_EQ(voxels[0], (std::array<int, 3>{ 3, 4, 5 }));
}

// A grid without a map between world and voxels is refused, naming it.
TEST(PaintStrokes, GridsWithoutAWorldToVoxelMapAreRefused)
{
  EXPECT_THROW(makeGrid(4, 4, 4, { 0.0, 1.0, 1.0 }), InputError);
  const std::array<double, 12> singular{ 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0 };
  const std::array<double, 12> none{ 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 };
  try
  {
    GridGeometry::fromMaps(Extent::fromDimensions(4, 4, 4), singular, none, "The Input volume");
    ADD_FAILURE() << "a singular map was accepted";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("The Input volume's grid has no usable map"), std::string::npos) << e.what();
  }
}

// The Seed Editor counts the classes and takes the array's range from the box the strokes
// changed only: on zeros, every voxel a stroke wrote (brush, erase, a region grow in a slice or
// in 3D, a ball brush) must lie in it, and the counts of the box must be the whole volume's.
TEST(PaintStrokes, ChangedBoxHoldsEveryVoxelTheStrokesWrote)
{
  const GridGeometry g = makeGrid(24, 20, 12);
  std::vector<float> intensity(g.whole().count(), 0.0f);
  for (int k = 3; k <= 8; ++k)
    for (int j = 4; j <= 15; ++j)
      for (int i = 14; i <= 21; ++i)
        intensity[g.whole().index(i, j, k)] = 1.0f;
  const double sd = standardDeviation(intensity.data(), intensity.size());
  const std::vector<std::vector<double>> lists = {
    stroke(0, 2, 1.5, 2, { { 3, 4, 6 }, { 9, 7, 6 } }),
    stroke(0, 3, 2.0, -1, { { 5, 15, 2 } }),
    concat({ stroke(0, 1, 1.0, 0, { { 11, 2, 1 }, { 11, 18, 10 } }), stroke(1, 0, 1.0, 0, { { 11, 10, 5 } }) }),
    concat({ stroke(0, 2, 1.0, 2, { { 2, 2, 0 } }), grow(3, 2, { 17, 9, 5 }, 0.2, 0.0) }),
    concat({ grow(1, -1, { 17, 9, 5 }, 0.2, 0.0), stroke(0, 2, 0.0, 1, { { 1, 19, 11 }, { 23, 19, 11 } }) }),
  };
  for (const auto& list : lists)
  {
    PaintResult r;
    const auto seeds = paint(list, g, &r, intensity.data(), sd);
    ASSERT_FALSE(r.changed.empty());
    EXPECT_TRUE(g.whole().contains(r.changed));
    std::size_t nonzero = 0;
    for (int k = 0; k < 12; ++k)
      for (int j = 0; j < 20; ++j)
        for (int i = 0; i < 24; ++i)
          if (seeds[g.whole().index(i, j, k)] != 0)
          {
            ++nonzero;
            EXPECT_TRUE(r.changed.contains(i, j, k)) << i << " " << j << " " << k;
          }
    EXPECT_GT(nonzero, 0u);
    const LabelCounts inBox = countLabels(seeds.data(), g.whole(), r.changed);
    const LabelCounts all = countLabels(seeds.data(), g.whole(), g.whole());
    EXPECT_EQ(inBox.perClass, all.perClass);
    EXPECT_EQ(inBox.voxels, g.whole().count());
    EXPECT_EQ(inBox.smallest(), 0);
    EXPECT_EQ(inBox.largest(), all.largest());
  }
  // an erase on zeros writes zeros: a box, and no class in it
  PaintResult erased;
  const auto none = paint(stroke(1, 0, 2.0, 2, { { 6, 6, 6 } }), g, &erased);
  EXPECT_FALSE(erased.changed.empty());
  EXPECT_TRUE(countLabels(none.data(), g.whole(), erased.changed).perClass.empty());
  // a stroke outside the volume changes nothing
  PaintResult outside;
  const StrokeList parsed = parseStrokes(stroke(0, 1, 1.0, 2, { { 60, 60, 6 } }), ThreeClasses);
  std::vector<int> untouched(g.whole().count(), 0);
  outside = paintStrokes(parsed.strokes, g, g.whole(), untouched.data());
  EXPECT_TRUE(outside.changed.empty());
}

TEST(LabelCounts, CountsAndRangeOfABoxOfAVolume)
{
  const Extent layout(10, 13, 0, 2, 5, 6); // 4 x 3 x 2, not at the origin
  std::vector<int> seeds(layout.count(), 0);
  seeds[layout.index(10, 0, 5)] = 3;
  seeds[layout.index(12, 1, 5)] = 3;
  seeds[layout.index(13, 2, 6)] = 1;
  seeds[layout.index(11, 2, 6)] = 5;
  const LabelCounts all = countLabels(seeds.data(), layout, layout);
  EXPECT_EQ(all.perClass, (std::vector<std::size_t>{ 1, 0, 2, 0, 1 }));
  EXPECT_EQ(all.voxels, 24u);
  EXPECT_EQ(all.smallest(), 0);
  EXPECT_EQ(all.largest(), 5);
  // the box's voxels only, the rest taken as unlabeled; a box reaching outside is clipped
  const LabelCounts front = countLabels(seeds.data(), layout, Extent(0, 12, 0, 1, 5, 5));
  EXPECT_EQ(front.perClass, (std::vector<std::size_t>{ 0, 0, 2 }));
  EXPECT_EQ(front.largest(), 3);
  EXPECT_TRUE(countLabels(seeds.data(), layout, Extent()).perClass.empty());
  EXPECT_EQ(countLabels(seeds.data(), layout, Extent()).largest(), 0);
  // every voxel labeled: the range starts at the smallest class
  std::vector<int> full(layout.count(), 4);
  full[layout.index(13, 0, 6)] = 2;
  const LabelCounts labeled = countLabels(full.data(), layout, layout);
  EXPECT_EQ(labeled.smallest(), 2);
  EXPECT_EQ(labeled.largest(), 4);
  EXPECT_EQ(countLabels(full.data(), layout, Extent(10, 12, 0, 2, 5, 6)).smallest(), 0);
}
