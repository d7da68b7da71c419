/**
 * @class   pqSparseVRSlicePlane
 * @brief   The slice a render view shows of a volume, and the world point under the mouse on it.
 *
 * Painting must land on the slice the user looks at, not on the camera's focal plane: the point
 * under the mouse is where the view ray through it meets the displayed slice plane. The plane
 * is the Slice representation's (SliceMode gives the normal, Slice the voxel index) in a render
 * view, or, in each 2D pane of the Orthographic Slice View, the view's SlicePosition along that
 * pane's normal. Only representations of data on the painted volume's grid count.
 */

#ifndef pqSparseVRSlicePlane_h
#define pqSparseVRSlicePlane_h

#include <array>

class pqView;
class vtkPVDataInformation;
class vtkRenderer;
class vtkSMProxy;

/// A volume's grid, as the client knows it (from data information).
struct pqSparseVRGrid
{
  bool Valid = false;
  std::array<double, 3> Origin{ 0, 0, 0 };
  std::array<double, 3> Spacing{ 1, 1, 1 };
  std::array<int, 6> Extent{ 0, -1, 0, -1, 0, -1 };

  static pqSparseVRGrid fromDataInformation(vtkPVDataInformation* info);
  bool sameAs(const pqSparseVRGrid& other) const;
  int dimension(int axis) const { return Extent[2 * axis + 1] - Extent[2 * axis] + 1; }
  double smallestSpacing(int exceptAxis = -1) const;
};

class pqSparseVRSlicePlane
{
public:
  bool Valid = false;
  vtkRenderer* Renderer = nullptr;
  int Axis = -1;           // the slice normal (0, 1, 2)
  double Coordinate = 0.0; // the plane's world coordinate along Axis
  vtkSMProxy* Representation = nullptr; // the Slice representation shown (render views only)

  /// The slice under display position (x, y) of `view` showing data on `grid`; invalid if none.
  static pqSparseVRSlicePlane find(pqView* view, const pqSparseVRGrid& grid, int x, int y);

  /// Where the view ray through display position (x, y) meets the plane; false if the ray is
  /// parallel to it.
  bool pick(int x, int y, double world[3]) const;
};

#endif
