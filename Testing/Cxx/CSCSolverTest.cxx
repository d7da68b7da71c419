// Unit tests of the CSC solvers: the per-frequency solve, the operators' adjointness, lambda_max,
// ADMM convergence behaviour, objective values against an independent spatial evaluation, and
// reconstruction of synthesised signals.

#include "csc/ADMM.h"
#include "csc/ADMMSolve.h"
#include "csc/DictionaryLearning.h"
#include "csc/FFT.h"
#include "csc/SparseCoding.h"

#include "common/Random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <cmath>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::csc;

namespace
{
std::size_t idx(const Shape& g, int x, int y, int z)
{
  return (static_cast<std::size_t>(z) * g.ny + static_cast<std::size_t>(y)) * g.nx + static_cast<std::size_t>(x);
}

int wrap(int v, int n)
{
  return ((v % n) + n) % n;
}

// out = sum_k d_k * x_k, circular, centred atoms, in double: the textbook definition.
std::vector<double> spatialSynthesis(const Shape& g, const Dictionary& d, const std::vector<const float*>& maps)
{
  std::vector<double> out(g.count(), 0.0);
  const auto& s = d.support;
  for (int k = 0; k < d.count; ++k)
  {
    const float* x = maps[static_cast<std::size_t>(k)];
    const float* a = d.atom(k);
    for (int z = 0; z < g.nz; ++z)
      for (int y = 0; y < g.ny; ++y)
        for (int xx = 0; xx < g.nx; ++xx)
        {
          const float c = x[idx(g, xx, y, z)];
          if (c == 0.0f)
          {
            continue;
          }
          for (int cz = 0; cz < s[2]; ++cz)
            for (int cy = 0; cy < s[1]; ++cy)
              for (int cx = 0; cx < s[0]; ++cx)
              {
                const int px = wrap(xx + cx - s[0] / 2, g.nx);
                const int py = wrap(y + cy - s[1] / 2, g.ny);
                const int pz = wrap(z + cz - s[2] / 2, g.nz);
                out[idx(g, px, py, pz)] += static_cast<double>(c) *
                  a[(static_cast<std::size_t>(cz) * s[1] + static_cast<std::size_t>(cy)) * s[0] + static_cast<std::size_t>(cx)];
              }
        }
  }
  return out;
}

double spatialObjective(const Shape& g, const Dictionary& d, const std::vector<const float*>& maps,
  const std::vector<float>& signal, double lambda)
{
  const std::vector<double> r = spatialSynthesis(g, d, maps);
  double f = 0.0;
  for (std::size_t i = 0; i < g.count(); ++i)
  {
    const double e = r[i] - signal[i];
    f += e * e;
  }
  double l1 = 0.0;
  for (int k = 0; k < d.count; ++k)
  {
    for (std::size_t i = 0; i < g.count(); ++i)
    {
      l1 += std::fabs(static_cast<double>(maps[static_cast<std::size_t>(k)][i]));
    }
  }
  return 0.5 * f + lambda * l1;
}

// Sparse maps with `spikes` random nonzeros per atom of magnitude in [0.5, 1.5], random sign.
std::vector<std::vector<float>> randomMaps(const Shape& g, int K, int spikes, std::uint64_t seed)
{
  Rng rng(seed, 7);
  std::vector<std::vector<float>> maps(static_cast<std::size_t>(K), std::vector<float>(g.count(), 0.0f));
  for (auto& m : maps)
  {
    for (int s = 0; s < spikes; ++s)
    {
      const double v = 0.5 + rng.uniform();
      m[static_cast<std::size_t>(rng.below(g.count()))] = static_cast<float>(rng.uniform() < 0.5 ? -v : v);
    }
  }
  return maps;
}

std::vector<const float*> pointers(const std::vector<std::vector<float>>& maps)
{
  std::vector<const float*> p;
  for (const auto& m : maps)
  {
    p.push_back(m.data());
  }
  return p;
}

std::vector<float> synthesised(const Shape& g, const Dictionary& d, const std::vector<std::vector<float>>& maps,
  double noise, std::uint64_t seed)
{
  const std::vector<double> r = spatialSynthesis(g, d, pointers(maps));
  std::vector<float> s(g.count());
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    s[i] = static_cast<float>(r[i] + noise * hashNormal(seed, i));
  }
  return s;
}
} // namespace

