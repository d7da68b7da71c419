#include "csc/Dictionary.h"

#include <cmath>
#include <cstring>

namespace sparsevr
{
namespace csc
{

std::vector<std::size_t> supportOffsets(const Shape& shape, const std::array<int, 3>& support)
{
  std::vector<std::size_t> offsets;
  offsets.reserve(static_cast<std::size_t>(support[0]) * support[1] * support[2]);
  const std::size_t row = shape.paddedRow();
  auto wrap = [](int v, int n) { return ((v % n) + n) % n; };
  for (int c = 0; c < support[2]; ++c)
  {
    const int z = wrap(c - support[2] / 2, shape.nz);
    for (int b = 0; b < support[1]; ++b)
    {
      const int y = wrap(b - support[1] / 2, shape.ny);
      for (int a = 0; a < support[0]; ++a)
      {
        const int x = wrap(a - support[0] / 2, shape.nx);
        offsets.push_back((static_cast<std::size_t>(z) * shape.ny + static_cast<std::size_t>(y)) * row +
          static_cast<std::size_t>(x));
      }
    }
  }
  return offsets;
}

void embedAtom(const Shape& shape, const std::vector<std::size_t>& offsets, const float* atom,
  std::size_t supportCount, float* padded)
{
  std::memset(padded, 0, shape.bufferFloats() * sizeof(float));
  for (std::size_t i = 0; i < supportCount; ++i)
  {
    padded[offsets[i]] = atom[i];
  }
}

void normaliseAtoms(Dictionary& d)
{
  const std::size_t n = d.supportCount();
  for (int k = 0; k < d.count; ++k)
  {
    float* a = d.atom(k);
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      s += static_cast<double>(a[i]) * a[i];
    }
    if (s > 0.0)
    {
      const float inv = static_cast<float>(1.0 / std::sqrt(s));
      for (std::size_t i = 0; i < n; ++i)
      {
        a[i] *= inv;
      }
    }
  }
}

} // namespace csc
} // namespace sparsevr
