// SparseVR's forest against scikit-learn's RandomForestClassifier on the same data, in one run.
//
//   ForestBenchmark --case a|b [--trees 100] [--out DIR] [--no-sklearn] [--sklearn-trees N]
//   ForestBenchmark --case a|b|p --predict-only [--repeat 3] [--predict-voxels N] [--out DIR]
//
// --predict-only times prediction alone on the SAME trees: SparseVR trains its forest (the
// filter's defaults, 100 trees, depth 16), predicts (probabilities, label, confidence and
// uncertainty, as the filter writes them) best of --repeat, then exports the trees and the
// 8-bit codes, and ForestBenchmarkSklearn.py --same-trees rebuilds those trees as scikit-learn
// trees (threshold t becomes t + 0.5 on the codes as float32) and times predict_proba (n_jobs=2)
// on the same codes, best of --repeat, checking that both give the same labels. Both walk the
// same nodes, so the ratio is one of throughput per node visited. Case (p) is painting: a
// BallsAndRods scene at 96^3 (noise 0.25), the default Filter Bank Features (50), the seeds
// Seeds From Labels makes by default (3 slices, at most 300 per class and slice), so a few
// thousand seeds and shallow trees. --predict-voxels limits the voxels predicted (the first N).
//
// Cases (the issue's): (a) 20,000 seeds x 75 features x 6 classes, predicting 128^3 voxels;
// (b) 168,000 seeds, predicting 256^3 voxels. SparseVR runs at --trees (default 100) with
// scikit-learn's tree shape (unlimited depth, 1 seed per leaf), at the same count with the
// filter's defaults, and at the size its out-of-bag accuracy chooses (NumberOfTrees = 0). The
// data are exported to DIR (train set, the volume's features as float32 rows, truth, seed mask)
// and ForestBenchmarkSklearn.py fits and predicts the same with n_jobs=2 and the same tree count.
//
// The data: a 6-class Voronoi partition of the cube (48 sites; class 1 = background has the
// most sites) so classes are regions with boundaries; 75 features per voxel like CSC responses:
// 24 strongly and 24 weakly class-dependent (class means drawn once), 27 carrying no class
// information; every feature has a smooth spatial bias (an inhomogeneity field) and unit
// approximately Gaussian noise, and one in five is rectified (max(0, x), many exact zeros, as
// sparse codes have). Within 1.5 voxels of a boundary the class means blend (partial volume),
// so errors concentrate there as in real volumes. Seeds are voxels drawn uniformly without
// replacement; accuracy is measured on every voxel that is not a seed. Everything is a pure
// function of (voxel, seed), so a chunk of the volume is generated alone: SparseVR's side never
// holds the float feature volume (5 GB in case b), only its 8-bit codes, as the memory
// target assumes.
//
// Timings are wall seconds on whatever else runs on the machine: note the load (printed).

#include "common/Memory.h"
#include "common/Parallel.h"
#include "common/Random.h"
#include "forest/FeatureQuantiser.h"
#include "forest/ForestModel.h"
#include "features/FilterBank.h"
#include "forest/ForestTrainer.h"
#include "scenes/SyntheticScenes.h"
#include "seeds/SeedSampling.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifndef SPARSEVR_SKLEARN_SCRIPT
#define SPARSEVR_SKLEARN_SCRIPT "ForestBenchmarkSklearn.py"
#endif

using namespace sparsevr;
using namespace sparsevr::forest;

namespace
{
constexpr int F = 75;
constexpr int L = 6;
constexpr int Sites = 48;
constexpr std::uint64_t DataSeed = 20240611;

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

class Scene
{
public:
  explicit Scene(int n)
    : N(n)
  {
    Rng rng(DataSeed, 1);
    for (int s = 0; s < Sites; ++s)
    {
      for (int a = 0; a < 3; ++a)
      {
        this->Site[s][a] = rng.uniform();
      }
      // background holds 13 sites, classes 2..6 hold 7 each
      this->SiteClass[s] = s < 13 ? 0 : 1 + (s - 13) % 5;
    }
    for (int c = 0; c < L; ++c)
    {
      for (int f = 0; f < F; ++f)
      {
        const double scale = f < 24 ? 0.9 : (f < 48 ? 0.3 : 0.0);
        this->Mean[c][f] = scale * hashNormal(DataSeed + 2, static_cast<std::uint64_t>(c * F + f));
      }
    }
    // smooth bias: a sum of one low-frequency wave per axis, amplitude 0.4
    this->Bias.assign(static_cast<std::size_t>(3 * F * n), 0.0f);
    for (int f = 0; f < F; ++f)
    {
      for (int a = 0; a < 3; ++a)
      {
        const double phase = 6.283185307179586 * hashUniform(DataSeed + 3, static_cast<std::uint64_t>(3 * f + a));
        const double freq = 0.5 + 1.5 * hashUniform(DataSeed + 4, static_cast<std::uint64_t>(3 * f + a));
        for (int i = 0; i < n; ++i)
        {
          this->Bias[static_cast<std::size_t>((f * 3 + a) * n + i)] =
            static_cast<float>(0.4 / 3.0 * std::sin(6.283185307179586 * freq * (i + 0.5) / n + phase));
        }
      }
    }
  }

