#include "csc/DictionaryUpdate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace sparsevr
{
namespace csc
{
namespace
{
enum Sum : int
{
  DD = 0, // ||d||^2
  GG,     // ||g||^2
  DmG,    // ||d - g||^2
  GmGold, // ||g - g_prev||^2
  HH,     // ||h||^2
  SumCount
};

std::vector<int> compactMap(int n, int s)
{
  std::vector<int> m(static_cast<std::size_t>(n), -1);
  for (int a = 0; a < s; ++a)
  {
    const int x = (((a - s / 2) % n) + n) % n;
    m[static_cast<std::size_t>(x)] = a;
  }
  return m;
}
} // namespace

UpdateOptions UpdateOptions::learningDefaults()
{
  UpdateOptions o;
  o.sigma = 0.0;
  o.relaxation = 1.8;
  o.penalty = PenaltyPolicy::balancedEveryTenIterations();
  return o;
}

std::size_t DictionaryUpdater::bytes(const Shape& shape, int atoms)
{
  const std::size_t k = static_cast<std::size_t>(atoms);
  return 2 * k * bufferBytes(shape) + bufferBytes(shape) + k * shape.count() * sizeof(float);
}

DictionaryUpdater::DictionaryUpdater(
  const Shape& shape, const float* signal, const Dictionary& initial, const UpdateOptions& options)
  : Grid(shape)
  , K(initial.count)
  , N(shape.count())
  , Plans(&plansFor(shape))
  , A(shape, initial.count)
  , B(shape, initial.count)
  , Sf(shape.bufferFloats())
  , H(static_cast<std::size_t>(initial.count) * shape.count())
  , G(initial)
  , Active(static_cast<std::size_t>(initial.count), 1)
  , Options(options)
  , Sigma(options.sigma)
{
  for (int a = 0; a < 3; ++a)
  {
    if (initial.support[static_cast<std::size_t>(a)] > shape[a])
    {
      throw std::invalid_argument("DictionaryUpdater: atoms larger than the signal");
    }
  }
  toPadded(shape, signal, this->Sf.data());
  forward(*this->Plans, this->Sf.data());
  this->Offsets = supportOffsets(shape, initial.support);
  this->DenseOffsets.reserve(this->Offsets.size());
  const std::size_t row = shape.paddedRow();
  for (std::size_t o : this->Offsets)
  {
    this->DenseOffsets.push_back(o / row * static_cast<std::size_t>(shape.nx) + o % row);
  }
  this->CompactX = compactMap(shape.nx, initial.support[0]);
  this->CompactY = compactMap(shape.ny, initial.support[1]);
  this->CompactZ = compactMap(shape.nz, initial.support[2]);
  normaliseAtoms(this->G);
  // h = 0, so the first d-step's b is the spectrum of g
  const std::size_t sc = this->G.supportCount();
#pragma omp parallel for schedule(dynamic, 1) if (worthParallel(this->N * this->K))
  for (int k = 0; k < this->K; ++k)
  {
    embedAtom(shape, this->Offsets, this->G.atom(k), sc, this->B.real(k));
    forward(*this->Plans, this->B.real(k));
  }
}

void DictionaryUpdater::setCoefficients(
  const std::vector<const float*>& maps, const std::vector<char>& active)
{
  if (static_cast<int>(maps.size()) != this->K || static_cast<int>(active.size()) != this->K)
  {
    throw std::invalid_argument("DictionaryUpdater: one map per atom is required");
  }
  this->Active = active;
  std::vector<double> energy(static_cast<std::size_t>(this->K), 0.0);
#pragma omp parallel for schedule(dynamic, 1) if (worthParallel(this->N * this->K))
  for (int k = 0; k < this->K; ++k)
  {
    if (!this->Active[static_cast<std::size_t>(k)])
    {
      continue; // never read: solveRankOne skips inactive entries
    }
    const float* m = maps[static_cast<std::size_t>(k)];
    float* a = this->A.real(k);
    const std::size_t row = this->Grid.paddedRow();
    const std::size_t nx = static_cast<std::size_t>(this->Grid.nx);
    double e = 0.0;
    for (std::size_t r = 0; r < static_cast<std::size_t>(this->Grid.ny) * this->Grid.nz; ++r)
    {
      float er = 0.0f;
#pragma omp simd reduction(+ : er)
      for (std::size_t i = 0; i < nx; ++i)
      {
        const float v = m[r * nx + i];
        a[r * row + i] = v;
        er += v * v;
      }
      e += er;
    }
    energy[static_cast<std::size_t>(k)] = e;
    forward(*this->Plans, a);
  }
  if (this->Sigma <= 0.0)
  {
    // The d-step's curvature is sum_k |A_k(f)|^2, whose mean over frequencies is sum_k ||a_k||^2
    // (Parseval); starting the penalty at the per-atom share of it balances the data term and
    // the constraint, and residual balancing takes it from there.
    double total = 0.0;
    for (double e : energy)
    {
      total += e;
    }
    this->Sigma = total > 0.0 ? total / static_cast<double>(this->K) : 1.0;
  }
}

IterationRecord DictionaryUpdater::iterate()
{
  const double fidelity2N = solveRankOne(this->A, this->Sf.data(), this->B, this->Sigma, &this->Active);
  // h is stored unscaled by sigma's history: a penalty change rescales it here (factor 1/f)
  const float hScale = static_cast<float>(1.0 / this->PendingFactor);
  this->Sigma *= this->PendingFactor;
  this->PendingFactor = 1.0;

  const float alpha = static_cast<float>(this->Options.relaxation);
  const float beta = 1.0f - alpha;
  const float invN = 1.0f / static_cast<float>(this->N);
  const Shape g = this->Grid;
  const std::size_t row = g.paddedRow();
  const std::size_t nx = static_cast<std::size_t>(g.nx);
  const std::size_t sc = this->G.supportCount();
  const int sx = this->G.support[0], sy = this->G.support[1];
  std::vector<std::array<double, SumCount>> sums(static_cast<std::size_t>(this->K));

#pragma omp parallel for schedule(dynamic, 1) if (worthParallel(this->N * this->K))
  for (int k = 0; k < this->K; ++k)
  {
    float* b = this->B.real(k);
    float* h = this->H.data() + static_cast<std::size_t>(k) * this->N;
    float* gk = this->G.atom(k);
    inverse(*this->Plans, b);
    // norm of the projection's argument on the support
    double norm2 = 0.0;
    for (std::size_t i = 0; i < sc; ++i)
    {
      const float v = alpha * b[this->Offsets[i]] * invN + beta * gk[i] + hScale * h[this->DenseOffsets[i]];
      norm2 += static_cast<double>(v) * v;
    }
    const float invNorm = norm2 > 0.0 ? static_cast<float>(1.0 / std::sqrt(norm2)) : 0.0f;
    std::array<double, SumCount> acc{};
    for (int z = 0; z < g.nz; ++z)
    {
      const int cz = this->CompactZ[static_cast<std::size_t>(z)];
      for (int y = 0; y < g.ny; ++y)
      {
        const int cy = this->CompactY[static_cast<std::size_t>(y)];
        const bool rowInSupport = cz >= 0 && cy >= 0;
        const std::size_t r = static_cast<std::size_t>(z) * g.ny + static_cast<std::size_t>(y);
        float* br = b + r * row;
        float* hr = h + r * nx;
        float sdd = 0, sgg = 0, sdg = 0, sgo = 0, shh = 0;
        if (!rowInSupport)
        {
          // g = 0 off the support: the common case, vectorised
#pragma omp simd reduction(+ : sdd, sdg, shh)
          for (std::size_t i = 0; i < nx; ++i)
          {
            const float d = br[i] * invN;
            const float hNew = alpha * d + hScale * hr[i];
            hr[i] = hNew;
            br[i] = -hNew;
            sdd += d * d;
            sdg += d * d;
            shh += hNew * hNew;
          }
        }
        else
        {
          for (std::size_t i = 0; i < nx; ++i)
          {
            const float d = br[i] * invN;
            const int cx = this->CompactX[i];
            const std::size_t c = cx >= 0 ? (static_cast<std::size_t>(cz) * sy + cy) * sx + cx : 0;
            const float gOld = cx >= 0 ? gk[c] : 0.0f;
            const float v = alpha * d + beta * gOld + hScale * hr[i];
            const float gNew = cx >= 0 ? v * invNorm : 0.0f;
            const float hNew = v - gNew;
            if (cx >= 0)
            {
              gk[c] = gNew;
            }
            hr[i] = hNew;
            br[i] = gNew - hNew;
            sdd += d * d;
            sgg += gNew * gNew;
            sdg += (d - gNew) * (d - gNew);
            sgo += (gNew - gOld) * (gNew - gOld);
            shh += hNew * hNew;
          }
        }
        acc[DD] += sdd;
        acc[GG] += sgg;
        acc[DmG] += sdg;
        acc[GmGold] += sgo;
        acc[HH] += shh;
      }
    }
    forward(*this->Plans, b);
    sums[static_cast<std::size_t>(k)] = acc;
  }
  const std::array<double, SumCount> total = sumOverAtoms(sums);
  IterationRecord rec;
  rec.dataFidelity = fidelity2N / (2.0 * static_cast<double>(this->N));
  rec.objective = rec.dataFidelity;
  setResiduals(rec, { total[DD], total[GG], total[DmG], total[GmGold], total[HH] }, this->Sigma);
  this->PendingFactor = this->Options.penalty.factor(this->Iterations, rec.primalResidual, rec.dualResidual);
  ++this->Iterations;
  return rec;
}

} // namespace csc
} // namespace sparsevr
