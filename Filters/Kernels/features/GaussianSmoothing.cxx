#include "features/GaussianSmoothing.h"

#include "common/Extent.h"
#include "common/Parallel.h"
#include "features/GaussianKernel.h"
#include "features/SeparableConvolution.h"

#include <algorithm>
#include <cstddef>

namespace sparsevr
{
namespace features
{

void gaussianSmooth(const float* in, const std::array<int, 3>& dims, const std::array<double, 3>& sigma,
  float* out, std::vector<float>& work)
{
  const Extent e = Extent::fromDimensions(dims[0], dims[1], dims[2]);
  const std::size_t n = e.count();
  if (n == 0)
  {
    return;
  }
  work.resize(2 * n);
  float* a = work.data();
  float* b = work.data() + n;
  std::array<GaussianKernel, 3> k;
  for (int axis = 0; axis < 3; ++axis)
  {
    k[static_cast<std::size_t>(axis)] =
      GaussianKernel(sigma[static_cast<std::size_t>(axis)], 0, 1.0, dims[static_cast<std::size_t>(axis)] == 1);
  }
  // z then y (vectorised across x rows), then x line by line
  const float* src = in;
  if (k[2].radius() > 0)
  {
    convolveRows(2, src, e, e, { &k[2] }, { a }, e);
    src = a;
  }
  if (k[1].radius() > 0)
  {
    float* dst = src == a ? b : a;
    convolveRows(1, src, e, e, { &k[1] }, { dst }, e);
    src = dst;
  }
  const int nx = dims[0];
  const int rows = dims[1] * dims[2];
  if (k[0].radius() > 0)
  {
#pragma omp parallel
    {
      std::vector<float> pad;
#pragma omp for schedule(static)
      for (int r = 0; r < rows; ++r)
      {
        float* target[1] = { out + static_cast<std::size_t>(r) * nx };
        convolveLineX(src + static_cast<std::size_t>(r) * nx, 0, nx, 0, nx - 1, { &k[0] }, target, 0, nx - 1, pad);
      }
    }
  }
  else if (src != out)
  {
    std::copy(src, src + n, out);
  }
}

} // namespace features
} // namespace sparsevr
