#include "csc/SlabFFT.h"

#include <algorithm>
#include <cstring>
#include <new>

namespace sparsevr
{
namespace csc
{
namespace
{
std::size_t roundedFloats(std::size_t floats)
{
  return std::max<std::size_t>(16, (floats + 15) / 16 * 16);
}
} // namespace

void splitEvenly(int n, int ranks, std::vector<int>& first, std::vector<int>& count)
{
  first.assign(static_cast<std::size_t>(ranks), 0);
  count.assign(static_cast<std::size_t>(ranks), 0);
  int at = 0;
  for (int r = 0; r < ranks; ++r)
  {
    const int c = n / ranks + (r < n % ranks ? 1 : 0);
    first[static_cast<std::size_t>(r)] = at;
    count[static_cast<std::size_t>(r)] = c;
    at += c;
  }
}

std::size_t SlabFFT::scratchBytes(const Shape& grid, int ranks)
{
  // the send scratch holds one buffer, the receive block one rank's share of it
  const std::size_t hx = static_cast<std::size_t>(grid.halfX());
  const std::size_t planes = static_cast<std::size_t>((grid.nz + ranks - 1) / ranks);
  const std::size_t rows = static_cast<std::size_t>((grid.ny + ranks - 1) / ranks);
  const std::size_t local = std::max(2 * hx * static_cast<std::size_t>(grid.ny) * planes, 2 * hx * rows * static_cast<std::size_t>(grid.nz));
  return (roundedFloats(local) + 2 * roundedFloats(2 * hx * std::max(planes, rows) * std::max(planes, rows))) * sizeof(float);
}

SlabFFT::SlabFFT(const Shape& grid, Communicator& comm)
  : Grid(grid)
  , Comm(comm)
  , Rank(comm.rank())
  , Ranks(comm.size())
{
  splitEvenly(grid.nz, this->Ranks, this->Z0, this->NZ);
  splitEvenly(grid.ny, this->Ranks, this->Y0, this->NY);
  const std::size_t hx = static_cast<std::size_t>(grid.halfX());
  const std::size_t realFloats = 2 * hx * static_cast<std::size_t>(grid.ny) * static_cast<std::size_t>(this->planes());
  const std::size_t spectrumFloats = 2 * hx * static_cast<std::size_t>(this->rows()) * static_cast<std::size_t>(grid.nz);
  this->BufferFloats = roundedFloats(std::max(realFloats, spectrumFloats));
  this->Scratch = AlignedFloats(this->BufferFloats);
  // a block from or to any rank: its planes of this rank's rows, or its rows of this rank's planes
  std::size_t largestBlock = 0;
  for (int r = 0; r < this->Ranks; ++r)
  {
    largestBlock = std::max(largestBlock,
      std::max(static_cast<std::size_t>(this->NZ[static_cast<std::size_t>(r)]) * static_cast<std::size_t>(this->rows()),
        static_cast<std::size_t>(this->NY[static_cast<std::size_t>(r)]) * static_cast<std::size_t>(this->planes())));
  }
  this->Block = AlignedFloats(roundedFloats(2 * hx * largestBlock));
  this->Outgoing = AlignedFloats(roundedFloats(2 * hx * largestBlock));

  const unsigned flags = plannerFlags();
  const bool measure = flags != FFTW_ESTIMATE;
  std::lock_guard<std::mutex> lock(plannerMutex());
  fftwf_set_timelimit(measure ? 20.0 : FFTW_NO_TIMELIMIT);
  // planning may overwrite the array: plan on the scratch buffer, execute on the caller's
  float* r = this->Scratch.data();
  auto* c = reinterpret_cast<fftwf_complex*>(r);
  const int nx = grid.nx, ny = grid.ny, nz = grid.nz, h = grid.halfX();
  if (this->planes() > 0)
  {
    // the local z-planes: 2D transforms of (ny, nx) with rows padded to 2 h floats
    const int n2[2] = { ny, nx };
    const int realEmbed[2] = { ny, 2 * h };
    const int complexEmbed[2] = { ny, h };
    this->Planes2DForward = fftwf_plan_many_dft_r2c(2, n2, this->planes(), r, realEmbed, 1, ny * 2 * h, c, complexEmbed, 1, ny * h, flags);
    this->Planes2DInverse = fftwf_plan_many_dft_c2r(2, n2, this->planes(), c, complexEmbed, 1, ny * h, r, realEmbed, 1, ny * 2 * h, flags);
  }
  if (this->rows() > 0)
  {
    // along z for every (y, kx) of the local rows, laid out [y][kz][kx]
    fftwf_iodim alongf{ nz, h, h };
    fftwf_iodim loopsf[2] = { { this->rows(), nz * h, nz * h }, { h, 1, 1 } };
    this->AlongZForward = fftwf_plan_guru_dft(1, &alongf, 2, loopsf, c, c, FFTW_FORWARD, flags);
    this->AlongZInverse = fftwf_plan_guru_dft(1, &alongf, 2, loopsf, c, c, FFTW_BACKWARD, flags);
  }
  if ((this->planes() > 0 && (!this->Planes2DForward || !this->Planes2DInverse)) ||
    (this->rows() > 0 && (!this->AlongZForward || !this->AlongZInverse)))
  {
    throw std::bad_alloc();
  }
}

SlabFFT::~SlabFFT()
{
  std::lock_guard<std::mutex> lock(plannerMutex());
  for (fftwf_plan p : { this->Planes2DForward, this->Planes2DInverse, this->AlongZForward, this->AlongZInverse })
  {
    if (p)
    {
      fftwf_destroy_plan(p);
    }
  }
}

void SlabFFT::forward(float* buffer)
{
  if (this->Planes2DForward)
  {
    fftwf_execute_dft_r2c(this->Planes2DForward, buffer, reinterpret_cast<fftwf_complex*>(buffer));
  }
  this->transpose(buffer, true);
  if (this->AlongZForward)
  {
    auto* c = reinterpret_cast<fftwf_complex*>(buffer);
    fftwf_execute_dft(this->AlongZForward, c, c);
  }
}

void SlabFFT::inverse(float* buffer)
{
  if (this->AlongZInverse)
  {
    auto* c = reinterpret_cast<fftwf_complex*>(buffer);
    fftwf_execute_dft(this->AlongZInverse, c, c);
  }
  this->transpose(buffer, false);
  if (this->Planes2DInverse)
  {
    fftwf_execute_dft_c2r(this->Planes2DInverse, reinterpret_cast<fftwf_complex*>(buffer), buffer);
  }
}

// toSpectrum: the planes' layout [zl][y][kx] (all y) becomes [yl][z][kx] (all z); else back.
// Complex values are moved as pairs of floats.
void SlabFFT::transpose(float* buffer, bool toSpectrum)
{
  const std::size_t h2 = 2 * static_cast<std::size_t>(this->Grid.halfX()); // floats per (z, y)
  const std::size_t ny = static_cast<std::size_t>(this->Grid.ny), nz = static_cast<std::size_t>(this->Grid.nz);
  const int me = this->Rank;
  const std::size_t myPlanes = static_cast<std::size_t>(this->planes()), myRows = static_cast<std::size_t>(this->rows());
  // what this rank holds for rank s, packed [zl][y in s's rows][kx] (to the spectrum) or
  // [y in my rows][z in s's planes][kx] (back); both have planes x rows x h2 floats
  auto sendBlock = [&](int s, float* out) {
    const std::size_t sy0 = static_cast<std::size_t>(this->Y0[static_cast<std::size_t>(s)]);
    const std::size_t sRows = static_cast<std::size_t>(this->NY[static_cast<std::size_t>(s)]);
    const std::size_t sz0 = static_cast<std::size_t>(this->Z0[static_cast<std::size_t>(s)]);
    const std::size_t sPlanes = static_cast<std::size_t>(this->NZ[static_cast<std::size_t>(s)]);
    if (toSpectrum)
    {
      for (std::size_t z = 0; z < myPlanes; ++z)
        for (std::size_t y = 0; y < sRows; ++y)
        {
          std::memcpy(out + (z * sRows + y) * h2, this->Scratch.data() + (z * ny + sy0 + y) * h2, h2 * sizeof(float));
        }
      return myPlanes * sRows * h2;
    }
    for (std::size_t y = 0; y < myRows; ++y)
      for (std::size_t z = 0; z < sPlanes; ++z)
      {
        std::memcpy(out + (y * sPlanes + z) * h2, this->Scratch.data() + (y * nz + sz0 + z) * h2, h2 * sizeof(float));
      }
    return myRows * sPlanes * h2;
  };
  // where a block from rank s goes in this rank's new layout
  auto placeBlock = [&](int s, const float* in) {
    const std::size_t sy0 = static_cast<std::size_t>(this->Y0[static_cast<std::size_t>(s)]);
    const std::size_t sRows = static_cast<std::size_t>(this->NY[static_cast<std::size_t>(s)]);
    const std::size_t sz0 = static_cast<std::size_t>(this->Z0[static_cast<std::size_t>(s)]);
    const std::size_t sPlanes = static_cast<std::size_t>(this->NZ[static_cast<std::size_t>(s)]);
    if (toSpectrum)
    {
      // s's planes of my rows, packed [zs][y][kx]
      for (std::size_t z = 0; z < sPlanes; ++z)
        for (std::size_t y = 0; y < myRows; ++y)
        {
          std::memcpy(buffer + (y * nz + sz0 + z) * h2, in + (z * myRows + y) * h2, h2 * sizeof(float));
        }
      return;
    }
    // s's rows of my planes, packed [ys][z][kx]
    for (std::size_t y = 0; y < sRows; ++y)
      for (std::size_t z = 0; z < myPlanes; ++z)
      {
        std::memcpy(buffer + (z * ny + sy0 + y) * h2, in + (y * myPlanes + z) * h2, h2 * sizeof(float));
      }
  };
  auto expected = [&](int s) {
    return toSpectrum ? static_cast<std::size_t>(this->NZ[static_cast<std::size_t>(s)]) * myRows * h2
                      : static_cast<std::size_t>(this->NY[static_cast<std::size_t>(s)]) * myPlanes * h2;
  };
  const std::size_t used = toSpectrum ? myPlanes * ny * h2 : myRows * nz * h2;
  std::memcpy(this->Scratch.data(), buffer, used * sizeof(float));
  sendBlock(me, this->Block.data());
  placeBlock(me, this->Block.data());
  exchangeWithEveryRank(
    this->Comm,
    [&](int other) {
      const std::size_t n = sendBlock(other, this->Outgoing.data());
      if (n > 0)
      {
        this->Comm.send(this->Outgoing.data(), n * sizeof(float), other, 7101);
      }
    },
    [&](int other) {
      const std::size_t n = expected(other);
      if (n > 0)
      {
        this->Comm.receive(this->Block.data(), n * sizeof(float), other, 7101);
        placeBlock(other, this->Block.data());
      }
    });
}

} // namespace csc
} // namespace sparsevr
