#pragma once
// Ascending sort of float values without NaN, by their bits (LSD radix sort, 3 passes of 11
// bits). The forest's quantiser sorts a 65536-voxel sample of every feature; std::sort took
// about 4 ms a feature (0.26 s of a 64^3 volume's 125 features on 2 threads), the radix sort
// about a tenth of that. The order is std::sort's, but for -0 and +0, which compare equal
// there and come -0 first here.

#include <vector>

namespace sparsevr
{

void sortFloats(std::vector<float>& values);

} // namespace sparsevr
