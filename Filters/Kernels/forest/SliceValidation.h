#pragma once
// Validation across stroke slices: how well a forest trained on the seeds of all seeded slices
// but one labels the seeds of the slice left out, averaged over the slices. Voxels of one stroke
// are too alike for out-of-bag estimates (a seed's neighbours are in the bag), while a slice left
// out is the next stroke a user would draw somewhere else, so this is the estimate to choose
// features with.
//
// Slices: seeds are grouped along the axis on which they occupy the fewest runs of adjacent
// slices (a run is one stroke slice, or a 3D stroke across a few); at least two runs are needed,
// and more than MaxFolds runs are merged into MaxFolds contiguous folds. The score of a fold is
// the mean F1 over the classes that are seeded both in it and elsewhere (a class seeded on one
// slice only cannot be validated and does not count); the score is the mean over folds.

#include "common/Extent.h"
#include "common/Progress.h"
#include "forest/FeatureQuantiser.h"
#include "forest/ForestModel.h"

#include <string>
#include <vector>

namespace sparsevr
{
namespace forest
{

struct SliceFolds
{
  int axis = -1;                 // -1: fewer than two runs of seeded slices on every axis
  std::vector<int> firstSlice;   // per fold, its first and last slice index (global, along axis)
  std::vector<int> lastSlice;
  std::vector<std::size_t> seeds; // voxel index (over the extent) of every seed
  std::vector<int> labels;        // its class
  std::vector<int> fold;          // its fold
  int folds() const { return static_cast<int>(this->firstSlice.size()); }
};

constexpr int MaxFolds = 5;

/// The seeds of `seedLabels` (laid out over `extent`, > 0 = a class) and their folds.
SliceFolds sliceFolds(const int* seedLabels, const Extent& extent);

struct SliceValidation
{
  bool valid = false;             // false: no two runs of seeded slices, nothing was validated
  double score = 0.0;             // mean over folds of the mean F1 of the validated classes
  std::vector<double> foldScores; // per fold (NaN where no class could be validated)
  // The mean probability the fold forests give the held-out seeds' own class (per fold the mean
  // over the validated classes of their seeds' mean, then the mean over folds). The F1 saturates
  // at 1 once every held-out seed is labelled right; this does not: on the 20 of the evaluation's
  // 42 cases whose filter bank scored at least 0.99 it ranged 0.886-1.000 (README, "Auto with
  // cheaper models").
  double trueProbability = 0.0;
};

/**
 * Trains, per fold, a forest (`parameters`) on the other folds' seeds and scores the fold's.
 * `columns` are the features laid out over the folds' extent; only the seed voxels are read.
 * Cancelled on abort; never throws for seeds a fold cannot use (their fold is skipped).
 */
SliceValidation validateAcrossSlices(const std::vector<FeatureColumn>& columns, const SliceFolds& folds,
  const ForestParameters& parameters, const ProgressRange& progress = ProgressRange(nullptr));

} // namespace forest
} // namespace sparsevr
