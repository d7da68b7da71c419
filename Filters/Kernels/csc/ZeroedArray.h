#pragma once
// Zero-filled, 64-byte aligned arrays for the coder's large state (spectra, duals, codes), on
// transparent huge pages (common/allocateZeroedOnHugePages: a large array is always a fresh
// mapping, outside any HugePageReuse pool), whose pages come zeroed from the kernel at their first
// touch, so they are not cleared a second time, and a 2 MiB page takes one fault
// where 4 KiB pages take 512. Measured at 128^3 (default CSC features, perf): clearing the
// coder's 0.3 GB with memset and its 4 KiB page faults took 16% of the run's samples, and building
// the coder about 1 s of every level's coding, on one thread while the other waited.

#include "common/HugePages.h"

#include <cstddef>

namespace sparsevr
{
namespace csc
{

template <typename T>
class ZeroedArray
{
public:
  ZeroedArray() = default;
  explicit ZeroedArray(std::size_t n)
    : Data(static_cast<T*>(allocateZeroedOnHugePages(n * sizeof(T))))
    , Size(n)
  {
  }
  ~ZeroedArray() { this->reset(); }
  ZeroedArray(ZeroedArray&& o) noexcept
    : Data(o.Data)
    , Size(o.Size)
  {
    o.Data = nullptr;
    o.Size = 0;
  }
  ZeroedArray& operator=(ZeroedArray&& o) noexcept
  {
    if (this != &o)
    {
      this->reset();
      this->Data = o.Data;
      this->Size = o.Size;
      o.Data = nullptr;
      o.Size = 0;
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
    releaseHugePages(this->Data);
    this->Data = nullptr;
    this->Size = 0;
  }

private:
  T* Data = nullptr;
  std::size_t Size = 0;
};

} // namespace csc
} // namespace sparsevr
