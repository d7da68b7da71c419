#include "csc/HierarchicalCSC.h"

#include "common/Errors.h"
#include "common/Memory.h"
#include "common/Parallel.h"
#include "common/Random.h"
#include "csc/ADMMSolve.h"
#include "csc/DictionaryLearning.h"
#include "csc/GridCount.h"
#include "csc/LearningMosaic.h"
#include "csc/LevelMessages.h"
#include "csc/Pyramid.h"
#include "csc/SparseCoding.h"
#include "features/GaussianSmoothing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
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

std::string dimsText(const Dims& d)
{
  return std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]);
}

Shape shapeOf(const Dims& d)
{
  return Shape(d[0], d[1], d[2]);
}

Dims codingDims(const Dims& dims, const Dims& support, Boundary boundary)
{
  if (boundary == Boundary::Circular)
  {
    return dims;
  }
  Dims c = dims;
  for (int a = 0; a < 3; ++a)
  {
    if (support[static_cast<std::size_t>(a)] > 1)
    {
      c[static_cast<std::size_t>(a)] = fftFriendlySize(dims[static_cast<std::size_t>(a)] + support[static_cast<std::size_t>(a)] - 1);
    }
  }
  return c;
}

std::vector<float> buildMosaic(
  const MosaicPlan& plan, const float* v, const Dims& dims, std::uint64_t seed, std::uint64_t stream)
{
  const std::vector<Dims> corner = mosaicCandidates(plan, dims, seed, stream);
  const int candidates = static_cast<int>(corner.size());
  const std::size_t nx = static_cast<std::size_t>(dims[0]), ny = static_cast<std::size_t>(dims[1]);
  std::vector<double> variance(static_cast<std::size_t>(candidates), 0.0);
#pragma omp parallel for schedule(dynamic, 1)
  for (int c = 0; c < candidates; ++c)
  {
    const Dims& o = corner[static_cast<std::size_t>(c)];
    double s = 0.0, s2 = 0.0;
    for (int z = 0; z < plan.cell[2]; ++z)
      for (int y = 0; y < plan.cell[1]; ++y)
      {
        const float* row = v + (static_cast<std::size_t>(o[2] + z) * ny + static_cast<std::size_t>(o[1] + y)) * nx + static_cast<std::size_t>(o[0]);
        for (int x = 0; x < plan.cell[0]; ++x)
        {
          s += row[x];
          s2 += static_cast<double>(row[x]) * row[x];
        }
      }
    const double n = static_cast<double>(countOf(plan.cell));
    variance[static_cast<std::size_t>(c)] = s2 / n - (s / n) * (s / n);
  }
  const std::vector<int> order = mosaicOrder(variance);
  std::vector<float> mosaic(countOf(plan.shape));
  const std::size_t mx = static_cast<std::size_t>(plan.shape[0]), my = static_cast<std::size_t>(plan.shape[1]);
  int slot = 0;
  for (int gz = 0; gz < plan.grid[2]; ++gz)
    for (int gy = 0; gy < plan.grid[1]; ++gy)
      for (int gx = 0; gx < plan.grid[0]; ++gx, ++slot)
      {
        const Dims& o = corner[static_cast<std::size_t>(order[static_cast<std::size_t>(slot)])];
        for (int z = 0; z < plan.cell[2]; ++z)
          for (int y = 0; y < plan.cell[1]; ++y)
          {
            const float* in = v + (static_cast<std::size_t>(o[2] + z) * ny + static_cast<std::size_t>(o[1] + y)) * nx + static_cast<std::size_t>(o[0]);
            float* out = mosaic.data() +
              (static_cast<std::size_t>(gz * plan.cell[2] + z) * my + static_cast<std::size_t>(gy * plan.cell[1] + y)) * mx +
              static_cast<std::size_t>(gx * plan.cell[0]);
            std::copy(in, in + plan.cell[0], out);
          }
      }
  return mosaic;
}

// Index of grid coordinate p (0 <= p < padded) in the data [0, n): the data, then its mirror
// image continuing from the high face for the first half of the padding and into the low face
// (so that the periodic grid wraps smoothly) for the second half.
int mirrorIndex(int p, int n, int padded)
{
  if (p < n)
  {
    return p;
  }
  const int beyond = p - (n - 1);  // distance past the high face
  const int before = padded - p;   // distance before the low face, through the wrap
  int i = beyond <= before ? (n - 1) - beyond : before;
  return std::min(std::max(i, 0), n - 1);
}