TEST(CSCSolver, RankOneSolveResidualAtFloatPrecision)
{
  const Shape g(12, 10, 9);
  const int K = 7;
  SpectrumStack a(g, K), b(g, K), x(g, K);
  AlignedFloats s(g.bufferFloats());
  Rng rng(3, 1);
  for (int k = 0; k < K; ++k)
  {
    for (std::size_t j = 0; j < 2 * g.complexCount(); ++j)
    {
      a.spectrum(k)[j] = static_cast<float>(rng.normal());
      b.spectrum(k)[j] = static_cast<float>(rng.normal());
    }
  }
  for (std::size_t j = 0; j < 2 * g.complexCount(); ++j)
  {
    s.data()[j] = static_cast<float>(rng.normal());
  }
  for (double rho : { 0.05, 1.0, 30.0 })
  {
    for (int k = 0; k < K; ++k)
    {
      std::copy(b.spectrum(k), b.spectrum(k) + 2 * g.complexCount(), x.spectrum(k));
    }
    solveRankOne(a, s.data(), x, rho);
    const double rel = rankOneRelativeResidual(a, s.data(), b, x, rho);
    EXPECT_LT(rel, 2e-6) << "rho " << rho;
  }
}

TEST(CSCSolver, CorrelationIsTheAdjointOfSynthesis)
{
  const Shape g(16, 12, 10);
  const int K = 5;
  const Dictionary d = randomDictionary(K, { 5, 3, 4 }, 11, 0);
  SparseCoder coder(g, K);
  coder.setDictionary(d);
  Rng rng(5, 2);
  std::vector<std::vector<float>> x(static_cast<std::size_t>(K), std::vector<float>(g.count()));
  for (auto& m : x)
    for (float& v : m)
      v = static_cast<float>(rng.normal());
  std::vector<float> y(g.count());
  for (float& v : y)
    v = static_cast<float>(rng.normal());
  std::vector<float> dx(g.count());
  synthesize(coder.dictionarySpectra(), pointers(x), dx.data());
  std::vector<std::vector<float>> dty(static_cast<std::size_t>(K), std::vector<float>(g.count()));
  std::vector<float*> out;
  for (auto& m : dty)
    out.push_back(m.data());
  correlate(coder.dictionarySpectra(), y.data(), out);
  double lhs = 0.0, rhs = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < g.count(); ++i)
  {
    lhs += static_cast<double>(dx[i]) * y[i];
  }
  for (int k = 0; k < K; ++k)
    for (std::size_t i = 0; i < g.count(); ++i)
    {
      rhs += static_cast<double>(x[static_cast<std::size_t>(k)][i]) * dty[static_cast<std::size_t>(k)][i];
      scale += std::fabs(static_cast<double>(x[static_cast<std::size_t>(k)][i]) * dty[static_cast<std::size_t>(k)][i]);
    }
  EXPECT_LT(std::fabs(lhs - rhs), 1e-6 * scale) << lhs << " vs " << rhs;
  // and the FFT synthesis is the spatial convolution with centred atoms
  const std::vector<double> ref = spatialSynthesis(g, d, pointers(x));
  double err = 0.0, nrm = 0.0;
  for (std::size_t i = 0; i < g.count(); ++i)
  {
    err += (dx[i] - ref[i]) * (dx[i] - ref[i]);
    nrm += ref[i] * ref[i];
  }
  EXPECT_LT(std::sqrt(err / nrm), 1e-5);
}

namespace
{
struct Problem
{
  Shape grid;
  Dictionary atoms;
  std::vector<std::vector<float>> maps;
  std::vector<float> signal;
};

// A signal synthesised from 6 random 5x5x5 atoms and sparse maps, plus a little noise.
Problem plantedProblem(const Shape& g, double noise)
{
  Problem p;
  p.grid = g;
  p.atoms = randomDictionary(6, { 5, 5, 5 }, 21, 0);
  p.maps = randomMaps(g, 6, 25, 3);
  p.signal = synthesised(g, p.atoms, p.maps, noise, 17);
  return p;
}

bool allZero(const SparseCoder& c)
{
  for (int k = 0; k < c.atoms(); ++k)
  {
    for (std::size_t i = 0; i < c.shape().count(); ++i)
    {
      if (c.code(k)[i] != 0.0f)
      {
        return false;
      }
    }
  }
  return true;
}

// max_k max_p |sum_q d_k(q) s(p + q)| in double, straight from the definition
double spatialLambdaMax(const Shape& g, const Dictionary& d, const std::vector<float>& s)
{
  double best = 0.0;
  const auto& sz = d.support;
  for (int k = 0; k < d.count; ++k)
    for (int z = 0; z < g.nz; ++z)
      for (int y = 0; y < g.ny; ++y)
        for (int x = 0; x < g.nx; ++x)
        {
          double c = 0.0;
          for (int cz = 0; cz < sz[2]; ++cz)
            for (int cy = 0; cy < sz[1]; ++cy)
              for (int cx = 0; cx < sz[0]; ++cx)
              {
                c += static_cast<double>(d.atom(k)[(static_cast<std::size_t>(cz) * sz[1] + cy) * sz[0] + cx]) *
                  s[idx(g, wrap(x + cx - sz[0] / 2, g.nx), wrap(y + cy - sz[1] / 2, g.ny), wrap(z + cz - sz[2] / 2, g.nz))];
              }
          best = std::max(best, std::fabs(c));
        }
  return best;
}
} // namespace

