#include "forest/VolumeCertainty.h"

#include "forest/ForestTrainer.h"

#include <algorithm>

namespace sparsevr
{
namespace forest
{

VolumeCertainty measureVolumeCertainty(const std::vector<FeatureColumn>& columns, std::size_t numberOfVoxels,
  const std::vector<std::size_t>& seedVoxels, const std::vector<int>& seedLabels,
  const VolumeCertaintyOptions& options, const ProgressRange& progress)
{
  VolumeCertainty result;
  const std::size_t F = columns.size();
  const std::size_t S = seedVoxels.size();
  if (F == 0 || S == 0 || numberOfVoxels == 0 || seedLabels.size() != S)
  {
    return result;
  }
  int L = 0;
  std::vector<char> seeded(1, 0);
  for (int label : seedLabels)
  {
    L = std::max(L, label);
    seeded.resize(static_cast<std::size_t>(L) + 1, 0);
    seeded[static_cast<std::size_t>(label)] = 1;
  }
  if (std::count(seeded.begin() + 1, seeded.end(), 1) < 2)
  {
    return result;
  }
  // rows 0..S-1: the seeds, then the sampled voxels; bins from the sample, as the Forest
  // Classifier fits them on a sample of the volume
  const std::size_t m = std::min(options.sampleSize, numberOfVoxels);
  std::vector<std::vector<float>> values(F, std::vector<float>(S + m));
  const long long Fl = static_cast<long long>(F);
#pragma omp parallel for schedule(dynamic, 1)
  for (long long f = 0; f < Fl; ++f)
  {
    const FeatureColumn& column = columns[static_cast<std::size_t>(f)];
    float* v = values[static_cast<std::size_t>(f)].data();
    for (std::size_t s = 0; s < S; ++s)
    {
      v[s] = static_cast<float>(column.at(seedVoxels[s]));
    }
    for (std::size_t s = 0; s < m; ++s)
    {
      v[S + s] = static_cast<float>(column.at(FeatureQuantiser::sampleVoxel(s, m, numberOfVoxels)));
    }
  }
  std::vector<FeatureColumn> rows(F), sample(F);
  std::vector<std::string> names(F);
  for (std::size_t f = 0; f < F; ++f)
  {
    rows[f].f32 = values[f].data();
    sample[f].f32 = values[f].data() + S;
    names[f] = "feature" + std::to_string(f);
  }
  const FeatureQuantiser quantiser = FeatureQuantiser::fit(sample, names, m, m);
  std::vector<std::uint8_t> codes((S + m) * F);
  quantiser.encode(rows, 0, S + m, codes.data());
  progress.reportAndCheck(0.2);

  std::vector<int> labels(S + m, 0);
  std::copy(seedLabels.begin(), seedLabels.end(), labels.begin());
  const SeedSet seeds = gatherSeeds(codes.data(), S, static_cast<int>(F), labels.data(), 0);
  const ForestModel model = train(quantiser, seeds, options.forest, {}, progress.sub(0.2, 0.8));
  std::vector<float> confidence(m);
  PredictionOutput out;
  out.confidence = confidence.data();
  predict(model, codes.data() + S * F, m, out, progress.sub(0.8, 1.0));
  std::size_t uncertain = 0;
  for (float c : confidence)
  {
    uncertain += c < options.confidence;
  }
  result.sampled = m;
  result.uncertainShare = static_cast<double>(uncertain) / static_cast<double>(m);
  return result;
}

} // namespace forest
} // namespace sparsevr
