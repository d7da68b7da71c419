#pragma once
// Auto's choice between the features a volume already carries (e.g. the filter bank) and those
// plus CSC features. CSC costs most of a pipeline's time, so the choice is made before coding,
// from the present features alone, by validation across stroke slices (forest/SliceValidation.h:
// their score cannot be beaten by more than 1 - score, so a score within `margin` of a perfect 1
// makes them the cheapest choice within the margin of the best). Once coded, CSC is kept: a
// second validation, with the CSC features, dropped them on 4 cases at 64^3 (Textures noise 0.25,
// Shells noise 0.4 twice, flair-lesion) and changed their mean Dice by -0.082, -0.007, -0.003
// and +0.018 against keeping them; interior seeds miss much of what CSC adds (OverlappingAlphabet,
// noise 0.25: mean F1 0.628 without, 0.623 with CSC, where the mean Dice is 0.51 and 0.69).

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
    WithoutCSC = 1,
    WithCSC = 2
  };
  Decision decision = WithCSC;
  double scoreWithout = -1.0; // slice-validation score of the present features; < 0: not measured
  int folds = 0;              // validated folds (stroke slices or groups of them)
  int axis = -1;
  std::vector<std::string> reasons; // one sentence per step, for the user
};

/// Before coding. `present` are the volume's feature columns (may be empty), `folds` the
/// seeds' slice folds (forest::sliceFolds).
FamilyChoice chooseBeforeCoding(const std::vector<forest::FeatureColumn>& present, const forest::SliceFolds& folds,
  const FamilyChoiceOptions& options, const ProgressRange& progress);

} // namespace csc
} // namespace sparsevr
