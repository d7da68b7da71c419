// Hierarchical CSC benchmark: prints figures, asserts nothing.
//
//   CSCBenchmark iteration <n> [atoms]   time per whole-volume coding iteration on an n^3 scene
//                                        against the FFT floor measured in the same process:
//                                        `atoms` forward + `atoms` inverse in-place real FFTs of
//                                        n^3, executed like the solver executes them (one
//                                        single-threaded plan per atom, atoms in parallel)
//   CSCBenchmark features <n> [name=value ...]
//                                        full hierarchical features (defaults unless overridden:
//                                        levels, atoms, sizes=7,15,31, lambda, learn, code, tol,
//                                        boundary=circular|padded, blackout, learnvoxels, scene,
//                                        responses=raw|pooled|both, init=random|patches,
//                                        defaults=filter (Hierarchical CSC Features' defaults),
//                                        resolution=full|pyramid|both) with wall time, peak RSS
//                                        (VmHWM) and iterations per level; resolution=both codes
//                                        the volume with Full, then Pyramid, in this process and
//                                        prints Pyramid's time over Full's (a ratio measured side
//                                        by side, under the same load);
//                                        dump=<file> writes intensity, labels and features for
//                                        CSCFeatureQuality.py (random-forest Dice of the features);
//                                        blocks=<b> [halo=<factor>] [dictionaries=learned|whole|both]
//                                        then codes the volume again in b blocks in this process
//                                        (csc/BlockwiseCoding.h; dictionaries learned as the filter
//                                        learns them, or the whole run's, or one run of each) and
//                                        prints its time over the whole coding's and each level's
//                                        mean |difference| from the whole coding's features,
//                                        relative to their spread (learned blockwise, levels 2 up
//                                        learn from blockwise reconstructions: other atoms)
//   CSCBenchmark boundary <n>            feature error near the faces, Circular vs Padded, on a
//                                        crop of a larger volume coded with the same atoms
// Run each size in its own process so that peak RSS figures do not mix.

#include "common/Communicator.h"
#include "common/Memory.h"
#include "common/Parallel.h"
#include "common/Progress.h"
#include "csc/BlockwiseCoding.h"
#include "csc/DictionaryLearning.h"
#include "csc/FFT.h"
#include "csc/HierarchicalCSC.h"
#include "csc/SparseCoding.h"
#include "scenes/SyntheticScenes.h"

#include "CSCTestData.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::csc;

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

std::vector<float> scene(int kind, int nx, int ny, int nz, std::vector<int>* labelsOut = nullptr)
{
  scenes::SceneParameters p;
  p.kind = static_cast<scenes::SceneKind>(kind);
  p.dims = { nx, ny, nz };
  p.noise = 0.25;
  const Extent e = Extent::fromDimensions(nx, ny, nz);
  std::vector<float> intensity(e.count());
  std::vector<int> labels(e.count());
  scenes::generateScene(p, e, intensity.data(), labels.data());
  if (labelsOut)
  {
    *labelsOut = labels;
  }
  return intensity;
}

void standardise(std::vector<float>& v)
{
  double s = 0.0, s2 = 0.0;
  for (float x : v)
  {
    s += x;
    s2 += static_cast<double>(x) * x;
  }
  const double mean = s / static_cast<double>(v.size());
  const double sd = std::sqrt(std::max(1e-30, s2 / static_cast<double>(v.size()) - mean * mean));
  for (float& x : v)
  {
    x = static_cast<float>((x - mean) / sd);
  }
}

// The floor: K forward + K inverse in-place FFTs, atoms in parallel on single-threaded plans.
double fftFloor(const Shape& g, int atoms, int repeats, bool streaming)
{
  SpectrumStack stack(g, atoms);
  const PlanPair& plans = plansFor(g);
  for (int k = 0; k < atoms; ++k)
  {
    float* b = stack.real(k);
    for (std::size_t i = 0; i < g.bufferFloats(); ++i)
    {
      b[i] = static_cast<float>((i * 2654435761u) % 1000) * 1e-3f;
    }
  }
  double best = 1e30;
  for (int r = 0; r < repeats; ++r)
  {
    const double t0 = now();
    if (streaming)
    {
      // as an iteration meets them: every spectrum inverted, then every one transformed back,
      // so that each transform starts from data that left the caches
#pragma omp parallel for schedule(dynamic, 1)
      for (int k = 0; k < atoms; ++k)
      {
        inverse(plans, stack.real(k));
      }
#pragma omp parallel for schedule(dynamic, 1)
      for (int k = 0; k < atoms; ++k)
      {
        forward(plans, stack.real(k));
      }
    }
    else
    {
#pragma omp parallel for schedule(dynamic, 1)
      for (int k = 0; k < atoms; ++k)
      {
        forward(plans, stack.real(k));
        inverse(plans, stack.real(k));
      }
    }
    best = std::min(best, now() - t0);
  }
  return best;
}