void mirrorPad(const float* v, const Dims& dims, const Dims& padded, float* out)
{
  std::vector<int> mx(static_cast<std::size_t>(padded[0])), my(static_cast<std::size_t>(padded[1])),
    mz(static_cast<std::size_t>(padded[2]));
  for (int p = 0; p < padded[0]; ++p)
    mx[static_cast<std::size_t>(p)] = mirrorIndex(p, dims[0], padded[0]);
  for (int p = 0; p < padded[1]; ++p)
    my[static_cast<std::size_t>(p)] = mirrorIndex(p, dims[1], padded[1]);
  for (int p = 0; p < padded[2]; ++p)
    mz[static_cast<std::size_t>(p)] = mirrorIndex(p, dims[2], padded[2]);
  const std::size_t nx = static_cast<std::size_t>(dims[0]), ny = static_cast<std::size_t>(dims[1]);
#pragma omp parallel for schedule(static)
  for (int z = 0; z < padded[2]; ++z)
  {
    for (int y = 0; y < padded[1]; ++y)
    {
      const float* in = v + (static_cast<std::size_t>(mz[static_cast<std::size_t>(z)]) * ny + static_cast<std::size_t>(my[static_cast<std::size_t>(y)])) * nx;
      float* o = out + (static_cast<std::size_t>(z) * padded[1] + static_cast<std::size_t>(y)) * padded[0];
      for (int x = 0; x < padded[0]; ++x)
      {
        o[x] = in[mx[static_cast<std::size_t>(x)]];
      }
    }
  }
}

// out = |r| smoothed by a Gaussian of `sigma` voxels per axis (the pooled response); `work` is
// the smoothing's scratch, reused between calls.
void poolResponse(const float* r, const Dims& grid, const std::array<double, 3>& sigma, float* out, std::vector<float>& work)
{
  const std::size_t ln = countOf(grid);
#pragma omp parallel for schedule(static) if (worthParallel(ln))
  for (long long i = 0; i < static_cast<long long>(ln); ++i)
  {
    out[static_cast<std::size_t>(i)] = std::fabs(r[static_cast<std::size_t>(i)]);
  }
  features::gaussianSmooth(out, grid, sigma, out, work);
}

double elapsedSince(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

CodingOptions levelCodingOptions(const HierarchicalParameters& p, double spread, bool learning)
{
  CodingOptions o = learning ? CodingOptions::learningDefaults(p.lambda) : CodingOptions::codingDefaults(p.lambda);
  o.rho = CodingOptions::initialRho(p.lambda / (spread > 0.0 ? spread : 1.0));
  if (p.rho > 0.0)
  {
    o.rho = p.rho;
    o.penalty.adaptive = false;
  }
  o.relaxation = p.relaxation;
  return o;
}

void recordCodingIteration(LevelReport& report, const IterationRecord& r)
{
  report.codingObjective.push_back(r.objective);
  report.codingPrimal.push_back(r.primalResidual);
  report.codingDual.push_back(r.dualResidual);
  report.codingRho.push_back(r.rho);
}

void codeToTolerance(SparseCoder& coder, const HierarchicalParameters& p, int m, bool acceptZero, LevelReport& report,
  const std::function<void()>& checkpoint, const std::function<void(int)>& progress)
{
  ADMMSolver solver;
  solver.step = [&]() { return coder.iterate(); };
  solver.zeroSolution = [&]() { return coder.zeroSolution(); };
  solver.converged = [&]() { return coder.converged(p.tolerance); };
  const ADMMOutcome outcome = solveADMM(
    solver, p.codingIterations, checkpoint,
    [&](const IterationRecord& r, int iterations) {
      recordCodingIteration(report, r);
      report.codingIterations = iterations;
    },
    progress);
  if (outcome.stop == ADMMStop::ZeroSolution && !acceptZero)
  {
    throw InputError(zeroSolutionMessage(m, p.lambda, coder.lambdaMax()));
  }
  if (outcome.stop == ADMMStop::Converged)
  {
    report.converged = true;
  }
}

std::string featureName(int level, int atom)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "CSC_L%d_%02d", level, atom);
  return buffer;
}

std::string pooledFeatureName(int level, int atom)
{
  return featureName(level, atom) + "_Pooled";
}

std::vector<std::string> featureNames(const HierarchicalParameters& p)
{
  std::vector<std::string> names;
  for (int m = 0; m < p.levels; ++m)
  {
    if (p.responses != Responses::Pooled)
    {
      for (int k = 0; k < p.atoms; ++k)
      {
        names.push_back(featureName(m + 1, k));
      }
    }
    if (p.responses != Responses::Raw)
    {
      for (int k = 0; k < p.atoms; ++k)
      {
        names.push_back(pooledFeatureName(m + 1, k));
      }
    }
  }
  return names;
}

int HierarchicalCSC::outputsPerLevel() const
{
  return this->Parameters.responses == Responses::RawAndPooled ? 2 * this->Parameters.atoms : this->Parameters.atoms;
}

void writePositions(const Extent& piece, const Extent& whole, float* x, float* y, float* z)
{
  auto normalised = [&](int i, int axis) {
    const int n = whole.dim(axis);
    return n > 1 ? static_cast<float>(static_cast<double>(i - whole.lo(axis)) / (n - 1)) : 0.0f;
  };
  std::size_t o = 0;
  for (int k = piece.lo(2); k <= piece.hi(2); ++k)
    for (int j = piece.lo(1); j <= piece.hi(1); ++j)
      for (int i = piece.lo(0); i <= piece.hi(0); ++i, ++o)
      {
        x[o] = normalised(i, 0);
        y[o] = normalised(j, 1);
        z[o] = normalised(k, 2);
      }
}

