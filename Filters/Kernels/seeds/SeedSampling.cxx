#include "seeds/SeedSampling.h"

#include "seeds/StrokeFootprint.h"

#include "common/Errors.h"
#include "common/Random.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace sparsevr
{
namespace seeds
{
namespace
{

// Largest r <= rmax such that the cube of radius r around (i,j,k), clipped to the whole volume
// (`labels` is laid out over `ext`, which holds that cube), holds
// only label `c`. Grows shell by shell, so it costs O(r^3) only where the voxel is deep inside.
int interiorDepth(const int* labels, const Extent& ext, const Extent& whole, int i, int j, int k, int c, int rmax)
{
  for (int r = 1; r <= rmax; ++r)
  {
    const int x0 = std::max(whole.lo(0), i - r), x1 = std::min(whole.hi(0), i + r);
    const int y0 = std::max(whole.lo(1), j - r), y1 = std::min(whole.hi(1), j + r);
    const int z0 = std::max(whole.lo(2), k - r), z1 = std::min(whole.hi(2), k + r);
    for (int z = z0; z <= z1; ++z)
    {
      for (int y = y0; y <= y1; ++y)
      {
        const bool innerRow = std::abs(z - k) < r && std::abs(y - j) < r;
        for (int x = x0; x <= x1; ++x)
        {
          // only the shell at Chebyshev distance r is new at this radius
          if (innerRow && std::abs(x - i) < r)
          {
            x = std::min(x1, i + r - 1);
            continue;
          }
          if (labels[ext.index(x, y, z)] != c)
          {
            return r - 1;
          }
        }
      }
    }
  }
  return rmax;
}

} // namespace

SeedSamplingResult seedsFromLabels(
  const int* labels, const Extent& extent, const SeedSamplingParameters& p, int* seeds)
{
  SerialCommunicator serial;
  return seedsFromLabels(labels, extent, extent, PieceLayout(extent), p, serial, seeds);
}

SeedSamplingResult seedsFromLabels(const int* labels, const Extent& dataExtent,
  const Extent& outExtent, const PieceLayout& layout, const SeedSamplingParameters& p,
  Communicator& comm, int* seeds)
{
  const Extent& whole = layout.whole();
  if (whole.empty())
  {
    throw InputError("Seeds From Labels needs a non-empty label volume.");
  }
  if (p.axis < 0 || p.axis > 2)
  {
    throw InputError("The slice axis must be 0 (x), 1 (y) or 2 (z).");
  }
  if (p.numberOfSlices < 1)
  {
    throw InputError("At least one slice is needed to place seeds.");
  }
  if (p.erosionRadius < 0)
  {
    throw InputError("The erosion radius cannot be negative.");
  }
  if (!(p.fraction > 0.0 && p.fraction <= 1.0))
  {
    throw InputError("The fraction of interior voxels to keep must lie in (0, 1].");
  }
  if (p.maxPerClassAndSlice < 0)
  {
    throw InputError("The maximum number of seeds per class and slice cannot be negative (0 = no limit).");
  }
  const Extent owned = layout.myPiece().intersect(whole);
  if (!owned.empty())
  {
    Extent needed = owned;
    for (int a = 0; a < 3; ++a)
    {
      needed.e[2 * a] -= p.erosionRadius;
      needed.e[2 * a + 1] += p.erosionRadius;
    }
    if (!labels || !dataExtent.contains(needed.intersect(whole)) || !dataExtent.contains(outExtent) ||
      (!outExtent.empty() && !seeds))
    {
      throw InputError("internal: the labels must cover the piece plus the erosion radius, and the seeds lie inside them");
    }
  }
  if (!outExtent.empty())
  {
    std::fill(seeds, seeds + outExtent.count(), 0);
  }
  int localMax = 0;
  layout.forEachOwnedRun(whole, [&](int j, int k, int x0, int x1) {
    const int* row = labels + dataExtent.index(x0, j, k);
    for (int x = 0; x <= x1 - x0; ++x)
    {
      localMax = std::max(localMax, row[x]);
    }
  });
  const int L = static_cast<int>(comm.allReduceMax(static_cast<double>(localMax)));
  if (L < 1)
  {
    throw InputError("The label array holds no class (all labels are <= 0).");
  }

  // Which classes appear on each slice of the whole volume.
  const int axis = p.axis;
  const int numSlices = whole.dim(axis);
  const std::size_t width = static_cast<std::size_t>(L) + 1;
  std::vector<double> present(static_cast<std::size_t>(numSlices) * width, 0.0);
  layout.forEachOwnedRun(whole, [&](int j, int k, int x0, int x1) {
    const int* row = labels + dataExtent.index(x0, j, k);
    for (int x = x0; x <= x1; ++x)
    {
      const int c = row[x - x0];
      if (c > 0)
      {
        const int s = (axis == 0 ? x : axis == 1 ? j : k) - whole.lo(axis);
        present[static_cast<std::size_t>(s) * width + static_cast<std::size_t>(c)] = 1.0;
      }
    }
  });
  comm.allReduceMax(present);
  std::vector<char> inVolume(width, 0);
  for (int s = 0; s < numSlices; ++s)
  {
    for (std::size_t c = 1; c < width; ++c)
    {
      inVolume[c] |= present[static_cast<std::size_t>(s) * width + c] > 0.0 ? 1 : 0;
    }
  }

  // Candidate slices hold every class; if none does, those holding the most classes.
  std::vector<int> candidates;
  int bestCount = 0;
  for (int s = 0; s < numSlices; ++s)
  {
    int count = 0;
    for (std::size_t c = 1; c < width; ++c)
    {
      count += present[static_cast<std::size_t>(s) * width + c] > 0.0 ? 1 : 0;
    }
    if (count > bestCount)
    {
      bestCount = count;
      candidates.clear();
    }
    if (count == bestCount && count > 0)
    {
      candidates.push_back(s);
    }
  }
  // Evenly spread over the candidates, so strokes sample the structures' whole extent.
  SeedSamplingResult result;
  result.numberOfClasses = L;
  result.seedsPerClass.assign(static_cast<std::size_t>(L), 0);
  const int C = static_cast<int>(candidates.size());
  const int N = std::min(p.numberOfSlices, C);
  for (int s = 0; s < N; ++s)
  {
    const int pick = static_cast<int>(std::floor((s + 0.5) * C / N));
    result.slices.push_back(whole.lo(axis) + candidates[static_cast<std::size_t>(std::min(pick, C - 1))]);
  }

  // The voxels of each class on a slice, in the slice's scan order (w outer, u inner) over the
  // whole volume, with their interior depths: gathered from the ranks that own them.
  const int u = axis == 0 ? 1 : 0;
  const int w = axis == 2 ? 1 : 2;
  const std::int64_t rowLength = whole.dim(u);
  struct Candidate
  {
    std::int64_t position; // (b - whole.lo(w)) * rowLength + (a - whole.lo(u))
    std::int32_t label;
    std::int32_t depth;
  };
  std::vector<std::vector<std::int64_t>> interior(width);
  std::vector<std::vector<int>> depthOf(width);
  for (std::size_t si = 0; si < result.slices.size(); ++si)
  {
    const int slice = result.slices[si];
    Extent plane = whole;
    plane.e[2 * axis] = plane.e[2 * axis + 1] = slice;
    std::vector<Candidate> local;
    layout.forEachOwnedRun(plane, [&](int j, int k, int x0, int x1) {
      for (int x = x0; x <= x1; ++x)
      {
        const int c = labels[dataExtent.index(x, j, k)];
        if (c <= 0)
        {
          continue;
        }
        const int ijk[3] = { x, j, k };
        Candidate cand;
        cand.position = static_cast<std::int64_t>(ijk[w] - whole.lo(w)) * rowLength + (ijk[u] - whole.lo(u));
        cand.label = c;
        cand.depth = interiorDepth(labels, dataExtent, whole, x, j, k, c, p.erosionRadius);
        local.push_back(cand);
      }
    });
    std::vector<Candidate> all;
    if (comm.size() == 1)
    {
      all.swap(local);
    }
    else
    {
      ByteWriter out;
      out.putVector(local);
      for (const std::string& bytes : comm.allGather(out.bytes()))
      {
        ByteReader in(bytes);
        const auto theirs = in.getVector<Candidate>();
        all.insert(all.end(), theirs.begin(), theirs.end());
      }
      std::sort(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) { return a.position < b.position; });
    }
    for (auto& list : interior)
    {
      list.clear();
    }
    for (auto& list : depthOf)
    {
      list.clear();
    }
    for (const Candidate& cand : all)
    {
      interior[static_cast<std::size_t>(cand.label)].push_back(cand.position);
      depthOf[static_cast<std::size_t>(cand.label)].push_back(cand.depth);
    }
    for (int c = 1; c <= L; ++c)
    {
      const auto& cand = interior[static_cast<std::size_t>(c)];
      const auto& depth = depthOf[static_cast<std::size_t>(c)];
      if (cand.empty())
      {
        continue;
      }
      // Erode as far as asked; a class too thin for that keeps its deepest voxels instead.
      const int deepest = *std::max_element(depth.begin(), depth.end());
      const int r = std::min(p.erosionRadius, deepest);
      std::vector<std::int64_t> pool;
      for (std::size_t q = 0; q < cand.size(); ++q)
      {
        if (depth[q] >= r)
        {
          pool.push_back(cand[q]);
        }
      }
      std::size_t keep = static_cast<std::size_t>(std::ceil(p.fraction * static_cast<double>(pool.size())));
      if (p.maxPerClassAndSlice > 0)
      {
        keep = std::min(keep, static_cast<std::size_t>(p.maxPerClassAndSlice));
      }
      Rng rng(p.seed, static_cast<std::uint64_t>(slice) * 4096u + static_cast<std::uint64_t>(c));
      for (std::size_t q = 0; q < keep; ++q)
      {
        const std::size_t pickIndex = q + static_cast<std::size_t>(rng.below(pool.size() - q));
        std::swap(pool[q], pool[pickIndex]);
        int ijk[3];
        ijk[axis] = slice;
        ijk[u] = whole.lo(u) + static_cast<int>(pool[q] % rowLength);
        ijk[w] = whole.lo(w) + static_cast<int>(pool[q] / rowLength);
        if (outExtent.contains(ijk[0], ijk[1], ijk[2]))
        {
          seeds[outExtent.index(ijk[0], ijk[1], ijk[2])] = c;
        }
      }
      result.seedsPerClass[static_cast<std::size_t>(c - 1)] += keep;
    }
  }
  for (int c = 1; c <= L; ++c)
  {
    if (inVolume[static_cast<std::size_t>(c)] && result.seedsPerClass[static_cast<std::size_t>(c - 1)] == 0)
    {
      result.classesWithoutSeeds.push_back(c);
    }
  }
  return result;
}

std::vector<std::size_t> rasterizeStrokes(const std::vector<Stroke>& strokes, double brushRadius,
  const GridGeometry& grid, const Extent& piece, int* seeds)
{
  if (!seeds || piece.empty())
  {
    throw InputError("Scribble needs a non-empty reference grid.");
  }
  if (!(brushRadius >= 0.0) || !std::isfinite(brushRadius))
  {
    throw InputError("The brush radius must be a finite number >= 0.");
  }
  const double hmin = std::min(grid.voxelSize(0), std::min(grid.voxelSize(1), grid.voxelSize(2)));
  SegmentBrush brush;
  brush.radius = std::max(brushRadius, 0.5 * hmin);
  // and every voxel whose cell the line crosses: a ball of half a voxel misses every voxel centre
  // of a line between them (y 2.3, z 9.51 on a unit grid: the nearest centre is 0.57 away), and
  // on an anisotropic grid half the smallest spacing is far less than the others (the fuzz
  // harness's far_strokes, seed 11: such lines painted nothing)
  brush.crossedCells = true;
  std::vector<std::size_t> written(strokes.size(), 0);

  for (std::size_t s = 0; s < strokes.size(); ++s)
  {
    const Stroke& stroke = strokes[s];
    if (stroke.label < 0)
    {
      throw InputError("Stroke labels must be >= 0 (0 erases seeds).");
    }
    const std::size_t np = stroke.points.size();
    std::vector<std::size_t> covered;
    for (std::size_t q = 0; q < (np > 1 ? np - 1 : np); ++q)
    {
      const auto a = grid.toIndex(stroke.points[q]);
      const auto b = np > 1 ? grid.toIndex(stroke.points[q + 1]) : a;
      forEachSegmentVoxel(grid, piece, a, b, brush, [&](int i, int j, int k) {
        const std::size_t o = piece.index(i, j, k);
        seeds[o] = stroke.label;
        covered.push_back(o);
        return true;
      });
    }
    std::sort(covered.begin(), covered.end());
    written[s] = static_cast<std::size_t>(std::unique(covered.begin(), covered.end()) - covered.begin());
  }
  return written;
}

} // namespace seeds
} // namespace sparsevr
