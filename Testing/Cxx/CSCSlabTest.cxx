// Unit tests of coding a grid whole on several ranks (threads here): the slab-split FFT against
// FFTW's 3D transform of the whole grid, and the slab-split ADMM coder against the one-process
// coder, iteration by iteration.

#include "common/Random.h"
#include "csc/Dictionary.h"
#include "csc/DictionaryLearning.h"
#include "csc/SlabFFT.h"
#include "csc/SparseCoding.h"

#include "ThreadCommunicator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::csc;

namespace
{
std::vector<float> randomVolume(const Shape& s, std::uint64_t seed)
{
  std::vector<float> v(s.count());
  std::uint64_t state = seed * 2654435761u + 1;
  for (float& x : v)
  {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    x = static_cast<float>((state >> 40) % 2001) / 1000.0f - 1.0f;
  }
  return v;
}

// A smooth volume with structure at a few scales (sparse coding of white noise says little).
std::vector<float> structuredVolume(const Shape& s)
{
  std::vector<float> v(s.count());
  std::size_t i = 0;
  for (int z = 0; z < s.nz; ++z)
    for (int y = 0; y < s.ny; ++y)
      for (int x = 0; x < s.nx; ++x, ++i)
      {
        const double r2 = (x - 9.0) * (x - 9.0) + (y - 7.0) * (y - 7.0) + (z - 6.0) * (z - 6.0);
        v[i] = static_cast<float>(std::exp(-r2 / 8.0) + 0.5 * std::sin(0.7 * x + 0.3 * z) * std::cos(0.5 * y));
      }
  return v;
}

Dictionary smoothDictionary(int atoms, const std::array<int, 3>& support)
{
  Dictionary d = randomDictionary(atoms, support, 3, 0);
  return d;
}
} // namespace

TEST(SlabFFT, ForwardMatchesTheWholeGridsTransformAndInverseRestoresIt)
{
  for (const Shape grid : { Shape(10, 9, 7), Shape(12, 5, 8), Shape(7, 6, 2) })
  {
    const std::vector<float> v = randomVolume(grid, 5);
    // the reference: FFTW's 3D transform of the whole grid, [kz][ky][kx]
    AlignedFloats whole(grid.bufferFloats());
    toPadded(grid, v.data(), whole.data());
    forward(plansFor(grid), whole.data());
    const int h = grid.halfX();
    for (int ranks : { 1, 2, 3 })
    {
      std::mutex failures;
      std::vector<std::string> problems;
      multirank::runRanks(ranks, [&](Communicator& comm) {
        SlabFFT slab(grid, comm);
        AlignedFloats b(slab.bufferFloats());
        const Shape local = slab.realShape();
        toPadded(local, v.data() + static_cast<std::size_t>(slab.z0()) * grid.nx * grid.ny, b.data());
        slab.forward(b.data());
        double worst = 0.0, scale = 0.0;
        for (int y = 0; y < slab.rows(); ++y)
          for (int z = 0; z < grid.nz; ++z)
            for (int kx = 0; kx < h; ++kx)
            {
              const std::size_t mine = (static_cast<std::size_t>(y) * grid.nz + z) * h + kx;
              const std::size_t ref = (static_cast<std::size_t>(z) * grid.ny + slab.y0() + y) * h + kx;
              for (int c = 0; c < 2; ++c)
              {
                worst = std::max(worst, std::fabs(static_cast<double>(b.data()[2 * mine + c]) - whole.data()[2 * ref + c]));
                scale = std::max(scale, std::fabs(static_cast<double>(whole.data()[2 * ref + c])));
              }
            }
        slab.inverse(b.data());
        double roundTrip = 0.0;
        for (int z = 0; z < slab.planes(); ++z)
          for (int y = 0; y < grid.ny; ++y)
            for (int x = 0; x < grid.nx; ++x)
            {
              const double back = b.data()[(static_cast<std::size_t>(z) * grid.ny + y) * grid.paddedRow() + x] / static_cast<double>(grid.count());
              roundTrip = std::max(roundTrip, std::fabs(back - v[((static_cast<std::size_t>(slab.z0()) + z) * grid.ny + y) * grid.nx + x]));
            }
        std::lock_guard<std::mutex> lock(failures);
        if (worst > 1e-5 * std::max(1.0, scale) || roundTrip > 1e-5)
        {
          problems.push_back("grid " + std::to_string(grid.nx) + "x" + std::to_string(grid.ny) + "x" + std::to_string(grid.nz) +
            " on " + std::to_string(ranks) + " ranks, rank " + std::to_string(comm.rank()) + ": spectrum off by " +
            std::to_string(worst) + ", round trip by " + std::to_string(roundTrip));
        }
      });
      for (const std::string& p : problems)
      {
        ADD_FAILURE() << p;
      }
    }
  }
}

TEST(SlabFFT, SplitsPlanesAndRowsEvenlyAndLeavesExtraRanksEmpty)
{
  std::vector<int> first, count;
  splitEvenly(10, 3, first, count);
  EXPECT_EQ(count, (std::vector<int>{ 4, 3, 3 }));
  EXPECT_EQ(first, (std::vector<int>{ 0, 4, 7 }));
  splitEvenly(2, 3, first, count);
  EXPECT_EQ(count, (std::vector<int>{ 1, 1, 0 }));
}

