#include "csc/Pyramid.h"

#include "common/Extent.h"
#include "csc/FFT.h"
#include "csc/GridCount.h"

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

std::size_t strideOf(const Dims& d, int axis)
{
  return axis == 0 ? 1 : axis == 1 ? static_cast<std::size_t>(d[0]) : static_cast<std::size_t>(d[0]) * d[1];
}

// [1 4 6 4 1] / 16 along `axis` at every other sample of the volume's axis of n > 1 samples:
// `in` (inDims) holds the fine samples from in0 on (positions along the volume's axis), `out`
// (inDims with the axis made outLen long) receives the coarse samples [out0, out0 + outLen).
// Beyond the axis's ends the line continues by point reflection; a line of two samples as the
// straight line through them.
void reduceAxis(const float* in, const Dims& inDims, int axis, int n, int in0, int out0, int outLen, float* out)
{
  Dims od = inDims;
  od[static_cast<std::size_t>(axis)] = outLen;
  const std::size_t inStride = strideOf(inDims, axis), outStride = strideOf(od, axis);
  // lines: every combination of the other two axes
  const int a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
  const int n1 = inDims[static_cast<std::size_t>(a1)], n2 = inDims[static_cast<std::size_t>(a2)];
  const std::size_t s1in = strideOf(inDims, a1), s2in = strideOf(inDims, a2);
  const std::size_t s1out = strideOf(od, a1), s2out = strideOf(od, a2);
  const long long lines = static_cast<long long>(n1) * n2;
  // the taps of the coarse samples: fine positions t0 .. t0 + 2 outLen + 2
  const int t0 = 2 * out0 - 2;
  const std::size_t taps = 2 * static_cast<std::size_t>(outLen) + 3;
#pragma omp parallel if (worthParallel(countOf(inDims)))
  {
    std::vector<float> ext(taps);
#pragma omp for schedule(static)
    for (long long l = 0; l < lines; ++l)
    {
      const std::size_t i1 = static_cast<std::size_t>(l % n1), i2 = static_cast<std::size_t>(l / n1);
      const float* src = in + i1 * s1in + i2 * s2in;
      float* dst = out + i1 * s1out + i2 * s2out;
      auto v = [&](int t) { return src[static_cast<std::size_t>(t - in0) * inStride]; };
      for (std::size_t e = 0; e < taps; ++e)
      {
        const int t = t0 + static_cast<int>(e);
        float value;
        if (t < 0)
        {
          value = n == 2 ? v(0) + static_cast<float>(t) * (v(1) - v(0)) : 2.0f * v(0) - v(-t);
        }
        else if (t >= n)
        {
          value = n == 2 ? v(1) + static_cast<float>(t - 1) * (v(1) - v(0)) : 2.0f * v(n - 1) - v(2 * (n - 1) - t);
        }
        else
        {
          value = v(t);
        }
        ext[e] = value;
      }
      for (int j = 0; j < outLen; ++j)
      {
        const float* e = ext.data() + 2 * j; // e[2] is the coarse sample's own fine sample
        dst[static_cast<std::size_t>(j) * outStride] =
          (e[0] + e[4] + 4.0f * (e[1] + e[3]) + 6.0f * e[2]) * (1.0f / 16.0f);
      }
    }
  }
}

// Per fine voxel of [fine0, fine0 + fine) along an axis of `coarse` coarse samples: the lower
// coarse sample (counted from the window's first, coarse0) and the weight of the next one
// (above 1 past the last coarse sample: linear extrapolation).
struct AxisWeights
{
  std::vector<int> index;
  std::vector<float> weight;
};

