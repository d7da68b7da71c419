// The kernel-level parts of the reliability fixes: memory estimates that never wrap around, voxel
// counts that refuse to overflow, the memory guard's message, unique class names, the names of
// label-like arrays, and forest parameters that are refused instead of clamped.

#include "common/ArrayRoles.h"
#include "common/ClassNames.h"
#include "common/Errors.h"
#include "common/HugePages.h"
#include "common/Memory.h"
#include "csc/HierarchicalCSC.h"
#include "forest/FeatureQuantiser.h"
#include "forest/ForestTrainer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

using namespace sparsevr;

namespace
{
template <typename F>
std::string errorOf(F&& f)
{
  try
  {
    f();
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(Memory, HugePageBuffersAreReusedOnlyWhileAReuseScopeLives)
{
  const std::size_t big = std::size_t(4) << 20;
  // small and large buffers are writable over their whole size and 64-byte aligned
  for (std::size_t bytes : { std::size_t(1), std::size_t(100), big })
  {
    void* p = sparsevr::allocateOnHugePages(bytes);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % 64, 0u);
    std::memset(p, 0xab, bytes);
    sparsevr::releaseHugePages(p);
  }
  EXPECT_EQ(sparsevr::allocateOnHugePages(0), nullptr);
  sparsevr::releaseHugePages(nullptr);
  // without a scope a released mapping is not kept
  sparsevr::releaseHugePages(sparsevr::allocateOnHugePages(big));
  EXPECT_EQ(sparsevr::HugePageReuse::keptBytes(), 0u);
  {
    sparsevr::HugePageReuse outer;
    void* first = sparsevr::allocateOnHugePages(big);
    static_cast<char*>(first)[big - 1] = 7;
    sparsevr::releaseHugePages(first);
    EXPECT_GE(sparsevr::HugePageReuse::keptBytes(), big);
    {
      sparsevr::HugePageReuse inner; // nested scopes: only the last one's end unmaps
    }
    EXPECT_GE(sparsevr::HugePageReuse::keptBytes(), big);
    // a buffer of nearly the same size gets the kept mapping
    void* again = sparsevr::allocateOnHugePages(big - 1000);
    EXPECT_EQ(again, first);
    EXPECT_EQ(static_cast<char*>(again)[big - 1], 7); // the same pages, not a fresh mapping
    EXPECT_EQ(sparsevr::HugePageReuse::keptBytes(), 0u);
    sparsevr::releaseHugePages(again);
    EXPECT_GE(sparsevr::HugePageReuse::keptBytes(), big);
    // one that no kept mapping fits gets a new mapping, and what was kept is unmapped
    void* twice = sparsevr::allocateOnHugePages(2 * big);
    EXPECT_EQ(sparsevr::HugePageReuse::keptBytes(), 0u);
    sparsevr::releaseHugePages(twice);
    EXPECT_GE(sparsevr::HugePageReuse::keptBytes(), 2 * big);
  }
  EXPECT_EQ(sparsevr::HugePageReuse::keptBytes(), 0u);
}

TEST(Memory, ZeroedHugePageBuffersAreZeroAndLeaveTheKeptMappingsAlone)
{
  const std::size_t big = std::size_t(4) << 20;
  auto allZero = [](const void* p, std::size_t bytes) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < bytes; ++i)
    {
      if (c[i] != 0)
      {
        return false;
      }
    }
    return true;
  };
  // heap-sized and mapped buffers, fresh
  for (std::size_t bytes : { std::size_t(100), big })
  {
    void* p = sparsevr::allocateZeroedOnHugePages(bytes);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % 64, 0u);
    EXPECT_TRUE(allZero(p, bytes));
    std::memset(p, 0xab, bytes);
    sparsevr::releaseHugePages(p);
  }
  EXPECT_EQ(sparsevr::allocateZeroedOnHugePages(0), nullptr);
  // inside a reuse scope a zeroed buffer neither takes a kept mapping (whose old values would
  // show, and which a stream keeps for its next slab) nor is kept itself
  sparsevr::HugePageReuse scope;
  void* first = sparsevr::allocateOnHugePages(big);
  std::memset(first, 0xab, big);
  sparsevr::releaseHugePages(first);
  const std::size_t kept = sparsevr::HugePageReuse::keptBytes();
  EXPECT_GE(kept, big);
  void* zeroed = sparsevr::allocateZeroedOnHugePages(big);
  EXPECT_NE(zeroed, first);
  EXPECT_TRUE(allZero(zeroed, big));
  EXPECT_EQ(sparsevr::HugePageReuse::keptBytes(), kept);
  std::memset(zeroed, 0xab, big);
  sparsevr::releaseHugePages(zeroed);
  EXPECT_EQ(sparsevr::HugePageReuse::keptBytes(), kept);
  // and the kept one still serves the next reusable buffer
  void* again = sparsevr::allocateOnHugePages(big);
  EXPECT_EQ(again, first);
  sparsevr::releaseHugePages(again);
}

