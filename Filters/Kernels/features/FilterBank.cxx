#include "features/FilterBank.h"

#include "common/Errors.h"
#include "common/Parallel.h"
#include "features/GaussianKernel.h"
#include "features/SeparableConvolution.h"
#include "features/SymmetricEigenvalues.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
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

// Work volumes: z-filtered at 0..2 (by z order), y-filtered at 3..8 (by YSources index); the
// structure tensor's products at ProductSlots, its z-smoothed products at 3..8 and its
// y-smoothed ones at ProductSlots again. DoG's inner Gaussian uses 0 and 1 first.
constexpr int SlotCount = 12;
const int ProductSlots[6] = { 0, 1, 2, 9, 10, 11 };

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

std::array<bool, SlotCount> slotsUsed(const FilterBankSettings& s)
{
  std::array<bool, SlotCount> used{};
  const auto need = linesNeeded(s);
  for (int y = 0; y < 6; ++y)
  {
    if (sourceNeeded(YSources[y], need))
    {
      used[static_cast<std::size_t>(YSources[y].c)] = true;
      used[static_cast<std::size_t>(3 + y)] = true;
    }
  }
  if (s.enabled(FilterFamily::DifferenceOfGaussians))
  {
    used[0] = used[1] = true;
  }
  if (s.enabled(FilterFamily::StructureTensorEigenvalues))
  {
    for (int p : ProductSlots)
    {
      used[static_cast<std::size_t>(p)] = true;
    }
    for (int i = 3; i < 9; ++i)
    {
      used[static_cast<std::size_t>(i)] = true;
    }
  }
  return used;
}

bool trivialAxis(const FilterBankSettings& s, const Extent& whole, int axis, double sigmaOnAxis)
{
  // a one-voxel axis is not filtered (2D features); with scales in units of the smallest
  // spacing, neither is a coarser axis on which the kernel would be narrower than 0.7 voxels
  return whole.dim(axis) <= 1 || (s.axisScale[static_cast<std::size_t>(axis)] < 1.0 && sigmaOnAxis < MinimumDerivativeScale);
}

// Kernels of orders 0..maxOrder at sigma along each axis ([axis][order]).
struct ScaleKernels
{
  std::array<std::array<GaussianKernel, 3>, 3> k;
  std::array<int, 3> radius{ { 0, 0, 0 } };
};

ScaleKernels kernelsAt(double sigma, int maxOrder, const FilterBankSettings& s, const Extent& whole)
{
  ScaleKernels r;
  for (int a = 0; a < 3; ++a)
  {
    const double f = s.axisScale[static_cast<std::size_t>(a)];
    const double sa = sigma * f;
    const bool trivial = trivialAxis(s, whole, a, sa);
    for (int o = 0; o <= maxOrder; ++o)
    {
      r.k[static_cast<std::size_t>(a)][static_cast<std::size_t>(o)] = GaussianKernel(sa, o, f, trivial);
    }
    r.radius[static_cast<std::size_t>(a)] = r.k[static_cast<std::size_t>(a)][0].radius();
  }
  return r;
}

int radiusOnAxis(double sigma, const FilterBankSettings& s, const Extent& whole, int axis)
{
  const double sa = sigma * s.axisScale[static_cast<std::size_t>(axis)];
  return trivialAxis(s, whole, axis, sa) ? 0 : GaussianKernel::radiusFor(sa);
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
      r[static_cast<std::size_t>(a)] = radiusOnAxis(StructureTensorOuterRatio * sigma, s, whole, a);
    }
  }
  return r;
}

std::size_t workVoxels(const FilterBankSettings& s, const Extent& whole, const Extent& out)
{
  std::size_t most = 0;
  for (double sigma : s.scales)
  {
    const ScaleKernels k = kernelsAt(sigma, 0, s, whole);
    const ScaleRegions r = regionsAt(k, outerRadius(sigma, s, whole), whole, out);
    most = std::max(most, r.zFiltered().count());
  }
  return most;
}

// Lazily allocated work volumes, each of the largest region any scale needs.
class WorkVolumes
{
public:
  explicit WorkVolumes(std::size_t voxels)
    : Voxels(voxels)
  {
  }
  float* operator[](int slot)
  {
    auto& v = this->Slots[static_cast<std::size_t>(slot)];
    if (v.empty())
    {
      v.resize(this->Voxels);
    }
    return v.data();
  }

private:
  std::size_t Voxels;
  std::array<std::vector<float>, SlotCount> Slots;
};

