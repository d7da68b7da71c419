#include "pqSparseVRSlicePlane.h"

#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqRenderView.h"
#include "vtkMath.h"
#include "vtkPVDataInformation.h"
#include "vtkPVOrthographicSliceView.h"
#include "vtkRenderer.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkVector.h"

#include <QString>

#include <algorithm>
#include <cmath>
#include <cstring>

pqSparseVRGrid pqSparseVRGrid::fromDataInformation(vtkPVDataInformation* info)
{
  pqSparseVRGrid grid;
  if (!info || info->GetNumberOfPoints() == 0 || !info->GetDataSetTypeAsString() ||
    std::strcmp(info->GetDataSetTypeAsString(), "vtkImageData") != 0)
  {
    return grid;
  }
  const int* e = info->GetExtent();
  const double* b = info->GetBounds();
  for (int a = 0; a < 3; ++a)
  {
    grid.Extent[2 * a] = e[2 * a];
    grid.Extent[2 * a + 1] = e[2 * a + 1];
    const int cells = e[2 * a + 1] - e[2 * a];
    grid.Spacing[a] = cells > 0 ? (b[2 * a + 1] - b[2 * a]) / cells : 1.0;
    grid.Origin[a] = b[2 * a] - e[2 * a] * grid.Spacing[a];
  }
  grid.Valid = true;
  return grid;
}

bool pqSparseVRGrid::sameAs(const pqSparseVRGrid& other) const
{
  if (!this->Valid || !other.Valid || this->Extent != other.Extent)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    const double tolerance = 1e-6 * std::max(std::fabs(this->Spacing[a]), 1e-12);
    if (std::fabs(this->Origin[a] - other.Origin[a]) > tolerance ||
      (this->dimension(a) > 1 && std::fabs(this->Spacing[a] - other.Spacing[a]) > tolerance))
    {
      return false;
    }
  }
  return true;
}

double pqSparseVRGrid::smallestSpacing(int exceptAxis) const
{
  double h = 1e300;
  for (int a = 0; a < 3; ++a)
  {
    if (a != exceptAxis && this->dimension(a) > 1)
    {
      h = std::min(h, this->Spacing[a]);
    }
  }
  return h < 1e300 ? h : this->Spacing[0];
}

namespace
{
bool showsGrid(pqView* view, const pqSparseVRGrid& grid, pqDataRepresentation** found = nullptr)
{
  for (pqRepresentation* r : view->getRepresentations())
  {
    auto repr = qobject_cast<pqDataRepresentation*>(r);
    if (repr && repr->isVisible() &&
      pqSparseVRGrid::fromDataInformation(repr->getInputDataInformation()).sameAs(grid))
    {
      if (!found)
      {
        return true;
      }
      const char* type = vtkSMPropertyHelper(repr->getProxy(), "Representation", true).GetAsString();
      if (type && std::strcmp(type, "Slice") == 0)
      {
        *found = repr;
        return true;
      }
    }
  }
  return false;
}
} // namespace

pqSparseVRSlicePlane pqSparseVRSlicePlane::find(pqView* view, const pqSparseVRGrid& grid, int x, int y)
{
  pqSparseVRSlicePlane plane;
  auto renderView = qobject_cast<pqRenderView*>(view);
  if (!renderView || !grid.Valid)
  {
    return plane;
  }
  vtkSMRenderViewProxy* proxy = renderView->getRenderViewProxy();
  if (auto ortho = vtkPVOrthographicSliceView::SafeDownCast(proxy->GetClientSideView()))
  {
    // the three 2D panes: sagittal (normal x), axial (normal y), coronal (normal z)
    const int panes[3] = { vtkPVOrthographicSliceView::SAGITTAL_VIEW_RENDERER,
      vtkPVOrthographicSliceView::AXIAL_VIEW_RENDERER, vtkPVOrthographicSliceView::CORONAL_VIEW_RENDERER };
    for (int axis = 0; axis < 3; ++axis)
    {
      vtkRenderer* renderer = ortho->GetRenderer(panes[axis]);
      if (renderer && renderer->IsInViewport(x, y) && showsGrid(view, grid))
      {
        double position[3];
        vtkSMPropertyHelper(proxy, "SlicePosition").Get(position, 3);
        plane.Valid = true;
        plane.Renderer = renderer;
        plane.Axis = axis;
        plane.Coordinate = position[axis];
        return plane;
      }
    }
    return plane;
  }

  pqDataRepresentation* slice = nullptr;
  if (!showsGrid(view, grid, &slice) || !slice)
  {
    return plane;
  }
  vtkSMProxy* repr = slice->getProxy();
  int axis = -1;
  for (int a = 0; a < 3; ++a)
  {
    if (grid.dimension(a) == 1)
    {
      axis = a; // a one-slice image shows that slice whatever SliceMode says
    }
  }
  int index = 0;
  if (axis < 0)
  {
    // SliceMode: 5 XY plane (normal z), 6 YZ plane (normal x), 7 XZ plane (normal y)
    const int mode = vtkSMPropertyHelper(repr, "SliceMode", true).GetAsInt();
    axis = mode == 6 ? 0 : (mode == 7 ? 1 : 2);
    // the index is counted from the extent's start and clamped, as vtkPVImageSliceMapper does
    index = std::max(0, std::min(grid.dimension(axis) - 1, vtkSMPropertyHelper(repr, "Slice", true).GetAsInt()));
  }
  plane.Valid = true;
  plane.Renderer = proxy->GetRenderer();
  plane.Representation = repr;
  plane.Axis = axis;
  plane.Coordinate = grid.Origin[axis] + (grid.Extent[2 * axis] + index) * grid.Spacing[axis];
  return plane;
}

bool pqSparseVRSlicePlane::pick(int x, int y, double world[3]) const
{
  if (!this->Valid || !this->Renderer)
  {
    return false;
  }
  const vtkVector3d nearPoint = this->Renderer->DisplayToWorld(vtkVector3d(x, y, 0.0));
  const vtkVector3d farPoint = this->Renderer->DisplayToWorld(vtkVector3d(x, y, 1.0));
  const double along = farPoint[this->Axis] - nearPoint[this->Axis];
  const double length = std::sqrt(vtkMath::Distance2BetweenPoints(nearPoint.GetData(), farPoint.GetData()));
  if (std::fabs(along) < 1e-12 * (1.0 + length))
  {
    return false; // the ray runs within (or parallel to) the plane
  }
  const double t = (this->Coordinate - nearPoint[this->Axis]) / along;
  for (int d = 0; d < 3; ++d)
  {
    world[d] = nearPoint[d] + t * (farPoint[d] - nearPoint[d]);
  }
  world[this->Axis] = this->Coordinate;
  return true;
}
