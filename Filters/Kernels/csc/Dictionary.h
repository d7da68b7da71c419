#pragma once
// A convolutional dictionary: K atoms of one support (sx, sy, sz), x fastest. Atoms are centred:
// a coefficient at voxel p produces the atom's pattern with its centre voxel (sx/2, sy/2, sz/2)
// at p, so sparse maps mark where structures sit rather than their corners.

#include "csc/FFT.h"

#include <array>
#include <cstddef>
#include <vector>

namespace sparsevr
{
namespace csc
{

struct Dictionary
{
  int count = 0;
  std::array<int, 3> support{ 0, 0, 0 };
  std::vector<float> atoms; // count * supportCount() values

  Dictionary() = default;
  Dictionary(int k, const std::array<int, 3>& s)
    : count(k)
    , support(s)
    , atoms(static_cast<std::size_t>(k) * static_cast<std::size_t>(s[0]) * static_cast<std::size_t>(s[1]) *
        static_cast<std::size_t>(s[2]))
  {
  }
  std::size_t supportCount() const
  {
    return static_cast<std::size_t>(support[0]) * static_cast<std::size_t>(support[1]) *
      static_cast<std::size_t>(support[2]);
  }
  float* atom(int k) { return atoms.data() + static_cast<std::size_t>(k) * supportCount(); }
  const float* atom(int k) const { return atoms.data() + static_cast<std::size_t>(k) * supportCount(); }
  bool empty() const { return count == 0; }
};

// Offsets, in the padded real layout of an FFT buffer of `shape`, of the support voxels of a
// centred atom (in the atom's x-fastest order), wrapping around periodically.
std::vector<std::size_t> supportOffsets(const Shape& shape, const std::array<int, 3>& support);

// Writes atom k of `d` into the (zeroed) padded buffer at the centred, wrapped position.
void embedAtom(const Shape& shape, const std::vector<std::size_t>& offsets, const float* atom,
  std::size_t supportCount, float* padded);

// Unit l2 norm for every atom (zero atoms stay zero).
void normaliseAtoms(Dictionary& d);

} // namespace csc
} // namespace sparsevr
