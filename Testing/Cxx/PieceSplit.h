#pragma once
// The pieces ParaView hands N ranks: vtkExtentTranslator's block mode (split the longest axis,
// in cells, so neighbouring pieces share a layer of points; pieces that cannot be split further
// are empty), and the same grown by ghost layers inside the whole extent. For the unit tests of
// the distributed kernels.

#include "common/Extent.h"

#include <algorithm>

namespace sparsevr
{
namespace multirank
{

inline Extent translatorPiece(const Extent& whole, int piece, int pieces, int ghost = 0)
{
  Extent e = whole;
  while (pieces > 1)
  {
    const int size[3] = { e.hi(0) - e.lo(0), e.hi(1) - e.lo(1), e.hi(2) - e.lo(2) };
    int axis = -1;
    if (size[2] >= size[1] && size[2] >= size[0] && size[2] / 2 >= 1)
      axis = 2;
    else if (size[1] >= size[0] && size[1] / 2 >= 1)
      axis = 1;
    else if (size[0] / 2 >= 1)
      axis = 0;
    if (axis < 0)
    {
      if (piece != 0)
      {
        return Extent();
      }
      break;
    }
    const int first = pieces / 2;
    const int mid = static_cast<int>(static_cast<long long>(size[axis]) * first / pieces) + e.lo(axis);
    if (piece < first)
    {
      e.e[2 * axis + 1] = mid;
      pieces = first;
    }
    else
    {
      e.e[2 * axis] = mid;
      pieces -= first;
      piece -= first;
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    e.e[2 * a] = std::max(whole.lo(a), e.lo(a) - ghost);
    e.e[2 * a + 1] = std::min(whole.hi(a), e.hi(a) + ghost);
  }
  return e;
}

// Copies the voxels of `sub` out of an array laid out over `from`.
template <class T>
std::vector<T> cropTo(const std::vector<T>& values, const Extent& from, const Extent& sub)
{
  std::vector<T> out(sub.count());
  std::size_t o = 0;
  for (int k = sub.lo(2); k <= sub.hi(2); ++k)
    for (int j = sub.lo(1); j <= sub.hi(1); ++j)
      for (int i = sub.lo(0); i <= sub.hi(0); ++i)
        out[o++] = values[from.index(i, j, k)];
  return out;
}

} // namespace multirank
} // namespace sparsevr
