#include "seeds/LabelCounts.h"

#include <algorithm>

namespace sparsevr
{
namespace seeds
{

int LabelCounts::smallest() const
{
  std::size_t labeled = 0;
  for (const std::size_t n : this->perClass)
  {
    labeled += n;
  }
  if (labeled < this->voxels)
  {
    return 0;
  }
  const auto first = std::find_if(this->perClass.begin(), this->perClass.end(), [](std::size_t n) { return n > 0; });
  return first == this->perClass.end() ? 0 : static_cast<int>(first - this->perClass.begin()) + 1;
}

int LabelCounts::largest() const
{
  for (std::size_t c = this->perClass.size(); c > 0; --c)
  {
    if (this->perClass[c - 1] > 0)
    {
      return static_cast<int>(c);
    }
  }
  return 0;
}

LabelCounts countLabels(const int* seeds, const Extent& layout, const Extent& box)
{
  LabelCounts counts;
  counts.voxels = layout.count();
  const Extent inside = box.intersect(layout);
  if (inside.empty())
  {
    return counts;
  }
  for (int k = inside.lo(2); k <= inside.hi(2); ++k)
  {
    for (int j = inside.lo(1); j <= inside.hi(1); ++j)
    {
      const int* row = seeds + layout.index(inside.lo(0), j, k);
      for (int i = 0; i < inside.dim(0); ++i)
      {
        const int c = row[i];
        if (c > 0)
        {
          if (static_cast<std::size_t>(c) > counts.perClass.size())
          {
            counts.perClass.resize(static_cast<std::size_t>(c), 0);
          }
          ++counts.perClass[static_cast<std::size_t>(c - 1)];
        }
      }
    }
  }
  return counts;
}

} // namespace seeds
} // namespace sparsevr