TEST(Memory, EstimatesSaturateInsteadOfWrapping)
{
  const std::size_t big = std::numeric_limits<std::size_t>::max() / 2;
  EXPECT_EQ(bytesFor(big, 4), std::numeric_limits<std::size_t>::max());
  EXPECT_EQ(bytesFor(1000, 8), 8000u);
  EXPECT_EQ(addBytes(big + 10, big), std::numeric_limits<std::size_t>::max());
}

TEST(Memory, VoxelCountsRefuseEmptyAxesAndOverflow)
{
  EXPECT_EQ(checkedVoxelCount(4000, 4000, 4000, "v"), 64000000000u);
  EXPECT_NE(errorOf([] { checkedVoxelCount(0, 8, 8, "The volume"); }).find("every axis needs at least one voxel"),
    std::string::npos);
  EXPECT_NE(errorOf([] { checkedVoxelCount(2147483647, 2147483647, 2147483647, "The volume"); })
              .find("more than a voxel index can count"),
    std::string::npos);
}

TEST(Memory, GuardRefusesWithTheEstimateAndWhatIsAvailable)
{
  setenv("SPARSEVR_MEMORY_LIMIT", "1M", 1);
  EXPECT_EQ(availableMemoryBytes(), 1024u * 1024u);
  // memory about to be freed does not raise the environment's limit ...
  EXPECT_EQ(availableMemoryBytes(std::size_t(1) << 30), 1024u * 1024u);
  const std::string m = errorOf([] { requireMemory(3u << 20, "A filter", "what for", "Do less."); });
  EXPECT_EQ(m, "A filter needs about 3.00 MiB (what for) but only 1.00 MiB of memory is available. Do less.");
  EXPECT_EQ(errorOf([] { requireMemory(512u << 10, "A filter", "", ""); }), "");
  const std::string huge =
    errorOf([] { requireMemory(std::numeric_limits<std::size_t>::max(), "A filter", "", ""); });
  EXPECT_NE(huge.find("needs more than 16 EiB"), std::string::npos) << huge;
  unsetenv("SPARSEVR_MEMORY_LIMIT");
}

