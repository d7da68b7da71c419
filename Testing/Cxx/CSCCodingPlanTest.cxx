// The coding plan (csc/CodingPlan.h): whole-volume coding when it fits, blocks when it does
// not, a refusal that names the settings that would fit, Pyramid in blocks and slabs, and the
// estimate the filter quotes.

#include "common/Memory.h"
#include "csc/BlockwiseCoding.h"
#include "csc/CodingPlan.h"
#include "csc/SlabCoding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

using namespace sparsevr;
using namespace sparsevr::csc;

namespace
{
CodingRequest requestFor(int side)
{
  CodingRequest r;
  r.parameters = filterDefaults();
  r.whole = Extent::fromDimensions(side, side, side);
  r.piece = r.whole;
  r.inputVoxels = r.whole.count();
  return r;
}

// What the filter computed before the plan existed (vtkHierarchicalCSCFeatures::RequestData):
// the feature arrays of the whole volume, saturating, or the kernel's estimate plus the
// positions and the float copy of the input, whichever is larger.
std::size_t formerWholeBytes(const CodingRequest& r)
{
  HierarchicalCSC csc(r.parameters);
  if (!r.given.empty())
  {
    csc.setDictionaries(r.given);
  }
  const std::size_t outputs = static_cast<std::size_t>(std::max(1, csc.outputsPerLevel()));
  const std::size_t positions = r.appendPosition ? 3 * r.piece.count() * sizeof(float) : 0;
  const std::size_t copy = r.convertsInput ? r.inputVoxels * sizeof(float) : 0;
  const std::size_t features = bytesFor(
    bytesFor(r.whole.count(), static_cast<std::size_t>(std::max(1, r.parameters.levels)) * outputs), sizeof(float));
  return std::max(features, addBytes(addBytes(csc.estimateMemory(r.whole.dims()).total(), positions), copy));
}
} // namespace

TEST(CodingPlan, WholeVolumeWhenItFits)
{
  CodingRequest r = requestFor(48);
  r.availableBytes = std::size_t(64) << 30;
  const CodingPlan plan = planCoding(r);
  EXPECT_EQ(plan.mode, CodingMode::Whole);
  EXPECT_TRUE(plan.error.empty()) << plan.error;
  EXPECT_TRUE(plan.notice.empty()) << plan.notice;
  EXPECT_FALSE(plan.blockwise());
  EXPECT_EQ(plan.estimateBytes(), plan.wholeBytes);
  // an unknown memory (0) is no limit
  r.availableBytes = 0;
  EXPECT_EQ(planCoding(r).mode, CodingMode::Whole);
}

TEST(CodingPlan, BlocksWhenTheWholeVolumeDoesNotFit)
{
  // at 96^3 or 128^3 the smallest block with the third level's halo (62 voxels a side) is as
  // large as the volume; at 256^3 blocks fit in 90% of what whole coding needs
  CodingRequest r = requestFor(256);
  const std::size_t whole = planCoding(r).wholeBytes;
  r.availableBytes = whole / 10 * 9;
  const CodingPlan plan = planCoding(r);
  ASSERT_EQ(plan.mode, CodingMode::Blocks) << plan.error;
  EXPECT_GT(plan.options.maxBlockVoxels, 0u);
  EXPECT_LT(plan.options.maxBlockVoxels, r.piece.count());
  EXPECT_EQ(plan.notice.find("Coding this 256x256x256 volume in "), 0u) << plan.notice;
  EXPECT_NE(plan.notice.find("whole-volume coding would need about " + formatBytes(static_cast<double>(whole))),
    std::string::npos)
    << plan.notice;
  EXPECT_EQ(plan.estimateBytes(), plan.featureBytes);
}

TEST(CodingPlan, UserBlocksAndFoldersAreBlockwiseWithoutNotice)
{
  CodingRequest r = requestFor(48);
  r.blockVoxels = 32768;
  CodingPlan plan = planCoding(r);
  EXPECT_EQ(plan.mode, CodingMode::Blocks);
  EXPECT_EQ(plan.options.maxBlockVoxels, 32768u);
  EXPECT_TRUE(plan.notice.empty()) << plan.notice;

  r.blockVoxels = 0;
  r.featureFolder = "features";
  r.folderFreeBytes = 1024;
  plan = planCoding(r);
  EXPECT_EQ(plan.mode, CodingMode::Refused);
  EXPECT_EQ(plan.error.find(std::string("The FeatureFolder 'features' has ") + formatBytes(1024.0) + " free but the feature arrays need"), 0u)
    << plan.error;
}

