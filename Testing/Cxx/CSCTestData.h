#pragma once
// What the CSC unit tests code: a synthetic scene over an extent, and feature arrays to fill.

#include "common/Extent.h"
#include "scenes/SyntheticScenes.h"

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
} // namespace csctest
