#include "csc/DictionaryLearning.h"

#include "features/GaussianSmoothing.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sparsevr
{
namespace csc
{

Dictionary randomDictionary(
  int atoms, const std::array<int, 3>& support, std::uint64_t seed, std::uint64_t stream)
{
  Dictionary d(atoms, support);
  Rng rng(seed, stream);
  for (float& v : d.atoms)
  {
    v = static_cast<float>(rng.normal());
  }
  normaliseAtoms(d);
  return d;
}

std::vector<std::vector<float>> patchesAtPeaks(const float* values, const float* score, const Shape& shape,
  const std::array<int, 3>& support, int count)
{
  const std::size_t n = shape.count();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  // only the `count` largest matter, but a box may exclude many of them: sort a generous head
  const std::size_t head = std::min(n, static_cast<std::size_t>(count) * (support[0] * support[1] * support[2] + 1));
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(head), order.end(),
    [&](std::size_t a, std::size_t b) {
      const float fa = score[a], fb = score[b];
      return fa > fb || (fa == fb && a < b);
    });
  auto wrap = [](int v, int m) { return ((v % m) + m) % m; };
  std::vector<std::array<int, 3>> chosen;
  std::vector<std::vector<float>> patches;
  for (std::size_t h = 0; h < head && static_cast<int>(patches.size()) < count; ++h)
  {
    const std::size_t i = order[h];
    if (score[i] <= 0.0f)
    {
      break;
    }
    const std::array<int, 3> p{ static_cast<int>(i % static_cast<std::size_t>(shape.nx)),
      static_cast<int>(i / static_cast<std::size_t>(shape.nx) % static_cast<std::size_t>(shape.ny)),
      static_cast<int>(i / (static_cast<std::size_t>(shape.nx) * static_cast<std::size_t>(shape.ny))) };
    bool covered = false;
    for (const auto& c : chosen)
    {
      bool inside = true;
      for (int a = 0; a < 3 && inside; ++a)
      {
        const int m = shape[a];
        int d = std::abs(p[static_cast<std::size_t>(a)] - c[static_cast<std::size_t>(a)]);
        d = std::min(d, m - d);
        inside = d <= support[static_cast<std::size_t>(a)] / 2;
      }
      covered = covered || inside;
    }
    if (covered)
    {
      continue;
    }
    chosen.push_back(p);
    std::vector<float> patch(static_cast<std::size_t>(support[0]) * support[1] * support[2]);
    std::size_t o = 0;
    for (int c = 0; c < support[2]; ++c)
    {
      const int z = wrap(p[2] + c - support[2] / 2, shape.nz);
      for (int b = 0; b < support[1]; ++b)
      {
        const int y = wrap(p[1] + b - support[1] / 2, shape.ny);
        for (int a = 0; a < support[0]; ++a, ++o)
        {
          const int x = wrap(p[0] + a - support[0] / 2, shape.nx);
          patch[o] = values[(static_cast<std::size_t>(z) * shape.ny + static_cast<std::size_t>(y)) * shape.nx +
            static_cast<std::size_t>(x)];
        }
      }
    }
    patches.push_back(std::move(patch));
  }
  return patches;
}

Dictionary patchDictionary(int atoms, const std::array<int, 3>& support, const float* signal, const Shape& shape,
  std::uint64_t seed, std::uint64_t stream)
{
  Dictionary d = randomDictionary(atoms, support, seed, stream);
  const std::size_t n = shape.count();
  std::vector<float> energy(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    energy[i] = signal[i] * signal[i];
  }
  std::vector<float> work;
  const std::array<double, 3> sigma{ 0.25 * support[0], 0.25 * support[1], 0.25 * support[2] };
  features::gaussianSmooth(energy.data(), { shape.nx, shape.ny, shape.nz }, sigma, energy.data(), work);
  const auto patches = patchesAtPeaks(signal, energy.data(), shape, support, atoms);
  for (std::size_t k = 0; k < patches.size(); ++k)
  {
    std::copy(patches[k].begin(), patches[k].end(), d.atom(static_cast<int>(k)));
  }
  normaliseAtoms(d);
  return d;
}

std::vector<int> blackoutSelection(const std::vector<double>& energies, double fraction, Rng& rng)
{
  const int K = static_cast<int>(energies.size());
  int drop = static_cast<int>(std::lround(fraction * K));
  drop = std::min(drop, K - 1); // at least one map always takes part
  if (drop <= 0)
  {
    return {};
  }
  const int maximal = (drop + 1) / 2;
  std::vector<int> order(static_cast<std::size_t>(K));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&](int a, int b) { return energies[static_cast<std::size_t>(a)] > energies[static_cast<std::size_t>(b)]; });
  std::vector<int> chosen(order.begin(), order.begin() + maximal);
  // random part: a partial Fisher-Yates shuffle of the rest, in index order for reproducibility
  std::vector<int> rest(order.begin() + maximal, order.end());
  std::sort(rest.begin(), rest.end());
  for (int i = 0; i < drop - maximal; ++i)
  {
    const std::size_t j = static_cast<std::size_t>(i) +
      static_cast<std::size_t>(rng.below(static_cast<std::uint64_t>(rest.size() - static_cast<std::size_t>(i))));
    std::swap(rest[static_cast<std::size_t>(i)], rest[j]);
    chosen.push_back(rest[static_cast<std::size_t>(i)]);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

Dictionary learnDictionary(SparseCoder& coder, const float* signal, const Dictionary& initial,
  const LearningOptions& options, const ProgressRange& progress, LearningHistory* history)
{
  const int K = coder.atoms();
  coder.setOptions(options.coding);
  DictionaryUpdater updater(coder.shape(), signal, initial, options.update);
  coder.setDictionary(updater.dictionary());
  Rng rng(options.seed, 0xB1AC00u + options.stream);
  std::vector<const float*> maps(static_cast<std::size_t>(K));
  for (int j = 0; j < options.iterations; ++j)
  {
    progress.checkpoint();
    const IterationRecord x = coder.iterate();
    std::vector<char> active(static_cast<std::size_t>(K), 1);
    std::vector<int> dropped;
    if (options.blackoutFraction > 0.0)
    {
      dropped = blackoutSelection(coder.codeEnergies(), options.blackoutFraction, rng);
      for (int k : dropped)
      {
        active[static_cast<std::size_t>(k)] = 0;
      }
    }
    for (int k = 0; k < K; ++k)
    {
      maps[static_cast<std::size_t>(k)] = coder.code(k);
    }
    updater.setCoefficients(maps, active);
    const IterationRecord d = updater.iterate();
    coder.setDictionary(updater.dictionary());
    if (history)
    {
      history->coding.push_back(x);
      history->update.push_back(d);
      history->dropped.push_back(dropped);
    }
    progress.report(static_cast<double>(j + 1) / options.iterations);
  }
  return updater.dictionary();
}

} // namespace csc
} // namespace sparsevr