  std::size_t voxels() const { return static_cast<std::size_t>(this->N) * this->N * this->N; }

  // features (F floats) and class (0..L-1) of voxel v
  int voxel(std::size_t v, float* out) const
  {
    const int i = static_cast<int>(v % this->N);
    const int j = static_cast<int>((v / this->N) % this->N);
    const int k = static_cast<int>(v / (static_cast<std::size_t>(this->N) * this->N));
    const double x = (i + 0.5) / this->N, y = (j + 0.5) / this->N, z = (k + 0.5) / this->N;
    double d1 = 1e9, d2 = 1e9;
    int c1 = 0, c2 = 0;
    double dist[Sites];
    for (int s = 0; s < Sites; ++s)
    {
      const double dx = x - this->Site[s][0], dy = y - this->Site[s][1], dz = z - this->Site[s][2];
      dist[s] = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (dist[s] < d1)
      {
        d1 = dist[s];
        c1 = this->SiteClass[s];
      }
    }
    for (int s = 0; s < Sites; ++s)
    {
      if (this->SiteClass[s] != c1 && dist[s] < d2)
      {
        d2 = dist[s];
        c2 = this->SiteClass[s];
      }
    }
    // distance to the boundary with the nearest other class, in voxels (bisector distance)
    const double boundary = (d2 * d2 - d1 * d1) / (2.0 * std::max(d2, 1e-12)) * this->N;
    const double w = 1.0 / (1.0 + std::exp(-boundary / 1.5));
    Rng noise(DataSeed + 5, v);
    for (int f = 0; f < F; ++f)
    {
      // Irwin-Hall of four 16-bit uniforms: mean 2, variance 1/3, close enough to Gaussian
      const std::uint64_t r = noise.next();
      const double u = ((r & 0xFFFF) + ((r >> 16) & 0xFFFF) + ((r >> 32) & 0xFFFF) + (r >> 48)) / 65536.0;
      const double e = (u - 2.0) * 1.7320508075688772;
      double value = w * this->Mean[c1][f] + (1.0 - w) * this->Mean[c2][f] + e +
        this->Bias[static_cast<std::size_t>((f * 3 + 0) * this->N + i)] +
        this->Bias[static_cast<std::size_t>((f * 3 + 1) * this->N + j)] +
        this->Bias[static_cast<std::size_t>((f * 3 + 2) * this->N + k)];
      if (f % 5 == 4)
      {
        value = std::max(0.0, value);
      }
      out[f] = static_cast<float>(value);
    }
    return c1;
  }

private:
  int N;
  double Site[Sites][3];
  int SiteClass[Sites];
  double Mean[L][F];
  std::vector<float> Bias;
};

struct Run
{
  std::string name;
  double train = 0, predict = 0, accuracy = 0, oob = 0, depth = 0;
  int trees = 0;
  std::size_t leaves = 0;
};

void writeFile(const std::string& path, const void* data, std::size_t bytes)
{
  std::ofstream out(path, std::ios::binary);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
  if (!out)
  {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::exit(2);
  }
}
// Every output the Forest Classifier writes, for n voxels and L classes.
struct PredictionArrays
{
  std::vector<std::vector<float>> probability;
  std::vector<int> label;
  std::vector<float> confidence, uncertainty;

