#include "forest/FeatureQuantiser.h"

#include "common/Errors.h"
#include "common/FloatSort.h"
#include "common/Parallel.h"
#include "common/Random.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

namespace sparsevr
{
namespace forest
{
namespace
{
constexpr int Bins = FeatureQuantiser::MaxEdges + 1;
constexpr int QuantileBins = Bins / 2; // edges at quantiles of the sample
constexpr int ValueBins = Bins / 2;    // edges evenly spaced in value


// Order-preserving integer of a float: for non-NaN values, a <= b implies key(a) <= key(b).
// -0 and the denormals count as 0 (so -0 and +0, which compare equal, share a key; and a
// thread that treats denormals as zero compares them as their keys say).
inline std::uint32_t orderedKey(float v)
{
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  bits = (bits & 0x7FFFFFFFu) < 0x00800000u ? 0u : bits;
  return bits ^ (static_cast<std::uint32_t>(static_cast<std::int32_t>(bits) >> 31) | 0x80000000u);
}

// Code lookup of one feature: a value's cell in a grid over [first edge, last edge] gives the
// edges below it (first[cell], the edges of the cells before), and only the few edges of its own
// cell remain to compare. Any non-decreasing map of values to cells is exact: an edge <= v lies
// in v's cell or before it, an edge in a later cell is > v. Two maps are tried, the cell count
// grown from MinCells until the fullest cell holds few edges, and the cheaper one kept:
// - Linear: cells evenly spaced in value (float arithmetic, the same for edges and values).
//   Suits Gaussian-like features, whose edges are spread evenly.
// - Key: cells evenly spaced in orderedKey(), i.e. in the float's exponent and leading mantissa
//   bits, a logarithmic grid. Suits heavy tails (a structure tensor's eigenvalues, a
//   Laplacian's responses), whose quantile edges crowd into a few linear cells: on a log-normal
//   feature 50 of its 254 edges shared one of 4096 linear cells (searching them one by one took
//   34 ns a value), at most 2 a key cell.
// The lookups are scalar: AVX2 gathers from the same tables were no faster on this machine (an
// 8-lane gather took 4 ns, as long as 8 scalar loads).
struct CodeTable
{
  static constexpr int MinCells = 1024;
  static constexpr int MaxCells = 16384; // 16 KB of first[]: stays in L1/L2 over a block

  enum class Map
  {
    Linear,
    Key
  };
  Map map = Map::Linear;
  float lo = 0.0f, scale = 0.0f, top = 0.0f;               // Linear
  std::uint32_t keyLo = 0, keyHi = 0, shift = 0;           // Key
  int perCell = 0;                // most edges in one cell: compares a value needs (<= 3)
  int steps = 0;                  // or binary-search steps over 2^steps - 1 edges (more)
  std::vector<std::uint8_t> first; // per cell: edges in the cells before it
  std::vector<float> e;           // the edges, then NaN (never <= a value) as padding

  explicit CodeTable(const std::vector<float>& edges)
  {
    const int k = static_cast<int>(edges.size());
    int bestCost = std::numeric_limits<int>::max();
    for (int cells = MinCells; cells <= MaxCells && bestCost > 1; cells *= 2)
    {
      for (Map m : { Map::Linear, Map::Key })
      {
        CodeTable t;
        if (!t.configure(m, edges, cells))
        {
          continue;
        }
        // edges are ascending, so one cell's edges are consecutive
        int most = k > 0 ? 1 : 0;
        for (int i = 1, run = 1; i < k; ++i)
        {
          run = t.cell(edges[static_cast<std::size_t>(i)]) == t.cell(edges[static_cast<std::size_t>(i - 1)]) ? run + 1 : 1;
          most = std::max(most, run);
        }
        const int cost = most <= 3 ? most : stepsFor(most);
        if (cost < bestCost)
        {
          bestCost = cost;
          *this = t;
          this->perCell = most <= 3 ? most : 0;
          this->steps = most <= 3 ? 0 : cost;
        }
      }
    }
    const int cellCount = this->cellCount();
    this->first.assign(static_cast<std::size_t>(cellCount), 0);
    for (float edge : edges)
    {
      const int c = this->cell(edge);
      if (c + 1 < cellCount)
      {
        ++this->first[static_cast<std::size_t>(c + 1)];
      }
    }
    for (int c = 1; c < cellCount; ++c)
    {
      this->first[static_cast<std::size_t>(c)] =
        static_cast<std::uint8_t>(this->first[static_cast<std::size_t>(c)] + this->first[static_cast<std::size_t>(c - 1)]);
    }
    this->e = edges;
    this->e.resize(edges.size() + static_cast<std::size_t>(std::max(this->perCell, 1 << this->steps)),
      std::numeric_limits<float>::quiet_NaN());
  }

