// Unit tests of blockwise and distributed CSC coding: halo exchange across ranks (threads here),
// blockwise features against whole-volume coding, the same features on any number of ranks when
// the halos span the volume, one dictionary for all, global errors on every rank.

#include "common/Errors.h"
#include "common/HaloExchange.h"
#include "common/Parallel.h"
#include "csc/BlockwiseCoding.h"
#include "csc/HierarchicalCSC.h"
#include "scenes/SyntheticScenes.h"

#include "CSCTestData.h"
#include "PieceSplit.h"
#include "ThreadCommunicator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <atomic>
#include <mutex>
#include <string>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::csc;

namespace
{
using csctest::Features;
using csctest::meanRelativeDifference;
using csctest::scene;

HierarchicalParameters small()
{
  HierarchicalParameters p;
  p.levels = 2;
  p.atoms = 6;
  p.filterSizes = { 5, 9 };
  p.learningIterations = 6;
  p.codingIterations = 8;
  return p;
}

// largest |a - b| relative to the standard deviation of a, over all features
double relativeDifference(const std::vector<std::vector<float>>& a, const std::vector<std::vector<float>>& b)
{
  double worst = 0.0;
  for (std::size_t f = 0; f < a.size(); ++f)
  {
    double s = 0.0, s2 = 0.0, d = 0.0;
    for (std::size_t i = 0; i < a[f].size(); ++i)
    {
      s += a[f][i];
      s2 += static_cast<double>(a[f][i]) * a[f][i];
      d = std::max(d, static_cast<double>(std::fabs(a[f][i] - b[f][i])));
    }
    const double n = static_cast<double>(a[f].size());
    const double sd = std::sqrt(std::max(1e-30, s2 / n - (s / n) * (s / n)));
    worst = std::max(worst, d / sd);
  }
  return worst;
}

// The features of one process coding `whole` in blocks with the given dictionaries (the blocks'
// count in *blocks).
std::vector<std::vector<float>> codeInBlocks(const HierarchicalParameters& p, const std::vector<float>& v,
  const Extent& whole, const BlockwiseOptions& options, const std::vector<Dictionary>& dictionaries, int* blocks)
{
  SerialCommunicator serial;
  BlockwiseCoding coding(p, options);
  coding.setDictionaries(dictionaries);
  Features got(p.levels * HierarchicalCSC(p).outputsPerLevel(), whole.count());
  coding.run(v.data(), whole, whole, PieceLayout(whole), serial, got.pointers, ProgressRange(nullptr));
  *blocks = coding.blocks();
  return std::move(got.arrays);
}

// The features of every rank's piece, assembled over the whole volume (lowest rank wins); the
// pieces VTK's extent translator gives (`ghost` layers more for the output), or `pieces`.
std::vector<std::vector<float>> codeOnRanks(int ranks, const HierarchicalParameters& p, const std::vector<float>& v,
  const Extent& whole, const BlockwiseOptions& options = BlockwiseOptions(), int ghost = 0,
  const std::vector<Extent>& pieces = std::vector<Extent>())
{
  const int F = p.levels * HierarchicalCSC(p).outputsPerLevel();
  std::vector<std::vector<float>> assembled(static_cast<std::size_t>(F), std::vector<float>(whole.count(), 0.0f));
  std::vector<int> written(whole.count(), -1);
  std::mutex m;
  multirank::runRanks(ranks, [&](Communicator& comm) {
    ScopedThreadCount one(1);
    const Extent piece = pieces.empty() ? multirank::translatorPiece(whole, comm.rank(), ranks)
                                        : pieces[static_cast<std::size_t>(comm.rank())];
    const Extent out = pieces.empty() ? multirank::translatorPiece(whole, comm.rank(), ranks, ghost) : piece;
    const auto local = multirank::cropTo(v, whole, out);
    const PieceLayout layout = PieceLayout::gather(comm, whole, piece);
    Features f(F, out.count());
    BlockwiseCoding coding(p, options);
    coding.run(local.data(), out, out, layout, comm, f.pointers, ProgressRange(nullptr));
    std::lock_guard<std::mutex> lock(m);
    for (int k = out.lo(2); k <= out.hi(2); ++k)
      for (int j = out.lo(1); j <= out.hi(1); ++j)
        for (int i = out.lo(0); i <= out.hi(0); ++i)
        {
          const std::size_t w = whole.index(i, j, k);
          if (written[w] < 0 || written[w] > comm.rank())
          {
            written[w] = comm.rank();
            for (int c = 0; c < F; ++c)
            {
              assembled[static_cast<std::size_t>(c)][w] = f.arrays[static_cast<std::size_t>(c)][out.index(i, j, k)];
            }
          }
        }
  });
  return assembled;
}
} // namespace