  PredictionArrays(std::size_t n, int L)
    : probability(static_cast<std::size_t>(L), std::vector<float>(n))
    , label(n)
    , confidence(n)
    , uncertainty(n)
  {
  }
  PredictionOutput output()
  {
    PredictionOutput out;
    for (auto& p : this->probability)
      out.probability.push_back(p.data());
    out.label = this->label.data();
    out.confidence = this->confidence.data();
    out.uncertainty = this->uncertainty.data();
    return out;
  }
};

// Internal nodes evaluated when every voxel walks every tree (the same for any predictor that
// walks these trees, scikit-learn's included).
double nodeVisits(const ForestModel& model, const std::uint8_t* codes, std::size_t n)
{
  const std::size_t F = static_cast<std::size_t>(model.numberOfFeatures());
  double visits = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : visits)
  for (long long v = 0; v < static_cast<long long>(n); ++v)
  {
    const std::uint8_t* row = codes + static_cast<std::size_t>(v) * F;
    std::size_t steps = 0;
    for (int t = 0; t < model.numberOfTrees(); ++t)
    {
      const FlatNode* tree = model.nodes.data() + model.treeBegin[static_cast<std::size_t>(t)];
      for (std::uint32_t i = 0; !tree[i].leaf; ++steps)
      {
        i = tree[i].child + (row[tree[i].feature] > tree[i].threshold ? 1u : 0u);
      }
    }
    visits += static_cast<double>(steps);
  }
  return visits;
}

// Prediction alone, ours then scikit-learn's on the same trees and codes (see the header).
int comparePrediction(const ForestModel& model, const std::uint8_t* codes, std::size_t n, int repeat,
  bool sklearn, const std::string& out)
{
  const int L = model.numberOfClasses;
  const int T = model.numberOfTrees();
  const std::size_t F = static_cast<std::size_t>(model.numberOfFeatures());
  PredictionArrays arrays(n, L);
  const PredictionOutput output = arrays.output();
  // wall seconds, and the process's CPU seconds (all threads): on a shared machine the CPU time
  // of one thread varies less than its wall time
  double best = 1e300, bestCpu = 1e300;
  for (int r = 0; r < repeat; ++r)
  {
    const double t0 = now();
    const std::clock_t c0 = std::clock();
    predict(model, codes, n, output);
    best = std::min(best, now() - t0);
    bestCpu = std::min(bestCpu, static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
  }
  const double visits = nodeVisits(model, codes, n);
  const double voxelTrees = static_cast<double>(n) * T;
  std::printf("prediction alone, %zu voxels x %d trees (mean depth %.1f, %zu leaves/tree, %.2f node visits per "
              "voxel and tree, %s of nodes):\n",
    n, T, model.meanDepth(), model.numberOfLeaves() / static_cast<std::size_t>(T), visits / voxelTrees,
    formatBytes(static_cast<double>(model.nodes.size() * sizeof(FlatNode))).c_str());
  std::fflush(stdout);
  std::printf("  %-34s %7.3f s (best of %d)  %6.2f ns per voxel and tree  %6.2f ns per node visit  "
              "load average %s  (CPU %.3f s)\n",
    "SparseVR", best, repeat, best * 1e9 / voxelTrees, best * 1e9 / visits, loadAverage().c_str(), bestCpu);
  std::fflush(stdout);
  if (!sklearn)
  {
    return 0;
  }
  writeFile(out + "/model_nodes.bin", model.nodes.data(), model.nodes.size() * sizeof(FlatNode));
  writeFile(out + "/model_tree_begin.u32", model.treeBegin.data(), model.treeBegin.size() * sizeof(std::uint32_t));
  writeFile(out + "/model_leaf_value.u32", model.leafValue.data(), model.leafValue.size() * sizeof(std::uint32_t));
  writeFile(out + "/model_leaf_values.f32", model.leafValues.data(), model.leafValues.size() * sizeof(float));
  writeFile(out + "/model_depth.u16", model.treeDepth.data(), model.treeDepth.size() * sizeof(std::uint16_t));
  writeFile(out + "/codes.u8", codes, n * F);
  writeFile(out + "/labels.i32", arrays.label.data(), n * sizeof(std::int32_t));
  {
    std::ofstream meta(out + "/prediction.txt");
    meta << n << " " << F << " " << L << " " << T << " " << repeat << " " << best << " " << visits << " " << bestCpu << "\n";
  }
  const std::string command = "/usr/bin/python3 '" SPARSEVR_SKLEARN_SCRIPT "' --same-trees '" + out + "'";
  std::printf("scikit-learn: %s\n", command.c_str());
  std::fflush(stdout);
  return std::system(command.c_str()) == 0 ? 0 : 3;
}

// Case (p): the default Filter Bank Features of a synthetic scene, seeded as Seeds From Labels
// does by default, and the filter's default forest.
int paintingCase(const scenes::SceneParameters& scene, int trees, int repeat, std::size_t predictVoxels,
  bool sklearn, const std::string& out)
{
  const int n = scene.dims[0];
  const Extent whole = Extent::fromDimensions(n, n, n);
  const std::size_t N = whole.count();
  std::vector<float> volume(N);
  std::vector<int> labels(N), seedLabel(N);
  scenes::generateScene(scene, whole, volume.data(), labels.data());
  const features::FilterBankSettings settings; // the default set
  const auto names = features::featureNames(settings);
  std::vector<std::vector<float>> arrays(names.size(), std::vector<float>(N));
  std::vector<float*> outputs;
  for (auto& a : arrays)
    outputs.push_back(a.data());
  features::computeFilterBank(settings, volume.data(), whole, whole, whole, outputs);
  std::vector<FeatureColumn> columns(names.size());
  for (std::size_t f = 0; f < names.size(); ++f)
    columns[f].f32 = arrays[f].data();
  const FeatureQuantiser quantiser = FeatureQuantiser::fit(columns, names, N);
  std::vector<std::uint8_t> codes(N * names.size());
  quantiser.encode(columns, 0, N, codes.data());
  const seeds::SeedSamplingResult sampled = seeds::seedsFromLabels(labels.data(), whole, {}, seedLabel.data());
  const SeedSet seedSet = gatherSeeds(codes.data(), N, static_cast<int>(names.size()), seedLabel.data());
  ForestParameters defaults; // the Forest Classifier's defaults (vtkForestClassifier.h)
  defaults.numberOfTrees = trees;
  defaults.maxDepth = 16;
  const ForestModel model = train(quantiser, seedSet, defaults, {});
  std::printf("case (p): %s %d^3, noise %.2f, %zu bank features, %zu seeds in %zu classes (Seeds From "
              "Labels' defaults), %d trees of depth <= 16; %d threads\n",
    scenes::sceneName(scene.kind), n, scene.noise, names.size(), seedSet.n, sampled.seedsPerClass.size(), trees, maxThreads());
  return comparePrediction(model, codes.data(), std::min(predictVoxels, N), repeat, sklearn, out);
}
} // namespace

