#pragma once
// A trained random forest in the flat form the predictor walks, plus the quantiser that turns a
// volume's features into the codes it compares, so a saved model classifies another volume
// exactly as it would have classified the one it was trained on.
//
// Node layout (8 bytes): next = child + (code[feature] > threshold). Both children of a split
// are adjacent; a leaf is a self-loop (feature 0, threshold 255, child = itself), so a block of
// voxels can be walked in lock-step without a branch per voxel: the walk ends when every voxel
// of the block sits on a leaf. predict() walks its own copy of these nodes (ForestModel.cxx:
// every leaf made such a self-loop, whatever a file holds) and of the leaf distributions
// (padded for SSE), so this layout, which files and the trainer use, stays as it is.

#include "forest/FeatureQuantiser.h"

#include "common/Progress.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sparsevr
{
namespace forest
{

struct FlatNode
{
  std::uint16_t feature = 0;
  std::uint8_t threshold = 255;
  std::uint8_t leaf = 1;
  std::uint32_t child = 0; // index within the tree; for a leaf, itself
};
static_assert(sizeof(FlatNode) == 8, "FlatNode must stay 8 bytes");

struct ForestParameters
{
  // Number of trees; 0 = automatic: grow in batches of `batchTrees` until, over one batch, the
  // out-of-bag accuracy improves by less than `oobTolerance` AND the probe voxels (unlabeled
  // voxels spread over the volume, SeedSet::probeRows) that enter or leave any class number less
  // than `probeTolerance` of that class's probes (at most `maxTrees`). On the benchmark's data (20k and 168k seeds, 75
  // features) the OOB rule alone stopped at 70 and 60 trees, within 0.11 and 0.07 points of 100
  // trees' held-out accuracy. The probe rule is there because strokes are interior voxels: their
  // OOB accuracy is often 1 after 10 trees while the voxels between strokes still flip (a
  // NoisySpiral at 48^3 scored Dice 0.28 with the 20 trees the OOB rule alone chose, 0.78 with 100).
  int numberOfTrees = 100;
  int maxDepth = 0;          // 0 = unlimited
  int minSamplesLeaf = 1;    // distinct in-bag seeds per leaf
  int featuresPerSplit = 0;  // 0 = floor(sqrt(F)), as scikit-learn's "sqrt"; -1 = mixed (featuresPerSplitOfTree)
  bool balanceClasses = false; // class weights n / (L * n_c)
  std::uint64_t seed = 0;
  int batchTrees = 10;
  int maxTrees = 200;
  double oobTolerance = 0.002;
  double probeTolerance = 0.02;
};

struct ForestModel
{
  FeatureQuantiser quantiser; // feature names and bin edges
  int numberOfClasses = 0;    // classes 0..L-1 here (labels 1..L outside)
  std::vector<std::string> classNames;

  std::vector<FlatNode> nodes;           // all trees, tree t at [treeBegin[t], treeBegin[t+1])
  std::vector<std::uint32_t> treeBegin;  // size trees + 1
  std::vector<std::uint16_t> treeDepth;  // longest root-to-leaf path (edges) per tree
  std::vector<std::uint32_t> leafValue;  // per node: offset in leafValues of its L probabilities
  std::vector<float> leafValues;

  // what training found (saved with the model)
  ForestParameters parameters;
  double oobAccuracy = 0.0;              // NaN when no seed was ever out of bag
  std::vector<double> oobCurve;          // OOB accuracy after each batch (automatic size)
  std::vector<double> probeChangeCurve;  // per batch, the largest relative change of a class's probes
  std::vector<double> importance;        // per feature, mean decrease in impurity, sums to 1
  std::size_t numberOfSeeds = 0;
  std::vector<std::size_t> seedsPerClass;

  int numberOfTrees() const { return this->treeBegin.empty() ? 0 : static_cast<int>(this->treeBegin.size()) - 1; }
  int numberOfFeatures() const { return this->quantiser.numberOfFeatures(); }
  double meanDepth() const;
  std::size_t numberOfLeaves() const;

  /// Throws InputError (naming what is missing or extra) unless `names` are the model's features
  /// in the same order and number.
  void checkFeatures(const std::vector<std::string>& names) const;
};

// Where prediction writes: one array of probabilities per class (may be null to skip), and the
// per-voxel summaries; every pointer may be null. The probabilities, confidence and uncertainty
// go to the float arrays or to the byte arrays (common/ProbabilityBytes.h: round(255 p)), or both;
// the label is the float argmax in either case, taken before any value is rounded.
struct PredictionOutput
{
  std::vector<float*> probability;
  int* label = nullptr;         // most probable class, 1..L
  float* confidence = nullptr;  // its probability
  float* uncertainty = nullptr; // 1 - (p_first - p_second)
  std::vector<std::uint8_t*> probabilityBytes;
  std::uint8_t* confidenceBytes = nullptr;
  std::uint8_t* uncertaintyBytes = nullptr;
};

/**
 * Classifies n voxels whose codes are voxel-major (row v = codes[v * F .. v * F + F)). For each
 * voxel the trees' leaf distributions are summed in tree order and normalised, so the result is
 * the same for any thread count. Ties go to the lower class. Reports progress and stops with
 * Cancelled when asked.
 */
void predict(const ForestModel& model, const std::uint8_t* codes, std::size_t n,
  const PredictionOutput& out, const ProgressRange& progress = ProgressRange(nullptr));

/// Probabilities of one voxel (L values, sum 1): the reference the blocked predictor must match.
std::vector<float> predictOne(const ForestModel& model, const std::uint8_t* row);

} // namespace forest
} // namespace sparsevr