HierarchicalCSC::HierarchicalCSC(const HierarchicalParameters& parameters)
  : Parameters(parameters)
{
}

std::array<int, 3> HierarchicalCSC::supportFor(const std::array<int, 3>& dims, int filterSize)
{
  return { std::min(filterSize, dims[0]), std::min(filterSize, dims[1]), std::min(filterSize, dims[2]) };
}

HierarchicalParameters filterDefaults()
{
  HierarchicalParameters p;
  p.atoms = 12;
  p.responses = Responses::RawAndPooled;
  p.patchInitialisation = true;
  return p;
}

int HierarchicalCSC::levelShift(int level) const
{
  return this->Parameters.levelResolution == LevelResolution::Pyramid ? level : 0;
}

std::array<int, 3> HierarchicalCSC::levelGrid(const std::array<int, 3>& dims, int level) const
{
  return reducedDims(dims, this->levelShift(level));
}

std::array<int, 3> HierarchicalCSC::levelSupport(const std::array<int, 3>& dims, int level) const
{
  const int fs = level < static_cast<int>(this->Parameters.filterSizes.size())
    ? this->Parameters.filterSizes[static_cast<std::size_t>(level)]
    : 1;
  const int factor = 1 << this->levelShift(level);
  return supportFor(this->levelGrid(dims, level), (fs + factor - 1) / factor);
}

void HierarchicalCSC::setDictionaries(std::vector<Dictionary> dictionaries)
{
  this->Given = std::move(dictionaries);
}

void HierarchicalCSC::setLevelStatistics(std::vector<LevelStatistics> statistics)
{
  this->Statistics = std::move(statistics);
}

