#include "forest/SliceValidation.h"

#include "common/Errors.h"
#include "forest/ForestTrainer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace sparsevr
{
namespace forest
{
namespace
{
// runs of adjacent indices in an ascending set: [first, last] pairs
std::vector<std::pair<int, int>> runsOf(const std::set<int>& indices)
{
  std::vector<std::pair<int, int>> runs;
  for (int i : indices)
  {
    if (!runs.empty() && runs.back().second + 1 == i)
    {
      runs.back().second = i;
    }
    else
    {
      runs.emplace_back(i, i);
    }
  }
  return runs;
}
} // namespace

SliceFolds sliceFolds(const int* seedLabels, const Extent& extent)
{
  SliceFolds f;
  std::set<int> occupied[3];
  std::vector<std::array<int, 3>> where;
  std::size_t o = 0;
  for (int k = extent.lo(2); k <= extent.hi(2); ++k)
    for (int j = extent.lo(1); j <= extent.hi(1); ++j)
      for (int i = extent.lo(0); i <= extent.hi(0); ++i, ++o)
      {
        if (seedLabels[o] > 0)
        {
          f.seeds.push_back(o);
          f.labels.push_back(seedLabels[o]);
          where.push_back({ i, j, k });
          occupied[0].insert(i);
          occupied[1].insert(j);
          occupied[2].insert(k);
        }
      }
  // the axis with the fewest runs (at least two); z first among equals (slices are usually z)
  std::vector<std::pair<int, int>> best;
  for (int axis : { 2, 1, 0 })
  {
    const auto runs = runsOf(occupied[axis]);
    if (runs.size() >= 2 && (f.axis < 0 || runs.size() < best.size()))
    {
      f.axis = axis;
      best = runs;
    }
  }
  if (f.axis < 0)
  {
    return f;
  }
  // at most MaxFolds folds, each a contiguous group of runs
  const int groups = std::min<int>(MaxFolds, static_cast<int>(best.size()));
  std::vector<int> foldOfRun(best.size());
  for (std::size_t r = 0; r < best.size(); ++r)
  {
    foldOfRun[r] = static_cast<int>(r * static_cast<std::size_t>(groups) / best.size());
  }
  f.firstSlice.assign(static_cast<std::size_t>(groups), std::numeric_limits<int>::max());
  f.lastSlice.assign(static_cast<std::size_t>(groups), std::numeric_limits<int>::min());
  std::map<int, int> foldOfSlice;
  for (std::size_t r = 0; r < best.size(); ++r)
  {
    const int g = foldOfRun[r];
    f.firstSlice[static_cast<std::size_t>(g)] = std::min(f.firstSlice[static_cast<std::size_t>(g)], best[r].first);
    f.lastSlice[static_cast<std::size_t>(g)] = std::max(f.lastSlice[static_cast<std::size_t>(g)], best[r].second);
    for (int s = best[r].first; s <= best[r].second; ++s)
    {
      foldOfSlice[s] = g;
    }
  }
  f.fold.resize(f.seeds.size());
  for (std::size_t s = 0; s < f.seeds.size(); ++s)
  {
    f.fold[s] = foldOfSlice[where[s][static_cast<std::size_t>(f.axis)]];
  }
  return f;
}

SliceValidation validateAcrossSlices(const std::vector<FeatureColumn>& columns, const SliceFolds& folds,
  const ForestParameters& parameters, const ProgressRange& progress)
{
  SliceValidation v;
  const int K = folds.folds();
  if (folds.axis < 0 || K < 2 || columns.empty())
  {
    return v;
  }
  // the seeds' own values, so the quantiser and the codes cover them alone
  const std::size_t n = folds.seeds.size();
  const std::size_t F = columns.size();
  std::vector<std::vector<float>> values(F, std::vector<float>(n));
  for (std::size_t c = 0; c < F; ++c)
  {
    for (std::size_t s = 0; s < n; ++s)
    {
      values[c][s] = static_cast<float>(columns[c].at(folds.seeds[s]));
    }
  }
  std::vector<FeatureColumn> compact(F);
  std::vector<std::string> names(F);
  for (std::size_t c = 0; c < F; ++c)
  {
    compact[c].f32 = values[c].data();
    names[c] = "feature" + std::to_string(c);
  }
  const FeatureQuantiser quantiser = FeatureQuantiser::fit(compact, names, n);
  std::vector<std::uint8_t> codes(n * F);
  quantiser.encode(compact, 0, n, codes.data());

  const int L = *std::max_element(folds.labels.begin(), folds.labels.end());
  double sum = 0.0, trueProbabilitySum = 0.0;
  int scored = 0;
  for (int k = 0; k < K; ++k)
  {
    const ProgressRange step = progress.sub(static_cast<double>(k) / K, static_cast<double>(k + 1) / K);
    step.checkpoint();
    std::vector<int> trainLabels(n, 0);
    std::vector<std::size_t> held;
    std::vector<int> seededElsewhere(static_cast<std::size_t>(L) + 1, 0), seededHere(static_cast<std::size_t>(L) + 1, 0);
    for (std::size_t s = 0; s < n; ++s)
    {
      if (folds.fold[s] == k)
      {
        held.push_back(s);
        seededHere[static_cast<std::size_t>(folds.labels[s])] = 1;
      }
      else
      {
        trainLabels[s] = folds.labels[s];
        seededElsewhere[static_cast<std::size_t>(folds.labels[s])] = 1;
      }
    }
    int trainClasses = 0;
    for (int c = 1; c <= L; ++c)
    {
      trainClasses += seededElsewhere[static_cast<std::size_t>(c)];
    }
    if (held.empty() || trainClasses < 2)
    {
      v.foldScores.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const SeedSet seeds = gatherSeeds(codes.data(), n, static_cast<int>(F), trainLabels.data(), 0);
    const ForestModel model = train(quantiser, seeds, parameters, {}, step.sub(0.0, 0.8));
    std::vector<std::uint8_t> heldCodes(held.size() * F);
    for (std::size_t h = 0; h < held.size(); ++h)
    {
      std::copy_n(codes.data() + held[h] * F, F, heldCodes.data() + h * F);
    }
    std::vector<int> predicted(held.size());
    std::vector<std::vector<float>> probability(
      static_cast<std::size_t>(model.numberOfClasses), std::vector<float>(held.size()));
    PredictionOutput out;
    out.label = predicted.data();
    for (std::vector<float>& p : probability)
    {
      out.probability.push_back(p.data());
    }
    predict(model, heldCodes.data(), held.size(), out, step.sub(0.8, 1.0));
    // mean F1 over the classes seeded both here and elsewhere
    double f1 = 0.0, trueProbability = 0.0;
    int classes = 0;
    for (int c = 1; c <= L; ++c)
    {
      if (!seededHere[static_cast<std::size_t>(c)] || !seededElsewhere[static_cast<std::size_t>(c)])
      {
        continue;
      }
      std::size_t tp = 0, fp = 0, fn = 0, members = 0;
      double ownProbability = 0.0; // a class seeded elsewhere is one of the model's (c <= its L)
      for (std::size_t h = 0; h < held.size(); ++h)
      {
        const bool truth = folds.labels[held[h]] == c, guess = predicted[h] == c;
        tp += truth && guess;
        fp += !truth && guess;
        fn += truth && !guess;
        if (truth)
        {
          ownProbability += probability[static_cast<std::size_t>(c - 1)][h];
          ++members;
        }
      }
      f1 += 2.0 * static_cast<double>(tp) / static_cast<double>(std::max<std::size_t>(1, 2 * tp + fp + fn));
      trueProbability += ownProbability / static_cast<double>(members); // >= 1: the class is seeded here
      ++classes;
    }
    if (classes == 0)
    {
      v.foldScores.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    v.foldScores.push_back(f1 / classes);
    sum += f1 / classes;
    trueProbabilitySum += trueProbability / classes;
    ++scored;
  }
  v.valid = scored > 0;
  v.score = scored > 0 ? sum / scored : 0.0;
  v.trueProbability = scored > 0 ? trueProbabilitySum / scored : 0.0;
  return v;
}

} // namespace forest
} // namespace sparsevr
