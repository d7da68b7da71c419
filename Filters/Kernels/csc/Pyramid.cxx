#include "csc/Pyramid.h"

#include "common/Extent.h"
#include "csc/FFT.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sparsevr
{
namespace csc
{
namespace
{
using Dims = std::array<int, 3>;

std::size_t countOf(const Dims& d)
{
  return Extent::fromDimensions(d[0], d[1], d[2]).count();
}

std::size_t strideOf(const Dims& d, int axis)
{
  return axis == 0 ? 1 : axis == 1 ? static_cast<std::size_t>(d[0]) : static_cast<std::size_t>(d[0]) * d[1];
}

// The line `line` of n > 1 samples, continued by two samples beyond each end (point reflection;
// a line of two samples continues as the straight line through them), into ext[0, n + 4).
void extendLine(const float* line, int n, float* ext)
{
  std::copy(line, line + n, ext + 2);
  if (n == 2)
  {
    const float step = line[1] - line[0];
    ext[1] = line[0] - step;
    ext[0] = line[0] - 2.0f * step;
    ext[4] = line[1] + step;
    ext[5] = line[1] + 2.0f * step;
    return;
  }
  ext[1] = 2.0f * line[0] - line[1];
  ext[0] = 2.0f * line[0] - line[2];
  ext[n + 2] = 2.0f * line[n - 1] - line[n - 2];
  ext[n + 3] = 2.0f * line[n - 1] - line[n - 3];
}

// [1 4 6 4 1] / 16 along `axis` at every other sample: in has dims, out dims with that axis reduced.
void reduceAxis(const float* in, const Dims& dims, int axis, float* out)
{
  const int n = dims[static_cast<std::size_t>(axis)];
  Dims od = dims;
  od[static_cast<std::size_t>(axis)] = (n + 1) / 2;
  const int m = od[static_cast<std::size_t>(axis)];
  const std::size_t inStride = strideOf(dims, axis), outStride = strideOf(od, axis);
  // lines: every combination of the other two axes
  const int a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
  const int n1 = dims[static_cast<std::size_t>(a1)], n2 = dims[static_cast<std::size_t>(a2)];
  const std::size_t s1in = strideOf(dims, a1), s2in = strideOf(dims, a2);
  const std::size_t s1out = strideOf(od, a1), s2out = strideOf(od, a2);
  const long long lines = static_cast<long long>(n1) * n2;
#pragma omp parallel if (worthParallel(countOf(dims)))
  {
    std::vector<float> line(static_cast<std::size_t>(n)), ext(static_cast<std::size_t>(n) + 4);
#pragma omp for schedule(static)
    for (long long l = 0; l < lines; ++l)
    {
      const std::size_t i1 = static_cast<std::size_t>(l % n1), i2 = static_cast<std::size_t>(l / n1);
      const float* src = in + i1 * s1in + i2 * s2in;
      float* dst = out + i1 * s1out + i2 * s2out;
      for (int i = 0; i < n; ++i)
      {
        line[static_cast<std::size_t>(i)] = src[static_cast<std::size_t>(i) * inStride];
      }
      extendLine(line.data(), n, ext.data());
      for (int j = 0; j < m; ++j)
      {
        const float* e = ext.data() + 2 * j; // ext[2j + 2] is sample 2j
        dst[static_cast<std::size_t>(j) * outStride] =
          (e[0] + e[4] + 4.0f * (e[1] + e[3]) + 6.0f * e[2]) * (1.0f / 16.0f);
      }
    }
  }
}

// Per fine voxel along an axis: the lower coarse sample and the weight of the next one (above 1
// past the last coarse sample: linear extrapolation).
struct AxisWeights
{
  std::vector<int> index;
  std::vector<float> weight;
};

AxisWeights axisWeights(int coarse, int factor, int fine)
{
  AxisWeights w;
  w.index.resize(static_cast<std::size_t>(fine));
  w.weight.resize(static_cast<std::size_t>(fine));
  for (int x = 0; x < fine; ++x)
  {
    if (coarse == 1)
    {
      w.index[static_cast<std::size_t>(x)] = 0;
      w.weight[static_cast<std::size_t>(x)] = 0.0f;
      continue;
    }
    const int i = std::min(x / factor, coarse - 2);
    w.index[static_cast<std::size_t>(x)] = i;
    w.weight[static_cast<std::size_t>(x)] = static_cast<float>(x - factor * i) / static_cast<float>(factor);
  }
  return w;
}
} // namespace

std::array<int, 3> reducedDims(const std::array<int, 3>& dims)
{
  return { (dims[0] + 1) / 2, (dims[1] + 1) / 2, (dims[2] + 1) / 2 };
}

std::array<int, 3> reducedDims(const std::array<int, 3>& dims, int times)
{
  Dims d = dims;
  for (int t = 0; t < times; ++t)
  {
    d = reducedDims(d);
  }
  return d;
}

void reduce(const float* in, const std::array<int, 3>& dims, float* out)
{
  std::vector<float> a, b;
  const float* current = in;
  Dims d = dims;
  int remaining = 0;
  for (int axis = 0; axis < 3; ++axis)
  {
    remaining += dims[static_cast<std::size_t>(axis)] > 1 ? 1 : 0;
  }
  if (remaining == 0)
  {
    out[0] = in[0];
    return;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    if (d[static_cast<std::size_t>(axis)] == 1)
    {
      continue;
    }
    Dims next = d;
    next[static_cast<std::size_t>(axis)] = (d[static_cast<std::size_t>(axis)] + 1) / 2;
    --remaining;
    float* target = out;
    if (remaining > 0)
    {
      std::vector<float>& buffer = current == a.data() ? b : a;
      buffer.resize(countOf(next));
      target = buffer.data();
    }
    reduceAxis(current, d, axis, target);
    current = target;
    d = next;
  }
}

void expand(const float* coarse, const std::array<int, 3>& coarseDims, int factor, const std::array<int, 3>& fineDims,
  float* fine)
{
  const AxisWeights wx = axisWeights(coarseDims[0], factor, fineDims[0]);
  const AxisWeights wy = axisWeights(coarseDims[1], factor, fineDims[1]);
  const AxisWeights wz = axisWeights(coarseDims[2], factor, fineDims[2]);
  const std::size_t cx = static_cast<std::size_t>(coarseDims[0]), cy = static_cast<std::size_t>(coarseDims[1]);
  const std::size_t fx = static_cast<std::size_t>(fineDims[0]), fy = static_cast<std::size_t>(fineDims[1]);
  const std::size_t nextY = coarseDims[1] > 1 ? cx : 0, nextZ = coarseDims[2] > 1 ? cx * cy : 0;
  const int nextX = coarseDims[0] > 1 ? 1 : 0;
  const long long rows = static_cast<long long>(fineDims[1]) * fineDims[2];
#pragma omp parallel if (worthParallel(countOf(fineDims)))
  {
    std::vector<float> row(cx);
#pragma omp for schedule(static)
    for (long long r = 0; r < rows; ++r)
    {
      const std::size_t y = static_cast<std::size_t>(r) % fy, z = static_cast<std::size_t>(r) / fy;
      const float ty = wy.weight[y], tz = wz.weight[z];
      const float* c00 = coarse + (static_cast<std::size_t>(wz.index[z]) * cy + static_cast<std::size_t>(wy.index[y])) * cx;
      const float* c01 = c00 + nextY;
      const float* c10 = c00 + nextZ;
      const float* c11 = c10 + nextY;
      // the four coarse rows around the fine row, combined (bilinear in y and z) into one
      for (std::size_t i = 0; i < cx; ++i)
      {
        const float low = c00[i] + ty * (c01[i] - c00[i]);
        const float high = c10[i] + ty * (c11[i] - c10[i]);
        row[i] = low + tz * (high - low);
      }
      float* out = fine + (z * fy + y) * fx;
      for (std::size_t x = 0; x < fx; ++x)
      {
        const float* c = row.data() + wx.index[x];
        out[x] = c[0] + wx.weight[x] * (c[nextX] - c[0]);
      }
    }
  }
}

} // namespace csc
} // namespace sparsevr
