// The forest's quantiser on a volume of feature columns like the default pipeline's (125
// features; a third of them sparse, as CSC responses are), with the sample sort it uses
// (sortFloats) against std::sort on the same samples, in one run.
//
//   QuantiserBenchmark [--size 64] [--features 125] [--repeats 5]
//
// Prints the seconds of fit() (sampling, sorting, edges) and encode() (every voxel's codes),
// and of sorting the 65536-value samples alone both ways (best of the repeats).

#include "common/FloatSort.h"
#include "common/Parallel.h"
#include "common/Random.h"
#include "forest/FeatureQuantiser.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::forest;

namespace
{
double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
} // namespace

int main(int argc, char** argv)
{
  int size = 64, features = 125, repeats = 5;
  for (int a = 1; a + 1 < argc; a += 2)
  {
    if (!std::strcmp(argv[a], "--size"))
      size = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--features"))
      features = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--repeats"))
      repeats = std::atoi(argv[a + 1]);
  }
  const std::size_t n = static_cast<std::size_t>(size) * size * size;
  const std::size_t F = static_cast<std::size_t>(features);
  std::vector<std::vector<float>> data(F, std::vector<float>(n));
  Rng rng(1, 0);
  for (std::size_t f = 0; f < F; ++f)
  {
    for (float& x : data[f])
    {
      const double v = rng.normal();
      x = static_cast<float>(f % 3 == 0 ? (v > 0.8 ? v - 0.8 : 0.0) : v); // every third: sparse
    }
  }
  std::vector<FeatureColumn> columns(F);
  std::vector<std::string> names(F);
  for (std::size_t f = 0; f < F; ++f)
  {
    columns[f].f32 = data[f].data();
    names[f] = "f" + std::to_string(f);
  }
  const std::size_t m = std::min<std::size_t>(65536, n);
  std::vector<std::vector<float>> samples(F);
  for (std::size_t f = 0; f < F; ++f)
  {
    for (std::size_t s = 0; s < m; ++s)
    {
      samples[f].push_back(data[f][FeatureQuantiser::sampleVoxel(s, m, n)]);
    }
  }
  double fit = 1e30, encode = 1e30, radix = 1e30, standard = 1e30;
  std::vector<std::uint8_t> codes(n * F);
  for (int r = 0; r < repeats; ++r)
  {
    double t = now();
    const FeatureQuantiser q = FeatureQuantiser::fit(columns, names, n);
    fit = std::min(fit, now() - t);
    t = now();
    q.encode(columns, 0, n, codes.data());
    encode = std::min(encode, now() - t);
    std::vector<std::vector<float>> a = samples, b = samples;
    t = now();
#pragma omp parallel for schedule(dynamic, 1)
    for (long long f = 0; f < static_cast<long long>(F); ++f)
    {
      sortFloats(a[static_cast<std::size_t>(f)]);
    }
    radix = std::min(radix, now() - t);
    t = now();
#pragma omp parallel for schedule(dynamic, 1)
    for (long long f = 0; f < static_cast<long long>(F); ++f)
    {
      std::sort(b[static_cast<std::size_t>(f)].begin(), b[static_cast<std::size_t>(f)].end());
    }
    standard = std::min(standard, now() - t);
    if (a != b)
    {
      std::printf("the two sorts differ\n");
      return 1;
    }
  }
  std::printf("%d^3 voxels x %d features, %d threads, best of %d\n", size, features, maxThreads(), repeats);
  std::printf("fit (sample %zu, sort, edges): %.3f s; encode: %.3f s\n", m, fit, encode);
  std::printf("sorting the samples alone: sortFloats %.3f s, std::sort %.3f s (%.1fx)\n", radix, standard,
    standard / radix);
  return 0;
}
