#pragma once
// Per-feature 8-bit quantisation of a volume's feature vectors, computed once per volume.
//
// Why: a forest only ever compares a feature with thresholds, so what matters is the rank of a
// value, and where between two strokes' values a threshold can fall. Half the bin edges lie at
// quantiles of a sample of voxels (at most ~1/128 of the voxels per bin, which loses nothing a
// split on a few thousand seeds could resolve), half evenly spaced in value (a threshold can
// fall within 1/128 of the value range of the middle of any gap, also of a gap that holds few
// voxels, as between the strokes of a volume without noise). Codes turn training into histogram
// passes (no sorting per node) and prediction into byte compares on 75-byte rows (a 256^3
// volume with 75 features is 1.26 GB of codes instead of 5 GB of floats).
//
// code(v) = number of edges <= v, in [0, edges.size()]; "code <= t" is the same as
// "v < edges[t]", so a node's threshold has a value in the feature's own units.

#include "common/Progress.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sparsevr
{
namespace forest
{

// One feature of every voxel, as the caller holds it (a VTK array's contiguous values).
// Exactly one of the pointers is set.
struct FeatureColumn
{
  const float* f32 = nullptr;
  const double* f64 = nullptr;
  double at(std::size_t i) const { return this->f32 ? static_cast<double>(this->f32[i]) : this->f64[i]; }
};

/// Voxels whose values the bin edges are fitted to (FeatureQuantiser::fit).
constexpr std::size_t QuantiserSampleSize = 65536;

class FeatureQuantiser
{
public:
  static constexpr int MaxEdges = 255; // codes fit a byte

  std::vector<std::string> names;        // feature names, in column order
  std::vector<std::vector<float>> edges; // ascending, at most MaxEdges per feature

  int numberOfFeatures() const { return static_cast<int>(this->names.size()); }

  /**
   * Bin edges from up to `sampleSize` voxels (sampleVoxel(): one at a random place in each of
   * sampleSize equal runs of voxel indices, deterministic): 127 at quantiles, 127 evenly spaced
   * between the sample's smallest and largest value. A value holding more than 1/256 of
   * the sample gets a bin of its own, so the exact zeros of sparse codes are separable from small
   * responses. Non-finite sample values are skipped here; encode() refuses them.
   */
  static FeatureQuantiser fit(const std::vector<FeatureColumn>& columns,
    const std::vector<std::string>& names, std::size_t numberOfVoxels,
    std::size_t sampleSize = QuantiserSampleSize);

  /// The bins fit() makes from the same samples, given per feature (any order; non-finite
  /// values are skipped): for samples gathered from the ranks of a distributed volume.
  static FeatureQuantiser fromSamples(const std::vector<std::string>& names, std::vector<std::vector<float>> samples);

  /**
   * Codes of voxels [begin, end) written voxel-major (row v - begin holds its F codes contiguous,
   * as the predictor reads them). Parallel over voxel blocks; the result does not depend on
   * the thread count. Throws InputError naming the feature and voxel of the first NaN.
   */
  void encode(const std::vector<FeatureColumn>& columns, std::size_t begin, std::size_t end,
    std::uint8_t* codes, const ProgressRange& progress = ProgressRange(nullptr)) const;

  /// Voxel index of sample s of m among n voxels (stratified: one random voxel per run of n/m).
  /// A fixed stride would alias with the grid: 256^3 voxels sampled every 256th all lie on one
  /// x plane, and Position_X would get a single bin.
  static std::size_t sampleVoxel(std::size_t s, std::size_t m, std::size_t n);

  /// Code of one value of feature f (NaN maps to the top code; encode() refuses NaN instead).
  std::uint8_t code(int f, double value) const;

  /// Threshold t of feature f in the feature's units: code <= t  <=>  value < edgeValue(f, t).
  double edgeValue(int f, int t) const;

private:
  // encode()'s lookup tables, built from `edges` on first use and kept while the edges are the
  // same bit for bit: a streamed prediction encodes an extent row by row, and building the tables
  // for each row of 512 voxels took longer than encoding it. Shared by copies (it is immutable).
  struct Lookup;
  std::shared_ptr<const Lookup> lookup() const;
  mutable std::shared_ptr<const Lookup> Tables;
};

} // namespace forest
} // namespace sparsevr
