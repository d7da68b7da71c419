#pragma once
// A grid with a direction matrix for the stroke tests: a rotation by `degrees` about z (an
// oblique scan), as VTK's vtkImageData would map it (world = R diag(spacing) index + origin).

#include "seeds/GridGeometry.h"

#include <array>
#include <cmath>

inline sparsevr::seeds::GridGeometry obliqueGrid(const sparsevr::Extent& whole, const std::array<double, 3>& origin,
  const std::array<double, 3>& spacing, double degrees)
{
  const double a = degrees * std::acos(-1.0) / 180.0, c = std::cos(a), s = std::sin(a);
  const double rotation[3][3] = { { c, -s, 0.0 }, { s, c, 0.0 }, { 0.0, 0.0, 1.0 } };
  std::array<double, 12> toWorld{}, toIndex{};
  for (int r = 0; r < 3; ++r)
  {
    for (int q = 0; q < 3; ++q)
    {
      toWorld[4 * r + q] = rotation[r][q] * spacing[q];
      // the inverse: diag(1/spacing) R^T
      toIndex[4 * r + q] = rotation[q][r] / spacing[r];
    }
    toWorld[4 * r + 3] = origin[r];
  }
  for (int r = 0; r < 3; ++r)
  {
    toIndex[4 * r + 3] = -(toIndex[4 * r] * origin[0] + toIndex[4 * r + 1] * origin[1] + toIndex[4 * r + 2] * origin[2]);
  }
  return sparsevr::seeds::GridGeometry::fromMaps(whole, toWorld, toIndex);
}
