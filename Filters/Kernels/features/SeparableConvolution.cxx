#include "features/SeparableConvolution.h"

#include "common/Errors.h"

#include <algorithm>
#include <exception>
#include <string>

namespace sparsevr
{
namespace features
{
namespace
{
// Eight floats as one value (GCC/Clang vector extensions: SSE pairs, AVX2 or AVX-512 registers
// depending on the clone), loadable from any float address.
typedef float Floats8 __attribute__((vector_size(32), aligned(4), may_alias));

// out[s][x] = w[s][0] c[x] (even kernels) + sum_m w[s][m] (p_m[x] +- q_m[x]) for x < n, where
// taps[0] = c, taps[2m-1] = p_m (the row at +m), taps[2m] = q_m (at -m). Bit s of Odd marks an
// odd kernel. x is processed in blocks of K x 8 voxels whose accumulators stay in registers
// while the taps stream through: 2-3x faster than "for m, for x" loops, which load and store
// every accumulator at every tap (measured on 96-voxel rows, radius 20). Single voxels finish a
// row with the same operations in the same order, so a voxel's value does not depend on where
// its row starts (nor on the thread that computes it).
template <int N, unsigned Odd, int K>
inline __attribute__((always_inline)) void applyBlock(
  const float* const* taps, int r, int x0, const float* const* w, float* const* out)
{
  Floats8 a0[K], a1[K], a2[K];
  const float w0 = (Odd & 1u) ? 0.0f : w[0][0];
  const float w1 = N > 1 && !(Odd & 2u) ? w[1][0] : 0.0f;
  const float w2 = N > 2 && !(Odd & 4u) ? w[2][0] : 0.0f;
  for (int k = 0; k < K; ++k)
  {
    const Floats8 c = *reinterpret_cast<const Floats8*>(taps[0] + x0 + 8 * k);
    a0[k] = w0 * c;
    if constexpr (N > 1)
    {
      a1[k] = w1 * c;
    }
    if constexpr (N > 2)
    {
      a2[k] = w2 * c;
    }
  }
  for (int m = 1; m <= r; ++m)
  {
    const float* p = taps[2 * m - 1] + x0;
    const float* q = taps[2 * m] + x0;
    const float b0 = w[0][m];
    const float b1 = N > 1 ? w[1][m] : 0.0f;
    const float b2 = N > 2 ? w[2][m] : 0.0f;
    for (int k = 0; k < K; ++k)
    {
      const Floats8 pk = *reinterpret_cast<const Floats8*>(p + 8 * k);
      const Floats8 qk = *reinterpret_cast<const Floats8*>(q + 8 * k);
      const Floats8 sum = pk + qk;
      const Floats8 difference = pk - qk;
      a0[k] += b0 * ((Odd & 1u) ? difference : sum);
      if constexpr (N > 1)
      {
        a1[k] += b1 * ((Odd & 2u) ? difference : sum);
      }
      if constexpr (N > 2)
      {
        a2[k] += b2 * ((Odd & 4u) ? difference : sum);
      }
    }
  }
  for (int k = 0; k < K; ++k)
  {
    *reinterpret_cast<Floats8*>(out[0] + x0 + 8 * k) = a0[k];
    if constexpr (N > 1)
    {
      *reinterpret_cast<Floats8*>(out[1] + x0 + 8 * k) = a1[k];
    }
    if constexpr (N > 2)
    {
      *reinterpret_cast<Floats8*>(out[2] + x0 + 8 * k) = a2[k];
    }
  }
}

// The same operations for one voxel.
template <int N, unsigned Odd>
inline __attribute__((always_inline)) void applyOne(
  const float* const* taps, int r, int x, const float* const* w, float* const* out)
{
  const float c = taps[0][x];
  float a0 = ((Odd & 1u) ? 0.0f : w[0][0]) * c;
  float a1 = N > 1 ? (N > 1 && !(Odd & 2u) ? w[1][0] : 0.0f) * c : 0.0f;
  float a2 = N > 2 ? (N > 2 && !(Odd & 4u) ? w[2][0] : 0.0f) * c : 0.0f;
  for (int m = 1; m <= r; ++m)
  {
    const float pk = taps[2 * m - 1][x];
    const float qk = taps[2 * m][x];
    const float sum = pk + qk;
    const float difference = pk - qk;
    a0 += w[0][m] * ((Odd & 1u) ? difference : sum);
    if constexpr (N > 1)
    {
      a1 += w[1][m] * ((Odd & 2u) ? difference : sum);
    }
    if constexpr (N > 2)
    {
      a2 += w[2][m] * ((Odd & 4u) ? difference : sum);
    }
  }
  out[0][x] = a0;
  if constexpr (N > 1)
  {
    out[1][x] = a1;
  }
  if constexpr (N > 2)
  {
    out[2][x] = a2;
  }
}

template <int N, unsigned Odd>
inline __attribute__((always_inline)) void applyTaps(
  const float* const* taps, int r, int n, const float* const* w, float* const* out)
{
  constexpr int K = N == 3 ? 2 : 4;
  int x = 0;
  for (; x + 8 * K <= n; x += 8 * K)
  {
    applyBlock<N, Odd, K>(taps, r, x, w, out);
  }
  for (; x + 8 <= n; x += 8)
  {
    applyBlock<N, Odd, 1>(taps, r, x, w, out);
  }
  for (; x < n; ++x)
  {
    applyOne<N, Odd>(taps, r, x, w, out);
  }
}

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void dispatchTaps(
  const float* const* taps, int r, int n, int count, unsigned odd, const float* const* w, float* const* out)
{
  switch (count * 8 + static_cast<int>(odd))
  {
    case 8 + 0: applyTaps<1, 0>(taps, r, n, w, out); break;
    case 8 + 1: applyTaps<1, 1>(taps, r, n, w, out); break;
    case 16 + 0: applyTaps<2, 0>(taps, r, n, w, out); break;
    case 16 + 1: applyTaps<2, 1>(taps, r, n, w, out); break;
    case 16 + 2: applyTaps<2, 2>(taps, r, n, w, out); break;
    case 16 + 3: applyTaps<2, 3>(taps, r, n, w, out); break;
    case 24 + 0: applyTaps<3, 0>(taps, r, n, w, out); break;
    case 24 + 1: applyTaps<3, 1>(taps, r, n, w, out); break;
    case 24 + 2: applyTaps<3, 2>(taps, r, n, w, out); break;
    case 24 + 3: applyTaps<3, 3>(taps, r, n, w, out); break;
    case 24 + 4: applyTaps<3, 4>(taps, r, n, w, out); break;
    case 24 + 5: applyTaps<3, 5>(taps, r, n, w, out); break;
    case 24 + 6: applyTaps<3, 6>(taps, r, n, w, out); break;
    case 24 + 7: applyTaps<3, 7>(taps, r, n, w, out); break;
    default: break;
  }
}

struct KernelTable
{
  int count = 0;
  int radius = 0;
  unsigned odd = 0;
  const float* weights[3] = { nullptr, nullptr, nullptr };
};

KernelTable tableOf(const PassKernels& kernels)
{
  KernelTable t;
  if (kernels.empty() || kernels.size() > 3)
  {
    throw InputError("internal: a separable pass applies one to three kernels");
  }
  t.count = static_cast<int>(kernels.size());
  t.radius = kernels[0]->radius();
  for (std::size_t s = 0; s < kernels.size(); ++s)
  {
    if (kernels[s]->radius() != t.radius)
    {
      throw InputError("internal: the kernels of one pass must share their radius");
    }
    t.weights[s] = kernels[s]->half().data();
    if (kernels[s]->odd())
    {
      t.odd |= 1u << s;
    }
  }
  return t;
}
} // namespace

void convolvePlaneZ(const float* src, const Extent& srcExtent, const Extent& whole, const PassKernels& kernels, int k,
  int x0, int x1, int j0, int j1, float* const* dst, std::size_t dstRowStride, std::vector<const float*>& taps)
{
  const KernelTable table = tableOf(kernels);
  const int r = table.radius;
  const int w0 = whole.lo(2), w1 = whole.hi(2);
  bool inside = x0 >= srcExtent.lo(0) && x1 <= srcExtent.hi(0) && j0 >= srcExtent.lo(1) && j1 <= srcExtent.hi(1);
  for (int m = -r; inside && m <= r; ++m)
  {
    const int t = reflectIndex(k + m, w0, w1);
    inside = t >= srcExtent.lo(2) && t <= srcExtent.hi(2);
  }
  if (!inside)
  {
    throw InputError("internal: the source of a z pass does not cover its taps");
  }
  const int n = x1 - x0 + 1;
  if (n <= 0 || j1 < j0)
  {
    return;
  }
  taps.resize(static_cast<std::size_t>(2 * r + 1));
  float* out[3] = { nullptr, nullptr, nullptr };
  for (int j = j0; j <= j1; ++j)
  {
    auto at = [&](int t) { return src + srcExtent.index(x0, j, reflectIndex(t, w0, w1)); };
    taps[0] = at(k);
    for (int m = 1; m <= r; ++m)
    {
      taps[static_cast<std::size_t>(2 * m - 1)] = at(k + m);
      taps[static_cast<std::size_t>(2 * m)] = at(k - m);
    }
    for (int s = 0; s < table.count; ++s)
    {
      out[s] = dst[s] + static_cast<std::size_t>(j - j0) * dstRowStride;
    }
    dispatchTaps(taps.data(), r, n, table.count, table.odd, table.weights, out);
  }
}

void convolvePlaneY(const float* src, std::size_t srcRowStride, int srcJ0, int srcJ1, int wholeJ0, int wholeJ1,
  const PassKernels& kernels, int n, int j0, int j1, float* const* dst, std::size_t dstRowStride,
  std::vector<const float*>& taps)
{
  const KernelTable table = tableOf(kernels);
  const int r = table.radius;
  if (n <= 0 || j1 < j0)
  {
    return;
  }
  // the rows of every raw tap index j0 - r .. j1 + r, mirrored once for the whole plane
  const int first = j0 - r, count = j1 - j0 + 1 + 2 * r;
  std::vector<const float*>& rows = taps;
  rows.resize(static_cast<std::size_t>(count) + static_cast<std::size_t>(2 * r + 1));
  for (int t = 0; t < count; ++t)
  {
    const int u = reflectIndex(first + t, wholeJ0, wholeJ1);
    if (u < srcJ0 || u > srcJ1)
    {
      throw InputError("internal: the source of a y pass does not cover its taps");
    }
    rows[static_cast<std::size_t>(t)] = src + static_cast<std::size_t>(u - srcJ0) * srcRowStride;
  }
  const float** row = rows.data() + count;
  float* out[3] = { nullptr, nullptr, nullptr };
  for (int j = j0; j <= j1; ++j)
  {
    const float* const* at = rows.data() + (j - first);
    row[0] = at[0];
    for (int m = 1; m <= r; ++m)
    {
      row[2 * m - 1] = at[m];
      row[2 * m] = at[-m];
    }
    for (int s = 0; s < table.count; ++s)
    {
      out[s] = dst[s] + static_cast<std::size_t>(j - j0) * dstRowStride;
    }
    dispatchTaps(row, r, n, table.count, table.odd, table.weights, out);
  }
}

void convolveRows(int axis, const float* src, const Extent& srcExtent, const Extent& whole,
  const PassKernels& kernels, const std::vector<float*>& dst, const Extent& dstExtent)
{
  if (axis != 1 && axis != 2)
  {
    throw InputError("internal: convolveRows works along y or z");
  }
  if (dst.size() != kernels.size())
  {
    throw InputError("internal: one output per kernel");
  }
  if (dstExtent.empty())
  {
    return;
  }
  if (!srcExtent.contains(Extent(dstExtent.lo(0), dstExtent.hi(0), axis == 1 ? srcExtent.lo(1) : dstExtent.lo(1),
        axis == 1 ? srcExtent.hi(1) : dstExtent.hi(1), axis == 2 ? srcExtent.lo(2) : dstExtent.lo(2),
        axis == 2 ? srcExtent.hi(2) : dstExtent.hi(2))))
  {
    throw InputError("internal: the source of a separable pass does not cover its output across the axis");
  }
  const std::size_t stride = static_cast<std::size_t>(dstExtent.dim(0));
  const int slices = dstExtent.dim(2);
  std::exception_ptr failure;
#pragma omp parallel
  {
    std::vector<const float*> taps;
    float* out[3] = { nullptr, nullptr, nullptr };
#pragma omp for schedule(dynamic, 1)
    for (int slice = 0; slice < slices; ++slice)
    {
      const int k = dstExtent.lo(2) + slice;
      for (std::size_t s = 0; s < dst.size(); ++s)
      {
        out[s] = dst[s] + dstExtent.index(dstExtent.lo(0), dstExtent.lo(1), k);
      }
      try
      {
        if (axis == 2)
        {
          convolvePlaneZ(src, srcExtent, whole, kernels, k, dstExtent.lo(0), dstExtent.hi(0), dstExtent.lo(1),
            dstExtent.hi(1), out, stride, taps);
        }
        else
        {
          convolvePlaneY(src + srcExtent.index(dstExtent.lo(0), srcExtent.lo(1), k),
            static_cast<std::size_t>(srcExtent.dim(0)), srcExtent.lo(1), srcExtent.hi(1), whole.lo(1), whole.hi(1),
            kernels, dstExtent.dim(0), dstExtent.lo(1), dstExtent.hi(1), out, stride, taps);
        }
      }
      catch (...)
      {
#pragma omp critical(sparsevr_separable_failure)
        failure = std::current_exception();
      }
    }
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}

void convolveLineX(const float* row, int rowX0, int rowLength, int wholeX0, int wholeX1, const PassKernels& kernels,
  float* const* out, int x0, int x1, std::vector<float>& pad)
{
  const KernelTable table = tableOf(kernels);
  const int r = table.radius;
  const int n = x1 - x0 + 1;
  if (n <= 0)
  {
    return;
  }
  pad.resize(static_cast<std::size_t>(n + 2 * r));
  const int first = x0 - r, last = x1 + r;
  // the part inside the whole extent is a plain copy; only the ends are mirrored
  const int inner0 = first > wholeX0 ? first : wholeX0;
  const int inner1 = last < wholeX1 ? last : wholeX1;
  if (inner0 - rowX0 < 0 || inner1 - rowX0 >= rowLength)
  {
    throw InputError("internal: the x line of a separable pass does not cover its taps");
  }
  for (int t = inner0; t <= inner1; ++t)
  {
    pad[static_cast<std::size_t>(t - first)] = row[t - rowX0];
  }
  auto mirrored = [&](int t) {
    const int u = reflectIndex(t, wholeX0, wholeX1) - rowX0;
    if (u < 0 || u >= rowLength)
    {
      throw InputError("internal: the x line of a separable pass does not cover its taps");
    }
    pad[static_cast<std::size_t>(t - first)] = row[u];
  };
  for (int t = first; t < inner0; ++t)
  {
    mirrored(t);
  }
  for (int t = inner1 + 1; t <= last; ++t)
  {
    mirrored(t);
  }
  const float* centre = pad.data() + r;
  const float* taps[2 * 128 + 1];
  std::vector<const float*> many;
  const float** t = taps;
  if (r > 128)
  {
    many.resize(static_cast<std::size_t>(2 * r + 1));
    t = many.data();
  }
  t[0] = centre;
  for (int m = 1; m <= r; ++m)
  {
    t[2 * m - 1] = centre + m;
    t[2 * m] = centre - m;
  }
  dispatchTaps(t, r, n, table.count, table.odd, table.weights, out);
}

} // namespace features
} // namespace sparsevr
