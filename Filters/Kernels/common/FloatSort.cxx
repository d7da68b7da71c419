#include "common/FloatSort.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

namespace sparsevr
{
namespace
{
// Bits of a float as an unsigned key in the floats' order: negative values have every bit
// flipped (larger magnitude, smaller key), positive ones only the sign bit.
std::uint32_t keyOf(float v)
{
  std::uint32_t u;
  std::memcpy(&u, &v, sizeof(u));
  return u ^ ((u >> 31) ? 0xFFFFFFFFu : 0x80000000u);
}

float valueOf(std::uint32_t key)
{
  const std::uint32_t u = key ^ ((key >> 31) ? 0x80000000u : 0xFFFFFFFFu);
  float v;
  std::memcpy(&v, &u, sizeof(v));
  return v;
}
} // namespace

void sortFloats(std::vector<float>& values)
{
  const std::size_t n = values.size();
  if (n < 256)
  {
    std::sort(values.begin(), values.end()); // the passes' counting costs more than this
    return;
  }
  constexpr int Bits = 11;
  constexpr std::uint32_t Radix = 1u << Bits;
  std::vector<std::uint32_t> keys(n), other(n);
  std::array<std::array<std::size_t, Radix>, 3> counts{};
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::uint32_t k = keyOf(values[i]);
    keys[i] = k;
    ++counts[0][k & (Radix - 1)];
    ++counts[1][(k >> Bits) & (Radix - 1)];
    ++counts[2][k >> (2 * Bits)];
  }
  for (int pass = 0; pass < 3; ++pass)
  {
    auto& c = counts[static_cast<std::size_t>(pass)];
    const int shift = pass * Bits;
    if (c[keys[0] >> shift & (Radix - 1)] == n)
    {
      continue; // every key has the same digit here: nothing moves
    }
    std::size_t sum = 0;
    for (auto& x : c)
    {
      const std::size_t count = x;
      x = sum;
      sum += count;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::uint32_t k = keys[i];
      other[c[k >> shift & (Radix - 1)]++] = k;
    }
    keys.swap(other);
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    values[i] = valueOf(keys[i]);
  }
}

} // namespace sparsevr
