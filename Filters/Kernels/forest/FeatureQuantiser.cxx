#include "forest/FeatureQuantiser.h"

#include "common/Errors.h"
#include "common/FloatSort.h"
#include "common/Parallel.h"
#include "common/Random.h"

#include <algorithm>
#include <cmath>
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


// Code lookup through a uniform grid of cells over [first edge, last edge]: first[c] counts the
// edges that fall in cells before c, so a value in cell c has at least that code and only the
// edges of its own cell remain to compare (usually none or one). Cells are computed with the
// same float arithmetic for edges and values, and that map is monotone, hence exact.
// Measured on 2M x 75 Gaussian values: 35 ns per value with a branchy binary search, 9 ns
// branch-free, about 2 ns with the grid.
struct CodeTable
{
  static constexpr int Cells = 2048;
  float lo = 0.0f;
  float scale = 0.0f;
  float top = 0.0f; // largest cell index, as float
  std::vector<float> e; // the edges, then +inf
  std::vector<std::uint8_t> first; // Cells + 1 entries

  explicit CodeTable(const std::vector<float>& edges)
    : e(edges)
  {
    const int k = static_cast<int>(edges.size());
    int cells = 1;
    if (k >= 2 && edges.back() > edges.front())
    {
      const float s = static_cast<float>(Cells) / (edges.back() - edges.front());
      if (std::isfinite(s) && s > 0.0f)
      {
        this->lo = edges.front();
        this->scale = s;
        cells = Cells;
      }
    }
    this->top = static_cast<float>(cells - 1);
    this->e.push_back(std::numeric_limits<float>::infinity());
    this->first.assign(static_cast<std::size_t>(cells + 1), 0);
    std::vector<int> perCell(static_cast<std::size_t>(cells), 0);
    for (float edge : edges)
    {
      ++perCell[static_cast<std::size_t>(this->cell(edge))];
    }
    for (int c = 0; c < cells; ++c)
    {
      this->first[static_cast<std::size_t>(c + 1)] =
        static_cast<std::uint8_t>(this->first[static_cast<std::size_t>(c)] + perCell[static_cast<std::size_t>(c)]);
    }
  }

  int cell(float v) const
  {
    float x = (v - this->lo) * this->scale;
    x = x >= 0.0f ? x : 0.0f; // also NaN (encode refuses NaN separately)
    x = x <= this->top ? x : this->top;
    return static_cast<int>(x);
  }

  std::uint8_t code(float v) const
  {
    const int c = this->cell(v);
    unsigned pos = this->first[static_cast<std::size_t>(c)];
    const unsigned stop = this->first[static_cast<std::size_t>(c) + 1];
    if (stop - pos <= 1)
    {
      return static_cast<std::uint8_t>(pos + static_cast<unsigned>((pos < stop) & (this->e[pos] <= v)));
    }
    while (pos < stop && this->e[pos] <= v)
    {
      ++pos;
    }
    return static_cast<std::uint8_t>(pos);
  }
};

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
  const long long F = static_cast<long long>(columns.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (long long f = 0; f < F; ++f)
  {
    const FeatureColumn& column = columns[static_cast<std::size_t>(f)];
    std::vector<float> sample;
    sample.reserve(m);
    for (std::size_t s = 0; s < m; ++s)
    {
      const std::size_t v = sampleVoxel(s, m, numberOfVoxels);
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
  std::vector<CodeTable> tables;
  tables.reserve(F);
  for (std::size_t f = 0; f < F; ++f)
  {
    tables.emplace_back(this->edges[f]);
  }
  // 1024 voxels: the block's codes (75 KB for 75 features) stay in L1/L2 while every feature
  // writes its byte of each row (4096 measured 2x slower: strided writes missed L1)
  constexpr std::size_t Block = 1024;
  const std::size_t n = end - begin;
  const std::size_t blocks = (n + Block - 1) / Block;
  // a few progress checkpoints, each a parallel region over blocks
  // progress checkpoints between parallel regions, each with enough blocks for every thread
  const std::size_t stages =
    std::max<std::size_t>(1, std::min<std::size_t>(32, blocks / (8 * static_cast<std::size_t>(maxThreads()))));
  std::size_t firstNaNVoxel = std::numeric_limits<std::size_t>::max();
  std::size_t firstNaNFeature = 0;
  for (std::size_t stage = 0; stage < stages; ++stage)
  {
    const long long b0 = static_cast<long long>(blocks * stage / stages);
    const long long b1 = static_cast<long long>(blocks * (stage + 1) / stages);
#pragma omp parallel for schedule(dynamic, 4)
    for (long long b = b0; b < b1; ++b)
    {
      const std::size_t v0 = begin + static_cast<std::size_t>(b) * Block;
      const std::size_t v1 = std::min(v0 + Block, end);
      std::uint8_t* out = codes + (v0 - begin) * F;
      bool nan = false;
      for (std::size_t f = 0; f < F; ++f)
      {
        const CodeTable& table = tables[f];
        const FeatureColumn& c = columns[f];
        if (c.f32)
        {
          const float* x = c.f32;
          for (std::size_t v = v0; v < v1; ++v)
          {
            nan |= x[v] != x[v];
            out[(v - v0) * F + f] = table.code(x[v]);
          }
        }
        else
        {
          const double* x = c.f64;
          for (std::size_t v = v0; v < v1; ++v)
          {
            nan |= x[v] != x[v];
            out[(v - v0) * F + f] = table.code(static_cast<float>(x[v]));
          }
        }
      }
      if (nan)
      {
        // find the first NaN of this block (voxel order, then feature order)
        bool found = false;
        for (std::size_t v = v0; v < v1 && !found; ++v)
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