// SPARSEVR_MEMORY_LIMIT as documented: bytes, or a number with K, M, G or T (powers of 1024),
// spaces allowed before the unit; what is not a size is named in a warning, once, and ignored.
TEST(Memory, LimitParsesUnitsAndNamesWhatItCannotRead)
{
  std::string problem;
  EXPECT_EQ(parseMemoryLimit("1T", problem), std::size_t(1) << 40);
  EXPECT_EQ(problem, "");
  EXPECT_EQ(parseMemoryLimit("2 G", problem), std::size_t(2) << 30);
  EXPECT_EQ(parseMemoryLimit("1.5G", problem), std::size_t(3) << 29);
  EXPECT_EQ(parseMemoryLimit("512M", problem), std::size_t(512) << 20);
  EXPECT_EQ(parseMemoryLimit("64k", problem), std::size_t(64) << 10);
  EXPECT_EQ(parseMemoryLimit("2GiB", problem), std::size_t(2) << 30);
  EXPECT_EQ(parseMemoryLimit("3 MB", problem), std::size_t(3) << 20);
  EXPECT_EQ(parseMemoryLimit("2000000", problem), 2000000u);
  EXPECT_EQ(parseMemoryLimit(" 100 B ", problem), 100u);
  EXPECT_EQ(problem, "");
  for (const char* bad : { "abc", "-5", "0", "5X", "1.5 GG", "inf", "nan", "1e999", "0.4" })
  {
    problem.clear();
    EXPECT_EQ(parseMemoryLimit(bad, problem), 0u) << bad;
    EXPECT_NE(problem, "") << bad;
  }
  EXPECT_EQ((parseMemoryLimit("abc", problem), problem), "it is not a number");
  EXPECT_EQ((parseMemoryLimit("-5", problem), problem), "a limit must be at least 1 byte");
  EXPECT_EQ((parseMemoryLimit("0", problem), problem), "a limit must be at least 1 byte");
  EXPECT_EQ((parseMemoryLimit("5X", problem), problem), "'X' is not a unit (K, M, G or T)");

  // the environment: "1T" limits nothing a test allocates, "abc" is ignored with one warning
  setenv("SPARSEVR_MEMORY_LIMIT", "2 G", 1);
  EXPECT_LE(availableMemoryBytes(), std::size_t(2) << 30);
  EXPECT_GT(availableMemoryBytes(), std::size_t(1) << 20);
  setenv("SPARSEVR_MEMORY_LIMIT", "abc", 1);
  testing::internal::CaptureStderr();
  const std::size_t ignored = availableMemoryBytes();
  availableMemoryBytes();
  const std::string warned = testing::internal::GetCapturedStderr();
  unsetenv("SPARSEVR_MEMORY_LIMIT");
  // the system's available memory moves between two reads (other processes, the page cache), so the
  // ignored limit must give the unlimited figure within what moves in a moment, not to the byte
  const std::size_t unlimited = availableMemoryBytes();
  const std::size_t moved = ignored > unlimited ? ignored - unlimited : unlimited - ignored;
  EXPECT_LT(moved, std::size_t(256) << 20) << ignored << " with the ignored limit, " << unlimited << " without";
  // ... but counts as available beside the system's MemAvailable
  const std::size_t freed = availableMemoryBytes(std::size_t(1) << 30) - availableMemoryBytes();
  EXPECT_GT(freed, std::size_t(768) << 20);
  EXPECT_LT(freed, std::size_t(1280) << 20);
  EXPECT_EQ(warned,
    "SparseVR warning: SPARSEVR_MEMORY_LIMIT=\"abc\" is ignored: it is not a number. Give bytes, or a number "
    "with K, M, G or T (powers of 1024), e.g. 512M, 1.5G or \"2 T\".\n");
}

TEST(ClassNames, RepeatedAndMissingNamesBecomeUnique)
{
  EXPECT_EQ(uniqueClassNames({ "bg", "same", "same" }, 3), (std::vector<std::string>{ "bg", "same", "same_3" }));
  EXPECT_EQ(uniqueClassNames({ "a", "", " " }, 4), (std::vector<std::string>{ "a", "class2", "class3", "class4" }));
  // a repeat whose suffixed name is taken too
  EXPECT_EQ(uniqueClassNames({ "x", "x_3", "x" }, 3), (std::vector<std::string>{ "x", "x_3", "x_3_1" }));
  EXPECT_EQ(renamedClassesNotice({ "bg", "same", "same" }, uniqueClassNames({ "bg", "same", "same" }, 3)),
    "LabelNames gives two classes the same name, so that no class is lost: class 3 'same' is called 'same_3' in "
    "the output. Give every class its own name to choose the names yourself.");
  EXPECT_EQ(renamedClassesNotice({ "a", "b" }, uniqueClassNames({ "a", "b" }, 2)), "");
}

TEST(ArrayRoles, LabelSeedTruthAndClassifierArraysAreAnswers)
{
  for (const char* name : { "Label", "TrueLabel", "labels", "Seeds", "Scribble", "Probability_rods", "Uncertainty",
         "Confidence", "LabelNames", "vtkGhostType", "GroundTruth" })
  {
    EXPECT_TRUE(isAnswerArrayName(name)) << name;
  }
  for (const char* name : { "Intensity", "ImageScalars", "Density", "CSC_L1_00", "Tzeng11_Intensity" })
  {
    EXPECT_FALSE(isAnswerArrayName(name)) << name;
  }
}

