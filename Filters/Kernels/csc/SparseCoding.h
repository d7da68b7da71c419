#pragma once
// Convolutional basis pursuit denoising (CBPDN) of one real 3D signal s by ADMM in the Fourier
// domain (Wohlberg, "Efficient algorithms for convolutional sparse representations", IEEE TIP
// 2016):
//   min_x (1/2) ||sum_k d_k * x_k - s||^2 + lambda sum_k ||x_k||_1     (circular convolution)
// split as x = y: the x-step is one rank-one-plus-identity solve per frequency, the y-step soft
// thresholding of the over-relaxed x + u at lambda/rho, the u-step u += x_relaxed - y.
//
// Memory: dictionary spectra and the work spectra (K in-place FFT buffers each), the sparse maps
// y (K dense volumes, which may be the caller's output arrays) and the scaled dual u stored as
// 16-bit integers: after the u-step u = clip(x_relaxed + u_old, -lambda/rho, lambda/rho), so
// u * 32767 rho / lambda is an integer in [-32767, 32767] up to rounding (absolute error
// 1.5e-5 lambda/rho) and a change of rho rescales u for free (u and lambda/rho scale alike).
// That is about 2.5 floats per atom and voxel besides y.
//
// One iteration costs K inverse and K forward FFTs: the transform of y - u for the next x-step
// is fused into the y-step pass. A consequence: a penalty change decided from an iteration's
// residuals takes effect from the next iteration's y-step (its x-step still uses the previous
// rho, consistently with the u it was given); residual balancing is a heuristic and is not
// sensitive to that half-step delay. With a fixed rho the iteration is textbook ADMM.
//
// Objective history (as SPORCO's default, AuxVarObj = false): data fidelity and l1 norm of the
// x-step solution x, which cost nothing extra. responses() evaluates it exactly at the returned
// sparse maps y.

#include "csc/ADMM.h"
#include "csc/Dictionary.h"
#include "csc/FFT.h"
#include "csc/SlabFFT.h"

#include <cstdint>
#include <vector>

namespace sparsevr
{
namespace csc
{

struct CodingOptions
{
  double lambda = 0.1;
  double rho = 0.0; // initial penalty; <= 0 means initialRho(lambda)
  PenaltyPolicy penalty;
  double relaxation = 1.8; // alpha in x_relaxed = alpha x + (1 - alpha) y_prev

  // Residual balancing every 10 iterations by a factor 2 when the normalised residuals differ
  // by more than 10 (SPORCO's policy inside dictionary learning), relaxation 1.8. SPORCO's
  // ConvBPDN policy (every iteration, factors up to 1000, mu = 1.2, xi from lambda) wandered to
  // penalties 5x below the best fixed one on standardised volumes and needed 1.5 - 2x more
  // iterations for tolerance 1e-2; this slower policy keeps a good initial rho and still rescues
  // a bad one.
  static CodingOptions codingDefaults(double lambda);
  // The same inside dictionary learning.
  static CodingOptions learningDefaults(double lambda);
  // The initial penalty measured best for a unit-variance signal: 5 lambda^0.7 (see
  // SparseCoding.cxx); for a signal of standard deviation sd use initialRho(lambda / sd).
  static double initialRho(double lambda);
};

class SparseCoder
{
public:
  // codes: K pointers to dense arrays of shape.count() floats that hold the sparse maps (e.g.
  // the caller's output arrays, later overwritten by responses()); empty = owned by the coder.
  SparseCoder(const Shape& shape, int atoms, std::vector<float*> codes = {});
  // The same problem on the whole grid of `slab`, split over its communicator's ranks: signal,
  // codes and responses are this rank's z-planes (slab.realShape(), dense), spectra its part of
  // each spectrum. Every call that transforms or sums (setSignal, setDictionary, lambdaMax,
  // iterate, responses) is a collective; sums are reduced, so every rank gets the same
  // records, residuals and decisions. Atoms are transformed one after the other (the
  // transposes are collectives in one order). The slab must outlive the coder.
  SparseCoder(SlabFFT& slab, int atoms, std::vector<float*> codes = {});
  SparseCoder(const SparseCoder&) = delete;
  SparseCoder& operator=(const SparseCoder&) = delete;

  // Bytes this object allocates (codes included only when owned).
  static std::size_t bytes(const Shape& shape, int atoms, bool ownsCodes);
  // The same for one rank of a slab-split grid (the slab's scratch included).
  static std::size_t slabBytes(const Shape& grid, int atoms, int ranks, bool ownsCodes);

  const Shape& shape() const { return this->Grid; }
  int atoms() const { return this->K; }

  // The signal (dense, shape.count() floats); it is read again by responses(), so it must stay
  // valid while the coder is used.
  void setSignal(const float* signal);
  // Atoms must have this coder's count; their support must fit in the shape.
  void setDictionary(const Dictionary& dictionary);
  // Sets lambda, the penalty policy and relaxation; resets rho to the option's initial value
  // unless keepRho (a warm continuation keeps its current penalty).
  void setOptions(const CodingOptions& options, bool keepRho = false);
  // Zero sparse maps and dual.
  void reset();