  // The map for `cells` cells. Linear falls back to a single cell where it cannot spread the
  // edges (fewer than two distinct, or a span beyond float's range); false: Key for no edges.
  bool configure(Map m, const std::vector<float>& edges, int cells)
  {
    this->map = m;
    if (edges.empty())
    {
      return m == Map::Linear; // one cell, no edges
    }
    if (m == Map::Linear)
    {
      if (edges.size() >= 2 && edges.back() > edges.front())
      {
        const float s = static_cast<float>(cells) / (edges.back() - edges.front());
        if (std::isfinite(s) && s > 0.0f)
        {
          this->lo = edges.front();
          this->scale = s;
          this->top = static_cast<float>(cells - 1);
          return true;
        }
      }
      this->top = 0.0f; // one cell
      return true;
    }
    this->keyLo = orderedKey(edges.front());
    this->keyHi = orderedKey(edges.back());
    this->shift = 0;
    while (((this->keyHi - this->keyLo) >> this->shift) >= static_cast<std::uint32_t>(cells))
    {
      ++this->shift;
    }
    return true;
  }

  static int stepsFor(int edgesInCell)
  {
    int s = 0;
    while ((1 << s) - 1 < edgesInCell)
    {
      ++s;
    }
    return s;
  }

  int cellCount() const
  {
    return this->map == Map::Linear ? static_cast<int>(this->top) + 1
                                    : static_cast<int>((this->keyHi - this->keyLo) >> this->shift) + 1;
  }

  static int linearCell(float v, float lo, float scale, float top)
  {
    float x = (v - lo) * scale;
    x = x >= 0.0f ? x : 0.0f; // also NaN (encode refuses NaN separately)
    x = x <= top ? x : top;
    return static_cast<int>(x);
  }

  static int keyCell(float v, std::uint32_t keyLo, std::uint32_t keyHi, std::uint32_t shift)
  {
    std::uint32_t k = orderedKey(v);
    k = k < keyLo ? keyLo : k;
    k = k > keyHi ? keyHi : k;
    return static_cast<int>((k - keyLo) >> shift);
  }

  int cell(float v) const
  {
    return this->map == Map::Linear ? linearCell(v, this->lo, this->scale, this->top)
                                    : keyCell(v, this->keyLo, this->keyHi, this->shift);
  }

  /// Cells of x[0, n) (a loop per map, which the compiler vectorises); true if any x is NaN.
  bool cells(const float* x, int n, std::int32_t* cell) const
  {
    int nan = 0;
    if (this->map == Map::Linear)
    {
      const float lo = this->lo, scale = this->scale, top = this->top;
      for (int i = 0; i < n; ++i)
      {
        nan |= x[i] != x[i];
        cell[i] = linearCell(x[i], lo, scale, top);
      }
    }
    else
    {
      const std::uint32_t keyLo = this->keyLo, keyHi = this->keyHi, shift = this->shift;
      for (int i = 0; i < n; ++i)
      {
        nan |= x[i] != x[i];
        cell[i] = keyCell(x[i], keyLo, keyHi, shift);
      }
    }
    return nan != 0;
  }

  /// Codes of x[0, n) from their cells.
  void codes(const float* x, const std::int32_t* cell, int n, std::uint8_t* out) const
  {
    switch (this->perCell > 0 || this->steps == 0 ? this->perCell : 3 + this->steps)
    {
      case 0: return this->compared<0>(x, cell, n, out);
      case 1: return this->compared<1>(x, cell, n, out);
      case 2: return this->compared<2>(x, cell, n, out);
      case 3: return this->compared<3>(x, cell, n, out);
      case 6: return this->searched<3>(x, cell, n, out);
      case 7: return this->searched<4>(x, cell, n, out);
      case 8: return this->searched<5>(x, cell, n, out);
      case 9: return this->searched<6>(x, cell, n, out);
      case 10: return this->searched<7>(x, cell, n, out);
      default: return this->searched<8>(x, cell, n, out);
    }
  }