AxisWeights axisWeights(int coarse, int factor, int fine0, int fine, int coarse0)
{
  AxisWeights w;
  w.index.resize(static_cast<std::size_t>(fine));
  w.weight.resize(static_cast<std::size_t>(fine));
  for (int f = 0; f < fine; ++f)
  {
    const int x = fine0 + f;
    if (coarse == 1)
    {
      w.index[static_cast<std::size_t>(f)] = 0;
      w.weight[static_cast<std::size_t>(f)] = 0.0f;
      continue;
    }
    const int i = std::min(x / factor, coarse - 2);
    w.index[static_cast<std::size_t>(f)] = i - coarse0;
    w.weight[static_cast<std::size_t>(f)] = static_cast<float>(x - factor * i) / static_cast<float>(factor);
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

Extent reducedExtent(const Extent& whole, int times)
{
  const Dims d = reducedDims(whole.dims(), times);
  return Extent(whole.lo(0), whole.lo(0) + d[0] - 1, whole.lo(1), whole.lo(1) + d[1] - 1, whole.lo(2), whole.lo(2) + d[2] - 1);
}

Extent coarseVoxelsOf(const Extent& box, const Extent& whole, int times)
{
  if (box.empty())
  {
    return Extent();
  }
  const int factor = 1 << times;
  Extent c;
  for (int a = 0; a < 3; ++a)
  {
    c.e[2 * a] = whole.lo(a) + (box.lo(a) - whole.lo(a) + factor - 1) / factor;
    c.e[2 * a + 1] = whole.lo(a) + (box.hi(a) - whole.lo(a)) / factor;
  }
  return c;
}

Extent expansionSupport(const Extent& box, const Extent& whole, int times)
{
  if (box.empty())
  {
    return Extent();
  }
  const int factor = 1 << times;
  const Extent coarse = reducedExtent(whole, times);
  Extent c;
  for (int a = 0; a < 3; ++a)
  {
    const int n = coarse.dim(a), w0 = whole.lo(a);
    c.e[2 * a] = n == 1 ? w0 : w0 + std::min((box.lo(a) - w0) / factor, n - 2);
    c.e[2 * a + 1] = n == 1 ? w0 : w0 + std::min((box.hi(a) - w0) / factor, n - 2) + 1;
  }
  return c;
}

Extent reductionSupport(const Extent& coarse, const Extent& whole)
{
  if (coarse.empty())
  {
    return Extent();
  }
  Extent f;
  for (int a = 0; a < 3; ++a)
  {
    f.e[2 * a] = whole.lo(a) + 2 * (coarse.lo(a) - whole.lo(a)) - 2;
    f.e[2 * a + 1] = whole.lo(a) + 2 * (coarse.hi(a) - whole.lo(a)) + 2;
  }
  return f.intersect(whole);
}

void reduce(const float* in, const std::array<int, 3>& dims, float* out)
{
  const Extent whole = Extent::fromDimensions(dims[0], dims[1], dims[2]);
  reduce(in, whole, whole, reducedExtent(whole, 1), out);
}

void reduce(const float* in, const Extent& inBox, const Extent& whole, const Extent& outBox, float* out)
{
  if (outBox.empty())
  {
    return;
  }
  std::vector<float> a, b;
  const float* current = in;
  Dims d = inBox.dims();
  int remaining = 0;
  for (int axis = 0; axis < 3; ++axis)
  {
    remaining += whole.dim(axis) > 1 ? 1 : 0;
  }
  if (remaining == 0)
  {
    out[0] = in[inBox.index(outBox.lo(0), outBox.lo(1), outBox.lo(2))];
    return;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    if (whole.dim(axis) == 1)
    {
      continue;
    }
    Dims next = d;
    next[static_cast<std::size_t>(axis)] = outBox.dim(axis);
    --remaining;
    float* target = out;
    if (remaining > 0)
    {
      std::vector<float>& buffer = current == a.data() ? b : a;
      buffer.resize(countOf(next));
      target = buffer.data();
    }
    reduceAxis(current, d, axis, whole.dim(axis), inBox.lo(axis) - whole.lo(axis), outBox.lo(axis) - whole.lo(axis),
      outBox.dim(axis), target);
    current = target;
    d = next;
  }
}

void expand(const float* coarse, const std::array<int, 3>& coarseDims, int factor, const std::array<int, 3>& fineDims,
  float* fine)
{
  const Extent coarseWhole = Extent::fromDimensions(coarseDims[0], coarseDims[1], coarseDims[2]);
  expand(coarse, coarseWhole, coarseWhole, factor, Extent::fromDimensions(fineDims[0], fineDims[1], fineDims[2]), fine);
}

void expand(const float* coarse, const Extent& coarseBox, const Extent& coarseWhole, int factor, const Extent& fineBox,
  float* fine)
{
  std::array<AxisWeights, 3> w;
  for (int a = 0; a < 3; ++a)
  {
    w[static_cast<std::size_t>(a)] = axisWeights(coarseWhole.dim(a), factor, fineBox.lo(a) - coarseWhole.lo(a),
      fineBox.dim(a), coarseBox.lo(a) - coarseWhole.lo(a));
  }
  const AxisWeights &wx = w[0], &wy = w[1], &wz = w[2];
  const Dims coarseDims = coarseBox.dims(), fineDims = fineBox.dims();
  const std::size_t cx = static_cast<std::size_t>(coarseDims[0]), cy = static_cast<std::size_t>(coarseDims[1]);
  const std::size_t fx = static_cast<std::size_t>(fineDims[0]), fy = static_cast<std::size_t>(fineDims[1]);
  const std::size_t nextY = coarseWhole.dim(1) > 1 ? cx : 0, nextZ = coarseWhole.dim(2) > 1 ? cx * cy : 0;
  const int nextX = coarseWhole.dim(0) > 1 ? 1 : 0;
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
