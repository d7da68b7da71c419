#pragma once
// What training needs from a volume's features, gathered piece by piece: the quantiser's sample
// voxels, the seeds and the probes. Any pieces that together cover the volume (z-slabs of a
// stream, in any order, overlapping or not) give the bins FeatureQuantiser::fit and the SeedSet
// gatherSeeds give on the whole volume's features, bit for bit, while no more than one piece's
// features is ever held: a volume whose features do not fit in memory trains the forest the
// whole volume would.

#include "common/Extent.h"
#include "forest/FeatureQuantiser.h"
#include "forest/ForestTrainer.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sparsevr
{
namespace forest
{

class TrainingSample
{
public:
  /// `seedLabels` over `whole` (x fastest). Throws the InputErrors of gatherSeeds (no seed, one
  /// class, a label out of range) before any feature is read.
  TrainingSample(const int* seedLabels, const Extent& whole, std::vector<std::string> names,
    std::size_t sampleSize = QuantiserSampleSize, std::size_t maxProbes = MaxProbes);

  /// The features of the voxels of `extent` (columns laid out over `extent`, in the order of
  /// the names); voxels already added are skipped. Non-finite values of seeds and probes are
  /// kept, so that seeds() refuses them as encode() does.
  void add(const std::vector<FeatureColumn>& columns, const Extent& extent);

  /// Takes the values of every voxel `earlier` holds that this sample wants: a new stroke
  /// (other seeds, the same features) then needs only the slabs of its new voxels (and, as the
  /// probes move with the seeds, of the probes it does not share).
  void carryOver(const TrainingSample& earlier);

  /// The values this sample holds (each filled voxel's index and features), for another
  /// sample of the same seeds and features to take with addFilled: pieces of the volume
  /// gathered on different ranks complete one sample (DistributedForest's gatherSampleOnRoot).
  std::string filledValues() const;
  /// Takes the values of `filledValues()` of another sample for the voxels still missing here.
  void addFilled(const std::string& values);

  /// True when `extent` holds a voxel still wanted.
  bool wants(const Extent& extent) const;
  /// True when every wanted voxel has been added.
  bool complete() const { return this->Missing == 0; }

  /// The bins fit() makes on the whole volume (requires complete()).
  FeatureQuantiser quantiser() const;
  /// The SeedSet gatherSeeds makes from the whole volume's codes (requires complete()).
  SeedSet seeds(const FeatureQuantiser& quantiser) const;

  const SeedSet& seedVoxels() const { return this->Seeds; }
  std::size_t wantedVoxels() const { return this->Wanted.size(); }
  std::size_t missingVoxels() const { return this->Missing; }

private:
  Extent Whole;
  std::vector<std::string> Names;
  SeedSet Seeds;                      // voxels and labels, no codes yet
  std::vector<std::size_t> Probes;    // ascending voxel indices
  std::vector<std::size_t> Samples;   // the quantiser's sample voxels, in sample order
  std::vector<std::size_t> Wanted;    // all of the above, ascending, once each
  std::vector<double> Values;         // F per wanted voxel
  std::vector<std::uint8_t> Filled;   // per wanted voxel
  std::size_t Missing = 0;

  std::size_t slotOf(std::size_t voxel) const; // index in Wanted (the voxel must be wanted)
};

} // namespace forest
} // namespace sparsevr