// Progress over all scales, weighted by each pass's taps.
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

double passCost(const std::array<int, 3>& radius, int axis, const Extent& region, int kernels)
{
  return static_cast<double>(region.count()) * (radius[static_cast<std::size_t>(axis)] + 1) * kernels;
}

// Writes one x line of a volume's pass: out[s] over [x0, x1] from the volume's row (j, k).
void lineOf(const float* volume, const Extent& extent, int j, int k, const Extent& whole, const PassKernels& kernels,
  float* const* out, int x0, int x1, std::vector<float>& pad)
{
  convolveLineX(volume + extent.index(extent.lo(0), j, k), extent.lo(0), extent.dim(0), whole.lo(0), whole.hi(0),
    kernels, out, x0, x1, pad);
}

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

// DoG's inner Gaussian G(0.66 s) over the output extent, into the DoG output (stage A subtracts).
void innerGaussian(double sigma, const FilterBankSettings& s, const float* input, const Extent& data,
  const Extent& whole, const Extent& out, float* dog, WorkVolumes& work, PassProgress& progress)
{
  const ScaleKernels k = kernelsAt(DoGInnerRatio * sigma, 0, s, whole);
  const Extent reach = grow(out, k.radius, whole);
  const Extent zExtent = withAxis(reach, 2, out);
  const Extent yExtent = withAxis(zExtent, 1, out);
  float* z = work[0];
  float* y = work[1];
  convolveRows(2, input, data, whole, { &k.k[2][0] }, { z }, zExtent);
  progress.done(passCost(k.radius, 2, zExtent, 1));
  convolveRows(1, z, zExtent, whole, { &k.k[1][0] }, { y }, yExtent);
  progress.done(passCost(k.radius, 1, yExtent, 1));
  const PassKernels xKernel{ &k.k[0][0] };
  const long long lines = static_cast<long long>(out.dim(1)) * out.dim(2);
#pragma omp parallel
  {
    std::vector<float> pad;
#pragma omp for schedule(dynamic, 8)
    for (long long line = 0; line < lines; ++line)
    {
      const int j = out.lo(1) + static_cast<int>(line % out.dim(1));
      const int k2 = out.lo(2) + static_cast<int>(line / out.dim(1));
      float* target[1] = { dog + out.index(out.lo(0), j, k2) };
      lineOf(y, yExtent, j, k2, whole, xKernel, target, out.lo(0), out.hi(0), pad);
    }
  }
  progress.done(passCost(k.radius, 0, out, 1));
}

