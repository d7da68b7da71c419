#include "forest/DistributedForest.h"

#include "common/Errors.h"
#include "forest/ForestSerialisation.h"

#include <algorithm>
#include <numeric>
#include <sstream>

namespace sparsevr
{
namespace forest
{
namespace
{
std::array<int, 3> voxelOf(const Extent& whole, std::size_t v)
{
  const std::size_t nx = static_cast<std::size_t>(whole.dim(0)), ny = static_cast<std::size_t>(whole.dim(1));
  return { whole.lo(0) + static_cast<int>(v % nx), whole.lo(1) + static_cast<int>((v / nx) % ny),
    whole.lo(2) + static_cast<int>(v / (nx * ny)) };
}

// rank 0's verdict on every rank: InputError with its text when it is not empty
void raiseFromRoot(Communicator& comm, std::string error)
{
  comm.broadcast(error, 0);
  if (!error.empty())
  {
    throw InputError(error);
  }
}
} // namespace

FeatureQuantiser fitAcrossRanks(const std::vector<FeatureColumn>& columns, const std::vector<std::string>& names,
  const Extent& dataExtent, const PieceLayout& layout, Communicator& comm, std::size_t sampleSize)
{
  if (columns.size() != names.size())
  {
    throw InputError("internal: feature names and columns differ in number");
  }
  const Extent& whole = layout.whole();
  const std::size_t n = whole.count();
  const std::size_t F = columns.size();
  const std::size_t m = std::min(sampleSize < 1 ? std::size_t(1) : sampleSize, n);
  std::vector<float> values;
  for (std::size_t s = 0; s < m; ++s)
  {
    const auto ijk = voxelOf(whole, FeatureQuantiser::sampleVoxel(s, m, n));
    if (layout.owns(ijk[0], ijk[1], ijk[2]))
    {
      const std::size_t at = dataExtent.index(ijk[0], ijk[1], ijk[2]);
      for (std::size_t f = 0; f < F; ++f)
      {
        values.push_back(static_cast<float>(columns[f].at(at)));
      }
    }
  }
  ByteWriter out;
  out.putVector(values);
  const std::vector<std::string> parts = comm.gather(out.bytes(), 0);
  std::string packed;
  if (comm.rank() == 0)
  {
    std::vector<std::vector<float>> samples(F);
    for (const std::string& part : parts)
    {
      ByteReader in(part);
      const std::vector<float> theirs = in.getVector<float>();
      for (std::size_t i = 0; i + F <= theirs.size(); i += F)
      {
        for (std::size_t f = 0; f < F; ++f)
        {
          samples[f].push_back(theirs[i + f]);
        }
      }
    }
    const FeatureQuantiser q = FeatureQuantiser::fromSamples(names, std::move(samples));
    ByteWriter bins;
    for (const auto& e : q.edges)
    {
      bins.putVector(e);
    }
    packed = bins.take();
  }
  comm.broadcast(packed, 0);
  FeatureQuantiser q;
  q.names = names;
  ByteReader in(packed);
  for (std::size_t f = 0; f < F; ++f)
  {
    q.edges.push_back(in.getVector<float>());
  }
  return q;
}

SeedSet gatherSeedsAcrossRanks(const std::uint8_t* codes, const int* seedLabels, const Extent& dataExtent,
  const PieceLayout& layout, int numberOfFeatures, Communicator& comm, std::size_t maxProbes)
{
  const Extent& whole = layout.whole();
  const std::size_t F = static_cast<std::size_t>(numberOfFeatures);
  std::vector<std::uint64_t> voxels;
  std::vector<std::int32_t> labels;
  std::vector<std::uint8_t> rows;
  std::string error;
  layout.forEachOwnedRun(dataExtent, [&](int j, int k, int x0, int x1) {
    for (int x = x0; x <= x1 && error.empty(); ++x)
    {
      const std::size_t at = dataExtent.index(x, j, k);
      const int c = seedLabels[at];
      if (c == 0)
      {
        continue;
      }
      const std::size_t v = layout.wholeIndex(x, j, k);
      if (c < 0 || c > MaxClasses)
      {
        std::ostringstream msg;
        msg << "The seed array holds the label " << c << " at voxel " << v
            << "; seed labels must be 0 (not labeled) or classes 1.." << MaxClasses << ".";
        error = msg.str();
        return;
      }
      voxels.push_back(v);
      labels.push_back(c);
      rows.insert(rows.end(), codes + at * F, codes + (at + 1) * F);
    }
  });
  comm.raiseIfAny(error);

  ByteWriter out;
  out.putVector(voxels).putVector(labels).putVector(rows);
  const std::vector<std::string> parts = comm.gather(out.bytes(), 0);
  SeedSet s;
  s.numberOfFeatures = numberOfFeatures;
  std::vector<std::size_t> order;
  std::vector<std::uint64_t> allVoxels;
  std::vector<std::int32_t> allLabels;
  std::vector<std::uint8_t> allRows;
  if (comm.rank() == 0)
  {
    for (const std::string& part : parts)
    {
      ByteReader in(part);
      const auto v = in.getVector<std::uint64_t>();
      const auto l = in.getVector<std::int32_t>();
      const auto r = in.getVector<std::uint8_t>();
      allVoxels.insert(allVoxels.end(), v.begin(), v.end());
      allLabels.insert(allLabels.end(), l.begin(), l.end());
      allRows.insert(allRows.end(), r.begin(), r.end());
    }
    order.resize(allVoxels.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return allVoxels[a] < allVoxels[b]; });
    int maxLabel = 0;
    for (std::int32_t c : allLabels)
    {
      maxLabel = std::max(maxLabel, static_cast<int>(c));
    }
    s.numberOfClasses = maxLabel;
    s.perClass.assign(static_cast<std::size_t>(maxLabel), 0);
    for (std::int32_t c : allLabels)
    {
      ++s.perClass[static_cast<std::size_t>(c - 1)];
    }
    int present = 0;
    for (std::size_t c : s.perClass)
    {
      present += c > 0;
    }
    if (allVoxels.empty())
    {
      error = "The seed array labels no voxel (every value is 0 = not labeled). Draw strokes "
              "of at least two classes (e.g. with Scribble or Seeds From Labels).";
    }
    else if (present < 2)
    {
      std::ostringstream msg;
      msg << "The seeds hold only one class (" << maxLabel << ", " << allVoxels.size()
          << " voxels); a classifier needs seeds of at least two classes. Add strokes of another "
             "class (e.g. the background, class 1).";
      error = msg.str();
    }
  }
  raiseFromRoot(comm, error);

