#include "csc/ADMM.h"

#include <algorithm>
#include <cstddef>

namespace sparsevr
{
namespace csc
{
namespace
{
// Frequencies per block: the K values of a and b for a block (2 x 24 x 256 x 8 bytes = 96 KiB)
// stay in L2 between the two sweeps over k, so each spectrum is read from memory once.
constexpr std::size_t FrequencyBlock = 256;

// One block of frequencies of solveRankOne; returns sum_f w_f |r_f|^2 for the block. AVX2 and
// baseline clones are dispatched at load time (same results for any thread count on a machine).
__attribute__((target_clones("avx2", "default"))) double solveBlock(const SpectrumStack& a, const float* s,
  SpectrumStack& b, const std::vector<int>& atoms, float frho, std::size_t j0, std::size_t n, int halfX, int nx)
{
  float accR[FrequencyBlock], accI[FrequencyBlock], nrm[FrequencyBlock];
  for (std::size_t j = 0; j < n; ++j)
  {
    accR[j] = 0.0f;
    accI[j] = 0.0f;
    nrm[j] = 0.0f;
  }
  for (int k : atoms)
  {
    const float* ak = a.spectrum(k) + 2 * j0;
    const float* bk = b.spectrum(k) + 2 * j0;
    for (std::size_t j = 0; j < n; ++j)
    {
      const float ar = ak[2 * j], ai = ak[2 * j + 1];
      const float br = bk[2 * j], bi = bk[2 * j + 1];
      accR[j] += ar * br - ai * bi;
      accI[j] += ar * bi + ai * br;
      nrm[j] += ar * ar + ai * ai;
    }
  }
  // r = (s - a^T b) / (rho + |a|^2), kept in acc
  const float* sj = s + 2 * j0;
  double residual = 0.0;
  int kx = static_cast<int>(j0 % static_cast<std::size_t>(halfX)); // (no division per frequency)
  for (std::size_t j = 0; j < n; ++j)
  {
    const float inv = 1.0f / (frho + nrm[j]);
    const float rr = (sj[2 * j] - accR[j]) * inv;
    const float ri = (sj[2 * j + 1] - accI[j]) * inv;
    accR[j] = rr;
    accI[j] = ri;
    residual += static_cast<double>(hermitianWeight(kx, nx)) * (static_cast<double>(rr) * rr + static_cast<double>(ri) * ri);
    kx = kx + 1 == halfX ? 0 : kx + 1;
  }
  for (int k : atoms)
  {
    const float* ak = a.spectrum(k) + 2 * j0;
    float* bk = b.spectrum(k) + 2 * j0;
    for (std::size_t j = 0; j < n; ++j)
    {
      const float ar = ak[2 * j], ai = ak[2 * j + 1];
      // conj(a) r
      bk[2 * j] += ar * accR[j] + ai * accI[j];
      bk[2 * j + 1] += ar * accI[j] - ai * accR[j];
    }
  }
  return residual;
}

// The sum of blockSum(j0, n) over the blocks [j0, j0 + n) of FrequencyBlock of the m frequencies,
// the blocks in parallel (when `work` is worth it) and their sums added in block order, so the
// total is the same for any thread count and any schedule. Blocks are handed out 8 at a time
// rather than in two static halves: with other jobs on the cores a descheduled thread left the
// other waiting at the end of its half (at 128^3 under load 2-5, perf: the main thread's largest
// share of waiting in libgomp, 1.1% of the samples, was at the end of this region).
template <typename BlockSum>
double sumOverFrequencyBlocks(std::size_t m, std::size_t work, const BlockSum& blockSum)
{
  const std::size_t blocks = (m + FrequencyBlock - 1) / FrequencyBlock;
  std::vector<double> partial(blocks, 0.0);
#pragma omp parallel for schedule(dynamic, 8) if (worthParallel(work))
  for (long long blk = 0; blk < static_cast<long long>(blocks); ++blk)
  {
    const std::size_t j0 = static_cast<std::size_t>(blk) * FrequencyBlock;
    const std::size_t n = j0 + FrequencyBlock < m ? FrequencyBlock : m - j0;
    partial[static_cast<std::size_t>(blk)] = blockSum(j0, n);
  }
  double total = 0.0;
  for (double p : partial)
  {
    total += p;
  }
  return total;
}
} // namespace

void setResiduals(IterationRecord& record, const ResidualSums& sums, double rho)
{
  const double primalNorm = std::max(std::sqrt(sums.xx), std::sqrt(sums.yy));
  const double dualNorm = std::sqrt(sums.uu);
  const double primal = std::sqrt(sums.xMinusY);
  const double dual = std::sqrt(sums.yChange);
  record.primalResidual = primalNorm > 0.0 ? primal / primalNorm : primal;
  record.dualResidual = dualNorm > 0.0 ? dual / dualNorm : rho * dual;
  record.rho = rho;
}

double solveRankOne(const SpectrumStack& a, const float* s, SpectrumStack& b, double rho,
  const std::vector<char>* active)
{
  const Shape& shape = a.shape();
  const std::size_t m = shape.complexCount();
  const int K = a.count();
  const int halfX = shape.halfX();
  std::vector<int> atoms;
  for (int k = 0; k < K; ++k)
  {
    if (!active || (*active)[static_cast<std::size_t>(k)])
    {
      atoms.push_back(k);
    }
  }
  const float frho = static_cast<float>(rho);
  return sumOverFrequencyBlocks(m, m * static_cast<std::size_t>(K), [&](std::size_t j0, std::size_t n) {
    return solveBlock(a, s, b, atoms, frho, j0, n, halfX, shape.nx) * rho * rho;
  });
}

double residualEnergy(const SpectrumStack& a, const float* s, const SpectrumStack& b)
{
  const Shape& shape = a.shape();
  const std::size_t m = shape.complexCount();
  const int K = a.count();
  const int halfX = shape.halfX();
  return sumOverFrequencyBlocks(m, m * static_cast<std::size_t>(K), [&](std::size_t j0, std::size_t n) {
    float accR[FrequencyBlock], accI[FrequencyBlock];
    for (std::size_t j = 0; j < n; ++j)
    {
      accR[j] = -s[2 * (j0 + j)];
      accI[j] = -s[2 * (j0 + j) + 1];
    }
    for (int k = 0; k < K; ++k)
    {
      const float* ak = a.spectrum(k) + 2 * j0;
      const float* bk = b.spectrum(k) + 2 * j0;
      for (std::size_t j = 0; j < n; ++j)
      {
        accR[j] += ak[2 * j] * bk[2 * j] - ak[2 * j + 1] * bk[2 * j + 1];
        accI[j] += ak[2 * j] * bk[2 * j + 1] + ak[2 * j + 1] * bk[2 * j];
      }
    }
    double e = 0.0;
    int kx = static_cast<int>(j0 % static_cast<std::size_t>(halfX));
    for (std::size_t j = 0; j < n; ++j)
    {
      e += static_cast<double>(hermitianWeight(kx, shape.nx)) *
        (static_cast<double>(accR[j]) * accR[j] + static_cast<double>(accI[j]) * accI[j]);
      kx = kx + 1 == halfX ? 0 : kx + 1;
    }
    return e;
  });
}

double rankOneRelativeResidual(const SpectrumStack& a, const float* s, const SpectrumStack& b,
  const SpectrumStack& x, double rho)
{
  const std::size_t m = a.shape().complexCount();
  const int K = a.count();
  double num = 0.0, den = 0.0;
  for (std::size_t j = 0; j < m; ++j)
  {
    double axR = 0.0, axI = 0.0; // a^T x
    for (int k = 0; k < K; ++k)
    {
      const double ar = a.spectrum(k)[2 * j], ai = a.spectrum(k)[2 * j + 1];
      const double xr = x.spectrum(k)[2 * j], xi = x.spectrum(k)[2 * j + 1];
      axR += ar * xr - ai * xi;
      axI += ar * xi + ai * xr;
    }
    const double sr = s[2 * j], si = s[2 * j + 1];
    for (int k = 0; k < K; ++k)
    {
      const double ar = a.spectrum(k)[2 * j], ai = a.spectrum(k)[2 * j + 1];
      const double xr = x.spectrum(k)[2 * j], xi = x.spectrum(k)[2 * j + 1];
      const double br = b.spectrum(k)[2 * j], bi = b.spectrum(k)[2 * j + 1];
      // lhs = conj(a) (a^T x) + rho x ; rhs = conj(a) s + rho b
      const double lr = ar * axR + ai * axI + rho * xr;
      const double li = ar * axI - ai * axR + rho * xi;
      const double rr = ar * sr + ai * si + rho * br;
      const double ri = ar * si - ai * sr + rho * bi;
      num += (lr - rr) * (lr - rr) + (li - ri) * (li - ri);
      den += rr * rr + ri * ri;
    }
  }
  return den > 0.0 ? std::sqrt(num / den) : std::sqrt(num);
}

} // namespace csc
} // namespace sparsevr
