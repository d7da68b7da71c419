#include "forest/ForestModel.h"

#include "common/Errors.h"
#include "common/Parallel.h"
#include "common/ProbabilityBytes.h"

#include <algorithm>
#ifdef __SSE2__
#include <emmintrin.h>
#endif
#include <utility>
#include <sstream>

namespace sparsevr
{
namespace forest
{

double ForestModel::meanDepth() const
{
  if (this->treeDepth.empty())
  {
    return 0.0;
  }
  double s = 0.0;
  for (auto d : this->treeDepth)
  {
    s += d;
  }
  return s / static_cast<double>(this->treeDepth.size());
}

std::size_t ForestModel::numberOfLeaves() const
{
  std::size_t leaves = 0;
  for (const auto& n : this->nodes)
  {
    leaves += n.leaf;
  }
  return leaves;
}

void ForestModel::checkFeatures(const std::vector<std::string>& names) const
{
  const auto& expected = this->quantiser.names;
  if (names == expected)
  {
    return;
  }
  std::vector<std::string> missing, extra;
  for (const auto& e : expected)
  {
    if (std::find(names.begin(), names.end(), e) == names.end())
    {
      missing.push_back(e);
    }
  }
  for (const auto& n : names)
  {
    if (std::find(expected.begin(), expected.end(), n) == expected.end())
    {
      extra.push_back(n);
    }
  }
  std::ostringstream msg;
  msg << "The forest was trained on " << expected.size() << " features but the input offers "
      << names.size() << (missing.empty() && extra.empty() ? " in another order" : "") << ".";
  auto list = [&](const char* what, const std::vector<std::string>& v) {
    if (v.empty())
    {
      return;
    }
    msg << " " << what << " (" << v.size() << "):";
    for (std::size_t i = 0; i < v.size() && i < 8; ++i)
    {
      msg << (i ? ", " : " ") << v[i];
    }
    if (v.size() > 8)
    {
      msg << ", ...";
    }
    msg << ".";
  };
  list("Missing", missing);
  list("Not in the model", extra);
  msg << " Compute the same features (same filters and settings) on this volume, or train a new "
         "forest on it.";
  throw InputError(msg.str());
}

std::vector<float> predictOne(const ForestModel& model, const std::uint8_t* row)
{
  const int L = model.numberOfClasses;
  std::vector<float> acc(static_cast<std::size_t>(L), 0.0f);
  for (int t = 0; t < model.numberOfTrees(); ++t)
  {
    const FlatNode* tree = model.nodes.data() + model.treeBegin[static_cast<std::size_t>(t)];
    std::uint32_t i = 0;
    while (!tree[i].leaf)
    {
      i = tree[i].child + (row[tree[i].feature] > tree[i].threshold ? 1u : 0u);
    }
    const float* p = model.leafValues.data() + model.leafValue[model.treeBegin[static_cast<std::size_t>(t)] + i];
    for (int c = 0; c < L; ++c)
    {
      acc[static_cast<std::size_t>(c)] += p[c];
    }
  }
  float total = 0.0f;
  for (float a : acc)
  {
    total += a;
  }
  // the same arithmetic as predict(), so both give bit-identical probabilities
  const float inv = total > 0.0f ? 1.0f / total : 0.0f;
  for (auto& a : acc)
  {
    a = total > 0.0f ? a * inv : 1.0f / static_cast<float>(L);
  }
  return acc;
}

namespace
{
// The predictor's copy of a tree's nodes (rebuilt per call, 13 ms for the 1.3M nodes of the
// benchmark's case b): FlatNode with every leaf made a self-loop that no code leaves, so a lane
// that reached its leaf may go on stepping while the others finish.
struct WalkNode
{
  std::uint16_t feature;
  std::uint8_t threshold;
  std::uint8_t isSplit; // 1 for a split, 0 for a leaf
  std::uint32_t child;
};
static_assert(sizeof(WalkNode) == 8, "WalkNode must stay 8 bytes");

std::vector<WalkNode> walkNodes(const ForestModel& model)
{
  std::vector<WalkNode> walk(model.nodes.size());
  const long long T = model.numberOfTrees();
#pragma omp parallel for schedule(dynamic, 1)
  for (long long t = 0; t < T; ++t)
  {
    const std::uint32_t b = model.treeBegin[static_cast<std::size_t>(t)];
    const std::uint32_t e = model.treeBegin[static_cast<std::size_t>(t) + 1];
    for (std::uint32_t k = b; k < e; ++k)
    {
      const FlatNode& node = model.nodes[k];
      // code > 255 never holds: a lane on a leaf stays
      walk[k] = node.leaf ? WalkNode{ 0, 255, 0, k - b } : WalkNode{ node.feature, node.threshold, 1, node.child };
    }
  }
  return walk;
}

// Leaf distributions padded to W floats (L rounded up to a multiple of 4, zeros after the L
// classes), so that adding a leaf to a voxel's sums is W / 4 SSE additions: each lane is the
// same single float addition in the same tree order as predictOne's, so the sums are
// bit-identical. Scalar adds of L classes took a third of the Textures case's time.
struct PaddedLeaves
{
  std::size_t width = 4;
  std::vector<std::uint32_t> offset; // per node: offset of its leaf's W values (0 for a split)
  std::vector<float> values;
};

PaddedLeaves paddedLeaves(const ForestModel& model)
{
  PaddedLeaves padded;
  const std::size_t L = static_cast<std::size_t>(model.numberOfClasses);
  const std::size_t W = (L + 3) / 4 * 4;
  const std::size_t T = static_cast<std::size_t>(model.numberOfTrees());
  padded.width = W;
  padded.offset.assign(model.nodes.size(), 0u);
  // leaves before each tree, so that trees fill their slots in parallel
  std::vector<std::size_t> firstLeaf(T + 1, 0);
  for (std::size_t t = 0; t < T; ++t)
  {
    std::size_t leaves = 0;
    for (std::uint32_t k = model.treeBegin[t]; k < model.treeBegin[t + 1]; ++k)
    {
      leaves += model.nodes[k].leaf;
    }
    firstLeaf[t + 1] = firstLeaf[t] + leaves;
  }
  padded.values.assign(firstLeaf[T] * W, 0.0f);
#pragma omp parallel for schedule(dynamic, 1)
  for (long long t = 0; t < static_cast<long long>(T); ++t)
  {
    std::size_t slot = firstLeaf[static_cast<std::size_t>(t)] * W;
    for (std::uint32_t k = model.treeBegin[static_cast<std::size_t>(t)]; k < model.treeBegin[static_cast<std::size_t>(t) + 1]; ++k)
    {
      if (model.nodes[k].leaf)
      {
        padded.offset[k] = static_cast<std::uint32_t>(slot);
        std::copy_n(model.leafValues.data() + model.leafValue[k], L, padded.values.data() + slot);
        slot += W;
      }
    }
  }
  return padded;
}

// Voxels walked in lock-step (unrolled, kept in registers): independent chains hide the
// latency of the node -> code -> node loads. A lane waits for its deepest voxel, but
// neighbouring voxels mostly take the same paths: on the benchmark's forests lanes of 8
// evaluate 1.0-1.6 nodes per voxel and tree more than the voxels' own paths (13.6 and 15.3 on
// the deep forests, 1.2 and 3.2 on the shallow ones). Lanes of 6, 7 or 10 instead of 8 were
// 3-20% slower (one thread): fewer chains, or (10) lanes spilled to the stack. (The plain walk
// per voxel was 6.2 ns per step on 128^3 x 75 codes and 100 full-depth trees, 3x the lanes.)
constexpr std::size_t Lane = 8;
// Steps that test each lane's arrival (the node it stepped to is a leaf: a byte of that node,
// fetched again at the next step anyway) before any untested ones: shallow trees finish within
// them, deep ones pay the test on these steps only. The old walk tested the node it stepped
// from, so a lane knew it had arrived one step later: that step was 1 of the 4.4 node
// evaluations per voxel and tree of the Textures case, 1 of 2.2 on Alphabet. 1 / 2 / 3 / 4 /
// all arrival-tested steps, then steps testing the node stepped from: Textures 1.28 / 1.34 /
// 1.26 / 1.30 / 1.35x and case b 1.21 / 1.21 / 1.18 / 1.19 / 1.17x as fast as the old walk
// (CPU time, one thread; with two flag bits per split for the arrival test, which testing the
// node stepped to beat by 5% on Textures).
constexpr int ArrivalSteps = 2;

// One step of every lane of a group: at[j] moves to its child; ACTIVE (a statement on `node`,
// `right` and `active`) records whether the lane goes on. A macro, not a lambda: with a
// lambda GCC kept more of the lanes on the stack (Textures 4% slower).
#if defined(__GNUC__)
// r is made opaque at each step, so GCC addresses each lane's code as r + feature + j * S
// instead of hoisting eight row pointers out of the loop (and spilling them)
#define SPARSEVR_OPAQUE(r) asm("" : "+r"(r))
#else
#define SPARSEVR_OPAQUE(r)
#endif
#define SPARSEVR_STEP(ACTIVE)                                                                      \
  SPARSEVR_OPAQUE(r);                                                                              \
  _Pragma("GCC unroll 8") for (std::size_t j = 0; j < Lane; ++j)                                   \
  {                                                                                                \
    const WalkNode node = tree[at[j]];                                                             \
    const unsigned right = r[j * St + node.feature] > node.threshold ? 1u : 0u;                    \
    at[j] = node.child + right;                                                                    \
    ACTIVE;                                                                                        \
  }

// Walks one tree for nb voxels (a multiple of Lane) whose codes lie S bytes apart and writes
// each voxel's leaf offset (in PaddedLeaves::values). S is a compile-time constant (0: the
// run-time `stride`) so a lane's code is at r + feature + j * S, one register for all lanes:
// with a run-time stride GCC kept eight row pointers and spilled them.
template <std::size_t S>
void walkTree(const WalkNode* tree, const std::uint32_t* leafOffset, const std::uint8_t* block,
  std::size_t stride, std::size_t nb, std::uint32_t* leafOf)
{
  const std::size_t St = S > 0 ? S : stride;
  // Steps each lane group of this tree takes after the first ArrivalSteps without any test,
  // learnt from the groups before (neighbouring voxels take paths of similar lengths): on the
  // deep forests the OR of eight lanes' tests per step was a seventh of the instructions.
  // After untested steps the walk tests the node each lane steps from until no lane is on a
  // split (one step late, one load fewer); with none it goes on testing arrival (exact, as
  // the shallow trees need). The count
  // grows by at most one step per group and probes one step below the last group's need, so
  // it follows groups that need fewer (an untested step too many is a step for nothing).
  // Against the walk with ArrivalSteps only: case a 1.22 -> 1.28x, b 1.21 -> 1.25x the old
  // predictor, Textures 1.34 -> 1.31x (within noise); probing two steps below: the same.
  unsigned untested = 0;
  for (std::size_t s = 0; s < nb; s += Lane)
  {
    const std::uint8_t* r = block + s * St;
    std::size_t at[Lane] = {};
    unsigned active = 0;
    for (int k = 0; k < ArrivalSteps; ++k)
    {
      active = 0;
      SPARSEVR_STEP(active |= tree[at[j]].isSplit)
      if (!active)
      {
        break;
      }
    }
    if (active)
    {
      unsigned needed = 0; // steps after the first ArrivalSteps
      if (untested == 0)
      {
        while (active)
        {
          active = 0;
          SPARSEVR_STEP(active |= tree[at[j]].isSplit)
          ++needed;
        }
      }
      else
      {
        for (unsigned k = 0; k < untested; ++k)
        {
          SPARSEVR_STEP((void)right)
        }
        unsigned tested = 0;
        while (active)
        {
          active = 0;
          SPARSEVR_STEP(active |= node.isSplit)
          ++tested;
        }
        // the last tested step found every lane on its leaf
        needed = untested + tested - 1;
      }
      untested = std::min(untested + 1, needed > 0 ? needed - 1 : 0u);
    }
#pragma GCC unroll 8
    for (std::size_t j = 0; j < Lane; ++j)
    {
      leafOf[s + j] = leafOffset[at[j]];
    }
  }
}

#undef SPARSEVR_STEP
#undef SPARSEVR_OPAQUE

using WalkTree = void (*)(const WalkNode*, const std::uint32_t*, const std::uint8_t*, std::size_t,
  std::size_t, std::uint32_t*);

// Block rows are F codes padded to a multiple of StrideStep bytes; walkTree is compiled for
// each such stride up to MaxFixedStride features, beyond that with the stride at run time.
constexpr std::size_t StrideStep = 16;
constexpr std::size_t MaxFixedStride = 256;

template <std::size_t... I>
WalkTree walkTreeFor(std::size_t stride, std::index_sequence<I...>)
{
  static constexpr WalkTree fixed[] = { walkTree<(I + 1) * StrideStep>... };
  return stride <= MaxFixedStride ? fixed[stride / StrideStep - 1] : walkTree<0>;
}

// acc[j * W .. + W) += values[leafOf[j] .. + W) for nb voxels; WC = W when 4 or 8, 0 for any.
template <std::size_t WC>
void addLeaves(const float* values, const std::uint32_t* leafOf, std::size_t nb, std::size_t Wruntime, float* acc)
{
  const std::size_t W = WC > 0 ? WC : Wruntime;
  for (std::size_t j = 0; j < nb; ++j)
  {
    const float* p = values + leafOf[j];
    float* a = acc + j * W;
    for (std::size_t c = 0; c < W; c += 4)
    {
#ifdef __SSE2__
      _mm_storeu_ps(a + c, _mm_add_ps(_mm_loadu_ps(a + c), _mm_loadu_ps(p + c)));
#else
      for (std::size_t i = c; i < c + 4; ++i)
      {
        a[i] += p[i];
      }
#endif
    }
  }
}

using AddLeaves = void (*)(const float*, const std::uint32_t*, std::size_t, std::size_t, float*);

AddLeaves addLeavesFor(std::size_t W)
{
  return W == 4 ? addLeaves<4> : W == 8 ? addLeaves<8> : addLeaves<0>;
}
} // namespace

void predict(const ForestModel& model, const std::uint8_t* codes, std::size_t n,
  const PredictionOutput& out, const ProgressRange& progress)
{
  const int L = model.numberOfClasses;
  const std::size_t F = static_cast<std::size_t>(model.numberOfFeatures());
  const int T = model.numberOfTrees();
  if (L < 1 || T < 1)
  {
    throw InputError("The forest has no trees or no classes; train it first.");
  }
  if ((!out.probability.empty() && out.probability.size() != static_cast<std::size_t>(L)) ||
    (!out.probabilityBytes.empty() && out.probabilityBytes.size() != static_cast<std::size_t>(L)))
  {
    throw InputError("internal: one probability array per class is needed");
  }
  // Voxels per task, walked by every tree in turn: each tree's nodes are fetched once per block,
  // so larger blocks amortise them (a 256^3 forest of 50 depth-16 trees is 5 MB of nodes and
  // 8 MB of leaves, beyond L2), while the block's codes stream. Measured on 2M voxels of that
  // forest, one thread: 512 / 2048 / 8192 / 32768 / 65536 voxels per block gave 42 / 27 / 23 /
  // 21 / 19 ns per voxel and tree. With this walker, case b (one thread): 8192 / 16384 / 65536 /
  // 131072 voxels 4.46 / 4.25 / 3.06 / 3.01 s; the shallow forests do not care (Textures within
  // 3% from 1024 to 55296). Small volumes get smaller blocks, enough for two stages.
  const std::size_t threads = static_cast<std::size_t>(maxThreads());
  // Blocks per thread in each parallel region (a stage, below): on a shared machine a thread is
  // often descheduled, and with one block per thread per region the other waited for it at the
  // region's end. ForestBenchmark --case p --predict-only (96^3, 100 shallow trees, 2 threads,
  // load average 8 on the 2 cores) took 1.43 s of wall time for 0.41 s of CPU time; with 4
  // blocks per thread and stage, scheduled dynamically, a running thread takes the blocks of
  // a descheduled one.
  constexpr std::size_t BlocksPerThreadAndStage = 4;
  const std::size_t Block = std::max<std::size_t>(
    2048, std::min<std::size_t>(65536, (n / (2 * BlocksPerThreadAndStage * threads) + 7) / 8 * 8));
  const std::size_t blocks = (n + Block - 1) / Block;
  // progress checkpoints between parallel regions
  const std::size_t stages =
    std::max<std::size_t>(1, std::min<std::size_t>(64, blocks / (BlocksPerThreadAndStage * threads)));
  const std::vector<WalkNode> walk = walkNodes(model);
  const PaddedLeaves leaves = paddedLeaves(model);
  const std::size_t W = leaves.width;
  const AddLeaves add = addLeavesFor(W);
  const std::size_t stride = (F + StrideStep - 1) / StrideStep * StrideStep;
  const WalkTree walkOne = walkTreeFor(stride, std::make_index_sequence<MaxFixedStride / StrideStep>());
  const std::size_t paddedBlock = (Block + Lane - 1) / Lane * Lane;
  for (std::size_t stage = 0; stage < stages; ++stage)
  {
    const long long b0 = static_cast<long long>(blocks * stage / stages);
    const long long b1 = static_cast<long long>(blocks * (stage + 1) / stages);
#pragma omp parallel
    {
      // per thread: the block's codes in rows of `stride` bytes (5 MB for 75 features), the
      // voxels' sums and their leaves in the tree at hand
      std::vector<std::uint8_t> rows(paddedBlock * stride, 0);
      std::vector<float> acc(Block * W);
      std::vector<std::uint32_t> leafOf(paddedBlock);
#pragma omp for schedule(dynamic, 1)
      for (long long b = b0; b < b1; ++b)
      {
        const std::size_t v0 = static_cast<std::size_t>(b) * Block;
        const std::size_t nb = std::min(Block, n - v0);
        const std::size_t lanes = (nb + Lane - 1) / Lane * Lane; // the rows after nb walk for nothing
        for (std::size_t j = 0; j < nb; ++j)
        {
          std::copy_n(codes + (v0 + j) * F, F, rows.data() + j * stride);
        }
        std::fill(acc.begin(), acc.end(), 0.0f);
        for (int t = 0; t < T; ++t)
        {
          const std::uint32_t base = model.treeBegin[static_cast<std::size_t>(t)];
          walkOne(walk.data() + base, leaves.offset.data() + base, rows.data(), stride, lanes, leafOf.data());
          add(leaves.values.data(), leafOf.data(), nb, W, acc.data());
        }
        for (std::size_t j = 0; j < nb; ++j)
        {
          float* a = acc.data() + j * W;
          float total = 0.0f;
          for (int c = 0; c < L; ++c)
          {
            total += a[c];
          }
          const float inv = total > 0.0f ? 1.0f / total : 0.0f;
          int first = 0;
          float p1 = -1.0f, p2 = 0.0f;
          for (int c = 0; c < L; ++c)
          {
            const float p = total > 0.0f ? a[c] * inv : 1.0f / static_cast<float>(L);
            a[c] = p;
            if (p > p1)
            {
              p2 = p1;
              p1 = p;
              first = c;
            }
            else if (p > p2)
            {
              p2 = p;
            }
          }
          if (p2 < 0.0f)
          {
            p2 = 0.0f;
          }
          const std::size_t v = v0 + j;
          if (!out.probability.empty())
          {
            for (int c = 0; c < L; ++c)
            {
              if (float* dst = out.probability[static_cast<std::size_t>(c)])
              {
                dst[v] = a[c];
              }
            }
          }
          for (std::size_t c = 0; c < out.probabilityBytes.size(); ++c)
          {
            if (std::uint8_t* dst = out.probabilityBytes[c])
            {
              dst[v] = probabilityByte(a[c]);
            }
          }
          if (out.label)
          {
            out.label[v] = first + 1;
          }
          const float uncertainty = 1.0f - (p1 - p2);
          if (out.confidence)
          {
            out.confidence[v] = p1;
          }
          if (out.uncertainty)
          {
            out.uncertainty[v] = uncertainty;
          }
          if (out.confidenceBytes)
          {
            out.confidenceBytes[v] = probabilityByte(p1);
          }
          if (out.uncertaintyBytes)
          {
            out.uncertaintyBytes[v] = probabilityByte(uncertainty);
          }
        }
      }
    }
    progress.reportAndCheck(static_cast<double>(stage + 1) / static_cast<double>(stages));
  }
}

} // namespace forest
} // namespace sparsevr
