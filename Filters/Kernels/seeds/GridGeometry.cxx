#include "seeds/GridGeometry.h"

#include "common/Errors.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sparsevr
{
namespace seeds
{
namespace
{
std::string matrixText(const std::array<double, 12>& m)
{
  std::ostringstream s;
  for (int r = 0; r < 3; ++r)
  {
    s << (r ? "; " : "") << m[4 * r] << " " << m[4 * r + 1] << " " << m[4 * r + 2] << " | " << m[4 * r + 3];
  }
  return s.str();
}
} // namespace

GridGeometry::GridGeometry(
  const Extent& whole, const std::array<double, 3>& origin, const std::array<double, 3>& spacing)
  : Whole(whole)
{
  for (int d = 0; d < 3; ++d)
  {
    if (!(spacing[d] != 0.0) || !std::isfinite(spacing[d]) || !std::isfinite(1.0 / spacing[d]) ||
      !std::isfinite(origin[d]))
    {
      std::ostringstream msg;
      msg << "The volume's spacing must be finite and non-zero on every axis, and its origin finite (it has spacing "
          << spacing[0] << " " << spacing[1] << " " << spacing[2] << ", origin " << origin[0] << " " << origin[1]
          << " " << origin[2] << ").";
      throw InputError(msg.str());
    }
    this->IndexToWorld[4 * d + d] = spacing[d];
    this->IndexToWorld[4 * d + 3] = origin[d];
    this->WorldToIndex[4 * d + d] = 1.0 / spacing[d];
    this->WorldToIndex[4 * d + 3] = -origin[d] / spacing[d];
  }
}

GridGeometry GridGeometry::fromMaps(const Extent& whole, const std::array<double, 12>& indexToWorld,
  const std::array<double, 12>& worldToIndex, const std::string& what)
{
  bool valid = std::all_of(indexToWorld.begin(), indexToWorld.end(), [](double v) { return std::isfinite(v); }) &&
    std::all_of(worldToIndex.begin(), worldToIndex.end(), [](double v) { return std::isfinite(v); });
  // the linear parts must be each other's inverse (relative to their sizes)
  for (int r = 0; valid && r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      double product = 0.0, scale = 0.0;
      for (int q = 0; q < 3; ++q)
      {
        product += worldToIndex[4 * r + q] * indexToWorld[4 * q + c];
        scale += std::fabs(worldToIndex[4 * r + q] * indexToWorld[4 * q + c]);
      }
      valid = valid && std::fabs(product - (r == c ? 1.0 : 0.0)) <= 1e-9 * std::max(1.0, scale);
    }
  }
  if (!valid)
  {
    throw InputError(what + "'s grid has no usable map between world coordinates and voxels (index to world: " +
      matrixText(indexToWorld) + "): its spacing must be finite and non-zero on every axis (and not so small that "
      "its inverse overflows) and its direction matrix invertible. Fix the spacing (Change Spacing) or resample the "
      "volume (Resample To Image).");
  }
  GridGeometry grid;
  grid.Whole = whole;
  grid.IndexToWorld = indexToWorld;
  grid.WorldToIndex = worldToIndex;
  return grid;
}

std::array<long double, 3> GridGeometry::toIndex(const std::array<double, 3>& x) const
{
  std::array<long double, 3> index;
  for (int r = 0; r < 3; ++r)
  {
    const double* m = this->WorldToIndex.data() + 4 * r;
    index[r] = static_cast<long double>(m[0]) * x[0] + static_cast<long double>(m[1]) * x[1] +
      static_cast<long double>(m[2]) * x[2] + m[3];
  }
  return index;
}

std::array<double, 3> GridGeometry::toWorld(const std::array<double, 3>& index) const
{
  std::array<double, 3> x;
  for (int r = 0; r < 3; ++r)
  {
    const double* m = this->IndexToWorld.data() + 4 * r;
    x[r] = m[0] * index[0] + m[1] * index[1] + m[2] * index[2] + m[3];
  }
  return x;
}

std::array<double, 3> GridGeometry::worldStep(const std::array<double, 3>& step) const
{
  std::array<double, 3> x;
  for (int r = 0; r < 3; ++r)
  {
    const double* m = this->IndexToWorld.data() + 4 * r;
    x[r] = m[0] * step[0] + m[1] * step[1] + m[2] * step[2];
  }
  return x;
}

double GridGeometry::squaredWorldLength(const std::array<double, 3>& step) const
{
  const auto x = this->worldStep(step);
  return x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
}

double GridGeometry::voxelSize(int axis) const
{
  std::array<double, 3> step{ 0.0, 0.0, 0.0 };
  step[static_cast<std::size_t>(axis)] = 1.0;
  return std::sqrt(this->squaredWorldLength(step));
}

double GridGeometry::reachInVoxels(int axis, double radius) const
{
  // the ball |x - p| <= r maps to an ellipsoid whose half-width along index axis d is
  // r |row d of the world-to-index map|
  const double* m = this->WorldToIndex.data() + 4 * axis;
  return radius * std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
}

std::array<double, 6> GridGeometry::bounds() const
{
  std::array<double, 6> b{ 1e308, -1e308, 1e308, -1e308, 1e308, -1e308 };
  for (int corner = 0; corner < 8; ++corner)
  {
    const auto x = this->point(this->Whole.e[(corner & 1) ? 1 : 0], this->Whole.e[(corner & 2) ? 3 : 2],
      this->Whole.e[(corner & 4) ? 5 : 4]);
    for (int d = 0; d < 3; ++d)
    {
      b[2 * d] = std::min(b[2 * d], x[d]);
      b[2 * d + 1] = std::max(b[2 * d + 1], x[d]);
    }
  }
  return b;
}

} // namespace seeds
} // namespace sparsevr
