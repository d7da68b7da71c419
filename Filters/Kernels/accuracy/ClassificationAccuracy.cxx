#include "accuracy/ClassificationAccuracy.h"

#include "common/Errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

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
      if (t < 0)
      {
        ++m.negativeTruth;
        m.lowestTruth = std::min(m.lowestTruth, t);
      }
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
  all.push_back(static_cast<double>(m.negativeTruth));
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
  m.negativeTruth = static_cast<std::uint64_t>(all[i++]);
  for (auto& c : m.counts)
  {
    c = static_cast<std::uint64_t>(all[i++]);
  }
  for (auto& c : m.unclassifiedByTruth)
  {
    c = static_cast<std::uint64_t>(all[i++]);
  }
  m.lowestTruth = static_cast<int>(comm.allReduceMin(static_cast<double>(m.lowestTruth)));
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

std::vector<ScoreNote> scoreNotes(const ConfusionMatrix& m, const std::vector<ClassScore>& scores,
  const std::vector<std::string>& names, double meanDice)
{
  std::vector<ScoreNote> notes;
  auto name = [&](std::size_t c) {
    return c < names.size() && !names[c].empty() ? "'" + names[c] + "'" : "class " + std::to_string(c + 1);
  };
  if (m.negativeTruth > 0)
  {
    std::ostringstream msg;
    msg << m.negativeTruth << " voxel(s) have a negative true label (the lowest is " << m.lowestTruth
        << "): they are not counted, like the voxels whose truth is 0 (not labeled); they are part of IgnoredVoxels. "
           "If a negative value marks a class, relabel it to a class 1, 2, ...";
    notes.push_back({ true, msg.str() });
  }
  std::uint64_t scored = m.unclassified;
  for (std::uint64_t c : m.counts)
  {
    scored += c;
  }
  if (scored == 0)
  {
    notes.push_back({ true, "The true label array labels no voxel (all " + std::to_string(m.ignored) +
      " voxels have truth 0 or less): there is nothing to score, so Dice, Precision, Recall and MeanDice are NaN. "
      "Check TrueArray: it must hold the classes 1..L of the ground truth." });
    return notes;
  }
  std::string absent, neverPredicted, noTruth;
  auto add = [&](std::string& list, std::size_t c) { list += (list.empty() ? "" : ", ") + name(c); };
  for (std::size_t c = 0; c < scores.size(); ++c)
  {
    const ClassScore& s = scores[c];
    if (s.trueVoxels == 0 && s.predictedVoxels == 0)
    {
      add(absent, c);
    }
    else if (s.predictedVoxels == 0)
    {
      add(neverPredicted, c);
    }
    else if (s.trueVoxels == 0)
    {
      add(noTruth, c);
    }
  }
  if (!absent.empty())
  {
    notes.push_back({ false, "Occurring in neither the truth nor the prediction: " + absent +
      ". Their Dice, Precision and Recall are NaN (undefined) and they are left out of MeanDice." });
  }
  if (!neverPredicted.empty())
  {
    notes.push_back({ false, "Never predicted: " + neverPredicted +
        ". Their Precision is NaN (no predicted voxel to divide by); their Dice and Recall are 0." });
  }
  if (!noTruth.empty())
  {
    notes.push_back({ false, "Predicted but absent from the truth: " + noTruth +
        ". Their Recall is NaN (no true voxel to divide by); their Dice and Precision are 0." });
  }
  if (std::isnan(meanDice))
  {
    notes.push_back({ true, "MeanDice is NaN: none of the classes it averages (those not named like a background) "
                            "occurs in the truth or the prediction." });
  }
  return notes;
}

} // namespace accuracy
} // namespace sparsevr