// Stage A: G and the derivatives at sigma over R2, the x pass fused with every per-voxel feature
// and with the structure tensor's products.
void derivativeFeatures(const FilterBankSettings& s, const float* input, const Extent& data,
  const Extent& whole, const ScaleKernels& k, const ScaleRegions& regions, const OutputIndex& index,
  const std::vector<float*>& outputs, WorkVolumes& work, PassProgress& progress)
{
  const auto need = linesNeeded(s);
  bool ySource[6];
  for (int y = 0; y < 6; ++y)
  {
    ySource[y] = sourceNeeded(YSources[y], need);
  }
  // z pass: orders c needed by some y source
  const Extent zExtent = regions.zFiltered();
  {
    PassKernels kernels;
    std::vector<float*> dst;
    for (int c = 0; c < 3; ++c)
    {
      bool used = false;
      for (int y = 0; y < 6; ++y)
      {
        used = used || (ySource[y] && YSources[y].c == c);
      }
      if (used)
      {
        kernels.push_back(&k.k[2][static_cast<std::size_t>(c)]);
        dst.push_back(work[c]);
      }
    }
    convolveRows(2, input, data, whole, kernels, dst, zExtent);
    progress.done(passCost(k.radius, 2, zExtent, static_cast<int>(kernels.size())));
  }
  // y pass: from each z order c, the y orders b its sources need
  const Extent yExtent = regions.yFiltered();
  {
    std::vector<RowPass> passes;
    int kernelCount = 0;
    for (int c = 0; c < 3; ++c)
    {
      RowPass pass;
      for (int y = 0; y < 6; ++y)
      {
        if (ySource[y] && YSources[y].c == c)
        {
          pass.kernels.push_back(&k.k[1][static_cast<std::size_t>(YSources[y].b)]);
          pass.dst.push_back(work[3 + y]);
        }
      }
      if (!pass.kernels.empty())
      {
        pass.src = work[c];
        kernelCount += static_cast<int>(pass.kernels.size());
        passes.push_back(pass);
      }
    }
    convolveRows(1, passes, zExtent, whole, yExtent);
    progress.done(passCost(k.radius, 1, yExtent, kernelCount));
  }
  // x pass fused with the per-voxel features
  PassKernels xKernels[6];
  int xLines[6][3];
  int xCount[6];
  for (int y = 0; y < 6; ++y)
  {
    xCount[y] = 0;
    for (int a = 0; a < 3 && ySource[y]; ++a)
    {
      const int line = YSources[y].lines[a];
      if (line >= 0 && need[static_cast<std::size_t>(line)])
      {
        xKernels[y].push_back(&k.k[0][static_cast<std::size_t>(a)]);
        xLines[y][xCount[y]++] = line;
      }
    }
  }
  const Extent& r2 = regions.r2;
  const Extent& o = regions.out;
  auto out = [&](FilterFamily f, int component) -> float* {
    const int i = index.first[static_cast<std::size_t>(f)];
    return i < 0 ? nullptr : outputs[static_cast<std::size_t>(i + component)];
  };
  float* gOut = out(FilterFamily::GaussianSmoothing, 0);
  float* dogOut = out(FilterFamily::DifferenceOfGaussians, 0);
  float* logOut = out(FilterFamily::LaplacianOfGaussian, 0);
  float* gmOut = out(FilterFamily::GradientMagnitude, 0);
  float* hessian[3] = { out(FilterFamily::HessianEigenvalues, 0), out(FilterFamily::HessianEigenvalues, 1),
    out(FilterFamily::HessianEigenvalues, 2) };
  const bool tensor = s.enabled(FilterFamily::StructureTensorEigenvalues);
  float* products[6] = { nullptr, nullptr, nullptr, nullptr, nullptr, nullptr };
  if (tensor)
  {
    for (int p = 0; p < 6; ++p)
    {
      products[p] = work[ProductSlots[p]];
    }
  }
  float* ySlots[6];
  for (int y = 0; y < 6; ++y)
  {
    ySlots[y] = ySource[y] ? work[3 + y] : nullptr;
  }
  const int n = r2.dim(0);
  const int offset = o.lo(0) - r2.lo(0);
  const long long lines = static_cast<long long>(r2.dim(1)) * r2.dim(2);
#pragma omp parallel
  {
    std::vector<float> pad;
    std::vector<std::vector<float>> buffer(LineCount);
    for (int l = 0; l < LineCount; ++l)
    {
      if (need[static_cast<std::size_t>(l)])
      {
        buffer[static_cast<std::size_t>(l)].resize(static_cast<std::size_t>(n));
      }
    }
    auto L = [&](int l) { return buffer[static_cast<std::size_t>(l)].data(); };
#pragma omp for schedule(dynamic, 8)
    for (long long line = 0; line < lines; ++line)
    {
      const int j = r2.lo(1) + static_cast<int>(line % r2.dim(1));
      const int kk = r2.lo(2) + static_cast<int>(line / r2.dim(1));
      for (int y = 0; y < 6; ++y)
      {
        if (xCount[y] > 0)
        {
          float* target[3] = { nullptr, nullptr, nullptr };
          for (int t = 0; t < xCount[y]; ++t)
          {
            target[t] = L(xLines[y][t]);
          }
          lineOf(ySlots[y], yExtent, j, kk, whole, xKernels[y], target, r2.lo(0), r2.hi(0), pad);
        }
      }
      if (tensor)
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
      if (j < o.lo(1) || j > o.hi(1) || kk < o.lo(2) || kk > o.hi(2))
      {
        continue; // a ghost line: only the tensor's products are needed there
      }
      const std::size_t at = o.index(o.lo(0), j, kk);
      const int m = o.dim(0);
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
      if (hessian[0])
      {
        const float* xx = L(LineDxx) + offset;
        const float* yy = L(LineDyy) + offset;
        const float* zz = L(LineDzz) + offset;
        const float* xy = L(LineDxy) + offset;
        const float* xz = L(LineDxz) + offset;
        const float* yz = L(LineDyz) + offset;
        symmetricEigenvaluesOfLine(xx, yy, zz, xy, xz, yz, m, hessian[0] + at, hessian[1] + at, hessian[2] + at);
      }
    }
  }
  progress.done(passCost(k.radius, 0, r2, 10));
}

