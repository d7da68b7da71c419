#pragma once
// The forest on a volume split over ranks, with the result of one process: every rank holds a
// piece of the features and seeds; the quantiser's bins come from the whole volume's sample, the
// seeds (each voxel counted once, PieceLayout's owner) and the probe voxels are gathered on rank
// 0, which trains the one forest, and the model is broadcast so that every rank predicts its
// own piece. All functions are collectives; "voxel index" is always the index in the whole
// volume (x fastest), as one process numbers them. Errors are thrown as InputError on every
// rank alike (see Communicator::raiseIfAny), so no rank is left waiting.

#include "common/Communicator.h"
#include "common/PieceLayout.h"
#include "forest/FeatureQuantiser.h"
#include "forest/ForestModel.h"
#include "forest/ForestTrainer.h"
#include "forest/TrainingSample.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sparsevr
{
namespace forest
{

/// FeatureQuantiser::fit over the whole volume: the same sample voxels (sampleVoxel over the
/// whole extent's voxel count), each read on the rank that owns it; `columns` are laid out over
/// `dataExtent`. Every rank gets identical bins.
FeatureQuantiser fitAcrossRanks(const std::vector<FeatureColumn>& columns, const std::vector<std::string>& names,
  const Extent& dataExtent, const PieceLayout& layout, Communicator& comm, std::size_t sampleSize = QuantiserSampleSize);

/// gatherSeeds over the whole volume: `codes` (voxel-major, F per voxel) and `seedLabels` are
/// laid out over `dataExtent`. Rank 0 gets the SeedSet one process would (seeds in voxel order,
/// the same probes); the other ranks get its counts (n, numberOfClasses, perClass) only.
SeedSet gatherSeedsAcrossRanks(const std::uint8_t* codes, const int* seedLabels, const Extent& dataExtent,
  const PieceLayout& layout, int numberOfFeatures, Communicator& comm, std::size_t maxProbes = MaxProbes);

/// A training sample filled piece by piece on every rank (each rank's slabs of its own piece,
/// the same seeds and features everywhere) completed on `root` with the values the other
/// ranks hold: root's sample then gives the bins and seeds of the whole volume (TrainingSample),
/// the other ranks' samples are unchanged. Where pieces overlap, the lowest rank's value is kept
/// (the ranks' features are identical there).
void gatherSampleOnRoot(TrainingSample& sample, Communicator& comm, int root = 0);

/// `model` of `root` on every rank, complete (also what the model file does not keep).
void broadcastModel(ForestModel& model, Communicator& comm, int root = 0);

} // namespace forest
} // namespace sparsevr