void HierarchicalCSC::validate(const std::array<int, 3>& dims) const
{
  const HierarchicalParameters& p = this->Parameters;
  std::ostringstream msg;
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    throw InputError("The volume is empty: CSC features need at least one voxel on every axis.");
  }
  if (p.levels < 1)
  {
    throw InputError("Levels must be at least 1 (the paper uses 3); got " + std::to_string(p.levels) + ".");
  }
  if (static_cast<int>(p.filterSizes.size()) != p.levels)
  {
    msg << "Levels is " << p.levels << " but FilterSizes lists " << p.filterSizes.size()
        << " size(s): give one filter size per level (e.g. 7 15 31 for 3 levels).";
    throw InputError(msg.str());
  }
  for (std::size_t m = 0; m < p.filterSizes.size(); ++m)
  {
    if (p.filterSizes[m] < 1)
    {
      msg << "FilterSizes must be positive; level " << m + 1 << " has " << p.filterSizes[m] << ".";
      throw InputError(msg.str());
    }
  }
  if (p.atoms < 1)
  {
    throw InputError("AtomsPerLevel must be at least 1 (the paper uses 24); got " + std::to_string(p.atoms) + ".");
  }
  if (!(p.lambda > 0.0) || !std::isfinite(p.lambda))
  {
    throw InputError("Lambda must be positive (it weighs the sparsity of the codes; e.g. 1).");
  }
  if (!(p.rho >= 0.0) || !std::isfinite(p.rho))
  {
    throw InputError("Rho must be 0 (adaptive) or positive (fixed penalty).");
  }
  if (!(p.relaxation > 0.0 && p.relaxation < 2.0))
  {
    throw InputError("Relaxation must lie in (0, 2) (1 = none; 1.8 is the usual over-relaxation).");
  }
  if (p.learningIterations < 0 || p.codingIterations < 1)
  {
    throw InputError("LearningIterations must be at least 0 and CodingIterations at least 1.");
  }
  if (!(p.tolerance >= 0.0))
  {
    throw InputError("Tolerance must be 0 or positive.");
  }
  if (!(p.blackoutFraction >= 0.0 && p.blackoutFraction < 1.0))
  {
    throw InputError("BlackoutFraction must lie in [0, 1) (the paper uses 0.125).");
  }
  const std::size_t voxels = countOf(dims);
  if (!this->Given.empty() && static_cast<int>(this->Given.size()) != p.levels)
  {
    msg << "The Dictionary input has " << this->Given.size() << " level(s) but Levels is " << p.levels
        << ": set Levels to " << this->Given.size() << " or give one dictionary block per level.";
    throw InputError(msg.str());
  }
  for (int m = 0; m < p.levels; ++m)
  {
    const Dims support = this->levelSupport(dims, m);
    if (!this->Given.empty())
    {
      const Dictionary& d = this->Given[static_cast<std::size_t>(m)];
      if (d.count != p.atoms)
      {
        msg << "Dictionary level " << m + 1 << " has " << d.count << " atoms but AtomsPerLevel is " << p.atoms
            << ": set AtomsPerLevel to " << d.count << ".";
        throw InputError(msg.str());
      }
      HierarchicalParameters other = p;
      other.levelResolution =
        p.levelResolution == LevelResolution::Full ? LevelResolution::Pyramid : LevelResolution::Full;
      if (d.support != support && d.support == HierarchicalCSC(other).levelSupport(dims, m))
      {
        const char* names[] = { "Full", "Pyramid" };
        msg << "Dictionary level " << m + 1 << " has atoms of " << dimsText(d.support) << " voxels, the size LevelResolution "
            << names[static_cast<int>(other.levelResolution)] << " codes that level with, but LevelResolution is "
            << names[static_cast<int>(p.levelResolution)] << " (atoms of " << dimsText(support)
            << "): set LevelResolution " << names[static_cast<int>(other.levelResolution)]
            << " to code with this dictionary.";
        throw InputError(msg.str());
      }
      if (d.support != support && (d.support[0] > dims[0] || d.support[1] > dims[1] || d.support[2] > dims[2]))
      {
        // FilterSizes are clamped to the volume, so no setting makes such atoms fit
        msg << "Dictionary level " << m + 1 << " has atoms of " << dimsText(d.support) << " voxels, larger than this "
            << dimsText(dims) << " volume: atoms cannot be larger than the volume they code (FilterSizes are clamped to "
            << "the volume's size, here to " << dimsText(support) << "). Code a volume of at least "
            << dimsText(d.support) << " voxels with this dictionary, or leave the Dictionary input empty to learn "
            << "one on this volume.";
        throw InputError(msg.str());
      }
      if (d.support != support && p.filterSizes[static_cast<std::size_t>(m)] != *std::max_element(d.support.begin(), d.support.end()))
      {
        msg << "Dictionary level " << m + 1 << " has atoms of " << dimsText(d.support) << " voxels but FilterSizes is "
            << p.filterSizes[static_cast<std::size_t>(m)] << " at that level: set FilterSizes to the dictionary's "
            << "sizes (" << *std::max_element(d.support.begin(), d.support.end()) << " at level " << m + 1 << ").";
        throw InputError(msg.str());
      }
      if (d.support != support)
      {
        msg << "Dictionary level " << m + 1 << " has atoms of " << dimsText(d.support) << " voxels but FilterSizes "
            << p.filterSizes[static_cast<std::size_t>(m)] << " on this " << dimsText(dims) << " volume needs "
            << dimsText(support) << ": the dictionary was learned on a volume of another shape (3D, one slice, "
            << "thin); use a dictionary learned on a volume of this one's shape.";
        throw InputError(msg.str());
      }
      continue;
    }
    (void)support;
  }
  if (voxels < 2)
  {
    throw InputError("The volume has a single voxel: CSC features describe how voxels vary around each other, and "
                     "one voxel does not vary. Code a volume of at least a few voxels along one axis.");
  }
  // The advice must be a setting that passes every check: no more atoms than an atom of the
  // smallest level has voxels (with more, the extra atoms stay zero everywhere: 500 atoms of 5^3
  // gave 500 all-zero feature arrays), which is never more than the volume's voxels.
  std::size_t smallest = voxels;
  int smallestLevel = 0;
  Dims smallestSupport = dims;
  for (int m = 0; m < p.levels; ++m)
  {
    const Dims support = this->Given.empty() ? this->levelSupport(dims, m) : this->Given[static_cast<std::size_t>(m)].support;
    const std::size_t count = countOf(support);
    if (count < smallest)
    {
      smallest = count;
      smallestLevel = m;
      smallestSupport = support;
    }
  }
  const std::string atomText = "the " + std::to_string(smallest) + " voxels of an atom at level " +
    std::to_string(smallestLevel + 1) + " (" + dimsText(smallestSupport) + ")";
  if (static_cast<std::size_t>(p.atoms) > voxels)
  {
    msg << p.atoms << " atoms per level are more than the " << voxels
        << " voxels of the volume: such a dictionary can reproduce anything and describes nothing; "
        << "use AtomsPerLevel " << smallest << " or less (" << atomText << "; far fewer is better).";
    throw InputError(msg.str());
  }
  if (static_cast<std::size_t>(p.atoms) > smallest)
  {
    msg << p.atoms << " atoms per level are more than " << atomText
        << ": the extra atoms would stay unused, their feature arrays zero everywhere. Use AtomsPerLevel " << smallest
        << " or less (far fewer is better), or larger FilterSizes.";
    throw InputError(msg.str());
  }
}