  // the counts on every rank
  ByteWriter counts;
  counts.put(static_cast<std::uint64_t>(allVoxels.size())).put(static_cast<std::int32_t>(s.numberOfClasses));
  counts.putVector(std::vector<std::uint64_t>(s.perClass.begin(), s.perClass.end()));
  std::string countBytes = counts.take();
  comm.broadcast(countBytes, 0);
  {
    ByteReader in(countBytes);
    s.n = static_cast<std::size_t>(in.get<std::uint64_t>());
    s.numberOfClasses = in.get<std::int32_t>();
    const auto perClass = in.getVector<std::uint64_t>();
    s.perClass.assign(perClass.begin(), perClass.end());
  }

  // rank 0 assembles the seeds as gatherSeeds does, and picks the probes
  std::string probeBytes;
  if (comm.rank() == 0)
  {
    s.voxels.resize(s.n);
    s.codes.resize(s.n * F);
    s.labels.resize(s.n);
    for (std::size_t i = 0; i < s.n; ++i)
    {
      const std::size_t from = order[i];
      s.voxels[i] = static_cast<std::size_t>(allVoxels[from]);
      s.labels[i] = static_cast<std::uint8_t>(allLabels[from] - 1);
      for (std::size_t f = 0; f < F; ++f)
      {
        s.codes[f * s.n + i] = allRows[from * F + f];
      }
    }
    ByteWriter probes;
    probes.putVector(probeVoxels(s.voxels, whole.count(), maxProbes));
    probeBytes = probes.take();
  }
  comm.broadcast(probeBytes, 0);
  ByteReader probeIn(probeBytes);
  const std::vector<std::size_t> probes = probeIn.getVector<std::size_t>();
  std::vector<std::uint64_t> mine;
  std::vector<std::uint8_t> mineRows;
  for (std::size_t q = 0; q < probes.size(); ++q)
  {
    const auto ijk = voxelOf(whole, probes[q]);
    if (layout.owns(ijk[0], ijk[1], ijk[2]))
    {
      const std::size_t at = dataExtent.index(ijk[0], ijk[1], ijk[2]);
      mine.push_back(q);
      mineRows.insert(mineRows.end(), codes + at * F, codes + (at + 1) * F);
    }
  }
  ByteWriter probeOut;
  probeOut.putVector(mine).putVector(mineRows);
  const std::vector<std::string> probeParts = comm.gather(probeOut.bytes(), 0);
  if (comm.rank() == 0)
  {
    s.probeCount = probes.size();
    s.probeRows.assign(probes.size() * F, 0);
    std::size_t received = 0;
    for (const std::string& part : probeParts)
    {
      ByteReader in(part);
      const auto which = in.getVector<std::uint64_t>();
      const auto r = in.getVector<std::uint8_t>();
      for (std::size_t i = 0; i < which.size(); ++i)
      {
        std::copy(r.begin() + static_cast<std::ptrdiff_t>(i * F), r.begin() + static_cast<std::ptrdiff_t>((i + 1) * F),
          s.probeRows.begin() + static_cast<std::ptrdiff_t>(which[i] * F));
      }
      received += which.size();
    }
    if (received != probes.size())
    {
      error = "internal: the ranks' pieces do not cover the whole volume (" + std::to_string(probes.size() - received) +
        " probe voxels lie on no rank)";
    }
  }
  raiseFromRoot(comm, error);
  return s;
}

void gatherSampleOnRoot(TrainingSample& sample, Communicator& comm, int root)
{
  const std::vector<std::string> parts = comm.gather(sample.filledValues(), root);
  for (int r = 0; comm.rank() == root && r < comm.size(); ++r)
  {
    if (r != root)
    {
      sample.addFilled(parts[static_cast<std::size_t>(r)]);
    }
  }
}

void broadcastModel(ForestModel& model, Communicator& comm, int root)
{
  std::string bytes;
  if (comm.rank() == root)
  {
    ByteWriter out;
    out.putString(modelBytes(model)).putVector(model.probeChangeCurve).put(model.parameters.probeTolerance);
    bytes = out.take();
  }
  comm.broadcast(bytes, root);
  if (comm.rank() != root)
  {
    ByteReader in(bytes);
    model = modelFromBytes(in.getString(), "the model from rank " + std::to_string(root));
    model.probeChangeCurve = in.getVector<double>();
    model.parameters.probeTolerance = in.get<double>();
  }
}

} // namespace forest
} // namespace sparsevr
