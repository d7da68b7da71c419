#include "csc/ModelChoice.h"

#include "common/Errors.h"
#include "csc/DictionaryLearning.h"
#include "csc/FFT.h"
#include "csc/SparseCoding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <sstream>

namespace sparsevr
{
namespace csc
{
namespace
{
using Dims = std::array<int, 3>;

// Shortest axis that atoms span (a one-slice volume's z does not count).
constexpr int ThinAxis = 8;
// Larger atoms would mainly cost: learning cells are 2 s voxels per axis.
constexpr int MaxFilterSize = 31;

std::string sizesText(const std::vector<int>& sizes)
{
  std::string text;
  for (std::size_t i = 0; i < sizes.size(); ++i)
  {
    text += (i == 0 ? "" : " ") + std::to_string(sizes[i]);
  }
  return text;
}

std::string fixed(double v, int digits)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, v);
  return buffer;
}

// Mean of v(x) v(x + r e_a) over the axes a that are not thin and the voxels where both ends
// are inside, for r = 0..maxLag; start voxels on a grid of `step` (the lag itself is exact).
// Sums are per slice and added in slice order, so the result does not depend on threads.
std::vector<double> axisCorrelation(const std::vector<float>& v, const Dims& dims, int maxLag, int step, double* pairsAtLag1)
{
  const int nx = dims[0], ny = dims[1], nz = dims[2];
  const int L = maxLag + 1;
  std::vector<double> perSlice(static_cast<std::size_t>(nz) * 2 * L, 0.0);
  auto at = [&](int x, int y, int z) {
    return static_cast<double>(v[(static_cast<std::size_t>(z) * ny + y) * nx + x]);
  };
#pragma omp parallel for schedule(dynamic, 1)
  for (int z = 0; z < nz; z += step)
  {
    double* sum = perSlice.data() + static_cast<std::size_t>(z) * 2 * L;
    double* count = sum + L;
    for (int y = 0; y < ny; y += step)
      for (int x = 0; x < nx; x += step)
      {
        const double here = at(x, y, z);
        for (int r = 0; r <= maxLag; ++r)
        {
          if (nx >= ThinAxis && x + r < nx)
          {
            sum[r] += here * at(x + r, y, z);
            count[r] += 1.0;
          }
          if (ny >= ThinAxis && y + r < ny)
          {
            sum[r] += here * at(x, y + r, z);
            count[r] += 1.0;
          }
          if (nz >= ThinAxis && z + r < nz)
          {
            sum[r] += here * at(x, y, z + r);
            count[r] += 1.0;
          }
        }
      }
  }
  std::vector<double> sum(static_cast<std::size_t>(L), 0.0), count(static_cast<std::size_t>(L), 0.0);
  for (int z = 0; z < nz; ++z)
  {
    for (int r = 0; r < L; ++r)
    {
      sum[static_cast<std::size_t>(r)] += perSlice[static_cast<std::size_t>(z) * 2 * L + r];
      count[static_cast<std::size_t>(r)] += perSlice[static_cast<std::size_t>(z) * 2 * L + L + r];
    }
  }
  for (int r = 0; r < L; ++r)
  {
    sum[static_cast<std::size_t>(r)] /= std::max(1.0, count[static_cast<std::size_t>(r)]);
  }
  *pairsAtLag1 = count[1];
  return sum;
}

// The block of `block` voxels of highest variance among the 27 placed at the low end, middle
// and high end of each axis.
std::vector<float> mostVariedBlock(const std::vector<float>& v, const Dims& dims, const Dims& block)
{
  Dims best{ 0, 0, 0 };
  double bestVariance = -1.0;
  for (int cz = 0; cz < 3; ++cz)
    for (int cy = 0; cy < 3; ++cy)
      for (int cx = 0; cx < 3; ++cx)
      {
        const Dims c{ cx, cy, cz };
        Dims o{ 0, 0, 0 };
        for (int a = 0; a < 3; ++a)
        {
          o[static_cast<std::size_t>(a)] = (dims[static_cast<std::size_t>(a)] - block[static_cast<std::size_t>(a)]) * c[static_cast<std::size_t>(a)] / 2;
        }
        double s = 0.0, s2 = 0.0;
        for (int z = 0; z < block[2]; ++z)
          for (int y = 0; y < block[1]; ++y)
            for (int x = 0; x < block[0]; ++x)
            {
              const double value = v[(static_cast<std::size_t>(o[2] + z) * dims[1] + (o[1] + y)) * dims[0] + (o[0] + x)];
              s += value;
              s2 += value * value;
            }
        const double n = static_cast<double>(block[0]) * block[1] * block[2];
        const double variance = s2 / n - (s / n) * (s / n);
        if (variance > bestVariance)
        {
          bestVariance = variance;
          best = o;
        }
      }
  std::vector<float> out(static_cast<std::size_t>(block[0]) * block[1] * block[2]);
  std::size_t i = 0;
  for (int z = 0; z < block[2]; ++z)
    for (int y = 0; y < block[1]; ++y)
      for (int x = 0; x < block[0]; ++x)
      {
        out[i++] = v[(static_cast<std::size_t>(best[2] + z) * dims[1] + (best[1] + y)) * dims[0] + (best[0] + x)];
      }
  return out;
}
} // namespace