MemoryEstimate HierarchicalCSC::estimateMemory(const std::array<int, 3>& dims) const
{
  const HierarchicalParameters& p = this->Parameters;
  MemoryEstimate e;
  const std::size_t n = countOf(dims);
  const int K = p.atoms;
  const std::size_t perLevel = static_cast<std::size_t>(K) * (p.responses == Responses::RawAndPooled ? 2 : 1);
  e.features = static_cast<std::size_t>(p.levels) * perLevel * n * sizeof(float);
  std::size_t peak = 0;
  for (int m = 0; m < p.levels; ++m)
  {
    const Dims grid = this->levelGrid(dims, m);
    const std::size_t ln = countOf(grid);
    const bool coarse = this->levelShift(m) > 0;
    const Dims support = this->levelSupport(dims, m);
    const Dims coding = codingDims(grid, support, p.boundary);
    const Shape cs = shapeOf(coding);
    const bool padded = coding != grid;
    // Pooled alone: the raw responses of a level in the kernel's own arrays; pooling: two
    // volumes; a coarse level's responses are made in the kernel's arrays, then expanded
    // (a coarse level pools one atom per thread, each with its own two volumes)
    const std::size_t poolingWork = (coarse ? static_cast<std::size_t>(maxThreads()) : 1) * 2 * ln * sizeof(float);
    const std::size_t pooling = (p.responses == Responses::Raw ? 0 : poolingWork) +
      (p.responses == Responses::Pooled || coarse ? static_cast<std::size_t>(K) * ln * sizeof(float) : 0) +
      (coarse && p.responses == Responses::RawAndPooled ? static_cast<std::size_t>(K) * ln * sizeof(float) : 0);
    // level input + reconstruction (+ the reduced volume beside them) + padded signal
    std::size_t base = (coarse ? 3 : 2) * ln * sizeof(float) + (padded ? cs.count() * sizeof(float) : 0);
    // per-thread buffers (lambda_max) and the planner's scratch
    base += static_cast<std::size_t>(maxThreads() + 1) * bufferBytes(cs);
    const std::size_t coder = SparseCoder::bytes(cs, K, padded);
    std::size_t learn = 0;
    const bool learns = this->Given.empty() && p.learningIterations > 0;
    if (learns)
    {
      if (cs.count() <= p.learningVoxels)
      {
        learn = coder + DictionaryUpdater::bytes(cs, K);
      }
      else
      {
        const MosaicPlan plan = planMosaic(grid, support, p.learningVoxels);
        const Shape ms = shapeOf(plan.shape);
        learn = ms.count() * sizeof(float) + SparseCoder::bytes(ms, K, true) + DictionaryUpdater::bytes(ms, K) +
          static_cast<std::size_t>(maxThreads() + 1) * bufferBytes(ms);
      }
    }
    peak = std::max(peak, base + std::max(learn, coder) + pooling);
  }
  // plans, thread stacks, allocator slack: measured peak RSS exceeded the sum above by 2-7%
  e.work = peak + peak / 16 + (std::size_t(64) << 20);
  return e;
}

std::string HierarchicalCSC::settingsThatFit(const std::array<int, 3>& dims, std::size_t available) const
{
  return csc::settingsThatFit(this->Parameters,
    [&](const HierarchicalParameters& t) { return HierarchicalCSC(t).estimateMemory(dims).total() <= available; });
}

std::string settingsThatFit(
  const HierarchicalParameters& q, const std::function<bool(const HierarchicalParameters&)>& fits)
{
  std::vector<std::string> options;
  if (q.boundary == Boundary::Padded)
  {
    HierarchicalParameters t = q;
    t.boundary = Boundary::Circular;
    if (fits(t))
    {
      options.push_back("Boundary Circular");
    }
  }
  for (int k = q.atoms - 1; k >= 1; --k)
  {
    HierarchicalParameters t = q;
    t.atoms = k;
    if (fits(t))
    {
      options.push_back("AtomsPerLevel " + std::to_string(k));
      break;
    }
  }
  for (int l = q.levels - 1; l >= 1; --l)
  {
    HierarchicalParameters t = q;
    t.levels = l;
    t.filterSizes.resize(static_cast<std::size_t>(l));
    if (fits(t))
    {
      options.push_back("Levels " + std::to_string(l));
      break;
    }
  }
  std::string text;
  for (std::size_t i = 0; i < options.size(); ++i)
  {
    text += (i == 0 ? "" : ", or ") + options[i];
  }
  return text;
}