int iterationBenchmark(int n, int atoms)
{
  const Shape g(n, n, n);
  std::printf("coding iteration at %d^3, %d atoms, %d threads, FFTW planner %s, load %s\n", n, atoms,
    maxThreads(), plannerName(), loadAverage().c_str());
  double t0 = now();
  plansFor(g);
  std::printf("  planning (or wisdom lookup): %.2f s\n", now() - t0);
  const int repeats = n >= 200 ? 3 : 5;
  const double floor = fftFloor(g, atoms, repeats, false);
  const double streamingFloor = fftFloor(g, atoms, repeats, true);
  std::printf("  FFT floor (%d fwd + %d inv, best of %d): %.3f s back to back per buffer, %.3f s all inverse then "
              "all forward\n", atoms, atoms, repeats, floor, streamingFloor);

  std::vector<float> s = scene(1, n, n, n);
  standardise(s);
  SparseCoder coder(g, atoms);
  coder.setSignal(s.data());
  coder.setDictionary(randomDictionary(atoms, { 7, 7, 7 }, 1, 0));
  CodingOptions o = CodingOptions::codingDefaults(0.1);
  o.penalty.adaptive = false; // every iteration the same work: no penalty-change refreshes
  coder.setOptions(o);
  coder.iterate();
  coder.iterate();
  const SparseCoder::Timing before = coder.timing();
  const int iterations = n >= 200 ? 5 : 10;
  t0 = now();
  for (int i = 0; i < iterations; ++i)
  {
    coder.iterate();
  }
  const double per = (now() - t0) / iterations;
  const SparseCoder::Timing after = coder.timing();
  std::printf("  coding iteration (mean of %d): %.3f s = %.2f x floor, %.2f x streaming floor (x-step %.3f s, atom "
              "pass %.3f s)\n",
    iterations, per, per / floor, per / streamingFloor, (after.xStep - before.xStep) / iterations,
    (after.atomPass - before.atomPass) / iterations);
  // the same with adaptive rho: penalty changes cost a refresh of the work spectra
  CodingOptions a = CodingOptions::codingDefaults(0.1);
  coder.setOptions(a);
  coder.reset();
  t0 = now();
  for (int i = 0; i < iterations; ++i)
  {
    coder.iterate();
  }
  std::printf("  adaptive-rho iteration from a cold start (mean of %d): %.3f s = %.2f x floor\n", iterations,
    (now() - t0) / iterations, (now() - t0) / iterations / floor);
  std::printf("  peak RSS %s\n", formatBytes(static_cast<double>(peakResidentBytes())).c_str());
  return 0;
}

bool option(const std::string& arg, const char* name, std::string& value)
{
  const std::string prefix = std::string(name) + "=";
  if (arg.compare(0, prefix.size(), prefix) == 0)
  {
    value = arg.substr(prefix.size());
    return true;
  }
  return false;
}

