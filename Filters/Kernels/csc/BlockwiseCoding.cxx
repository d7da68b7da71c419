#include "csc/BlockwiseCoding.h"
#include "csc/SlabCoding.h"

#include "common/Errors.h"
#include "common/HaloExchange.h"
#include "common/Random.h"
#include "csc/FFT.h"
#include "csc/GridCount.h"
#include "csc/LearningMosaic.h"
#include "csc/LevelMessages.h"
#include "csc/Pyramid.h"
#include "features/GaussianKernel.h"
#include "features/GaussianSmoothing.h"
#include "features/SeparableConvolution.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>

namespace sparsevr
{
namespace csc
{
namespace
{
using Dims = std::array<int, 3>;

double secondsSince(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ---------------------------------------------------------------------------------------------
// Where each grid position of a block's coding grid reads the level input, per axis. Positions
// are "virtual" coordinates: whole-volume indices extended beyond the faces, which the halo
// exchange fills with what whole-volume coding sees there (see virtualToWhole).

struct AxisMap
{
  std::vector<int> virtualOf; // grid position -> virtual coordinate
  int grid() const { return static_cast<int>(this->virtualOf.size()); }
};

// The block's range [o0, o1] on an axis of the volume [w0, w1]; `support` is the level's atom size
// on the axis and `clamped` whether the axis is shorter than the filter size (atoms span it).
AxisMap axisMap(int o0, int o1, int w0, int w1, int halo, int support, bool clamped, Boundary boundary)
{
  AxisMap m;
  const int own = o1 - o0 + 1;
  const int whole = w1 - w0 + 1;
  if (support <= 1 || halo <= 0)
  {
    // flat atoms: every slice along this axis is coded on its own
    for (int p = 0; p < own; ++p)
    {
      m.virtualOf.push_back(o0 + p);
    }
    return m;
  }
  // the periodic axis whole-volume coding codes: the axis (Circular; and an axis the atoms span,
  // whose support follows the grid), or the axis with its mirror-padded band (Padded)
  const int period = boundary == Boundary::Padded && !clamped ? fftFriendlySize(whole + support - 1) : whole;
  if (clamped || own + 2 * halo >= period)
  {
    // the whole periodic axis, turned so that the block starts at position 0: exactly what
    // whole-volume coding does along it (the halo exchange shows the padding band)
    for (int p = 0; p < period; ++p)
    {
      m.virtualOf.push_back(p <= own - 1 + halo ? o0 + p : o0 + p - period);
    }
    return m;
  }
  // the block, its high halo, filler reflected at the halo's end, and (wrapping around to the
  // grid's end) its low halo
  const int grid = fftFriendlySize(own + 2 * halo);
  const int extra = grid - own - 2 * halo;
  const int high = halo + (extra + 1) / 2;
  const int hiEnd = o1 + halo, loEnd = o0 - halo;
  for (int p = 0; p < grid; ++p)
  {
    int v;
    if (p < own)
    {
      v = o0 + p;
    }
    else if (p < own + high)
    {
      v = o1 + 1 + (p - own);
      if (v > hiEnd)
      {
        v = std::max(o0, 2 * hiEnd - v);
      }
    }
    else
    {
      v = o0 - (grid - p);
      if (v < loEnd)
      {
        v = std::min(o1, 2 * loEnd - v);
      }
    }
    m.virtualOf.push_back(v);
  }
  return m;
}

// ---------------------------------------------------------------------------------------------
// The learning mosaic of HierarchicalCSC (csc/LearningMosaic.h), gathered from the ranks: the
// same cells, candidates and order, so that the mosaic is the one a single process learns from.

// The mosaic on rank 0 (empty elsewhere).
std::vector<float> gatherMosaic(const MosaicPlan& plan, const HaloBox& mine, const PieceLayout& layout,
  const HaloExchange& exchange, std::uint64_t seed, std::uint64_t stream, Communicator& comm)
{
  const Extent& whole = layout.whole();
  const Dims dims = whole.dims();
  const std::vector<Dims> corner = mosaicCandidates(plan, dims, seed, stream);
  const int candidates = static_cast<int>(corner.size());
  auto cellBox = [&](int c) {
    const Dims& o = corner[static_cast<std::size_t>(c)];
    return Extent(whole.lo(0) + o[0], whole.lo(0) + o[0] + plan.cell[0] - 1, whole.lo(1) + o[1],
      whole.lo(1) + o[1] + plan.cell[1] - 1, whole.lo(2) + o[2], whole.lo(2) + o[2] + plan.cell[2] - 1);
  };
  std::vector<double> sums(static_cast<std::size_t>(2 * candidates), 0.0);
  for (int c = 0; c < candidates; ++c)
  {
    double s = 0.0, s2 = 0.0;
    layout.forEachOwnedRun(cellBox(c), [&](int j, int k, int x0, int x1) {
      for (int x = x0; x <= x1; ++x)
      {
        const double v = mine.at(x, j, k);
        s += v;
        s2 += v * v;
      }
    });
    sums[static_cast<std::size_t>(2 * c)] = s;
    sums[static_cast<std::size_t>(2 * c + 1)] = s2;
  }
  comm.allReduceSum(sums);
  const double n = static_cast<double>(countOf(plan.cell));
  std::vector<double> variance(static_cast<std::size_t>(candidates));
  for (int c = 0; c < candidates; ++c)
  {
    const double m = sums[static_cast<std::size_t>(2 * c)] / n;
    variance[static_cast<std::size_t>(c)] = sums[static_cast<std::size_t>(2 * c + 1)] / n - m * m;
  }
  const std::vector<int> order = mosaicOrder(variance);
  std::vector<float> mosaic;
  if (comm.rank() == 0)
  {
    mosaic.assign(countOf(plan.shape), 0.0f);
  }
  const std::size_t mx = static_cast<std::size_t>(plan.shape[0]), my = static_cast<std::size_t>(plan.shape[1]);
  int slot = 0;
  for (int gz = 0; gz < plan.grid[2]; ++gz)
    for (int gy = 0; gy < plan.grid[1]; ++gy)
      for (int gx = 0; gx < plan.grid[0]; ++gx, ++slot)
      {
        const Extent box = cellBox(order[static_cast<std::size_t>(slot)]);
        const std::vector<float> cell = exchange.gather(mine, box);
        if (comm.rank() != 0)
        {
          continue;
        }
        std::size_t i = 0;
        for (int z = 0; z < plan.cell[2]; ++z)
          for (int y = 0; y < plan.cell[1]; ++y)
          {
            float* out = mosaic.data() +
              (static_cast<std::size_t>(gz * plan.cell[2] + z) * my + static_cast<std::size_t>(gy * plan.cell[1] + y)) * mx +
              static_cast<std::size_t>(gx * plan.cell[0]);
            std::copy(cell.begin() + static_cast<std::ptrdiff_t>(i), cell.begin() + static_cast<std::ptrdiff_t>(i + plan.cell[0]), out);
            i += static_cast<std::size_t>(plan.cell[0]);
          }
      }
  return mosaic;
}

// Runs `work` on rank 0 only and gives every rank its bytes, or makes every rank throw what
// it threw (Cancelled, or InputError with its message): the pattern of the collective stages
// whose work one process does (learning, Auto's choice).
std::string fromRankZero(Communicator& comm, const std::function<std::string()>& work)
{
  std::string packed, failed;
  if (comm.rank() == 0)
  {
    try
    {
      packed = work();
    }
    catch (const Cancelled&)
    {
      failed = "cancelled";
    }
    catch (const std::exception& e)
    {
      failed = *e.what() ? e.what() : "internal: an unnamed failure on rank 0";
    }
  }
  comm.broadcast(failed, 0);
  if (failed == "cancelled")
  {
    throw Cancelled();
  }
  if (!failed.empty())
  {
    throw InputError(failed);
  }
  comm.broadcast(packed, 0);
  return packed;
}

// ---------------------------------------------------------------------------------------------
// Reports and dictionaries between ranks.

void putReport(ByteWriter& w, const LevelReport& r)
{
  w.putVector(r.learningObjective).putVector(r.learningPrimal).putVector(r.learningDual).putVector(r.learningRho);
  w.putVector(r.updateFidelity).putVector(r.updatePrimal).putVector(r.updateDual).putVector(r.updateRho);
  w.put(r.learningIterations).put(r.learningSeconds).put(static_cast<int>(r.learned ? 1 : 0));
  w.put(r.learningGrid[0]).put(r.learningGrid[1]).put(r.learningGrid[2]).put(r.learningCells);
}

void getReport(ByteReader& in, LevelReport& r)
{
  r.learningObjective = in.getVector<double>();
  r.learningPrimal = in.getVector<double>();
  r.learningDual = in.getVector<double>();
  r.learningRho = in.getVector<double>();
  r.updateFidelity = in.getVector<double>();
  r.updatePrimal = in.getVector<double>();
  r.updateDual = in.getVector<double>();
  r.updateRho = in.getVector<double>();
  r.learningIterations = in.get<int>();
  r.learningSeconds = in.get<double>();
  r.learned = in.get<int>() != 0;
  for (int a = 0; a < 3; ++a)
  {
    r.learningGrid[static_cast<std::size_t>(a)] = in.get<int>();
  }
  r.learningCells = in.get<int>();
}

void putDictionary(ByteWriter& w, const Dictionary& d)
{
  w.put(d.count).put(d.support[0]).put(d.support[1]).put(d.support[2]).putVector(d.atoms);
}

Dictionary getDictionary(ByteReader& in)
{
  Dictionary d;
  d.count = in.get<int>();
  for (int a = 0; a < 3; ++a)
  {
    d.support[static_cast<std::size_t>(a)] = in.get<int>();
  }
  d.atoms = in.getVector<float>();
  return d;
}

// Sums per iteration over blocks that ran different numbers of iterations (each block's last
// value carried on), then over the ranks.
std::vector<double> sumHistories(const std::vector<std::vector<double>>& histories, Communicator& comm)
{
  std::size_t length = 0;
  for (const auto& h : histories)
  {
    length = std::max(length, h.size());
  }
  length = static_cast<std::size_t>(comm.allReduceMax(static_cast<double>(length)));
  std::vector<double> sum(length, 0.0);
  for (const auto& h : histories)
  {
    for (std::size_t i = 0; i < length && !h.empty(); ++i)
    {
      sum[i] += h[std::min(i, h.size() - 1)];
    }
  }
  comm.allReduceSum(sum);
  return sum;
}
} // namespace

BlockwiseCoding::BlockwiseCoding(const HierarchicalParameters& parameters, const BlockwiseOptions& options)
  : Parameters(parameters)
  , Options(options)
{
}

std::array<int, 3> BlockwiseCoding::halo(int level, const std::array<int, 3>& wholeDims) const
{
  // in voxels of the level's grid: with Pyramid, coarse voxels around coarse atoms
  const Dims support = HierarchicalCSC(this->Parameters).levelSupport(wholeDims, level);
  Dims h{ 0, 0, 0 };
  for (int a = 0; a < 3; ++a)
  {
    const int s = support[static_cast<std::size_t>(a)];
    h[static_cast<std::size_t>(a)] = s > 1 ? static_cast<int>(std::ceil(this->Options.haloFactor * s)) : 0;
  }
  return h;
}

std::vector<Extent> BlockwiseCoding::planBlocks(const Extent& piece) const
{
  std::vector<Extent> blocks;
  if (piece.empty())
  {
    return blocks;
  }
  Dims splits{ 1, 1, 1 };
  const Dims n = piece.dims();
  auto largest = [&]() {
    Dims b;
    for (int a = 0; a < 3; ++a)
    {
      b[static_cast<std::size_t>(a)] = (n[static_cast<std::size_t>(a)] + splits[static_cast<std::size_t>(a)] - 1) / splits[static_cast<std::size_t>(a)];
    }
    return b;
  };
  while (this->Options.maxBlockVoxels > 0 && countOf(largest()) > this->Options.maxBlockVoxels)
  {
    const Dims b = largest();
    int axis = -1;
    for (int a = 0; a < 3; ++a)
    {
      if (b[static_cast<std::size_t>(a)] > 1 && (axis < 0 || b[static_cast<std::size_t>(a)] > b[static_cast<std::size_t>(axis)]))
      {
        axis = a;
      }
    }
    if (axis < 0)
    {
      break;
    }
    ++splits[static_cast<std::size_t>(axis)];
  }
  for (int cz = 0; cz < splits[2]; ++cz)
    for (int cy = 0; cy < splits[1]; ++cy)
      for (int cx = 0; cx < splits[0]; ++cx)
      {
        const int c[3] = { cx, cy, cz };
        Extent b;
        for (int a = 0; a < 3; ++a)
        {
          const int sa = splits[static_cast<std::size_t>(a)], na = n[static_cast<std::size_t>(a)];
          b.e[2 * a] = piece.lo(a) + na * c[a] / sa;
          b.e[2 * a + 1] = piece.lo(a) + na * (c[a] + 1) / sa - 1;
        }
        if (!b.empty())
        {
          blocks.push_back(b);
        }
      }
  return blocks;
}

namespace
{
struct BlockGrid
{
  std::array<AxisMap, 3> axes;
  Dims dims() const { return { axes[0].grid(), axes[1].grid(), axes[2].grid() }; }
};

BlockGrid blockGrid(const Extent& block, const Extent& whole, const Dims& halo, const Dims& support, int filterSize,
  Boundary boundary)
{
  BlockGrid g;
  for (int a = 0; a < 3; ++a)
  {
    g.axes[static_cast<std::size_t>(a)] = axisMap(block.lo(a), block.hi(a), whole.lo(a), whole.hi(a),
      halo[static_cast<std::size_t>(a)], support[static_cast<std::size_t>(a)], whole.dim(a) < filterSize, boundary);
  }
  return g;
}

// Pooled responses of one block, as whole-volume coding pools them: |r_k| smoothed by a Gaussian
// of poolingScale times the atom's size per axis with the 'reflect' border at the volume's faces.
// The coding grid is periodic (the low halo wraps to the grid's end) and beyond the volume's
// faces holds what whole-volume coding sees there, so the pooling reads |r_k| from the grid
// into a box of the block plus the Gaussian's radius on every side, in volume order, mirrored
// at the volume's faces; interior voxels of the block are then pooled exactly when the radius
// fits in the halo (it is one atom width: BlockHalo >= 1).
void poolBlock(const std::vector<std::vector<float>>& raw, const BlockGrid& g, const Extent& block, const Extent& whole,
  const Dims& support, double poolingScale, Boundary boundary, const Extent& piece, float* const* pooledOut)
{
  std::array<double, 3> sigma{};
  std::array<std::vector<int>, 3> gridOf; // box position -> grid position
  Dims box{};
  Dims radius{};
  for (int a = 0; a < 3; ++a)
  {
    const std::size_t A = static_cast<std::size_t>(a);
    sigma[A] = support[A] > 1 ? poolingScale * support[A] : 0.0;
    radius[A] = block.dim(a) > 1 || whole.dim(a) > 1 ? features::GaussianKernel::radiusFor(sigma[A]) : 0;
    if (whole.dim(a) == 1)
    {
      radius[A] = 0;
    }
    const std::vector<int>& v = g.axes[A].virtualOf;
    // the grid position of every voxel of the volume the grid holds: at its own coordinate, or
    // (Circular) at a periodic image of it, as on an axis coded whole with the block first
    std::vector<int> at(static_cast<std::size_t>(whole.dim(a)), -1);
    for (int pass = 0; pass < (boundary == Boundary::Circular ? 2 : 1); ++pass)
    {
      for (std::size_t x = 0; x < v.size(); ++x)
      {
        const bool inside = v[x] >= whole.lo(a) && v[x] <= whole.hi(a);
        if (inside != (pass == 0))
        {
          continue;
        }
        const int period = whole.dim(a);
        const int c = ((v[x] - whole.lo(a)) % period + period) % period;
        if (at[static_cast<std::size_t>(c)] < 0)
        {
          at[static_cast<std::size_t>(c)] = static_cast<int>(x);
        }
      }
    }
    box[A] = block.dim(a) + 2 * radius[A];
    for (int t = 0; t < box[A]; ++t)
    {
      int c = features::reflectIndex(block.lo(a) - radius[A] + t, whole.lo(a), whole.hi(a));
      int x = at[static_cast<std::size_t>(c - whole.lo(a))];
      if (x < 0)
      {
        // beyond the halo (a halo thinner than the radius): the nearest voxel of the block
        c = std::min(std::max(c, block.lo(a)), block.hi(a));
        x = at[static_cast<std::size_t>(c - whole.lo(a))];
      }
      gridOf[A].push_back(x);
    }
  }
  const Dims dims = g.dims();
  const std::size_t boxCount = countOf(box);
  std::vector<float> values(boxCount), work;
  for (std::size_t k = 0; k < raw.size(); ++k)
  {
    std::size_t o = 0;
    for (int z = 0; z < box[2]; ++z)
      for (int y = 0; y < box[1]; ++y)
      {
        const std::size_t row = (static_cast<std::size_t>(gridOf[2][static_cast<std::size_t>(z)]) * dims[1] +
                                  static_cast<std::size_t>(gridOf[1][static_cast<std::size_t>(y)])) * dims[0];
        for (int x = 0; x < box[0]; ++x)
        {
          values[o++] = std::fabs(raw[k][row + static_cast<std::size_t>(gridOf[0][static_cast<std::size_t>(x)])]);
        }
      }
    features::gaussianSmooth(values.data(), box, sigma, values.data(), work);
    const Dims bd = block.dims();
    for (int z = 0; z < bd[2]; ++z)
      for (int y = 0; y < bd[1]; ++y)
      {
        const std::size_t from = ((static_cast<std::size_t>(z + radius[2])) * box[1] + static_cast<std::size_t>(y + radius[1])) * box[0] +
          static_cast<std::size_t>(radius[0]);
        std::copy_n(values.data() + from, bd[0], pooledOut[k] + piece.index(block.lo(0), block.lo(1) + y, block.lo(2) + z));
      }
  }
}

// Level m's grid in blockwise coding: the volume's, or with LevelResolution Pyramid the volume
// reduced levelShift(m) times (csc/Pyramid.h), on which the level's blocks, halos and codes
// live. Its voxels are those of the whole volume's pyramid (coarse voxel c stands for volume
// voxel lo + 2^shift (c - lo)), so a block of any origin codes the voxels whole-volume coding
// codes there.
struct LevelGrid
{
  int shift = 0;
  Extent whole;        // reducedExtent(volume, shift)
  Dims support{};      // the level's atoms (HierarchicalCSC::levelSupport)
  int filterSize = 1;  // FilterSizes[m] on this grid (divided by 2^shift, rounded up)
  Dims halo{};         // per side, in this grid's voxels
  // the blocks of the piece this level codes: the piece's, or the piece as one block (see
  // levelGridsOf)
  std::vector<Extent> blocks;
  // per block: the voxels of this grid its coding covers (the block itself at
  // shift 0; else the coarse voxels the expansion of the block reads, one beyond its own), and
  // those it gives the next level's input (the coarse voxels standing for the block's voxels,
  // which tile the coarse piece as the blocks tile the piece)
  std::vector<Extent> coded, owned;
};

// g's blocks set to `blocks`, with the voxels of g's grid each codes and owns.
void setBlocks(LevelGrid& g, const Extent& volume, const std::vector<Extent>& blocks)
{
  g.blocks = blocks;
  g.coded.clear();
  g.owned.clear();
  for (const Extent& block : blocks)
  {
    g.coded.push_back(g.shift == 0 ? block : expansionSupport(block, volume, g.shift));
    g.owned.push_back(coarseVoxelsOf(block, volume, g.shift));
  }
}

LevelGrid levelGridOf(const BlockwiseCoding& coding, const HierarchicalParameters& p, int m, const Extent& volume,
  const std::vector<Extent>& blocks)
{
  const HierarchicalCSC h(p);
  LevelGrid g;
  g.shift = h.levelShift(m);
  g.whole = reducedExtent(volume, g.shift);
  g.support = h.levelSupport(volume.dims(), m);
  const int factor = 1 << g.shift;
  g.filterSize = (p.filterSizes[static_cast<std::size_t>(m)] + factor - 1) / factor;
  g.halo = coding.halo(m, volume.dims());
  setBlocks(g, volume, blocks);
  return g;
}

BlockGrid codingGridOf(const LevelGrid& g, std::size_t block, Boundary boundary)
{
  return blockGrid(g.coded[block], g.whole, g.halo, g.support, g.filterSize, boundary);
}

// `box` grown to hold every block's coding grid on level grid g (in its virtual coordinates).
Extent withBlockGrids(Extent box, const LevelGrid& g, Boundary boundary)
{
  for (std::size_t b = 0; b < g.coded.size(); ++b)
  {
    const BlockGrid grid = codingGridOf(g, b, boundary);
    Extent reach;
    for (int a = 0; a < 3; ++a)
    {
      const auto& v = grid.axes[static_cast<std::size_t>(a)].virtualOf;
      reach.e[2 * a] = *std::min_element(v.begin(), v.end());
      reach.e[2 * a + 1] = *std::max_element(v.begin(), v.end());
    }
    box = boundingBox(box, reach);
  }
  return box;
}

// Scratch of writeBlock, kept between blocks.
struct BlockScratch
{
  std::vector<float> window, fine;
};

// A level's values on its grid (`values`, rows of layout[0] voxels, layout[1] rows per plane,
// the block's coded window of the grid at its origin) written into `out` (dense over `piece`)
// for the voxels of `block`: copied at shift 0, else interpolated from the window onto the
// block's voxels (csc/Pyramid.h expand).
void writeBlock(const float* values, const Dims& layout, const LevelGrid& g, std::size_t b, const Extent& block,
  const Extent& piece, float* out, BlockScratch& scratch)
{
  const Dims bd = block.dims();
  auto rowOf = [](const Dims& l, int y, int z) {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(l[1]) + static_cast<std::size_t>(y)) *
      static_cast<std::size_t>(l[0]);
  };
  const float* source = values;
  Dims sourceLayout = layout;
  if (g.shift > 0)
  {
    const Extent& window = g.coded[b];
    const Dims wd = window.dims();
    scratch.window.resize(window.count());
    for (int z = 0; z < wd[2]; ++z)
      for (int y = 0; y < wd[1]; ++y)
      {
        std::copy_n(values + rowOf(layout, y, z), wd[0], scratch.window.data() + rowOf(wd, y, z));
      }
    scratch.fine.resize(block.count());
    expand(scratch.window.data(), window, g.whole, 1 << g.shift, block, scratch.fine.data());
    source = scratch.fine.data();
    sourceLayout = bd;
  }
  for (int z = 0; z < bd[2]; ++z)
    for (int y = 0; y < bd[1]; ++y)
    {
      std::copy_n(source + rowOf(sourceLayout, y, z), bd[0], out + piece.index(block.lo(0), block.lo(1) + y, block.lo(2) + z));
    }
}

// The box level m's input and reconstruction live in: this rank's voxels of the level's grid
// and every block's coding grid, of every level on the same grid (with Full: all levels, so that
// one box serves the whole hierarchy).
Extent blocksBox(const std::vector<LevelGrid>& grids, int m, const Extent& levelPiece, Boundary boundary)
{
  Extent box = levelPiece;
  for (const LevelGrid& g : grids)
  {
    if (g.shift == grids[static_cast<std::size_t>(m)].shift)
    {
      box = withBlockGrids(box, g, boundary);
    }
  }
  return box;
}

// The fine voxels a reduction to the next level's grid reads: the level piece and two voxels of
// the neighbours' on every side (the binomial filter's support), within the level's grid.
Extent reductionBox(const Extent& levelPiece, const Extent& levelWhole)
{
  return grown(levelPiece, { 2, 2, 2 }).intersect(levelWhole);
}

// The voxels of a level's grid (reduced `shift` times) slab coding gives a rank for `piece`: the
// piece itself, or on a coarse grid the voxels its expansion reads.
Extent slabWindow(const Extent& piece, const Extent& whole, int shift)
{
  return shift == 0 ? piece : expansionSupport(piece, whole, shift);
}

// Every level's grid with the blocks it codes: the piece's blocks, or the piece as one block
// where its coding grid is no larger than the largest block grid of any level (the memory the
// blocks need anyway) and smaller than the level's block grids together. That is where the
// halos grow to span most of a coarse level's grid: at 256^3 in 8 blocks with Pyramid, level
// 3's eight blocks each coded the whole 64^3 grid (11.5 s against whole coding's 1.5 s) and
// level 2's eight 98^3 grids held 3.6 times its 128^3 voxels (35.6 s against 8.4 s).
std::vector<LevelGrid> levelGridsOf(const BlockwiseCoding& coding, const HierarchicalParameters& p, const Extent& whole,
  const std::vector<Extent>& blocks)
{
  std::vector<LevelGrid> grids;
  std::vector<std::size_t> together;
  std::size_t largest = 0;
  for (int m = 0; m < p.levels; ++m)
  {
    grids.push_back(levelGridOf(coding, p, m, whole, blocks));
    std::size_t sum = 0;
    for (std::size_t b = 0; b < blocks.size(); ++b)
    {
      const std::size_t voxels = countOf(codingGridOf(grids.back(), b, p.boundary).dims());
      largest = std::max(largest, voxels);
      sum += voxels;
    }
    together.push_back(sum);
  }
  if (blocks.size() < 2)
  {
    return grids;
  }
  Extent piece;
  for (const Extent& block : blocks)
  {
    piece = boundingBox(piece, block);
  }
  for (std::size_t m = 0; m < grids.size(); ++m)
  {
    LevelGrid one = grids[m];
    setBlocks(one, whole, { piece });
    const std::size_t voxels = countOf(codingGridOf(one, 0, p.boundary).dims());
    if (voxels <= largest && voxels < together[m])
    {
      grids[m] = one;
    }
  }
  return grids;
}
} // namespace

std::size_t BlockwiseCoding::blockBytes(const Extent& whole, const Extent& piece) const
{
  const HierarchicalParameters& p = this->Parameters;
  const std::vector<Extent> blocks = this->planBlocks(piece);
  std::size_t peak = 0;
  for (const LevelGrid& g : levelGridsOf(*this, p, whole, blocks))
  {
    HierarchicalParameters q = p;
    q.levels = 1;
    q.filterSizes = { g.filterSize };
    q.boundary = Boundary::Circular;
    q.levelResolution = LevelResolution::Full;
    HierarchicalCSC level(q);
    level.setDictionaries({ Dictionary(p.atoms, g.support) });
    Dims largest{ 0, 0, 0 };
    for (std::size_t b = 0; b < g.blocks.size(); ++b)
    {
      // blocks differ by a voxel, their grids by an FFT-friendly rounding: the largest grid
      const Dims dims = codingGridOf(g, b, p.boundary).dims();
      if (countOf(dims) <= countOf(largest) && g.shift == 0)
      {
        continue;
      }
      largest = countOf(dims) > countOf(largest) ? dims : largest;
      // the coding, its response volumes, the assembled signal and the kept reconstruction
      std::size_t bytes = level.estimateMemory(dims).total() + 2 * countOf(dims) * sizeof(float);
      if (g.shift > 0)
      {
        // writeBlock's coarse window and interpolated block, and the K pooled windows
        const std::size_t pooled = p.responses != Responses::Raw ? static_cast<std::size_t>(p.atoms) : 0;
        bytes += ((1 + pooled) * g.coded[b].count() + g.blocks[b].count()) * sizeof(float);
      }
      peak = std::max(peak, bytes);
    }
  }
  return peak;
}

std::size_t BlockwiseCoding::inputBytes(const Extent& whole, const Extent& piece) const
{
  const HierarchicalParameters& p = this->Parameters;
  const std::vector<Extent> blocks = this->Options.slabs ? std::vector<Extent>() : this->planBlocks(piece);
  const std::vector<LevelGrid> grids = levelGridsOf(*this, p, whole, blocks);
  Dims most{ 0, 0, 0 };
  for (const LevelGrid& g : grids)
  {
    for (int a = 0; a < 3; ++a)
    {
      most[static_cast<std::size_t>(a)] = std::max(most[static_cast<std::size_t>(a)], g.halo[static_cast<std::size_t>(a)]);
    }
  }
  // voxels held at once: the level input and reconstruction (and with Full, not hierarchical,
  // the volume for every level); between grids, the reduction's box, then the next grid's pair
  // and the reduced piece
  std::size_t peak = 0;
  for (int m = 0; m < p.levels; ++m)
  {
    const LevelGrid& g = grids[static_cast<std::size_t>(m)];
    const Extent levelPiece = coarseVoxelsOf(piece, whole, g.shift);
    const std::size_t box = this->Options.slabs ? grown(slabWindow(piece, whole, g.shift), most).count()
                                                : blocksBox(grids, m, levelPiece, p.boundary).count();
    const std::size_t held = (p.hierarchical || g.shift > 0 ? 2 : 3) * box;
    peak = std::max(peak, held);
    if (m + 1 < p.levels && grids[static_cast<std::size_t>(m + 1)].shift > g.shift)
    {
      const std::size_t reduction = reductionBox(levelPiece, g.whole).count();
      const Extent nextPiece = coarseVoxelsOf(piece, whole, g.shift + 1);
      const std::size_t nextBox = blocksBox(grids, m + 1, nextPiece, p.boundary).count();
      peak = std::max(peak, std::max(held + reduction, reduction + 2 * nextBox + nextPiece.count()));
    }
  }
  return peak * sizeof(float);
}

std::size_t BlockwiseCoding::blockVoxelsFor(const Extent& whole, const Extent& piece, std::size_t budget) const
{
  BlockwiseCoding probe(this->Parameters, this->Options);
  for (std::size_t voxels = std::max<std::size_t>(piece.count(), 1); voxels >= 32 * 32 * 32; voxels /= 2)
  {
    probe.Options.maxBlockVoxels = voxels;
    if (probe.blockBytes(whole, piece) <= budget)
    {
      return voxels;
    }
  }
  return 0;
}

void BlockwiseCoding::run(const float* data, const Extent& dataExtent, const Extent& piece, const PieceLayout& layout,
  Communicator& comm, const std::vector<float*>& features, const ProgressRange& progress,
  const std::function<bool()>& abortRequested)
{
  const HierarchicalParameters& p = this->Parameters;
  const Extent& whole = layout.whole();
  const Dims wholeDims = whole.dims();
  const int L = p.levels, K = p.atoms;
  // feature arrays per level: the raw and/or pooled responses (HierarchicalCSC::run's layout)
  const int P = HierarchicalCSC(p).outputsPerLevel();
  {
    HierarchicalCSC check(p);
    if (!this->Given.empty())
    {
      check.setDictionaries(this->Given);
    }
    check.validate(wholeDims);
  }
  if (static_cast<int>(features.size()) != L * P)
  {
    throw std::invalid_argument("BlockwiseCoding::run: levels x outputsPerLevel() feature arrays are required");
  }
  if (!piece.empty() && !dataExtent.contains(piece))
  {
    throw InputError("internal: blockwise coding needs the data of its piece");
  }
  auto stop = [&]() {
    if (comm.anyTrue(abortRequested && abortRequested()))
    {
      throw Cancelled();
    }
  };

  // the blocks of this piece, and each level's grid (the volume's, or with Pyramid its reduced
  // grid) with the piece's voxels on it and the box that holds every block's coding grid
  const bool slabs = this->Options.slabs;
  const std::vector<Extent> blocks = slabs ? std::vector<Extent>() : this->planBlocks(piece);
  this->BlockCount = static_cast<int>(blocks.size());
  const std::vector<LevelGrid> grids = levelGridsOf(*this, p, whole, blocks);
  std::vector<PieceLayout> layouts;
  std::vector<Extent> levelPieces, boxes;
  for (int m = 0; m < L; ++m)
  {
    const LevelGrid& g = grids[static_cast<std::size_t>(m)];
    std::vector<Extent> pieces;
    for (int r = 0; r < layout.ranks(); ++r)
    {
      pieces.push_back(coarseVoxelsOf(layout.piece(r).intersect(whole), whole, g.shift));
    }
    layouts.emplace_back(g.whole, pieces, layout.rank());
    levelPieces.push_back(coarseVoxelsOf(piece, whole, g.shift));
    Extent box = blocksBox(grids, m, levelPieces.back(), p.boundary);
    for (int n = 0; n < L && slabs; ++n)
    {
      // the rank's slab of the coding grid of every level on this grid, and the outputs' window
      const LevelGrid& other = grids[static_cast<std::size_t>(n)];
      if (other.shift == g.shift)
      {
        box = boundingBox(box, slabBox(levelCodingGrid(g.whole.dims(), other.support, p.boundary), g.whole, comm.rank(), comm.size()));
      }
      box = boundingBox(box, slabWindow(piece, whole, g.shift));
    }
    boxes.push_back(piece.empty() && !slabs ? Extent() : box);
  }
  // beyond the grid's faces the halos show what whole-volume coding of level m sees there: the
  // periodic grid, or its mirror-padded grid repeated
  auto periodsOf = [&](int m) {
    const LevelGrid& g = grids[static_cast<std::size_t>(m)];
    if (slabs)
    {
      return levelCodingGrid(g.whole.dims(), g.support, p.boundary);
    }
    Dims periods = g.whole.dims();
    for (int a = 0; a < 3 && p.boundary == Boundary::Padded; ++a)
    {
      const std::size_t ua = static_cast<std::size_t>(a);
      const int s = g.support[ua];
      // axes the atoms span whole are coded periodic (see axisMap)
      if (s > 1 && periods[ua] >= g.filterSize)
      {
        periods[ua] = fftFriendlySize(periods[ua] + s - 1);
      }
    }
    return periods;
  };
  auto exchangeOf = [&](int m) {
    return std::unique_ptr<HaloExchange>(new HaloExchange(layouts[static_cast<std::size_t>(m)],
      levelPieces[static_cast<std::size_t>(m)], boxes[static_cast<std::size_t>(m)], periodsOf(m), comm));
  };
  std::unique_ptr<HaloExchange> exchange = exchangeOf(0);

  HaloBox input, next;
  input.box = next.box = boxes[0];
  input.values.assign(input.box.count(), 0.0f);
  next.values.assign(next.box.count(), 0.0f);
  for (int k = piece.lo(2); k <= piece.hi(2); ++k)
    for (int j = piece.lo(1); j <= piece.hi(1); ++j)
      for (int i = piece.lo(0); i <= piece.hi(0); ++i)
      {
        input.at(i, j, k) = data[dataExtent.index(i, j, k)];
      }
  std::string nonFinite;
  for (float v : input.values)
  {
    if (!std::isfinite(v))
    {
      nonFinite = "The scalars hold a non-finite value (NaN or infinity): CSC needs finite values; replace them first "
                  "(e.g. with a Threshold or Calculator filter).";
      break;
    }
  }
  comm.raiseIfAny(nonFinite);
  exchange->exchange(input, 0);
  // not hierarchical: every level codes the volume (with Pyramid, each level's input reduced)
  const HaloBox original = p.hierarchical || grids.back().shift > 0 ? HaloBox() : input;

  this->Dictionaries.clear();
  this->Reports.assign(static_cast<std::size_t>(L), LevelReport());
  for (int m = 0; m < L; ++m)
  {
    LevelReport& report = this->Reports[static_cast<std::size_t>(m)];
    const ProgressRange levelProgress = progress.sub(static_cast<double>(m) / L, static_cast<double>(m + 1) / L);
    const LevelGrid& g = grids[static_cast<std::size_t>(m)];
    const PieceLayout& levelLayout = layouts[static_cast<std::size_t>(m)];
    const Extent& levelWhole = g.whole;
    const Dims levelDims = levelWhole.dims();
    const Dims& s = g.support;
    report.support = s;
    stop();

    // 1. the level input's statistics over the whole grid
    std::vector<double> moments{ 0.0, 0.0, 0.0 };
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    levelLayout.forEachOwnedRun(levelWhole, [&](int j, int k, int x0, int x1) {
      double sum = 0.0, sum2 = 0.0;
      for (int x = x0; x <= x1; ++x)
      {
        const double v = input.at(x, j, k);
        sum += v;
        sum2 += v * v;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      moments[0] += sum;
      moments[1] += sum2;
      moments[2] += x1 - x0 + 1;
    });
    comm.allReduceSum(moments);
    lo = comm.allReduceMin(lo);
    hi = comm.allReduceMax(hi);
    if (!(hi > lo))
    {
      throw InputError(constantInputMessage(m, lo, p, m > 0 ? this->Reports[static_cast<std::size_t>(m - 1)].lambdaMax : 0.0));
    }
    LevelStatistics stats;
    stats.mean = moments[0] / moments[2];
    stats.deviation = std::sqrt(std::max(0.0, moments[1] / moments[2] - stats.mean * stats.mean));
    report.inputMean = p.normalize ? stats.mean : 0.0;
    report.inputScale = p.normalize ? (stats.deviation > 0.0 ? stats.deviation : 1.0) : 1.0;

    // one level on the level's grid, coded at its own resolution
    HierarchicalParameters q = p;
    q.levels = 1;
    q.filterSizes = { g.filterSize };
    q.levelResolution = LevelResolution::Full;
    q.firstLevel = m;

    // 2. one dictionary for every block
    Dictionary dictionary;
    if (!this->Given.empty())
    {
      dictionary = this->Given[static_cast<std::size_t>(m)];
    }
    else
    {
      std::string packed;
      HierarchicalParameters learn = q;
      learn.codingIterations = 1;
      learn.responses = Responses::Raw; // the learner's responses are discarded
      Dims learningGrid{ 0, 0, 0 };
      int cells = 1;
      std::vector<float> signal;
      Dims signalDims = levelDims;
      Dims codingGrid = levelDims;
      if (p.boundary == Boundary::Padded)
      {
        for (int a = 0; a < 3; ++a)
        {
          if (s[static_cast<std::size_t>(a)] > 1)
          {
            codingGrid[static_cast<std::size_t>(a)] = fftFriendlySize(levelDims[static_cast<std::size_t>(a)] + s[static_cast<std::size_t>(a)] - 1);
          }
        }
      }
      if (countOf(codingGrid) <= p.learningVoxels)
      {
        signal = exchange->gather(input, levelWhole);
        learningGrid = codingGrid;
      }
      else
      {
        const MosaicPlan plan = planMosaic(levelDims, s, p.learningVoxels);
        signal = gatherMosaic(plan, input, levelLayout, *exchange, p.seed, static_cast<std::uint64_t>(m), comm);
        signalDims = learningGrid = plan.shape;
        cells = plan.cells();
        learn.boundary = Boundary::Circular;
        learn.learningVoxels = std::max(p.learningVoxels, countOf(plan.shape));
      }
      packed = fromRankZero(comm, [&]() {
          HierarchicalCSC learner(learn);
          learner.setLevelStatistics({ stats });
          const Extent e = Extent::fromDimensions(signalDims[0], signalDims[1], signalDims[2]);
          std::vector<std::vector<float>> maps(static_cast<std::size_t>(K), std::vector<float>(e.count()));
          std::vector<float*> pointers;
          for (auto& mp : maps)
          {
            pointers.push_back(mp.data());
          }
          learner.run(signal.data(), e, pointers, levelProgress.sub(0.0, 0.3));
          LevelReport learned = learner.reports()[0];
          learned.learningGrid = learningGrid;
          learned.learningCells = cells;
          ByteWriter w;
          putDictionary(w, learner.dictionaries()[0]);
          putReport(w, learned);
          return w.take();
      });
      ByteReader r(packed);
      dictionary = getDictionary(r);
      getReport(r, report);
    }

    // 3. the level coded whole over the ranks' slabs, or every block of this rank with its halo
    if (slabs)
    {
      // the level's outputs over the slab window of its grid: the caller's arrays, or with
      // Pyramid coarse arrays, interpolated onto the piece after
      const Extent window = slabWindow(piece, whole, g.shift);
      std::vector<std::vector<float>> coarse(g.shift > 0 ? static_cast<std::size_t>(P) : 0, std::vector<float>(window.count()));
      std::vector<float*> outputs(features.begin() + m * P, features.begin() + (m + 1) * P);
      for (std::size_t j = 0; j < coarse.size(); ++j)
      {
        outputs[j] = coarse[j].data();
      }
      SlabLevel slab;
      slab.parameters = &p;
      slab.level = m;
      slab.support = s;
      slab.dictionary = dictionary;
      slab.statistics = stats;
      slab.input = &input;
      slab.raw = p.responses != Responses::Pooled ? outputs.data() : nullptr;
      slab.pooled = p.responses != Responses::Raw ? outputs.data() + (p.responses == Responses::RawAndPooled ? K : 0) : nullptr;
      slab.next = &next;
      codeLevelInSlabs(slab, window, levelLayout, comm, report, levelProgress.sub(0.3, 1.0), abortRequested);
      if (g.shift > 0 && !piece.empty())
      {
        LevelGrid whole1 = g;
        setBlocks(whole1, whole, { piece });
        BlockScratch scratch;
        for (int j = 0; j < P; ++j)
        {
          writeBlock(coarse[static_cast<std::size_t>(j)].data(), window.dims(), whole1, 0, piece, piece,
            features[static_cast<std::size_t>(m * P + j)], scratch);
        }
      }
      if (this->Options.blockWritten)
      {
        this->Options.blockWritten();
      }
    }
    const auto codingStart = std::chrono::steady_clock::now();
    if (!slabs)
    {
      double lambdaMax = 0.0;
      int iterations = 0;
      bool converged = true;
      double objective = 0.0, fidelity = 0.0;
      std::vector<std::vector<double>> objectives, primals, duals, rhos;
      Dims largestGrid{ 0, 0, 0 };
      std::string failed;
      BlockScratch scratch;
      for (std::size_t b = 0; b < g.blocks.size() && failed.empty(); ++b)
      {
        const Extent& block = g.blocks[b];
        const BlockGrid grid = codingGridOf(g, b, p.boundary);
        const Dims dims = grid.dims();
        if (countOf(dims) > countOf(largestGrid))
        {
          largestGrid = dims;
        }
        std::vector<float> signal(countOf(dims));
        std::size_t o = 0;
        for (int z = 0; z < dims[2]; ++z)
          for (int y = 0; y < dims[1]; ++y)
          {
            const int vk = grid.axes[2].virtualOf[static_cast<std::size_t>(z)];
            const int vj = grid.axes[1].virtualOf[static_cast<std::size_t>(y)];
            for (int x = 0; x < dims[0]; ++x)
            {
              signal[o++] = input.at(grid.axes[0].virtualOf[static_cast<std::size_t>(x)], vj, vk);
            }
          }
        try
        {
          HierarchicalParameters c = q;
          c.boundary = Boundary::Circular; // the grid is already the block's periodic grid
          c.responses = Responses::Raw;     // pooled below, in volume order (poolBlock)
          HierarchicalCSC coder(c);
          coder.setDictionaries({ dictionary });
          coder.setLevelStatistics({ stats });
          coder.setKeepReconstruction(true);
          const Extent e = Extent::fromDimensions(dims[0], dims[1], dims[2]);
          std::vector<std::vector<float>> maps(static_cast<std::size_t>(K), std::vector<float>(e.count()));
          std::vector<float*> pointers;
          for (auto& mp : maps)
          {
            pointers.push_back(mp.data());
          }
          const double b0 = 0.3 + 0.7 * static_cast<double>(b) / g.blocks.size();
          const double b1 = 0.3 + 0.7 * static_cast<double>(b + 1) / g.blocks.size();
          coder.run(signal.data(), e, pointers, levelProgress.sub(b0, b1));
          const LevelReport& r = coder.reports()[0];
          lambdaMax = std::max(lambdaMax, r.lambdaMax);
          iterations = std::max(iterations, r.codingIterations);
          converged = converged && (r.converged || r.lambdaMax <= p.lambda);
          objective += r.finalObjective;
          fidelity += r.finalDataFidelity;
          objectives.push_back(r.codingObjective);
          primals.push_back(r.codingPrimal);
          duals.push_back(r.codingDual);
          rhos.push_back(r.codingRho);
          // the block's window sits at the grid's origin: its responses go to the block's voxels
          // (interpolated from a coarse grid), its reconstruction over the coarse voxels it owns
          // to the next input
          if (p.responses != Responses::Pooled)
          {
            for (int k = 0; k < K; ++k)
            {
              writeBlock(maps[static_cast<std::size_t>(k)].data(), dims, g, b, block, piece,
                features[static_cast<std::size_t>(m * P + k)], scratch);
            }
          }
          if (p.responses != Responses::Raw)
          {
            const std::size_t first = static_cast<std::size_t>(m * P + (p.responses == Responses::RawAndPooled ? K : 0));
            const Extent& window = g.coded[b];
            if (g.shift == 0)
            {
              poolBlock(maps, grid, window, levelWhole, s, p.poolingScale, p.boundary, piece, features.data() + first);
            }
            else
            {
              // pooled on the level's grid, as whole-volume coding pools, then interpolated
              std::vector<std::vector<float>> pooled(static_cast<std::size_t>(K), std::vector<float>(window.count()));
              std::vector<float*> pooledPointers;
              for (auto& v : pooled)
              {
                pooledPointers.push_back(v.data());
              }
              poolBlock(maps, grid, window, levelWhole, s, p.poolingScale, p.boundary, window, pooledPointers.data());
              for (int k = 0; k < K; ++k)
              {
                writeBlock(pooled[static_cast<std::size_t>(k)].data(), window.dims(), g, b, block, piece,
                  features[first + static_cast<std::size_t>(k)], scratch);
              }
            }
          }
          const std::vector<float>& reconstruction = coder.reconstruction();
          const Extent& owned = g.owned[b];
          const Extent& window = g.coded[b];
          for (int z = owned.lo(2); z <= owned.hi(2) && !owned.empty(); ++z)
            for (int y = owned.lo(1); y <= owned.hi(1); ++y)
            {
              const std::size_t from = (static_cast<std::size_t>(z - window.lo(2)) * dims[1] + static_cast<std::size_t>(y - window.lo(1))) *
                dims[0] + static_cast<std::size_t>(owned.lo(0) - window.lo(0));
              std::copy_n(reconstruction.data() + from, owned.dim(0), &next.at(owned.lo(0), y, z));
            }
          if (this->Options.blockWritten)
          {
            this->Options.blockWritten();
          }
        }
        catch (const Cancelled&)
        {
          failed = "cancelled";
        }
        catch (const std::bad_alloc&)
        {
          failed = "Hierarchical CSC ran out of memory coding a block of " + std::to_string(dims[0]) + "x" +
            std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " voxels.";
        }
        catch (const std::exception& e)
        {
          failed = e.what();
        }
      }
      if (comm.anyTrue(failed == "cancelled"))
      {
        throw Cancelled();
      }
      comm.raiseIfAny(failed);
      report.lambdaMax = comm.allReduceMax(lambdaMax);
      if (p.lambda >= report.lambdaMax)
      {
        throw InputError(zeroSolutionMessage(m, p.lambda, report.lambdaMax));
      }
      report.codingIterations = static_cast<int>(comm.allReduceMax(static_cast<double>(iterations)));
      report.converged = comm.allTrue(converged);
      report.finalObjective = comm.allReduceSum(objective);
      report.finalDataFidelity = comm.allReduceSum(fidelity);
      report.codingObjective = sumHistories(objectives, comm);
      report.codingPrimal = sumHistories(primals, comm);
      report.codingDual = sumHistories(duals, comm);
      report.codingRho = sumHistories(rhos, comm);
      for (int a = 0; a < 3; ++a)
      {
        report.codingGrid[static_cast<std::size_t>(a)] = static_cast<int>(comm.allReduceMax(static_cast<double>(largestGrid[static_cast<std::size_t>(a)])));
      }
      report.codingSeconds = comm.allReduceMax(secondsSince(codingStart));
    }
    this->Dictionaries.push_back(dictionary);
    levelProgress.report(1.0);

    // 4. the next level's input, with its halos: on the same grid the reconstruction (or the
    // volume), on the next coarser one that reduced, from this rank's voxels and two of its
    // neighbours' on every side
    if (m + 1 < L)
    {
      if (grids[static_cast<std::size_t>(m + 1)].shift == g.shift)
      {
        if (p.hierarchical)
        {
          input.values.swap(next.values);
        }
        else
        {
          input = original;
        }
      }
      else
      {
        const Extent& levelPiece = levelPieces[static_cast<std::size_t>(m)];
        const HaloBox& source = p.hierarchical ? next : input;
        HaloBox around;
        around.box = piece.empty() ? Extent() : reductionBox(levelPiece, levelWhole);
        around.values.assign(around.box.count(), 0.0f);
        for (int k = levelPiece.lo(2); k <= levelPiece.hi(2); ++k)
          for (int j = levelPiece.lo(1); j <= levelPiece.hi(1); ++j)
            for (int i = levelPiece.lo(0); i <= levelPiece.hi(0); ++i)
            {
              around.at(i, j, k) = source.at(i, j, k);
            }
        HaloExchange(levelLayout, levelPiece, around.box, levelDims, comm).exchange(around, L + m);
        const Extent& nextPiece = levelPieces[static_cast<std::size_t>(m + 1)];
        std::vector<float> reduced(nextPiece.count());
        reduce(around.values.data(), around.box, levelWhole, nextPiece, reduced.data());
        around = HaloBox();
        input.box = next.box = boxes[static_cast<std::size_t>(m + 1)];
        input.values.assign(input.box.count(), 0.0f);
        next.values.assign(next.box.count(), 0.0f);
        std::size_t o = 0;
        for (int k = nextPiece.lo(2); k <= nextPiece.hi(2); ++k)
          for (int j = nextPiece.lo(1); j <= nextPiece.hi(1); ++j)
            for (int i = nextPiece.lo(0); i <= nextPiece.hi(0); ++i)
            {
              input.at(i, j, k) = reduced[o++];
            }
      }
      exchange = exchangeOf(m + 1);
      exchange->exchange(input, m + 1);
    }
  }
}

ModelChoice chooseModelAcrossRanks(const float* data, const Extent& dataExtent, const PieceLayout& layout,
  const HierarchicalParameters& base, const ModelChoiceOptions& options, Communicator& comm,
  const ProgressRange& progress, std::size_t maxVoxels)
{
  const Extent& whole = layout.whole();
  Extent region = whole;
  if (whole.count() > maxVoxels)
  {
    // the central cube-ish block of at most maxVoxels voxels
    const double scale = std::cbrt(static_cast<double>(maxVoxels) / static_cast<double>(whole.count()));
    for (int a = 0; a < 3; ++a)
    {
      const int n = std::max(1, static_cast<int>(std::floor(whole.dim(a) * scale)));
      region.e[2 * a] = whole.lo(a) + (whole.dim(a) - n) / 2;
      region.e[2 * a + 1] = region.e[2 * a] + n - 1;
    }
  }
  HaloBox mine;
  const Extent piece = layout.myPiece().intersect(whole);
  mine.box = piece;
  mine.values.assign(piece.count(), 0.0f);
  for (int k = piece.lo(2); k <= piece.hi(2); ++k)
    for (int j = piece.lo(1); j <= piece.hi(1); ++j)
      for (int i = piece.lo(0); i <= piece.hi(0); ++i)
      {
        mine.at(i, j, k) = data[dataExtent.index(i, j, k)];
      }
  const HaloExchange exchange(layout, piece, piece, whole.dims(), comm);
  const std::vector<float> gathered = exchange.gather(mine, region);
  const std::string packed = fromRankZero(comm, [&]() {
      ModelChoice choice = chooseModel(gathered.data(), region, base, options, progress);
      if (region != whole)
      {
        const Dims d = region.dims();
        choice.reasons.push_back("Auto measured the central " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
          std::to_string(d[2]) + " block of the distributed volume");
      }
      ByteWriter w;
      w.put(choice.parameters.levels).put(choice.parameters.atoms).putVector(choice.parameters.filterSizes);
      w.put(choice.lagTenth).putVector(choice.correlation).putVector(choice.probeEnergyShares);
      w.put(static_cast<std::uint64_t>(choice.reasons.size()));
      for (const std::string& reason : choice.reasons)
      {
        w.putString(reason);
      }
      return w.take();
  });
  ByteReader r(packed);
  ModelChoice choice;
  choice.parameters = base;
  choice.parameters.levels = r.get<int>();
  choice.parameters.atoms = r.get<int>();
  choice.parameters.filterSizes = r.getVector<int>();
  choice.lagTenth = r.get<int>();
  choice.correlation = r.getVector<double>();
  choice.probeEnergyShares = r.getVector<double>();
  const std::uint64_t reasons = r.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < reasons; ++i)
  {
    choice.reasons.push_back(r.getString());
  }
  return choice;
}

} // namespace csc
} // namespace sparsevr
