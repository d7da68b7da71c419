#pragma once
// Ascending sort of float values without NaN, by their bits (LSD radix sort, 3 passes of 11
// bits). The forest's quantiser sorts a 65536-voxel sample of every feature; on one thread
// std::sort took 3.2 ms a feature, this sort 0.24 ms (QuantiserBenchmark: 125 samples, 0.405 s
// against 0.030 s). The order is std::sort's, but for -0 and +0, which compare equal there and
// come -0 first here.

#include <vector>

namespace sparsevr
{

void sortFloats(std::vector<float>& values);

} // namespace sparsevr