// The volume coded again in `blocks` blocks of one process, timed against the whole coding
// (wholeSeconds, wholeCpu) of the features `whole`.
void blockwiseAgainstWhole(const HierarchicalParameters& p, BlockwiseOptions options, int blocks,
  const std::vector<Dictionary>& given, const std::vector<float>& volume, const Extent& e,
  const std::vector<std::vector<float>>& whole, double wholeSeconds, double wholeCpu)
{
  options.maxBlockVoxels = (e.count() + static_cast<std::size_t>(blocks) - 1) / static_cast<std::size_t>(blocks);
  BlockwiseCoding coding(p, options);
  if (!given.empty())
  {
    coding.setDictionaries(given);
  }
  std::vector<std::vector<float>> storage(whole.size(), std::vector<float>(e.count(), 0.0f));
  std::vector<float*> features;
  for (auto& f : storage)
  {
    features.push_back(f.data());
  }
  std::printf("  in blocks, estimate beside the feature arrays: block coding %s + level inputs %s\n",
    formatBytes(static_cast<double>(coding.blockBytes(e, e))).c_str(),
    formatBytes(static_cast<double>(coding.inputBytes(e, e))).c_str());
  SerialCommunicator serial;
  const double t0 = now();
  const std::clock_t c0 = std::clock();
  coding.run(volume.data(), e, e, PieceLayout(e), serial, features, ProgressRange(nullptr));
  const double seconds = now() - t0;
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  std::printf("  in %d blocks (halo %g atoms, %s): wall %.1f s, CPU %.1f s, peak RSS %s; blockwise / whole: wall "
              "%.3f, CPU %.3f, load %s\n",
    coding.blocks(), options.haloFactor, given.empty() ? "dictionaries learned blockwise" : "the whole run's dictionaries",
    seconds, cpu, formatBytes(static_cast<double>(peakResidentBytes())).c_str(), seconds / wholeSeconds, cpu / wholeCpu,
    loadAverage().c_str());
  const std::size_t perLevel = whole.size() / static_cast<std::size_t>(p.levels);
  for (int m = 0; m < p.levels; ++m)
  {
    const LevelReport& r = coding.reports()[static_cast<std::size_t>(m)];
    std::printf("  level %d in blocks: grids up to %dx%dx%d, %d it, %.1f s; mean |blockwise - whole| / spread %.4f\n",
      m + 1, r.codingGrid[0], r.codingGrid[1], r.codingGrid[2], r.codingIterations, r.codingSeconds,
      csctest::meanRelativeDifference(whole, storage, static_cast<std::size_t>(m) * perLevel, static_cast<std::size_t>(m + 1) * perLevel));
  }
}