  // Zero-solution screening: before the first iteration after the signal or dictionary changed,
  // compute lambda_max = max_k ||d_k (correlated with) s||_inf (K inverse FFTs); when
  // lambda >= lambda_max the all-zero code is optimal (0 is in the subdifferential), and the
  // coder returns it exactly instead of iterating towards it. Off by default (dictionary
  // learning changes the atoms every iteration).
  void setScreening(bool on) { this->Screening = on; }
  // lambda_max for the current signal and dictionary (computed on demand).
  double lambdaMax();
  // True when screening found the zero code optimal.
  bool zeroSolution() const { return this->ZeroSolution; }

  IterationRecord iterate();
  int iterations() const { return this->Iterations; }
  double rho() const { return this->Rho; }
  bool converged(double tolerance) const
  {
    return this->Iterations > 0 && this->Last.primalResidual < tolerance && this->Last.dualResidual < tolerance;
  }
  const IterationRecord& last() const { return this->Last; }

  float* code(int k) { return this->Codes[static_cast<std::size_t>(k)]; }
  const float* code(int k) const { return this->Codes[static_cast<std::size_t>(k)]; }
  const std::vector<float*>& codes() const { return this->Codes; }
  // Scaled dual u_k at dense voxel i (for tests).
  float dual(int k, std::size_t i) const;
  // ||y_k||^2 after the last iteration.
  const std::vector<double>& codeEnergies() const { return this->Energies; }

  // Response maps r_k = d_k * y_k into out[k] and their sum into `sum` (when not null), both
  // dense over `crop`, the block [0, crop.nx) x [0, crop.ny) x [0, crop.nz) of the coder's grid
  // (the whole grid when crop is null); out[k] may be code(k) when there is no crop. Returns the
  // objective at y over the whole grid, (1/2)||sum_k d_k * y_k - s||^2 + lambda sum_k ||y_k||_1
  // (evaluated in the Fourier domain by Parseval), with the data fidelity in *dataFidelity.
  // Uses the work spectra: a later iterate() first recomputes them from y and u, which is only
  // possible when out did not alias the codes.
  double responses(const std::vector<float*>& out, float* sum, double* dataFidelity = nullptr,
    const Shape* crop = nullptr);

  // Seconds spent so far in the per-frequency x-step, in the per-atom pass (inverse FFT,
  // y- and u-steps, forward FFT) and in recomputing the work spectra after penalty changes.
  struct Timing
  {
    double xStep = 0.0, atomPass = 0.0, refresh = 0.0;
  };
  const Timing& timing() const { return this->Times; }

  // Dictionary spectra (for tests and the adjoint checks).
  const SpectrumStack& dictionarySpectra() const { return this->Df; }
  const float* signalSpectrum() const { return this->Sf.data(); }

private:
  void refreshWork();
  void adoptCodes();
  void forwardTransform(float* buffer);
  void inverseTransform(float* buffer);
  // sums of this rank's part, completed over the ranks of a slab
  void reduce(std::vector<double>& sums);

  SlabFFT* Slab = nullptr;
  Shape Grid;     // the real arrays: the whole grid, or this rank's planes
  Shape Spectral; // the spectra's entries: the whole half spectrum, or this rank's part
  int K;
  std::size_t N;      // voxels of Grid
  double Total;       // voxels of the whole grid (the transforms' scale)
  bool Parallel;      // atoms on several threads (not with a slab: its transposes are collectives)
  std::size_t Stride; // floats per FFT buffer
  const PlanPair* Plans;
  SpectrumStack Df;
  SpectrumStack B;
  AlignedFloats Sf;
  ZeroedArray<std::int16_t> U;
  ZeroedArray<float> OwnedCodes;
  std::vector<float*> Codes;
  const float* Signal = nullptr;
  CodingOptions Options;
  double Rho = 1.0;
  double PendingFactor = 1.0;
  int Iterations = 0;
  bool WorkValid = true;
  bool HasDictionary = false;
  bool HasSignal = false;
  bool CodesConsumed = false;
  bool Screening = false;
  bool ZeroSolution = false;
  bool ScreenPending = true;
  double LambdaMax = -1.0; // < 0: not computed for the current signal and dictionary
  IterationRecord Last;
  std::vector<double> Energies;
  Timing Times;
};

// The two linear operators the solver works with, applied through FFTs exactly as the solver does
// (dense arrays of the spectra's shape): synthesis out = sum_k d_k * x_k and its adjoint,
// correlation out_k = d_k (correlated with) s. For tests and lambda_max.
void synthesize(const SpectrumStack& dictionarySpectra, const std::vector<const float*>& maps, float* out);
void correlate(const SpectrumStack& dictionarySpectra, const float* signal, const std::vector<float*>& out);

} // namespace csc
} // namespace sparsevr