// Residuals shared by both solvers: normalised by the larger primal norm and by ||u||, and the
// unnormalised values (the dual's times rho) when a normaliser is zero.
TEST(CSCSolver, ResidualsAreNormalisedUnlessTheirNormaliserIsZero)
{
  IterationRecord r;
  setResiduals(r, { 4.0, 16.0, 1.0, 9.0, 36.0 }, 2.0);
  EXPECT_DOUBLE_EQ(r.primalResidual, 1.0 / 4.0);
  EXPECT_DOUBLE_EQ(r.dualResidual, 3.0 / 6.0);
  EXPECT_DOUBLE_EQ(r.rho, 2.0);
  setResiduals(r, { 0.0, 0.0, 1.0, 9.0, 0.0 }, 2.0);
  EXPECT_DOUBLE_EQ(r.primalResidual, 1.0);
  EXPECT_DOUBLE_EQ(r.dualResidual, 6.0);
  EXPECT_EQ(sumOverAtoms(std::vector<std::array<double, 2>>{ { 1.0, 2.0 }, { 3.0, 4.0 } }), (std::array<double, 2>{ 4.0, 6.0 }));
}

// The ADMM driver: a step's statistics are recorded before the stopping tests, a zero solution
// is tested before convergence, progress is reported only for steps that did not stop the run,
// and the checkpoint runs before every step (its exception ends the run).
TEST(CSCSolver, ADMMDriverOwnsTheIterationsAndWhatStoppedThem)
{
  int steps = 0;
  int zeroAt = 0, convergedAt = 0;
  ADMMSolver solver;
  solver.step = [&]() {
    IterationRecord r;
    r.objective = ++steps;
    return r;
  };
  solver.zeroSolution = [&]() { return steps == zeroAt; };
  solver.converged = [&]() { return steps >= convergedAt; };
  std::vector<double> recorded;
  std::vector<int> progress;
  auto record = [&](const IterationRecord& r, int n) {
    recorded.push_back(r.objective);
    EXPECT_EQ(n, static_cast<int>(recorded.size()));
  };
  auto report = [&](int n) { progress.push_back(n); };

  convergedAt = 3;
  ADMMOutcome o = solveADMM(solver, 10, nullptr, record, report);
  EXPECT_EQ(o.stop, ADMMStop::Converged);
  EXPECT_EQ(o.iterations, 3);
  EXPECT_EQ(recorded, (std::vector<double>{ 1, 2, 3 }));
  EXPECT_EQ(progress, (std::vector<int>{ 1, 2 }));

  steps = 0, zeroAt = 2, convergedAt = 2, recorded.clear(), progress.clear();
  o = solveADMM(solver, 10, nullptr, record, report);
  EXPECT_EQ(o.stop, ADMMStop::ZeroSolution);
  EXPECT_EQ(o.iterations, 2);

  steps = 0, zeroAt = 0, convergedAt = 100, recorded.clear(), progress.clear();
  o = solveADMM(solver, 4, nullptr, record, report);
  EXPECT_EQ(o.stop, ADMMStop::IterationLimit);
  EXPECT_EQ(o.iterations, 4);
  EXPECT_EQ(progress, (std::vector<int>{ 1, 2, 3, 4 }));

  steps = 0, recorded.clear();
  int checks = 0;
  auto abortAtThird = [&]() {
    if (++checks == 3)
    {
      throw std::runtime_error("abort");
    }
  };
  EXPECT_THROW(solveADMM(solver, 10, abortAtThird, record, report), std::runtime_error);
  EXPECT_EQ(steps, 2);
}