// Every entry of every rank's halo box shows the value of the whole-volume voxel it stands for:
// its owner's, through the periodic or mirrored continuation beyond the faces, for halos wider
// than the pieces, on 1 to 5 ranks.
TEST(HaloExchange, EveryHaloEntryShowsItsVoxel)
{
  const Extent whole(0, 12, 0, 9, 0, 16);
  auto value = [&](int i, int j, int k) { return static_cast<float>(whole.index(i, j, k)); };
  const std::array<int, 3> plain = whole.dims();
  const std::array<int, 3> padded{ 16, 14, 24 };
  for (const std::array<int, 3>& periods : { plain, padded })
  {
    for (int ranks : { 1, 2, 3, 5 })
    {
      for (int halo : { 1, 4, 11 })
      {
        std::atomic<int> checked{ 0 };
        multirank::runRanks(ranks, [&](Communicator& comm) {
          const Extent piece = multirank::translatorPiece(whole, comm.rank(), ranks);
          const PieceLayout layout = PieceLayout::gather(comm, whole, piece);
          Extent box = piece;
          for (int a = 0; a < 3; ++a)
          {
            box.e[2 * a] -= halo + a;
            box.e[2 * a + 1] += halo;
          }
          const HaloExchange exchange(layout, piece, box, periods, comm);
          HaloBox mine;
          mine.box = box;
          mine.values.assign(box.count(), -1.0f);
          for (int k = piece.lo(2); k <= piece.hi(2); ++k)
            for (int j = piece.lo(1); j <= piece.hi(1); ++j)
              for (int i = piece.lo(0); i <= piece.hi(0); ++i)
                mine.at(i, j, k) = value(i, j, k);
          exchange.exchange(mine, 3);
          for (int k = box.lo(2); k <= box.hi(2); ++k)
            for (int j = box.lo(1); j <= box.hi(1); ++j)
              for (int i = box.lo(0); i <= box.hi(0); ++i)
              {
                const float expected = value(virtualToWhole(i, whole.lo(0), whole.hi(0), periods[0]),
                  virtualToWhole(j, whole.lo(1), whole.hi(1), periods[1]), virtualToWhole(k, whole.lo(2), whole.hi(2), periods[2]));
                ASSERT_EQ(mine.at(i, j, k), expected) << ranks << " ranks, halo " << halo << ", at " << i << " " << j << " " << k;
              }
          const std::vector<float> all = exchange.gather(mine, whole);
          if (comm.rank() == 0)
          {
            for (std::size_t w = 0; w < whole.count(); ++w)
              ASSERT_EQ(all[w], static_cast<float>(w));
          }
          ++checked;
        });
        EXPECT_EQ(checked.load(), ranks);
      }
    }
  }
  // padded to 14: 0..9, then 8, 7 (the high face's mirror), 2, 1 (the low face's), then 0 again
  const int expected[] = { 1, 2, 7, 8, 9 };
  for (int v = -1, i = 0; v >= -5; --v, ++i)
    EXPECT_EQ(virtualToWhole(v, 0, 9, 14), expected[i]) << v;
  EXPECT_EQ(virtualToWhole(10, 0, 9, 14), 8);
  EXPECT_EQ(virtualToWhole(14, 0, 9, 14), 0);
  EXPECT_EQ(virtualToWhole(-1, 0, 9, 10), 9);
}

