#pragma once
// Real 3D FFTs for convolutional sparse coding: in-place r2c/c2r plans cached per shape, FFTW
// wisdom cached on disk, and stacks of equally shaped spectra (one per atom).
//
// Parallelism is across atoms: every plan is single-threaded and executed with FFTW's new-array
// functions from several OpenMP threads at once. That keeps results independent of the thread
// count (a transform is always the same sequence of operations) and scales better on few cores
// than FFTW's own threads, which split every transform into barrier-separated stages.
//
// Planning: FFTW_MEASURE (times candidate algorithms, 0.3 s at 64^3 to several seconds at
// 256^3) unless SPARSEVR_FFTW_PLANNER=estimate, or =patient: FFTW_PATIENT tries more algorithms
// (a transform pair at 128^3 in 6.8 ms against 8.0-9.4 ms, at 64^3 0.60 against 0.82 ms, for
// planning in 9.2 s against 1.1 s at 128^3; features differ from MEASURE's plans in the last bits,
// as plans of other timings do). Measured plans are remembered in-process and
// their wisdom is stored in $SPARSEVR_FFTW_WISDOM (a file path; "off" disables the disk cache),
// by default $XDG_CACHE_HOME/sparsevr/fftw3f.wisdom or ~/.cache/sparsevr/fftw3f.wisdom. A plan
// chosen by timing may differ between processes (results then differ in the last bits), never
// between thread counts of one process.

#include <array>
#include <cstddef>
#include <cstdint>
#include <mutex>

#include <fftw3.h>

#include "csc/ZeroedArray.h"

namespace sparsevr
{
namespace csc
{

// Grid of a real signal, x fastest. Its half spectrum has (nx/2+1) x ny x nz complex values;
// the in-place layout pads every x row of the real array to 2*(nx/2+1) floats.
struct Shape
{
  int nx = 0, ny = 0, nz = 0;

  Shape() = default;
  Shape(int x, int y, int z)
    : nx(x)
    , ny(y)
    , nz(z)
  {
  }
  std::size_t count() const
  {
    return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz);
  }
  int halfX() const { return nx / 2 + 1; }
  std::size_t complexCount() const
  {
    return static_cast<std::size_t>(halfX()) * static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz);
  }
  std::size_t paddedRow() const { return 2 * static_cast<std::size_t>(halfX()); }
  // floats of one in-place buffer, rounded up to 64 bytes so that stacked buffers keep FFTW's
  // SIMD alignment (new-array execution requires the planning array's alignment)
  std::size_t bufferFloats() const { return (2 * complexCount() + 15) / 16 * 16; }
  int operator[](int a) const { return a == 0 ? nx : (a == 1 ? ny : nz); }
  bool operator==(const Shape& o) const { return nx == o.nx && ny == o.ny && nz == o.nz; }
  bool operator!=(const Shape& o) const { return !(*this == o); }
};

// Weight of half-spectrum entry with x frequency kx in a full-spectrum sum (Parseval): entries
// other than kx = 0 and (for even nx) kx = nx/2 stand for a conjugate pair.
inline float hermitianWeight(int kx, int nx)
{
  return (kx == 0 || (nx % 2 == 0 && kx == nx / 2)) ? 1.0f : 2.0f;
}

// Cached single-threaded in-place plans for one shape. Thread-safe to execute.
struct PlanPair
{
  fftwf_plan forward = nullptr; // r2c, in place
  fftwf_plan inverse = nullptr; // c2r, in place, unnormalised (c2r(r2c(x)) = N x)
};

// Plans for `shape`, created on first use (call from one thread at a time per process is not
// required: planning is serialised internally; do not call it inside parallel regions).
const PlanPair& plansFor(const Shape& shape);

// In-place transforms of one buffer of shape.bufferFloats() floats allocated by this module.
void forward(const PlanPair& plans, float* buffer);
void inverse(const PlanPair& plans, float* buffer);

// FFTW's planner is not thread-safe: every module that makes plans holds this while it does.
std::mutex& plannerMutex();

// Planner choice for new plans: true = FFTW_MEASURE (default), false = FFTW_ESTIMATE.
// Initialised from SPARSEVR_FFTW_PLANNER; plans already made are kept.
void setMeasurePlanning(bool measure);
bool measurePlanning();
// The FFTW planner flag for new plans (FFTW_ESTIMATE, FFTW_MEASURE or FFTW_PATIENT) and its name.
unsigned plannerFlags();
const char* plannerName();

// Where wisdom is read from and written to ("" = disk cache off).
const char* wisdomPath();

// Zero-filled, aligned float storage (csc/ZeroedArray.h: large buffers are huge-page mappings).
using AlignedFloats = ZeroedArray<float>;

// K in-place FFT buffers of one shape, contiguous: the real view of buffer k is a padded real
// array, the complex view its half spectrum.
class SpectrumStack
{
public:
  SpectrumStack() = default;
  SpectrumStack(const Shape& shape, int count);
  // Buffers of `strideFloats` floats each (at least shape.bufferFloats() of the spectrum's shape
  // is not required: a slab's real layout may be the larger one, see SlabFFT).
  SpectrumStack(const Shape& shape, int count, std::size_t strideFloats);

  const Shape& shape() const { return this->Grid; }
  int count() const { return this->Count; }
  std::size_t stride() const { return this->Stride; }
  float* real(int k) { return this->Storage.data() + static_cast<std::size_t>(k) * this->stride(); }
  const float* real(int k) const
  {
    return this->Storage.data() + static_cast<std::size_t>(k) * this->stride();
  }
  // interleaved (re, im) pairs
  float* spectrum(int k) { return this->real(k); }
  const float* spectrum(int k) const { return this->real(k); }
  std::size_t bytes() const { return this->Storage.size() * sizeof(float); }
  void clear();

private:
  Shape Grid;
  int Count = 0;
  std::size_t Stride = 0;
  AlignedFloats Storage;
};

// Copies an unpadded real array (x fastest) into the padded real layout of an FFT buffer
// (the row padding is zeroed) and back.
void toPadded(const Shape& shape, const float* dense, float* padded);
void fromPadded(const Shape& shape, const float* padded, float* dense, float scale = 1.0f);

// Bytes of one in-place buffer of `shape`.
inline std::size_t bufferBytes(const Shape& shape)
{
  return shape.bufferFloats() * sizeof(float);
}

// Whether a loop over `elements` values (atoms x voxels, say) is worth an OpenMP team: small
// problems finish faster on one thread than the team's barriers take when the cores are busy
// with other work. Results never depend on this choice (reductions are thread-count free).
inline bool worthParallel(std::size_t elements)
{
  return elements >= (std::size_t(1) << 19);
}

// Smallest n' >= n whose prime factors are 2, 3, 5 and 7 (sizes FFTW handles fastest).
int fftFriendlySize(int n);

} // namespace csc
} // namespace sparsevr
