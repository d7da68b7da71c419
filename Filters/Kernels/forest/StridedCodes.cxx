#include "forest/StridedCodes.h"

#include <algorithm>

namespace sparsevr
{
namespace forest
{
namespace
{
// the first multiple of `stride` at or above `lo`, divided by the stride (lo may be negative)
int firstMultiple(int lo, int stride)
{
  const int q = lo / stride;
  return q * stride >= lo ? q : q + 1;
}

// the last multiple of `stride` at or below `hi`, divided by the stride
int lastMultiple(int hi, int stride)
{
  const int q = hi / stride;
  return q * stride <= hi ? q : q - 1;
}
} // namespace

Extent stridedExtent(const Extent& box, int stride)
{
  if (box.empty() || stride < 1)
  {
    return Extent();
  }
  Extent coarse;
  for (int a = 0; a < 3; ++a)
  {
    coarse.e[2 * a] = firstMultiple(box.lo(a), stride);
    coarse.e[2 * a + 1] = lastMultiple(box.hi(a), stride);
  }
  return coarse;
}

int strideForBudget(const Extent& box, std::size_t budget)
{
  if (budget == 0 || box.empty())
  {
    return 0;
  }
  const int longest = std::max({ box.dim(0), box.dim(1), box.dim(2) });
  int stride = 1;
  while (stride < longest && stridedExtent(box, stride).count() > budget)
  {
    ++stride;
  }
  return stride;
}

std::vector<std::size_t> stridedIndices(const Extent& box, int stride)
{
  const Extent coarse = stridedExtent(box, stride);
  std::vector<std::size_t> out;
  out.reserve(coarse.count());
  for (int k = coarse.lo(2); k <= coarse.hi(2); ++k)
    for (int j = coarse.lo(1); j <= coarse.hi(1); ++j)
      for (int i = coarse.lo(0); i <= coarse.hi(0); ++i)
      {
        out.push_back(box.index(i * stride, j * stride, k * stride));
      }
  return out;
}

std::vector<std::uint8_t> stridedCodes(const std::uint8_t* codes, const Extent& box, int stride, std::size_t F)
{
  const std::vector<std::size_t> voxels = stridedIndices(box, stride);
  std::vector<std::uint8_t> out(voxels.size() * F);
  std::uint8_t* o = out.data();
  for (const std::size_t v : voxels)
  {
    o = std::copy_n(codes + v * F, F, o);
  }
  return out;
}

} // namespace forest
} // namespace sparsevr
