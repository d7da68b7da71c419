#include "features/FilterBank.h"

#include "common/Errors.h"
#include "common/HugePages.h"
#include "common/Parallel.h"
#include "features/GaussianKernel.h"
#include "features/SeparableConvolution.h"
#include "features/SymmetricEigenvalues.h"
#include "features/ValueRange.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <type_traits>
#include <map>
#include <memory>
#include <sstream>

namespace sparsevr
{
namespace features
{
namespace
{
const char* const AxisNames[3] = { "X", "Y", "Z" };

// Derivative line buffers of the fused x pass: G, then first and second derivatives.
enum Line : int
{
  LineG = 0,
  LineDx,
  LineDxx,
  LineDy,
  LineDxy,
  LineDyy,
  LineDz,
  LineDxz,
  LineDyz,
  LineDzz,
  LineCount
};

// The y-filtered volumes the x pass reads, by (y order b, z order c), and what it makes of each:
// x order -> line buffer.
struct YSource
{
  int b, c;
  int lines[3]; // line for x order 0, 1, 2 (-1: not this source's)
};
const YSource YSources[6] = {
  { 0, 0, { LineG, LineDx, LineDxx } },
  { 1, 0, { LineDy, LineDxy, -1 } },
  { 2, 0, { LineDyy, -1, -1 } },
  { 0, 1, { LineDz, LineDxz, -1 } },
  { 1, 1, { LineDyz, -1, -1 } },
  { 0, 2, { LineDzz, -1, -1 } },
};

// Which line buffers one scale needs.
std::array<bool, LineCount> linesNeeded(const FilterBankSettings& s)
{
  const bool g = s.enabled(FilterFamily::GaussianSmoothing) || s.enabled(FilterFamily::DifferenceOfGaussians);
  const bool gradient = s.enabled(FilterFamily::GradientMagnitude) || s.enabled(FilterFamily::StructureTensorEigenvalues);
  const bool diagonal = s.enabled(FilterFamily::LaplacianOfGaussian) || s.enabled(FilterFamily::HessianEigenvalues);
  const bool mixed = s.enabled(FilterFamily::HessianEigenvalues);
  std::array<bool, LineCount> need{};
  need[LineG] = g;
  need[LineDx] = need[LineDy] = need[LineDz] = gradient;
  need[LineDxx] = need[LineDyy] = need[LineDzz] = diagonal;
  need[LineDxy] = need[LineDxz] = need[LineDyz] = mixed;
  return need;
}

bool sourceNeeded(const YSource& y, const std::array<bool, LineCount>& need)
{
  for (int line : y.lines)
  {
    if (line >= 0 && need[static_cast<std::size_t>(line)])
    {
      return true;
    }
  }
  return false;
}

// An axis of more than one voxel that the Gaussian at `scale` reaches beyond (radius int(4 sigma +
// 0.5) longer than the axis): at that scale every kernel leaves it unfiltered, so the features
// are those of each slice across it (2D), as ilastik computes volumes too thin for a scale.
// Mirroring it instead would reflect the volume onto itself more than once (at 2 slices and
// sigma 5 each slice's features become the mean of both); the threshold is the one at which this
// filter refused such scales before, so nothing it accepted then changes.
bool thinAxis(const FilterBankSettings& s, const Extent& whole, int axis, double scale)
{
  return whole.dim(axis) > 1 &&
    GaussianKernel::radiusFor(scale * s.axisScale[static_cast<std::size_t>(axis)]) > whole.dim(axis);
}

// Whether the kernel of standard deviation ratio * scale (ratio 1: the scale's own, DoG's inner
// or the tensor's outer ratio) leaves `axis` unfiltered.
bool trivialAxis(const FilterBankSettings& s, const Extent& whole, int axis, double scale, double ratio)
{
  // a one-voxel axis is not filtered (2D features), nor a thin one (above); with scales in units
  // of the smallest spacing, neither is a coarser axis on which the kernel would be narrower
  // than 0.7 voxels
  const double f = s.axisScale[static_cast<std::size_t>(axis)];
  return whole.dim(axis) <= 1 || thinAxis(s, whole, axis, scale) ||
    (f < 1.0 && ratio * scale * f < MinimumDerivativeScale);
}

// Kernels of orders 0..maxOrder at sigma along each axis ([axis][order]).
struct ScaleKernels
{
  std::array<std::array<GaussianKernel, 3>, 3> k;
  std::array<int, 3> radius{ { 0, 0, 0 } };
};

// The kernels of standard deviation ratio * scale (see trivialAxis).
ScaleKernels kernelsAt(double scale, double ratio, int maxOrder, const FilterBankSettings& s, const Extent& whole)
{
  ScaleKernels r;
  for (int a = 0; a < 3; ++a)
  {
    const double f = s.axisScale[static_cast<std::size_t>(a)];
    const double sa = ratio * scale * f;
    const bool trivial = trivialAxis(s, whole, a, scale, ratio);
    for (int o = 0; o <= maxOrder; ++o)
    {
      r.k[static_cast<std::size_t>(a)][static_cast<std::size_t>(o)] = GaussianKernel(sa, o, f, trivial);
    }
    r.radius[static_cast<std::size_t>(a)] = r.k[static_cast<std::size_t>(a)][0].radius();
  }
  return r;
}

int radiusOnAxis(double scale, double ratio, const FilterBankSettings& s, const Extent& whole, int axis)
{
  const double sa = ratio * scale * s.axisScale[static_cast<std::size_t>(axis)];
  return trivialAxis(s, whole, axis, scale, ratio) ? 0 : GaussianKernel::radiusFor(sa);
}

Extent grow(const Extent& e, const std::array<int, 3>& g, const Extent& whole)
{
  Extent r = e;
  for (int a = 0; a < 3; ++a)
  {
    r.e[static_cast<std::size_t>(2 * a)] -= g[static_cast<std::size_t>(a)];
    r.e[static_cast<std::size_t>(2 * a + 1)] += g[static_cast<std::size_t>(a)];
  }
  return r.intersect(whole);
}

Extent withAxis(const Extent& base, int axis, const Extent& from)
{
  Extent r = base;
  r.e[static_cast<std::size_t>(2 * axis)] = from.lo(axis);
  r.e[static_cast<std::size_t>(2 * axis + 1)] = from.hi(axis);
  return r;
}

// The regions one scale computes: O the output, R2 = O grown by the tensor's outer radius (the
// gradients it smooths), R1 = R2 grown by the Gaussian radius (what the derivatives read).
struct ScaleRegions
{
  Extent out, r2, r1;
  Extent zFiltered() const { return withAxis(r1, 2, r2); }               // (R1x, R1y, R2z)
  Extent yFiltered() const { return withAxis(withAxis(r1, 1, r2), 2, r2); } // (R1x, R2y, R2z)
};

ScaleRegions regionsAt(const ScaleKernels& k, const std::array<int, 3>& outer, const Extent& whole, const Extent& out)
{
  ScaleRegions r;
  r.out = out;
  r.r2 = grow(out, outer, whole);
  r.r1 = grow(r.r2, k.radius, whole);
  return r;
}

std::array<int, 3> outerRadius(double sigma, const FilterBankSettings& s, const Extent& whole)
{
  std::array<int, 3> r{ { 0, 0, 0 } };
  if (s.enabled(FilterFamily::StructureTensorEigenvalues))
  {
    for (int a = 0; a < 3; ++a)
    {
      r[static_cast<std::size_t>(a)] = radiusOnAxis(sigma, StructureTensorOuterRatio, s, whole, a);
    }
  }
  return r;
}

// Progress over all scales, weighted by each stage's taps; a checkpoint between chunks of slices.
class PassProgress
{
public:
  PassProgress(const ProgressRange& range, double total)
    : Range(range)
    , Total(total > 0.0 ? total : 1.0)
  {
  }
  void done(double cost)
  {
    this->Done += cost;
    this->Range.reportAndCheck(this->Done / this->Total);
  }

private:
  ProgressRange Range;
  double Total;
  double Done = 0.0;
};

double passCost(const std::array<int, 3>& radius, int axis, std::size_t voxels, int kernels)
{
  return static_cast<double>(voxels) * (radius[static_cast<std::size_t>(axis)] + 1) * kernels;
}

// Runs body(k) for every slice k of [k0, k1] in parallel (dynamic: a descheduled thread on a
// shared machine does not hold the others up), in chunks of about 4e8 taps (~0.1 s) with a
// progress and abort checkpoint after each. Few chunks on purpose: every chunk ends in a barrier,
// and on a machine running more threads than cores a barrier waits a scheduler time slice for
// the descheduled thread (measured at 96^3 under load 8: 45 barriers made 2 threads 1.8x slower
// than one). Each slice's arithmetic does not depend on the thread running it. Exceptions thrown
// by body are rethrown on the calling thread.
template <class Body>
void forSlices(int k0, int k1, double costPerSlice, PassProgress& progress, Body&& body)
{
  const int slices = k1 - k0 + 1;
  const int chunk = std::max(4, std::min(slices, static_cast<int>(std::ceil(4e8 / std::max(costPerSlice, 1.0)))));
  // each thread's planes live across the chunks: made per chunk, a 512^2 stage re-allocated and
  // zero-filled its megabyte planes every few slices (4-5% of a 512^3 streamed classification)
  std::vector<typename std::decay<Body>::type::Scratch> scratches(static_cast<std::size_t>(maxThreads()));
  for (int c0 = k0; c0 <= k1; c0 += chunk)
  {
    const int c1 = std::min(k1, c0 + chunk - 1);
    std::exception_ptr failure;
#pragma omp parallel num_threads(static_cast<int>(scratches.size()))
    {
      auto& scratch = scratches[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 1)
      for (int k = c0; k <= c1; ++k)
      {
        try
        {
          body(k, scratch);
        }
        catch (...)
        {
#pragma omp critical(sparsevr_filter_bank_failure)
          failure = std::current_exception();
        }
      }
    }
    if (failure)
    {
      std::rethrow_exception(failure);
    }
    progress.done(costPerSlice * (c1 - c0 + 1));
  }
}

// A plane of floats, reused between slices by one thread.
struct Plane
{
  std::vector<float> v;
  float* of(std::size_t n)
  {
    if (this->v.size() < n)
    {
      this->v.resize(n);
    }
    return this->v.data();
  }
};

struct OutputIndex
{
  // first output of each family at one scale (-1: family off)
  std::array<int, FilterFamilyCount> first{};
};

std::vector<OutputIndex> outputIndices(const FilterBankSettings& s)
{
  std::vector<OutputIndex> r(s.scales.size());
  int next = 0;
  for (std::size_t i = 0; i < s.scales.size(); ++i)
  {
    for (int f = 0; f < FilterFamilyCount; ++f)
    {
      const auto family = static_cast<FilterFamily>(f);
      r[i].first[static_cast<std::size_t>(f)] = s.enabled(family) ? next : -1;
      next += s.enabled(family) ? familyComponents(family) : 0;
    }
  }
  return r;
}

// DoG's inner Gaussian G(0.66 s) over the output extent, into the DoG output (stage A subtracts);
// z, y and x are fused per slice.
struct InnerGaussian
{
  const float* input;
  const Extent& data;
  const Extent& whole;
  const Extent& out;
  const ScaleKernels& k;
  Extent reach; // out grown by the kernel radius
  float* dog;

