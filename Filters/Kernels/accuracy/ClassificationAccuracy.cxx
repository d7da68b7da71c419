#include "accuracy/ClassificationAccuracy.h"

#include "common/Errors.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sparsevr
{
namespace accuracy
{

ConfusionMatrix confusionMatrix(const int* truth, const int* predicted, std::size_t n, int numberOfClasses)
{
  if ((!truth || !predicted) && n > 0)
  {
    throw InputError("Classification Accuracy needs both a predicted and a true label array.");
  }
  int L = numberOfClasses;
  if (L <= 0)
  {
    for (std::size_t v = 0; v < n; ++v)
    {
      L = std::max(L, std::max(truth[v], predicted[v]));
    }
  }
  if (L <= 0)
  {
    throw InputError("Neither label array holds a class (all labels are <= 0).");
  }
  if (L > 65536)
  {
    throw InputError("More than 65536 classes: the label arrays do not look like class labels.");
  }
  ConfusionMatrix m;
  m.numberOfClasses = L;
  m.counts.assign(static_cast<std::size_t>(L) * static_cast<std::size_t>(L), 0);
  m.unclassifiedByTruth.assign(static_cast<std::size_t>(L), 0);
  for (std::size_t v = 0; v < n; ++v)
  {
    const int t = truth[v];
    if (t <= 0)
    {
      ++m.ignored;
      continue;
    }
    const int p = predicted[v];
    if (t > L)
    {
      ++m.ignored;
      continue;
    }
    if (p < 1 || p > L)
    {
      ++m.unclassified;
      ++m.unclassifiedByTruth[static_cast<std::size_t>(t - 1)];
      continue;
    }
    ++m.counts[static_cast<std::size_t>(t - 1) * static_cast<std::size_t>(L) + static_cast<std::size_t>(p - 1)];
  }
  return m;
}

void allReduce(ConfusionMatrix& m, Communicator& comm)
{
  // counts stay exact in doubles up to 2^53 voxels
  std::vector<double> all;
  all.reserve(m.counts.size() + m.unclassifiedByTruth.size() + 3);
  all.push_back(static_cast<double>(m.numberOfClasses));
  all.push_back(static_cast<double>(m.ignored));
  all.push_back(static_cast<double>(m.unclassified));
  for (std::uint64_t c : m.counts)
  {
    all.push_back(static_cast<double>(c));
  }
  for (std::uint64_t c : m.unclassifiedByTruth)
  {
    all.push_back(static_cast<double>(c));
  }
  const double classes = all[0];
  comm.allReduceSum(all);
  if (all[0] != classes * comm.size())
  {
    throw InputError("internal: the ranks' confusion matrices have different class counts");
  }
  std::size_t i = 1;
  m.ignored = static_cast<std::uint64_t>(all[i++]);
  m.unclassified = static_cast<std::uint64_t>(all[i++]);
  for (auto& c : m.counts)
  {
    c = static_cast<std::uint64_t>(all[i++]);
  }
  for (auto& c : m.unclassifiedByTruth)
  {
    c = static_cast<std::uint64_t>(all[i++]);
  }
}

std::vector<ClassScore> classScores(const ConfusionMatrix& m)
{
  const int L = m.numberOfClasses;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<ClassScore> scores(static_cast<std::size_t>(L));
  for (int c = 1; c <= L; ++c)
  {
    ClassScore& s = scores[static_cast<std::size_t>(c - 1)];
    s.truePositives = m.at(c, c);
    for (int o = 1; o <= L; ++o)
    {
      s.predictedVoxels += m.at(o, c);
      s.trueVoxels += m.at(c, o);
    }
    // a true voxel left unclassified is a false negative of its class
    s.trueVoxels += m.unclassifiedByTruth[static_cast<std::size_t>(c - 1)];
    const double tp = static_cast<double>(s.truePositives);
    const double pred = static_cast<double>(s.predictedVoxels);
    const double act = static_cast<double>(s.trueVoxels);
    s.dice = (pred + act) > 0 ? 2.0 * tp / (pred + act) : nan;
    s.precision = pred > 0 ? tp / pred : nan;
    s.recall = act > 0 ? tp / act : nan;
  }
  return scores;
}

double meanForegroundDice(const std::vector<ClassScore>& scores, const std::vector<bool>& background)
{
  bool anyForeground = false;
  for (std::size_t c = 0; c < scores.size(); ++c)
  {
    anyForeground = anyForeground || !(c < background.size() && background[c]);
  }
  double sum = 0.0;
  int count = 0;
  for (std::size_t c = 0; c < scores.size(); ++c)
  {
    const bool skip = anyForeground && c < background.size() && background[c];
    if (!skip && !std::isnan(scores[c].dice))
    {
      sum += scores[c].dice;
      ++count;
    }
  }
  return count > 0 ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

} // namespace accuracy
} // namespace sparsevr
