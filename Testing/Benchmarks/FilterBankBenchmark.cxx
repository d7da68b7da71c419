// Filter Bank Features against scipy.ndimage (and VIGRA when importable) on the same volume and
// the same features, in one run.
//
//   FilterBankBenchmark [--sizes 96,128] [--repeat 3] [--scene BallsAndRods] [--noise 0.3]
//                       [--out DIR] [--no-scipy] [--slab-planes N]
//
// For each size the volume is a Synthetic Scene (default BallsAndRods, noise 0.3). SparseVR's
// kernel computes the default set (50 features, scales 0.7 1 1.6 3.5 5) with every thread and
// with one; the best of --repeat runs is reported (outputs allocated once, as the filter's are
// before it calls the kernel). The volume and SparseVR's features are exported to DIR and
// FilterBankBenchmarkScipy.py computes the same features with scipy.ndimage (the reference
// pipeline's definitions) in the same run, prints its time, the ratio, and per family the largest
// difference relative to the feature's value range; then VIGRA's (ilastik's library) timing if
// python3-vigra is installed. Timings are wall seconds on whatever else runs: note the load.
// --slab-planes N also computes the volume as z-slabs of N planes, each from its own call into
// new arrays (as a stream asks for them), without and with page reuse between slabs, prints those
// times against the whole volume's and checks that the slabs' features equal the whole volume's.

#include "common/HugePages.h"
#include "common/Memory.h"
#include "common/Parallel.h"
#include "features/FilterBank.h"
#include "scenes/SyntheticScenes.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#ifndef SPARSEVR_SCIPY_SCRIPT
#define SPARSEVR_SCIPY_SCRIPT "FilterBankBenchmarkScipy.py"
#endif

using namespace sparsevr;

namespace
{
double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string loadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

double timeBank(const features::FilterBankSettings& settings, const std::vector<float>& volume, const Extent& whole,
  const std::vector<float*>& outputs, int repeat, int threads)
{
  ScopedThreadCount scoped(threads);
  double best = 1e300;
  for (int r = 0; r < repeat; ++r)
  {
    const double t0 = now();
    features::computeFilterBank(settings, volume.data(), whole, whole, whole, outputs);
    best = std::min(best, now() - t0);
  }
  return best;
}

// The volume's features computed slab by slab, each slab's call writing into new slab-sized
// buffers on huge pages, as the filter's arrays are (released when the next slab is done, as a
// stream releases them), then compared with the whole volume's features; returns the seconds of
// the calls. `reuse`: inside a HugePageReuse scope, as the Forest Classifier's stream runs.
double timeSlabs(const features::FilterBankSettings& settings, const std::vector<float>& volume, const Extent& whole,
  const std::vector<std::vector<float>>& wholeFeatures, int planes, bool reuse, bool& identical)
{
  using Buffer = std::unique_ptr<float, FreeMemory>;
  std::unique_ptr<HugePageReuse> scope(reuse ? new HugePageReuse() : nullptr);
  identical = true;
  double seconds = 0.0;
  std::vector<Buffer> previous;
  for (int z0 = whole.lo(2); z0 <= whole.hi(2); z0 += planes)
  {
    Extent slab = whole;
    slab.e[4] = z0;
    slab.e[5] = std::min(whole.hi(2), z0 + planes - 1);
    const double t0 = now();
    std::vector<Buffer> arrays;
    std::vector<float*> outputs;
    for (std::size_t f = 0; f < wholeFeatures.size(); ++f)
    {
      arrays.emplace_back(static_cast<float*>(allocateOnHugePages(slab.count() * sizeof(float))));
      outputs.push_back(arrays.back().get());
    }
    features::computeFilterBank(settings, volume.data(), whole, whole, slab, outputs);
    previous = std::move(arrays);
    seconds += now() - t0;
    const std::size_t at = whole.index(slab.lo(0), slab.lo(1), slab.lo(2));
    for (std::size_t f = 0; f < previous.size(); ++f)
    {
      identical = identical && std::equal(previous[f].get(), previous[f].get() + slab.count(), wholeFeatures[f].begin() + at);
    }
  }
  return seconds;
}
} // namespace