// When the halos span the volume (atoms as large as half of it), every axis is coded whole and
// periodic, as whole-volume coding does: the features and dictionaries agree with it on 1, 2
// and 3 ranks (up to the order of the sums in the statistics).
TEST(BlockwiseCoding, HalosSpanningTheVolumeGiveTheWholeVolumeFeatures)
{
  const Extent whole = Extent::fromDimensions(20, 18, 16);
  const auto v = scene(scenes::SceneKind::BallsAndRods, whole);
  HierarchicalParameters p = small();
  p.filterSizes = { 7, 9 }; // halos of one atom reach across every piece of 3 ranks
  HierarchicalCSC reference(p);
  Features expected(p.levels * p.atoms, whole.count());
  reference.run(v.data(), whole, expected.pointers, ProgressRange(nullptr));
  for (int ranks : { 1, 2, 3 })
  {
    const auto got = codeOnRanks(ranks, p, v, whole);
    EXPECT_LT(relativeDifference(expected.arrays, got), 2e-3) << ranks << " ranks";
  }
  // a Padded volume likewise (the halos reach around its mirror-padded grid)
  HierarchicalParameters padded = p;
  padded.boundary = Boundary::Padded;
  padded.filterSizes = { 9, 11 };
  HierarchicalCSC paddedReference(padded);
  Features paddedExpected(p.levels * p.atoms, whole.count());
  paddedReference.run(v.data(), whole, paddedExpected.pointers, ProgressRange(nullptr));
  EXPECT_LT(relativeDifference(paddedExpected.arrays, codeOnRanks(2, padded, v, whole)), 2e-3);
  // pooled responses too: a piece's grid holds the rest of the axis as its periodic image, which
  // the pooling reads back in volume order
  HierarchicalParameters pooled = p;
  pooled.responses = Responses::RawAndPooled;
  HierarchicalCSC pooledReference(pooled);
  Features pooledExpected(p.levels * 2 * p.atoms, whole.count());
  pooledReference.run(v.data(), whole, pooledExpected.pointers, ProgressRange(nullptr));
  for (int ranks : { 2, 3 })
  {
    EXPECT_LT(relativeDifference(pooledExpected.arrays, codeOnRanks(ranks, pooled, v, whole)), 2e-3) << ranks << " ranks";
  }
}

// Blocks smaller than the volume: coded with halos and cropped, the features stay close to
// whole-volume coding, whether the blocks are one process's or the ranks' pieces. The solver's
// x-step is global (a solve in the Fourier domain), so a block's faces reach further than an
// atom: measured mean differences at 48^3 in 8 blocks, 3 levels (5, 9, 15): 7%, 10% and 3% of
// the features' spread with a halo of one atom, 0.8%, 0.8%, 0.4% with two.
TEST(BlockwiseCoding, BlocksWithHalosStayCloseToWholeVolumeCoding)
{
  const Extent whole = Extent::fromDimensions(48, 40, 44);
  const auto v = scene(scenes::SceneKind::Tubes, whole);
  HierarchicalParameters p = small();
  p.filterSizes = { 5, 7 };
  HierarchicalCSC reference(p);
  Features expected(p.levels * p.atoms, whole.count());
  reference.run(v.data(), whole, expected.pointers, ProgressRange(nullptr));
  // the same dictionaries, so that only the blocks differ
  HierarchicalParameters q = p;
  BlockwiseOptions blocks;
  blocks.maxBlockVoxels = whole.count() / 5;
  blocks.haloFactor = 2.0;
  {
    int count = 0;
    const double mean = meanRelativeDifference(expected.arrays, codeInBlocks(q, v, whole, blocks, reference.dictionaries(), &count));
    EXPECT_GT(count, 4);
    EXPECT_LT(mean, 0.02) << "mean difference relative to the features' spread";
    // halos of half an atom leave the blocks' faces less well coded
    BlockwiseOptions thin = blocks;
    thin.haloFactor = 0.5;
    EXPECT_GT(meanRelativeDifference(expected.arrays, codeInBlocks(q, v, whole, thin, reference.dictionaries(), &count)), 3.0 * mean);
  }
  // the ranks' pieces as blocks, the dictionary learned once for all
  BlockwiseOptions pieces;
  pieces.haloFactor = 2.0;
  const auto distributed = codeOnRanks(3, p, v, whole, pieces, 1);
  EXPECT_LT(meanRelativeDifference(expected.arrays, distributed), 0.02);
}