ModelChoice chooseModel(const float* data, const Extent& extent, const HierarchicalParameters& base,
  const ModelChoiceOptions& options, const ProgressRange& progress)
{
  progress.checkpoint();
  const Dims dims = extent.dims();
  const std::size_t n = extent.count();
  double s = 0.0, s2 = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!std::isfinite(data[i]))
    {
      throw InputError("The scalars hold a non-finite value (NaN or infinity) at voxel " + std::to_string(i) +
        ": CSC needs finite values; replace them first (e.g. with a Threshold or Calculator filter).");
    }
    s += data[i];
    s2 += static_cast<double>(data[i]) * data[i];
  }
  const double mean = s / static_cast<double>(n);
  const double sd = std::sqrt(std::max(0.0, s2 / static_cast<double>(n) - mean * mean));
  if (!(sd > 0.0))
  {
    throw InputError("The volume is constant: CSC features describe structure, and there is none to describe.");
  }
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    v[i] = static_cast<float>((data[i] - mean) / sd);
  }

  ModelChoice choice;
  choice.parameters = base;
  int shortest = 0;
  for (int a = 0; a < 3; ++a)
  {
    if (dims[static_cast<std::size_t>(a)] >= ThinAxis)
    {
      shortest = shortest == 0 ? dims[static_cast<std::size_t>(a)] : std::min(shortest, dims[static_cast<std::size_t>(a)]);
    }
  }
  if (shortest == 0)
  {
    throw InputError("Auto needs at least one axis of " + std::to_string(ThinAxis) +
      " voxels or more to measure the scale of the structures; set Levels, AtomsPerLevel and FilterSizes by hand.");
  }

  // scale of the structures
  const int maxLag = std::max(2, std::min(32, shortest / 2));
  int step = 1;
  while (static_cast<double>(n) / (static_cast<double>(step) * step * step) > 2.0e6)
  {
    ++step;
  }
  double pairs = 0.0;
  const std::vector<double> c = axisCorrelation(v, dims, maxLag, step, &pairs);
  // white noise gives a lag-1 correlation of about N(0, 1 / pairs): below four of its standard
  // deviations there is no structure to scale the atoms to
  const bool structured = c[1] > 4.0 / std::sqrt(std::max(1.0, pairs));
  choice.lagTenth = structured ? maxLag : 1;
  bool tenth = !structured;
  for (int r = 1; r <= maxLag; ++r)
  {
    const double relative = structured ? c[static_cast<std::size_t>(r)] / c[1] : 0.0;
    choice.correlation.push_back(relative);
    if (!tenth && relative < 0.1)
    {
      choice.lagTenth = r;
      tenth = true;
    }
  }
  progress.reportAndCheck(0.1);

  // the largest atoms span the largest structures with as much context again (at most 31, the
  // paper's largest, and half the shortest axis); each level below halves them, down to 5 voxels
  const int largest = std::min({ 4 * choice.lagTenth + 1, MaxFilterSize, (shortest / 2 - 1) | 1 });
  std::vector<int> sizes{ std::max(5, largest) };
  while (static_cast<int>(sizes.size()) < options.maxLevels && (sizes.front() - 1) / 2 >= 5)
  {
    sizes.insert(sizes.begin(), (sizes.front() - 1) / 2 | 1);
  }
  choice.parameters.levels = static_cast<int>(sizes.size());
  choice.parameters.filterSizes = sizes;
  {
    std::ostringstream why;
    why << "FilterSizes " << sizesText(sizes) << ": ";
    if (!structured)
    {
      why << "neighbouring voxels are no more alike than noise, so the atoms are the smallest Auto uses";
    }
    else
    {
      why << "the intensity correlation falls below 10% at a lag of " << choice.lagTenth << " voxels"
          << (tenth ? "" : " (the longest lag measured)") << ", so the last level's atoms span ";
      if (largest == 4 * choice.lagTenth + 1)
      {
        why << "four times that";
      }
      else if (largest == MaxFilterSize)
      {
        why << MaxFilterSize << " voxels (the largest Auto uses)";
      }
      else
      {
        why << "half the " << shortest << "-voxel axis";
      }
      why << " and each level below halves them";
    }
    choice.reasons.push_back(why.str());
  }
  {
    std::ostringstream why;
    why << "Levels " << sizes.size() << ": ";
    if (static_cast<int>(sizes.size()) == options.maxLevels)
    {
      why << options.maxLevels << " levels at most";
    }
    else
    {
      why << "halving " << sizes.front() << "-voxel atoms again would make them smaller than 5 voxels";
    }
    choice.reasons.push_back(why.str());
  }

  // atoms: how many of a generous probe dictionary carry the code energy
  const Dims support = HierarchicalCSC::supportFor(dims, sizes.front());
  Dims block{ 0, 0, 0 };
  for (int a = 0; a < 3; ++a)
  {
    block[static_cast<std::size_t>(a)] = std::min(dims[static_cast<std::size_t>(a)],
      fftFriendlySize(std::max(32, 2 * support[static_cast<std::size_t>(a)])));
  }
  const std::vector<float> probe = mostVariedBlock(v, dims, block);
  const int K = options.probeAtoms;
  SparseCoder learner(Shape(block[0], block[1], block[2]), K);
  learner.setSignal(probe.data());
  LearningOptions lo;
  lo.iterations = options.probeIterations;
  const double lambda = base.normalize ? base.lambda : base.lambda / sd;
  lo.coding = CodingOptions::learningDefaults(lambda);
  lo.coding.rho = CodingOptions::initialRho(lambda);
  lo.coding.relaxation = base.relaxation;
  lo.blackoutFraction = base.blackoutFraction;
  lo.seed = base.seed;
  lo.stream = 0x4A0700u;
  learnDictionary(learner, probe.data(), randomDictionary(K, support, base.seed, lo.stream), lo, progress.sub(0.1, 1.0));
  std::vector<double> energy = learner.codeEnergies();
  std::sort(energy.begin(), energy.end(), std::greater<double>());
  const double total = std::accumulate(energy.begin(), energy.end(), 0.0);
  int carrying = 0;
  for (int k = 0; k < K; ++k)
  {
    const double share = total > 0.0 ? energy[static_cast<std::size_t>(k)] / total : 0.0;
    choice.probeEnergyShares.push_back(share);
    carrying += share >= 0.5 / K ? 1 : 0;
  }
  const int atoms = std::clamp(carrying + (carrying % 2), 4, K);
  choice.parameters.atoms = atoms;
  {
    std::ostringstream why;
    why << "AtomsPerLevel " << atoms << ": " << carrying << " of " << K << " atoms learned on the most varied "
        << block[0] << "x" << block[1] << "x" << block[2] << " block carry at least half an equal share of its code energy";
    if (total == 0.0)
    {
      why << " (every probe map stayed zero: Lambda may be too large)";
    }
    choice.reasons.push_back(why.str());
  }
  progress.report(1.0);
  return choice;
}

} // namespace csc
} // namespace sparsevr
