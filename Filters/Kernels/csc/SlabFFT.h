#pragma once
// Real 3D FFTs of a grid split over ranks in z-slabs, for coding a volume whole on several ranks
// (csc/SlabCoding.h): rank r holds the z-planes [z0, z0 + nz_r) of the real grid, x fastest,
// every x row padded to 2 (nx/2 + 1) floats as in FFT.h's in-place layout, and after forward()
// the half spectrum of the y-rows [y0, y0 + ny_r) for every z frequency, laid out
// [y][kz][kx] (kx fastest). Every per-frequency operation of the ADMM (the x-step's solve, the
// residual energy, products with atom spectra) works on the local part of the spectrum as on
// the whole one, so a rank stores 1/P of every spectrum and of every sparse map.
//
// A transform is FFTW's own decomposition of a distributed FFT (fftw-mpi does the same): 2D
// r2c transforms of the local z-planes, a transpose (each rank sends every other rank the
// y-rows it will own), 1D transforms along z. The transpose goes through SparseVR's
// Communicator rather than fftw-mpi, so that the kernels stay free of MPI: the unit tests run
// the same code on threads, and the VTK adapters on vtkMultiProcessController. Exchanges are
// pairwise in one global order (lower rank sends first), so blocking sends never wait in a
// cycle. Both transforms are collectives: every rank calls them in the same order.
//
// Unnormalised like FFT.h's plans: inverse(forward(x)) = nx ny nz x.

#include "common/Communicator.h"
#include "csc/FFT.h"

#include <cstddef>
#include <vector>

namespace sparsevr
{
namespace csc
{

class SlabFFT
{
public:
  // `grid` is the whole grid; planes and rows are split as evenly as possible (lower ranks get
  // the extra ones; a rank may get none when there are more ranks than planes).
  SlabFFT(const Shape& grid, Communicator& comm);
  ~SlabFFT();
  SlabFFT(const SlabFFT&) = delete;
  SlabFFT& operator=(const SlabFFT&) = delete;

  const Shape& grid() const { return this->Grid; }
  Communicator& communicator() const { return this->Comm; }
  // This rank's z-planes and (in the spectrum) y-rows.
  int z0() const { return this->Z0[static_cast<std::size_t>(this->Rank)]; }
  int planes() const { return this->NZ[static_cast<std::size_t>(this->Rank)]; }
  int y0() const { return this->Y0[static_cast<std::size_t>(this->Rank)]; }
  int rows() const { return this->NY[static_cast<std::size_t>(this->Rank)]; }
  // The z-planes of rank r.
  int z0Of(int r) const { return this->Z0[static_cast<std::size_t>(r)]; }
  int planesOf(int r) const { return this->NZ[static_cast<std::size_t>(r)]; }

  // The real slab (nx, ny, planes) and the shape whose half spectrum has this rank's entries
  // (nx, rows, nz): complexCount(), halfX() and nx of it describe the local spectrum.
  Shape realShape() const { return Shape(this->Grid.nx, this->Grid.ny, this->planes()); }
  Shape spectrumShape() const { return Shape(this->Grid.nx, this->rows(), this->Grid.nz); }
  // Floats of one in-place buffer: the larger of the padded real slab and the local spectrum,
  // rounded up to 64 bytes (at least 16 floats, so that an empty rank still has a buffer).
  std::size_t bufferFloats() const { return this->BufferFloats; }

  void forward(float* buffer);
  void inverse(float* buffer);

  // Bytes one instance allocates besides the caller's buffers (its scratch buffers).
  static std::size_t scratchBytes(const Shape& grid, int ranks);

private:
  void transpose(float* buffer, bool toSpectrum);

  Shape Grid;
  Communicator& Comm;
  int Rank = 0, Ranks = 1;
  std::vector<int> Z0, NZ, Y0, NY;
  std::size_t BufferFloats = 0;
  AlignedFloats Scratch, Block, Outgoing;
  fftwf_plan Planes2DForward = nullptr, Planes2DInverse = nullptr;
  fftwf_plan AlongZForward = nullptr, AlongZInverse = nullptr;
};

// Splits n items over `ranks` as evenly as possible: first[r], count[r].
void splitEvenly(int n, int ranks, std::vector<int>& first, std::vector<int>& count);

} // namespace csc
} // namespace sparsevr
