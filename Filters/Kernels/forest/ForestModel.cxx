#include "forest/ForestModel.h"

#include "common/Errors.h"
#include "common/Parallel.h"

#include <algorithm>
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
  if (!out.probability.empty() && out.probability.size() != static_cast<std::size_t>(L))
  {
    throw InputError("internal: one probability array per class is needed");
  }
  // Voxels per task, walked by every tree in turn: each tree's nodes are fetched once per block,
  // so larger blocks amortise them (a 256^3 forest of 50 depth-16 trees is 5 MB of nodes and
  // 8 MB of leaves, beyond L2), while the block's codes stream. Measured on 2M voxels of that
  // forest, one thread: 512 / 2048 / 8192 / 32768 / 65536 voxels per block gave 42 / 27 / 23 /
  // 21 / 19 ns per voxel and tree. Small volumes get smaller blocks, enough for two stages.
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
  // Voxels walked in lock-step (unrolled, kept in registers): independent chains hide the
  // latency of the node -> code -> node loads. A lane waits for its deepest voxel, so wider
  // lanes waste steps on deep trees. Measured on 128^3 x 75 codes, 100 full-depth trees (one
  // thread): a plain walk per voxel 6.2 ns per step; lock-step lanes of 4 / 8 / 12 / 16:
  // 33 / 22 / 24 / 22 ns per voxel and tree; 8 keeps the waste lowest on deep trees.
  constexpr std::size_t Lane = 8;
  const std::size_t blocks = (n + Block - 1) / Block;
  // progress checkpoints between parallel regions
  const std::size_t stages =
    std::max<std::size_t>(1, std::min<std::size_t>(64, blocks / (BlocksPerThreadAndStage * threads)));
  const FlatNode* nodes = model.nodes.data();
  const std::uint32_t* leafValue = model.leafValue.data();
  const float* leafValues = model.leafValues.data();
  const std::size_t Lz = static_cast<std::size_t>(L);
  for (std::size_t stage = 0; stage < stages; ++stage)
  {
    const long long b0 = static_cast<long long>(blocks * stage / stages);
    const long long b1 = static_cast<long long>(blocks * (stage + 1) / stages);
#pragma omp parallel
    {
      std::vector<float> acc(Block * Lz);
#pragma omp for schedule(dynamic, 1)
      for (long long b = b0; b < b1; ++b)
      {
        const std::size_t v0 = static_cast<std::size_t>(b) * Block;
        const std::size_t nb = std::min(Block, n - v0);
        std::fill(acc.begin(), acc.end(), 0.0f);
        for (int t = 0; t < T; ++t)
        {
          const std::uint32_t base = model.treeBegin[static_cast<std::size_t>(t)];
          const FlatNode* tree = nodes + base;
          const std::uint32_t* treeLeafValue = leafValue + base;
          std::size_t s = 0;
          for (; s + Lane <= nb; s += Lane)
          {
            const std::uint8_t* rows = codes + (v0 + s) * F;
            std::uint32_t at[Lane] = {};
            unsigned active;
            do
            {
              active = 0;
#pragma GCC unroll 8
              for (std::size_t j = 0; j < Lane; ++j)
              {
                const FlatNode node = tree[at[j]];
                at[j] = node.child + (rows[j * F + node.feature] > node.threshold ? 1u : 0u);
                active |= node.leaf ^ 1u;
              }
            } while (active);
            float* a = acc.data() + s * Lz;
            for (std::size_t j = 0; j < Lane; ++j)
            {
              const float* p = leafValues + treeLeafValue[at[j]];
              for (std::size_t c = 0; c < Lz; ++c)
              {
                a[j * Lz + c] += p[c];
              }
            }
          }
          for (; s < nb; ++s)
          {
            const std::uint8_t* row = codes + (v0 + s) * F;
            std::uint32_t i = 0;
            while (!tree[i].leaf)
            {
              i = tree[i].child + (row[tree[i].feature] > tree[i].threshold ? 1u : 0u);
            }
            float* a = acc.data() + s * Lz;
            const float* p = leafValues + treeLeafValue[i];
            for (std::size_t c = 0; c < Lz; ++c)
            {
              a[c] += p[c];
            }
          }
        }
        for (std::size_t j = 0; j < nb; ++j)
        {
          float* a = acc.data() + j * static_cast<std::size_t>(L);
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
          if (out.label)
          {
            out.label[v] = first + 1;
          }
          if (out.confidence)
          {
            out.confidence[v] = p1;
          }
          if (out.uncertainty)
          {
            out.uncertainty[v] = 1.0f - (p1 - p2);
          }
        }
      }
    }
    progress.reportAndCheck(static_cast<double>(stage + 1) / static_cast<double>(stages));
  }
}

} // namespace forest
} // namespace sparsevr