int featuresBenchmark(int n, int argc, char** argv)
{
  HierarchicalParameters p;
  int kind = 1;
  std::string dump;
  std::vector<LevelResolution> resolutions{ LevelResolution::Full };
  int blockCount = 0;
  std::vector<bool> wholeDictionaries{ false };
  BlockwiseOptions blockOptions;
  for (int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    std::string v;
    if (a == "defaults=filter")
      p = filterDefaults(); // the filter's defaults (12 atoms, raw and pooled, patches); options after it override
    else if (option(a, "levels", v))
      p.levels = std::atoi(v.c_str());
    else if (option(a, "atoms", v))
      p.atoms = std::atoi(v.c_str());
    else if (option(a, "lambda", v))
      p.lambda = std::atof(v.c_str());
    else if (option(a, "rho", v))
      p.rho = std::atof(v.c_str());
    else if (option(a, "learn", v))
      p.learningIterations = std::atoi(v.c_str());
    else if (option(a, "code", v))
      p.codingIterations = std::atoi(v.c_str());
    else if (option(a, "tol", v))
      p.tolerance = std::atof(v.c_str());
    else if (option(a, "blackout", v))
      p.blackoutFraction = std::atof(v.c_str());
    else if (option(a, "learnvoxels", v))
      p.learningVoxels = static_cast<std::size_t>(std::atoll(v.c_str()));
    else if (option(a, "scene", v))
      kind = std::atoi(v.c_str());
    else if (option(a, "dump", v))
      dump = v;
    else if (option(a, "blocks", v))
      blockCount = std::atoi(v.c_str());
    else if (option(a, "halo", v))
      blockOptions.haloFactor = std::atof(v.c_str());
    else if (option(a, "dictionaries", v))
      wholeDictionaries = v == "both" ? std::vector<bool>{ false, true } : std::vector<bool>{ v == "whole" };
    else if (option(a, "boundary", v))
      p.boundary = v == "padded" ? Boundary::Padded : Boundary::Circular;
    else if (option(a, "responses", v))
      p.responses = v == "pooled" ? Responses::Pooled : v == "both" ? Responses::RawAndPooled : Responses::Raw;
    else if (option(a, "init", v))
      p.patchInitialisation = v == "patches";
    else if (option(a, "resolution", v))
      resolutions = v == "both" ? std::vector<LevelResolution>{ LevelResolution::Full, LevelResolution::Pyramid }
        : v == "pyramid"        ? std::vector<LevelResolution>{ LevelResolution::Pyramid }
                                : std::vector<LevelResolution>{ LevelResolution::Full };
    else if (option(a, "sizes", v))
    {
      p.filterSizes.clear();
      for (std::size_t pos = 0; pos < v.size();)
      {
        const std::size_t comma = v.find(',', pos);
        p.filterSizes.push_back(std::atoi(v.substr(pos, comma - pos).c_str()));
        pos = comma == std::string::npos ? v.size() : comma + 1;
      }
    }
    else
    {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (static_cast<int>(p.filterSizes.size()) > p.levels)
  {
    p.filterSizes.resize(static_cast<std::size_t>(p.levels));
  }
  std::printf("features at %d^3: %d levels x %d atoms, sizes", n, p.levels, p.atoms);
  for (int s : p.filterSizes)
    std::printf(" %d", s);
  const char* responseNames[] = { "raw", "pooled", "raw and pooled" };
  std::printf(", lambda %g, learn %d, code %d, tol %g, %s, blackout %g, learning voxels %zu, %s responses, %s "
              "initial atoms, %d threads, load %s\n",
    p.lambda, p.learningIterations, p.codingIterations, p.tolerance,
    p.boundary == Boundary::Padded ? "padded" : "circular", p.blackoutFraction, p.learningVoxels,
    responseNames[static_cast<int>(p.responses)], p.patchInitialisation ? "patch" : "random", maxThreads(),
    loadAverage().c_str());
  std::vector<int> labels;
  const std::vector<float> volume = scene(kind, n, n, n, &labels);
  const Extent e = Extent::fromDimensions(n, n, n);
  std::vector<double> seconds, cpuSeconds;
  for (LevelResolution resolution : resolutions)
  {
    p.levelResolution = resolution;
    std::printf(" LevelResolution %s:\n", resolution == LevelResolution::Pyramid ? "Pyramid" : "Full");
    HierarchicalCSC h(p);
    const MemoryEstimate m = h.estimateMemory({ n, n, n });
    std::printf("  estimate: features %s + work %s\n", formatBytes(static_cast<double>(m.features)).c_str(),
      formatBytes(static_cast<double>(m.work)).c_str());
    const std::size_t before = peakResidentBytes();
    std::vector<std::vector<float>> storage(static_cast<std::size_t>(p.levels * h.outputsPerLevel()));
    std::vector<float*> features;
    for (auto& f : storage)
    {
      f.assign(e.count(), 0.0f); // touched, as VTK arrays would be
      features.push_back(f.data());
    }
    const double t0 = now();
    const std::clock_t c0 = std::clock(); // the process's CPU time, all threads: less moved by other jobs
    h.run(volume.data(), e, features, ProgressRange(nullptr));
    const double total = now() - t0;
    seconds.push_back(total);
    cpuSeconds.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    std::printf("  wall %.1f s, CPU %.1f s, peak RSS %s (the process's; before the run: %s)\n", total, cpuSeconds.back(),
      formatBytes(static_cast<double>(peakResidentBytes())).c_str(), formatBytes(static_cast<double>(before)).c_str());
    for (std::size_t l = 0; l < h.reports().size(); ++l)
    {
      const LevelReport& r = h.reports()[l];
      std::printf("  level %zu: atoms %dx%dx%d, learning on %dx%dx%d (%d cells) %d it %.1f s; coding on %dx%dx%d %d it "
                  "%s %.1f s (r %.1e s %.1e); objective %.4g\n",
        l + 1, r.support[0], r.support[1], r.support[2], r.learningGrid[0], r.learningGrid[1], r.learningGrid[2],
        r.learningCells, r.learningIterations, r.learningSeconds, r.codingGrid[0], r.codingGrid[1], r.codingGrid[2],
        r.codingIterations, r.converged ? "converged" : "(cap)", r.codingSeconds, r.codingPrimal.back(),
        r.codingDual.back(), r.finalObjective);
    }
    for (bool given : wholeDictionaries)
    {
      if (blockCount > 0)
      {
        blockwiseAgainstWhole(p, blockOptions, blockCount, given ? h.dictionaries() : std::vector<Dictionary>(), volume, e,
          storage, total, cpuSeconds.back());
      }
    }
    if (!dump.empty())
    {
      // raw little-endian: int32 n, levels, arrays per level; float32 intensity[n^3];
      // int32 labels[n^3]; float32 features[levels * arrays per level][n^3] (raw and/or pooled)
      std::ofstream out(dump, std::ios::binary);
      const int header[3] = { n, p.levels, static_cast<int>(storage.size()) / std::max(1, p.levels) };
      out.write(reinterpret_cast<const char*>(header), sizeof(header));
      out.write(reinterpret_cast<const char*>(volume.data()), static_cast<std::streamsize>(volume.size() * sizeof(float)));
      out.write(reinterpret_cast<const char*>(labels.data()), static_cast<std::streamsize>(labels.size() * sizeof(int)));
      for (const auto& f : storage)
      {
        out.write(reinterpret_cast<const char*>(f.data()), static_cast<std::streamsize>(f.size() * sizeof(float)));
      }
      std::printf("  features written to %s\n", dump.c_str());
    }
  }
  if (seconds.size() == 2)
  {
    std::printf("  Pyramid / Full: wall time %.3f (%.1f s / %.1f s), CPU time %.3f (%.1f s / %.1f s), load %s\n",
      seconds[1] / seconds[0], seconds[1], seconds[0], cpuSeconds[1] / cpuSeconds[0], cpuSeconds[1], cpuSeconds[0],
      loadAverage().c_str());
  }
  return 0;
}

// Features of a 64^3 crop coded alone (Circular or Padded) against the same crop of the features
// of the 96^3 volume it was cut from (same atoms, same tolerance): the error within half an atom
// of the faces shows what each boundary treatment gets wrong, the error elsewhere what the
// non-uniqueness of sparse codes and the stopping tolerance leave anyway.
int boundaryBenchmark(int n)
{
  const int big = n + n / 2;
  const int off = n / 4;
  std::vector<float> volume = scene(1, big, big, big);
  standardise(volume);
  std::vector<float> crop(static_cast<std::size_t>(n) * n * n);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        crop[(static_cast<std::size_t>(z) * n + y) * n + x] =
          volume[(static_cast<std::size_t>(z + off) * big + (y + off)) * big + (x + off)];
  std::printf("boundary study: %d^3 crop of a %d^3 scene, load %s\n", n, big, loadAverage().c_str());
  for (int size : { 7, 15, 31 })
  {
    const int K = 8;
    HierarchicalParameters p;
    p.levels = 1;
    p.atoms = K;
    p.filterSizes = { size };
    p.learningIterations = 30;
    p.normalize = false;
    HierarchicalCSC learner(p);
    std::vector<std::vector<float>> f(static_cast<std::size_t>(K), std::vector<float>(crop.size()));
    std::vector<float*> fp;
    for (auto& v : f)
      fp.push_back(v.data());
    learner.run(crop.data(), Extent::fromDimensions(n, n, n), fp, ProgressRange(nullptr));
    const Dictionary atoms = learner.dictionaries()[0];
    // reference: the big volume, circular, with these atoms, many iterations
    p.learningIterations = 0;
    p.codingIterations = 200;
    p.tolerance = 1e-4;
    HierarchicalCSC reference(p);
    reference.setDictionaries({ atoms });
    std::vector<std::vector<float>> rf(static_cast<std::size_t>(K), std::vector<float>(volume.size()));
    std::vector<float*> rp;
    for (auto& v : rf)
      rp.push_back(v.data());
    reference.run(volume.data(), Extent::fromDimensions(big, big, big), rp, ProgressRange(nullptr));
    // the crops are coded to the reference's tolerance, so that only the boundary differs
    for (Boundary b : { Boundary::Circular, Boundary::Padded })
    {
      p.boundary = b;
      HierarchicalCSC coder(p);
      coder.setDictionaries({ atoms });
      const double t0 = now();
      coder.run(crop.data(), Extent::fromDimensions(n, n, n), fp, ProgressRange(nullptr));
      const double t = now() - t0;
      // relative error of the response maps in the shell within `size` voxels of a face, and inside
      double shellErr = 0, shellRef = 0, innerErr = 0, innerRef = 0;
      for (int k = 0; k < K; ++k)
        for (int z = 0; z < n; ++z)
          for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
            {
              const double v = f[static_cast<std::size_t>(k)][(static_cast<std::size_t>(z) * n + y) * n + x];
              const double r = rf[static_cast<std::size_t>(k)][(static_cast<std::size_t>(z + off) * big + (y + off)) * big + (x + off)];
              const int d = std::min({ x, y, z, n - 1 - x, n - 1 - y, n - 1 - z });
              if (d < size / 2)
              {
                shellErr += (v - r) * (v - r);
                shellRef += r * r;
              }
              else
              {
                innerErr += (v - r) * (v - r);
                innerRef += r * r;
              }
            }
      std::printf("  atoms %2d^3 %-8s: %5.2f s, relative response error within %d voxels of a face %.3f, "
                  "elsewhere %.3f\n",
        size,
        b == Boundary::Padded ? "Padded" : "Circular", t, size / 2, std::sqrt(shellErr / std::max(shellRef, 1e-30)),
        innerRef > 0 ? std::sqrt(innerErr / innerRef) : 0.0);
    }
  }
  return 0;
}
} // namespace

// The cost of one in-place transform pair (csc/FFT.h: the coder's plans, single-threaded, as
// planned by SPARSEVR_FFTW_PLANNER) per grid "nx x ny x nz", in ns per voxel: what the lengths
// cost (csc/FriendlyGrid.h chooses 7-smooth ones, even along x).
int transformsBenchmark(int argc, char** argv)
{
  std::printf("transform pair (r2c + c2r, in place, %s, one thread)\n", plannerName());
  for (int i = 0; i < argc; ++i)
  {
    int nx = 0, ny = 0, nz = 0;
    if (std::sscanf(argv[i], "%dx%dx%d", &nx, &ny, &nz) != 3 || nx < 1 || ny < 1 || nz < 1)
    {
      std::fprintf(stderr, "a grid is nx x ny x nz, e.g. 103x94x161; got %s\n", argv[i]);
      return 2;
    }
    const Shape shape(nx, ny, nz);
    const PlanPair& plans = plansFor(shape);
    AlignedFloats buffer(shape.bufferFloats());
    for (std::size_t k = 0; k < shape.bufferFloats(); ++k)
    {
      buffer.data()[k] = static_cast<float>(k % 7) * 0.1f;
    }
    forward(plans, buffer.data());
    inverse(plans, buffer.data());
    double best = 1e300;
    for (int run = 0; run < 3; ++run)
    {
      const int repeats = 10;
      const auto start = std::chrono::steady_clock::now();
      for (int r = 0; r < repeats; ++r)
      {
        forward(plans, buffer.data());
        inverse(plans, buffer.data());
      }
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / repeats);
    }
    std::printf("%5d x %5d x %5d  %9.2f ms  %7.2f ns/voxel\n", nx, ny, nz, best * 1e3, best * 1e9 / static_cast<double>(shape.count()));
  }
  return 0;
}

int main(int argc, char** argv)
{
  std::setvbuf(stdout, nullptr, _IOLBF, 0); // lines appear as they are measured, also in a pipe
  if (argc < 3)
  {
    std::fprintf(stderr,
      "usage: %s iteration <n> [atoms] | features <n> [name=value ...] | boundary <n> | transforms <nx>x<ny>x<nz> ...\n",
      argv[0]);
    return 2;
  }
  const std::string mode = argv[1];
  if (mode == "transforms")
  {
    return transformsBenchmark(argc - 2, argv + 2);
  }
  const int n = std::atoi(argv[2]);
  if (mode == "iteration")
  {
    return iterationBenchmark(n, argc > 3 ? std::atoi(argv[3]) : 24);
  }
  if (mode == "features")
  {
    return featuresBenchmark(n, argc - 3, argv + 3);
  }
  if (mode == "boundary")
  {
    return boundaryBenchmark(n);
  }
  std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
  return 2;
}