// The structure tensor: its products smoothed at 2 sigma (z, y, then x fused with eigenvalues).
void structureTensor(double sigma, const FilterBankSettings& s, const Extent& whole, const ScaleRegions& regions,
  const OutputIndex& index, const std::vector<float*>& outputs, WorkVolumes& work, PassProgress& progress)
{
  const ScaleKernels k = kernelsAt(StructureTensorOuterRatio * sigma, 0, s, whole);
  const Extent& r2 = regions.r2;
  const Extent& o = regions.out;
  const Extent zExtent = withAxis(r2, 2, o);
  const Extent yExtent = withAxis(zExtent, 1, o);
  std::vector<RowPass> zPasses, yPasses;
  for (int p = 0; p < 6; ++p)
  {
    zPasses.push_back(RowPass{ work[ProductSlots[p]], { &k.k[2][0] }, { work[3 + p] } });
    yPasses.push_back(RowPass{ work[3 + p], { &k.k[1][0] }, { work[ProductSlots[p]] } });
  }
  convolveRows(2, zPasses, r2, whole, zExtent);
  progress.done(passCost(k.radius, 2, zExtent, 6));
  convolveRows(1, yPasses, zExtent, whole, yExtent);
  progress.done(passCost(k.radius, 1, yExtent, 6));
  float* smoothed[6];
  for (int p = 0; p < 6; ++p)
  {
    smoothed[p] = work[ProductSlots[p]];
  }
  const int first = index.first[static_cast<std::size_t>(FilterFamily::StructureTensorEigenvalues)];
  float* eigen[3] = { outputs[static_cast<std::size_t>(first)], outputs[static_cast<std::size_t>(first + 1)],
    outputs[static_cast<std::size_t>(first + 2)] };
  const PassKernels xKernel{ &k.k[0][0] };
  const int m = o.dim(0);
  const long long lines = static_cast<long long>(o.dim(1)) * o.dim(2);
#pragma omp parallel
  {
    std::vector<float> pad;
    std::vector<float> buffer(static_cast<std::size_t>(6 * m));
#pragma omp for schedule(dynamic, 8)
    for (long long line = 0; line < lines; ++line)
    {
      const int j = o.lo(1) + static_cast<int>(line % o.dim(1));
      const int kk = o.lo(2) + static_cast<int>(line / o.dim(1));
      for (int p = 0; p < 6; ++p)
      {
        float* target[1] = { buffer.data() + static_cast<std::size_t>(p * m) };
        lineOf(smoothed[p], yExtent, j, kk, whole, xKernel, target, o.lo(0), o.hi(0), pad);
      }
      const float* t = buffer.data();
      const std::size_t at = o.index(o.lo(0), j, kk);
      // products in the order xx, xy, xz, yy, yz, zz
      symmetricEigenvaluesOfLine(t, t + 3 * m, t + 5 * m, t + m, t + 2 * m, t + 4 * m, m, eigen[0] + at, eigen[1] + at,
        eigen[2] + at);
    }
  }
  progress.done(passCost(k.radius, 0, o, 6));
}

