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
#include "csc/HierarchicalCSC.h"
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
  // Auto's cheapest models: also choose the level resolution of the CSC computed (chooseResolution
  // below). Off: the choice is between the present features alone and them with CSC.
  bool chooseResolution = false;
  // below this score the present features miss much of what tells the classes apart, and CSC is
  // coded at Full resolution; from it to 1 - margin, at Pyramid (chooseResolution below). Measured
  // over the evaluation's 42 cases (filter bank, 5 forest seeds): of the cases the bank does not
  // settle (score below 1 - margin), those where Pyramid lost more than 0.03 Dice to Full scored
  // 0.50 (flair-lesion, -0.044) and 0.62-0.63 (overlapping letters, -0.039 to -0.119); the others
  // scored 0.61-0.99, with Pyramid -0.016 to +0.071 against Full. 0.7 keeps the letters below it
  // with a margin of 0.07 (README, "Auto with cheaper models").
  double fullBelow = 0.7;
};

struct FamilyChoice
{
  enum Decision
  {
    WithoutCSC = 1,
    WithCSC = 2
  };
  Decision decision = WithCSC;
  // the level resolution of the CSC computed, when options.chooseResolution (else the caller's)
  LevelResolution resolution = LevelResolution::Full;
  double scoreWithout = -1.0; // slice-validation score of the present features; < 0: not measured
  forest::SliceValidation validation; // that validation in full (its signals beside the score)
  int folds = 0;              // validated folds (stroke slices or groups of them)
  int axis = -1;
  std::vector<std::string> reasons; // one sentence per step, for the user
};

/// With options.chooseResolution, the level resolution of the CSC it computes, from the
/// present features' validation score: Full below options.fullBelow, Pyramid from it up (CSC
/// then adds to features that already tell most classes apart, and the coarse levels at half
/// and a quarter of the grid cost half of Full's time), Full when no score could be measured.
LevelResolution chooseResolution(double scoreWithout, const FamilyChoiceOptions& options, std::string& reason);

/// Before coding. `present` are the volume's feature columns (may be empty), `folds` the
/// seeds' slice folds (forest::sliceFolds).
FamilyChoice chooseBeforeCoding(const std::vector<forest::FeatureColumn>& present, const forest::SliceFolds& folds,
  const FamilyChoiceOptions& options, const ProgressRange& progress);

} // namespace csc
} // namespace sparsevr
