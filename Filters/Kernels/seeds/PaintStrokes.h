#pragma once
// The Seed Editor's strokes: what a user paints on the slices of a volume, kept as one flat list
// of numbers (so that the list is a property: undo, state files and scripts replay it), read
// and rasterised into a seed volume (0 = not labeled, 1..L = classes).
//
// Layout of the list, stroke after stroke:
//   kind (0 brush, 1 erase, 2 region grow), class, radius (world units), axis (0, 1, 2: the
//   slice normal; -1: a 3D stroke), n (points), n x 3 world coordinates, and for a region grow
//   (n = 1) two more values: tolerance (in units of the volume's standard deviation) and
//   maxRadius (world units, 0 = no limit).
//
// A brush or erase stroke on axis a paints, within the one slice of voxels nearest to the mean
// of its points' coordinate on a, every voxel whose centre lies within the radius of the
// polyline (distance measured in the slice) and every voxel whose cell the polyline crosses, so
// that even radius 0 marks the voxels under the stroke whatever the spacing. On axis -1 the
// same in 3D (a ball brush). Erase with class 0 clears any class, with class c only class c.
// A region grow starts at the voxel nearest to its point and takes the 4-connected voxels of
// that slice (axis >= 0) or the 6-connected voxels (axis -1) whose intensity differs from the
// start voxel's by at most tolerance x the volume's standard deviation, within maxRadius of the
// point. Strokes apply in order; later strokes win.
//
// Axes, slices and voxels are the grid's own (its index axes): on a volume with a direction
// matrix (an oblique scan) a slice stroke on axis a lies on a slice of voxels normal to the
// image's axis a, and world coordinates are mapped to voxels by the grid's map
// (seeds/GridGeometry.h). Every stroke is clipped to the volume before it is rasterised
// (seeds/StrokeFootprint.h), so that a stroke costs about its footprint inside the volume.

#include "common/Extent.h"
#include "seeds/GridGeometry.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace sparsevr
{
namespace seeds
{

enum class StrokeKind : int
{
  Brush = 0,
  Erase = 1,
  RegionGrow = 2
};

struct PaintStroke
{
  StrokeKind kind = StrokeKind::Brush;
  int label = 1;       // class painted; for Erase: 0 = any class, c = only class c
  double radius = 0.0; // world units (Brush, Erase)
  int axis = 2;        // slice normal (0, 1, 2) or -1 for a 3D stroke
  std::vector<std::array<double, 3>> points;
  double tolerance = 0.0; // RegionGrow: intensity, in units of the volume's standard deviation
  double maxRadius = 0.0; // RegionGrow: world units from the point; 0 = no limit
  std::size_t index = 0;  // position in the stroke list, counted from 0 (for messages)
};

// Something wrong with one stroke (or, with stroke = NoStroke, with the class list).
struct StrokeProblem
{
  static constexpr std::size_t NoStroke = static_cast<std::size_t>(-1);
  std::size_t stroke = NoStroke;
  std::string message;
};

struct StrokeList
{
  std::vector<PaintStroke> strokes; // the valid strokes, in list order
  std::vector<StrokeProblem> problems;
  bool hasRegionGrow() const;
};

// Reads the flat list. `classNames[c-1]` names class c; a stroke may only paint a class with a
// non-blank name. A stroke whose values are wrong (class, radius, axis, NaN, a region grow with
// more than one point) is left out with a problem naming it and the rest is read on; a stroke
// whose layout cannot be read (unknown kind, bad point count, list cut short) ends the reading,
// with a problem saying which strokes were ignored.
StrokeList parseStrokes(const std::vector<double>& values, const std::vector<std::string>& classNames);

// Problems of the class list itself: blank names and repeated names.
std::vector<StrokeProblem> checkClassNames(const std::vector<std::string>& classNames);

// The slice (global index along stroke.axis) a slice stroke paints or grows on: the voxel index
// nearest to the mean of its points' continuous index on that axis, as a double (a stroke far
// outside the volume is on a slice beyond any int).
double strokeSlice(const PaintStroke& stroke, const GridGeometry& grid);

// Standard deviation of the finite values (double accumulation, the same for any thread count).
double standardDeviation(const float* values, std::size_t count);

struct PaintResult
{
  std::vector<std::size_t> painted;    // per stroke: voxels of the piece it set (or cleared)
  std::vector<StrokeProblem> problems; // strokes that touch no voxel of the whole grid
  Extent changed;                      // the smallest box holding every voxel written (empty: none)
};

// Applies `strokes` in order to `seeds`, laid out over `piece` (inside grid.whole()). Brush and
// erase strokes need nothing else and work on any piece. Region grows are a whole-volume
// operation: they need `intensity` laid out over grid.whole(), `piece` == grid.whole(), and the
// standard deviation of the whole volume (`intensityStd`); a caller with region grows must
// therefore work on the whole extent. A stroke that touches no voxel of grid.whole() is reported
// (wherever the piece is) and changes nothing.
PaintResult paintStrokes(const std::vector<PaintStroke>& strokes, const GridGeometry& grid,
  const Extent& piece, int* seeds, const float* intensity = nullptr, double intensityStd = 0.0);

} // namespace seeds
} // namespace sparsevr
