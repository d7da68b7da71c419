#include "csc/SlabCoding.h"

#include "common/Errors.h"
#include "csc/Pyramid.h"
#include "csc/SlabFFT.h"
#include "csc/SparseCoding.h"
#include "features/GaussianKernel.h"
#include "features/GaussianSmoothing.h"
#include "features/SeparableConvolution.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <new>
#include <sstream>
#include <vector>

namespace sparsevr
{
namespace csc
{
namespace
{
using Dims = std::array<int, 3>;

struct Pooling
{
  std::array<double, 3> sigma{ 0.0, 0.0, 0.0 };
  Dims radius{ 0, 0, 0 };
};

// HierarchicalCSC's pooling of level m: a Gaussian of poolingScale times the atom's size per axis
Pooling poolingOf(const HierarchicalParameters& p, const Dims& support, const Extent& whole)
{
  Pooling g;
  for (int a = 0; a < 3; ++a)
  {
    const std::size_t A = static_cast<std::size_t>(a);
    g.sigma[A] = support[A] > 1 ? p.poolingScale * support[A] : 0.0;
    g.radius[A] = whole.dim(a) > 1 ? features::GaussianKernel::radiusFor(g.sigma[A]) : 0;
  }
  return g;
}

} // namespace

std::array<int, 3> levelCodingGrid(const std::array<int, 3>& volume, const std::array<int, 3>& support, Boundary boundary)
{
  Dims g = volume;
  for (int a = 0; a < 3 && boundary == Boundary::Padded; ++a)
  {
    const std::size_t A = static_cast<std::size_t>(a);
    if (support[A] > 1)
    {
      g[A] = fftFriendlySize(volume[A] + support[A] - 1);
    }
  }
  return g;
}

Extent slabBox(const std::array<int, 3>& grid, const Extent& whole, int rank, int ranks)
{
  std::vector<int> first, count;
  splitEvenly(grid[2], ranks, first, count);
  const int z0 = first[static_cast<std::size_t>(rank)], nz = count[static_cast<std::size_t>(rank)];
  if (nz == 0)
  {
    return Extent();
  }
  return Extent(whole.lo(0), whole.lo(0) + grid[0] - 1, whole.lo(1), whole.lo(1) + grid[1] - 1, whole.lo(2) + z0,
    whole.lo(2) + z0 + nz - 1);
}

std::size_t slabLevelBytes(const HierarchicalParameters& p, int level, const Extent& volume, const Extent& volumePiece,
  int ranks)
{
  // the level's grid (with Pyramid reduced), and the voxels of it the piece's expansion reads
  const HierarchicalCSC h(p);
  const int shift = h.levelShift(level);
  const Extent whole = reducedExtent(volume, shift);
  const Extent piece = shift == 0 ? volumePiece : expansionSupport(volumePiece, volume, shift);
  const Dims support = h.levelSupport(volume.dims(), level);
  // with Pyramid: the level's raw and pooled outputs over that window, and the expansion's
  // window and piece (BlockwiseCoding's writeBlock)
  const std::size_t outputs = shift == 0 ? 0
                                         : (static_cast<std::size_t>(h.outputsPerLevel()) + 1) * piece.count() +
      volumePiece.count();
  const Dims g = levelCodingGrid(whole.dims(), support, p.boundary);
  const Shape grid(g[0], g[1], g[2]);
  const std::size_t slabVoxels = static_cast<std::size_t>(g[0]) * static_cast<std::size_t>(g[1]) *
    static_cast<std::size_t>((g[2] + ranks - 1) / ranks);
  const Pooling pool = poolingOf(p, support, whole);
  const std::size_t box = grown(piece, pool.radius).count() + slabVoxels;
  // the coder, its K sparse maps and the signal and reconstruction over the slab, the
  // exchange box and the pooling box
  return SparseCoder::slabBytes(grid, p.atoms, ranks, false) +
    (static_cast<std::size_t>(p.atoms) + 2) * slabVoxels * sizeof(float) + (2 * box + outputs) * sizeof(float);
}

void codeLevelInSlabs(const SlabLevel& level, const Extent& piece, const PieceLayout& layout, Communicator& comm,
  LevelReport& report, const ProgressRange& progress, const std::function<bool()>& abortRequested)
{
  const HierarchicalParameters& p = *level.parameters;
  const int m = level.level;
  const int K = p.atoms;
  const Extent& whole = layout.whole();
  const Dims wd = whole.dims();
  const Dims support = level.support;
  const Dims g = levelCodingGrid(wd, support, p.boundary);
  auto stop = [&]() {
    if (comm.anyTrue(abortRequested && abortRequested()))
    {
      throw Cancelled();
    }
  };
  const auto start = std::chrono::steady_clock::now();

  std::unique_ptr<SlabFFT> fft;
  std::unique_ptr<SparseCoder> coder;
  std::vector<float> signal;
  std::vector<std::vector<float>> maps;
  std::string failed;
  try
  {
    fft.reset(new SlabFFT(Shape(g[0], g[1], g[2]), comm));
    const std::size_t n = fft->realShape().count();
    signal.resize(n);
    maps.assign(static_cast<std::size_t>(K), std::vector<float>(n, 0.0f));
  }
  catch (const std::bad_alloc&)
  {
    failed = "Hierarchical CSC ran out of memory for its share of level " + std::to_string(m + 1) + "'s coding grid of " +
      std::to_string(g[0]) + "x" + std::to_string(g[1]) + "x" + std::to_string(g[2]) + " voxels.";
  }
  comm.raiseIfAny(failed);

  // the rank's planes of the coding grid, standardised as one process standardises the level
  const double scale = p.normalize ? (level.statistics.deviation > 0.0 ? level.statistics.deviation : 1.0) : 1.0;
  const float fm = p.normalize ? static_cast<float>(level.statistics.mean) : 0.0f;
  const float fi = static_cast<float>(1.0 / scale);
  {
    std::size_t o = 0;
    for (int z = 0; z < fft->planes(); ++z)
      for (int y = 0; y < g[1]; ++y)
        for (int x = 0; x < g[0]; ++x)
        {
          signal[o++] = (level.input->at(whole.lo(0) + x, whole.lo(1) + y, whole.lo(2) + fft->z0() + z) - fm) * fi;
        }
  }
  std::vector<float*> codes;
  for (auto& mp : maps)
  {
    codes.push_back(mp.data());
  }
  coder.reset(new SparseCoder(*fft, K, codes));
  coder->setSignal(signal.data());
  coder->setDictionary(level.dictionary);
  coder->setOptions(levelCodingOptions(p, p.normalize ? 1.0 : level.statistics.deviation, false));
  coder->setScreening(true);

  report.codingGrid = g;
  report.codingObjective.clear();
  report.codingPrimal.clear();
  report.codingDual.clear();
  report.codingRho.clear();
  report.converged = false;
  codeToTolerance(*coder, p, m, false, report, stop, [&](int done) { progress.report(0.9 * done / p.codingIterations); });
  stop();
  report.lambdaMax = coder->lambdaMax();
  std::vector<float> sum(fft->realShape().count());
  report.finalObjective = coder->responses(codes, sum.data(), &report.finalDataFidelity);
  coder.reset();
  signal = std::vector<float>();

  // from the slabs to the pieces: each rank's slab inside the volume is its "piece" of a second
  // layout; one exchange per map fills the rank's piece, and the pooling's radius around it
  std::vector<Extent> slabs;
  for (int r = 0; r < comm.size(); ++r)
  {
    slabs.push_back(slabBox(g, whole, r, comm.size()).intersect(whole));
  }
  const PieceLayout slabLayout(whole, slabs, comm.rank());
  const Extent mine = slabs[static_cast<std::size_t>(comm.rank())];
  const Pooling pool = poolingOf(p, support, whole);
  const bool pooling = level.pooled != nullptr;
  const Extent needed = pooling ? grown(piece, pool.radius).intersect(whole) : piece;
  const Extent box = boundingBox(needed, mine);
  const HaloExchange redistribute(slabLayout, mine, box, wd, comm);
  HaloBox values;
  values.box = box;
  const Extent pooledBox = pooling ? grown(piece, pool.radius) : Extent();
  std::vector<float> smooth(pooledBox.count()), work;
  auto moveToPiece = [&](const std::vector<float>& slab, int tag) {
    values.values.assign(box.count(), 0.0f);
    for (int k = mine.lo(2); k <= mine.hi(2); ++k)
      for (int j = mine.lo(1); j <= mine.hi(1); ++j)
      {
        const std::size_t from = (static_cast<std::size_t>(k - whole.lo(2) - fft->z0()) * g[1] + static_cast<std::size_t>(j - whole.lo(1))) * g[0];
        std::copy_n(slab.data() + from, mine.dim(0), &values.at(mine.lo(0), j, k));
      }
    redistribute.exchange(values, tag);
  };
  for (int a = 0; a < K; ++a)
  {
    stop();
    moveToPiece(maps[static_cast<std::size_t>(a)], 9100 + a);
    maps[static_cast<std::size_t>(a)] = std::vector<float>();
    if (piece.empty())
    {
      continue;
    }
    if (level.raw)
    {
      float* out = level.raw[a];
      for (int k = piece.lo(2); k <= piece.hi(2); ++k)
        for (int j = piece.lo(1); j <= piece.hi(1); ++j)
        {
          std::copy_n(&values.at(piece.lo(0), j, k), piece.dim(0), out + piece.index(piece.lo(0), j, k));
        }
    }
    if (pooling)
    {
      // |r| over the piece and the radius, mirrored at the volume's faces ('reflect', as the
      // whole volume is pooled), smoothed, cropped to the piece
      std::size_t o = 0;
      for (int k = pooledBox.lo(2); k <= pooledBox.hi(2); ++k)
      {
        const int kk = features::reflectIndex(k, whole.lo(2), whole.hi(2));
        for (int j = pooledBox.lo(1); j <= pooledBox.hi(1); ++j)
        {
          const int jj = features::reflectIndex(j, whole.lo(1), whole.hi(1));
          for (int i = pooledBox.lo(0); i <= pooledBox.hi(0); ++i)
          {
            smooth[o++] = std::fabs(values.at(features::reflectIndex(i, whole.lo(0), whole.hi(0)), jj, kk));
          }
        }
      }
      features::gaussianSmooth(smooth.data(), pooledBox.dims(), pool.sigma, smooth.data(), work);
      float* out = level.pooled[a];
      for (int k = piece.lo(2); k <= piece.hi(2); ++k)
        for (int j = piece.lo(1); j <= piece.hi(1); ++j)
        {
          std::copy_n(smooth.data() + pooledBox.index(piece.lo(0), j, k), piece.dim(0), out + piece.index(piece.lo(0), j, k));
        }
    }
    progress.report(0.9 + 0.1 * (a + 1) / K);
  }
  moveToPiece(sum, 9099);
  for (int k = piece.lo(2); k <= piece.hi(2) && !piece.empty(); ++k)
    for (int j = piece.lo(1); j <= piece.hi(1); ++j)
    {
      std::copy_n(&values.at(piece.lo(0), j, k), piece.dim(0), &level.next->at(piece.lo(0), j, k));
    }
  report.codingSeconds = comm.allReduceMax(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

} // namespace csc
} // namespace sparsevr
