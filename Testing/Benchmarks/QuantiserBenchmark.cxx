// The forest's quantiser on volumes of feature columns with the distributions filter responses
// have, and its sample sort (sortFloats) against std::sort on the same samples, in one run.
//
//   QuantiserBenchmark [--size 128] [--features 50,125] [--threads 2,1] [--repeats 3]
//                      [--distributions gaussian,sparse,heavy,bank] [--double] [--row 512]
//
// Per distribution and feature count: seconds of fit() (sampling, sorting, edges), of allocating
// and first touching the codes as a zero-filled std::vector and as the Forest Classifier's
// CodeBuffer (on transparent huge pages), and of encode() (every voxel's codes, best of the
// repeats) per thread count, as values per second, against a floor measured in the same run
// (reading every float feature value once and writing every code once), and of encode() called
// row by row (rows of --row voxels, 512 unless given).
// Every 61st voxel's codes are checked against the one-value reference FeatureQuantiser::code(),
// and a hash of all codes is printed, so that two builds can be compared bit for bit.
//
// Distributions (feature f of F):
//   gaussian  100 + (5 + f) N(0, 1), an intensity-like smoothing
//   sparse    max(0, N - 0.8): 79% exact zeros, as rectified or CSC responses
//   heavy     exp(2 N) (structure-tensor-like) for even f, N1 exp(1.5 N2) (a Laplacian's heavy
//             symmetric tails around 0) for odd f
//   bank      cycling through N(0, 1), gaussian, sparse and the two heavy ones: a filter bank's mix

#include "common/FloatSort.h"
#include "common/Parallel.h"
#include "common/Random.h"
#include "common/CodeBuffer.h"
#include "forest/FeatureQuantiser.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

using namespace sparsevr;
using namespace sparsevr::forest;

namespace
{
double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::vector<std::string> splitList(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
  {
    items.push_back(item);
  }
  return items;
}

enum class Kind
{
  Normal,
  Gaussian,
  Sparse,
  LogNormal,
  Symmetric
};

// the distribution of feature f under a named mix (see the header)
Kind kindOf(const std::string& distribution, std::size_t f)
{
  if (distribution == "bank")
  {
    static const Kind mix[] = { Kind::Normal, Kind::Gaussian, Kind::Sparse, Kind::LogNormal, Kind::Symmetric };
    return mix[f % 5];
  }
  if (distribution == "heavy")
    return f % 2 == 0 ? Kind::LogNormal : Kind::Symmetric;
  if (distribution == "gaussian")
    return Kind::Gaussian;
  if (distribution == "sparse")
    return Kind::Sparse;
  std::fprintf(stderr, "unknown distribution '%s' (gaussian, sparse, heavy, bank)\n", distribution.c_str());
  std::exit(2);
}

float sampleOf(Kind kind, std::size_t f, Rng& rng)
{
  const double a = rng.normal();
  switch (kind)
  {
    case Kind::Normal:
      return static_cast<float>(a);
    case Kind::Gaussian:
      return static_cast<float>(100.0 + (5.0 + static_cast<double>(f)) * a);
    case Kind::Sparse:
      return static_cast<float>(a > 0.8 ? a - 0.8 : 0.0);
    case Kind::LogNormal:
      return static_cast<float>(std::exp(2.0 * a));
    case Kind::Symmetric:
      break;
  }
  return static_cast<float>(a * std::exp(1.5 * rng.normal()));
}

std::uint64_t fnv1a(const std::vector<std::uint8_t>& bytes)
{
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::uint8_t b : bytes)
  {
    h = (h ^ b) * 0x100000001b3ull;
  }
  return h;
}

