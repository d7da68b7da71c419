#pragma once
// Random-forest training on quantised seeds (Breiman 2001, with scikit-learn's choices where the
// user may compare: bootstrap of n draws, a number of features per split (featuresPerSplitOfTree), Gini, leaves that
// hold class distributions, "balanced" class weights n / (L n_c), mean decrease in impurity).
//
// Split search is a histogram pass per candidate feature over the node's seeds (codes are bytes,
// so a node costs O(seeds + touched bins) per feature instead of a sort). Each tree draws from
// its own random streams, (seed, 2t) for the bootstrap and (seed, 2t + 1) for feature choice;
// trees are trained in parallel but each by one thread, and out-of-bag votes are summed in tree
// order, so the model is bit-identical for any thread count.

#include "forest/ForestModel.h"

#include "common/Extent.h"
#include "common/Progress.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sparsevr
{
namespace forest
{

constexpr int MaxClasses = 255;
/// Unlabeled voxels an automatic forest size watches (SeedSet::probeRows); a fixed size uses none.
constexpr std::size_t MaxProbes = 4096;

// Seeds gathered from a volume's codes: feature-major codes (codes[f * n + i]), classes 0..L-1.
struct SeedSet
{
  std::size_t n = 0;
  int numberOfFeatures = 0;
  int numberOfClasses = 0; // L = the largest label seen
  std::vector<std::uint8_t> codes;
  std::vector<std::uint8_t> labels;     // class index 0..L-1
  std::vector<std::size_t> voxels;      // voxel index of each seed
  std::vector<std::size_t> perClass;    // seeds of classes 1..L (entry c-1)
  // Unlabeled voxels the automatic forest size watches (voxel-major codes, probeCount rows):
  // seeds are interior voxels and usually all separable, so their out-of-bag accuracy reaches
  // 1 after a few trees while the classes of the voxels between strokes still change.
  std::size_t probeCount = 0;
  std::vector<std::uint8_t> probeRows;
};

/**
 * Collects the labeled voxels (seed label 1..L; 0 = not labeled) with their codes from the
 * voxel-major code matrix. Throws InputError when no voxel is labeled, a label is negative or
 * above MaxClasses, or fewer than two classes have seeds. Classes of 1..L without seeds are
 * allowed (their probability is 0 everywhere); see SeedSet::perClass. Also draws up to maxProbes
 * unlabeled voxels, evenly spread, for the automatic forest size (SeedSet::probeRows).
 */
SeedSet gatherSeeds(const std::uint8_t* volumeCodes, std::size_t numberOfVoxels,
  int numberOfFeatures, const int* seedLabels, std::size_t maxProbes = MaxProbes);

/// gatherSeeds of labels laid out over `layout` (numberOfVoxels = layout.count()) whose every
/// labeled voxel lies inside `labeledBox`, the rest being 0: only the box is read, for the same
/// SeedSet. The Seed Editor knows the box its strokes changed: at 256^3 a slice stroke's box is
/// one slice of the 16.8 M voxels the whole scan read (and faulted in) after every stroke.
SeedSet gatherSeedsInBox(const std::uint8_t* volumeCodes, const Extent& layout, const Extent& labeledBox,
  int numberOfFeatures, const int* seedLabels, std::size_t maxProbes = MaxProbes);

/// The seeds of a label volume without their codes: voxels (ascending), labels, per-class
/// counts and n; codes and probes empty. Throws the InputErrors gatherSeeds throws.
SeedSet seedVoxels(const int* seedLabels, std::size_t numberOfVoxels, int numberOfFeatures);

/// The unlabeled voxels gatherSeeds draws as probes (up to maxProbes, evenly spread over the
/// unlabeled voxels in voxel order), from the ascending seed voxel indices.
std::vector<std::size_t> probeVoxels(const std::vector<std::size_t>& sortedSeedVoxels, std::size_t numberOfVoxels,
  std::size_t maxProbes);

/**
 * Features drawn per split in tree `treeIndex`: `featuresPerSplit` when positive (at most F);
 * 0 (the default): floor(sqrt(F)); MixedFeaturesPerSplit (-1) mixes two kinds of trees: even
 * trees draw 2 features per split, odd trees a quarter of them (at least 2).
 *
 * Why the mix exists: strokes are interior voxels that the filter bank's features separate
 * perfectly, so greedy trees on bank + CSC features use almost only the bank's (89% of the
 * importance on BallsAndRods), while CSC's shape features separate the seeds less well but the
 * rest of the volume better. Trees drawing 2 features use every family; trees drawing F/4 keep
 * the greedy choice. Measured on the default pipeline's 125 features (bank, CSC raw and pooled,
 * position), 100 trees, 48 synthetic cases (8 scenes x noise 0.25 / 0.4 / 0.6 x 2 scene and
 * stroke seeds, 64^3) and em-membranes and flair-lesion (Testing/Benchmarks/ForestFeatureDraw.py):
 * mean Dice 0.7265 against 0.7187 with floor(sqrt(F)); per scene the mix against sqrt: BallsAndRods
 * +0.026, Helix +0.023, Tubes +0.016, Alphabet +0.008, OverlappingAlphabet +0.007, NoisySpiral
 * +0.005, Textures -0.001, Shells -0.019, em-membranes -0.002, flair-lesion +0.012. It is not the
 * default: it helps where structures share their intensity and differ in shape, costs on nested
 * shells, and hurts small feature sets (27 raw
 * CSC responses alone, 48^3, 30 trees: mean Dice over 5 scenes 0.672 against 0.689). Training
 * time is the same (0.99x on 3 cases at 64^3).
 */
constexpr int MixedFeaturesPerSplit = -1;
int featuresPerSplitOfTree(int featuresPerSplit, int numberOfFeatures, int treeIndex);

/**
 * Trains a forest on the seeds. The model keeps `quantiser` (so it can classify any volume with
 * these features) and `classNames` (entry c names class c + 1; may be empty).
 */
ForestModel train(const FeatureQuantiser& quantiser, const SeedSet& seeds,
  const ForestParameters& parameters, const std::vector<std::string>& classNames,
  const ProgressRange& progress = ProgressRange(nullptr));

} // namespace forest
} // namespace sparsevr
