#include "features/SeparableConvolution.h"

#include "common/Errors.h"

#include <algorithm>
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

void convolveRows(int axis, const std::vector<RowPass>& passes, const Extent& srcExtent, const Extent& whole,
  const Extent& dstExtent)
{
  if (axis != 1 && axis != 2)
  {
    throw InputError("internal: convolveRows works along y or z");
  }
  if (passes.empty() || dstExtent.empty())
  {
    return;
  }
  std::vector<KernelTable> tables;
  int r = 0;
  for (const RowPass& pass : passes)
  {
    tables.push_back(tableOf(pass.kernels));
    if (pass.dst.size() != pass.kernels.size() || !pass.src)
    {
      throw InputError("internal: one output per kernel, and a source, for every pass");
    }
    r = std::max(r, tables.back().radius);
  }
  const int across = axis == 1 ? 2 : 1;
  const int w0 = whole.lo(axis), w1 = whole.hi(axis);
  // every tap must be inside the source (its caller grew the source by the ghost layers)
  bool inside = srcExtent.lo(0) <= dstExtent.lo(0) && srcExtent.hi(0) >= dstExtent.hi(0) &&
    srcExtent.lo(across) <= dstExtent.lo(across) && srcExtent.hi(across) >= dstExtent.hi(across);
  for (int c = dstExtent.lo(axis); inside && c <= dstExtent.hi(axis); ++c)
  {
    for (int m = -r; m <= r; ++m)
    {
      const int t = reflectIndex(c + m, w0, w1);
      inside = inside && t >= srcExtent.lo(axis) && t <= srcExtent.hi(axis);
    }
  }
  if (!inside)
  {
    throw InputError("internal: the source of a separable pass does not cover its taps along axis " +
      std::to_string(axis));
  }
  const int n = dstExtent.dim(0);
  const int x0 = dstExtent.lo(0);
  const int j0 = dstExtent.lo(1), nj = dstExtent.dim(1);
  const int k0 = dstExtent.lo(2), nk = dstExtent.dim(2);
  const long long rows = static_cast<long long>(nj) * nk;
  const long long all = rows * static_cast<long long>(passes.size());
  // One parallel region for all passes: a barrier costs a scheduler time slice when the machine
  // is shared, so passes that can run together do.
#pragma omp parallel
  {
    std::vector<const float*> taps(static_cast<std::size_t>(2 * r + 1));
    float* out[3] = { nullptr, nullptr, nullptr };
    // Rows along the pass's axis are consecutive (z: k fastest within a y plane) so that
    // consecutive rows share all but one of their taps in cache. Dynamic chunks keep both
    // threads busy when the machine is shared; each voxel's arithmetic does not depend on who
    // computes it.
#pragma omp for schedule(dynamic, 16)
    for (long long item = 0; item < all; ++item)
    {
      const std::size_t which = static_cast<std::size_t>(item / rows);
      const long long row = item % rows;
      const RowPass& pass = passes[which];
      const KernelTable& table = tables[which];
      const int j = axis == 1 ? j0 + static_cast<int>(row % nj) : j0 + static_cast<int>(row / nk);
      const int k = axis == 1 ? k0 + static_cast<int>(row / nj) : k0 + static_cast<int>(row % nk);
      const int c = axis == 1 ? j : k;
      auto at = [&](int t) {
        const int u = reflectIndex(t, w0, w1);
        return pass.src + (axis == 1 ? srcExtent.index(x0, u, k) : srcExtent.index(x0, j, u));
      };
      taps[0] = at(c);
      for (int m = 1; m <= table.radius; ++m)
      {
        taps[static_cast<std::size_t>(2 * m - 1)] = at(c + m);
        taps[static_cast<std::size_t>(2 * m)] = at(c - m);
      }
      const std::size_t o = dstExtent.index(x0, j, k);
      for (int s = 0; s < table.count; ++s)
      {
        out[s] = pass.dst[static_cast<std::size_t>(s)] + o;
      }
      dispatchTaps(taps.data(), table.radius, n, table.count, table.odd, table.weights, out);
    }
  }
}

void convolveRows(int axis, const float* src, const Extent& srcExtent, const Extent& whole,
  const PassKernels& kernels, const std::vector<float*>& dst, const Extent& dstExtent)
{
  convolveRows(axis, { RowPass{ src, kernels, dst } }, srcExtent, whole, dstExtent);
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
