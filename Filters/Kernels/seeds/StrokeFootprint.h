#pragma once
// The voxels a brush drawn along a segment covers: one rasteriser for the Seed Editor's strokes
// (seeds/PaintStrokes.h) and Scribble's (seeds/SeedSampling.h).
//
// It works in continuous voxel indices and measures distances in world units through the grid's
// map (seeds/GridGeometry.h), so it honours any origin, spacing and direction matrix. The segment
// is first clipped to the box of voxels it may reach and then cut into pieces a few voxels long,
// each visiting only the voxels around it, so that a stroke costs about its footprint inside the
// box whatever its length. Before, the voxel range of a segment ending at x = 3e9 (a 16^3 volume)
// overflowed an int and one dab ran 45-48 s (a 3D dab > 120 s, x-spacing 1e-30 41 s); a segment
// from inside the volume to x = 3e9 painted nothing, and a 3D stroke with ends at +-1e300 lost its
// radius (its squared length overflowed: 32 voxels painted for a 416-voxel tube).

#include "seeds/GridGeometry.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sparsevr
{
namespace seeds
{

struct SegmentBrush
{
  double radius = 0.0; // world units
  // A slice stroke: the index axis (0, 1, 2) whose coordinate is fixed at `slice`; -1: 3D.
  int fixedAxis = -1;
  double slice = 0.0;
  // Also every voxel whose cell the segment crosses (so that radius 0 still marks a path).
  bool crossedCells = false;
};

namespace footprint
{
using Point = std::array<long double, 3>;

// The part of [a, b] inside the box lo..hi on the axes other than `skip` (Liang-Barsky); false
// when the segment misses the box. A clipped end lies exactly on the plane that clipped it: with
// ends at +-1e300, a + t (b - a) is off by far more than a voxel on the clipping axis.
inline bool clipToBox(Point& a, Point& b, const long double lo[3], const long double hi[3], int skip)
{
  long double t0 = 0.0L, t1 = 1.0L;
  int axis0 = -1, axis1 = -1;        // the axes whose planes clipped each end
  long double plane0 = 0.0L, plane1 = 0.0L;
  for (int d = 0; d < 3; ++d)
  {
    if (d == skip)
    {
      continue;
    }
    const long double dir = b[d] - a[d];
    if (dir == 0.0L)
    {
      if (a[d] < lo[d] || a[d] > hi[d])
      {
        return false;
      }
      continue;
    }
    long double enter = (lo[d] - a[d]) / dir, exit = (hi[d] - a[d]) / dir;
    long double enterPlane = lo[d], exitPlane = hi[d];
    if (enter > exit)
    {
      std::swap(enter, exit);
      std::swap(enterPlane, exitPlane);
    }
    if (enter > t0)
    {
      t0 = enter;
      axis0 = d;
      plane0 = enterPlane;
    }
    if (exit < t1)
    {
      t1 = exit;
      axis1 = d;
      plane1 = exitPlane;
    }
    if (t0 > t1)
    {
      return false;
    }
  }
  const Point from = a, to = b;
  for (int d = 0; d < 3; ++d)
  {
    const long double dir = to[d] - from[d];
    if (dir != 0.0L)
    {
      a[d] = axis0 < 0 ? from[d] : (d == axis0 ? plane0 : from[d] + t0 * dir);
      b[d] = axis1 < 0 ? to[d] : (d == axis1 ? plane1 : from[d] + t1 * dir);
    }
  }
  return true;
}
} // namespace footprint

// Calls f(i, j, k) for every voxel of `box` (inside grid.whole()) that the brush drawn along the
// segment [a, b] (continuous indices, see GridGeometry::toIndex) covers: whose centre lies within
// brush.radius of the segment (world distance), or, with crossedCells, whose cell the segment
// crosses. A slice stroke first moves both ends onto its slice. A voxel may come more than once.
// Returns false as soon as f does.
template <class F>
bool forEachSegmentVoxel(const GridGeometry& grid, const Extent& box, footprint::Point a, footprint::Point b,
  const SegmentBrush& brush, F&& f)
{
  using footprint::Point;
  const int fixed = brush.fixedAxis;
  if (box.empty() || (fixed >= 0 && (brush.slice < box.lo(fixed) || brush.slice > box.hi(fixed))))
  {
    return true;
  }
  long double reach[3], lo[3], hi[3];
  for (int d = 0; d < 3; ++d)
  {
    if (d == fixed)
    {
      a[d] = b[d] = brush.slice;
      reach[d] = 0.0L;
    }
    else
    {
      reach[d] = std::max<long double>(grid.reachInVoxels(d, brush.radius), brush.crossedCells ? 0.5L : 0.0L);
    }
    // a voxel centre of the box within the reach of the segment lies within these bounds
    lo[d] = box.lo(d) - reach[d] - 1.0L;
    hi[d] = box.hi(d) + reach[d] + 1.0L;
  }
  if (!footprint::clipToBox(a, b, lo, hi, fixed))
  {
    return true;
  }
  // pieces at most a few voxels (or two reaches) long, each visiting the box around it
  long double length = 0.0L, widest = 0.0L;
  for (int d = 0; d < 3; ++d)
  {
    length = std::max(length, std::fabs(b[d] - a[d]));
    widest = std::max(widest, reach[d]);
  }
  const long double pieceLength = std::max(4.0L, 2.0L * widest);
  const long long pieces = std::max(1LL, static_cast<long long>(std::ceil(length / pieceLength)));

  const std::array<double, 12>& m = grid.indexToWorld();
  auto world = [&](const Point& step) {
    Point x;
    for (int r = 0; r < 3; ++r)
    {
      x[r] = m[4 * r] * step[0] + m[4 * r + 1] * step[1] + m[4 * r + 2] * step[2];
    }
    return x;
  };
  auto dot = [](const Point& u, const Point& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  const long double r2 = static_cast<long double>(brush.radius) * brush.radius * (1.0L + 1e-12L);
  // a segment can cross a voxel's cell only within the cell's circumradius (in world units, for
  // any map) of its centre: farther voxels skip the cell clip, which most of a wide brush's box is
  long double cellRadius2 = 0.0L;
  for (const Point& corner : { Point{ 0.5L, 0.5L, 0.5L }, Point{ -0.5L, 0.5L, 0.5L }, Point{ 0.5L, -0.5L, 0.5L },
         Point{ 0.5L, 0.5L, -0.5L } })
  {
    const Point w = world(corner);
    cellRadius2 = std::max(cellRadius2, dot(w, w));
  }
  cellRadius2 *= 1.0L + 1e-9L;
  for (long long q = 0; q < pieces; ++q)
  {
    Point pa, pb;
    for (int d = 0; d < 3; ++d)
    {
      pa[d] = a[d] + (b[d] - a[d]) * static_cast<long double>(q) / static_cast<long double>(pieces);
      pb[d] = q + 1 == pieces ? b[d] : a[d] + (b[d] - a[d]) * static_cast<long double>(q + 1) / static_cast<long double>(pieces);
    }
    int vlo[3], vhi[3];
    for (int d = 0; d < 3; ++d)
    {
      // clamped to the box before the conversion, so never beyond an int
      const long double first = std::ceil(std::min(pa[d], pb[d]) - reach[d] - 1e-9L);
      const long double last = std::floor(std::max(pa[d], pb[d]) + reach[d] + 1e-9L);
      vlo[d] = static_cast<int>(std::max<long double>(box.lo(d), first));
      vhi[d] = static_cast<int>(std::min<long double>(box.hi(d), last));
    }
    Point ab;
    for (int d = 0; d < 3; ++d)
    {
      ab[d] = pb[d] - pa[d];
    }
    const Point wab = world(ab);
    const long double ab2 = dot(wab, wab);
    for (int k = vlo[2]; k <= vhi[2]; ++k)
      for (int j = vlo[1]; j <= vhi[1]; ++j)
        for (int i = vlo[0]; i <= vhi[0]; ++i)
        {
          const Point x{ static_cast<long double>(i), static_cast<long double>(j), static_cast<long double>(k) };
          const Point wap = world({ x[0] - pa[0], x[1] - pa[1], x[2] - pa[2] });
          const long double t = ab2 > 0.0L ? std::min(1.0L, std::max(0.0L, dot(wap, wab) / ab2)) : 0.0L;
          const Point off{ wap[0] - t * wab[0], wap[1] - t * wab[1], wap[2] - t * wab[2] };
          bool inside = dot(off, off) <= r2;
          if (!inside && brush.crossedCells && dot(off, off) <= cellRadius2)
          {
            long double cellLo[3], cellHi[3];
            for (int d = 0; d < 3; ++d)
            {
              cellLo[d] = x[d] - 0.5L * (1.0L + 1e-9L);
              cellHi[d] = x[d] + 0.5L * (1.0L + 1e-9L);
            }
            Point ca = pa, cb = pb;
            inside = footprint::clipToBox(ca, cb, cellLo, cellHi, fixed);
          }
          if (inside && !f(i, j, k))
          {
            return false;
          }
        }
  }
  return true;
}

} // namespace seeds
} // namespace sparsevr