// Reads every value once and writes every code once, in the voxel blocks encode() uses: what no
// encoder can beat on this machine.
double floorSeconds(const std::vector<std::vector<float>>& data, std::vector<std::uint8_t>& codes)
{
  const std::size_t F = data.size(), n = data[0].size();
  const double t = now();
  std::vector<std::uint32_t> bits(F, 0);
#pragma omp parallel for schedule(static)
  for (long long f = 0; f < static_cast<long long>(F); ++f)
  {
    std::uint32_t acc = 0;
    const float* x = data[static_cast<std::size_t>(f)].data();
    for (std::size_t i = 0; i < n; ++i)
    {
      std::uint32_t b;
      std::memcpy(&b, x + i, 4);
      acc |= b;
    }
    bits[static_cast<std::size_t>(f)] = acc;
  }
  const long long chunks = 64;
#pragma omp parallel for schedule(static)
  for (long long c = 0; c < chunks; ++c)
  {
    const std::size_t b = codes.size() * static_cast<std::size_t>(c) / chunks;
    const std::size_t e = codes.size() * static_cast<std::size_t>(c + 1) / chunks;
    std::memset(codes.data() + b, static_cast<int>(bits[0] & 1u), e - b);
  }
  return now() - t;
}
} // namespace

int main(int argc, char** argv)
{
  int size = 128, repeats = 3, row = 512;
  std::string featureList = "50,125", threadList = "2,1", distributionList = "gaussian,sparse,heavy,bank";
  bool asDouble = false;
  for (int a = 1; a < argc; ++a)
  {
    const bool hasValue = a + 1 < argc;
    if (!std::strcmp(argv[a], "--size") && hasValue)
      size = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--features") && hasValue)
      featureList = argv[++a];
    else if (!std::strcmp(argv[a], "--threads") && hasValue)
      threadList = argv[++a];
    else if (!std::strcmp(argv[a], "--repeats") && hasValue)
      repeats = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--distributions") && hasValue)
      distributionList = argv[++a];
    else if (!std::strcmp(argv[a], "--row") && hasValue)
      row = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--double"))
      asDouble = true;
    else
    {
      std::fprintf(stderr, "unknown argument '%s'\n", argv[a]);
      return 2;
    }
  }
  const std::size_t n = static_cast<std::size_t>(size) * size * size;
  const std::size_t rowVoxels = static_cast<std::size_t>(std::max(1, row));
  std::printf("%d^3 voxels, %s columns, best of %d; Mvalues/s = million feature values encoded per second\n",
    size, asDouble ? "double" : "float", repeats);
  std::vector<std::vector<float>> samples; // of the last case, for the sort comparison
  bool allMatch = true;
  for (const std::string& fs : splitList(featureList))
  {
    const std::size_t F = static_cast<std::size_t>(std::atoi(fs.c_str()));
    for (const std::string& distribution : splitList(distributionList))
    {
      kindOf(distribution, 0); // an unknown name stops here, not in a parallel region
      std::vector<std::vector<float>> data(F, std::vector<float>(n));
#pragma omp parallel for schedule(dynamic, 1)
      for (long long f = 0; f < static_cast<long long>(F); ++f)
      {
        Rng rng(1, static_cast<std::uint64_t>(f));
        const Kind kind = kindOf(distribution, static_cast<std::size_t>(f));
        for (float& x : data[static_cast<std::size_t>(f)])
        {
          x = sampleOf(kind, static_cast<std::size_t>(f), rng);
        }
      }
      std::vector<std::vector<double>> wide(asDouble ? F : 0);
      std::vector<FeatureColumn> columns(F);
      std::vector<std::string> names(F);
      for (std::size_t f = 0; f < F; ++f)
      {
        if (asDouble)
        {
          wide[f].assign(data[f].begin(), data[f].end());
          columns[f].f64 = wide[f].data();
        }
        else
        {
          columns[f].f32 = data[f].data();
        }
        names[f] = "f" + std::to_string(f);
      }
      // a zero-filled vector (every page touched on one thread), against the classifier's
      // CodeBuffer touched once (encode() touches its pages as it writes them)
      double t0 = now();
      std::vector<std::uint8_t> codes(n * F);
      const double allocate = now() - t0;
      t0 = now();
      {
        sparsevr::CodeBuffer buffer;
        buffer.resize(n * F);
        std::memset(buffer.data(), 0, n * F);
      }
      const double allocateHuge = now() - t0;
      double fit = 1e30;
      FeatureQuantiser q;
      for (int r = 0; r < repeats; ++r)
      {
        const double t = now();
        q = FeatureQuantiser::fit(columns, names, n);
        fit = std::min(fit, now() - t);
      }
      std::printf("%s, %zu features (%.0f M values): fit %.3f s; codes allocated and touched: zero-filled vector %.3f s, "
                  "CodeBuffer %.3f s\n",
        distribution.c_str(), F, static_cast<double>(n * F) * 1e-6, fit, allocate, allocateHuge);
      std::uint64_t hash = 0;
      for (const std::string& ts : splitList(threadList))
      {
        const int threads = std::atoi(ts.c_str());
        const ScopedThreadCount scoped(threads);
        double encode = 1e30, floor = 1e30;
        for (int r = 0; r < repeats; ++r)
        {
          double t = now();
          q.encode(columns, 0, n, codes.data());
          encode = std::min(encode, now() - t);
          const std::uint64_t h = fnv1a(codes);
          if (hash != 0 && h != hash)
          {
            std::printf("  the codes differ between thread counts\n");
            allMatch = false;
          }
          hash = h;
          floor = std::min(floor, floorSeconds(data, codes));
        }
        // row by row, as a streamed prediction encodes an extent narrower than its features'
        const std::size_t rows = std::min<std::size_t>(2000, n / rowVoxels);
        double t = now();
        for (std::size_t r = 0; r < rows; ++r)
        {
          const std::size_t v0 = r * rowVoxels;
          q.encode(columns, v0, v0 + rowVoxels, codes.data() + v0 * F);
        }
        const double perRow = (now() - t) / static_cast<double>(rows);
        const double values = static_cast<double>(n * F);
        std::printf("  %d threads: encode %.3f s, %.0f Mvalues/s; floor %.3f s, %.0f Mvalues/s; rows of %d voxels %.1f us each\n",
          threads, encode, values / encode * 1e-6, floor, values / floor * 1e-6, static_cast<int>(rowVoxels), perRow * 1e6);
      }
      q.encode(columns, 0, n, codes.data());
      std::size_t wrong = 0;
      for (std::size_t v = 0; v < n; v += 61)
      {
        for (std::size_t f = 0; f < F; ++f)
        {
          wrong += codes[v * F + f] != q.code(static_cast<int>(f), columns[f].at(v));
        }
      }
      allMatch = allMatch && wrong == 0;
      std::printf("  codes hash %016llx; %zu of the checked codes differ from code()\n",
        static_cast<unsigned long long>(hash), wrong);
      const std::size_t m = std::min<std::size_t>(QuantiserSampleSize, n);
      samples.assign(F, std::vector<float>());
      for (std::size_t f = 0; f < F; ++f)
      {
        for (std::size_t s = 0; s < m; ++s)
        {
          samples[f].push_back(data[f][FeatureQuantiser::sampleVoxel(s, m, n)]);
        }
      }
    }
  }
  double radix = 1e30, standard = 1e30;
  for (int r = 0; r < repeats; ++r)
  {
    std::vector<std::vector<float>> a = samples, b = samples;
    double t = now();
#pragma omp parallel for schedule(dynamic, 1)
    for (long long f = 0; f < static_cast<long long>(a.size()); ++f)
    {
      sortFloats(a[static_cast<std::size_t>(f)]);
    }
    radix = std::min(radix, now() - t);
    t = now();
#pragma omp parallel for schedule(dynamic, 1)
    for (long long f = 0; f < static_cast<long long>(b.size()); ++f)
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
  std::printf("sorting the last case's %zu samples alone (%d threads): sortFloats %.3f s, std::sort %.3f s (%.1fx)\n",
    samples.size(), maxThreads(), radix, standard, standard / radix);
  return allMatch ? 0 : 1;
}
