#pragma once
// Constrained convolutional method of optimal directions (CCMOD) by ADMM (Wohlberg, IEEE TIP
// 2016, Sec. IV): for fixed sparse maps a_k of one signal s,
//   min_d (1/2) ||sum_k a_k * d_k - s||^2  s.t.  d_k in C = {support (sx,sy,sz) centred, ||d_k|| = 1}
// split as d = g: the d-step is the same rank-one-plus-identity solve per frequency as the
// sparse coder's x-step (with the maps in place of the atoms), the g-step the projection onto C
// (crop to the support, then scale to unit norm, as SPORCO's normalise does), the h-step
// h += d_relaxed - g. One signal suffices for the rank-one structure: dictionary learning on
// several sub-volumes places them in one mosaic signal.
//
// Atoms whose maps are marked inactive take no part in the solve (as if their map were zero):
// that is how blackout drops sparse maps from an update.

#include "csc/ADMM.h"
#include "csc/Dictionary.h"
#include "csc/FFT.h"

#include <vector>

namespace sparsevr
{
namespace csc
{

struct UpdateOptions
{
  double sigma = 0.0; // initial penalty; <= 0: the mean per-atom energy of the first maps given
  PenaltyPolicy penalty;
  double relaxation = 1.8;

  // SPORCO's CCMOD defaults inside dictionary learning: balancing every 10 iterations by a
  // factor 2, mu = 10, xi = 1.
  static UpdateOptions learningDefaults();
};

class DictionaryUpdater
{
public:
  // The signal (dense, shape.count() floats) is read once here.
  DictionaryUpdater(const Shape& shape, const float* signal, const Dictionary& initial,
    const UpdateOptions& options);
  DictionaryUpdater(const DictionaryUpdater&) = delete;
  DictionaryUpdater& operator=(const DictionaryUpdater&) = delete;

  static std::size_t bytes(const Shape& shape, int atoms);

  // Sparse maps (dense, shape.count() floats each), one per atom; active[k] == 0 drops map k.
  void setCoefficients(const std::vector<const float*>& maps, const std::vector<char>& active);
  IterationRecord iterate();
  double sigma() const { return this->Sigma; }
  int iterations() const { return this->Iterations; }

  // The constrained atoms g (unit norm, on the support).
  const Dictionary& dictionary() const { return this->G; }

private:
  Shape Grid;
  int K;
  std::size_t N;
  const PlanPair* Plans;
  SpectrumStack A;
  SpectrumStack B;
  AlignedFloats Sf;
  ZeroedArray<float> H;
  Dictionary G;
  std::vector<std::size_t> Offsets;      // support voxels in the padded layout
  std::vector<std::size_t> DenseOffsets; // ... and in the dense layout
  std::vector<int> CompactX, CompactY, CompactZ; // grid coordinate -> support coordinate or -1
  std::vector<char> Active;
  UpdateOptions Options;
  double Sigma = 0.0;
  double PendingFactor = 1.0;
  int Iterations = 0;
};

} // namespace csc
} // namespace sparsevr
