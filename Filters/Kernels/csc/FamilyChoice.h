#pragma once
// Auto's choice between the features a volume already carries (e.g. the filter bank) and those
// plus CSC features, by validation across stroke slices (forest/SliceValidation.h). CSC costs
// most of a pipeline's time, so the choice is made in two steps: before coding, from the present
// features alone (their score cannot be beaten by more than 1 - score, so a score within
// `margin` of a perfect 1 makes them the cheapest choice within the margin of the best, without
// coding), and after coding, from both scores (CSC stays unless it validates worse).

#include "common/Progress.h"
#include "forest/FeatureQuantiser.h"
#include "forest/ForestModel.h"
#include "forest/SliceValidation.h"

#include <string>
#include <vector>

namespace sparsevr
{
namespace csc
{

struct FamilyChoiceOptions
{
  double margin = 0.01; // of the slice-validation score (mean F1)
  int trees = 30;       // per validation forest
  std::uint64_t seed = 0;
};

struct FamilyChoice
{
  enum Decision
  {
    Undecided = 0, // code, then chooseAfterCoding
    WithoutCSC = 1,
    WithCSC = 2
  };
  Decision decision = Undecided;
  double scoreWithout = -1.0; // slice-validation score of the present features; < 0: not measured
  double scoreWith = -1.0;    // ... of the present features and the CSC features
  int folds = 0;              // validated folds (stroke slices or groups of them)
  int axis = -1;
  std::vector<std::string> reasons; // one sentence per step, for the user
};

/// Step 1, before coding. `present` are the volume's feature columns (may be empty), `folds` the
/// seeds' slice folds (forest::sliceFolds).
FamilyChoice chooseBeforeCoding(const std::vector<forest::FeatureColumn>& present, const forest::SliceFolds& folds,
  const FamilyChoiceOptions& options, const ProgressRange& progress);

/// Step 2, for an Undecided choice: scores the present features with the CSC columns.
void chooseAfterCoding(FamilyChoice& choice, const std::vector<forest::FeatureColumn>& present,
  const std::vector<forest::FeatureColumn>& csc, const forest::SliceFolds& folds, const FamilyChoiceOptions& options,
  const ProgressRange& progress);

} // namespace csc
} // namespace sparsevr
