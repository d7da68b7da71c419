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
  // With chooseResolution, the present features alone also need their validation forests to give
  // the held-out seeds' own class a mean probability (SliceValidation::trueProbability) of at
  // least this; below it, CSC is coded (at Pyramid). The score saturates at 1.0 on cases where
  // CSC still adds much and where it does not; this probability did not, on the 20 of the 42
  // evaluation cases whose bank scored at least 1 - margin: the 6 below 0.96 (0.886-0.950) gained
  // -0.011 to +0.037 Dice with Pyramid (+0.013 on average), the 14 above (0.969-1.000) -0.052 to
  // +0.187 (+0.006, the +0.187 being BallsAndRods at noise 0 and 0.989, which no signal measured
  // told from its neighbours at noise 0.35 and 0.7, -0.024 and -0.040). 0.96 lies midway between
  // 0.950 and 0.969, set on those cases alone. On two held-out sets (16 cases each) Auto 2 was
  // then -0.009 and -0.003 mean Dice against the default pipeline in 0.43 and 0.48 of its CPU
  // time (the score alone: -0.015 and -0.002 in 0.36 and 0.39; README, "Auto with cheaper models").
  double bankAloneConfidence = 0.96;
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
  double confidenceWithout = -1.0; // its held-out seeds' mean probability of their own class; < 0: not measured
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
