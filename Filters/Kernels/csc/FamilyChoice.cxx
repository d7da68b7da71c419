#include "csc/FamilyChoice.h"

#include <cstdio>
#include <map>

namespace sparsevr
{
namespace csc
{
namespace
{
std::string fixed3(double v)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3f", v);
  return buffer;
}

forest::ForestParameters validationForest(const FamilyChoiceOptions& options)
{
  forest::ForestParameters p;
  p.numberOfTrees = options.trees;
  p.seed = options.seed;
  return p;
}

const char* axisName(int axis)
{
  return axis == 0 ? "x" : (axis == 1 ? "y" : "z");
}

// a choice that computes CSC, with the level resolution chosen when asked for
FamilyChoice withCSC(FamilyChoice c, const std::string& reason, const FamilyChoiceOptions& options)
{
  c.decision = FamilyChoice::WithCSC;
  c.reasons.push_back(reason);
  if (options.chooseResolution)
  {
    std::string why;
    c.resolution = chooseResolution(c.scoreWithout, options, why);
    c.reasons.push_back(why);
  }
  return c;
}
} // namespace

LevelResolution chooseResolution(double scoreWithout, const FamilyChoiceOptions& options, std::string& reason)
{
  if (scoreWithout < 0.0)
  {
    reason = "LevelResolution Full: no validation score was measured to tell whether the coarse levels may be "
             "coded at a reduced resolution (Pyramid), so CSC is coded as the default pipeline codes it.";
    return LevelResolution::Full;
  }
  if (scoreWithout < options.fullBelow)
  {
    reason = "LevelResolution Full: the input's features score " + fixed3(scoreWithout) + ", below " +
      fixed3(options.fullBelow) + ", so CSC has much to add and its coarse levels are coded on the volume's grid "
                                  "(where a filter bank scored 0.50-0.63, Pyramid lost 0.04-0.12 Dice to Full).";
    return LevelResolution::Full;
  }
  reason = "LevelResolution Pyramid: the input's features score " + fixed3(scoreWithout) + ", at least " +
    fixed3(options.fullBelow) + ", so CSC adds to features that already tell most seeds apart, and its levels "
                                "2 and 3 are coded at half and a quarter of the grid, for about half of Full's time.";
  return LevelResolution::Pyramid;
}

FamilyChoice chooseBeforeCoding(const std::vector<forest::FeatureColumn>& present, const forest::SliceFolds& folds,
  const FamilyChoiceOptions& options, const ProgressRange& progress)
{
  FamilyChoice c;
  c.axis = folds.axis;
  if (present.empty())
  {
    return withCSC(c, "Features: CSC, because the input carries no other feature arrays to classify with.", options);
  }
  // seeds that cannot train a forest at all: their slices are beside the point
  std::map<int, std::size_t> perClass;
  for (int label : folds.labels)
  {
    ++perClass[label];
  }
  if (perClass.size() < 2)
  {
    return withCSC(c, perClass.empty()
        ? std::string("Features: the input's and CSC, because the seeds label no voxel (no value above 0), so no "
                      "choice can be validated: paint strokes of two or more classes to let Auto choose.")
        : "Features: the input's and CSC, because the seeds hold one class only (class " +
          std::to_string(perClass.begin()->first) + ", " + std::to_string(perClass.begin()->second) +
          " voxels) and a forest needs two to tell apart, so no choice can be validated: paint strokes of a "
          "second class to let Auto choose.",
      options);
  }
  if (folds.axis < 0)
  {
    return withCSC(c,
      "Features: the input's and CSC, because the seeds lie on one run of slices along every axis, so no stroke "
      "slice can be left out to validate a choice: draw strokes on a second slice to let Auto choose.",
      options);
  }
  const forest::SliceValidation v = forest::validateAcrossSlices(present, folds, validationForest(options), progress);
  c.folds = 0;
  for (double s : v.foldScores)
  {
    c.folds += s == s ? 1 : 0;
  }
  if (!v.valid)
  {
    return withCSC(c,
      "Features: the input's and CSC, because no class is seeded on two of the " + std::to_string(folds.folds()) +
        " stroke slices along " + axisName(folds.axis) + ", so none can be validated on a slice left out.",
      options);
  }
  c.scoreWithout = v.score;
  c.confidenceWithout = v.trueProbability;
  const std::string validated = "a forest on the input's features labels the seeds of " + std::to_string(c.folds) +
    " stroke slices (along " + axisName(folds.axis) + ") left out with mean F1 " + fixed3(v.score);
  if (v.score >= 1.0 - options.margin && options.chooseResolution && v.trueProbability < options.bankAloneConfidence)
  {
    return withCSC(c,
      "Features: the input's and CSC: " + validated + ", within " + fixed3(options.margin) +
        " of a perfect 1, but gives the left-out seeds their own class with a mean probability of " +
        fixed3(v.trueProbability) + ", below " + fixed3(options.bankAloneConfidence) +
        ": on the evaluation's cases where a filter bank validated so, CSC at Pyramid added 0.013 Dice to it on "
        "average.",
      options);
  }
  if (v.score >= 1.0 - options.margin)
  {
    c.decision = FamilyChoice::WithoutCSC;
    c.reasons.push_back("Features: the input's alone, without CSC: " + validated + ", within " +
      fixed3(options.margin) + " of a perfect 1" +
      (options.chooseResolution ? ", with a mean probability of their own class of " + fixed3(v.trueProbability) +
            " (at least " + fixed3(options.bankAloneConfidence) + ")"
                                : std::string()) +
      ", so CSC could not be worth its time.");
    return c;
  }
  return withCSC(
    c, "Features: the input's and CSC: " + validated + ", more than " + fixed3(options.margin) + " below a perfect 1.",
    options);
}

} // namespace csc
} // namespace sparsevr