TEST(SlabCoder, EveryIterationMatchesTheOneProcessCoder)
{
  const Shape grid(16, 14, 12);
  const std::vector<float> v = structuredVolume(grid);
  const Dictionary d = smoothDictionary(4, { 5, 5, 5 });
  CodingOptions options = CodingOptions::codingDefaults(0.05);
  options.rho = 0.5;
  const int iterations = 12;

  SparseCoder whole(grid, 4);
  whole.setSignal(v.data());
  whole.setDictionary(d);
  whole.setOptions(options);
  std::vector<IterationRecord> reference;
  for (int it = 0; it < iterations; ++it)
  {
    reference.push_back(whole.iterate());
  }
  const double referenceLambdaMax = whole.lambdaMax();
  std::vector<std::vector<float>> referenceCodes;
  for (int k = 0; k < 4; ++k)
  {
    referenceCodes.emplace_back(whole.code(k), whole.code(k) + grid.count());
  }
  std::vector<std::vector<float>> referenceResponses(4, std::vector<float>(grid.count()));
  std::vector<float*> rp;
  for (auto& r : referenceResponses)
  {
    rp.push_back(r.data());
  }
  std::vector<float> referenceSum(grid.count());
  double referenceFidelity = 0.0;
  const double referenceObjective = whole.responses(rp, referenceSum.data(), &referenceFidelity);

  for (int ranks : { 2, 3 })
  {
    std::mutex lock;
    std::vector<std::string> problems;
    multirank::runRanks(ranks, [&](Communicator& comm) {
      SlabFFT slab(grid, comm);
      SparseCoder coder(slab, 4);
      const std::size_t offset = static_cast<std::size_t>(slab.z0()) * grid.nx * grid.ny;
      coder.setSignal(v.data() + offset);
      coder.setDictionary(d);
      coder.setOptions(options);
      std::vector<std::string> mine;
      for (int it = 0; it < iterations; ++it)
      {
        const IterationRecord r = coder.iterate();
        const IterationRecord& e = reference[static_cast<std::size_t>(it)];
        if (std::fabs(r.objective - e.objective) > 1e-4 * std::fabs(e.objective) ||
          std::fabs(r.primalResidual - e.primalResidual) > 1e-3 * e.primalResidual + 1e-6 ||
          std::fabs(r.dualResidual - e.dualResidual) > 1e-3 * e.dualResidual + 1e-6 || r.rho != e.rho)
        {
          mine.push_back("iteration " + std::to_string(it) + ": objective " + std::to_string(r.objective) + " against " +
            std::to_string(e.objective) + ", rho " + std::to_string(r.rho) + " against " + std::to_string(e.rho));
        }
      }
      if (std::fabs(coder.lambdaMax() - referenceLambdaMax) > 1e-5 * referenceLambdaMax)
      {
        mine.push_back("lambda_max " + std::to_string(coder.lambdaMax()) + " against " + std::to_string(referenceLambdaMax));
      }
      const std::size_t n = slab.realShape().count();
      double codeError = 0.0, codeScale = 0.0;
      for (int k = 0; k < 4; ++k)
        for (std::size_t i = 0; i < n; ++i)
        {
          codeError = std::max(codeError, std::fabs(static_cast<double>(coder.code(k)[i]) - referenceCodes[static_cast<std::size_t>(k)][offset + i]));
          codeScale = std::max(codeScale, std::fabs(static_cast<double>(referenceCodes[static_cast<std::size_t>(k)][offset + i])));
        }
      std::vector<std::vector<float>> responses(4, std::vector<float>(n));
      std::vector<float*> p;
      for (auto& r : responses)
      {
        p.push_back(r.data());
      }
      std::vector<float> sum(n);
      double fidelity = 0.0;
      const double objective = coder.responses(p, sum.data(), &fidelity);
      double responseError = 0.0;
      for (int k = 0; k < 4; ++k)
        for (std::size_t i = 0; i < n; ++i)
        {
          responseError = std::max(responseError, std::fabs(static_cast<double>(responses[static_cast<std::size_t>(k)][i]) - referenceResponses[static_cast<std::size_t>(k)][offset + i]));
        }
      if (codeError > 1e-4 * std::max(codeScale, 1e-3) || responseError > 1e-4 ||
        std::fabs(objective - referenceObjective) > 1e-4 * referenceObjective ||
        std::fabs(fidelity - referenceFidelity) > 1e-4 * referenceFidelity)
      {
        mine.push_back("codes off by " + std::to_string(codeError) + " (largest " + std::to_string(codeScale) + "), responses by " +
          std::to_string(responseError) + ", objective " + std::to_string(objective) + " against " + std::to_string(referenceObjective));
      }
      std::lock_guard<std::mutex> g(lock);
      for (const std::string& m : mine)
      {
        problems.push_back(std::to_string(ranks) + " ranks, rank " + std::to_string(comm.rank()) + ": " + m);
      }
    });
    for (const std::string& p : problems)
    {
      ADD_FAILURE() << p;
    }
  }
}