  struct Scratch
  {
    Plane z, y;
    std::vector<const float*> taps;
    std::vector<float> pad;
  };

  void operator()(int kk, Scratch& t) const
  {
    const int nx = reach.dim(0);
    float* z = t.z.of(static_cast<std::size_t>(nx) * reach.dim(1));
    float* y = t.y.of(static_cast<std::size_t>(nx) * out.dim(1));
    float* zs[1] = { z };
    float* ys[1] = { y };
    convolvePlaneZ(input, data, whole, { &k.k[2][0] }, kk, reach.lo(0), reach.hi(0), reach.lo(1), reach.hi(1), zs,
      static_cast<std::size_t>(nx), t.taps);
    convolvePlaneY(z, static_cast<std::size_t>(nx), reach.lo(1), reach.hi(1), whole.lo(1), whole.hi(1), { &k.k[1][0] },
      nx, out.lo(1), out.hi(1), ys, static_cast<std::size_t>(nx), t.taps);
    for (int j = out.lo(1); j <= out.hi(1); ++j)
    {
      float* target[1] = { dog + out.index(out.lo(0), j, kk) };
      convolveLineX(y + static_cast<std::size_t>(j - out.lo(1)) * nx, reach.lo(0), nx, whole.lo(0), whole.hi(0),
        { &k.k[0][0] }, target, out.lo(0), out.hi(0), t.pad);
    }
  }
};

// Stage A: G and the derivatives at sigma, z, y and x fused per slice of R2; the x pass is fused
// with every per-voxel feature and with the structure tensor's products (kept over R2 for its
// outer smoothing).
struct DerivativeFeatures
{
  const FilterBankSettings& s;
  const float* input;
  const Extent& data;
  const Extent& whole;
  const ScaleKernels& k;
  const ScaleRegions& regions;
  const OutputIndex& index;
  const std::vector<float*>& outputs;
  float* const* products; // six volumes over R2 (xx, xy, xz, yy, yz, zz), or null