TEST(ForestParameters, OutOfDomainValuesAndUnsplittableLeavesAreRefused)
{
  const std::size_t n = 400;
  std::vector<float> x(n);
  std::vector<int> seeds(n, 0);
  for (std::size_t v = 0; v < n; ++v)
  {
    x[v] = static_cast<float>(v);
    if (v % 20 == 0)
    {
      seeds[v] = v < n / 2 ? 1 : 2; // 20 seeds
    }
  }
  std::vector<forest::FeatureColumn> columns(1);
  columns[0].f32 = x.data();
  const auto quantiser = forest::FeatureQuantiser::fit(columns, { "x" }, n);
  std::vector<std::uint8_t> codes(n);
  quantiser.encode(columns, 0, n, codes.data());
  const forest::SeedSet s = forest::gatherSeeds(codes.data(), n, 1, seeds.data());
  auto trainWith = [&](forest::ForestParameters p) {
    return errorOf([&] { forest::train(quantiser, s, p, { "a", "b" }); });
  };
  forest::ForestParameters p;
  p.numberOfTrees = -5;
  EXPECT_EQ(trainWith(p), "NumberOfTrees must be 0 (automatic) or a positive number of trees; got -5.");
  p = forest::ForestParameters();
  p.minSamplesLeaf = 0;
  EXPECT_EQ(trainWith(p), "MinSamplesLeaf must be at least 1; got 0.");
  p = forest::ForestParameters();
  p.maxDepth = -1;
  EXPECT_NE(trainWith(p).find("MaxDepth must be 0 (unlimited) or positive; got -1."), std::string::npos);
  p = forest::ForestParameters();
  p.featuresPerSplit = -2;
  EXPECT_NE(trainWith(p).find("FeaturesPerSplit must be 0"), std::string::npos);
  p = forest::ForestParameters();
  p.minSamplesLeaf = 100000;
  const std::string leaf = trainWith(p);
  EXPECT_NE(leaf.find("MinSamplesLeaf 100000 is more than half of the 20 seed voxels"), std::string::npos) << leaf;
  EXPECT_NE(leaf.find("Use MinSamplesLeaf 5 or less"), std::string::npos) << leaf;
  // the advice works: the trees split
  p.minSamplesLeaf = 5;
  p.numberOfTrees = 5;
  const forest::ForestModel model = forest::train(quantiser, s, p, { "a", "b" });
  EXPECT_GT(model.meanDepth(), 0.0);
}

TEST(CSCValidation, AtomAdviceLeadsToASettingThatPasses)
{
  csc::HierarchicalParameters p;
  p.levels = 1;
  p.filterSizes = { 5 };
  p.atoms = 500;
  const std::string many = errorOf([&] { csc::HierarchicalCSC(p).validate({ 16, 16, 16 }); });
  EXPECT_NE(many.find("500 atoms per level are more than the 125 voxels of an atom at level 1 (5x5x5)"),
    std::string::npos) << many;
  p.atoms = 125;
  EXPECT_EQ(errorOf([&] { csc::HierarchicalCSC(p).validate({ 16, 16, 16 }); }), "");

  p.filterSizes = { 3 };
  p.atoms = 24;
  const std::string tiny = errorOf([&] { csc::HierarchicalCSC(p).validate({ 4, 4, 1 }); });
  EXPECT_NE(tiny.find("use AtomsPerLevel 9 or less"), std::string::npos) << tiny;
  p.atoms = 9;
  EXPECT_EQ(errorOf([&] { csc::HierarchicalCSC(p).validate({ 4, 4, 1 }); }), "");

  const std::string single = errorOf([&] { csc::HierarchicalCSC(p).validate({ 1, 1, 1 }); });
  EXPECT_NE(single.find("The volume has a single voxel"), std::string::npos) << single;
  EXPECT_EQ(single.find("AtomsPerLevel"), std::string::npos) << single;

  p.levels = 0;
  p.filterSizes = {};
  EXPECT_EQ(errorOf([&] { csc::HierarchicalCSC(p).validate({ 8, 8, 8 }); }),
    "Levels must be at least 1 (the paper uses 3); got 0.");
}
