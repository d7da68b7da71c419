#pragma once
// The voxels of a grid given by its dimensions (x, y, z), as the CSC kernels count their levels'
// grids, blocks and learning mosaics.

#include <array>
#include <cstddef>

namespace sparsevr
{
namespace csc
{

inline std::size_t countOf(const std::array<int, 3>& d)
{
  return static_cast<std::size_t>(d[0]) * static_cast<std::size_t>(d[1]) * static_cast<std::size_t>(d[2]);
}

} // namespace csc
} // namespace sparsevr