TEST(CodingPlan, RefusedNamesTheSettingsThatFit)
{
  CodingRequest r = requestFor(256);
  // 70% of whole coding: the feature arrays and level inputs leave no room for a block of the
  // defaults, fewer atoms do
  r.availableBytes = planCoding(r).wholeBytes / 10 * 7;
  const CodingPlan plan = planCoding(r);
  ASSERT_EQ(plan.mode, CodingMode::Refused);
  EXPECT_EQ(plan.error.find("Hierarchical CSC Features needs about "), 0u) << plan.error;
  EXPECT_NE(plan.error.find("of this 256x256x256 volume and more to code its smallest block"), std::string::npos)
    << plan.error;
  EXPECT_NE(plan.error.find(" Settings that would fit: AtomsPerLevel "), std::string::npos) << plan.error;
  EXPECT_NE(plan.error.find("set FeatureFolder to a folder with"), std::string::npos) << plan.error;
  // the settings named do fit: planned with them, the volume is coded in blocks
  const std::size_t at = plan.error.find("AtomsPerLevel ") + 14;
  r.parameters.atoms = std::stoi(plan.error.substr(at));
  EXPECT_LT(r.parameters.atoms, filterDefaults().atoms);
  EXPECT_EQ(planCoding(r).mode, CodingMode::Blocks) << planCoding(r).error;
}

// Pyramid codes in blocks (its coarse levels' blocks and halos on their reduced grids, so its
// blocks need less memory than Full's) and in slabs (its coarse levels' share of the coder
// smaller than Full's).
TEST(CodingPlan, PyramidInBlocksAndSlabs)
{
  CodingRequest r = requestFor(48);
  r.parameters.levelResolution = LevelResolution::Pyramid;
  EXPECT_EQ(planCoding(r).mode, CodingMode::Whole);
  r.blockVoxels = 32768;
  const CodingPlan plan = planCoding(r);
  EXPECT_EQ(plan.mode, CodingMode::Blocks) << plan.error;
  EXPECT_TRUE(plan.error.empty()) << plan.error;
  // in slabs over ranks
  r.blockVoxels = 0;
  r.distributed = true;
  r.ranks = 2;
  r.slabs = true;
  const CodingPlan slabs = planCoding(r);
  EXPECT_EQ(slabs.mode, CodingMode::Slabs) << slabs.error;
  EXPECT_TRUE(slabs.error.empty()) << slabs.error;
  {
    const Extent whole = Extent::fromDimensions(256, 256, 256);
    const Extent piece(0, 255, 0, 255, 0, 127);
    HierarchicalParameters full = filterDefaults(), pyramid = filterDefaults();
    pyramid.levelResolution = LevelResolution::Pyramid;
    EXPECT_EQ(slabLevelBytes(pyramid, 0, whole, piece, 2), slabLevelBytes(full, 0, whole, piece, 2));
    EXPECT_LT(slabLevelBytes(pyramid, 1, whole, piece, 2), slabLevelBytes(full, 1, whole, piece, 2) / 4);
  }
  // 256^3 in 8 blocks: level 3's halo is 2 coarse atoms of 8 voxels on the grid reduced twice
  // (16 coarse voxels) instead of 62 voxels, so a block's coding needs less than Full's
  const Extent whole = Extent::fromDimensions(256, 256, 256);
  BlockwiseOptions o;
  o.maxBlockVoxels = whole.count() / 8;
  o.haloFactor = 2.0;
  HierarchicalParameters full = filterDefaults(), pyramid = filterDefaults();
  pyramid.levelResolution = LevelResolution::Pyramid;
  const std::size_t fullBytes = BlockwiseCoding(full, o).blockBytes(whole, whole);
  const std::size_t pyramidBytes = BlockwiseCoding(pyramid, o).blockBytes(whole, whole);
  EXPECT_LT(pyramidBytes, fullBytes / 2);
  EXPECT_EQ(BlockwiseCoding(pyramid, o).halo(2, whole.dims()), (std::array<int, 3>{ 16, 16, 16 }));
  // its first level is Full's: a block of it costs at least what Full's level 1 does
  full.levels = 1;
  full.filterSizes = { 7 };
  EXPECT_GE(pyramidBytes, BlockwiseCoding(full, o).blockBytes(whole, whole));
  // the level inputs: level 1's pair over the piece and its halo at least
  EXPECT_GE(BlockwiseCoding(pyramid, o).inputBytes(whole, whole), 2 * grown(whole, { 14, 14, 14 }).count() * sizeof(float));
}