int main(int argc, char** argv)
{
  std::string which = "a", out = "forest-benchmark-data", sceneName = "Alphabet";
  double noise = 0.6;
  int trees = 100, sklearnTrees = -1, repeat = 3;
  std::size_t predictVoxels = static_cast<std::size_t>(-1);
  bool sklearn = true, predictOnly = false;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--case" && a + 1 < argc)
      which = argv[++a];
    else if (arg == "--trees" && a + 1 < argc)
      trees = std::atoi(argv[++a]);
    else if (arg == "--sklearn-trees" && a + 1 < argc)
      sklearnTrees = std::atoi(argv[++a]);
    else if (arg == "--out" && a + 1 < argc)
      out = argv[++a];
    else if (arg == "--no-sklearn")
      sklearn = false;
    else if (arg == "--scene" && a + 1 < argc)
      sceneName = argv[++a];
    else if (arg == "--noise" && a + 1 < argc)
      noise = std::atof(argv[++a]);
    else if (arg == "--predict-only")
      predictOnly = true;
    else if (arg == "--repeat" && a + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++a]));
    else if (arg == "--predict-voxels" && a + 1 < argc)
      predictVoxels = static_cast<std::size_t>(std::atoll(argv[++a]));
    else
    {
      std::printf("usage: %s --case a|b [--trees 100] [--sklearn-trees N] [--out DIR] [--no-sklearn]\n"
                  "       %s --case a|b|p --predict-only [--trees 100] [--repeat 3] [--predict-voxels N] [--out DIR]\n"
                  "                      [--scene Alphabet] [--noise 0.6] (case p)\n",
        argv[0], argv[0]);
      return 1;
    }
  }
  if (which == "p")
  {
    if (std::system(("mkdir -p '" + out + "'").c_str()) != 0)
    {
      return 2;
    }
    scenes::SceneParameters scene;
    scene.kind = scenes::sceneFromName(sceneName);
    scene.dims = { 96, 96, 96 };
    scene.noise = noise;
    return paintingCase(scene, trees, repeat, predictVoxels, sklearn, out);
  }
  if (sklearnTrees < 0)
  {
    sklearnTrees = trees;
  }
  const int n = which == "b" ? 256 : 128;
  const std::size_t seedCount = which == "b" ? 168000 : 20000;
  std::printf("case (%s): %zu seeds x %d features x %d classes, predicting %d^3 voxels; %d threads; "
              "load average %s\n",
    which.c_str(), seedCount, F, L, n, maxThreads(), loadAverage().c_str());
  std::fflush(stdout);
  if (std::system(("mkdir -p '" + out + "'").c_str()) != 0)
  {
    return 2;
  }

  const Scene scene(n);
  const std::size_t N = scene.voxels();
  std::vector<std::string> names;
  for (int f = 0; f < F; ++f)
  {
    names.push_back("f" + std::to_string(f));
  }

  // seeds: uniform without replacement
  std::vector<int> seedLabel(N, 0);
  std::vector<std::size_t> seedVoxels;
  {
    Rng rng(DataSeed, 6);
    std::vector<std::uint8_t> taken(N, 0);
    while (seedVoxels.size() < seedCount)
    {
      const std::size_t v = rng.below(N);
      if (!taken[v])
      {
        taken[v] = 1;
        seedVoxels.push_back(v);
      }
    }
  }

  double t = now();
  // quantiser from the same voxel sample fit() would take from a full volume
  const std::size_t sampleSize = std::min<std::size_t>(65536, N);
  FeatureQuantiser quantiser;
  {
    std::vector<std::vector<float>> sample(F, std::vector<float>(sampleSize));
    std::vector<float> row(F);
    for (std::size_t s = 0; s < sampleSize; ++s)
    {
      const std::size_t v = FeatureQuantiser::sampleVoxel(s, sampleSize, N);
      scene.voxel(v, row.data());
      for (int f = 0; f < F; ++f)
        sample[static_cast<std::size_t>(f)][s] = row[static_cast<std::size_t>(f)];
    }
    std::vector<FeatureColumn> columns(F);
    for (int f = 0; f < F; ++f)
      columns[static_cast<std::size_t>(f)].f32 = sample[static_cast<std::size_t>(f)].data();
    quantiser = FeatureQuantiser::fit(columns, names, sampleSize, sampleSize);
  }

  // generate the volume chunk by chunk: export float rows, quantise into codes
  std::vector<std::uint8_t> codes(N * F);
  std::vector<std::uint8_t> truth(N);
  double encodeSeconds = 0.0;
  {
    // prediction alone exports the codes instead (comparePrediction)
    std::ofstream volumeFile;
    if (!predictOnly)
      volumeFile.open(out + "/volume_X.f32", std::ios::binary);
    constexpr std::size_t Chunk = 1 << 16;
    std::vector<float> rows(Chunk * F), columnsData(Chunk * F);
    std::vector<FeatureColumn> columns(F);
    for (int f = 0; f < F; ++f)
      columns[static_cast<std::size_t>(f)].f32 = columnsData.data() + static_cast<std::size_t>(f) * Chunk;
    for (std::size_t v0 = 0; v0 < N; v0 += Chunk)
    {
      const std::size_t m = std::min(Chunk, N - v0);
#pragma omp parallel for schedule(static)
      for (long long j = 0; j < static_cast<long long>(m); ++j)
      {
        float* r = rows.data() + static_cast<std::size_t>(j) * F;
        truth[v0 + static_cast<std::size_t>(j)] = static_cast<std::uint8_t>(scene.voxel(v0 + static_cast<std::size_t>(j), r));
        for (int f = 0; f < F; ++f)
          columnsData[static_cast<std::size_t>(f) * Chunk + static_cast<std::size_t>(j)] = r[f];
      }
      if (!predictOnly)
        volumeFile.write(reinterpret_cast<const char*>(rows.data()), static_cast<std::streamsize>(m * F * sizeof(float)));
      const double e0 = now();
      quantiser.encode(columns, 0, m, codes.data() + v0 * F);
      encodeSeconds += now() - e0;
    }
    if (!volumeFile)
    {
      std::fprintf(stderr, "cannot write %s/volume_X.f32\n", out.c_str());
      return 2;
    }
  }
  for (std::size_t v : seedVoxels)
  {
    seedLabel[v] = truth[v] + 1;
  }
  std::printf("generated and exported in %.1f s (8-bit quantisation of all voxels: %.2f s)\n", now() - t, encodeSeconds);
  {
    std::vector<float> trainX(seedCount * F);
    std::vector<std::int32_t> trainY(seedCount);
    std::vector<std::uint8_t> seedMask(N, 0);
    for (std::size_t s = 0; s < seedCount; ++s)
    {
      scene.voxel(seedVoxels[s], trainX.data() + s * F);
      trainY[s] = truth[seedVoxels[s]] + 1;
      seedMask[seedVoxels[s]] = 1;
    }
    writeFile(out + "/train_X.f32", trainX.data(), trainX.size() * sizeof(float));
    writeFile(out + "/train_y.i32", trainY.data(), trainY.size() * sizeof(std::int32_t));
    writeFile(out + "/volume_y.u8", truth.data(), truth.size());
    writeFile(out + "/seed_mask.u8", seedMask.data(), seedMask.size());
    std::ofstream meta(out + "/meta.txt");
    meta << N << " " << F << " " << seedCount << "\n";
  }

  // SparseVR
  const SeedSet seeds = gatherSeeds(codes.data(), N, F, seedLabel.data());
  PredictionArrays arrays(N, L);
  const PredictionOutput output = arrays.output();
  const std::vector<int>& label = arrays.label;

  if (predictOnly)
  {
    ForestParameters defaults; // the Forest Classifier's defaults (vtkForestClassifier.h)
    defaults.numberOfTrees = trees;
    defaults.maxDepth = 16;
    const ForestModel model = train(quantiser, seeds, defaults, {});
    return comparePrediction(model, codes.data(), std::min(predictVoxels, N), repeat, sklearn, out);
  }

  auto runForest = [&](const std::string& name, const ForestParameters& p) {
    Run r;
    r.name = name;
    double t0 = now();
    const ForestModel model = train(quantiser, seeds, p, {});
    r.train = now() - t0;
    t0 = now();
    predict(model, codes.data(), N, output);
    r.predict = now() - t0;
    std::size_t correct = 0, counted = 0;
    for (std::size_t v = 0; v < N; ++v)
    {
      if (!seedLabel[v])
      {
        ++counted;
        correct += label[v] == truth[v] + 1;
      }
    }
    r.accuracy = static_cast<double>(correct) / static_cast<double>(counted);
    r.oob = model.oobAccuracy;
    r.trees = model.numberOfTrees();
    r.depth = model.meanDepth();
    r.leaves = model.numberOfLeaves() / static_cast<std::size_t>(std::max(1, r.trees));
    std::printf("  %-34s trees %4d  mean depth %5.1f  leaves/tree %7zu  train %7.2f s  predict %7.2f s  "
                "total %7.2f s  held-out acc %.4f  OOB %.4f\n",
      r.name.c_str(), r.trees, r.depth, r.leaves, r.train, r.predict, r.train + r.predict, r.accuracy, r.oob);
    if (!model.oobCurve.empty())
    {
      std::printf("  %-34s OOB accuracy after each batch of %d trees:", "", p.batchTrees);
      for (double a : model.oobCurve)
        std::printf(" %.4f", a);
      std::printf("\n");
    }
    std::fflush(stdout);
    return r;
  };

  std::printf("SparseVR (quantisation once per volume: %.2f s, not counted below; codes %s)\n",
    encodeSeconds, formatBytes(static_cast<double>(codes.size())).c_str());
  ForestParameters full;
  full.numberOfTrees = trees;
  full.maxDepth = 0;
  full.minSamplesLeaf = 1;
  runForest("sklearn-shaped (depth unlimited, leaf 1)", full);
  ForestParameters defaults; // the Forest Classifier's defaults (vtkForestClassifier.h)
  defaults.numberOfTrees = trees;
  defaults.maxDepth = 16;
  runForest("filter defaults (depth 16)", defaults);
  ForestParameters automatic = defaults;
  automatic.numberOfTrees = 0;
  runForest("filter defaults, OOB-chosen size", automatic);
  std::printf("SparseVR peak RSS %s (codes, seeds, probabilities, labels; no float volume)\n",
    formatBytes(static_cast<double>(peakResidentBytes())).c_str());
  std::fflush(stdout);

  if (sklearn)
  {
    // free what scikit-learn's process does not need, so both fit in memory
    std::vector<std::uint8_t>().swap(codes);
    for (auto& p : arrays.probability)
      std::vector<float>().swap(p);
    const std::string command = "/usr/bin/python3 '" SPARSEVR_SKLEARN_SCRIPT "' '" + out + "' " +
      std::to_string(sklearnTrees);
    std::printf("scikit-learn: %s\n", command.c_str());
    std::fflush(stdout);
    return std::system(command.c_str()) == 0 ? 0 : 3;
  }
  return 0;
}
