#pragma once
// Agreement between a predicted label volume and a ground truth: confusion matrix, and per class
// Dice = 2TP / (2TP + FP + FN), precision = TP / (TP + FP), recall = TP / (TP + FN).

#include "common/Communicator.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sparsevr
{
namespace accuracy
{

struct ConfusionMatrix
{
  int numberOfClasses = 0;            // L; classes are 1..L
  std::vector<std::uint64_t> counts;  // counts[(truth-1) * L + (predicted-1)]
  std::uint64_t ignored = 0;          // voxels whose truth is <= 0 (not labeled)
  std::uint64_t negativeTruth = 0;    // of those, the voxels whose truth is < 0
  int lowestTruth = 0;                // the most negative truth (0 when none is negative)
  std::uint64_t unclassified = 0;     // labeled voxels whose prediction is outside 1..L
  std::vector<std::uint64_t> unclassifiedByTruth; // the same, entry c-1 for truth class c

  std::uint64_t at(int truth, int predicted) const
  {
    return counts[static_cast<std::size_t>(truth - 1) * static_cast<std::size_t>(numberOfClasses) +
      static_cast<std::size_t>(predicted - 1)];
  }
};

struct ClassScore
{
  std::uint64_t truePositives = 0;
  std::uint64_t predictedVoxels = 0; // TP + FP
  std::uint64_t trueVoxels = 0;      // TP + FN
  // NaN where undefined (the class is absent from both volumes, or from the one a ratio divides by)
  double dice = 0.0;
  double precision = 0.0;
  double recall = 0.0;
};

// numberOfClasses <= 0 means "the largest label found in either array". Voxels with truth <= 0
// are ignored; a predicted label outside 1..L counts against recall as "unclassified".
ConfusionMatrix confusionMatrix(
  const int* truth, const int* predicted, std::size_t n, int numberOfClasses = 0);

std::vector<ClassScore> classScores(const ConfusionMatrix& m);

// Sums the ranks' matrices (every rank built its own with the same numberOfClasses) so that
// every rank holds the whole volume's counts (a collective).
void allReduce(ConfusionMatrix& m, Communicator& comm);

// Mean Dice over the classes that are not background (background[c-1] true for class c; see
// common/ClassNames.h) and occur in the truth or the prediction; over all classes when every
// class is background. NaN when no class qualifies.
double meanForegroundDice(const std::vector<ClassScore>& scores, const std::vector<bool>& background);

// What a reader of the scores must know, so that no NaN and no left-out voxel goes unexplained:
// negative true labels (left out like 0), no labeled truth at all (nothing to score), classes
// whose Dice, precision or recall is NaN and why, and why the mean is NaN. `warn` marks the notes
// a user must see (negative truth, nothing scored, MeanDice NaN); the others explain per-class
// NaN. `names[c-1]` names class c; `meanDice` is meanForegroundDice's result.
struct ScoreNote
{
  bool warn = false;
  std::string text;
};
std::vector<ScoreNote> scoreNotes(const ConfusionMatrix& m, const std::vector<ClassScore>& scores,
  const std::vector<std::string>& names, double meanDice);

} // namespace accuracy
} // namespace sparsevr
