#include "forest/TrainingSample.h"

#include "common/Communicator.h"
#include "common/Errors.h"

#include <algorithm>

namespace sparsevr
{
namespace forest
{

TrainingSample::TrainingSample(const int* seedLabels, const Extent& whole, std::vector<std::string> names,
  std::size_t sampleSize, std::size_t maxProbes)
  : Whole(whole)
  , Names(std::move(names))
{
  const std::size_t n = whole.count();
  this->Seeds = forest::seedVoxels(seedLabels, n, static_cast<int>(this->Names.size()));
  this->Probes = probeVoxels(this->Seeds.voxels, n, maxProbes);
  const std::size_t m = std::min(sampleSize < 1 ? std::size_t(1) : sampleSize, n);
  this->Samples.resize(m);
  for (std::size_t s = 0; s < m; ++s)
  {
    this->Samples[s] = FeatureQuantiser::sampleVoxel(s, m, n);
  }
  this->Wanted = this->Seeds.voxels;
  this->Wanted.insert(this->Wanted.end(), this->Probes.begin(), this->Probes.end());
  this->Wanted.insert(this->Wanted.end(), this->Samples.begin(), this->Samples.end());
  std::sort(this->Wanted.begin(), this->Wanted.end());
  this->Wanted.erase(std::unique(this->Wanted.begin(), this->Wanted.end()), this->Wanted.end());
  this->Values.assign(this->Wanted.size() * this->Names.size(), 0.0);
  this->Filled.assign(this->Wanted.size(), 0);
  this->Missing = this->Wanted.size();
}

std::size_t TrainingSample::slotOf(std::size_t voxel) const
{
  return static_cast<std::size_t>(std::lower_bound(this->Wanted.begin(), this->Wanted.end(), voxel) - this->Wanted.begin());
}

bool TrainingSample::wants(const Extent& extent) const
{
  const Extent part = extent.intersect(this->Whole);
  if (part.empty())
  {
    return false;
  }
  for (int k = part.lo(2); k <= part.hi(2); ++k)
    for (int j = part.lo(1); j <= part.hi(1); ++j)
    {
      const std::size_t first = this->Whole.index(part.lo(0), j, k);
      const std::size_t last = first + static_cast<std::size_t>(part.dim(0)) - 1;
      for (std::size_t w = this->slotOf(first); w < this->Wanted.size() && this->Wanted[w] <= last; ++w)
      {
        if (!this->Filled[w])
        {
          return true;
        }
      }
    }
  return false;
}

void TrainingSample::add(const std::vector<FeatureColumn>& columns, const Extent& extent)
{
  const std::size_t F = this->Names.size();
  if (columns.size() != F)
  {
    throw InputError("internal: " + std::to_string(columns.size()) + " feature columns for " + std::to_string(F) +
      " feature names");
  }
  const Extent part = extent.intersect(this->Whole);
  if (part.empty())
  {
    return;
  }
  for (int k = part.lo(2); k <= part.hi(2); ++k)
    for (int j = part.lo(1); j <= part.hi(1); ++j)
    {
      const std::size_t first = this->Whole.index(part.lo(0), j, k);
      const std::size_t last = first + static_cast<std::size_t>(part.dim(0)) - 1;
      for (std::size_t w = this->slotOf(first); w < this->Wanted.size() && this->Wanted[w] <= last; ++w)
      {
        if (this->Filled[w])
        {
          continue;
        }
        const int i = part.lo(0) + static_cast<int>(this->Wanted[w] - first);
        const std::size_t at = extent.index(i, j, k);
        for (std::size_t f = 0; f < F; ++f)
        {
          this->Values[w * F + f] = columns[f].at(at);
        }
        this->Filled[w] = 1;
        --this->Missing;
      }
    }
}

void TrainingSample::carryOver(const TrainingSample& earlier)
{
  const std::size_t F = this->Names.size();
  if (earlier.Names != this->Names || earlier.Whole != this->Whole)
  {
    return;
  }
  std::size_t o = 0;
  for (std::size_t w = 0; w < this->Wanted.size(); ++w)
  {
    while (o < earlier.Wanted.size() && earlier.Wanted[o] < this->Wanted[w])
    {
      ++o;
    }
    if (o < earlier.Wanted.size() && earlier.Wanted[o] == this->Wanted[w] && earlier.Filled[o] && !this->Filled[w])
    {
      std::copy_n(earlier.Values.begin() + static_cast<std::ptrdiff_t>(o * F), F,
        this->Values.begin() + static_cast<std::ptrdiff_t>(w * F));
      this->Filled[w] = 1;
      --this->Missing;
    }
  }
}

std::string TrainingSample::filledValues() const
{
  const std::size_t F = this->Names.size();
  ByteWriter out;
  out.put(static_cast<std::uint64_t>(F));
  for (std::size_t w = 0; w < this->Wanted.size(); ++w)
  {
    if (this->Filled[w])
    {
      out.put(static_cast<std::uint64_t>(this->Wanted[w]));
      for (std::size_t f = 0; f < F; ++f)
      {
        out.put(this->Values[w * F + f]);
      }
    }
  }
  return out.take();
}

void TrainingSample::addFilled(const std::string& values)
{
  const std::size_t F = this->Names.size();
  ByteReader in(values);
  if (in.get<std::uint64_t>() != F)
  {
    throw InputError("internal: a training sample of another number of features");
  }
  while (!in.atEnd())
  {
    const std::size_t voxel = static_cast<std::size_t>(in.get<std::uint64_t>());
    const std::size_t w = this->slotOf(voxel);
    const bool take = w < this->Wanted.size() && this->Wanted[w] == voxel && !this->Filled[w];
    for (std::size_t f = 0; f < F; ++f)
    {
      const double v = in.get<double>();
      if (take)
      {
        this->Values[w * F + f] = v;
      }
    }
    if (take)
    {
      this->Filled[w] = 1;
      --this->Missing;
    }
  }
}

FeatureQuantiser TrainingSample::quantiser() const
{
  if (!this->complete())
  {
    throw InputError("internal: the training sample misses " + std::to_string(this->Missing) + " voxels");
  }
  const std::size_t F = this->Names.size();
  std::vector<std::vector<float>> samples(F);
  for (std::size_t f = 0; f < F; ++f)
  {
    samples[f].reserve(this->Samples.size());
  }
  // as fit() reads them: each sample voxel's value as a float
  for (std::size_t v : this->Samples)
  {
    const std::size_t w = this->slotOf(v);
    for (std::size_t f = 0; f < F; ++f)
    {
      samples[f].push_back(static_cast<float>(this->Values[w * F + f]));
    }
  }
  return FeatureQuantiser::fromSamples(this->Names, std::move(samples));
}

SeedSet TrainingSample::seeds(const FeatureQuantiser& quantiser) const
{
  if (!this->complete())
  {
    throw InputError("internal: the training sample misses " + std::to_string(this->Missing) + " voxels");
  }
  const std::size_t F = this->Names.size();
  // the codes of a list of voxels, voxel-major, through encode() (its NaN refusal included)
  auto codesOf = [&](const std::vector<std::size_t>& voxels) {
    std::vector<std::vector<double>> values(F, std::vector<double>(voxels.size()));
    for (std::size_t i = 0; i < voxels.size(); ++i)
    {
      const std::size_t w = this->slotOf(voxels[i]);
      for (std::size_t f = 0; f < F; ++f)
      {
        values[f][i] = this->Values[w * F + f];
      }
    }
    std::vector<FeatureColumn> columns(F);
    for (std::size_t f = 0; f < F; ++f)
    {
      columns[f].f64 = values[f].data();
    }
    std::vector<std::uint8_t> rows(voxels.size() * F);
    quantiser.encode(columns, 0, voxels.size(), rows.data());
    return rows;
  };
  SeedSet s = this->Seeds;
  const std::vector<std::uint8_t> rows = codesOf(s.voxels);
  s.codes.resize(s.n * F);
  for (std::size_t i = 0; i < s.n; ++i)
  {
    for (std::size_t f = 0; f < F; ++f)
    {
      s.codes[f * s.n + i] = rows[i * F + f];
    }
  }
  s.probeRows = codesOf(this->Probes);
  s.probeCount = this->Probes.size();
  return s;
}

} // namespace forest
} // namespace sparsevr
