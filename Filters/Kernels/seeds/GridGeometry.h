#pragma once
// Where a grid's voxels sit in space, for the kernels that take world coordinates (strokes).
//
// The map between world coordinates and continuous voxel indices is affine, index = A x + c, and
// the grid is given by it rather than by an origin and a spacing: a vtkImageData may also carry a
// direction matrix (an oblique MRI or CT), and a stroke painted on such a volume landed on the
// wrong voxels (a stroke at the world position of voxel (10, 5, 4) of a 30-degree oblique volume
// painted voxel (6, 8, 4)) while the kernels read origin and spacing alone. The VTK adapters take
// both maps from VTK (vtkSparseVRDataUtilities::GetGridGeometry); kernels work in index space and
// measure world distances through the map, so any origin, spacing and direction is honoured.

#include "common/Extent.h"

#include <array>
#include <string>

namespace sparsevr
{
namespace seeds
{

class GridGeometry
{
public:
  // An axis-aligned grid: voxel (i, j, k) at origin + (i sx, j sy, k sz).
  GridGeometry(const Extent& whole, const std::array<double, 3>& origin, const std::array<double, 3>& spacing);
  // `indexToWorld` and `worldToIndex`: row-major 3 x 4 affine maps (the top three rows of VTK's
  // IndexToPhysical and PhysicalToIndex matrices), index counted as VTK does (from the extent's
  // own start, so voxel (i, j, k) of an extent starting at 5 has i >= 5). Throws InputError,
  // naming `what`, when a map is not finite or the two are not each other's inverse (spacing 0,
  // a singular direction matrix, or a spacing so small that its inverse overflows).
  static GridGeometry fromMaps(const Extent& whole, const std::array<double, 12>& indexToWorld,
    const std::array<double, 12>& worldToIndex, const std::string& what = "The volume");

  const Extent& whole() const { return this->Whole; }
  // Row-major 3 x 4: world = M index + c.
  const std::array<double, 12>& indexToWorld() const { return this->IndexToWorld; }

  // Continuous index of a world point, in long double: a world coordinate of 1e300 on a grid of
  // spacing 1e-30 is 1e330 voxels away, beyond a double but not a long double, so that strokes
  // far outside can still be clipped exactly.
  std::array<long double, 3> toIndex(const std::array<double, 3>& world) const;
  std::array<double, 3> toWorld(const std::array<double, 3>& index) const;
  std::array<double, 3> point(int i, int j, int k) const
  {
    return this->toWorld({ static_cast<double>(i), static_cast<double>(j), static_cast<double>(k) });
  }
  // The world vector of an index-space step (the linear part of the map).
  std::array<double, 3> worldStep(const std::array<double, 3>& step) const;
  double squaredWorldLength(const std::array<double, 3>& step) const;
  // World length of one voxel step along index axis `axis`.
  double voxelSize(int axis) const;
  // How many voxels along index axis `axis` a world ball of radius `radius` reaches.
  double reachInVoxels(int axis, double radius) const;
  // World bounds of the voxel centres: xmin, xmax, ymin, ymax, zmin, zmax.
  std::array<double, 6> bounds() const;

private:
  GridGeometry() = default;

  Extent Whole;
  std::array<double, 12> IndexToWorld{};
  std::array<double, 12> WorldToIndex{};
};

} // namespace seeds
} // namespace sparsevr