TEST(CSCSolver, CodeIsZeroFromLambdaMaxOnAndNotBelow)
{
  const Problem p = plantedProblem(Shape(20, 18, 16), 0.05);
  SparseCoder coder(p.grid, p.atoms.count);
  coder.setSignal(p.signal.data());
  coder.setDictionary(p.atoms);
  coder.setScreening(true);
  const double lambdaMax = coder.lambdaMax();
  EXPECT_NEAR(lambdaMax, spatialLambdaMax(p.grid, p.atoms, p.signal), 1e-5 * lambdaMax);
  for (double factor : { 1.0, 1.001, 2.0 })
  {
    coder.setOptions(CodingOptions::codingDefaults(factor * lambdaMax));
    coder.reset();
    for (int it = 0; it < 20; ++it)
    {
      const IterationRecord r = coder.iterate();
      ASSERT_TRUE(coder.zeroSolution());
      ASSERT_TRUE(allZero(coder)) << "lambda = " << factor << " lambda_max, iteration " << it;
      EXPECT_EQ(r.regulariser, 0.0);
    }
  }
  coder.setOptions(CodingOptions::codingDefaults(0.98 * lambdaMax));
  coder.reset();
  for (int it = 0; it < 100; ++it)
  {
    coder.iterate();
  }
  EXPECT_FALSE(coder.zeroSolution());
  EXPECT_FALSE(allZero(coder));
}

// ADMM's objective is not monotone in general; with a fixed penalty large enough to keep each
// x-step near y (here SPORCO's 50 lambda + 1) and no relaxation it decreases at every iteration.
TEST(CSCSolver, FixedRhoWithoutRelaxationDecreasesTheObjective)
{
  const Problem p = plantedProblem(Shape(24, 24, 24), 0.05);
  SparseCoder coder(p.grid, p.atoms.count);
  coder.setSignal(p.signal.data());
  coder.setDictionary(p.atoms);
  for (double lambda : { 0.02, 0.05, 0.2 })
  {
    CodingOptions o = CodingOptions::codingDefaults(lambda);
    o.penalty.adaptive = false;
    o.relaxation = 1.0;
    o.rho = 50.0 * lambda + 1.0;
    coder.setOptions(o);
    coder.reset();
    double previous = coder.iterate().objective;
    const double first = previous;
    for (int it = 1; it < 150; ++it)
    {
      const IterationRecord r = coder.iterate();
      ASSERT_EQ(r.rho, o.rho);
      // float data summed in double: allow increases at the level of rounding only
      EXPECT_LE(r.objective, previous * (1.0 + 1e-6)) << "lambda " << lambda << " iteration " << it;
      previous = r.objective;
    }
    EXPECT_LT(previous, 0.8 * first);
  }
}

// From the default initial penalty and from ones 100 times too small or too large, residual
// balancing brings both normalised residuals below the tolerance.
TEST(CSCSolver, AdaptiveRhoBringsBothResidualsBelowTheTolerance)
{
  const Problem p = plantedProblem(Shape(24, 24, 24), 0.05);
  SparseCoder coder(p.grid, p.atoms.count);
  coder.setSignal(p.signal.data());
  coder.setDictionary(p.atoms);
  const double lambda = 0.05;
  for (double rho0 : { 0.0, 0.005, 50.0 })
  {
    for (double tolerance : { 1e-2, 1e-3 })
    {
      CodingOptions o = CodingOptions::codingDefaults(lambda);
      o.rho = rho0;
      coder.setOptions(o);
      coder.reset();
      const double initial = coder.rho();
      int used = 0;
      for (; used < 400 && !coder.converged(tolerance); ++used)
      {
        coder.iterate();
      }
      EXPECT_TRUE(coder.converged(tolerance)) << "rho0 " << rho0 << " after " << used << " iterations";
      EXPECT_LT(coder.last().primalResidual, tolerance);
      EXPECT_LT(coder.last().dualResidual, tolerance);
      if (rho0 > 0.0)
      {
        EXPECT_NE(coder.rho(), initial) << "a bad initial penalty is corrected";
      }
    }
  }
}