double scaleCost(double sigma, const FilterBankSettings& s, const Extent& whole, const Extent& out)
{
  const ScaleKernels k = kernelsAt(sigma, 0, s, whole);
  const ScaleRegions r = regionsAt(k, outerRadius(sigma, s, whole), whole, out);
  double cost = passCost(k.radius, 2, r.zFiltered(), 3) + passCost(k.radius, 1, r.yFiltered(), 6) +
    passCost(k.radius, 0, r.r2, 10);
  if (s.enabled(FilterFamily::DifferenceOfGaussians))
  {
    const ScaleKernels d = kernelsAt(DoGInnerRatio * sigma, 0, s, whole);
    cost += 3.0 * passCost(d.radius, 0, out, 1);
  }
  if (s.enabled(FilterFamily::StructureTensorEigenvalues))
  {
    const ScaleKernels t = kernelsAt(StructureTensorOuterRatio * sigma, 0, s, whole);
    cost += passCost(t.radius, 2, r.r2, 6) + passCost(t.radius, 1, r.r2, 6) + passCost(t.radius, 0, out, 6);
  }
  return cost;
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
  const double smallest = std::min({ spacing[0], spacing[1], spacing[2] });
  std::array<double, 3> f{ { 1.0, 1.0, 1.0 } };
  for (std::size_t a = 0; a < 3; ++a)
  {
    f[a] = smallest > 0.0 && spacing[a] > 0.0 ? smallest / spacing[a] : 1.0;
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
  // the largest scale every axis takes: int(4 sigma + 0.5) <= n on axes of more than one voxel
  double largest = 1e300;
  int limitingAxis = -1;
  for (int a = 0; a < 3; ++a)
  {
    if (whole.dim(a) > 1)
    {
      const double f = s.axisScale[static_cast<std::size_t>(a)];
      const double bound = (whole.dim(a) + 0.5) / GaussianKernel::Truncate / f;
      if (bound < largest)
      {
        largest = bound;
        limitingAxis = a;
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
    for (int a = 0; a < 3; ++a)
    {
      if (whole.dim(a) <= 1)
      {
        continue;
      }
      const int r = radiusOnAxis(sigma, s, whole, a);
      if (r > whole.dim(a))
      {
        msg << "Scale " << sigma << " is too large for this volume: its Gaussian reaches " << r
            << " voxels (4 sigma) along " << AxisNames[a] << ", which has only " << whole.dim(a) << ". Scales below "
            << formatScale(std::floor(largest * 1000.0) / 1000.0) << " fit every axis (the limit is set by "
            << AxisNames[limitingAxis] << ", " << whole.dim(limitingAxis) << " voxels)"
            << (s.anisotropic() ? "." : "; or give the scales in units of the smallest spacing (ScaleUnits) if this "
                                         "axis is the coarse one.");
        throw InputError(msg.str());
      }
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
      const int r = radiusOnAxis(sigma, s, whole, a) + outer[static_cast<std::size_t>(a)];
      g[static_cast<std::size_t>(a)] = std::max(g[static_cast<std::size_t>(a)], std::min(r, 1 << 20));
    }
  }
  return g;
}

FilterBankMemory estimateFilterBankMemory(const FilterBankSettings& s, const Extent& whole, const Extent& out)
{
  FilterBankMemory m;
  m.outputs = featureNames(s).size() * out.count() * sizeof(float);
  const std::size_t voxels = workVoxels(s, whole, out);
  const auto used = slotsUsed(s);
  std::size_t slots = 0;
  for (bool u : used)
  {
    slots += u ? 1 : 0;
  }
  const std::array<int, 3> g = ghostLayers(s, whole);
  const std::size_t line = static_cast<std::size_t>(out.dim(0) + 2 * g[0] + 8);
  m.work = slots * voxels * sizeof(float) + static_cast<std::size_t>(maxThreads()) * (LineCount + 2) * line * sizeof(float);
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
  double total = 0.0;
  for (double sigma : settings.scales)
  {
    total += scaleCost(sigma, settings, wholeExtent, outExtent);
  }
  PassProgress passes(progress, total);
  WorkVolumes work(workVoxels(settings, wholeExtent, outExtent));
  const std::vector<OutputIndex> index = outputIndices(settings);
  progress.checkpoint();
  for (std::size_t i = 0; i < settings.scales.size(); ++i)
  {
    const double sigma = settings.scales[i];
    if (settings.enabled(FilterFamily::DifferenceOfGaussians))
    {
      float* dog = outputs[static_cast<std::size_t>(index[i].first[static_cast<std::size_t>(FilterFamily::DifferenceOfGaussians)])];
      innerGaussian(sigma, settings, input, dataExtent, wholeExtent, outExtent, dog, work, passes);
    }
    const ScaleKernels k = kernelsAt(sigma, 2, settings, wholeExtent);
    const ScaleRegions regions = regionsAt(k, outerRadius(sigma, settings, wholeExtent), wholeExtent, outExtent);
    derivativeFeatures(settings, input, dataExtent, wholeExtent, k, regions, index[i], outputs, work, passes);
    if (settings.enabled(FilterFamily::StructureTensorEigenvalues))
    {
      structureTensor(sigma, settings, wholeExtent, regions, index[i], outputs, work, passes);
    }
  }
}

} // namespace features
} // namespace sparsevr
