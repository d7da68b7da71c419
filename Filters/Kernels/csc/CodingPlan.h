#pragma once
// How the Hierarchical CSC Features filter codes a volume: whole (HierarchicalCSC), in blocks
// with halos or in MPI slabs (BlockwiseCoding), or not at all, with what it tells the user.
// One place decides it from the volume, the settings and the memory, so that the estimate, the
// notice and the settings named in a refusal come from one fit test.

#include "common/Extent.h"
#include "csc/BlockwiseCoding.h"
#include "csc/Dictionary.h"
#include "csc/HierarchicalCSC.h"

#include <cstddef>
#include <string>
#include <vector>

namespace sparsevr
{
namespace csc
{

struct CodingRequest
{
  HierarchicalParameters parameters;
  // the volume (whole), the box this rank codes (piece) and the voxels of its input
  Extent whole;
  Extent piece;
  std::size_t inputVoxels = 0;
  // the scalars are not float, so a float copy of the input is held
  bool convertsInput = false;
  bool appendPosition = false;
  bool distributed = false;
  int rank = 0;
  int ranks = 1;
  // DistributedCoding Slabs (used on several ranks when blockVoxels is 0)
  bool slabs = false;
  double blockHalo = 1.0;
  // the user's BlockVoxels (0 = chosen from the memory) and FeatureFolder (empty = in memory)
  std::size_t blockVoxels = 0;
  std::string featureFolder;
  // the Dictionary input's levels (empty: learned, on rank 0)
  std::vector<Dictionary> given;
  // bytes of memory available (0 = unknown, no limit) and free in the FeatureFolder (0 = unknown)
  std::size_t availableBytes = 0;
  std::size_t folderFreeBytes = 0;
  // the largest magnitude of the scalars over every rank (0 = not known): with Normalize off the
  // coder works on these values as they are, in single precision
  double inputMagnitude = 0.0;
};

// The largest sum of magnitudes (voxels x largest magnitude) that the coder may take without
// normalising: the transforms add up every voxel of the coding grid, and the atoms' spectra scale
// those sums by up to their L1 norm (at most sqrt(atom voxels) for unit atoms: 172 for 31^3).
// 1e36 leaves that factor and a margin of 2 below float's 3.4e38. With values near 3e38 and
// Normalize off, the coder's lambda_max came out as 0 and the "use a Lambda well below 0"
// refusal followed.
constexpr double MaximumUnnormalisedSum = 1e36;

enum class CodingMode
{
  Whole,
  Blocks,
  Slabs,
  Refused
};

struct CodingPlan
{
  CodingMode mode = CodingMode::Whole;
  // for Blocks and Slabs: the halo, the largest block (0 = the whole piece) and slabs
  BlockwiseOptions options;
  // whole-volume coding's estimate (features, positions, input copy and the kernel's work)
  std::size_t wholeBytes = 0;
  // this rank's feature arrays
  std::size_t featureBytes = 0;
  // Slabs: what this rank needs (its feature arrays, input copy, level inputs and its share of
  // the costliest level's coding), whether or not it fits
  std::size_t slabBytes = 0;
  // a warning to show (blocks chosen because whole coding does not fit), empty when none
  std::string notice;
  // why the volume is not coded and the settings that would fit (mode Refused)
  std::string error;

  bool blockwise() const { return this->mode == CodingMode::Blocks || this->mode == CodingMode::Slabs; }
  // the estimate to quote when the coding runs out of memory
  std::size_t estimateBytes() const { return this->blockwise() ? this->featureBytes : this->wholeBytes; }
};

CodingPlan planCoding(const CodingRequest& request);

} // namespace csc
} // namespace sparsevr
