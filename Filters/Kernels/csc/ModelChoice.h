#pragma once
// Auto model size for hierarchical CSC: the levels, atoms per level and filter sizes a volume
// needs, chosen from the volume alone before any whole-volume coding (the forest picks its own
// size from the seeds). Why these rules:
// - filter sizes follow the scale of the structures: the autocorrelation of the standardised
//   volume along its axes, relative to its value at lag 1 (white noise only adds to lag 0),
//   falls below 10% at about the extent of the largest structures. The last level's atoms span
//   four times that lag, so that they see a structure with as much context again (at most 31,
//   the paper's largest, and half the shortest axis); each level below halves them, as the
//   paper's 7, 15, 31, while they stay 5 voxels or more: at most 3 levels, fewer for small
//   structures and one for noise without structure.
// - atoms: a probe learns `probeAtoms` atoms of level 1's size on the most varied 32^3 block of
//   the volume (12 iterations, the caller's lambda and blackout); atoms that code little more
//   than residual noise keep maps of little energy. AtomsPerLevel is the number of probe atoms
//   with at least half an equal share (0.5 / probeAtoms) of the code energy, rounded up to an
//   even number in [4, probeAtoms].
// On the evaluation's scenes at 64^3 this gives 3 levels of 10-14 atoms where the 3 x 24 default
// spends twice the time for about the same Dice (README, "Speed against accuracy").

#include "common/Extent.h"
#include "common/Progress.h"
#include "csc/HierarchicalCSC.h"

#include <string>
#include <vector>

namespace sparsevr
{
namespace csc
{

struct ModelChoiceOptions
{
  int probeAtoms = 16;
  int probeIterations = 12;
  int maxLevels = 3;
};

struct ModelChoice
{
  HierarchicalParameters parameters; // the caller's with levels, atoms and filterSizes chosen
  int lagTenth = 0; // lag (voxels) where the correlation falls below a tenth of its lag-1
                    // value (the longest lag measured when it never does)
  std::vector<double> correlation;   // relative correlation at lags 1, 2, ...
  std::vector<double> probeEnergyShares; // probe atoms' shares of the code energy, descending
  std::vector<std::string> reasons;  // one sentence per choice, for the user
};

// Throws InputError for a constant or non-finite volume, Cancelled on abort.
ModelChoice chooseModel(const float* data, const Extent& extent, const HierarchicalParameters& base,
  const ModelChoiceOptions& options, const ProgressRange& progress);

} // namespace csc
} // namespace sparsevr