  // The next Compares edges from the cell's first compared at once: the window may reach into
  // later cells' edges, which are > the value, or into the NaN padding.
  template <int Compares>
  void compared(const float* x, const std::int32_t* cell, int n, std::uint8_t* out) const
  {
    const std::uint8_t* f = this->first.data();
    const float* e = this->e.data();
    for (int i = 0; i < n; ++i)
    {
      const unsigned pos = f[cell[i]];
      unsigned code = pos;
      for (int j = 0; j < Compares; ++j)
      {
        code += static_cast<unsigned>(e[pos + static_cast<unsigned>(j)] <= x[i]);
      }
      out[i] = static_cast<std::uint8_t>(code);
    }
  }

  // Branch-free binary search over the 2^Steps - 1 edges from the cell's first (the edges <= a
  // value are a prefix of them).
  template <int Steps>
  void searched(const float* x, const std::int32_t* cell, int n, std::uint8_t* out) const
  {
    const std::uint8_t* f = this->first.data();
    const float* e = this->e.data();
    for (int i = 0; i < n; ++i)
    {
      unsigned pos = f[cell[i]];
      for (unsigned h = 1u << (Steps - 1); h; h >>= 1)
      {
        pos += static_cast<unsigned>(e[pos + h - 1] <= x[i]) * h;
      }
      out[i] = static_cast<std::uint8_t>(pos);
    }
  }

private:
  CodeTable() = default;
};

// Voxels per block of encode(): each feature's codes of a block go to a tile, feature-major
// (contiguous writes, the cells computed by a vectorised loop), and the tile is transposed into
// the block's voxel-major rows (writing each code straight to its row, stride F, missed L1 once a
// block's rows outgrew it). A third of the time goes into waiting for the feature values (perf),
// a third into the lookups: one thread at 128^3 x 50 Gaussian features encoded 548, 597 and 437 M
// values/s with blocks of 512, 1024 and 2048 voxels (prefetching by hand the next block's values,
// or the next feature's, did not help).
constexpr std::size_t EncodeBlock = 1024;

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "transpose8x8 assumes that byte j of a loaded 64-bit word is the byte at address j"
#endif

// 8x8 bytes: r[i] byte j becomes r[j] byte i (2x2 block swaps of 1, 2 and 4 bytes).
inline void transpose8x8(std::uint64_t r[8])
{
  for (int i = 0; i < 8; i += 2)
  {
    const std::uint64_t a = r[i], b = r[i + 1];
    r[i] = (a & 0x00FF00FF00FF00FFull) | ((b << 8) & 0xFF00FF00FF00FF00ull);
    r[i + 1] = ((a >> 8) & 0x00FF00FF00FF00FFull) | (b & 0xFF00FF00FF00FF00ull);
  }
  for (int i : { 0, 1, 4, 5 })
  {
    const std::uint64_t a = r[i], b = r[i + 2];
    r[i] = (a & 0x0000FFFF0000FFFFull) | ((b << 16) & 0xFFFF0000FFFF0000ull);
    r[i + 2] = ((a >> 16) & 0x0000FFFF0000FFFFull) | (b & 0xFFFF0000FFFF0000ull);
  }
  for (int i = 0; i < 4; ++i)
  {
    const std::uint64_t a = r[i], b = r[i + 4];
    r[i] = (a & 0x00000000FFFFFFFFull) | (b << 32);
    r[i + 4] = (a >> 32) | (b & 0xFFFFFFFF00000000ull);
  }
}

// tile[f * stride + i] (features x m voxels) into rows[i * F + f]
void transposeTile(const std::uint8_t* tile, std::size_t stride, std::size_t F, int m, std::uint8_t* rows)
{
  const std::size_t voxels = static_cast<std::size_t>(m);
  const std::size_t v8 = voxels / 8 * 8, f8 = F / 8 * 8;
  for (std::size_t i0 = 0; i0 < v8; i0 += 8)
  {
    for (std::size_t f0 = 0; f0 < f8; f0 += 8)
    {
      std::uint64_t r[8];
      for (std::size_t k = 0; k < 8; ++k)
      {
        std::memcpy(&r[k], tile + (f0 + k) * stride + i0, 8);
      }
      transpose8x8(r);
      for (std::size_t k = 0; k < 8; ++k)
      {
        std::memcpy(rows + (i0 + k) * F + f0, &r[k], 8);
      }
    }
    for (std::size_t f = f8; f < F; ++f)
    {
      for (std::size_t i = i0; i < i0 + 8; ++i)
      {
        rows[i * F + f] = tile[f * stride + i];
      }
    }
  }
  for (std::size_t i = v8; i < voxels; ++i)
  {
    for (std::size_t f = 0; f < F; ++f)
    {
      rows[i * F + f] = tile[f * stride + i];
    }
  }
}

std::vector<float> edgesFromSample(std::vector<float>& sample)
{
  std::vector<float> edges;
  if (sample.empty())
  {
    return edges;
  }
  sortFloats(sample);
  const std::size_t m = sample.size();
  // distinct values and their counts
  std::vector<float> distinct;
  std::vector<std::size_t> firstIndex;
  for (std::size_t i = 0; i < m; ++i)
  {
    if (i == 0 || sample[i] != sample[i - 1])
    {
      distinct.push_back(sample[i]);
      firstIndex.push_back(i);
    }
  }
  firstIndex.push_back(m);
  if (distinct.size() <= static_cast<std::size_t>(Bins))
  {
    // every distinct value gets its own code
    edges.assign(distinct.begin() + 1, distinct.end());
    return edges;
  }
  // Half the edges at quantiles, half evenly spaced in value between the sample's extremes. A
  // value heavier than one bin also closes its bin right after itself (edge = next distinct
  // value), so it does not share a code with its neighbours.
  // Why not quantiles alone: where most voxels lie in a narrow band of values (a derivative's
  // rounding noise around 0 far from any structure, in a volume without noise), quantile edges
  // crowd into it and the gap between two classes' strokes, which holds few voxels, gets few
  // edges. A split can only fall on an edge, so its threshold landed far from the middle of the
  // gap, where scikit-learn's forest on the same features puts it. Filter Bank Features at 96^3,
  // 8 scenes at noise 0, 0.35 and 0.7, 3 forest seeds: mean Dice 0.740 with quantile edges, 0.741
  // with these, scikit-learn 0.737; but per case the two forests differed by 0.022 on average
  // (at most 0.107, Helix without noise: 0.812 against 0.919) and by 0.011 with these (at most
  // 0.036).
  const double binMass = static_cast<double>(m) / Bins;
  for (int k = 1; k < QuantileBins; ++k)
  {
    const float q = sample[static_cast<std::size_t>(static_cast<double>(k) * m / QuantileBins)];
    if (q > sample.front())
    {
      edges.push_back(q);
    }
  }
  const double lo = sample.front(), hi = sample.back();
  for (int k = 1; k < ValueBins; ++k)
  {
    const float v = static_cast<float>(lo + (hi - lo) * k / ValueBins);
    if (v > sample.front() && v <= sample.back())
    {
      edges.push_back(v);
    }
  }
  for (std::size_t d = 0; d + 1 < distinct.size(); ++d)
  {
    if (static_cast<double>(firstIndex[d + 1] - firstIndex[d]) > binMass)
    {
      edges.push_back(distinct[d + 1]);
      if (d > 0)
      {
        edges.push_back(distinct[d]);
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  if (edges.size() > static_cast<std::size_t>(FeatureQuantiser::MaxEdges))
  {
    // rare (many heavy values): keep an even subset
    std::vector<float> thinned;
    for (int k = 0; k < FeatureQuantiser::MaxEdges; ++k)
    {
      thinned.push_back(edges[static_cast<std::size_t>(static_cast<double>(k) * edges.size() / FeatureQuantiser::MaxEdges)]);
    }
    thinned.erase(std::unique(thinned.begin(), thinned.end()), thinned.end());
    edges.swap(thinned);
  }
  return edges;
}
} // namespace

FeatureQuantiser FeatureQuantiser::fit(const std::vector<FeatureColumn>& columns,
  const std::vector<std::string>& names, std::size_t numberOfVoxels, std::size_t sampleSize)
{
  if (columns.size() != names.size())
  {
    throw InputError("internal: feature names and columns differ in number");
  }
  FeatureQuantiser q;
  q.names = names;
  q.edges.resize(columns.size());
  if (numberOfVoxels == 0 || columns.empty())
  {
    return q;
  }
  const std::size_t m = std::min(sampleSize < 1 ? std::size_t(1) : sampleSize, numberOfVoxels);
  // the same voxels for every feature: sampleVoxel's 128-bit divisions once, not per feature
  std::vector<std::size_t> voxels(m);
#pragma omp parallel for schedule(static)
  for (long long s = 0; s < static_cast<long long>(m); ++s)
  {
    voxels[static_cast<std::size_t>(s)] = sampleVoxel(static_cast<std::size_t>(s), m, numberOfVoxels);
  }
  const long long F = static_cast<long long>(columns.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (long long f = 0; f < F; ++f)
  {
    const FeatureColumn& column = columns[static_cast<std::size_t>(f)];
    std::vector<float> sample;
    sample.reserve(m);
    for (std::size_t v : voxels)
    {
      const float x = static_cast<float>(column.at(v));
      if (std::isfinite(x))
      {
        sample.push_back(x);
      }
    }
    q.edges[static_cast<std::size_t>(f)] = edgesFromSample(sample);
  }
  return q;
}

FeatureQuantiser FeatureQuantiser::fromSamples(
  const std::vector<std::string>& names, std::vector<std::vector<float>> samples)
{
  if (samples.size() != names.size())
  {
    throw InputError("internal: feature names and samples differ in number");
  }
  FeatureQuantiser q;
  q.names = names;
  q.edges.resize(samples.size());
  const long long F = static_cast<long long>(samples.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (long long f = 0; f < F; ++f)
  {
    std::vector<float>& sample = samples[static_cast<std::size_t>(f)];
    sample.erase(std::remove_if(sample.begin(), sample.end(), [](float x) { return !std::isfinite(x); }), sample.end());
    q.edges[static_cast<std::size_t>(f)] = edgesFromSample(sample);
  }
  return q;
}

struct FeatureQuantiser::Lookup
{
  std::vector<std::vector<float>> edges; // what the tables were built from
  std::vector<CodeTable> tables;
};

std::shared_ptr<const FeatureQuantiser::Lookup> FeatureQuantiser::lookup() const
{
  std::shared_ptr<const Lookup> kept = std::atomic_load(&this->Tables);
  const auto sameBits = [](const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
  };
  if (kept && kept->edges.size() == this->edges.size() &&
    std::equal(kept->edges.begin(), kept->edges.end(), this->edges.begin(), sameBits))
  {
    return kept;
  }
  auto built = std::make_shared<Lookup>();
  built->edges = this->edges;
  built->tables.reserve(this->edges.size());
  for (const std::vector<float>& e : this->edges)
  {
    built->tables.emplace_back(e);
  }
  kept = built;
  std::atomic_store(&this->Tables, kept); // a concurrent encode() may build the same; either will do
  return kept;
}

void FeatureQuantiser::encode(const std::vector<FeatureColumn>& columns, std::size_t begin,
  std::size_t end, std::uint8_t* codes, const ProgressRange& progress) const
{
  const std::size_t F = this->names.size();
  if (columns.size() != F)
  {
    std::ostringstream msg;
    msg << "The quantiser was made for " << F << " features but " << columns.size()
        << " feature arrays were given.";
    throw InputError(msg.str());
  }
  if (end <= begin || F == 0)
  {
    return;
  }
  const std::shared_ptr<const Lookup> lookup = this->lookup();
  const std::vector<CodeTable>& tables = lookup->tables;
  const std::size_t n = end - begin;
  const std::size_t blocks = (n + EncodeBlock - 1) / EncodeBlock;
  // progress checkpoints between parallel regions, each with enough blocks for every thread
  const std::size_t stages =
    std::max<std::size_t>(1, std::min<std::size_t>(32, blocks / (64 * static_cast<std::size_t>(maxThreads()))));
  std::size_t firstNaNVoxel = std::numeric_limits<std::size_t>::max();
  std::size_t firstNaNFeature = 0;
  for (std::size_t stage = 0; stage < stages; ++stage)
  {
    const long long b0 = static_cast<long long>(blocks * stage / stages);
    const long long b1 = static_cast<long long>(blocks * (stage + 1) / stages);
    // one block (a row of a streamed extent) on the calling thread: waking the other thread cost
    // 5x the encoding of a 512-voxel row of 50 features on the loaded machine
#pragma omp parallel if (b1 - b0 > 1)
    {
      std::vector<std::uint8_t> tile(F * EncodeBlock); // tile[f * EncodeBlock + i]
      std::vector<std::int32_t> cell(EncodeBlock);
      std::vector<float> narrowed(EncodeBlock); // a double column's values as float
#pragma omp for schedule(dynamic, 16)
      for (long long b = b0; b < b1; ++b)
      {
        const std::size_t v0 = begin + static_cast<std::size_t>(b) * EncodeBlock;
        const int m = static_cast<int>(std::min(v0 + EncodeBlock, end) - v0);
        bool nan = false;
        for (std::size_t f = 0; f < F; ++f)
        {
          const float* x = columns[f].f32 ? columns[f].f32 + v0 : narrowed.data();
          if (!columns[f].f32)
          {
            const double* wide = columns[f].f64 + v0;
            for (int i = 0; i < m; ++i)
            {
              narrowed[static_cast<std::size_t>(i)] = static_cast<float>(wide[i]); // NaN stays NaN
            }
          }
          nan |= tables[f].cells(x, m, cell.data());
          tables[f].codes(x, cell.data(), m, tile.data() + f * EncodeBlock);
        }
        transposeTile(tile.data(), EncodeBlock, F, m, codes + (v0 - begin) * F);
        if (nan)
        {
          // find the first NaN of this block (voxel order, then feature order)
          bool found = false;
          for (std::size_t v = v0; v < v0 + static_cast<std::size_t>(m) && !found; ++v)
          {
            for (std::size_t f = 0; f < F && !found; ++f)
            {
              if (std::isnan(columns[f].at(v)))
              {
                found = true;
#pragma omp critical(sparsevr_quantiser_nan)
                if (v < firstNaNVoxel)
                {
                  firstNaNVoxel = v;
                  firstNaNFeature = f;
                }
              }
            }
          }
        }
      }
    }
    if (firstNaNVoxel != std::numeric_limits<std::size_t>::max())
    {
      std::ostringstream msg;
      msg << "Feature array '" << this->names[firstNaNFeature] << "' is NaN at voxel "
          << firstNaNVoxel << ". The forest needs finite features: fix or replace the NaN values "
          << "(e.g. with the Calculator filter) or leave this array out of FeatureArrays.";
      throw InputError(msg.str());
    }
    progress.reportAndCheck(static_cast<double>(stage + 1) / static_cast<double>(stages));
  }
}

std::size_t FeatureQuantiser::sampleVoxel(std::size_t s, std::size_t m, std::size_t n)
{
  if (m >= n)
  {
    return s;
  }
  // run [s n / m, (s + 1) n / m), a hashed offset inside it
  const std::size_t begin = static_cast<std::size_t>((static_cast<unsigned __int128>(s) * n) / m);
  const std::size_t end = static_cast<std::size_t>((static_cast<unsigned __int128>(s + 1) * n) / m);
  const std::size_t offset = static_cast<std::size_t>(hashUniform(0x5EEDF0E57ull, s) * static_cast<double>(end - begin));
  return begin + std::min(offset, end - begin - 1);
}

std::uint8_t FeatureQuantiser::code(int f, double value) const
{
  const auto& e = this->edges[static_cast<std::size_t>(f)];
  const float x = static_cast<float>(value);
  if (std::isnan(x))
  {
    return static_cast<std::uint8_t>(e.size());
  }
  return static_cast<std::uint8_t>(std::upper_bound(e.begin(), e.end(), x) - e.begin());
}

double FeatureQuantiser::edgeValue(int f, int t) const
{
  const auto& e = this->edges[static_cast<std::size_t>(f)];
  return t >= 0 && static_cast<std::size_t>(t) < e.size() ? static_cast<double>(e[static_cast<std::size_t>(t)])
                                                          : std::numeric_limits<double>::infinity();
}

} // namespace forest
} // namespace sparsevr
