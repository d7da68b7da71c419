#pragma once
// How much of a volume a forest trained on the seeds leaves uncertain: the share of a stratified
// sample of voxels whose most probable class gets less than `confidence` of the trees' votes.
// Auto uses it before coding (csc/FamilyChoice.h): where a forest on the features the volume
// already carries (e.g. the filter bank) is sure of nearly every voxel, what is left are the
// structures' boundaries, which a forest on interior strokes places by the features' thresholds,
// and CSC's features change little there (measured on 16 synthetic cases and 2 volumes, below).
// Unlike validation across stroke slices it looks at the voxels between the strokes, where CSC's
// features make their difference.

#include "common/Progress.h"
#include "forest/FeatureQuantiser.h"
#include "forest/ForestModel.h"

#include <cstddef>
#include <vector>

namespace sparsevr
{
namespace forest
{

struct VolumeCertaintyOptions
{
  double confidence = 0.6;         // a voxel is uncertain below this probability of its class
  std::size_t sampleSize = 65536;  // voxels sampled (stratified, FeatureQuantiser::sampleVoxel)
  ForestParameters forest;         // trees etc. of the forest trained on every seed
};

struct VolumeCertainty
{
  double uncertainShare = -1.0; // of the sampled voxels; < 0: not measured (fewer than 2 classes)
  std::size_t sampled = 0;
};

/// `columns` hold every voxel of the volume (numberOfVoxels each); `seedVoxels` and `seedLabels`
/// (1..L) are the seeds. Seeds are not excluded from the sample (a few of 65536 voxels).
VolumeCertainty measureVolumeCertainty(const std::vector<FeatureColumn>& columns, std::size_t numberOfVoxels,
  const std::vector<std::size_t>& seedVoxels, const std::vector<int>& seedLabels,
  const VolumeCertaintyOptions& options, const ProgressRange& progress);

} // namespace forest
} // namespace sparsevr
