#pragma once
// Deterministic random numbers. Results of every kernel must be identical for the same seed
// whatever the thread count or the piece of the grid a process computes, so:
// - Rng is a small sequential generator (xoshiro256**), one per independent stream (per tree,
//   per level, ...), seeded through SplitMix64 from (seed, stream id);
// - hashNormal/hashUniform are counter-based: a value is a pure function of (seed, index), so a
//   voxel's noise does not depend on which process or thread computes it.
// std::*_distribution is avoided on purpose: its output differs between standard libraries.

#include <cmath>
#include <cstdint>
#include <limits>

namespace sparsevr
{

inline std::uint64_t splitmix64(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class Rng
{
public:
  using result_type = std::uint64_t;
  explicit Rng(std::uint64_t seed = 0, std::uint64_t stream = 0)
  {
    std::uint64_t x = splitmix64(seed ^ splitmix64(stream + 0x632BE59BD9B4E019ull));
    for (auto& s : this->S)
    {
      x = splitmix64(x);
      s = x;
    }
  }
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()() { return this->next(); }

  std::uint64_t next()
  {
    const std::uint64_t result = rotl(this->S[1] * 5, 7) * 9;
    const std::uint64_t t = this->S[1] << 17;
    this->S[2] ^= this->S[0];
    this->S[3] ^= this->S[1];
    this->S[1] ^= this->S[2];
    this->S[0] ^= this->S[3];
    this->S[2] ^= t;
    this->S[3] = rotl(this->S[3], 45);
    return result;
  }
  // uniform in [0, 1)
  double uniform() { return static_cast<double>(this->next() >> 11) * 0x1.0p-53; }
  // uniform integer in [0, n), n > 0 (Lemire's multiply-shift; the tiny bias is irrelevant here)
  std::uint64_t below(std::uint64_t n)
  {
    return static_cast<std::uint64_t>((static_cast<unsigned __int128>(this->next()) * n) >> 64);
  }
  double normal()
  {
    if (this->HasSpare)
    {
      this->HasSpare = false;
      return this->Spare;
    }
    double u, v, s;
    do
    {
      u = 2.0 * this->uniform() - 1.0;
      v = 2.0 * this->uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double m = std::sqrt(-2.0 * std::log(s) / s);
    this->Spare = v * m;
    this->HasSpare = true;
    return u * m;
  }

private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t S[4];
  double Spare = 0.0;
  bool HasSpare = false;
};

// uniform in [0, 1) as a pure function of (seed, index)
inline double hashUniform(std::uint64_t seed, std::uint64_t index)
{
  const std::uint64_t h = splitmix64(splitmix64(seed) ^ (index * 0xD1B54A32D192ED03ull));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

// standard normal as a pure function of (seed, index) (Box-Muller on two hashed uniforms)
inline double hashNormal(std::uint64_t seed, std::uint64_t index)
{
  const std::uint64_t a = splitmix64(splitmix64(seed) ^ (index * 0xD1B54A32D192ED03ull));
  const std::uint64_t b = splitmix64(a ^ 0x8CB92BA72F3D8DD7ull);
  const double u1 = (static_cast<double>(a >> 11) + 0.5) * 0x1.0p-53; // (0, 1)
  const double u2 = static_cast<double>(b >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

} // namespace sparsevr
