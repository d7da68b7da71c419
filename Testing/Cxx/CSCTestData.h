#pragma once
// What the CSC unit tests (and CSCBenchmark) code: a synthetic scene over an extent, feature
// arrays to fill, and how far two sets of features lie apart.

#include "common/Extent.h"
#include "scenes/SyntheticScenes.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace csctest
{
inline std::vector<float> scene(sparsevr::scenes::SceneKind kind, const sparsevr::Extent& e, double noise = 0.25)
{
  sparsevr::scenes::SceneParameters p;
  p.kind = kind;
  p.dims = e.dims();
  p.noise = noise;
  std::vector<float> v(e.count());
  std::vector<int> labels(e.count());
  sparsevr::scenes::generateScene(p, e, v.data(), labels.data());
  return v;
}

// `count` zeroed arrays of n floats and their pointers, as HierarchicalCSC::run takes them
struct Features
{
  std::vector<std::vector<float>> arrays;
  std::vector<float*> pointers;
  Features(int count, std::size_t n)
    : arrays(static_cast<std::size_t>(count), std::vector<float>(n, 0.0f))
  {
    for (auto& a : arrays)
      pointers.push_back(a.data());
  }
};

// mean |a - b| relative to the standard deviation of a, averaged over the arrays [first, last)
// (all by default) whose a is not constant (an atom left unused: its relative difference has
// no scale)
inline double meanRelativeDifference(const std::vector<std::vector<float>>& a, const std::vector<std::vector<float>>& b,
  std::size_t first = 0, std::size_t last = static_cast<std::size_t>(-1))
{
  double total = 0.0;
  int counted = 0;
  for (std::size_t f = first; f < std::min(last, a.size()); ++f)
  {
    double s = 0.0, s2 = 0.0, d = 0.0;
    for (std::size_t i = 0; i < a[f].size(); ++i)
    {
      s += a[f][i];
      s2 += static_cast<double>(a[f][i]) * a[f][i];
      d += std::fabs(a[f][i] - b[f][i]);
    }
    const double n = static_cast<double>(a[f].size());
    const double variance = s2 / n - (s / n) * (s / n);
    if (variance > 0.0)
    {
      total += (d / n) / std::sqrt(variance);
      ++counted;
    }
  }
  return counted > 0 ? total / counted : 0.0;
}
} // namespace csctest
