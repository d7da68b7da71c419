#include "forest/ForestTrainer.h"

#include "common/Errors.h"
#include "common/Parallel.h"
#include "common/Random.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace sparsevr
{
namespace forest
{

namespace
{
// Adds voxel v of label c (not 0) to the seeds, or throws for a label that is not a class.
void addSeed(SeedSet& s, std::size_t v, int c, int& maxLabel)
{
  if (c < 0 || c > MaxClasses)
  {
    std::ostringstream msg;
    msg << "The seed array holds the label " << c << " at voxel " << v
        << "; seed labels must be 0 (not labeled) or classes 1.." << MaxClasses << ".";
    throw InputError(msg.str());
  }
  maxLabel = std::max(maxLabel, c);
  s.voxels.push_back(v);
}

// The per-class counts and labels of the seeds found, or the error of too few classes.
SeedSet& completeSeeds(SeedSet& s, const int* seedLabels, int maxLabel)
{
  if (s.voxels.empty())
  {
    throw InputError("The seed array labels no voxel (every value is 0 = not labeled). Draw strokes "
                     "of at least two classes (e.g. with Scribble or Seeds From Labels).");
  }
  s.numberOfClasses = maxLabel;
  s.perClass.assign(static_cast<std::size_t>(maxLabel), 0);
  for (std::size_t v : s.voxels)
  {
    ++s.perClass[static_cast<std::size_t>(seedLabels[v] - 1)];
  }
  int present = 0;
  for (std::size_t c : s.perClass)
  {
    present += c > 0;
  }
  if (present < 2)
  {
    std::ostringstream msg;
    msg << "The seeds hold only one class (" << maxLabel << ", " << s.voxels.size()
        << " voxels); a classifier needs seeds of at least two classes. Add strokes of another "
           "class (e.g. the background, class 1).";
    throw InputError(msg.str());
  }
  s.n = s.voxels.size();
  s.labels.resize(s.n);
  for (std::size_t i = 0; i < s.n; ++i)
  {
    s.labels[i] = static_cast<std::uint8_t>(seedLabels[s.voxels[i]] - 1);
  }
  return s;
}

// The seeds' codes (feature-major) and the probes spread over the whole volume.
SeedSet& addCodes(SeedSet& s, const std::uint8_t* volumeCodes, std::size_t numberOfVoxels, std::size_t maxProbes)
{
  const std::size_t F = static_cast<std::size_t>(s.numberOfFeatures);
  s.codes.resize(s.n * F);
  for (std::size_t i = 0; i < s.n; ++i)
  {
    const std::uint8_t* row = volumeCodes + s.voxels[i] * F;
    for (std::size_t f = 0; f < F; ++f)
    {
      s.codes[f * s.n + i] = row[f];
    }
  }
  for (std::size_t v : probeVoxels(s.voxels, numberOfVoxels, maxProbes))
  {
    s.probeRows.insert(s.probeRows.end(), volumeCodes + v * F, volumeCodes + (v + 1) * F);
    ++s.probeCount;
  }
  return s;
}

// The seeds inside `box` of labels laid out over `layout`, in voxel order (the box's rows are).
SeedSet seedVoxelsInBox(const int* seedLabels, const Extent& layout, const Extent& box, int numberOfFeatures)
{
  SeedSet s;
  s.numberOfFeatures = numberOfFeatures;
  int maxLabel = 0;
  const Extent inside = box.intersect(layout);
  for (int k = inside.lo(2); !inside.empty() && k <= inside.hi(2); ++k)
  {
    for (int j = inside.lo(1); j <= inside.hi(1); ++j)
    {
      const std::size_t first = layout.index(inside.lo(0), j, k);
      for (std::size_t v = first; v < first + static_cast<std::size_t>(inside.dim(0)); ++v)
      {
        if (seedLabels[v] != 0)
        {
          addSeed(s, v, seedLabels[v], maxLabel);
        }
      }
    }
  }
  return completeSeeds(s, seedLabels, maxLabel);
}
} // namespace

SeedSet seedVoxels(const int* seedLabels, std::size_t numberOfVoxels, int numberOfFeatures)
{
  SeedSet s;
  s.numberOfFeatures = numberOfFeatures;
  int maxLabel = 0;
  for (std::size_t v = 0; v < numberOfVoxels; ++v)
  {
    if (seedLabels[v] != 0)
    {
      addSeed(s, v, seedLabels[v], maxLabel);
    }
  }
  return completeSeeds(s, seedLabels, maxLabel);
}

std::vector<std::size_t> probeVoxels(
  const std::vector<std::size_t>& sortedSeedVoxels, std::size_t numberOfVoxels, std::size_t maxProbes)
{
  // probe q is the unlabeled voxel of rank u = q stride + stride / 2 (in voxel order): step
  // through the seeds to find the voxel of each rank
  std::vector<std::size_t> probes;
  const std::size_t unlabeled = numberOfVoxels - sortedSeedVoxels.size();
  if (maxProbes == 0 || unlabeled == 0)
  {
    return probes;
  }
  const std::size_t stride = std::max<std::size_t>(1, unlabeled / maxProbes);
  std::size_t seedsBefore = 0;
  for (std::size_t q = 0; q < maxProbes; ++q)
  {
    const std::size_t u = q * stride + stride / 2;
    if (u >= unlabeled)
    {
      break;
    }
    std::size_t v = u + seedsBefore;
    while (seedsBefore < sortedSeedVoxels.size() && sortedSeedVoxels[seedsBefore] <= v)
    {
      ++seedsBefore;
      v = u + seedsBefore;
    }
    probes.push_back(v);
  }
  return probes;
}

SeedSet gatherSeeds(const std::uint8_t* volumeCodes, std::size_t numberOfVoxels,
  int numberOfFeatures, const int* seedLabels, std::size_t maxProbes)
{
  SeedSet s = seedVoxels(seedLabels, numberOfVoxels, numberOfFeatures);
  return addCodes(s, volumeCodes, numberOfVoxels, maxProbes);
}

SeedSet gatherSeedsInBox(const std::uint8_t* volumeCodes, const Extent& layout, const Extent& labeledBox,
  int numberOfFeatures, const int* seedLabels, std::size_t maxProbes)
{
  SeedSet s = seedVoxelsInBox(seedLabels, layout, labeledBox, numberOfFeatures);
  return addCodes(s, volumeCodes, layout.count(), maxProbes);
}

namespace
{
constexpr int Bins = 256;

struct TrainedTree
{
  std::vector<FlatNode> nodes;
  std::vector<std::uint32_t> leafOf; // per node, index of its leaf (leaves only)
  std::vector<float> leafValues;     // L per leaf
  std::vector<std::uint64_t> inBag;  // bit i: seed i was drawn
  std::vector<double> importance;    // per feature, normalised to sum 1 (or all 0)
  int depth = 0;
};

// Adds the class distribution of the leaf that `row` (F codes) reaches in `tree` to votes[0..L).
void addLeafVotes(const TrainedTree& tree, const std::uint8_t* row, std::size_t L, double* votes)
{
  std::uint32_t at = 0;
  while (!tree.nodes[at].leaf)
  {
    at = tree.nodes[at].child + (row[tree.nodes[at].feature] > tree.nodes[at].threshold ? 1u : 0u);
  }
  const float* p = tree.leafValues.data() + static_cast<std::size_t>(tree.leafOf[at]) * L;
  for (std::size_t c = 0; c < L; ++c)
  {
    votes[c] += p[c];
  }
}

struct Split
{
  int feature = -1;
  int threshold = -1;
  int leftCode = -1, nextCode = -1; // the occupied codes either side of the split
  double score = -1.0; // sum_c L_c^2 / W_L + sum_c R_c^2 / W_R
};

class TreeBuilder
{
public:
  TreeBuilder(const SeedSet& s, const ForestParameters& p, const std::vector<double>& classWeight,
    const std::vector<std::vector<float>>& edges)
    : S(s)
    , Edges(edges)
    , P(p)
    , ClassWeight(classWeight)
    , L(s.numberOfClasses)
    , F(s.numberOfFeatures)
  {
    this->Hist.assign(static_cast<std::size_t>(Bins * L), 0);
    this->Keys.resize(SmallNode);
    this->LeftTotals.resize(static_cast<std::size_t>(L));
    this->Features.resize(static_cast<std::size_t>(F));
  }

  TrainedTree build(int treeIndex)
  {
    TrainedTree tree;
    const std::size_t n = this->S.n;
    // bootstrap: n draws with replacement
    Rng bootstrap(this->P.seed, 2 * static_cast<std::uint64_t>(treeIndex));
    // reused across trees: a fresh vector per tree cost page faults (mmap-sized allocations)
    std::vector<std::uint32_t>& draws = this->BootstrapDraws;
    draws.assign(n, 0);
    for (std::size_t k = 0; k < n; ++k)
    {
      ++draws[bootstrap.below(n)];
    }
    tree.inBag.assign((n + 63) / 64, 0);
    this->Index.clear();
    this->Label.clear();
    this->Draws.clear();
    for (std::size_t i = 0; i < n; ++i)
    {
      if (draws[i])
      {
        tree.inBag[i / 64] |= std::uint64_t(1) << (i % 64);
        this->Index.push_back(static_cast<std::uint32_t>(i));
        this->Label.push_back(this->S.labels[i]);
        this->Draws.push_back(draws[i]);
      }
    }
    this->Choice = Rng(this->P.seed, 2 * static_cast<std::uint64_t>(treeIndex) + 1);
    this->Mtry = featuresPerSplitOfTree(this->P.featuresPerSplit, this->F, treeIndex);
    std::iota(this->Features.begin(), this->Features.end(), 0);
    tree.importance.assign(static_cast<std::size_t>(this->F), 0.0);

    struct Task
    {
      std::size_t begin, end;
      int depth;
      std::uint32_t node;
      std::vector<double> totals;
    };
    std::vector<Task> stack;
    std::vector<double> rootTotals(static_cast<std::size_t>(this->L), 0.0);
    for (std::size_t k = 0; k < this->Index.size(); ++k)
    {
      rootTotals[this->Label[k]] += this->ClassWeight[this->Label[k]] * this->Draws[k];
    }
    tree.nodes.emplace_back();
    tree.leafOf.push_back(0);
    stack.push_back({ 0, this->Index.size(), 0, 0, rootTotals });
    while (!stack.empty())
    {
      Task task = std::move(stack.back());
      stack.pop_back();
      tree.depth = std::max(tree.depth, task.depth);
      const double W = std::accumulate(task.totals.begin(), task.totals.end(), 0.0);
      double parentScore = 0.0;
      int classesPresent = 0;
      for (double t : task.totals)
      {
        parentScore += t * t;
        classesPresent += t > 0.0;
      }
      parentScore = W > 0.0 ? parentScore / W : 0.0;
      const std::size_t m = task.end - task.begin;
      Split best;
      const bool mayGrow = (this->P.maxDepth <= 0 || task.depth < this->P.maxDepth) &&
        m >= 2 * static_cast<std::size_t>(std::max(1, this->P.minSamplesLeaf)) && classesPresent > 1;
      if (mayGrow)
      {
        best = this->findSplit(task.begin, task.end, task.totals, W);
      }
      // a split must lower the impurity (relative tolerance against rounding)
      if (best.feature < 0 || !(best.score > parentScore * (1.0 + 1e-12) + 1e-300))
      {
        FlatNode& leaf = tree.nodes[task.node];
        leaf.feature = 0;
        leaf.threshold = 255;
        leaf.leaf = 1;
        leaf.child = task.node;
        tree.leafOf[task.node] = static_cast<std::uint32_t>(tree.leafValues.size() / static_cast<std::size_t>(this->L));
        for (int c = 0; c < this->L; ++c)
        {
          tree.leafValues.push_back(W > 0.0 ? static_cast<float>(task.totals[static_cast<std::size_t>(c)] / W) : 0.0f);
        }
        continue;
      }
      tree.importance[static_cast<std::size_t>(best.feature)] += best.score - parentScore;
      // partition the node's seeds: code <= threshold to the left
      const std::uint8_t* column = this->S.codes.data() + static_cast<std::size_t>(best.feature) * this->S.n;
      std::size_t lo = task.begin, hi = task.end;
      std::vector<double> left(static_cast<std::size_t>(this->L), 0.0);
      while (lo < hi)
      {
        if (column[this->Index[lo]] <= best.threshold)
        {
          left[this->Label[lo]] += this->ClassWeight[this->Label[lo]] * this->Draws[lo];
          ++lo;
        }
        else
        {
          --hi;
          std::swap(this->Index[lo], this->Index[hi]);
          std::swap(this->Label[lo], this->Label[hi]);
          std::swap(this->Draws[lo], this->Draws[hi]);
        }
      }
      std::vector<double> right(static_cast<std::size_t>(this->L));
      for (int c = 0; c < this->L; ++c)
      {
        right[static_cast<std::size_t>(c)] = std::max(0.0, task.totals[static_cast<std::size_t>(c)] - left[static_cast<std::size_t>(c)]);
      }
      const std::uint32_t child = static_cast<std::uint32_t>(tree.nodes.size());
      {
        FlatNode& split = tree.nodes[task.node];
        split.feature = static_cast<std::uint16_t>(best.feature);
        split.threshold = static_cast<std::uint8_t>(best.threshold);
        split.leaf = 0;
        split.child = child;
      }
      tree.nodes.emplace_back();
      tree.nodes.emplace_back();
      tree.leafOf.push_back(0);
      tree.leafOf.push_back(0);
      stack.push_back({ lo, task.end, task.depth + 1, child + 1, std::move(right) });
      stack.push_back({ task.begin, lo, task.depth + 1, child, std::move(left) });
    }
    double total = 0.0;
    for (double v : tree.importance)
    {
      total += v;
    }
    if (total > 0.0)
    {
      for (double& v : tree.importance)
      {
        v /= total;
      }
    }
    return tree;
  }

private:
  // Best split over at most Mtry informative features drawn at random (features constant on
  // the node do not count, as in scikit-learn, so deep nodes still find a split).
  //
  // Class weights depend on the class only, so the histograms hold integers: per (bin, class)
  // one 64-bit word adds (1 << 32) + draws for each seed, counting distinct seeds (for the leaf
  // size) and bootstrap draws in one add; the weights multiply in at scan time. Nodes of at most
  // SmallNode seeds sort their few codes instead of touching 256 bins. (Measured on 168k seeds:
  // 161 ms per full-depth tree with weighted double histograms and a bin bitmap, 134 ms with
  // these and running sums of squares.)
  Split findSplit(std::size_t begin, std::size_t end, const std::vector<double>& totals, double W)
  {
    Split best;
    const std::size_t minLeaf = static_cast<std::size_t>(std::max(1, this->P.minSamplesLeaf));
    const std::size_t m = end - begin;
    const std::size_t Lz = static_cast<std::size_t>(this->L);
    const double* cw = this->ClassWeight.data();
    double totalSquares = 0.0;
    for (double t : totals)
    {
      totalSquares += t * t;
    }
    int evaluated = 0;
    double* left = this->LeftTotals.data();
    // running sums of squares of the left and right class weights make each candidate O(1)
    double wl = 0.0, sl = 0.0, sr = 0.0;
    std::size_t nl = 0;
    auto add = [&](std::size_t c, double w) {
      const double l = left[c], r = totals[c] - l;
      sl += w * (2.0 * l + w);
      sr += w * (w - 2.0 * r);
      left[c] = l + w;
      wl += w;
    };
    // A split between the occupied codes `leftCode` and `nextCode` is placed in the middle of
    // the gap (thresholdBetween), not against the left seeds: strokes are interior voxels, so
    // gaps between classes are wide, and a threshold at one side's edge would hand every voxel
    // in between to the other class.
    auto consider = [&](int f, int leftCode, int nextCode) {
      if (nl < minLeaf || m - nl < minLeaf)
      {
        return;
      }
      const double wr = W - wl;
      if (wl <= 0.0 || wr <= 0.0)
      {
        return;
      }
      const double score = sl / wl + sr / wr;
      if (score > best.score)
      {
        best.score = score;
        best.feature = f;
        best.leftCode = leftCode;
        best.nextCode = nextCode;
      }
    };
    for (int drawn = 0; drawn < this->F && evaluated < this->Mtry; ++drawn)
    {
      // partial Fisher-Yates: Features[drawn] becomes a random not-yet-drawn feature
      const std::size_t pick = drawn + static_cast<std::size_t>(this->Choice.below(static_cast<std::uint64_t>(this->F - drawn)));
      std::swap(this->Features[static_cast<std::size_t>(drawn)], this->Features[pick]);
      const int f = this->Features[static_cast<std::size_t>(drawn)];
      const std::uint8_t* column = this->S.codes.data() + static_cast<std::size_t>(f) * this->S.n;
      std::fill(left, left + Lz, 0.0);
      wl = 0.0;
      sl = 0.0;
      sr = totalSquares;
      nl = 0;
      if (m <= SmallNode)
      {
        std::uint32_t* keys = this->Keys.data();
        for (std::size_t k = begin; k < end; ++k)
        {
          keys[k - begin] = static_cast<std::uint32_t>(column[this->Index[k]]) << 16 | static_cast<std::uint32_t>(k - begin);
        }
        for (std::size_t a = 1; a < m; ++a)
        {
          const std::uint32_t key = keys[a];
          std::size_t b = a;
          for (; b > 0 && keys[b - 1] > key; --b)
          {
            keys[b] = keys[b - 1];
          }
          keys[b] = key;
        }
        if (keys[0] >> 16 == keys[m - 1] >> 16)
        {
          continue; // constant on this node
        }
        ++evaluated;
        for (std::size_t a = 0; a < m; ++a)
        {
          const std::size_t k = begin + (keys[a] & 0xFFFF);
          const std::uint8_t y = this->Label[k];
          add(y, cw[y] * this->Draws[k]);
          ++nl;
          if (a + 1 < m && keys[a + 1] >> 16 != keys[a] >> 16)
          {
            consider(f, static_cast<int>(keys[a] >> 16), static_cast<int>(keys[a + 1] >> 16));
          }
        }
        continue;
      }
      std::uint64_t* hist = this->Hist.data();
      unsigned lo = 255, hi = 0;
      for (std::size_t k = begin; k < end; ++k)
      {
        const unsigned b = column[this->Index[k]];
        hist[b * Lz + this->Label[k]] += (std::uint64_t(1) << 32) | this->Draws[k];
        lo = b < lo ? b : lo;
        hi = b > hi ? b : hi;
      }
      if (lo == hi)
      {
        std::fill(hist + lo * Lz, hist + (lo + 1) * Lz, 0);
        continue;
      }
      ++evaluated;
      for (unsigned b = lo; b <= hi; ++b)
      {
        std::uint64_t* h = hist + static_cast<std::size_t>(b) * Lz;
        std::uint64_t any = 0;
        for (std::size_t c = 0; c < Lz; ++c)
        {
          const std::uint64_t v = h[c];
          any |= v;
          if (v)
          {
            add(c, cw[c] * static_cast<double>(v & 0xFFFFFFFFu));
            nl += static_cast<std::size_t>(v >> 32);
            h[c] = 0;
          }
        }
        if (any && b < hi)
        {
          unsigned next = b + 1;
          while (next < hi && !this->occupied(hist + static_cast<std::size_t>(next) * Lz, Lz))
          {
            ++next;
          }
          consider(f, static_cast<int>(b), static_cast<int>(next));
        }
      }
    }
    if (best.feature >= 0)
    {
      best.threshold = this->thresholdBetween(best.feature, best.leftCode, best.nextCode);
    }
    return best;
  }

  // The code t in [a, b) ("code <= t" goes left, i.e. value < edges[t]) whose edge lies nearest
  // the midpoint of the values of bins a and b, as scikit-learn splits at the midpoint of two
  // values. The middle code instead (the middle voxel rank of the gap) leaned towards the rarer
  // class: for a thin bright structure in a large background most quantile bins of the gap hold
  // background values, so the structure shrank (Filter Bank Features on 10 synthetic cases and 2
  // volumes, 100 trees: mean Dice 0.604 with the middle code, 0.624 with the midpoint value,
  // scikit-learn on the same arrays 0.621).
  int thresholdBetween(int f, int a, int b) const
  {
    const std::vector<float>& e = this->Edges[static_cast<std::size_t>(f)];
    const int E = static_cast<int>(e.size());
    if (E == 0 || b - a <= 1)
    {
      return a;
    }
    // a bin's value: its edges' midpoint; the open end bins stand at their one edge
    auto centre = [&](int c) {
      if (c <= 0)
      {
        return static_cast<double>(e.front());
      }
      if (c >= E)
      {
        return static_cast<double>(e.back());
      }
      return 0.5 * (static_cast<double>(e[static_cast<std::size_t>(c - 1)]) + e[static_cast<std::size_t>(c)]);
    };
    const double mid = 0.5 * (centre(a) + centre(b));
    int best = a;
    double distance = std::numeric_limits<double>::infinity();
    for (int t = a; t < b && t < E; ++t)
    {
      const double d = std::fabs(static_cast<double>(e[static_cast<std::size_t>(t)]) - mid);
      if (d < distance)
      {
        distance = d;
        best = t;
      }
    }
    return best;
  }

  static bool occupied(const std::uint64_t* h, std::size_t L)
  {
    for (std::size_t c = 0; c < L; ++c)
    {
      if (h[c])
      {
        return true;
      }
    }
    return false;
  }

  const SeedSet& S;
  const std::vector<std::vector<float>>& Edges; // the quantiser's bin edges per feature
  const ForestParameters& P;
  const std::vector<double>& ClassWeight;
  const int L;
  const int F;
  int Mtry = 1;
  Rng Choice;
  static constexpr std::size_t SmallNode = 48;
  std::vector<std::uint32_t> BootstrapDraws; // per seed
  std::vector<std::uint32_t> Index;  // seeds of the nodes, partitioned in place
  std::vector<std::uint8_t> Label;   // their classes
  std::vector<std::uint32_t> Draws;  // their bootstrap draws
  std::vector<int> Features;
  std::vector<std::uint64_t> Hist;   // 256 x L: (distinct seeds << 32) + draws
  std::vector<std::uint32_t> Keys;   // small nodes: code << 16 | position
  std::vector<double> LeftTotals;
};

// Out-of-bag votes: each seed accumulates the leaf distributions of the trees that did not draw
// it, in tree order (so the sums do not depend on threads).
class OutOfBag
{
public:
  explicit OutOfBag(const SeedSet& s)
    : S(s)
    , Votes(s.n * static_cast<std::size_t>(s.numberOfClasses), 0.0)
    , Rows(s.n * static_cast<std::size_t>(s.numberOfFeatures))
  {
    const std::size_t F = static_cast<std::size_t>(s.numberOfFeatures);
    for (std::size_t f = 0; f < F; ++f)
    {
      for (std::size_t i = 0; i < s.n; ++i)
      {
        this->Rows[i * F + f] = s.codes[f * s.n + i];
      }
    }
  }

  void add(const std::vector<TrainedTree>& trees, std::size_t t0, std::size_t t1)
  {
    const std::size_t L = static_cast<std::size_t>(this->S.numberOfClasses);
    const std::size_t F = static_cast<std::size_t>(this->S.numberOfFeatures);
#pragma omp parallel for schedule(static)
    for (long long ii = 0; ii < static_cast<long long>(this->S.n); ++ii)
    {
      const std::size_t i = static_cast<std::size_t>(ii);
      const std::uint8_t* row = this->Rows.data() + i * F;
      double* votes = this->Votes.data() + i * L;
      for (std::size_t t = t0; t < t1; ++t)
      {
        const TrainedTree& tree = trees[t];
        if (tree.inBag[i / 64] >> (i % 64) & 1)
        {
          continue;
        }
        addLeafVotes(tree, row, L, votes);
      }
    }
  }

  // accuracy over seeds with at least one vote; NaN when none has
  double accuracy() const
  {
    const std::size_t L = static_cast<std::size_t>(this->S.numberOfClasses);
    std::size_t voted = 0, correct = 0;
    for (std::size_t i = 0; i < this->S.n; ++i)
    {
      const double* v = this->Votes.data() + i * L;
      std::size_t best = 0;
      double sum = 0.0;
      for (std::size_t c = 0; c < L; ++c)
      {
        sum += v[c];
        if (v[c] > v[best])
        {
          best = c;
        }
      }
      if (sum > 0.0)
      {
        ++voted;
        correct += best == this->S.labels[i];
      }
    }
    return voted ? static_cast<double>(correct) / static_cast<double>(voted)
                 : std::numeric_limits<double>::quiet_NaN();
  }

private:
  const SeedSet& S;
  std::vector<double> Votes;
  std::vector<std::uint8_t> Rows;
};

// Votes of all trees so far on the probe voxels, and how much the last batch changed the
// classes they get: the automatic size stops when the picture the user sees has settled.
class ProbeVotes
{
public:
  explicit ProbeVotes(const SeedSet& s)
    : S(s)
    , Votes(s.probeCount * static_cast<std::size_t>(s.numberOfClasses), 0.0)
    , Best(s.probeCount, -1)
  {
  }

  // The largest, over classes, of (probes that entered or left the class) / (probes of the
  // class), a class counting as at least 20 probes. Relative to each class and not to all
  // probes: a thin structure holds a few percent of the voxels, and its false positives shrink
  // batch after batch while the background's probes stay put (1 after the first batch).
  double add(const std::vector<TrainedTree>& trees, std::size_t t0, std::size_t t1)
  {
    const std::size_t L = static_cast<std::size_t>(this->S.numberOfClasses);
    const std::size_t F = static_cast<std::size_t>(this->S.numberOfFeatures);
    const std::size_t n = this->S.probeCount;
    if (n == 0)
    {
      return 0.0;
    }
    std::vector<int> previous = this->Best;
#pragma omp parallel for schedule(static)
    for (long long ii = 0; ii < static_cast<long long>(n); ++ii)
    {
      const std::size_t i = static_cast<std::size_t>(ii);
      const std::uint8_t* row = this->S.probeRows.data() + i * F;
      double* votes = this->Votes.data() + i * L;
      for (std::size_t t = t0; t < t1; ++t)
      {
        const TrainedTree& tree = trees[t];
        addLeafVotes(tree, row, L, votes);
      }
      int best = 0;
      for (std::size_t c = 1; c < L; ++c)
      {
        if (votes[c] > votes[best])
        {
          best = static_cast<int>(c);
        }
      }
      this->Best[i] = best;
    }
    std::vector<std::size_t> count(L, 0), moved(L, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
      ++count[static_cast<std::size_t>(this->Best[i])];
      if (previous[i] != this->Best[i])
      {
        ++moved[static_cast<std::size_t>(this->Best[i])];
        if (previous[i] >= 0)
        {
          ++moved[static_cast<std::size_t>(previous[i])];
        }
      }
    }
    double worst = 0.0;
    for (std::size_t c = 0; c < L; ++c)
    {
      if (moved[c] > 0)
      {
        worst = std::max(worst, static_cast<double>(moved[c]) / static_cast<double>(std::max<std::size_t>(count[c], 20)));
      }
    }
    return std::min(1.0, worst);
  }

private:
  const SeedSet& S;
  std::vector<double> Votes;
  std::vector<int> Best;
};
} // namespace

int featuresPerSplitOfTree(int featuresPerSplit, int numberOfFeatures, int treeIndex)
{
  const int F = std::max(1, numberOfFeatures);
  if (featuresPerSplit > 0)
  {
    return std::min(F, featuresPerSplit);
  }
  if (featuresPerSplit == MixedFeaturesPerSplit)
  {
    const int few = std::min(F, 2);
    const int many = std::min(F, std::max(2, F / 4));
    return treeIndex % 2 == 0 ? few : many;
  }
  return std::max(1, static_cast<int>(std::floor(std::sqrt(static_cast<double>(F)))));
}

ForestModel train(const FeatureQuantiser& quantiser, const SeedSet& seeds,
  const ForestParameters& parameters, const std::vector<std::string>& classNames,
  const ProgressRange& progress)
{
  const int F = seeds.numberOfFeatures;
  const int L = seeds.numberOfClasses;
  if (F != quantiser.numberOfFeatures())
  {
    throw InputError("internal: the seeds' features do not match the quantiser's");
  }
  if (F < 1)
  {
    throw InputError("No feature arrays to train on. Add feature arrays (e.g. from Intensity "
                     "Features or Hierarchical CSC Features) to the input.");
  }
  if (F > 65535)
  {
    throw InputError("The forest supports at most 65535 feature arrays.");
  }
  if (parameters.numberOfTrees < 0)
  {
    throw InputError("NumberOfTrees must be 0 (automatic) or a positive number of trees; got " +
      std::to_string(parameters.numberOfTrees) + ".");
  }
  if (parameters.maxDepth < 0)
  {
    throw InputError("MaxDepth must be 0 (unlimited) or positive; got " + std::to_string(parameters.maxDepth) + ".");
  }
  if (parameters.minSamplesLeaf < 1)
  {
    throw InputError("MinSamplesLeaf must be at least 1; got " + std::to_string(parameters.minSamplesLeaf) + ".");
  }
  if (parameters.featuresPerSplit < MixedFeaturesPerSplit)
  {
    throw InputError("FeaturesPerSplit must be 0 (the square root of the number of features), -1 (mixed: every other "
                     "tree draws 2 features per split, the others a quarter of them) or positive; got " +
      std::to_string(parameters.featuresPerSplit) + ".");
  }
  // a node splits only when it holds at least two leaves' worth of seeds: past half the seeds
  // no tree can split, and every voxel would get the seeds' class shares
  if (2 * static_cast<std::size_t>(parameters.minSamplesLeaf) > seeds.n)
  {
    throw InputError("MinSamplesLeaf " + std::to_string(parameters.minSamplesLeaf) + " is more than half of the " +
      std::to_string(seeds.n) + " seed voxels, so no tree could split and every voxel would get the same class. "
      "Use MinSamplesLeaf " + std::to_string(std::max<std::size_t>(1, seeds.n / 4)) +
      " or less (1, the default, grows full trees), or draw more strokes.");
  }
  if (L < 2 || L > MaxClasses)
  {
    throw InputError("internal: the seed set must have 2.." + std::to_string(MaxClasses) + " classes");
  }
  const bool automatic = parameters.numberOfTrees <= 0;
  const int maxTrees = automatic ? std::max(1, parameters.maxTrees) : parameters.numberOfTrees;
  if (maxTrees > 100000)
  {
    throw InputError("At most 100000 trees are supported.");
  }

  std::vector<double> classWeight(static_cast<std::size_t>(L), 1.0);
  if (parameters.balanceClasses)
  {
    int present = 0;
    for (std::size_t c : seeds.perClass)
    {
      present += c > 0;
    }
    for (int c = 0; c < L; ++c)
    {
      const std::size_t nc = seeds.perClass[static_cast<std::size_t>(c)];
      classWeight[static_cast<std::size_t>(c)] =
        nc ? static_cast<double>(seeds.n) / (static_cast<double>(present) * static_cast<double>(nc)) : 0.0;
    }
  }

  std::vector<TrainedTree> trees;
  trees.reserve(static_cast<std::size_t>(maxTrees));
  OutOfBag oob(seeds);
  ProbeVotes probes(seeds);
  ForestModel model;
  model.quantiser = quantiser;
  model.numberOfClasses = L;
  model.classNames = classNames;
  model.parameters = parameters;
  model.numberOfSeeds = seeds.n;
  model.seedsPerClass = seeds.perClass;

  // Batches: the automatic size needs the OOB accuracy after each; a fixed size uses them only
  // as progress checkpoints.
  // Checkpoints cost a barrier each, and a barrier waits for a descheduled thread on a busy
  // machine (measured: 100 trees on 1,100 seeds took 0.36 s in 20 batches, 0.01 s in one), so
  // small jobs get few: about one per 200,000 seed-trees, at most 20.
  const double work = static_cast<double>(seeds.n) * static_cast<double>(maxTrees);
  const int checkpoints = static_cast<int>(std::max(1.0, std::min(20.0, work / 200000.0)));
  const int batch = automatic ? std::max(1, parameters.batchTrees)
                              : std::max(2 * maxThreads(), (maxTrees + checkpoints - 1) / checkpoints);
  double previous = -1.0;
  while (static_cast<int>(trees.size()) < maxTrees)
  {
    const int t0 = static_cast<int>(trees.size());
    const int t1 = std::min(maxTrees, t0 + batch);
    trees.resize(static_cast<std::size_t>(t1));
#pragma omp parallel
    {
      TreeBuilder builder(seeds, parameters, classWeight, quantiser.edges);
#pragma omp for schedule(dynamic, 1)
      for (int t = t0; t < t1; ++t)
      {
        trees[static_cast<std::size_t>(t)] = builder.build(t);
      }
    }
    oob.add(trees, static_cast<std::size_t>(t0), static_cast<std::size_t>(t1));
    const double accuracy = oob.accuracy();
    double changed = 0.0;
    if (automatic)
    {
      changed = probes.add(trees, static_cast<std::size_t>(t0), static_cast<std::size_t>(t1));
      model.oobCurve.push_back(accuracy);
      model.probeChangeCurve.push_back(changed);
    }
    progress.reportAndCheck(static_cast<double>(t1) / static_cast<double>(maxTrees));
    if (automatic && previous >= 0.0 && std::isfinite(accuracy) &&
      accuracy - previous < parameters.oobTolerance && changed < parameters.probeTolerance)
    {
      break;
    }
    if (std::isfinite(accuracy))
    {
      previous = accuracy;
    }
  }
  model.oobAccuracy = oob.accuracy();

  // flatten
  model.importance.assign(static_cast<std::size_t>(F), 0.0);
  std::size_t totalNodes = 0, totalLeafValues = 0;
  for (const auto& t : trees)
  {
    totalNodes += t.nodes.size();
    totalLeafValues += t.leafValues.size();
  }
  if (totalNodes > std::numeric_limits<std::uint32_t>::max() ||
    totalLeafValues > std::numeric_limits<std::uint32_t>::max())
  {
    throw InputError("The forest is too large to store; limit MaxDepth or raise MinSamplesLeaf.");
  }
  model.nodes.reserve(totalNodes);
  model.leafValue.reserve(totalNodes);
  model.leafValues.reserve(totalLeafValues);
  model.treeBegin.push_back(0);
  for (const auto& t : trees)
  {
    const std::uint32_t valueBase = static_cast<std::uint32_t>(model.leafValues.size());
    for (std::size_t k = 0; k < t.nodes.size(); ++k)
    {
      model.nodes.push_back(t.nodes[k]);
      model.leafValue.push_back(t.nodes[k].leaf ? valueBase + t.leafOf[k] * static_cast<std::uint32_t>(L) : 0u);
    }
    model.leafValues.insert(model.leafValues.end(), t.leafValues.begin(), t.leafValues.end());
    model.treeBegin.push_back(static_cast<std::uint32_t>(model.nodes.size()));
    model.treeDepth.push_back(static_cast<std::uint16_t>(std::min(t.depth, 65535)));
    for (int f = 0; f < F; ++f)
    {
      model.importance[static_cast<std::size_t>(f)] += t.importance[static_cast<std::size_t>(f)];
    }
  }
  double total = 0.0;
  for (double v : model.importance)
  {
    total += v;
  }
  if (total > 0.0)
  {
    for (double& v : model.importance)
    {
      v /= total;
    }
  }
  return model;
}

} // namespace forest
} // namespace sparsevr
