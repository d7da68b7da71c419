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
} // namespace

FamilyChoice chooseBeforeCoding(const std::vector<forest::FeatureColumn>& present, const forest::SliceFolds& folds,
  const FamilyChoiceOptions& options, const ProgressRange& progress)
{
  FamilyChoice c;
  c.axis = folds.axis;
  if (present.empty())
  {
    c.decision = FamilyChoice::WithCSC;
    c.reasons.push_back("Features: CSC, because the input carries no other feature arrays to classify with.");
    return c;
  }
  // seeds that cannot train a forest at all: their slices are beside the point
  std::map<int, std::size_t> perClass;
  for (int label : folds.labels)
  {
    ++perClass[label];
  }
  if (perClass.size() < 2)
  {
    c.decision = FamilyChoice::WithCSC;
    c.reasons.push_back(perClass.empty()
        ? std::string("Features: the input's and CSC, because the seeds label no voxel (no value above 0), so no "
                      "choice can be validated: paint strokes of two or more classes to let Auto choose.")
        : "Features: the input's and CSC, because the seeds hold one class only (class " +
          std::to_string(perClass.begin()->first) + ", " + std::to_string(perClass.begin()->second) +
          " voxels) and a forest needs two to tell apart, so no choice can be validated: paint strokes of a "
          "second class to let Auto choose.");
    return c;
  }
  if (folds.axis < 0)
  {
    c.decision = FamilyChoice::WithCSC;
    c.reasons.push_back("Features: the input's and CSC, because the seeds lie on one run of slices along every axis, "
                        "so no stroke slice can be left out to validate a choice: draw strokes on a second slice to "
                        "let Auto choose.");
    return c;
  }
  const forest::SliceValidation v = forest::validateAcrossSlices(present, folds, validationForest(options), progress);
  c.folds = 0;
  for (double s : v.foldScores)
  {
    c.folds += s == s ? 1 : 0;
  }
  if (!v.valid)
  {
    c.decision = FamilyChoice::WithCSC;
    c.reasons.push_back("Features: the input's and CSC, because no class is seeded on two of the " +
      std::to_string(folds.folds()) + " stroke slices along " + axisName(folds.axis) +
      ", so none can be validated on a slice left out.");
    return c;
  }
  c.scoreWithout = v.score;
  if (v.score >= 1.0 - options.margin)
  {
    c.decision = FamilyChoice::WithoutCSC;
    c.reasons.push_back("Features: the input's alone, without CSC: a forest on them labels the seeds of each of " +
      std::to_string(c.folds) + " stroke slices (along " + axisName(folds.axis) +
      ") left out with mean F1 " + fixed3(v.score) + ", within " + fixed3(options.margin) +
      " of a perfect 1, so CSC could not be worth its time.");
    return c;
  }
  c.decision = FamilyChoice::WithCSC;
  c.reasons.push_back("Features: the input's and CSC: a forest on the input's features labels the seeds of " +
    std::to_string(c.folds) + " stroke slices (along " + axisName(folds.axis) + ") left out with mean F1 " +
    fixed3(v.score) + ", more than " + fixed3(options.margin) + " below a perfect 1.");
  return c;
}

} // namespace csc
} // namespace sparsevr