TEST(CodingPlan, SlabsOnRanksAndRefusedWhenTheShareDoesNotFit)
{
  CodingRequest r = requestFor(48);
  r.distributed = true;
  r.ranks = 2;
  r.slabs = true;
  r.piece = Extent(0, 47, 0, 47, 0, 23);
  r.inputVoxels = r.piece.count();
  EXPECT_EQ(planCoding(r).mode, CodingMode::Slabs);
  r.availableBytes = 1 << 20;
  const CodingPlan plan = planCoding(r);
  EXPECT_EQ(plan.mode, CodingMode::Refused);
  EXPECT_NE(plan.error.find("on rank 0 to code its share of this 48x48x48 volume in slabs over 2 ranks"),
    std::string::npos)
    << plan.error;
  // slabBytes is the share the refusal names, and exactly that much memory codes it
  EXPECT_NE(plan.error.find("needs about " + formatBytes(static_cast<double>(plan.slabBytes))), std::string::npos)
    << plan.error;
  r.availableBytes = plan.slabBytes;
  EXPECT_EQ(planCoding(r).mode, CodingMode::Slabs);
  r.availableBytes = plan.slabBytes - 1;
  EXPECT_EQ(planCoding(r).mode, CodingMode::Refused);
}

TEST(CodingPlan, EstimateIsTheFiltersFormer)
{
  for (int side : { 16, 48, 80 })
  {
    for (bool positions : { false, true })
    {
      for (bool converts : { false, true })
      {
        CodingRequest r = requestFor(side);
        r.appendPosition = positions;
        r.convertsInput = converts;
        r.parameters.boundary = side == 48 ? Boundary::Padded : Boundary::Circular;
        r.parameters.responses = side == 80 ? Responses::RawAndPooled : Responses::Raw;
        EXPECT_EQ(planCoding(r).wholeBytes, formerWholeBytes(r)) << side << " " << positions << " " << converts;
        EXPECT_EQ(planCoding(r).featureBytes,
          static_cast<std::size_t>(r.parameters.levels) * HierarchicalCSC(r.parameters).outputsPerLevel() *
            r.piece.count() * sizeof(float));
      }
    }
  }
}

// With Normalize off the coder takes the values as they are: values near 3e38 gave lambda_max 0
// and a "use a Lambda well below 0" refusal; the plan refuses them naming the range and a remedy
// that the plan itself accepts.
TEST(CodingPlan, UnnormalisedValuesBeyondFloatSumsAreRefusedNamingTheRange)
{
  CodingRequest r = requestFor(16);
  r.parameters.normalize = false;
  r.inputMagnitude = 3e38;
  const CodingPlan refused = planCoding(r);
  EXPECT_EQ(refused.mode, CodingMode::Refused);
  EXPECT_NE(refused.error.find("reach 3e+38"), std::string::npos) << refused.error;
  EXPECT_NE(refused.error.find("Turn Normalize on"), std::string::npos) << refused.error;
  EXPECT_NE(refused.error.find("16x16x16"), std::string::npos) << refused.error;
  // the factor it proposes brings the values into range
  const std::string key = "multiply them by ";
  const std::size_t at = refused.error.find(key);
  ASSERT_NE(at, std::string::npos) << refused.error;
  const double factor = std::stod(refused.error.substr(at + key.size()));
  r.inputMagnitude = 3e38 * factor;
  EXPECT_EQ(planCoding(r).mode, CodingMode::Whole) << planCoding(r).error;
  // Normalize on standardises the values first (in double), whatever their range
  r.parameters.normalize = true;
  r.inputMagnitude = 3e38;
  EXPECT_EQ(planCoding(r).mode, CodingMode::Whole);
  // ordinary values with Normalize off are coded
  r.parameters.normalize = false;
  r.inputMagnitude = 255.0;
  EXPECT_EQ(planCoding(r).mode, CodingMode::Whole);
}
