#pragma once
// Pieces shared by the two ADMM solvers (sparse coding and dictionary update), following
// Boyd et al., "Distributed optimization and statistical learning via ADMM" (2010) and
// Wohlberg, "ADMM penalty parameter selection by residual balancing" (2015), as implemented
// in SPORCO:
// - normalised residuals: primal r = ||x - y|| / max(||x||, ||y||), dual
//   s = ||y - y_prev|| / ||u|| (scaled dual u; rho cancels), each replaced by the unnormalised
//   value when its normaliser is zero; converged when both are below the tolerance;
// - residual balancing: every `period` iterations, if r > xi mu s multiply rho by f, if
//   s > (mu / xi) r divide it by f, where f = tau, or with auto-scaling
//   f = min(tau, sqrt(r / (xi s)) or its inverse), and rescale u by the inverse factor;
// - the per-frequency linear systems of both solvers are rank one plus a multiple of the
//   identity (one signal, K filters) and are solved by the Sherman-Morrison formula.

#include "csc/FFT.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sparsevr
{
namespace csc
{

struct PenaltyPolicy
{
  bool adaptive = true;
  int period = 1;
  double ratio = 1.2;    // mu
  double scaling = 1000; // tau (the cap on the factor when autoScaling)
  double target = 1.0;   // xi
  bool autoScaling = true;

  // The balancing both solvers use by default (sparse coding and dictionary update alike):
  // every 10 iterations, rho times or divided by 2 when r and s are more than 10 apart.
  static PenaltyPolicy balancedEveryTenIterations()
  {
    PenaltyPolicy p;
    p.adaptive = true;
    p.period = 10;
    p.autoScaling = false;
    p.scaling = 2.0;
    p.ratio = 10.0;
    p.target = 1.0;
    return p;
  }

  // Factor to multiply rho by after iteration `iteration` (0-based) with residuals r and s.
  double factor(int iteration, double r, double s) const
  {
    if (!this->adaptive || iteration == 0 || (iteration + 1) % this->period != 0)
    {
      return 1.0;
    }
    double f = this->scaling;
    if (this->autoScaling)
    {
      if (r == 0.0 || s == 0.0)
      {
        f = this->scaling;
      }
      else
      {
        const double q = r > s * this->target ? r / (s * this->target) : (s * this->target) / r;
        f = std::sqrt(q);
        if (f > this->scaling)
        {
          f = this->scaling;
        }
      }
    }
    if (r > this->target * this->ratio * s)
    {
      return f;
    }
    if (s > (this->ratio / this->target) * r)
    {
      return 1.0 / f;
    }
    return 1.0;
  }
};

// Statistics of one ADMM iteration.
struct IterationRecord
{
  double objective = 0.0;    // data fidelity + regulariser, as documented per solver
  double dataFidelity = 0.0; // (1/2) ||sum_k a_k * b_k - s||^2
  double regulariser = 0.0;  // lambda sum_k ||x_k||_1 (sparse coding) or 0 (dictionary update)
  double primalResidual = 0.0;
  double dualResidual = 0.0;
  double rho = 0.0; // penalty used by this iteration's y-step
};

// The squared norms one iteration sums for its residuals, in the notation above (x the
// variable of the linear step, y the one of the proximal step, u the scaled dual).
struct ResidualSums
{
  double xx = 0.0;        // ||x||^2
  double yy = 0.0;        // ||y||^2
  double xMinusY = 0.0;   // ||x - y||^2
  double yChange = 0.0;   // ||y - y_prev||^2
  double uu = 0.0;        // ||u||^2
};

// Sets the normalised residuals and the penalty of `record` from the sums, for penalty `rho`:
// r = ||x - y|| / max(||x||, ||y||) (||x - y|| when both are zero), s = ||y - y_prev|| / ||u||
// (rho ||y - y_prev|| when u is zero).
void setResiduals(IterationRecord& record, const ResidualSums& sums, double rho);

// The per-atom partial sums of an iteration added up in atom order (the same total for any
// thread count).
template <std::size_t Count>
std::array<double, Count> sumOverAtoms(const std::vector<std::array<double, Count>>& perAtom)
{
  std::array<double, Count> total{};
  for (const std::array<double, Count>& sums : perAtom)
  {
    for (std::size_t m = 0; m < Count; ++m)
    {
      total[m] += sums[m];
    }
  }
  return total;
}

// Per-frequency Sherman-Morrison solve of (conj(a) a^T + rho I) x = conj(a) s + rho b for every
// half-spectrum frequency, in place on b:
//   x_k = b_k + conj(a_k) (s - sum_j a_j b_j) / (rho + sum_j |a_j|^2).
// Entries k with active[k] == 0 take no part (as if a_k = 0: x_k = b_k). Returns
// sum_f w_f |a^T x - s|^2 over the half spectrum with Hermitian weights, i.e. N times the
// squared spatial residual ||sum_k a_k * x_k - s||^2 at the solution.
double solveRankOne(const SpectrumStack& a, const float* s, SpectrumStack& b, double rho,
  const std::vector<char>* active = nullptr);

// sum_f w_f |sum_k a_k b_k - s|^2 over the half spectrum with Hermitian weights: N times the
// squared spatial residual ||sum_k a_k * b_k - s||^2.
double residualEnergy(const SpectrumStack& a, const float* s, const SpectrumStack& b);

// Relative residual ||(conj(a) a^T + rho I) x - (conj(a) s + rho b)|| / ||conj(a) s + rho b||
// of a solution x of the system above (for tests; double precision, not fast).
double rankOneRelativeResidual(const SpectrumStack& a, const float* s, const SpectrumStack& b,
  const SpectrumStack& x, double rho);

} // namespace csc
} // namespace sparsevr