// Pooled responses (|r_k| smoothed at a quarter of the atom's size) are pooled per block in
// volume order, the halo included and the volume's faces mirrored as whole-volume pooling does:
// blocks and ranks give the pooled features of whole-volume coding, as they do the raw ones,
// in HierarchicalCSC::run's array order.
TEST(BlockwiseCoding, PooledResponsesFollowWholeVolumeCoding)
{
  const Extent whole = Extent::fromDimensions(40, 36, 38);
  const auto v = scene(scenes::SceneKind::Tubes, whole);
  HierarchicalParameters p = small();
  p.filterSizes = { 5, 7 };
  p.responses = Responses::RawAndPooled;
  HierarchicalCSC reference(p);
  ASSERT_EQ(reference.outputsPerLevel(), 2 * p.atoms);
  Features expected(p.levels * 2 * p.atoms, whole.count());
  reference.run(v.data(), whole, expected.pointers, ProgressRange(nullptr));
  BlockwiseOptions blocks;
  blocks.maxBlockVoxels = whole.count() / 5;
  blocks.haloFactor = 2.0;
  SerialCommunicator serial;
  BlockwiseCoding coding(p, blocks);
  coding.setDictionaries(reference.dictionaries());
  Features got(p.levels * 2 * p.atoms, whole.count());
  coding.run(v.data(), whole, whole, PieceLayout(whole), serial, got.pointers, ProgressRange(nullptr));
  EXPECT_GT(coding.blocks(), 4);
  std::vector<std::vector<float>> rawExpected, rawGot, pooledExpected, pooledGot;
  for (std::size_t f = 0; f < got.arrays.size(); ++f)
  {
    const bool pooled = f % static_cast<std::size_t>(2 * p.atoms) >= static_cast<std::size_t>(p.atoms);
    (pooled ? pooledExpected : rawExpected).push_back(expected.arrays[f]);
    (pooled ? pooledGot : rawGot).push_back(got.arrays[f]);
  }
  // measured: raw 2e-6, pooled 6e-5 of the features' spread (pooling on the periodic block grid
  // with a reflecting border instead gave 0.04)
  EXPECT_LT(meanRelativeDifference(rawExpected, rawGot), 1e-3);
  EXPECT_LT(meanRelativeDifference(pooledExpected, pooledGot), 1e-3);
  // the pooled arrays are the second half of each level's: non-negative and smoother than raw
  for (int m = 0; m < p.levels; ++m)
  {
    const auto& pooled = got.arrays[static_cast<std::size_t>(m * 2 * p.atoms + p.atoms)];
    EXPECT_GE(*std::min_element(pooled.begin(), pooled.end()), 0.0f) << "level " << m + 1;
  }
  // a wrong number of arrays is refused
  Features tooFew(p.levels * p.atoms, whole.count());
  EXPECT_THROW(coding.run(v.data(), whole, whole, PieceLayout(whole), serial, tooFew.pointers, ProgressRange(nullptr)),
    std::invalid_argument);
  // the ranks' pieces likewise
  BlockwiseOptions pieces;
  pieces.haloFactor = 2.0;
  EXPECT_LT(meanRelativeDifference(expected.arrays, codeOnRanks(2, p, v, whole, pieces, 1)), 0.02);
}

