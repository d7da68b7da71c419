#pragma once
// Zero-filled, 64-byte aligned arrays for the coder's large state (spectra, duals, codes).
//
// Arrays of 2 MiB or more are anonymous mappings aligned to 2 MiB and advised for transparent
// huge pages: the kernel hands their pages out zeroed on first touch, so they are not cleared a
// second time, and a 2 MiB page takes one fault where 4 KiB pages take 512. Measured at 128^3
// (default CSC features, perf): clearing the coder's 0.3 GB with memset and its 4 KiB page
// faults took 16% of the run's samples, and the coder's construction about 1 s of every level's
// 5-8 s, on one thread while the other waited. Smaller arrays come from fftwf_malloc and are
// cleared (FFTW's SIMD alignment; a mapping would round them up to a page).

#include <cstddef>
#include <cstdint>

namespace sparsevr
{
namespace csc
{

// `bytes` zero bytes, at least 64-byte aligned; *mappedBytes is the length of the mapping that
// holds them (0: from fftwf_malloc). Throws std::bad_alloc.
void* allocateZeroed(std::size_t bytes, std::size_t* mappedBytes);
void releaseZeroed(void* data, std::size_t mappedBytes);

template <typename T>
class ZeroedArray
{
public:
  ZeroedArray() = default;
  explicit ZeroedArray(std::size_t n)
    : Size(n)
  {
    if (n > 0)
    {
      this->Data = static_cast<T*>(allocateZeroed(n * sizeof(T), &this->Mapped));
    }
  }
  ~ZeroedArray() { this->reset(); }
  ZeroedArray(ZeroedArray&& o) noexcept
    : Data(o.Data)
    , Size(o.Size)
    , Mapped(o.Mapped)
  {
    o.Data = nullptr;
    o.Size = 0;
    o.Mapped = 0;
  }
  ZeroedArray& operator=(ZeroedArray&& o) noexcept
  {
    if (this != &o)
    {
      this->reset();
      this->Data = o.Data;
      this->Size = o.Size;
      this->Mapped = o.Mapped;
      o.Data = nullptr;
      o.Size = 0;
      o.Mapped = 0;
    }
    return *this;
  }
  ZeroedArray(const ZeroedArray&) = delete;
  ZeroedArray& operator=(const ZeroedArray&) = delete;

  T* data() { return this->Data; }
  const T* data() const { return this->Data; }
  std::size_t size() const { return this->Size; }
  T* begin() { return this->Data; }
  T* end() { return this->Data + this->Size; }
  T& operator[](std::size_t i) { return this->Data[i]; }
  const T& operator[](std::size_t i) const { return this->Data[i]; }
  void reset()
  {
    if (this->Data)
    {
      releaseZeroed(this->Data, this->Mapped);
    }
    this->Data = nullptr;
    this->Size = 0;
    this->Mapped = 0;
  }

private:
  T* Data = nullptr;
  std::size_t Size = 0;
  std::size_t Mapped = 0;
};

} // namespace csc
} // namespace sparsevr
