#include "features/SymmetricEigenvalues.h"

namespace sparsevr
{
namespace features
{

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void symmetricEigenvaluesOfLine(
  const float* a00, const float* a11, const float* a22, const float* a01, const float* a02, const float* a12, int n,
  float* e0, float* e1, float* e2)
{
#pragma omp simd
  for (int x = 0; x < n; ++x)
  {
    double l0, l1, l2;
    symmetricEigenvalues(a00[x], a11[x], a22[x], a01[x], a02[x], a12[x], l0, l1, l2);
    e0[x] = static_cast<float>(l0);
    e1[x] = static_cast<float>(l1);
    e2[x] = static_cast<float>(l2);
  }
}

} // namespace features
} // namespace sparsevr