// LevelResolution Pyramid in blocks: each level's blocks, halos (in coarse voxels, two coarse
// atoms) and codes live on the level's reduced grid, whose voxels are those of the whole
// volume's pyramid whatever the blocks' origins (odd here; and the ranks' pieces with their
// shared layers), the reduction reading two voxels of the neighbours' and the expansion one
// coarse voxel beyond the block. Every level's raw and pooled features stay as close to whole-
// volume Pyramid coding as Full's blocks stay to Full's (0.02 of the features' spread).
// Measured, levels 1-3: 0.0042, 0.0005, 0.0002 in 12 blocks (the coarse levels coded as one
// block: no larger than a level-1 block), 0.0016, 0.0017 for 2 levels in 64 small blocks
// (level 2 in blocks), 0.0013, 0.0002, 0.0001 on 3 ranks; with the expansion aligned to each
// block's origin instead of the volume's (a block's own pyramid), level 2 in small blocks 0.048,
// on 3 ranks levels 2 and 3 0.04 and 0.14.
TEST(BlockwiseCoding, PyramidBlocksFollowWholeVolumePyramidCoding)
{
  const Extent whole = Extent::fromDimensions(47, 41, 45);
  const auto v = scene(scenes::SceneKind::Tubes, whole);
  HierarchicalParameters p = small();
  p.levels = 3;
  p.filterSizes = { 5, 7, 9 };
  p.levelResolution = LevelResolution::Pyramid;
  p.responses = Responses::RawAndPooled;
  HierarchicalCSC reference(p);
  const int perLevel = reference.outputsPerLevel();
  Features expected(p.levels * perLevel, whole.count());
  reference.run(v.data(), whole, expected.pointers, ProgressRange(nullptr));
  auto levelDifferences = [&](const std::vector<std::vector<float>>& got) {
    std::vector<double> d;
    for (int m = 0; m < p.levels; ++m)
    {
      const std::size_t first = static_cast<std::size_t>(m * perLevel);
      d.push_back(meanRelativeDifference(expected.arrays, got, first, first + static_cast<std::size_t>(perLevel)));
    }
    return d;
  };
  BlockwiseOptions blocks;
  blocks.maxBlockVoxels = whole.count() / 12;
  blocks.haloFactor = 2.0;
  int oddOrigins = 0;
  for (const Extent& b : BlockwiseCoding(p, blocks).planBlocks(whole))
  {
    oddOrigins += b.lo(0) % 2 + b.lo(1) % 2 + b.lo(2) % 2;
  }
  EXPECT_GT(oddOrigins, 0) << "blocks starting at odd voxels, which a block's own pyramid would misalign";
  int count = 0;
  const std::vector<double> blockwise = levelDifferences(codeInBlocks(p, v, whole, blocks, reference.dictionaries(), &count));
  EXPECT_GE(count, 12);
  for (int m = 0; m < p.levels; ++m)
  {
    EXPECT_LT(blockwise[static_cast<std::size_t>(m)], 0.02) << "level " << m + 1;
  }
  // small blocks of a larger volume, whose coarse level 2 is coded in blocks too (above, one
  // level-1 block's grid held all of level 2's, which was then coded as one block)
  {
    const Extent larger = Extent::fromDimensions(51, 49, 50);
    const auto lv = scene(scenes::SceneKind::Tubes, larger);
    HierarchicalParameters q = p;
    q.levels = 2;
    q.filterSizes = { 3, 5 };
    q.responses = Responses::Raw;
    HierarchicalCSC whole2(q);
    Features wholeFeatures(q.levels * q.atoms, larger.count());
    whole2.run(lv.data(), larger, wholeFeatures.pointers, ProgressRange(nullptr));
    BlockwiseOptions small;
    small.maxBlockVoxels = larger.count() / 64;
    small.haloFactor = 2.0;
    const auto got = codeInBlocks(q, lv, larger, small, whole2.dictionaries(), &count);
    EXPECT_GE(count, 64);
    for (int m = 0; m < q.levels; ++m)
    {
      const std::size_t first = static_cast<std::size_t>(m * q.atoms);
      const double d = meanRelativeDifference(wholeFeatures.arrays, got, first, first + static_cast<std::size_t>(q.atoms));
      EXPECT_LT(d, 0.02) << "level " << m + 1 << " in small blocks";
    }
  }
  // the ranks' pieces as blocks, the dictionaries learned once for all on the reduced grids
  BlockwiseOptions pieces;
  pieces.haloFactor = 2.0;
  const std::vector<double> ranks = levelDifferences(codeOnRanks(3, p, v, whole, pieces, 1));
  for (int m = 0; m < p.levels; ++m)
  {
    EXPECT_LT(ranks[static_cast<std::size_t>(m)], 0.02) << "level " << m + 1 << " on 3 ranks";
  }
}

// One dictionary for all ranks: with the volume no larger than LearningVoxels it is learned
// from the whole volume as one process learns it (level 1 exactly; later levels from the
// blocks' reconstructions); with a larger volume, from the same mosaic of cells.
TEST(BlockwiseCoding, OneDictionaryLearnedAsOneProcessLearnsIt)
{
  const Extent whole = Extent::fromDimensions(40, 36, 38);
  const auto v = scene(scenes::SceneKind::Alphabet, whole);
  for (std::size_t learningVoxels : { std::size_t(64 * 64 * 64), std::size_t(20000) })
  {
    HierarchicalParameters p = small();
    p.learningVoxels = learningVoxels;
    HierarchicalCSC reference(p);
    Features expected(p.levels * p.atoms, whole.count());
    reference.run(v.data(), whole, expected.pointers, ProgressRange(nullptr));
    std::vector<std::vector<Dictionary>> dictionaries(2);
    multirank::runRanks(2, [&](Communicator& comm) {
      ScopedThreadCount one(1);
      const Extent piece = multirank::translatorPiece(whole, comm.rank(), 2);
      const auto local = multirank::cropTo(v, whole, piece);
      const PieceLayout layout = PieceLayout::gather(comm, whole, piece);
      Features f(p.levels * p.atoms, piece.count());
      BlockwiseCoding coding(p);
      coding.run(local.data(), piece, piece, layout, comm, f.pointers, ProgressRange(nullptr));
      dictionaries[static_cast<std::size_t>(comm.rank())] = coding.dictionaries();
      EXPECT_EQ(coding.reports()[0].learningCells, reference.reports()[0].learningCells);
    });
    ASSERT_EQ(dictionaries[0].size(), 2u);
    EXPECT_EQ(dictionaries[0][0].atoms, dictionaries[1][0].atoms);
    EXPECT_EQ(dictionaries[0][1].atoms, dictionaries[1][1].atoms);
    double worst = 0.0;
    for (std::size_t i = 0; i < dictionaries[0][0].atoms.size(); ++i)
    {
      worst = std::max(worst, static_cast<double>(std::fabs(dictionaries[0][0].atoms[i] - reference.dictionaries()[0].atoms[i])));
    }
    EXPECT_LT(worst, 1e-3) << "level 1's atoms, learning voxels " << learningVoxels;
  }
}

