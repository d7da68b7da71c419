#pragma once
// Voxel boxes in VTK's convention: inclusive index ranges [x0,x1, y0,y1, z0,z1], x varying fastest
// in memory. Kernels take the extent of the array they read (its "data extent") and the extent
// they must compute, so that a distributed run can hand each rank a piece plus ghost layers.

#include <array>
#include <cstddef>
#include <cstdint>

namespace sparsevr
{

struct Extent
{
  std::array<int, 6> e{ 0, -1, 0, -1, 0, -1 };

  Extent() = default;
  Extent(int x0, int x1, int y0, int y1, int z0, int z1)
    : e{ x0, x1, y0, y1, z0, z1 }
  {
  }
  static Extent fromDimensions(int nx, int ny, int nz) { return { 0, nx - 1, 0, ny - 1, 0, nz - 1 }; }
  static Extent fromArray(const int ext[6]) { return { ext[0], ext[1], ext[2], ext[3], ext[4], ext[5] }; }

  int lo(int axis) const { return e[2 * axis]; }
  int hi(int axis) const { return e[2 * axis + 1]; }
  int dim(int axis) const { return e[2 * axis + 1] >= e[2 * axis] ? e[2 * axis + 1] - e[2 * axis] + 1 : 0; }
  std::array<int, 3> dims() const { return { dim(0), dim(1), dim(2) }; }
  bool empty() const { return dim(0) == 0 || dim(1) == 0 || dim(2) == 0; }
  std::size_t count() const
  {
    return static_cast<std::size_t>(dim(0)) * static_cast<std::size_t>(dim(1)) *
      static_cast<std::size_t>(dim(2));
  }
  bool contains(int i, int j, int k) const
  {
    return i >= e[0] && i <= e[1] && j >= e[2] && j <= e[3] && k >= e[4] && k <= e[5];
  }
  bool contains(const Extent& o) const
  {
    return o.empty() ||
      (o.e[0] >= e[0] && o.e[1] <= e[1] && o.e[2] >= e[2] && o.e[3] <= e[3] && o.e[4] >= e[4] &&
        o.e[5] <= e[5]);
  }
  // Offset of global voxel (i,j,k) in an array laid out over this extent.
  std::size_t index(int i, int j, int k) const
  {
    return (static_cast<std::size_t>(k - e[4]) * static_cast<std::size_t>(dim(1)) +
             static_cast<std::size_t>(j - e[2])) *
      static_cast<std::size_t>(dim(0)) +
      static_cast<std::size_t>(i - e[0]);
  }
  Extent intersect(const Extent& o) const
  {
    Extent r;
    for (int a = 0; a < 3; ++a)
    {
      r.e[2 * a] = e[2 * a] > o.e[2 * a] ? e[2 * a] : o.e[2 * a];
      r.e[2 * a + 1] = e[2 * a + 1] < o.e[2 * a + 1] ? e[2 * a + 1] : o.e[2 * a + 1];
    }
    return r;
  }
  bool operator==(const Extent& o) const { return e == o.e; }
  bool operator!=(const Extent& o) const { return e != o.e; }
};

// `e` grown by by[a] voxels on both sides of every axis a (an empty box stays empty).
inline Extent grown(const Extent& e, const std::array<int, 3>& by)
{
  if (e.empty())
  {
    return e;
  }
  Extent g = e;
  for (int a = 0; a < 3; ++a)
  {
    g.e[2 * a] -= by[static_cast<std::size_t>(a)];
    g.e[2 * a + 1] += by[static_cast<std::size_t>(a)];
  }
  return g;
}

// The smallest box holding both (an empty box holds nothing).
inline Extent boundingBox(const Extent& a, const Extent& b)
{
  if (a.empty())
  {
    return b;
  }
  if (b.empty())
  {
    return a;
  }
  Extent r;
  for (int i = 0; i < 3; ++i)
  {
    r.e[2 * i] = a.e[2 * i] < b.e[2 * i] ? a.e[2 * i] : b.e[2 * i];
    r.e[2 * i + 1] = a.e[2 * i + 1] > b.e[2 * i + 1] ? a.e[2 * i + 1] : b.e[2 * i + 1];
  }
  return r;
}

} // namespace sparsevr
