#pragma once
// How many voxels of a seed volume hold each class, and the volume's range of labels, from a box
// of it: the Seed Editor's field data (SeedsPerClass, SeededClasses) and its array's range, which
// ParaView asks for after every stroke. Painted on zeros, a seed volume is zero outside the box
// its strokes changed (PaintResult::changed), so only that box is read: at 256^3 a slice stroke's
// box is one slice, where the range and the counts read all 16.8 M voxels and, on a new array,
// faulted in its 67 MB.

#include "common/Extent.h"

#include <cstddef>
#include <vector>

namespace sparsevr
{
namespace seeds
{

struct LabelCounts
{
  std::size_t voxels = 0;            // voxels of the volume (inside the box or not)
  std::vector<std::size_t> perClass; // entry c-1: voxels of class c, up to the largest present

  /// The volume's range of labels: 0 when some voxel is unlabeled, else the smallest class
  /// present; the largest class present (0 when none is).
  int smallest() const;
  int largest() const;
};

/// Counts the classes (labels >= 1; labels are never negative) of `seeds`, laid out over
/// `layout`, inside `box` (within `layout`); every voxel of `layout` outside `box` is taken to
/// be 0 (unlabeled).
LabelCounts countLabels(const int* seeds, const Extent& layout, const Extent& box);

} // namespace seeds
} // namespace sparsevr
