#include "csc/CodingPlan.h"

#include "common/Memory.h"
#include "csc/SlabCoding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace sparsevr
{
namespace csc
{

namespace
{
std::string dimsText(const Extent& e)
{
  return std::to_string(e.dim(0)) + "x" + std::to_string(e.dim(1)) + "x" + std::to_string(e.dim(2));
}

// feature arrays per level: the raw and/or pooled responses of every atom
std::size_t outputsOf(const HierarchicalParameters& t)
{
  return static_cast<std::size_t>(std::max(1, HierarchicalCSC(t).outputsPerLevel()));
}

std::size_t featureBytesOf(const HierarchicalParameters& t, std::size_t voxels)
{
  return static_cast<std::size_t>(t.levels) * outputsOf(t) * voxels * sizeof(float);
}

class Planner
{
public:
  // Normalize off on values whose sums a float cannot hold: refused naming the range
  std::string rangeError() const
  {
    const double voxels = static_cast<double>(this->R.whole.count());
    const double magnitude = this->R.inputMagnitude;
    if (this->R.parameters.normalize || !(magnitude * voxels > MaximumUnnormalisedSum))
    {
      return std::string();
    }
    std::ostringstream msg;
    msg.precision(3);
    msg << "With Normalize off, CSC codes the scalars as they are, in single precision, and they reach "
        << magnitude << " over the " << dimsText(this->R.whole)
        << " volume: its Fourier sums (up to voxels x largest magnitude = " << magnitude * voxels
        << ") would overflow. Turn Normalize on (the default), or scale the scalars so that their "
           "largest magnitude stays below "
        << MaximumUnnormalisedSum / voxels << " (e.g. multiply them by " << std::pow(10.0, std::floor(std::log10(MaximumUnnormalisedSum / voxels / magnitude)))
        << " with the Calculator).";
    return msg.str();
  }

  explicit Planner(const CodingRequest& r)
    : R(r)
    , N(r.piece.count())
    , Positions(r.appendPosition ? 3 * r.piece.count() * sizeof(float) : 0)
    , Copy(r.convertsInput ? r.inputVoxels * sizeof(float) : 0)
    , OnDisk(!r.featureFolder.empty())
  {
  }

  CodingPlan plan()
  {
    const HierarchicalParameters& p = this->R.parameters;
    const std::size_t available = this->R.availableBytes;
    CodingPlan plan;
    plan.error = this->rangeError();
    if (!plan.error.empty())
    {
      plan.mode = CodingMode::Refused;
      return plan;
    }
    plan.featureBytes = featureBytesOf(p, this->N);
    HierarchicalCSC csc(p);
    if (!this->R.given.empty())
    {
      csc.setDictionaries(this->R.given);
    }
    const MemoryEstimate need = csc.estimateMemory(this->R.whole.dims());
    // the feature arrays alone, saturating: the kernel's sum could wrap around for absurd sizes
    const std::size_t featuresOfWhole = bytesFor(
      bytesFor(this->R.whole.count(), static_cast<std::size_t>(std::max(1, p.levels)) * outputsOf(p)), sizeof(float));
    plan.wholeBytes = std::max(featuresOfWhole, addBytes(addBytes(need.total(), this->Positions), this->Copy));
    const bool blockwise = this->R.distributed || this->OnDisk || this->R.blockVoxels > 0 ||
      (available > 0 && plan.wholeBytes > available);
    if (!blockwise)
    {
      return plan;
    }
    plan.options.haloFactor = this->R.blockHalo;
    plan.options.maxBlockVoxels = this->R.blockVoxels;
    plan.options.slabs = this->R.distributed && this->R.slabs && this->R.blockVoxels == 0;
    plan.mode = plan.options.slabs ? CodingMode::Slabs : CodingMode::Blocks;
    if (plan.options.slabs)
    {
      this->planSlabs(plan);
    }
    else
    {
      this->planBlocks(plan);
    }
    if (!plan.error.empty())
    {
      plan.mode = CodingMode::Refused;
      plan.notice.clear();
    }
    return plan;
  }

private:
  // the feature arrays and level inputs of the piece, and the rank's share of the largest
  // level's coding; slabs cannot be made smaller than 1/N of the grid, so a shortfall is an error
  void planSlabs(CodingPlan& plan) const
  {
    const HierarchicalParameters& p = this->R.parameters;
    const std::size_t available = this->R.availableBytes;
    const std::size_t arrays = this->OnDisk ? 0 : plan.featureBytes + this->Positions;
    std::size_t coding = 0;
    for (int m = 0; m < p.levels; ++m)
    {
      coding = std::max(coding, slabLevelBytes(p, m, this->R.whole, this->R.piece, this->R.ranks));
    }
    // the level's dictionary is learned before its slabs are coded
    const std::size_t need = arrays + this->Copy + BlockwiseCoding(p, plan.options).inputBytes(this->R.whole, this->R.piece) +
      std::max(coding, this->learningBytes(p));
    plan.slabBytes = need;
    if (available > 0 && need > available)
    {
      std::ostringstream msg;
      msg << "Hierarchical CSC Features needs about " << formatBytes(static_cast<double>(need)) << " on rank "
          << this->R.rank << " to code its share of this " << dimsText(this->R.whole) << " volume in slabs over "
          << this->R.ranks << " ranks, but only " << formatBytes(static_cast<double>(available))
          << " is available: use more ranks, or DistributedCoding Blocks with a BlockVoxels that fits"
          << (this->OnDisk ? "." : ", or a FeatureFolder for the feature arrays.");
      plan.error = msg.str();
    }
  }

  // the feature arrays, the level inputs, and rank 0's learning on at most LearningVoxels voxels
  // stay; the rest of the memory holds one block's coding
  std::size_t fixedBytes(const HierarchicalParameters& t, const BlockwiseOptions& options) const
  {
    const std::size_t arrays = this->OnDisk ? 0 : featureBytesOf(t, this->N) + this->Positions;
    return arrays + this->Copy + BlockwiseCoding(t, options).inputBytes(this->R.whole, this->R.piece) +
      this->learningBytes(t);
  }

  // rank 0 learns each level's dictionary (unless given) on the whole level input when it has at
  // most learningVoxels voxels, else on a mosaic of about that many: one level of the largest
  // atoms on that grid, its responses included
  std::size_t learningBytes(const HierarchicalParameters& t) const
  {
    if (this->R.rank != 0 || !this->R.given.empty())
    {
      return 0;
    }
    HierarchicalParameters learning = t;
    learning.levels = 1;
    learning.filterSizes = { *std::max_element(t.filterSizes.begin(), t.filterSizes.end()) };
    std::array<int, 3> grid = this->R.whole.dims(); // the level's coding grid, padded as BlockwiseCoding pads it
    if (t.boundary == Boundary::Padded)
    {
      for (int& d : grid)
      {
        d = d > 1 ? d + learning.filterSizes[0] - 1 : d;
      }
    }
    if (static_cast<std::size_t>(grid[0]) * grid[1] * grid[2] > t.learningVoxels)
    {
      const int side = static_cast<int>(std::cbrt(static_cast<double>(t.learningVoxels))) + 1;
      grid = { side, side, side };
    }
    return HierarchicalCSC(learning).estimateMemory(grid).total();
  }

  void planBlocks(CodingPlan& plan) const
  {
    const HierarchicalParameters& p = this->R.parameters;
    const std::size_t available = this->R.availableBytes;
    const Extent& whole = this->R.whole;
    const Extent& piece = this->R.piece;
    const BlockwiseOptions options = plan.options;
    const std::size_t fixed = this->fixedBytes(p, options);
    if (available > 0 && this->R.blockVoxels == 0)
    {
      const BlockwiseCoding coding(p, options);
      const std::size_t budget = available > fixed ? available - fixed : 0;
      const bool oneBlock = coding.blockBytes(whole, piece) <= budget;
      plan.options.maxBlockVoxels = oneBlock ? 0 : coding.blockVoxelsFor(whole, piece, budget);
      if (!oneBlock && plan.options.maxBlockVoxels == 0)
      {
        // one fit test: the settings' fixed bytes leave room for the smallest block
        const std::string fit = settingsThatFit(p, [&](const HierarchicalParameters& t) {
          const std::size_t f = this->fixedBytes(t, options);
          return f < available && BlockwiseCoding(t, options).blockVoxelsFor(whole, piece, available - f) > 0;
        });
        const std::size_t arrays = plan.featureBytes + this->Positions;
        std::ostringstream msg;
        msg << "Hierarchical CSC Features needs about " << formatBytes(static_cast<double>(fixed))
            << " for the feature arrays (" << formatBytes(static_cast<double>(plan.featureBytes))
            << ") and level inputs of this " << dimsText(piece) << " " << (this->R.distributed ? "piece" : "volume")
            << " and more to code its smallest block, but only " << formatBytes(static_cast<double>(available))
            << " is available.";
        if (!fit.empty())
        {
          msg << " Settings that would fit: " << fit << ".";
        }
        else
        {
          msg << " Use a smaller volume (Extract Subset)" << (this->R.distributed ? " or more ranks." : " or several MPI ranks.");
        }
        if (!this->OnDisk && arrays > available / 2)
        {
          msg << " Or keep the feature arrays on disk: set FeatureFolder to a folder with "
              << formatBytes(static_cast<double>(arrays)) << " free.";
        }
        plan.error = msg.str();
        return;
      }
    }
    const std::size_t arrays = plan.featureBytes + this->Positions;
    if (this->OnDisk && this->R.folderFreeBytes > 0 && this->R.folderFreeBytes < arrays)
    {
      plan.error = "The FeatureFolder '" + this->R.featureFolder + "' has " +
        formatBytes(static_cast<double>(this->R.folderFreeBytes)) + " free but the feature arrays need " +
        formatBytes(static_cast<double>(arrays)) + ": give a folder on a larger disk.";
      return;
    }
    if (!this->R.distributed && !this->OnDisk && this->R.blockVoxels == 0)
    {
      std::ostringstream msg;
      msg << "Coding this " << dimsText(whole) << " volume in " << BlockwiseCoding(p, plan.options).planBlocks(piece).size()
          << " blocks (halos of " << this->R.blockHalo << " atom widths): whole-volume coding would need about "
          << formatBytes(static_cast<double>(plan.wholeBytes)) << " but only " << formatBytes(static_cast<double>(available))
          << " is available. Features near the blocks' faces differ slightly from whole-volume coding.";
      plan.notice = msg.str();
    }
  }

  const CodingRequest& R;
  const std::size_t N;
  const std::size_t Positions;
  const std::size_t Copy;
  const bool OnDisk;
};
} // namespace

CodingPlan planCoding(const CodingRequest& request)
{
  return Planner(request).plan();
}

} // namespace csc
} // namespace sparsevr
