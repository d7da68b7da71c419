#include "seeds/PaintStrokes.h"

#include "seeds/StrokeFootprint.h"

#include "common/Errors.h"
#include "common/Parallel.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <deque>
#include <sstream>

namespace sparsevr
{
namespace seeds
{
namespace
{
const char* const LayoutHelp =
  "(the layout per stroke: kind, class, radius, axis, n, n x 3 coordinates, and for a region grow "
  "tolerance and maxRadius)";

std::string trimmed(const std::string& s)
{
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
    ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
    --e;
  return s.substr(b, e - b);
}

bool wholeNumber(double v, long long& out)
{
  if (!std::isfinite(v) || v != std::floor(v) || std::fabs(v) > 1e15)
  {
    return false;
  }
  out = static_cast<long long>(v);
  return true;
}

std::string number(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string kindName(StrokeKind k)
{
  switch (k)
  {
    case StrokeKind::Brush:
      return "brush";
    case StrokeKind::Erase:
      return "erase";
    default:
      return "region grow";
  }
}

std::string classList(const std::vector<std::string>& names)
{
  std::string list;
  for (std::size_t c = 0; c < names.size(); ++c)
  {
    list += (c ? ", " : "") + std::to_string(c + 1) + " " + (trimmed(names[c]).empty() ? "(no name)" : names[c]);
  }
  return list.empty() ? std::string("none") : list;
}

// The slice nearest to a continuous index (a slice beyond a double's range, 1e330 voxels away,
// is as far outside as DBL_MAX).
double nearestSlice(long double index)
{
  const long double slice = std::floor(index + 0.5L);
  return static_cast<double>(std::max<long double>(-1.7e308L, std::min<long double>(1.7e308L, slice)));
}

// Where a slice stroke outside the volume lies, for its message: its slice, and when its points
// are not all on that slice (a script may give any coordinates on the axis) the slices they are
// on, so that the message does not print a slice nobody gave without saying where it comes from.
// `remedy` gets what would work when the points are on several slices.
std::string outsideSlice(const PaintStroke& stroke, const GridGeometry& grid, double slice, std::string& remedy)
{
  const int a = stroke.axis;
  double first = slice, last = slice;
  for (const auto& p : stroke.points)
  {
    const double s = nearestSlice(grid.toIndex(p)[a]);
    first = std::min(first, s);
    last = std::max(last, s);
  }
  const char axis = static_cast<char>('x' + a);
  const Extent& whole = grid.whole();
  std::ostringstream msg;
  if (first == last)
  {
    msg << "it is on slice " << slice << " along " << axis;
  }
  else
  {
    msg << "its points are on slices " << first << ".." << last << " along " << axis
        << ", and a stroke on axis " << a << " paints the one slice nearest to their mean, " << slice;
  }
  msg << ", but the volume has slices " << whole.lo(a) << ".." << whole.hi(a);
  remedy = first == last ? std::string()
                         : std::string(": give its points one ") + axis + " inside the volume, or axis -1 for a 3D stroke";
  return msg.str();
}

// `box` grown to hold voxel (i, j, k) (an empty box becomes that voxel).
void growToHold(Extent& box, int i, int j, int k)
{
  if (box.empty())
  {
    box = Extent(i, i, j, j, k, k);
    return;
  }
  const int v[3] = { i, j, k };
  for (int a = 0; a < 3; ++a)
  {
    box.e[2 * a] = std::min(box.e[2 * a], v[a]);
    box.e[2 * a + 1] = std::max(box.e[2 * a + 1], v[a]);
  }
}

// Calls f(i, j, k) for every voxel of `box` in the footprint of a brush or erase stroke (a voxel
// may come more than once, from neighbouring segments); stops when f returns false.
template <class F>
void forEachFootprintVoxel(const PaintStroke& stroke, const GridGeometry& grid, const Extent& box, F&& f)
{
  SegmentBrush brush;
  brush.radius = stroke.radius;
  brush.fixedAxis = stroke.axis;
  brush.slice = stroke.axis >= 0 ? strokeSlice(stroke, grid) : 0.0;
  brush.crossedCells = true;
  const std::size_t np = stroke.points.size();
  for (std::size_t q = 0; q < (np > 1 ? np - 1 : np); ++q)
  {
    const auto a = grid.toIndex(stroke.points[q]);
    const auto b = np > 1 ? grid.toIndex(stroke.points[q + 1]) : a;
    if (!forEachSegmentVoxel(grid, box, a, b, brush, f))
    {
      return;
    }
  }
}

// "(x, y, z)" of a point or index, printed as it is (never after a conversion to int).
template <class T>
std::string triple(const std::array<T, 3>& v)
{
  std::ostringstream s;
  s << "(" << static_cast<double>(v[0]) << ", " << static_cast<double>(v[1]) << ", " << static_cast<double>(v[2])
    << ")";
  return s.str();
}

std::string voxelRanges(const Extent& whole)
{
  std::ostringstream s;
  s << whole.lo(0) << ".." << whole.hi(0) << " x " << whole.lo(1) << ".." << whole.hi(1) << " x " << whole.lo(2)
    << ".." << whole.hi(2);
  return s.str();
}

// The voxel nearest to a region grow's point (on its slice for a slice stroke), as doubles so
// that a point far outside is reported as it is; false if outside the volume.
bool startVoxel(const PaintStroke& stroke, const GridGeometry& grid, std::array<double, 3>& nearest, int ijk[3])
{
  const auto index = grid.toIndex(stroke.points[0]);
  bool inside = true;
  for (int d = 0; d < 3; ++d)
  {
    nearest[d] = d == stroke.axis ? strokeSlice(stroke, grid) : static_cast<double>(std::floor(index[d] + 0.5L));
    inside = inside && nearest[d] >= grid.whole().lo(d) && nearest[d] <= grid.whole().hi(d);
  }
  for (int d = 0; d < 3 && inside; ++d)
  {
    ijk[d] = static_cast<int>(nearest[d]);
  }
  return inside;
}

std::size_t regionGrow(const PaintStroke& stroke, const GridGeometry& grid, int* seeds,
  const float* intensity, double intensityStd, std::vector<std::uint8_t>& visited,
  std::vector<StrokeProblem>& problems, Extent& changed)
{
  const Extent& whole = grid.whole();
  int start[3];
  std::array<double, 3> nearest;
  if (!startVoxel(stroke, grid, nearest, start))
  {
    problems.push_back({ stroke.index,
      "stroke " + std::to_string(stroke.index) + " (region grow) starts at " + triple(stroke.points[0]) +
        ", voxel " + triple(nearest) + ", outside the volume's voxels " + voxelRanges(whole) +
        "; it was not applied." });
    return 0;
  }
  const float reference = intensity[whole.index(start[0], start[1], start[2])];
  if (!std::isfinite(reference))
  {
    problems.push_back({ stroke.index,
      "stroke " + std::to_string(stroke.index) +
        " (region grow) starts on a voxel whose intensity is not a finite number; it was not applied." });
    return 0;
  }
  const double band = stroke.tolerance * intensityStd * (1.0 + 1e-12);
  const double reach2 = stroke.maxRadius * stroke.maxRadius * (1.0 + 1e-12);
  const auto p = grid.toIndex(stroke.points[0]);
  auto accept = [&](int i, int j, int k) {
    const float v = intensity[whole.index(i, j, k)];
    if (!std::isfinite(v) || std::fabs(static_cast<double>(v) - reference) > band)
    {
      return false;
    }
    if (stroke.maxRadius > 0.0)
    {
      // the world distance to the point within the slice (from its projection onto the slice)
      const int v[3] = { i, j, k };
      std::array<double, 3> step;
      for (int d = 0; d < 3; ++d)
      {
        step[d] = d == stroke.axis ? 0.0 : static_cast<double>(v[d] - p[d]);
      }
      if (grid.squaredWorldLength(step) > reach2)
      {
        return false;
      }
    }
    return true;
  };

  visited.assign(whole.count(), 0);
  std::deque<std::array<int, 3>> queue;
  queue.push_back({ start[0], start[1], start[2] });
  visited[whole.index(start[0], start[1], start[2])] = 1;
  std::size_t grown = 0;
  static const int steps[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  while (!queue.empty())
  {
    const auto v = queue.front();
    queue.pop_front();
    seeds[whole.index(v[0], v[1], v[2])] = stroke.label;
    growToHold(changed, v[0], v[1], v[2]);
    ++grown;
    for (const auto& s : steps)
    {
      const int d = s[0] != 0 ? 0 : (s[1] != 0 ? 1 : 2);
      if (d == stroke.axis)
      {
        continue; // a slice grow stays on its slice
      }
      const int n[3] = { v[0] + s[0], v[1] + s[1], v[2] + s[2] };
      if (!whole.contains(n[0], n[1], n[2]))
      {
        continue;
      }
      std::uint8_t& seen = visited[whole.index(n[0], n[1], n[2])];
      if (seen || !accept(n[0], n[1], n[2]))
      {
        seen = 1;
        continue;
      }
      seen = 1;
      queue.push_back({ n[0], n[1], n[2] });
    }
  }
  return grown;
}
} // namespace

bool StrokeList::hasRegionGrow() const
{
  return std::any_of(this->strokes.begin(), this->strokes.end(),
    [](const PaintStroke& s) { return s.kind == StrokeKind::RegionGrow; });
}

std::vector<StrokeProblem> checkClassNames(const std::vector<std::string>& classNames)
{
  std::vector<StrokeProblem> problems;
  for (std::size_t c = 0; c < classNames.size(); ++c)
  {
    const std::string name = trimmed(classNames[c]);
    if (name.empty())
    {
      problems.push_back({ StrokeProblem::NoStroke,
        "class " + std::to_string(c + 1) +
          " has no name in ClassNames: every class needs one (it names the class's probability "
          "array); strokes of that class are not applied." });
      continue;
    }
    for (std::size_t o = 0; o < c; ++o)
    {
      if (trimmed(classNames[o]) == name)
      {
        problems.push_back({ StrokeProblem::NoStroke,
          "classes " + std::to_string(o + 1) + " and " + std::to_string(c + 1) + " are both named '" +
            name + "' in ClassNames: give each class its own name." });
        break;
      }
    }
  }
  return problems;
}

StrokeList parseStrokes(const std::vector<double>& values, const std::vector<std::string>& classNames)
{
  StrokeList list;
  const std::size_t total = values.size();
  std::size_t pos = 0;
  std::size_t index = 0;
  const long long numberOfClasses = static_cast<long long>(classNames.size());
  auto stop = [&](const std::string& why) {
    list.problems.push_back({ index,
      "stroke " + std::to_string(index) + " " + why + " Strokes from " + std::to_string(index) +
        " on are ignored: their layout cannot be read " + LayoutHelp + "." });
  };
  for (; pos < total; ++index)
  {
    const std::size_t remaining = total - pos;
    if (remaining < 5)
    {
      stop("has only " + std::to_string(remaining) + " of the 5 values every stroke starts with.");
      break;
    }
    const double* v = values.data() + pos;
    long long kindValue = -1, n = -1;
    if (!wholeNumber(v[0], kindValue) || kindValue < 0 || kindValue > 2)
    {
      stop("has kind " + number(v[0]) + "; a kind is 0 (brush), 1 (erase) or 2 (region grow).");
      break;
    }
    const StrokeKind kind = static_cast<StrokeKind>(kindValue);
    if (!wholeNumber(v[4], n) || n < 1)
    {
      stop("has " + number(v[4]) + " as its number of points; it needs a whole number of at least 1.");
      break;
    }
    const std::size_t extra = kind == StrokeKind::RegionGrow ? 2 : 0;
    if (static_cast<double>(n) * 3.0 + 5.0 + static_cast<double>(extra) > static_cast<double>(remaining))
    {
      stop("(" + kindName(kind) + ", " + std::to_string(n) + " points) needs " +
        std::to_string(5 + 3 * n + static_cast<long long>(extra)) + " values but the list has only " +
        std::to_string(remaining) + " left.");
      break;
    }
    const std::size_t length = 5 + 3 * static_cast<std::size_t>(n) + extra;
    pos += length;

    PaintStroke stroke;
    stroke.kind = kind;
    stroke.index = index;
    std::string problem;
    long long label = -1, axis = -2;
    const std::string what = "stroke " + std::to_string(index) + " (" + kindName(kind) + ")";
    for (std::size_t q = 0; q < length && problem.empty(); ++q)
    {
      if (!std::isfinite(v[q]))
      {
        problem = what + " holds " + number(v[q]) + " at its value " + std::to_string(q) +
          ": every value must be a finite number " + LayoutHelp + ".";
      }
    }
    if (problem.empty() && !wholeNumber(v[1], label))
    {
      problem = what + " has class " + number(v[1]) + "; a class is a whole number.";
    }
    if (problem.empty())
    {
      const long long lowest = kind == StrokeKind::Erase ? 0 : 1;
      if (label < lowest || label > numberOfClasses)
      {
        problem = what + " has class " + std::to_string(label) + ", but ClassNames names " +
          std::to_string(numberOfClasses) + " class" + (numberOfClasses == 1 ? "" : "es") + " (" +
          classList(classNames) + "): " +
          (label > numberOfClasses ? "add a name for class " + std::to_string(label) + " or use"
                                   : "use") +
          " one of " + (kind == StrokeKind::Erase ? "0 (any class), " : "") + "1.." +
          std::to_string(numberOfClasses) + ".";
      }
      else if (label > 0 && trimmed(classNames[static_cast<std::size_t>(label - 1)]).empty())
      {
        problem = what + " has class " + std::to_string(label) +
          ", which has no name in ClassNames: give class " + std::to_string(label) + " a name.";
      }
    }
    if (problem.empty() && kind != StrokeKind::RegionGrow && v[2] < 0.0)
    {
      problem = what + " has radius " + number(v[2]) + "; a radius is >= 0 (world units).";
    }
    if (problem.empty() && (!wholeNumber(v[3], axis) || axis < -1 || axis > 2))
    {
      problem = what + " has axis " + number(v[3]) +
        "; an axis is 0, 1 or 2 (the slice normal: x, y, z) or -1 (a 3D stroke).";
    }
    if (problem.empty() && kind == StrokeKind::RegionGrow)
    {
      const double tolerance = v[length - 2], maxRadius = v[length - 1];
      if (n != 1)
      {
        problem = what + " has " + std::to_string(n) + " points; a region grow has exactly one.";
      }
      else if (tolerance < 0.0)
      {
        problem = what + " has tolerance " + number(tolerance) + "; a tolerance is >= 0.";
      }
      else if (maxRadius < 0.0)
      {
        problem = what + " has maxRadius " + number(maxRadius) + "; it is >= 0 (0 = no limit).";
      }
      stroke.tolerance = tolerance;
      stroke.maxRadius = maxRadius;
    }
    if (!problem.empty())
    {
      list.problems.push_back({ index, problem + " It was not applied." });
      continue;
    }
    stroke.label = static_cast<int>(label);
    stroke.radius = v[2];
    stroke.axis = static_cast<int>(axis);
    for (long long q = 0; q < n; ++q)
    {
      stroke.points.push_back({ v[5 + 3 * q], v[6 + 3 * q], v[7 + 3 * q] });
    }
    list.strokes.push_back(std::move(stroke));
  }
  return list;
}

double strokeSlice(const PaintStroke& stroke, const GridGeometry& grid)
{
  const int a = stroke.axis;
  if (a < 0 || a > 2 || stroke.points.empty())
  {
    return 0.0;
  }
  long double mean = 0.0L;
  for (const auto& p : stroke.points)
  {
    mean += grid.toIndex(p)[a];
  }
  mean /= static_cast<long double>(stroke.points.size());
  return nearestSlice(mean);
}

double standardDeviation(const float* values, std::size_t count)
{
  const auto first = deterministicSums<2>(count, [&](std::size_t i, std::array<double, 2>& acc) {
    if (std::isfinite(values[i]))
    {
      acc[0] += 1.0;
      acc[1] += values[i];
    }
  });
  if (first[0] < 1.0)
  {
    return 0.0;
  }
  const double mean = first[1] / first[0];
  const double squares = deterministicSum(count, [&](std::size_t i) {
    return std::isfinite(values[i]) ? (values[i] - mean) * (values[i] - mean) : 0.0;
  });
  return std::sqrt(squares / first[0]);
}

PaintResult paintStrokes(const std::vector<PaintStroke>& strokes, const GridGeometry& grid,
  const Extent& piece, int* seeds, const float* intensity, double intensityStd)
{
  if (!seeds || piece.empty() || !grid.whole().contains(piece))
  {
    throw InputError("The Seed Editor needs a non-empty piece inside the volume's extent.");
  }
  PaintResult result;
  result.painted.assign(strokes.size(), 0);
  std::vector<std::uint8_t> visited;
  const Extent& whole = grid.whole();
  for (std::size_t s = 0; s < strokes.size(); ++s)
  {
    const PaintStroke& stroke = strokes[s];
    if (stroke.kind == StrokeKind::RegionGrow)
    {
      if (!intensity || piece != whole)
      {
        throw InputError("A region grow needs the intensity of the whole volume (internal error: "
                         "the caller gave a piece or no intensity).");
      }
      result.painted[s] = regionGrow(stroke, grid, seeds, intensity, intensityStd, visited, result.problems, result.changed);
      continue;
    }
    std::vector<std::size_t> covered;
    forEachFootprintVoxel(stroke, grid, piece, [&](int i, int j, int k) {
      const std::size_t o = piece.index(i, j, k);
      if (stroke.kind == StrokeKind::Brush)
      {
        seeds[o] = stroke.label;
      }
      else if (stroke.label == 0 || seeds[o] == stroke.label)
      {
        seeds[o] = 0;
      }
      covered.push_back(o);
      growToHold(result.changed, i, j, k);
      return true;
    });
    std::sort(covered.begin(), covered.end());
    result.painted[s] = static_cast<std::size_t>(std::unique(covered.begin(), covered.end()) - covered.begin());

    bool touchesVolume = result.painted[s] > 0;
    if (!touchesVolume && piece != whole)
    {
      forEachFootprintVoxel(stroke, grid, whole, [&](int, int, int) {
        touchesVolume = true;
        return false;
      });
    }
    if (!touchesVolume)
    {
      std::ostringstream msg;
      msg << "stroke " << stroke.index << " (" << kindName(stroke.kind) << ") lies outside the volume";
      const double slice = stroke.axis >= 0 ? strokeSlice(stroke, grid) : 0.0;
      std::string remedy;
      if (stroke.axis >= 0 && (slice < whole.lo(stroke.axis) || slice > whole.hi(stroke.axis)))
      {
        msg << ": " << outsideSlice(stroke, grid, slice, remedy);
      }
      else
      {
        msg << ": its first point " << triple(stroke.points[0]) << " is at voxel "
            << triple(grid.toIndex(stroke.points[0])) << ", and the volume has voxels " << voxelRanges(whole);
      }
      const auto b = grid.bounds();
      msg << " (bounds " << b[0] << ".." << b[1] << " x " << b[2] << ".." << b[3] << " x " << b[4] << ".." << b[5]
          << "); it changed nothing" << remedy << ".";
      result.problems.push_back({ stroke.index, msg.str() });
    }
  }
  return result;
}

} // namespace seeds
} // namespace sparsevr