TEST(CSCSolver, ObjectiveAgreesWithASpatialDoublePrecisionEvaluation)
{
  const Problem p = plantedProblem(Shape(20, 22, 18), 0.1);
  SparseCoder coder(p.grid, p.atoms.count);
  coder.setSignal(p.signal.data());
  coder.setDictionary(p.atoms);
  const double lambda = 0.08;
  coder.setOptions(CodingOptions::codingDefaults(lambda));
  for (int it = 0; it < 40; ++it)
  {
    coder.iterate();
  }
  std::vector<std::vector<float>> codes(static_cast<std::size_t>(p.atoms.count));
  for (int k = 0; k < p.atoms.count; ++k)
  {
    codes[static_cast<std::size_t>(k)].assign(coder.code(k), coder.code(k) + p.grid.count());
  }
  const double reference = spatialObjective(p.grid, p.atoms, pointers(codes), p.signal, lambda);
  std::vector<std::vector<float>> responses(static_cast<std::size_t>(p.atoms.count), std::vector<float>(p.grid.count()));
  std::vector<float*> out;
  for (auto& r : responses)
    out.push_back(r.data());
  std::vector<float> sum(p.grid.count());
  double fidelity = 0.0;
  const double objective = coder.responses(out, sum.data(), &fidelity);
  EXPECT_NEAR(objective, reference, 1e-6 * reference);
  // the responses are the convolutions, their sum the reconstruction
  const std::vector<double> recon = spatialSynthesis(p.grid, p.atoms, pointers(codes));
  double err = 0.0, nrm = 0.0, fid = 0.0;
  for (std::size_t i = 0; i < p.grid.count(); ++i)
  {
    err += (sum[i] - recon[i]) * (sum[i] - recon[i]);
    nrm += recon[i] * recon[i];
    fid += (recon[i] - p.signal[i]) * (recon[i] - p.signal[i]);
  }
  EXPECT_LT(std::sqrt(err / nrm), 1e-5);
  EXPECT_NEAR(fidelity, 0.5 * fid, 1e-5 * fid);
  // the history's last objective (at x, SPORCO's default) is close to the one at y
  EXPECT_NEAR(coder.last().objective, reference, 0.05 * reference);
}

TEST(CSCSolver, SynthesisedSignalIsReconstructed)
{
  const Problem p = plantedProblem(Shape(24, 24, 24), 0.0);
  SparseCoder coder(p.grid, p.atoms.count);
  coder.setSignal(p.signal.data());
  coder.setDictionary(p.atoms);
  coder.setOptions(CodingOptions::codingDefaults(0.01));
  for (int it = 0; it < 300 && !coder.converged(1e-4); ++it)
  {
    coder.iterate();
  }
  std::vector<std::vector<float>> responses(static_cast<std::size_t>(p.atoms.count), std::vector<float>(p.grid.count()));
  std::vector<float*> out;
  for (auto& r : responses)
    out.push_back(r.data());
  // maps before responses() overwrite nothing (out does not alias the codes)
  double spikeErr = 0.0, spikeNorm = 0.0, offSupport = 0.0, total = 0.0;
  for (int k = 0; k < p.atoms.count; ++k)
    for (std::size_t i = 0; i < p.grid.count(); ++i)
    {
      const double truth = p.maps[static_cast<std::size_t>(k)][i];
      const double got = coder.code(k)[i];
      if (truth != 0.0)
      {
        spikeErr += (got - truth) * (got - truth);
        spikeNorm += truth * truth;
      }
      else
      {
        offSupport += std::fabs(got);
      }
      total += std::fabs(got);
    }
  std::vector<float> sum(p.grid.count());
  coder.responses(out, sum.data());
  double err = 0.0, nrm = 0.0;
  for (std::size_t i = 0; i < p.grid.count(); ++i)
  {
    err += (sum[i] - p.signal[i]) * (sum[i] - p.signal[i]);
    nrm += static_cast<double>(p.signal[i]) * p.signal[i];
  }
  EXPECT_LT(std::sqrt(err / nrm), 0.02);
  EXPECT_LT(std::sqrt(spikeErr / spikeNorm), 0.05); // the planted coefficients come back
  EXPECT_LT(offSupport, 0.01 * total);              // and little else
}

TEST(CSCSolver, CompactDualStaysWithinItsBound)
{
  const Problem p = plantedProblem(Shape(16, 16, 16), 0.05);
  SparseCoder coder(p.grid, p.atoms.count);
  coder.setSignal(p.signal.data());
  coder.setDictionary(p.atoms);
  coder.setOptions(CodingOptions::codingDefaults(0.1));
  for (int it = 0; it < 30; ++it)
  {
    coder.iterate();
    const double bound = 0.1 / coder.rho();
    double largest = 0.0;
    for (int k = 0; k < p.atoms.count; ++k)
      for (std::size_t i = 0; i < p.grid.count(); i += 7)
      {
        largest = std::max(largest, static_cast<double>(std::fabs(coder.dual(k, i))));
        if (coder.code(k)[i] != 0.0f)
        {
          // where y is nonzero, u sits on the bound with y's sign (optimality of the y-step)
          ASSERT_NEAR(coder.dual(k, i), std::copysign(bound, coder.code(k)[i]), 1e-6 * bound);
        }
      }
    ASSERT_LE(largest, bound * (1.0 + 1e-6));
  }
}