  std::array<bool, LineCount> need;
  bool ySource[6];
  PassKernels zKernels;
  std::vector<int> zOrders;   // z order of each z plane
  PassKernels yKernels[3];    // per z order c: the y orders its sources need
  std::vector<int> yTargets[3];
  PassKernels xKernels[6];
  std::vector<int> xLines[6];

  DerivativeFeatures(const FilterBankSettings& settings, const float* in, const Extent& d, const Extent& w,
    const ScaleKernels& kernels, const ScaleRegions& r, const OutputIndex& i, const std::vector<float*>& o,
    float* const* p)
    : s(settings)
    , input(in)
    , data(d)
    , whole(w)
    , k(kernels)
    , regions(r)
    , index(i)
    , outputs(o)
    , products(p)
  {
    need = linesNeeded(s);
    for (int y = 0; y < 6; ++y)
    {
      ySource[y] = sourceNeeded(YSources[y], need);
    }
    for (int c = 0; c < 3; ++c)
    {
      for (int y = 0; y < 6; ++y)
      {
        if (ySource[y] && YSources[y].c == c)
        {
          yKernels[c].push_back(&k.k[1][static_cast<std::size_t>(YSources[y].b)]);
          yTargets[c].push_back(y);
        }
      }
      if (!yKernels[c].empty())
      {
        zKernels.push_back(&k.k[2][static_cast<std::size_t>(c)]);
        zOrders.push_back(c);
      }
    }
    for (int y = 0; y < 6; ++y)
    {
      for (int a = 0; a < 3 && ySource[y]; ++a)
      {
        const int line = YSources[y].lines[a];
        if (line >= 0 && need[static_cast<std::size_t>(line)])
        {
          xKernels[y].push_back(&k.k[0][static_cast<std::size_t>(a)]);
          xLines[y].push_back(line);
        }
      }
    }
  }

  float* out(FilterFamily f, int component) const
  {
    const int i = index.first[static_cast<std::size_t>(f)];
    return i < 0 ? nullptr : outputs[static_cast<std::size_t>(i + component)];
  }

  struct Scratch
  {
    Plane z[3], y[6];
    std::vector<float> lines[LineCount];
    std::vector<const float*> taps;
    std::vector<float> pad;
  };