int main(int argc, char** argv)
{
  std::vector<int> sizes{ 96, 128 };
  int repeat = 3;
  std::string sceneName = "BallsAndRods", out = "filter-bank-benchmark-data";
  double noise = 0.3;
  bool scipy = true;
  int slabPlanes = 0;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--sizes" && a + 1 < argc)
    {
      sizes.clear();
      std::stringstream list(argv[++a]);
      std::string item;
      while (std::getline(list, item, ','))
      {
        sizes.push_back(std::atoi(item.c_str()));
      }
    }
    else if (arg == "--repeat" && a + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++a]));
    else if (arg == "--scene" && a + 1 < argc)
      sceneName = argv[++a];
    else if (arg == "--noise" && a + 1 < argc)
      noise = std::atof(argv[++a]);
    else if (arg == "--out" && a + 1 < argc)
      out = argv[++a];
    else if (arg == "--slab-planes" && a + 1 < argc)
      slabPlanes = std::max(0, std::atoi(argv[++a]));
    else if (arg == "--no-scipy")
      scipy = false;
    else
    {
      std::printf("usage: %s [--sizes 96,128] [--repeat 3] [--scene BallsAndRods] [--noise 0.3] [--out DIR] "
                  "[--no-scipy] [--slab-planes N]\n",
        argv[0]);
      return 1;
    }
  }
  if (std::system(("mkdir -p '" + out + "'").c_str()) != 0)
  {
    return 2;
  }
  const features::FilterBankSettings settings; // the default set
  const auto names = features::featureNames(settings);
  std::printf("Filter Bank Features, default set (%zu features, scales 0.7 1 1.6 3.5 5); %s noise %.2f; %d threads; "
              "load average %s\n",
    names.size(), sceneName.c_str(), noise, maxThreads(), loadAverage().c_str());
  for (int n : sizes)
  {
    scenes::SceneParameters p;
    p.kind = scenes::sceneFromName(sceneName);
    p.dims = { n, n, n };
    p.noise = noise;
    const Extent whole = Extent::fromDimensions(n, n, n);
    std::vector<float> volume(whole.count());
    std::vector<int> labels(whole.count());
    scenes::generateScene(p, whole, volume.data(), labels.data());
    const features::FilterBankMemory memory = features::estimateFilterBankMemory(settings, whole, whole);
    std::vector<std::vector<float>> arrays(names.size(), std::vector<float>(whole.count()));
    std::vector<float*> outputs;
    for (auto& a : arrays)
    {
      outputs.push_back(a.data());
    }
    const std::size_t before = peakResidentBytes();
    const double all = timeBank(settings, volume, whole, outputs, repeat, 0);
    const double one = timeBank(settings, volume, whole, outputs, repeat, 1);
    std::printf("%d^3: SparseVR %.3f s on %d threads, %.3f s on 1 thread (best of %d); estimate %s outputs + %s work; "
                "peak RSS %s (before %s)\n",
      n, all, maxThreads(), one, repeat, formatBytes(static_cast<double>(memory.outputs)).c_str(),
      formatBytes(static_cast<double>(memory.work)).c_str(), formatBytes(static_cast<double>(peakResidentBytes())).c_str(),
      formatBytes(static_cast<double>(before)).c_str());
    std::fflush(stdout);
    if (slabPlanes > 0)
    {
      ScopedThreadCount scoped(0);
      for (bool reuse : { false, true })
      {
        bool identical = false;
        const double slabs = timeSlabs(settings, volume, whole, arrays, slabPlanes, reuse, identical);
        std::printf("  in z-slabs of %d planes (%d calls), %s: %.3f s, %.2fx the whole volume's; features %s\n",
          slabPlanes, (n + slabPlanes - 1) / slabPlanes,
          reuse ? "each slab reusing the pages of the slab before (HugePageReuse)" : "each slab's arrays newly mapped",
          slabs, slabs / all, identical ? "bit-identical" : "DIFFERENT");
        std::fflush(stdout);
      }
    }
    if (!scipy)
    {
      continue;
    }
    const std::string folder = out + "/" + std::to_string(n);
    if (std::system(("mkdir -p '" + folder + "'").c_str()) != 0)
    {
      return 2;
    }
    {
      std::ofstream v(folder + "/volume.f32", std::ios::binary);
      v.write(reinterpret_cast<const char*>(volume.data()), static_cast<std::streamsize>(volume.size() * sizeof(float)));
      std::ofstream f(folder + "/features.f32", std::ios::binary);
      for (const auto& a : arrays)
      {
        f.write(reinterpret_cast<const char*>(a.data()), static_cast<std::streamsize>(a.size() * sizeof(float)));
      }
      std::ofstream list(folder + "/names.txt");
      for (const auto& name : names)
      {
        list << name << "\n";
      }
      if (!v || !f || !list)
      {
        std::fprintf(stderr, "cannot write to %s\n", folder.c_str());
        return 2;
      }
    }
    std::ostringstream command;
    command << "/usr/bin/python3 '" << SPARSEVR_SCIPY_SCRIPT << "' '" << folder << "' " << n << " " << all << " " << one;
    const int status = std::system(command.str().c_str());
    if (status != 0)
    {
      std::printf("  (the scipy side failed with status %d: is /usr/bin/python3 with numpy and scipy installed?)\n",
        status);
    }
    std::fflush(stdout);
  }
  return 0;
}