void HierarchicalCSC::run(const float* data, const Extent& extent, const std::vector<float*>& features,
  const ProgressRange& progress)
{
  const HierarchicalParameters& p = this->Parameters;
  const Dims dims = extent.dims();
  this->validate(dims);
  const int K = p.atoms;
  const int L = p.levels;
  const int perLevel = this->outputsPerLevel();
  if (static_cast<int>(features.size()) != L * perLevel)
  {
    throw std::invalid_argument("HierarchicalCSC::run: levels x outputsPerLevel() feature arrays are required");
  }
  const std::size_t n = countOf(dims);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!std::isfinite(data[i]))
    {
      std::ostringstream msg;
      msg << "The scalars hold a non-finite value (NaN or infinity) at voxel " << i
          << ": CSC needs finite values; replace them first (e.g. with a Threshold or Calculator filter).";
      throw InputError(msg.str());
    }
  }
  const MemoryEstimate need = this->estimateMemory(dims);
  const std::size_t available = availableMemoryBytes();
  if (available > 0 && need.work > available)
  {
    std::ostringstream msg;
    msg << "Hierarchical CSC needs about " << formatBytes(static_cast<double>(need.work))
        << " of working memory for this " << dimsText(dims) << " volume but only "
        << formatBytes(static_cast<double>(available)) << " is available.";
    const std::string fit = this->settingsThatFit(dims, available + need.features);
    if (!fit.empty())
    {
      msg << " Settings that would fit: " << fit << ".";
    }
    throw InputError(msg.str());
  }

  // progress weights: learning iterations cost about three coding iterations of their grid
  std::vector<double> weight(static_cast<std::size_t>(L), 0.0);
  for (int m = 0; m < L; ++m)
  {
    const Dims grid = this->levelGrid(dims, m);
    const Dims support = this->levelSupport(dims, m);
    const Shape cs = shapeOf(codingDims(grid, support, p.boundary));
    double w = static_cast<double>(p.codingIterations + 2) * static_cast<double>(cs.count());
    if (this->Given.empty())
    {
      const std::size_t lc = cs.count() <= p.learningVoxels ? cs.count() : countOf(planMosaic(grid, support, p.learningVoxels).shape);
      w += 3.0 * p.learningIterations * static_cast<double>(lc);
    }
    weight[static_cast<std::size_t>(m)] = w;
  }
  const double totalWeight = std::accumulate(weight.begin(), weight.end(), 0.0);
  double done = 0.0;

  this->Dictionaries.clear();
  this->Reports.assign(static_cast<std::size_t>(L), LevelReport());
  std::vector<float> input(data, data + n);
  std::vector<float> reconstruction;
  // with Pyramid and not hierarchical: the volume on the previous level's grid
  std::vector<float> volume;
  Dims inputGrid = dims;

  for (int m = 0; m < L; ++m)
  {
    LevelReport& report = this->Reports[static_cast<std::size_t>(m)];
    const ProgressRange levelProgress = progress.sub(done / totalWeight, (done + weight[static_cast<std::size_t>(m)]) / totalWeight);
    done += weight[static_cast<std::size_t>(m)];
    levelProgress.checkpoint();

    // the level's grid: with Pyramid its input, on the previous level's grid, reduced once
    const Dims grid = this->levelGrid(dims, m);
    if (this->levelShift(m) > (m > 0 ? this->levelShift(m - 1) : 0))
    {
      std::vector<float> reduced(countOf(grid));
      reduce(input.data(), inputGrid, reduced.data());
      input.swap(reduced);
      inputGrid = grid;
      if (!p.hierarchical)
      {
        volume = input;
      }
    }
    const std::size_t ln = countOf(grid);
    const bool coarse = this->levelShift(m) > 0;
    reconstruction.assign(ln, 0.0f);

    // the level's input: standardised (or as is), never constant
    const auto moments = deterministicSums<3>(ln, [&](std::size_t i, std::array<double, 3>& acc) {
      acc[0] += input[i];
      acc[1] += static_cast<double>(input[i]) * input[i];
      acc[2] += input[i] != input[0] ? 1.0 : 0.0;
    });
    const bool givenStatistics = m < static_cast<int>(this->Statistics.size());
    if (moments[2] == 0.0 && !givenStatistics)
    {
      throw InputError(constantInputMessage(m, input[0], p, m > 0 ? this->Reports[static_cast<std::size_t>(m - 1)].lambdaMax : 0.0));
    }
    const double mean = givenStatistics ? this->Statistics[static_cast<std::size_t>(m)].mean : moments[0] / static_cast<double>(ln);
    const double variance = givenStatistics
      ? this->Statistics[static_cast<std::size_t>(m)].deviation * this->Statistics[static_cast<std::size_t>(m)].deviation
      : std::max(0.0, moments[1] / static_cast<double>(ln) - mean * mean);
    report.inputMean = 0.0;
    report.inputScale = 1.0;
    if (p.normalize)
    {
      const double scale = variance > 0.0 ? std::sqrt(variance) : 1.0;
      report.inputMean = mean;
      report.inputScale = scale;
      const float fm = static_cast<float>(mean);
      const float fi = static_cast<float>(1.0 / scale);
#pragma omp parallel for schedule(static)
      for (long long i = 0; i < static_cast<long long>(ln); ++i)
      {
        input[static_cast<std::size_t>(i)] = (input[static_cast<std::size_t>(i)] - fm) * fi;
      }
    }

    const Dims support = this->levelSupport(dims, m);
    const Dims coding = codingDims(grid, support, p.boundary);
    const Shape cs = shapeOf(coding);
    const bool padded = coding != grid;
    report.support = support;
    report.codingGrid = coding;
    std::vector<float> paddedSignal;
    const float* codingSignal = input.data();
    if (padded)
    {
      paddedSignal.resize(cs.count());
      mirrorPad(input.data(), grid, coding, paddedSignal.data());
      codingSignal = paddedSignal.data();
    }
    // the level's responses on its grid: the caller's arrays, or the kernel's own when only
    // pooled ones are asked for or the grid is coarse (they are expanded into the caller's)
    const auto first = features.begin() + m * perLevel;
    const std::vector<float*> callerRaw =
      p.responses == Responses::Pooled ? std::vector<float*>() : std::vector<float*>(first, first + K);
    const std::vector<float*> callerPooled = p.responses == Responses::Pooled ? std::vector<float*>(first, first + K)
      : p.responses == Responses::RawAndPooled                                ? std::vector<float*>(first + K, first + 2 * K)
                                                                              : std::vector<float*>();
    std::vector<float> ownRaw, ownPooled;
    std::vector<float*> levelFeatures;
    std::vector<float*> levelPooled;
    if (callerRaw.empty() || coarse)
    {
      ownRaw.resize(static_cast<std::size_t>(K) * ln);
      for (int k = 0; k < K; ++k)
      {
        levelFeatures.push_back(ownRaw.data() + static_cast<std::size_t>(k) * ln);
      }
    }
    else
    {
      levelFeatures = callerRaw;
    }
    if (!callerPooled.empty() && coarse)
    {
      ownPooled.resize(static_cast<std::size_t>(K) * ln);
      for (int k = 0; k < K; ++k)
      {
        levelPooled.push_back(ownPooled.data() + static_cast<std::size_t>(k) * ln);
      }
    }
    else
    {
      levelPooled = callerPooled;
    }

    // the best initial penalty depends on lambda relative to the signal's spread
    const double spread = p.normalize ? 1.0 : std::sqrt(variance);
    const CodingOptions learningCoding = levelCodingOptions(p, spread, true);
    const CodingOptions codingOptions = levelCodingOptions(p, spread, false);

    Dictionary dictionary;
    const double learningWeight = 1.0 - static_cast<double>(p.codingIterations + 2) * static_cast<double>(cs.count()) /
      weight[static_cast<std::size_t>(m)];
    const ProgressRange learningProgress = levelProgress.sub(0.0, learningWeight);
    const ProgressRange codingProgress = levelProgress.sub(learningWeight, 1.0);
    const auto learningStart = std::chrono::steady_clock::now();
    if (!this->Given.empty())
    {
      dictionary = this->Given[static_cast<std::size_t>(m)];
      // unit norm, as the atoms are learned (the l1 weight assumes it); atoms that are unit norm
      // to float precision, such as learned ones, are kept bit for bit
      for (int k = 0; k < dictionary.count; ++k)
      {
        double norm2 = 0.0;
        for (std::size_t i = 0; i < dictionary.supportCount(); ++i)
        {
          norm2 += static_cast<double>(dictionary.atom(k)[i]) * dictionary.atom(k)[i];
        }
        if (norm2 == 0.0)
        {
          std::ostringstream msg;
          msg << "Dictionary level " << m + 1 << ", atom " << k << " is zero everywhere: every atom needs "
              << "some nonzero value.";
          throw InputError(msg.str());
        }
        if (std::fabs(std::sqrt(norm2) - 1.0) > 1e-5)
        {
          const float inv = static_cast<float>(1.0 / std::sqrt(norm2));
          for (std::size_t i = 0; i < dictionary.supportCount(); ++i)
          {
            dictionary.atom(k)[i] *= inv;
          }
        }
      }
    }
    else
    {
      Dictionary initial = randomDictionary(K, support, p.seed, static_cast<std::uint64_t>(p.firstLevel + m));
      LearningOptions lo;
      lo.iterations = p.learningIterations;
      lo.coding = learningCoding;
      lo.blackoutFraction = p.blackoutFraction;
      lo.seed = p.seed;
      lo.stream = static_cast<std::uint64_t>(p.firstLevel + m);
      LearningHistory history;
      if (cs.count() <= p.learningVoxels)
      {
        // learning on the coding grid; with Circular its sparse maps borrow the feature arrays
        SparseCoder learner(cs, K, padded ? std::vector<float*>() : levelFeatures);
        learner.setSignal(codingSignal);
        if (p.patchInitialisation)
        {
          initial = patchDictionary(K, support, codingSignal, cs, p.seed, static_cast<std::uint64_t>(p.firstLevel + m));
        }
        dictionary = p.learningIterations > 0 ? learnDictionary(learner, codingSignal, initial, lo, learningProgress, &history) : initial;
        report.learningGrid = coding;
        report.learningCells = 1;
      }
      else
      {
        const MosaicPlan plan = planMosaic(grid, support, p.learningVoxels);
        const std::vector<float> mosaic = buildMosaic(plan, input.data(), grid, p.seed, static_cast<std::uint64_t>(p.firstLevel + m));
        SparseCoder learner(shapeOf(plan.shape), K);
        learner.setSignal(mosaic.data());
        if (p.patchInitialisation)
        {
          initial = patchDictionary(K, support, mosaic.data(), shapeOf(plan.shape), p.seed, static_cast<std::uint64_t>(p.firstLevel + m));
        }
        dictionary = p.learningIterations > 0 ? learnDictionary(learner, mosaic.data(), initial, lo, learningProgress, &history) : initial;
        report.learningGrid = plan.shape;
        report.learningCells = plan.cells();
      }
      report.learned = p.learningIterations > 0;
      report.learningIterations = static_cast<int>(history.coding.size());
      for (const IterationRecord& r : history.coding)
      {
        report.learningObjective.push_back(r.objective);
        report.learningPrimal.push_back(r.primalResidual);
        report.learningDual.push_back(r.dualResidual);
        report.learningRho.push_back(r.rho);
      }
      for (const IterationRecord& r : history.update)
      {
        report.updateFidelity.push_back(r.dataFidelity);
        report.updatePrimal.push_back(r.primalResidual);
        report.updateDual.push_back(r.dualResidual);
        report.updateRho.push_back(r.rho);
      }
    }
    report.learningSeconds = elapsedSince(learningStart);

    // Coding always starts from zero, so that features are a function of the volume, the
    // dictionary and the coding settings: a learned dictionary fed back reproduces them exactly.
    const auto codingStart = std::chrono::steady_clock::now();
    auto coder = std::make_unique<SparseCoder>(cs, K, padded ? std::vector<float*>() : levelFeatures);
    coder->setSignal(codingSignal);
    coder->setDictionary(dictionary);
    coder->setOptions(codingOptions);
    coder->setScreening(true);
    // given statistics: a block of blockwise coding, which may have no structure above lambda
    codeToTolerance(*coder, p, m, givenStatistics, report, [&]() { codingProgress.checkpoint(); },
      [&](int done) { codingProgress.report(static_cast<double>(done) / (p.codingIterations + 2)); });
    report.lambdaMax = coder->lambdaMax();
    codingProgress.checkpoint();
    const Shape crop = shapeOf(grid);
    report.finalObjective = coder->responses(levelFeatures, reconstruction.data(), &report.finalDataFidelity,
      padded ? &crop : nullptr);
    coder.reset();
    // |r_k| smoothed at the atom's scale; an axis the atom does not extend along stays as it is
    std::array<double, 3> sigma{};
    for (int a = 0; a < 3; ++a)
    {
      sigma[static_cast<std::size_t>(a)] =
        support[static_cast<std::size_t>(a)] > 1 ? p.poolingScale * support[static_cast<std::size_t>(a)] : 0.0;
    }
    if (coarse)
    {
      // Pooled and expanded back to the volume's grid (the caller's arrays are written only
      // here), one atom per thread in one parallel region: atom by atom, the smoothing's and the
      // expansion's own parallel loops made about 70 regions per level of little work each, and
      // with other jobs on the cores each waited for a descheduled thread (at 128^3, level 2 on
      // 64^3: 1.1 s of the level's 2.1 s coding). The results are the same: the smoothing and
      // the expansion do not depend on the thread count.
      const int factor = 1 << this->levelShift(m);
      codingProgress.checkpoint();
      std::exception_ptr failure; // (an exception may not leave a parallel region)
#pragma omp parallel if (worthParallel(n * static_cast<std::size_t>(K)))
      {
        std::vector<float> work;
#pragma omp for schedule(dynamic, 1)
        for (int k = 0; k < K; ++k)
        {
          try
          {
            if (!levelPooled.empty())
            {
              poolResponse(levelFeatures[static_cast<std::size_t>(k)], grid, sigma, levelPooled[static_cast<std::size_t>(k)], work);
            }
            if (!callerRaw.empty())
            {
              expand(levelFeatures[static_cast<std::size_t>(k)], grid, factor, dims, callerRaw[static_cast<std::size_t>(k)]);
            }
            if (!callerPooled.empty())
            {
              expand(levelPooled[static_cast<std::size_t>(k)], grid, factor, dims, callerPooled[static_cast<std::size_t>(k)]);
            }
          }
          catch (...)
          {
#pragma omp critical(sparsevr_csc_pooling_failure)
            failure = std::current_exception();
          }
        }
      }
      if (failure)
      {
        std::rethrow_exception(failure);
      }
    }
    else if (!levelPooled.empty())
    {
      std::vector<float> work;
      for (int k = 0; k < K; ++k)
      {
        codingProgress.checkpoint();
        poolResponse(levelFeatures[static_cast<std::size_t>(k)], grid, sigma, levelPooled[static_cast<std::size_t>(k)], work);
      }
    }
    if (this->KeepReconstruction && m == L - 1)
    {
      this->Reconstruction = reconstruction;
    }
    report.codingSeconds = elapsedSince(codingStart);
    codingProgress.report(1.0);
    this->Dictionaries.push_back(dictionary);
    if (p.hierarchical)
    {
      input.swap(reconstruction);
    }
    else if (coarse)
    {
      input = volume;
    }
    else
    {
      input.assign(data, data + n);
    }
  }
}

} // namespace csc
} // namespace sparsevr
