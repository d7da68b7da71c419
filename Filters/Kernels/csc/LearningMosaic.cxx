#include "csc/LearningMosaic.h"

#include "common/Random.h"
#include "csc/FFT.h"
#include "csc/GridCount.h"

#include <algorithm>
#include <numeric>

namespace sparsevr
{
namespace csc
{
namespace
{
using Dims = std::array<int, 3>;
} // namespace

MosaicPlan planMosaic(const Dims& dims, const Dims& support, std::size_t budget)
{
  MosaicPlan p;
  for (int a = 0; a < 3; ++a)
  {
    const int n = dims[static_cast<std::size_t>(a)];
    const int want = fftFriendlySize(std::max(32, 2 * support[static_cast<std::size_t>(a)]));
    p.cell[static_cast<std::size_t>(a)] = std::min(n, want);
  }
  const std::size_t cellCount = countOf(p.cell);
  const std::size_t cells = std::max<std::size_t>(1, budget / cellCount);
  while (static_cast<std::size_t>(p.cells()) < cells)
  {
    int best = -1;
    for (int a = 0; a < 3; ++a)
    {
      if (p.cell[static_cast<std::size_t>(a)] >= dims[static_cast<std::size_t>(a)] && dims[static_cast<std::size_t>(a)] < 2 * 32)
      {
        continue; // a thin axis: the cell already spans it
      }
      if (best < 0 ||
        p.grid[static_cast<std::size_t>(a)] * p.cell[static_cast<std::size_t>(a)] <
          p.grid[static_cast<std::size_t>(best)] * p.cell[static_cast<std::size_t>(best)])
      {
        best = a;
      }
    }
    if (best < 0)
    {
      break;
    }
    ++p.grid[static_cast<std::size_t>(best)];
  }
  for (int a = 0; a < 3; ++a)
  {
    p.shape[static_cast<std::size_t>(a)] = p.grid[static_cast<std::size_t>(a)] * p.cell[static_cast<std::size_t>(a)];
  }
  return p;
}

std::vector<std::array<int, 3>> mosaicCandidates(
  const MosaicPlan& plan, const std::array<int, 3>& dims, std::uint64_t seed, std::uint64_t stream)
{
  Rng rng(seed, 0x5A3B1E00u + stream);
  std::vector<Dims> corner(static_cast<std::size_t>(2 * plan.cells()));
  for (auto& c : corner)
  {
    for (int a = 0; a < 3; ++a)
    {
      const int range = dims[static_cast<std::size_t>(a)] - plan.cell[static_cast<std::size_t>(a)] + 1;
      c[static_cast<std::size_t>(a)] = static_cast<int>(rng.below(static_cast<std::uint64_t>(range)));
    }
  }
  return corner;
}

std::vector<int> mosaicOrder(const std::vector<double>& variance)
{
  std::vector<int> order(variance.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return variance[static_cast<std::size_t>(a)] > variance[static_cast<std::size_t>(b)];
  });
  return order;
}

} // namespace csc
} // namespace sparsevr
