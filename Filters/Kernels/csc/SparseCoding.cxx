#include "csc/SparseCoding.h"

#include "common/Parallel.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace sparsevr
{
namespace csc
{
namespace
{
constexpr float DualLevels = 32767.0f;

// Initial penalty for a unit-variance signal. SPORCO starts at 50 lambda + 1, tuned for images
// in [0, 1]. On standardised scenes (48^3, atoms 7^3 and 15^3) the best fixed penalty, judged by
// the gap of the objective at y after 20 iterations and by the iterations to tolerance 1e-2,
// was about 10 lambda at lambda 0.1, 5 lambda at lambda 0.3 - 1 and 2.5 - 5 lambda at lambda 3:
// 5 lambda^0.7 follows that (gap after 20 iterations at lambda 1: 0.1% against 0.4% at
// 10 lambda; at lambda 0.1 SPORCO's 50 lambda + 1 left 7 - 9%). Rescaling the signal by c leaves the best rho of lambda c
// unchanged, so callers with other signals pass initialRho(lambda / standard deviation).
double defaultInitialRho(double lambda)
{
  return lambda > 0.0 ? 5.0 * std::pow(lambda, 0.7) : 1.0;
}

double secondsSince(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Sums one pass over an atom needs, accumulated per row in float and per atom in double (one
// thread per atom, rows in order: the same result for any thread count).
enum Sum : int
{
  XX = 0,  // ||x||^2
  YY,      // ||y||^2
  XmY,     // ||x - y||^2
  YmYold,  // ||y - y_prev||^2
  UU,      // ||u||^2
  L1X,     // ||x||_1
  L1Y,     // ||y||_1
  SumCount
};

// The fused y- and u-step of one row, with the next x-step's input y - u written over x and the
// row's sums in part[]. AVX2 and baseline clones are dispatched at load time: results are the
// same for any thread count on one machine (the vector width fixes the summation order), and
// the wider vectors cut the pass's compute share at 128^3 (it is close to memory-bound).
__attribute__((target_clones("avx2", "default"))) void updateRow(float* br, float* yr, std::int16_t* qr,
  std::size_t nx, float invN, float alpha, float beta, float unit, float thr, float invUnit, float* part)
{
  float sxx = 0, syy = 0, sxy = 0, sdy = 0, suu = 0, s1x = 0, s1y = 0;
  // Vectorised: the simd reduction fixes the order of the partial sums at compile time, so
  // results still do not depend on the thread count.
#pragma omp simd reduction(+ : sxx, syy, sxy, sdy, suu, s1x, s1y)
  for (std::size_t i = 0; i < nx; ++i)
  {
    const float x = br[i] * invN;
    const float yOld = yr[i];
    const float xr = alpha * x + beta * yOld;
    const float v = xr + static_cast<float>(qr[i]) * unit;
    // soft thresholding, branch-free: max(v - t, 0) + min(v + t, 0)
    const float above = v - thr, below = v + thr;
    const float yNew = (above > 0.0f ? above : 0.0f) + (below < 0.0f ? below : 0.0f);
    // u = v - y lies in [-t, t]; stored as round(u 32767 / t)
    // (clamped as integers: float comparisons here keep GCC from vectorising; rounding of
    // v - y when |v| >> t can leave the range by a little)
    const float scaled = (v - yNew) * invUnit;
    int level = static_cast<int>(scaled + std::copysign(0.5f, scaled));
    level = level > 32767 ? 32767 : level;
    level = level < -32767 ? -32767 : level;
    const float uNew = static_cast<float>(level) * unit;
    qr[i] = static_cast<std::int16_t>(level);
    yr[i] = yNew;
    br[i] = yNew - uNew;
    sxx += x * x;
    syy += yNew * yNew;
    sxy += (x - yNew) * (x - yNew);
    sdy += (yNew - yOld) * (yNew - yOld);
    suu += uNew * uNew;
    s1x += std::fabs(x);
    s1y += std::fabs(yNew);
  }
  part[XX] = sxx;
  part[YY] = syy;
  part[XmY] = sxy;
  part[YmYold] = sdy;
  part[UU] = suu;
  part[L1X] = s1x;
  part[L1Y] = s1y;
}

} // namespace

double CodingOptions::initialRho(double lambda)
{
  return defaultInitialRho(lambda);
}

CodingOptions CodingOptions::codingDefaults(double lambda)
{
  CodingOptions o;
  o.lambda = lambda;
  o.rho = 0.0; // defaultInitialRho(lambda)
  o.relaxation = 1.8;
  o.penalty = PenaltyPolicy::balancedEveryTenIterations();
  return o;
}

CodingOptions CodingOptions::learningDefaults(double lambda)
{
  return codingDefaults(lambda);
}

std::size_t SparseCoder::bytes(const Shape& shape, int atoms, bool ownsCodes)
{
  const std::size_t k = static_cast<std::size_t>(atoms);
  std::size_t b = 2 * k * bufferBytes(shape) + bufferBytes(shape) + k * shape.count() * sizeof(std::int16_t);
  if (ownsCodes)
  {
    b += k * shape.count() * sizeof(float);
  }
  return b;
}

std::size_t SparseCoder::slabBytes(const Shape& grid, int atoms, int ranks, bool ownsCodes)
{
  const std::size_t k = static_cast<std::size_t>(atoms);
  const std::size_t hx = static_cast<std::size_t>(grid.halfX());
  const std::size_t planes = static_cast<std::size_t>((grid.nz + ranks - 1) / ranks);
  const std::size_t rows = static_cast<std::size_t>((grid.ny + ranks - 1) / ranks);
  const std::size_t buffer = std::max(2 * hx * static_cast<std::size_t>(grid.ny) * planes, 2 * hx * rows * static_cast<std::size_t>(grid.nz)) * sizeof(float);
  const std::size_t voxels = static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny) * planes;
  std::size_t b = (2 * k + 1) * buffer + k * voxels * sizeof(std::int16_t) + SlabFFT::scratchBytes(grid, ranks);
  if (ownsCodes)
  {
    b += k * voxels * sizeof(float);
  }
  return b;
}

SparseCoder::SparseCoder(SlabFFT& slab, int atoms, std::vector<float*> codes)
  : Slab(&slab)
  , Grid(slab.realShape())
  , Spectral(slab.spectrumShape())
  , K(atoms)
  , N(slab.realShape().count())
  , Total(static_cast<double>(slab.grid().count()))
  , Parallel(false)
  , Stride(slab.bufferFloats())
  , Plans(nullptr)
  , Df(slab.spectrumShape(), atoms, slab.bufferFloats())
  , B(slab.spectrumShape(), atoms, slab.bufferFloats())
  , Sf(slab.bufferFloats())
  , U(static_cast<std::size_t>(atoms) * slab.realShape().count())
  , Codes(std::move(codes))
  , Energies(static_cast<std::size_t>(atoms), 0.0)
{
  this->adoptCodes();
}

SparseCoder::SparseCoder(const Shape& shape, int atoms, std::vector<float*> codes)
  : Grid(shape)
  , Spectral(shape)
  , K(atoms)
  , N(shape.count())
  , Total(static_cast<double>(shape.count()))
  , Parallel(true)
  , Stride(shape.bufferFloats())
  , Plans(&plansFor(shape))
  , Df(shape, atoms)
  , B(shape, atoms)
  , Sf(shape.bufferFloats())
  , U(static_cast<std::size_t>(atoms) * shape.count())
  , Codes(std::move(codes))
  , Energies(static_cast<std::size_t>(atoms), 0.0)
{
  this->adoptCodes();
}

void SparseCoder::forwardTransform(float* buffer)
{
  if (this->Slab)
  {
    this->Slab->forward(buffer);
  }
  else
  {
    forward(*this->Plans, buffer);
  }
}

void SparseCoder::inverseTransform(float* buffer)
{
  if (this->Slab)
  {
    this->Slab->inverse(buffer);
  }
  else
  {
    inverse(*this->Plans, buffer);
  }
}

void SparseCoder::reduce(std::vector<double>& sums)
{
  if (this->Slab)
  {
    this->Slab->communicator().allReduceSum(sums);
  }
}

void SparseCoder::adoptCodes()
{
  const int atoms = this->K;
  if (this->Codes.empty())
  {
    this->OwnedCodes = ZeroedArray<float>(static_cast<std::size_t>(atoms) * this->N);
    for (int k = 0; k < atoms; ++k)
    {
      this->Codes.push_back(this->OwnedCodes.data() + static_cast<std::size_t>(k) * this->N);
    }
  }
  else if (static_cast<int>(this->Codes.size()) != atoms)
  {
    throw std::invalid_argument("SparseCoder: one code array per atom is required");
  }
  else
  {
    for (float* c : this->Codes)
    {
      std::fill(c, c + this->N, 0.0f);
    }
  }
  this->Options = CodingOptions::codingDefaults(0.1);
  this->setOptions(this->Options);
}

void SparseCoder::setSignal(const float* signal)
{
  this->Signal = signal;
  this->HasSignal = true; // (a rank without planes has no signal values, and may pass null)
  toPadded(this->Grid, signal, this->Sf.data());
  this->forwardTransform(this->Sf.data());
  this->LambdaMax = -1.0;
  this->ZeroSolution = false;
  this->ScreenPending = true;
}

void SparseCoder::setDictionary(const Dictionary& d)
{
  if (d.count != this->K)
  {
    throw std::invalid_argument("SparseCoder: dictionary has the wrong number of atoms");
  }
  const Shape whole = this->Slab ? this->Slab->grid() : this->Grid;
  for (int a = 0; a < 3; ++a)
  {
    if (d.support[static_cast<std::size_t>(a)] > whole[a])
    {
      throw std::invalid_argument("SparseCoder: atoms larger than the signal");
    }
  }
  const std::size_t sc = d.supportCount();
  if (this->Slab)
  {
    // the atom centred on the grid's origin (as supportOffsets places it), this rank's planes of it
    const std::vector<std::size_t> offsets = supportOffsets(whole, d.support);
    const std::size_t plane = static_cast<std::size_t>(whole.ny) * whole.paddedRow();
    const std::size_t first = static_cast<std::size_t>(this->Slab->z0()) * plane;
    const std::size_t end = first + static_cast<std::size_t>(this->Slab->planes()) * plane;
    for (int k = 0; k < this->K; ++k)
    {
      float* b = this->Df.real(k);
      std::fill(b, b + this->Stride, 0.0f);
      for (std::size_t i = 0; i < sc; ++i)
      {
        if (offsets[i] >= first && offsets[i] < end)
        {
          b[offsets[i] - first] = d.atom(k)[i];
        }
      }
      this->forwardTransform(b);
    }
  }
  else
  {
    const std::vector<std::size_t> offsets = supportOffsets(this->Grid, d.support);
#pragma omp parallel for schedule(dynamic, 1) if (this->Parallel && worthParallel(this->N * this->K))
    for (int k = 0; k < this->K; ++k)
    {
      embedAtom(this->Grid, offsets, d.atom(k), sc, this->Df.real(k));
      this->forwardTransform(this->Df.real(k));
    }
  }
  this->HasDictionary = true;
  this->LambdaMax = -1.0;
  this->ZeroSolution = false;
  this->ScreenPending = true;
}

double SparseCoder::lambdaMax()
{
  if (this->LambdaMax >= 0.0)
  {
    return this->LambdaMax;
  }
  const std::size_t m = this->Spectral.complexCount();
  const std::size_t row = this->Grid.paddedRow();
  const std::size_t rows = static_cast<std::size_t>(this->Grid.ny) * this->Grid.nz;
  const float invN = 1.0f / static_cast<float>(this->Total);
  std::vector<double> best(static_cast<std::size_t>(this->K), 0.0);
#pragma omp parallel if (this->Parallel && worthParallel(this->N * this->K))
  {
    AlignedFloats buffer(this->Stride);
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < this->K; ++k)
    {
      float* b = buffer.data();
      const float* d = this->Df.spectrum(k);
      const float* sf = this->Sf.data();
      for (std::size_t j = 0; j < m; ++j)
      {
        // conj(D_k) S: the correlation of atom k with the signal
        b[2 * j] = (d[2 * j] * sf[2 * j] + d[2 * j + 1] * sf[2 * j + 1]) * invN;
        b[2 * j + 1] = (d[2 * j] * sf[2 * j + 1] - d[2 * j + 1] * sf[2 * j]) * invN;
      }
      this->inverseTransform(b);
      float mx = 0.0f;
      for (std::size_t r = 0; r < rows; ++r)
      {
        for (int i = 0; i < this->Grid.nx; ++i)
        {
          mx = std::max(mx, std::fabs(b[r * row + static_cast<std::size_t>(i)]));
        }
      }
      best[static_cast<std::size_t>(k)] = mx;
    }
  }
  this->LambdaMax = *std::max_element(best.begin(), best.end());
  if (this->Slab)
  {
    this->LambdaMax = this->Slab->communicator().allReduceMax(this->LambdaMax);
  }
  return this->LambdaMax;
}

void SparseCoder::setOptions(const CodingOptions& options, bool keepRho)
{
  this->Options = options;
  this->ZeroSolution = false;
  this->ScreenPending = true;
  if (!keepRho)
  {
    this->Rho = options.rho > 0.0 ? options.rho : defaultInitialRho(options.lambda);
    this->PendingFactor = 1.0;
    this->Iterations = 0;
  }
}

void SparseCoder::reset()
{
  for (float* c : this->Codes)
  {
    std::fill(c, c + this->N, 0.0f);
  }
  std::fill(this->U.begin(), this->U.end(), static_cast<std::int16_t>(0));
  this->B.clear();
  this->WorkValid = true;
  this->CodesConsumed = false;
  this->ZeroSolution = false;
  this->ScreenPending = true;
  this->Iterations = 0;
  this->PendingFactor = 1.0;
  this->Rho = this->Options.rho > 0.0 ? this->Options.rho : defaultInitialRho(this->Options.lambda);
  std::fill(this->Energies.begin(), this->Energies.end(), 0.0);
  this->Last = IterationRecord();
}

float SparseCoder::dual(int k, std::size_t i) const
{
  const float unit = static_cast<float>(this->Options.lambda / this->Rho) / DualLevels;
  return this->U[static_cast<std::size_t>(k) * this->N + i] * unit;
}

void SparseCoder::refreshWork()
{
  if (this->WorkValid)
  {
    return;
  }
  const float unit = static_cast<float>(this->Options.lambda / this->Rho) / DualLevels;
  const Shape g = this->Grid;
  const std::size_t rows = static_cast<std::size_t>(g.ny) * g.nz;
  const std::size_t row = g.paddedRow();
  const std::size_t nx = static_cast<std::size_t>(g.nx);
#pragma omp parallel for schedule(dynamic, 1) if (this->Parallel && worthParallel(this->N * this->K))
  for (int k = 0; k < this->K; ++k)
  {
    float* b = this->B.real(k);
    const float* y = this->Codes[static_cast<std::size_t>(k)];
    const std::int16_t* q = this->U.data() + static_cast<std::size_t>(k) * this->N;
    for (std::size_t r = 0; r < rows; ++r)
    {
      for (std::size_t i = 0; i < nx; ++i)
      {
        b[r * row + i] = y[r * nx + i] - q[r * nx + i] * unit;
      }
    }
    this->forwardTransform(b);
  }
  this->WorkValid = true;
}

IterationRecord SparseCoder::iterate()
{
  if (!this->HasDictionary || !this->HasSignal)
  {
    throw std::logic_error("SparseCoder: set the signal and the dictionary first");
  }
  if (this->CodesConsumed)
  {
    throw std::logic_error("SparseCoder: the sparse maps were overwritten by responses(); reset() first");
  }
  if (this->Screening && this->ScreenPending)
  {
    this->ScreenPending = false;
    this->ZeroSolution = this->Options.lambda >= this->lambdaMax();
    if (this->ZeroSolution)
    {
      for (float* c : this->Codes)
      {
        std::fill(c, c + this->N, 0.0f);
      }
      std::fill(this->U.begin(), this->U.end(), static_cast<std::int16_t>(0));
      this->B.clear();
      this->WorkValid = true;
    }
  }
  if (this->ZeroSolution)
  {
    IterationRecord rec;
    const float* s = this->Signal;
    std::vector<double> energy{ 0.5 * deterministicSum(this->N, [s](std::size_t i) { return static_cast<double>(s[i]) * s[i]; }) };
    this->reduce(energy);
    rec.dataFidelity = energy[0];
    rec.objective = rec.dataFidelity;
    rec.rho = this->Rho;
    std::fill(this->Energies.begin(), this->Energies.end(), 0.0);
    ++this->Iterations;
    this->Last = rec;
    return rec;
  }
  if (this->PendingFactor != 1.0)
  {
    // u is stored in units of lambda/rho, so rescaling it by 1/f is implicit; y - u changed
    this->Rho *= this->PendingFactor;
    this->PendingFactor = 1.0;
    this->WorkValid = false;
  }
  auto t0 = std::chrono::steady_clock::now();
  if (!this->WorkValid)
  {
    this->refreshWork();
    this->Times.refresh += secondsSince(t0);
    t0 = std::chrono::steady_clock::now();
  }
  const double fidelity2N = solveRankOne(this->Df, this->Sf.data(), this->B, this->Rho);
  this->Times.xStep += secondsSince(t0);
  t0 = std::chrono::steady_clock::now();

  const double lambda = this->Options.lambda;
  const float thr = static_cast<float>(lambda / this->Rho);
  const float unit = thr / DualLevels;
  const float invUnit = thr > 0.0f ? DualLevels / thr : 0.0f;
  const float alpha = static_cast<float>(this->Options.relaxation);
  const float beta = 1.0f - alpha;
  const float invN = 1.0f / static_cast<float>(this->Total);
  const Shape g = this->Grid;
  const std::size_t rows = static_cast<std::size_t>(g.ny) * g.nz;
  const std::size_t row = g.paddedRow();
  const std::size_t nx = static_cast<std::size_t>(g.nx);
  std::vector<std::array<double, SumCount>> sums(static_cast<std::size_t>(this->K));

#pragma omp parallel for schedule(dynamic, 1) if (this->Parallel && worthParallel(this->N * this->K))
  for (int k = 0; k < this->K; ++k)
  {
    float* b = this->B.real(k);
    float* y = this->Codes[static_cast<std::size_t>(k)];
    std::int16_t* q = this->U.data() + static_cast<std::size_t>(k) * this->N;
    this->inverseTransform(b);
    std::array<double, SumCount> acc{};
    for (std::size_t r = 0; r < rows; ++r)
    {
      float* br = b + r * row;
      float* yr = y + r * nx;
      std::int16_t* qr = q + r * nx;
      float part[SumCount];
      updateRow(br, yr, qr, nx, invN, alpha, beta, unit, thr, invUnit, part);
      float sxx = part[XX], syy = part[YY], sxy = part[XmY], sdy = part[YmYold], suu = part[UU], s1x = part[L1X],
            s1y = part[L1Y];
      acc[XX] += sxx;
      acc[YY] += syy;
      acc[XmY] += sxy;
      acc[YmYold] += sdy;
      acc[UU] += suu;
      acc[L1X] += s1x;
      acc[L1Y] += s1y;
    }
    this->forwardTransform(b);
    sums[static_cast<std::size_t>(k)] = acc;
  }

  this->Times.atomPass += secondsSince(t0);
  std::array<double, SumCount> total = sumOverAtoms(sums);
  for (int k = 0; k < this->K; ++k)
  {
    this->Energies[static_cast<std::size_t>(k)] = sums[static_cast<std::size_t>(k)][YY];
  }
  double fidelityTotal = fidelity2N;
  if (this->Slab)
  {
    // one reduction per iteration: the sums, the atoms' energies and the x-step's residual
    std::vector<double> all(total.begin(), total.end());
    all.insert(all.end(), this->Energies.begin(), this->Energies.end());
    all.push_back(fidelity2N);
    this->reduce(all);
    std::copy(all.begin(), all.begin() + SumCount, total.begin());
    std::copy(all.begin() + SumCount, all.begin() + SumCount + this->K, this->Energies.begin());
    fidelityTotal = all.back();
  }
  IterationRecord rec;
  rec.dataFidelity = fidelityTotal / (2.0 * this->Total);
  rec.regulariser = lambda * total[L1X];
  rec.objective = rec.dataFidelity + rec.regulariser;
  setResiduals(rec, { total[XX], total[YY], total[XmY], total[YmYold], total[UU] }, this->Rho);
  this->PendingFactor = this->Options.penalty.factor(this->Iterations, rec.primalResidual, rec.dualResidual);
  ++this->Iterations;
  this->Last = rec;
  return rec;
}

double SparseCoder::responses(const std::vector<float*>& out, float* sum, double* dataFidelity, const Shape* crop)
{
  if (static_cast<int>(out.size()) != this->K)
  {
    throw std::invalid_argument("SparseCoder::responses: one output per atom is required");
  }
  const Shape region = crop ? *crop : this->Grid;
  if (region.nx > this->Grid.nx || region.ny > this->Grid.ny || region.nz > this->Grid.nz)
  {
    throw std::invalid_argument("SparseCoder::responses: crop larger than the grid");
  }
  bool aliased = false;
  for (int k = 0; k < this->K; ++k)
  {
    aliased = aliased || out[static_cast<std::size_t>(k)] == this->Codes[static_cast<std::size_t>(k)];
  }
  if (aliased && region != this->Grid)
  {
    throw std::invalid_argument("SparseCoder::responses: a cropped output cannot alias the codes");
  }
  const std::size_t m = this->Spectral.complexCount();
  const float invN = 1.0f / static_cast<float>(this->Total);
  std::vector<double> l1(static_cast<std::size_t>(this->K), 0.0);
  // spectra of the sparse maps
#pragma omp parallel for schedule(dynamic, 1) if (this->Parallel && worthParallel(this->N * this->K))
  for (int k = 0; k < this->K; ++k)
  {
    float* b = this->B.real(k);
    const float* y = this->Codes[static_cast<std::size_t>(k)];
    double s1 = 0.0;
    for (std::size_t i = 0; i < this->N; ++i)
    {
      s1 += std::fabs(y[i]);
    }
    l1[static_cast<std::size_t>(k)] = s1;
    toPadded(this->Grid, y, b);
    this->forwardTransform(b);
  }
  this->WorkValid = false;
  this->CodesConsumed = aliased; // then the sparse maps are gone: only a reset() can follow
  l1.push_back(residualEnergy(this->Df, this->Sf.data(), this->B));
  this->reduce(l1);
  const double fidelity = l1.back() / (2.0 * this->Total);
  l1.pop_back();
  const std::size_t row = this->Grid.paddedRow();
#pragma omp parallel for schedule(dynamic, 1) if (this->Parallel && worthParallel(this->N * this->K))
  for (int k = 0; k < this->K; ++k)
  {
    float* b = this->B.real(k);
    const float* d = this->Df.spectrum(k);
    for (std::size_t j = 0; j < m; ++j)
    {
      const float br = b[2 * j], bi = b[2 * j + 1];
      const float dr = d[2 * j], di = d[2 * j + 1];
      b[2 * j] = (dr * br - di * bi) * invN;
      b[2 * j + 1] = (dr * bi + di * br) * invN;
    }
    this->inverseTransform(b);
    float* o = out[static_cast<std::size_t>(k)];
    for (int z = 0; z < region.nz; ++z)
    {
      for (int y = 0; y < region.ny; ++y)
      {
        const float* in = b + (static_cast<std::size_t>(z) * this->Grid.ny + static_cast<std::size_t>(y)) * row;
        float* dst = o + (static_cast<std::size_t>(z) * region.ny + static_cast<std::size_t>(y)) * region.nx;
        std::copy(in, in + region.nx, dst);
      }
    }
  }
  if (sum)
  {
    const std::size_t n = region.count();
    const int K = this->K;
#pragma omp parallel for schedule(static) if (worthParallel(n * K))
    for (long long i = 0; i < static_cast<long long>(n); ++i)
    {
      float a = 0.0f;
      for (int k = 0; k < K; ++k)
      {
        a += out[static_cast<std::size_t>(k)][i];
      }
      sum[i] = a;
    }
  }
  double l1Total = 0.0;
  for (double v : l1)
  {
    l1Total += v;
  }
  if (dataFidelity)
  {
    *dataFidelity = fidelity;
  }
  return fidelity + this->Options.lambda * l1Total;
}

void synthesize(const SpectrumStack& d, const std::vector<const float*>& maps, float* out)
{
  const Shape& g = d.shape();
  const PlanPair& plans = plansFor(g);
  const std::size_t m = g.complexCount();
  const float invN = 1.0f / static_cast<float>(g.count());
  AlignedFloats total(g.bufferFloats());
  AlignedFloats buffer(g.bufferFloats());
  for (int k = 0; k < d.count(); ++k)
  {
    toPadded(g, maps[static_cast<std::size_t>(k)], buffer.data());
    forward(plans, buffer.data());
    const float* dk = d.spectrum(k);
    const float* b = buffer.data();
    float* t = total.data();
    for (std::size_t j = 0; j < m; ++j)
    {
      t[2 * j] += dk[2 * j] * b[2 * j] - dk[2 * j + 1] * b[2 * j + 1];
      t[2 * j + 1] += dk[2 * j] * b[2 * j + 1] + dk[2 * j + 1] * b[2 * j];
    }
  }
  inverse(plans, total.data());
  fromPadded(g, total.data(), out, invN);
}

void correlate(const SpectrumStack& d, const float* signal, const std::vector<float*>& out)
{
  const Shape& g = d.shape();
  const PlanPair& plans = plansFor(g);
  const std::size_t m = g.complexCount();
  const float invN = 1.0f / static_cast<float>(g.count());
  AlignedFloats sf(g.bufferFloats());
  toPadded(g, signal, sf.data());
  forward(plans, sf.data());
  const int K = d.count();
#pragma omp parallel
  {
    AlignedFloats buffer(g.bufferFloats());
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < K; ++k)
    {
      const float* dk = d.spectrum(k);
      const float* s = sf.data();
      float* b = buffer.data();
      for (std::size_t j = 0; j < m; ++j)
      {
        // conj(D_k) S
        b[2 * j] = dk[2 * j] * s[2 * j] + dk[2 * j + 1] * s[2 * j + 1];
        b[2 * j + 1] = dk[2 * j] * s[2 * j + 1] - dk[2 * j + 1] * s[2 * j];
      }
      inverse(plans, b);
      fromPadded(g, b, out[static_cast<std::size_t>(k)], invN);
    }
  }
}

} // namespace csc
} // namespace sparsevr
