// Recomposition of the Probabilistic Volume after a transfer-function edit: composeRGBA over n^3
// voxels and C classes (Eq. 8-9 into 8-bit RGBA), against a floor measured in the same run.
//
//   ProbabilisticCompositorBenchmark [--sizes 128,256] [--classes 6] [--repeats 5]
//
// Two kinds of probabilities: "forest-like", a 24-site Voronoi partition of the cube into the C
// classes with soft boundaries 2-3 voxels wide and exact zeros elsewhere (what a random forest's
// vote fractions look like: most classes get no vote away from their region), and "dense",
// every class non-zero everywhere (random flat-Dirichlet draws), the worst case. Tables have
// 1024 samples per class, as the representation samples ParaView's lookup tables.
// Floor: one pass that reads every probability array and writes 4 bytes per voxel (the memory
// traffic the composition cannot avoid), with the same threads.
//
// Timings are wall milliseconds (median of --repeats) on whatever else runs on the machine: the
// load average is printed.

#include "common/Parallel.h"
#include "common/Random.h"
#include "compositor/ProbabilisticCompositor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::compositor;

namespace
{
double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string loadAverage()
{
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

using Volume = std::vector<std::vector<float>>;

Volume forestLike(int n, int classes)
{
  Rng rng(20241214);
  struct Site
  {
    double x, y, z;
    int c;
  };
  std::vector<Site> sites;
  for (int s = 0; s < 24; ++s)
  {
    // class 0 (the background) owns a third of the sites, as it owns most of a real volume
    const int c = s < 8 ? 0 : 1 + (s % (classes - 1));
    sites.push_back({ rng.uniform() * n, rng.uniform() * n, rng.uniform() * n, c });
  }
  const std::size_t count = static_cast<std::size_t>(n) * n * n;
  Volume p(static_cast<std::size_t>(classes), std::vector<float>(count, 0.0f));
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n; ++k)
  {
    std::vector<double> d(static_cast<std::size_t>(classes));
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        std::fill(d.begin(), d.end(), 1e30);
        for (const Site& s : sites)
        {
          const double dx = i - s.x, dy = j - s.y, dz = k - s.z;
          d[static_cast<std::size_t>(s.c)] =
            std::min(d[static_cast<std::size_t>(s.c)], std::sqrt(dx * dx + dy * dy + dz * dz));
        }
        const double nearest = *std::min_element(d.begin(), d.end());
        double sum = 0.0;
        std::vector<double> w(static_cast<std::size_t>(classes), 0.0);
        for (int c = 0; c < classes; ++c)
        {
          // a class more than 3 voxels further than the nearest one gets no vote at all
          const double excess = d[static_cast<std::size_t>(c)] - nearest;
          w[static_cast<std::size_t>(c)] = excess < 3.0 ? std::exp(-excess) : 0.0;
          sum += w[static_cast<std::size_t>(c)];
        }
        const std::size_t v = (static_cast<std::size_t>(k) * n + j) * n + i;
        for (int c = 0; c < classes; ++c)
          p[static_cast<std::size_t>(c)][v] = static_cast<float>(w[static_cast<std::size_t>(c)] / sum);
      }
  }
  return p;
}

Volume dense(int n, int classes)
{
  const std::size_t count = static_cast<std::size_t>(n) * n * n;
  Volume p(static_cast<std::size_t>(classes), std::vector<float>(count));
#pragma omp parallel for schedule(static)
  for (long long v = 0; v < static_cast<long long>(count); ++v)
  {
    double w[64], sum = 0.0;
    for (int c = 0; c < classes; ++c)
    {
      w[c] = -std::log(1.0 - hashUniform(7, static_cast<std::uint64_t>(v) * 64 + c));
      sum += w[c];
    }
    for (int c = 0; c < classes; ++c)
      p[static_cast<std::size_t>(c)][static_cast<std::size_t>(v)] = static_cast<float>(w[c] / sum);
  }
  return p;
}

std::vector<ClassTable> tables(int classes)
{
  std::vector<ClassTable> t(static_cast<std::size_t>(classes));
  for (int c = 0; c < classes; ++c)
  {
    t[static_cast<std::size_t>(c)].rgba.resize(4 * 1024);
    for (int s = 0; s < 1024; ++s)
    {
      const double p = s / 1023.0;
      for (int ch = 0; ch < 3; ++ch)
        t[static_cast<std::size_t>(c)].rgba[4 * s + ch] =
          static_cast<float>(0.5 + 0.5 * std::sin(3.0 * p + c + 2.0 * ch));
      t[static_cast<std::size_t>(c)].rgba[4 * s + 3] = static_cast<float>(c == 0 ? 0.0 : p * p);
    }
  }
  return t;
}

template <class F>
double median(int repeats, F&& f)
{
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r)
  {
    const double t0 = now();
    f();
    t.push_back(1000.0 * (now() - t0));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// Reads every probability and writes 4 bytes per voxel: the composition's unavoidable traffic.
void floorPass(const std::vector<const float*>& p, std::size_t count, std::uint8_t* out)
{
#pragma omp parallel for schedule(static)
  for (long long v = 0; v < static_cast<long long>(count); ++v)
  {
    float s = 0.0f;
    for (const float* a : p)
      s += a[v];
    const std::uint8_t b = static_cast<std::uint8_t>(s * 127.0f);
    std::memset(out + 4 * v, b, 4);
  }
}
} // namespace

int main(int argc, char** argv)
{
  std::vector<int> sizes = { 128, 256 };
  int classes = 6;
  int repeats = 5;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    if (!std::strcmp(argv[i], "--sizes"))
    {
      sizes.clear();
      std::stringstream s(argv[i + 1]);
      std::string item;
      while (std::getline(s, item, ','))
        sizes.push_back(std::atoi(item.c_str()));
    }
    else if (!std::strcmp(argv[i], "--classes"))
      classes = std::max(2, std::min(64, std::atoi(argv[i + 1])));
    else if (!std::strcmp(argv[i], "--repeats"))
      repeats = std::max(1, std::atoi(argv[i + 1]));
  }
  std::printf("Probabilistic Volume recomposition, %d classes, 1024-sample tables; load average %s\n",
    classes, loadAverage().c_str());
  std::printf("%6s %-12s %7s %12s %12s %8s\n", "size", "data", "threads", "compose ms",
    "floor ms", "ratio");
  const auto t = tables(classes);
  for (int n : sizes)
  {
    const std::size_t count = static_cast<std::size_t>(n) * n * n;
    std::vector<std::uint8_t> rgba(4 * count);
    for (const char* kind : { "forest-like", "dense" })
    {
      const Volume p = std::strcmp(kind, "dense") ? forestLike(n, classes) : dense(n, classes);
      std::vector<const float*> ptr;
      for (const auto& a : p)
        ptr.push_back(a.data());
      for (int threads : { 1, 2 })
      {
        ScopedThreadCount scope(threads);
        const double compose = median(repeats,
          [&] { composeRGBA(ptr, count, t, nullptr, CompositionOptions(), rgba.data()); });
        const double floor = median(repeats, [&] { floorPass(ptr, count, rgba.data()); });
        std::printf("%5d^3 %-12s %7d %12.1f %12.1f %8.2f\n", n, kind, threads, compose, floor,
          compose / floor);
      }
    }
  }
  std::printf("load average after: %s\n", loadAverage().c_str());
  return 0;
}
