#include "csc/FriendlyGrid.h"

#include "csc/FFT.h"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace sparsevr
{
namespace csc
{

Extent friendlyCodingExtent(const Extent& whole)
{
  Extent extended = whole;
  for (int a = 0; a < 3 && !whole.empty(); ++a)
  {
    if (whole.dim(a) > 1)
    {
      int length = fftFriendlySize(whole.dim(a));
      // x is the real-to-complex transforms' halved axis, where FFTW is faster on even lengths
      // (CSCBenchmark transforms, idle: 96 x 162 planes 7.3 ns/voxel at x = 105, 4.9 at 108;
      // 160 x 140 planes 7.3 at 125, 6.0 at 126)
      while (a == 0 && length % 2 != 0)
      {
        length = fftFriendlySize(length + 1);
      }
      extended.e[2 * a + 1] = whole.lo(a) + length - 1;
    }
  }
  return extended;
}

Extent extendAtHighFaces(const Extent& box, const Extent& whole, const Extent& extended)
{
  Extent out = box;
  for (int a = 0; a < 3 && !box.empty(); ++a)
  {
    if (box.hi(a) == whole.hi(a))
    {
      out.e[2 * a + 1] = extended.hi(a);
    }
  }
  return out;
}

bool holdsMirroredVoxels(const Extent& box, const Extent& whole, const Extent& extended)
{
  for (int a = 0; a < 3 && !box.empty(); ++a)
  {
    const int band = extended.hi(a) - whole.hi(a);
    if (band > 0 && box.hi(a) == whole.hi(a) && box.lo(a) > whole.hi(a) - band)
    {
      return false;
    }
  }
  return true;
}

void mirrorExtend(const float* in, const Extent& box, const Extent& whole, const Extent& extended, float* out)
{
  const Extent to = extendAtHighFaces(box, whole, extended);
  if (to.empty())
  {
    return;
  }
  // the source coordinate of every position along each axis
  std::vector<int> source[3];
  for (int a = 0; a < 3; ++a)
  {
    for (int p = to.lo(a); p <= to.hi(a); ++p)
    {
      source[a].push_back((p <= whole.hi(a) ? p : 2 * whole.hi(a) - p) - box.lo(a));
    }
  }
  const std::size_t nx = static_cast<std::size_t>(box.dim(0)), ny = static_cast<std::size_t>(box.dim(1));
  const std::size_t ox = static_cast<std::size_t>(to.dim(0)), oy = static_cast<std::size_t>(to.dim(1));
  const int oz = to.dim(2);
#pragma omp parallel for schedule(static)
  for (int z = 0; z < oz; ++z)
  {
    for (std::size_t y = 0; y < oy; ++y)
    {
      const float* row = in + (static_cast<std::size_t>(source[2][static_cast<std::size_t>(z)]) * ny +
                                static_cast<std::size_t>(source[1][y])) * nx;
      float* o = out + (static_cast<std::size_t>(z) * oy + y) * ox;
      for (std::size_t x = 0; x < ox; ++x)
      {
        o[x] = row[source[0][x]];
      }
    }
  }
}

void copyPart(const float* in, const Extent& box, const Extent& part, float* out)
{
  if (part.empty())
  {
    return;
  }
  const std::size_t row = static_cast<std::size_t>(part.dim(0));
  const int ny = part.dim(1), nz = part.dim(2);
#pragma omp parallel for schedule(static)
  for (int z = 0; z < nz; ++z)
  {
    for (int y = 0; y < ny; ++y)
    {
      std::copy_n(in + box.index(part.lo(0), part.lo(1) + y, part.lo(2) + z), row,
        out + (static_cast<std::size_t>(z) * ny + static_cast<std::size_t>(y)) * row);
    }
  }
}

} // namespace csc
} // namespace sparsevr