  void operator()(int kk, Scratch& t) const
  {
    const Extent& r1 = regions.r1;
    const Extent& r2 = regions.r2;
    const Extent& o = regions.out;
    const int nx = r1.dim(0);
    const std::size_t stride = static_cast<std::size_t>(nx);
    // z: the planes of every z order some source needs, over (R1x, R1y)
    float* zPlanes[3] = { nullptr, nullptr, nullptr };
    float* zTargets[3] = { nullptr, nullptr, nullptr };
    for (std::size_t q = 0; q < zOrders.size(); ++q)
    {
      zPlanes[zOrders[q]] = zTargets[q] = t.z[q].of(stride * r1.dim(1));
    }
    convolvePlaneZ(input, data, whole, zKernels, kk, r1.lo(0), r1.hi(0), r1.lo(1), r1.hi(1), zTargets, stride, t.taps);
    // y: each source plane over (R1x, R2y)
    float* yPlanes[6] = { nullptr, nullptr, nullptr, nullptr, nullptr, nullptr };
    for (int c = 0; c < 3; ++c)
    {
      if (yKernels[c].empty())
      {
        continue;
      }
      float* targets[3] = { nullptr, nullptr, nullptr };
      for (std::size_t q = 0; q < yTargets[c].size(); ++q)
      {
        const int y = yTargets[c][q];
        yPlanes[y] = targets[q] = t.y[y].of(stride * r2.dim(1));
      }
      convolvePlaneY(zPlanes[c], stride, r1.lo(1), r1.hi(1), whole.lo(1), whole.hi(1), yKernels[c], nx, r2.lo(1),
        r2.hi(1), targets, stride, t.taps);
    }
    // x, line by line, with the per-voxel features
    const int n = r2.dim(0);
    for (int l = 0; l < LineCount; ++l)
    {
      if (need[static_cast<std::size_t>(l)])
      {
        t.lines[l].resize(static_cast<std::size_t>(n));
      }
    }
    auto L = [&](int l) { return t.lines[l].data(); };
    const bool inSlice = kk >= o.lo(2) && kk <= o.hi(2);
    float* gOut = out(FilterFamily::GaussianSmoothing, 0);
    float* dogOut = out(FilterFamily::DifferenceOfGaussians, 0);
    float* logOut = out(FilterFamily::LaplacianOfGaussian, 0);
    float* gmOut = out(FilterFamily::GradientMagnitude, 0);
    float* hessian = out(FilterFamily::HessianEigenvalues, 0);
    const int offset = o.lo(0) - r2.lo(0);
    const int m = o.dim(0);
    for (int j = r2.lo(1); j <= r2.hi(1); ++j)
    {
      for (int y = 0; y < 6; ++y)
      {
        if (xKernels[y].empty())
        {
          continue;
        }
        float* target[3] = { nullptr, nullptr, nullptr };
        for (std::size_t q = 0; q < xLines[y].size(); ++q)
        {
          target[q] = L(xLines[y][q]);
        }
        convolveLineX(yPlanes[y] + static_cast<std::size_t>(j - r2.lo(1)) * stride, r1.lo(0), nx, whole.lo(0),
          whole.hi(0), xKernels[y], target, r2.lo(0), r2.hi(0), t.pad);
      }
      if (products)
      {
        const std::size_t at = r2.index(r2.lo(0), j, kk);
        const float* dx = L(LineDx);
        const float* dy = L(LineDy);
        const float* dz = L(LineDz);
        float* __restrict pxx = products[0] + at;
        float* __restrict pxy = products[1] + at;
        float* __restrict pxz = products[2] + at;
        float* __restrict pyy = products[3] + at;
        float* __restrict pyz = products[4] + at;
        float* __restrict pzz = products[5] + at;
#pragma omp simd
        for (int x = 0; x < n; ++x)
        {
          pxx[x] = dx[x] * dx[x];
          pxy[x] = dx[x] * dy[x];
          pxz[x] = dx[x] * dz[x];
          pyy[x] = dy[x] * dy[x];
          pyz[x] = dy[x] * dz[x];
          pzz[x] = dz[x] * dz[x];
        }
      }
      if (!inSlice || j < o.lo(1) || j > o.hi(1))
      {
        continue; // a ghost line: only the tensor's products are needed there
      }
      const std::size_t at = o.index(o.lo(0), j, kk);
      if (gOut)
      {
        std::copy(L(LineG) + offset, L(LineG) + offset + m, gOut + at);
      }
      if (dogOut)
      {
        const float* g = L(LineG) + offset;
        float* d = dogOut + at;
        for (int x = 0; x < m; ++x)
        {
          d[x] = g[x] - d[x];
        }
      }
      if (logOut)
      {
        const float* xx = L(LineDxx) + offset;
        const float* yy = L(LineDyy) + offset;
        const float* zz = L(LineDzz) + offset;
        float* d = logOut + at;
        // scipy's gaussian_laplace adds the axes in array order (z, y, x), in float
        for (int x = 0; x < m; ++x)
        {
          d[x] = (zz[x] + yy[x]) + xx[x];
        }
      }
      if (gmOut)
      {
        const float* gx = L(LineDx) + offset;
        const float* gy = L(LineDy) + offset;
        const float* gz = L(LineDz) + offset;
        float* d = gmOut + at;
        for (int x = 0; x < m; ++x)
        {
          d[x] = std::sqrt((gz[x] * gz[x] + gy[x] * gy[x]) + gx[x] * gx[x]);
        }
      }
      if (hessian)
      {
        const int first = index.first[static_cast<std::size_t>(FilterFamily::HessianEigenvalues)];
        symmetricEigenvaluesOfLine(L(LineDxx) + offset, L(LineDyy) + offset, L(LineDzz) + offset, L(LineDxy) + offset,
          L(LineDxz) + offset, L(LineDyz) + offset, m, outputs[static_cast<std::size_t>(first)] + at,
          outputs[static_cast<std::size_t>(first + 1)] + at, outputs[static_cast<std::size_t>(first + 2)] + at);
      }
    }
  }
};

// The structure tensor: its six products smoothed at 2 sigma, z, y and x fused per output slice
// with the eigenvalues.
struct StructureTensor
{
  const Extent& whole;
  const ScaleKernels& k; // at 2 sigma
  const ScaleRegions& regions;
  float* const* products; // over R2
  float* eigen[3];

  struct Scratch
  {
    Plane z[6], y[6];
    std::vector<float> smoothed;
    std::vector<const float*> taps;
    std::vector<float> pad;
  };

