#include "csc/DictionaryLearning.h"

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