TEST(BlockwiseCoding, GlobalErrorsReachEveryRankAndNoneWaits)
{
  const Extent whole = Extent::fromDimensions(16, 16, 20);
  std::vector<float> constant(whole.count(), 3.0f);
  auto v = scene(scenes::SceneKind::BallsAndRods, whole);
  std::vector<std::string> errors(3);
  multirank::runRanks(3, [&](Communicator& comm) {
    ScopedThreadCount one(1);
    const Extent piece = multirank::translatorPiece(whole, comm.rank(), 3);
    const PieceLayout layout = PieceLayout::gather(comm, whole, piece);
    HierarchicalParameters p = small();
    Features f(p.levels * p.atoms, piece.count());
    std::string text;
    try
    {
      const auto local = multirank::cropTo(constant, whole, piece);
      BlockwiseCoding(p).run(local.data(), piece, piece, layout, comm, f.pointers, ProgressRange(nullptr));
    }
    catch (const InputError& e)
    {
      text = e.what();
    }
    try
    {
      p.lambda = 1e6;
      const auto local = multirank::cropTo(v, whole, piece);
      BlockwiseCoding(p).run(local.data(), piece, piece, layout, comm, f.pointers, ProgressRange(nullptr));
    }
    catch (const InputError& e)
    {
      text += std::string(" | ") + e.what();
    }
    errors[static_cast<std::size_t>(comm.rank())] = text;
  });
  EXPECT_NE(errors[0].find("The volume is constant (every voxel is 3)"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("is at least lambda_max"), std::string::npos) << errors[0];
  EXPECT_EQ(errors[0], errors[1]);
  EXPECT_EQ(errors[0], errors[2]);
}

TEST(BlockwiseCoding, BlockPlansTileThePieceWithinTheBudget)
{
  HierarchicalParameters p;
  const Extent whole = Extent::fromDimensions(256, 256, 256);
  const Extent piece(0, 255, 0, 255, 10, 140);
  for (std::size_t voxels : { std::size_t(0), std::size_t(1) << 20, std::size_t(3) << 19 })
  {
    BlockwiseOptions o;
    o.maxBlockVoxels = voxels;
    BlockwiseCoding coding(p, o);
    const auto blocks = coding.planBlocks(piece);
    std::size_t total = 0;
    for (const Extent& b : blocks)
    {
      EXPECT_TRUE(piece.contains(b));
      EXPECT_TRUE(voxels == 0 || b.count() <= voxels);
      total += b.count();
    }
    EXPECT_EQ(total, piece.count());
  }
  BlockwiseCoding coding(p);
  const std::size_t budget = std::size_t(2) << 30;
  const std::size_t voxels = coding.blockVoxelsFor(whole, piece, budget);
  ASSERT_GT(voxels, 0u);
  BlockwiseOptions o;
  o.maxBlockVoxels = voxels;
  EXPECT_LE(BlockwiseCoding(p, o).blockBytes(whole, piece), budget);
  EXPECT_EQ(coding.blockVoxelsFor(whole, piece, std::size_t(1) << 20), 0u) << "1 MiB holds no block";
}

// Slabs: every level coded whole over the ranks' z-slabs gives one process's features on any
// number of ranks, without halos: Circular and Padded, raw and pooled responses, pieces split
// along x (the longest axis here) so that slabs and pieces cross, and a non-hierarchical run;
// with LevelResolution Full and Pyramid.
// The transforms round differently from FFTW's 3D plan, so the features agree to float
// rounding amplified by the ADMM's thresholding, far below blockwise coding's differences.
TEST(BlockwiseCoding, SlabsGiveTheWholeVolumeFeaturesOnAnyNumberOfRanks)
{
  const Extent whole = Extent::fromDimensions(22, 18, 16);
  const auto v = scene(scenes::SceneKind::BallsAndRods, whole);
  BlockwiseOptions slabs;
  slabs.slabs = true;
  HierarchicalParameters circular = small();
  circular.responses = Responses::RawAndPooled;
  HierarchicalParameters padded = small();
  padded.boundary = Boundary::Padded;
  HierarchicalParameters flat = small();
  flat.hierarchical = false;
  // LevelResolution Pyramid: each level's reduced grid coded whole over the ranks' z-slabs of
  // it, each rank given the coarse voxels its piece's expansion reads (one beyond its own, from
  // the next slab) and reducing its voxels for the next level from two of its neighbours'
  HierarchicalParameters pyramid = circular;
  pyramid.levels = 3;
  pyramid.filterSizes = { 5, 7, 9 };
  pyramid.levelResolution = LevelResolution::Pyramid;
  HierarchicalParameters paddedPyramid = pyramid;
  paddedPyramid.responses = Responses::Raw;
  paddedPyramid.boundary = Boundary::Padded;
  HierarchicalParameters flatPyramid = pyramid;
  flatPyramid.responses = Responses::Raw;
  flatPyramid.hierarchical = false;
  for (const HierarchicalParameters& p : { circular, padded, flat, pyramid, paddedPyramid, flatPyramid })
  {
    HierarchicalCSC reference(p);
    Features expected(p.levels * reference.outputsPerLevel(), whole.count());
    reference.run(v.data(), whole, expected.pointers, ProgressRange(nullptr));
    for (int ranks : { 1, 2, 3 })
    {
      const auto got = codeOnRanks(ranks, p, v, whole, slabs);
      EXPECT_LT(relativeDifference(expected.arrays, got), 1e-3)
        << ranks << " ranks, boundary " << static_cast<int>(p.boundary) << ", responses " << static_cast<int>(p.responses)
        << ", hierarchical " << p.hierarchical << ", resolution " << static_cast<int>(p.levelResolution);
    }
  }
  // more ranks than some axes have planes: a rank without a slab still takes part
  HierarchicalParameters thin = small();
  const Extent thinWhole = Extent::fromDimensions(12, 10, 2);
  const auto tv = scene(scenes::SceneKind::Alphabet, thinWhole);
  HierarchicalCSC reference(thin);
  Features expected(thin.levels * thin.atoms, thinWhole.count());
  reference.run(tv.data(), thinWhole, expected.pointers, ProgressRange(nullptr));
  EXPECT_LT(relativeDifference(expected.arrays, codeOnRanks(3, thin, tv, thinWhole, slabs)), 1e-3);
  // with Pyramid, a piece of one odd plane has no voxel of its own on the reduced grid: it takes
  // part in the reduction and the coding, and interpolates its voxels from its neighbour's
  HierarchicalParameters thinPyramid = thin;
  thinPyramid.levelResolution = LevelResolution::Pyramid;
  const Extent planes = Extent::fromDimensions(14, 12, 7);
  const auto pv = scene(scenes::SceneKind::Alphabet, planes);
  HierarchicalCSC pyramidReference(thinPyramid);
  Features pyramidExpected(thinPyramid.levels * thinPyramid.atoms, planes.count());
  pyramidReference.run(pv.data(), planes, pyramidExpected.pointers, ProgressRange(nullptr));
  const std::vector<Extent> oddPlane{ Extent(0, 13, 0, 11, 0, 2), Extent(0, 13, 0, 11, 3, 3), Extent(0, 13, 0, 11, 4, 6) };
  EXPECT_LT(relativeDifference(pyramidExpected.arrays, codeOnRanks(3, thinPyramid, pv, planes, slabs, 0, oddPlane)), 1e-3);
  BlockwiseOptions pieces;
  pieces.haloFactor = 2.0;
  EXPECT_LT(meanRelativeDifference(pyramidExpected.arrays, codeOnRanks(3, thinPyramid, pv, planes, pieces, 0, oddPlane)), 0.02);
}