  void operator()(int kk, Scratch& t) const
  {
    const Extent& r2 = regions.r2;
    const Extent& o = regions.out;
    const int nx = r2.dim(0);
    const std::size_t stride = static_cast<std::size_t>(nx);
    const int m = o.dim(0);
    t.smoothed.resize(static_cast<std::size_t>(6 * m));
    float* y[6];
    for (int p = 0; p < 6; ++p)
    {
      float* z[1] = { t.z[p].of(stride * r2.dim(1)) };
      convolvePlaneZ(products[p], r2, whole, { &k.k[2][0] }, kk, r2.lo(0), r2.hi(0), r2.lo(1), r2.hi(1), z, stride,
        t.taps);
      y[p] = t.y[p].of(stride * o.dim(1));
      float* ys[1] = { y[p] };
      convolvePlaneY(z[0], stride, r2.lo(1), r2.hi(1), whole.lo(1), whole.hi(1), { &k.k[1][0] }, nx, o.lo(1), o.hi(1),
        ys, stride, t.taps);
    }
    float* s = t.smoothed.data();
    for (int j = o.lo(1); j <= o.hi(1); ++j)
    {
      for (int p = 0; p < 6; ++p)
      {
        float* target[1] = { s + static_cast<std::size_t>(p * m) };
        convolveLineX(y[p] + static_cast<std::size_t>(j - o.lo(1)) * stride, r2.lo(0), nx, whole.lo(0), whole.hi(0),
          { &k.k[0][0] }, target, o.lo(0), o.hi(0), t.pad);
      }
      const std::size_t at = o.index(o.lo(0), j, kk);
      // products in the order xx, xy, xz, yy, yz, zz
      symmetricEigenvaluesOfLine(s, s + 3 * m, s + 5 * m, s + m, s + 2 * m, s + 4 * m, m, eigen[0] + at, eigen[1] + at,
        eigen[2] + at);
    }
  }
};

// Taps (per voxel and kernel) of each stage of one scale, for progress.
struct ScaleCost
{
  double inner = 0.0, derivatives = 0.0, tensor = 0.0;
  double total() const { return inner + derivatives + tensor; }
};

ScaleCost scaleCost(double sigma, const FilterBankSettings& s, const Extent& whole, const Extent& out)
{
  ScaleCost c;
  const ScaleKernels k = kernelsAt(sigma, 1.0, 0, s, whole);
  const ScaleRegions r = regionsAt(k, outerRadius(sigma, s, whole), whole, out);
  c.derivatives = passCost(k.radius, 2, r.zFiltered().count(), 3) + passCost(k.radius, 1, r.yFiltered().count(), 6) +
    passCost(k.radius, 0, r.r2.count(), 10);
  if (s.enabled(FilterFamily::DifferenceOfGaussians))
  {
    const ScaleKernels d = kernelsAt(sigma, DoGInnerRatio, 0, s, whole);
    c.inner = passCost(d.radius, 2, out.count(), 1) + passCost(d.radius, 1, out.count(), 1) +
      passCost(d.radius, 0, out.count(), 1);
  }
  if (s.enabled(FilterFamily::StructureTensorEigenvalues))
  {
    const ScaleKernels t = kernelsAt(sigma, StructureTensorOuterRatio, 0, s, whole);
    c.tensor = passCost(t.radius, 2, r.r2.count(), 6) + passCost(t.radius, 1, r.r2.count(), 6) +
      passCost(t.radius, 0, out.count(), 6);
  }
  return c;
}

// The largest R2 any scale needs (the tensor's product volumes), 0 without the tensor.
std::size_t productVoxels(const FilterBankSettings& s, const Extent& whole, const Extent& out)
{
  std::size_t most = 0;
  if (s.enabled(FilterFamily::StructureTensorEigenvalues))
  {
    for (double sigma : s.scales)
    {
      const ScaleKernels k = kernelsAt(sigma, 1.0, 0, s, whole);
      most = std::max(most, regionsAt(k, outerRadius(sigma, s, whole), whole, out).r2.count());
    }
  }
  return most;
}

// Range scaling (header: Range). Inputs whose largest magnitude is within 2^+-40 are filtered as
// they are: the largest intermediate, the tensor's products, is then below about 2^90 (gradients
// reach about twice the input at sigma 0.7) and the largest product above 2^-82, both far from
// float's 2^128 and 2^-126.
constexpr int RangeScalingExponent = 40;

float largestMagnitude(const float* input, const Extent& data, const Extent& region)
{
  float most = 0.0f;
#pragma omp parallel for reduction(max : most) schedule(static)
  for (int k = region.lo(2); k <= region.hi(2); ++k)
  {
    for (int j = region.lo(1); j <= region.hi(1); ++j)
    {
      const float* line = input + data.index(region.lo(0), j, k);
      for (int i = 0; i < region.dim(0); ++i)
      {
        most = std::max(most, std::fabs(line[i]));
      }
    }
  }
  return most;
}

// The input over `region`, times 2^-exponent (exact: a power of two).
std::vector<float> scaledCopy(const float* input, const Extent& data, const Extent& region, int exponent)
{
  std::vector<float> copy(region.count());
#pragma omp parallel for schedule(static)
  for (int k = region.lo(2); k <= region.hi(2); ++k)
  {
    for (int j = region.lo(1); j <= region.hi(1); ++j)
    {
      const float* from = input + data.index(region.lo(0), j, k);
      float* to = copy.data() + region.index(region.lo(0), j, k);
      for (int i = 0; i < region.dim(0); ++i)
      {
        to[i] = std::ldexp(from[i], -exponent);
      }
    }
  }
  return copy;
}

// The features of an input scaled by 2^-exponent, scaled back: by 2^exponent, the structure
// tensor's (quadratic in the input) by 2^(2 exponent). Throws InputError naming the features that
// float cannot hold, with the factor that would bring them into range.
void restoreRange(const FilterBankSettings& s, const std::vector<float*>& outputs, std::size_t count, int exponent,
  double inputMagnitude)
{
  const std::vector<std::string> names = featureNames(s);
  std::vector<int> degree(names.size(), 1);
  const std::vector<OutputIndex> index = outputIndices(s);
  const auto tensor = static_cast<std::size_t>(FilterFamily::StructureTensorEigenvalues);
  for (const OutputIndex& scale : index)
  {
    for (int c = 0; scale.first[tensor] >= 0 && c < 3; ++c)
    {
      degree[static_cast<std::size_t>(scale.first[tensor] + c)] = 2;
    }
  }
  std::vector<double> peak(names.size(), 0.0);
  const int n = static_cast<int>(names.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (int f = 0; f < n; ++f)
  {
    float* a = outputs[static_cast<std::size_t>(f)];
    const int e = degree[static_cast<std::size_t>(f)] * exponent;
    float most = 0.0f;
    for (std::size_t i = 0; i < count; ++i)
    {
      most = std::max(most, std::fabs(a[i]));
      a[i] = std::ldexp(a[i], e);
    }
    peak[static_cast<std::size_t>(f)] = std::ldexp(static_cast<double>(most), e);
  }
  std::size_t worst = names.size(), beyond = 0;
  bool onlyTensor = true;
  double factor = 1.0;
  for (std::size_t f = 0; f < names.size(); ++f)
  {
    if (peak[f] > largestFloat())
    {
      ++beyond;
      onlyTensor = onlyTensor && degree[f] == 2;
      factor = std::min(factor, remedyFactor(peak[f], degree[f]));
      worst = worst == names.size() || peak[f] > peak[worst] ? f : worst;
    }
  }
  if (beyond == 0)
  {
    return;
  }
  std::ostringstream msg;
  msg << names[worst] << (beyond > 1 ? " (and " + std::to_string(beyond - 1) + " more feature arrays)" : std::string())
      << " reaches " << formatMagnitude(peak[worst]) << " on this input, beyond the largest float ("
      << formatMagnitude(largestFloat()) << ") a feature array holds: the Scalars reach " << formatMagnitude(inputMagnitude)
      << (onlyTensor ? ", and the structure tensor grows as their square. Turn off StructureTensorEigenvalues, or multiply"
                     : ". Multiply")
      << " the Scalars by " << formatFactor(factor) << " or less first (e.g. with the Calculator).";
  throw InputError(msg.str());
}

// Per-thread planes of the largest (R1x, R1y) any scale needs.
std::size_t planeVoxels(const FilterBankSettings& s, const Extent& whole, const Extent& out)
{
  std::size_t most = 0;
  for (double sigma : s.scales)
  {
    const ScaleKernels k = kernelsAt(sigma, 1.0, 0, s, whole);
    const Extent r1 = regionsAt(k, outerRadius(sigma, s, whole), whole, out).r1;
    most = std::max(most, static_cast<std::size_t>(r1.dim(0)) * static_cast<std::size_t>(r1.dim(1)));
  }
  return most;
}
} // namespace

const char* familyArrayName(FilterFamily family)
{
  switch (family)
  {
    case FilterFamily::GaussianSmoothing: return "Gaussian";
    case FilterFamily::LaplacianOfGaussian: return "LaplacianOfGaussian";
    case FilterFamily::GradientMagnitude: return "GradientMagnitude";
    case FilterFamily::DifferenceOfGaussians: return "DifferenceOfGaussians";
    case FilterFamily::StructureTensorEigenvalues: return "StructureTensorEigenvalues";
    case FilterFamily::HessianEigenvalues: return "HessianEigenvalues";
  }
  return "";
}

int familyComponents(FilterFamily family)
{
  return family == FilterFamily::StructureTensorEigenvalues || family == FilterFamily::HessianEigenvalues ? 3 : 1;
}

std::array<double, 3> axisScalesForSpacing(const std::array<double, 3>& spacing)
{
  for (std::size_t a = 0; a < 3; ++a)
  {
    if (!(std::isfinite(spacing[a]) && spacing[a] > 0.0))
    {
      std::ostringstream msg;
      msg << "ScaleUnits Smallest Spacing needs a positive spacing on every axis, and this volume's spacing is "
          << spacing[0] << " " << spacing[1] << " " << spacing[2] << " (" << AxisNames[a] << ": " << spacing[a]
          << "). Give the image its real spacing where it is read or made, or use ScaleUnits Voxels (scales in voxels; "
             "the spacing is not used).";
      throw InputError(msg.str());
    }
  }
  const double smallest = std::min({ spacing[0], spacing[1], spacing[2] });
  std::array<double, 3> f{ { 1.0, 1.0, 1.0 } };
  for (std::size_t a = 0; a < 3; ++a)
  {
    f[a] = smallest / spacing[a];
  }
  return f;
}

std::string formatScale(double sigma)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.3f", sigma);
  std::string s = buffer;
  if (s.find('.') != std::string::npos)
  {
    while (!s.empty() && s.back() == '0')
    {
      s.pop_back();
    }
    if (!s.empty() && s.back() == '.')
    {
      s.pop_back();
    }
  }
  return s;
}

std::vector<std::string> featureNames(const FilterBankSettings& settings)
{
  std::vector<std::string> names;
  for (double sigma : settings.scales)
  {
    const std::string scale = formatScale(sigma);
    for (int f = 0; f < FilterFamilyCount; ++f)
    {
      const auto family = static_cast<FilterFamily>(f);
      if (!settings.enabled(family))
      {
        continue;
      }
      const std::string base = std::string("FB_") + familyArrayName(family) + "_" + scale;
      if (familyComponents(family) == 1)
      {
        names.push_back(base);
      }
      else
      {
        for (int c = 0; c < familyComponents(family); ++c)
        {
          names.push_back(base + "_" + std::to_string(c));
        }
      }
    }
  }
  return names;
}

void validateFilterBank(const FilterBankSettings& s, const Extent& whole)
{
  if (whole.empty())
  {
    throw InputError("Filter Bank Features needs a non-empty volume.");
  }
  if (s.scales.empty())
  {
    throw InputError("Filter Bank Features needs at least one scale (Scales is empty; the default is 0.7 1 1.6 3.5 5).");
  }
  bool any = false;
  for (bool f : s.families)
  {
    any = any || f;
  }
  if (!any)
  {
    throw InputError("Filter Bank Features has every feature family turned off: turn on at least one of "
                     "GaussianSmoothing, LaplacianOfGaussian, GradientMagnitude, DifferenceOfGaussians, "
                     "StructureTensorEigenvalues, HessianEigenvalues.");
  }
  for (std::size_t a = 0; a < 3; ++a)
  {
    if (!(s.axisScale[a] > 0.0 && s.axisScale[a] <= 1.0))
    {
      throw InputError("internal: axis scale factors must be in (0, 1]");
    }
  }
  const bool derivatives = s.enabled(FilterFamily::LaplacianOfGaussian) || s.enabled(FilterFamily::GradientMagnitude) ||
    s.enabled(FilterFamily::StructureTensorEigenvalues) || s.enabled(FilterFamily::HessianEigenvalues);
  const double minimum = derivatives ? MinimumDerivativeScale : MinimumSmoothingScale;
  // the largest scale some axis of more than one voxel takes whole: int(4 sigma + 0.5) <= n
  double largest = 0.0;
  int widestAxis = -1;
  for (int a = 0; a < 3; ++a)
  {
    if (whole.dim(a) > 1)
    {
      const double bound = (whole.dim(a) + 0.5) / GaussianKernel::Truncate / s.axisScale[static_cast<std::size_t>(a)];
      if (bound > largest)
      {
        largest = bound;
        widestAxis = a;
      }
    }
  }
  std::map<std::string, double> formatted;
  for (std::size_t i = 0; i < s.scales.size(); ++i)
  {
    const double sigma = s.scales[i];
    std::ostringstream msg;
    if (!std::isfinite(sigma) || !(sigma > 0.0))
    {
      msg << "Scale " << sigma << " (entry " << i + 1 << " of Scales) is not a positive number: scales are Gaussian "
          << "standard deviations in voxels, e.g. 0.7 1 1.6 3.5 5.";
      throw InputError(msg.str());
    }
    if (sigma < minimum)
    {
      msg << "Scale " << sigma << " is below " << minimum << ", the smallest scale ";
      if (derivatives)
      {
        msg << "of the derivative families (LaplacianOfGaussian, GradientMagnitude, StructureTensorEigenvalues, "
               "HessianEigenvalues): below it the sampled derivative kernels are inaccurate (ilastik's limit too). "
               "Use scales of at least 0.7, or keep only GaussianSmoothing and DifferenceOfGaussians for scales down "
               "to 0.3.";
      }
      else
      {
        msg << "at which a sampled Gaussian still smooths (ilastik's limit). Use scales of at least 0.3.";
      }
      throw InputError(msg.str());
    }
    // a scale too large for every axis would filter none (an axis shorter than a scale's
    // Gaussian is filtered per slice at that scale: thinAxis)
    if (widestAxis >= 0 && thinAxis(s, whole, widestAxis, sigma))
    {
      const std::string below = formatScale(std::floor(largest * 1000.0) / 1000.0);
      msg << "Scale " << sigma << " is too large for this volume: its Gaussian reaches "
          << GaussianKernel::radiusFor(sigma * s.axisScale[static_cast<std::size_t>(widestAxis)]) << " voxels (4 sigma) along "
          << AxisNames[widestAxis] << ", which has only " << whole.dim(widestAxis)
          << ", and further along the other axes, so it would filter none. ";
      if (largest > minimum)
      {
        msg << "Scales below " << below << " fit " << AxisNames[widestAxis] << ".";
      }
      else
      {
        msg << "No scale of the derivative families (" << MinimumDerivativeScale << " at least) fits "
            << AxisNames[widestAxis] << ": keep only GaussianSmoothing and DifferenceOfGaussians, with scales from "
            << MinimumSmoothingScale << " to below " << below << ".";
      }
      throw InputError(msg.str());
    }
    const auto seen = formatted.emplace(formatScale(sigma), sigma);
    if (!seen.second)
    {
      msg << "Scales " << seen.first->second << " and " << sigma << " are the same scale (" << seen.first->first
          << ") as array names show it: give each scale once, differing in the first 3 decimals.";
      throw InputError(msg.str());
    }
  }
}

std::string thinAxesNote(const FilterBankSettings& s, const Extent& whole)
{
  std::ostringstream note;
  for (int a = 0; a < 3; ++a)
  {
    std::vector<std::string> thin;
    for (double sigma : s.scales)
    {
      if (std::isfinite(sigma) && sigma > 0.0 && thinAxis(s, whole, a, sigma))
      {
        thin.push_back(formatScale(sigma));
      }
    }
    if (thin.empty())
    {
      continue;
    }
    std::string list;
    for (std::size_t i = 0; i < thin.size(); ++i)
    {
      list += (i == 0 ? "" : (i + 1 == thin.size() ? " and " : ", ")) + thin[i];
    }
    note << (note.tellp() > 0 ? " " : "") << (thin.size() == 1 ? "At scale " : "At scales ") << list
         << " the Gaussian (4 sigma) reaches further than " << AxisNames[a] << " has voxels (" << whole.dim(a)
         << "): across " << AxisNames[a] << (thin.size() == 1 ? " that scale's" : " those scales'")
         << " features are computed per slice (2D), as ilastik does for volumes too thin for a scale.";
  }
  return note.str();
}

std::array<int, 3> ghostLayers(const FilterBankSettings& s, const Extent& whole)
{
  std::array<int, 3> g{ { 0, 0, 0 } };
  for (double sigma : s.scales)
  {
    if (!std::isfinite(sigma) || !(sigma > 0.0))
    {
      continue;
    }
    const std::array<int, 3> outer = outerRadius(sigma, s, whole);
    for (int a = 0; a < 3; ++a)
    {
      const int r = radiusOnAxis(sigma, 1.0, s, whole, a) + outer[static_cast<std::size_t>(a)];
      g[static_cast<std::size_t>(a)] = std::max(g[static_cast<std::size_t>(a)], std::min(r, 1 << 20));
    }
  }
  return g;
}

bool needsRangeScaling(double largestMagnitude)
{
  return largestMagnitude > std::ldexp(1.0, RangeScalingExponent) ||
    (largestMagnitude > 0.0 && largestMagnitude < std::ldexp(1.0, -RangeScalingExponent));
}

FilterBankMemory estimateFilterBankMemory(
  const FilterBankSettings& s, const Extent& whole, const Extent& out, bool rangeScaling)
{
  FilterBankMemory m;
  m.outputs = featureNames(s).size() * out.count() * sizeof(float);
  // the tensor's six product volumes, and per thread up to 9 planes (stage A: 3 z, 6 y; the
  // tensor: 6 z and 6 y of R2's plane, no larger) and the line buffers
  const std::size_t planes = 12 * planeVoxels(s, whole, out);
  const std::array<int, 3> g = ghostLayers(s, whole);
  const std::size_t line = static_cast<std::size_t>(out.dim(0) + 2 * g[0] + 8);
  m.work = (6 * productVoxels(s, whole, out) +
             static_cast<std::size_t>(maxThreads()) * (planes + (LineCount + 8) * line)) * sizeof(float);
  if (rangeScaling)
  {
    m.work += grow(out, g, whole).count() * sizeof(float); // the scaled copy of what is read
  }
  return m;
}

void computeFilterBank(const FilterBankSettings& settings, const float* input, const Extent& dataExtent,
  const Extent& wholeExtent, const Extent& outExtent, const std::vector<float*>& outputs,
  const ProgressRange& progress)
{
  validateFilterBank(settings, wholeExtent);
  const auto names = featureNames(settings);
  if (outputs.size() != names.size())
  {
    throw InputError("internal: one output array per filter-bank feature is needed (" + std::to_string(names.size()) +
      ", got " + std::to_string(outputs.size()) + ")");
  }
  for (float* o : outputs)
  {
    if (!o)
    {
      throw InputError("internal: a filter-bank output array is missing");
    }
  }
  if (outExtent.empty())
  {
    return;
  }
  const Extent needed = grow(outExtent, ghostLayers(settings, wholeExtent), wholeExtent);
  if (!wholeExtent.contains(outExtent) || !dataExtent.contains(needed) || !input)
  {
    throw InputError("internal: the input block must cover the output extent plus the filter bank's ghost layers "
                     "inside the whole extent");
  }
  // range (header: Range): a scaled copy of what is read when the input block is far from 1
  // (decided on the whole block, as the caller's memory estimate sees it)
  const float largest = largestMagnitude(input, dataExtent, dataExtent);
  const bool rescale = needsRangeScaling(largest);
  const int exponent = rescale ? std::ilogb(largest) : 0;
  std::vector<float> scaled;
  const float* values = input;
  Extent valuesExtent = dataExtent;
  if (rescale)
  {
    scaled = scaledCopy(input, dataExtent, needed, exponent);
    values = scaled.data();
    valuesExtent = needed;
  }
  double total = 0.0;
  for (double sigma : settings.scales)
  {
    total += scaleCost(sigma, settings, wholeExtent, outExtent).total();
  }
  PassProgress passes(progress, total);
  const bool tensor = settings.enabled(FilterFamily::StructureTensorEigenvalues);
  // uninitialised (each scale writes its products over R2 before smoothing reads them) and on
  // huge pages: zero-filling and faulting in these volumes cost more than the products
  std::vector<std::unique_ptr<float, FreeMemory>> productVolumes;
  float* products[6] = { nullptr, nullptr, nullptr, nullptr, nullptr, nullptr };
  for (int p = 0; p < (tensor ? 6 : 0); ++p)
  {
    productVolumes.emplace_back(
      static_cast<float*>(allocateOnHugePages(productVoxels(settings, wholeExtent, outExtent) * sizeof(float))));
    products[p] = productVolumes.back().get();
  }
  const std::vector<OutputIndex> index = outputIndices(settings);
  progress.checkpoint();
  for (std::size_t i = 0; i < settings.scales.size(); ++i)
  {
    const double sigma = settings.scales[i];
    const ScaleCost cost = scaleCost(sigma, settings, wholeExtent, outExtent);
    if (settings.enabled(FilterFamily::DifferenceOfGaussians))
    {
      const ScaleKernels inner = kernelsAt(sigma, DoGInnerRatio, 0, settings, wholeExtent);
      const InnerGaussian stage{ values, valuesExtent, wholeExtent, outExtent, inner,
        grow(outExtent, inner.radius, wholeExtent),
        outputs[static_cast<std::size_t>(index[i].first[static_cast<std::size_t>(FilterFamily::DifferenceOfGaussians)])] };
      forSlices(outExtent.lo(2), outExtent.hi(2), cost.inner / outExtent.dim(2), passes, stage);
    }
    const ScaleKernels k = kernelsAt(sigma, 1.0, 2, settings, wholeExtent);
    const ScaleRegions regions = regionsAt(k, outerRadius(sigma, settings, wholeExtent), wholeExtent, outExtent);
    const DerivativeFeatures stage(settings, values, valuesExtent, wholeExtent, k, regions, index[i], outputs,
      tensor ? products : nullptr);
    forSlices(regions.r2.lo(2), regions.r2.hi(2), cost.derivatives / regions.r2.dim(2), passes, stage);
    if (tensor)
    {
      const ScaleKernels outer = kernelsAt(sigma, StructureTensorOuterRatio, 0, settings, wholeExtent);
      const int first = index[i].first[static_cast<std::size_t>(FilterFamily::StructureTensorEigenvalues)];
      const StructureTensor smoothing{ wholeExtent, outer, regions, products,
        { outputs[static_cast<std::size_t>(first)], outputs[static_cast<std::size_t>(first + 1)],
          outputs[static_cast<std::size_t>(first + 2)] } };
      forSlices(outExtent.lo(2), outExtent.hi(2), cost.tensor / outExtent.dim(2), passes, smoothing);
    }
  }
  if (rescale)
  {
    restoreRange(settings, outputs, outExtent.count(), exponent, largest);
  }
}

} // namespace features
} // namespace sparsevr
