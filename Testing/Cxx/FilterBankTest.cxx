// Filter Bank Features' kernel against independent computations: scipy.ndimage's own kernel
// values and 1D results, closed-form derivatives and structure tensor of a Gaussian blob, a
// brute-force (non-separable) 3D convolution in double with its own mirrored indexing and a Jacobi
// eigen solver, known symmetric tensors; determinism across thread counts and pieces with ghost
// layers equal to the whole computation, bit for bit.

#include "common/Errors.h"
#include "common/Parallel.h"
#include "common/Random.h"
#include "features/FilterBank.h"
#include "features/GaussianKernel.h"
#include "features/GaussianSmoothing.h"
#include "features/SeparableConvolution.h"
#include "features/SymmetricEigenvalues.h"
#include "features/ValueRange.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::features;

namespace
{
using Volume = std::vector<float>;

std::vector<std::vector<float>> run(const FilterBankSettings& s, const Volume& v, const Extent& data,
  const Extent& whole, const Extent& out, const ProgressRange& progress = ProgressRange(nullptr))
{
  const auto names = featureNames(s);
  std::vector<std::vector<float>> arrays(names.size(), std::vector<float>(out.count(), -12345.0f));
  std::vector<float*> outputs;
  for (auto& a : arrays)
  {
    outputs.push_back(a.data());
  }
  computeFilterBank(s, v.data(), data, whole, out, outputs, progress);
  return arrays;
}

Volume noiseVolume(const Extent& whole, std::uint64_t seed, double smooth = 0.0)
{
  Volume v(whole.count());
  for (int k = whole.lo(2); k <= whole.hi(2); ++k)
    for (int j = whole.lo(1); j <= whole.hi(1); ++j)
      for (int i = whole.lo(0); i <= whole.hi(0); ++i)
      {
        const std::size_t o = whole.index(i, j, k);
        v[o] = static_cast<float>(hashNormal(seed, o) + smooth * std::sin(0.3 * i + 0.2 * j - 0.25 * k));
      }
  return v;
}

// The features of `out` computed from a block of `v` holding only `out` and its ghost layers.
std::vector<std::vector<float>> runPiece(const FilterBankSettings& s, const Volume& v, const Extent& whole, const Extent& out)
{
  const std::array<int, 3> ghost = ghostLayers(s, whole);
  Extent data = out;
  for (int a = 0; a < 3; ++a)
  {
    data.e[static_cast<std::size_t>(2 * a)] -= ghost[static_cast<std::size_t>(a)];
    data.e[static_cast<std::size_t>(2 * a + 1)] += ghost[static_cast<std::size_t>(a)];
  }
  data = data.intersect(whole);
  Volume block(data.count());
  for (int k = data.lo(2); k <= data.hi(2); ++k)
    for (int j = data.lo(1); j <= data.hi(1); ++j)
      for (int i = data.lo(0); i <= data.hi(0); ++i)
        block[data.index(i, j, k)] = v[whole.index(i, j, k)];
  return run(s, block, data, whole, out);
}

// Whether a piece's feature equals the whole computation's at the piece's voxels, bit for bit.
bool equalOnPiece(const std::vector<float>& piece, const Extent& out, const std::vector<float>& full, const Extent& whole)
{
  bool equal = true;
  for (int k = out.lo(2); k <= out.hi(2); ++k)
    for (int j = out.lo(1); j <= out.hi(1); ++j)
      for (int i = out.lo(0); i <= out.hi(0); ++i)
        equal = equal && piece[out.index(i, j, k)] == full[whole.index(i, j, k)];
  return equal;
}

bool allFinite(const std::vector<std::vector<float>>& arrays)
{
  for (const auto& a : arrays)
  {
    for (float x : a)
    {
      if (!std::isfinite(x))
      {
        return false;
      }
    }
  }
  return true;
}

// --- an independent reference: scipy's kernel formula in double, brute-force 3D convolution ---

// scipy.ndimage._gaussian_kernel1d(sigma, order, radius), k(x) for x = -r..r
std::vector<double> referenceKernel(double sigma, int order, bool trivial)
{
  const int r = trivial ? 0 : static_cast<int>(4.0 * sigma + 0.5);
  std::vector<double> k(static_cast<std::size_t>(2 * r + 1));
  if (r == 0)
  {
    k[0] = order == 0 ? 1.0 : 0.0;
    return k;
  }
  double sum = 0.0;
  for (int x = -r; x <= r; ++x)
  {
    sum += std::exp(-0.5 * x * x / (sigma * sigma));
  }
  for (int x = -r; x <= r; ++x)
  {
    const double phi = std::exp(-0.5 * x * x / (sigma * sigma)) / sum;
    const double s2 = sigma * sigma;
    const double q = order == 0 ? 1.0 : (order == 1 ? -x / s2 : x * x / (s2 * s2) - 1.0 / s2);
    k[static_cast<std::size_t>(x + r)] = q * phi;
  }
  return k;
}

// scipy's 'reflect' extension, written independently of reflectIndex: walk and bounce
int bounce(int t, int n)
{
  while (t < 0 || t >= n)
  {
    t = t < 0 ? -t - 1 : 2 * n - 1 - t;
  }
  return t;
}

struct Reference
{
  std::array<int, 3> n;
  std::vector<double> v;
  double at(int i, int j, int k) const
  {
    return v[(static_cast<std::size_t>(bounce(k, n[2])) * n[1] + bounce(j, n[1])) * n[0] + bounce(i, n[0])];
  }
  // direct (non-separable) 3D convolution with kx(a) ky(b) kz(c)
  std::vector<double> convolve(const std::vector<double>& kx, const std::vector<double>& ky,
    const std::vector<double>& kz) const
  {
    const int rx = static_cast<int>(kx.size() / 2), ry = static_cast<int>(ky.size() / 2), rz = static_cast<int>(kz.size() / 2);
    std::vector<double> out(v.size());
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
        {
          double s = 0.0;
          for (int c = -rz; c <= rz; ++c)
            for (int b = -ry; b <= ry; ++b)
              for (int a = -rx; a <= rx; ++a)
              {
                s += kx[static_cast<std::size_t>(a + rx)] * ky[static_cast<std::size_t>(b + ry)] *
                  kz[static_cast<std::size_t>(c + rz)] * at(i - a, j - b, k - c);
              }
          out[(static_cast<std::size_t>(k) * n[1] + j) * n[0] + i] = s;
        }
    return out;
  }
};

// cyclic Jacobi eigenvalues of a symmetric 3x3 matrix, ascending
std::array<double, 3> jacobi(std::array<std::array<double, 3>, 3> a)
{
  for (int sweep = 0; sweep < 60; ++sweep)
  {
    double off = 0.0;
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 3; ++q)
        off += a[p][q] * a[p][q];
    if (off < 1e-300)
    {
      break;
    }
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 3; ++q)
      {
        if (a[p][q] == 0.0)
        {
          continue;
        }
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k)
        {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k)
        {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
      }
  }
  std::array<double, 3> e{ a[0][0], a[1][1], a[2][2] };
  std::sort(e.begin(), e.end());
  return e;
}

// All features of the reference pipeline by brute force, by name.
std::map<std::string, std::vector<double>> referenceFeatures(const FilterBankSettings& s, const Reference& ref)
{
  std::map<std::string, std::vector<double>> f;
  const std::size_t count = ref.v.size();
  auto trivial = [&](int a, double sigma) {
    return ref.n[static_cast<std::size_t>(a)] == 1 || (s.axisScale[static_cast<std::size_t>(a)] < 1.0 && sigma < 0.7);
  };
  auto kernel = [&](int a, double sigma, int order) {
    const double f = s.axisScale[static_cast<std::size_t>(a)];
    auto k = referenceKernel(sigma * f, order, trivial(a, sigma * f));
    for (double& w : k)
    {
      w *= std::pow(f, order);
    }
    return k;
  };
  for (double sigma : s.scales)
  {
    const std::string n = formatScale(sigma);
    auto derivative = [&](int ox, int oy, int oz) {
      return ref.convolve(kernel(0, sigma, ox), kernel(1, sigma, oy), kernel(2, sigma, oz));
    };
    const auto g = derivative(0, 0, 0);
    const auto gx = derivative(1, 0, 0), gy = derivative(0, 1, 0), gz = derivative(0, 0, 1);
    const auto xx = derivative(2, 0, 0), yy = derivative(0, 2, 0), zz = derivative(0, 0, 2);
    const auto xy = derivative(1, 1, 0), xz = derivative(1, 0, 1), yz = derivative(0, 1, 1);
    const double inner = DoGInnerRatio * sigma;
    const auto g66 = ref.convolve(kernel(0, inner, 0), kernel(1, inner, 0), kernel(2, inner, 0));
    std::vector<double> log(count), gm(count), dog(count);
    for (std::size_t i = 0; i < count; ++i)
    {
      log[i] = xx[i] + yy[i] + zz[i];
      gm[i] = std::sqrt(gx[i] * gx[i] + gy[i] * gy[i] + gz[i] * gz[i]);
      dog[i] = g[i] - g66[i];
    }
    f["FB_Gaussian_" + n] = g;
    f["FB_LaplacianOfGaussian_" + n] = log;
    f["FB_GradientMagnitude_" + n] = gm;
    f["FB_DifferenceOfGaussians_" + n] = dog;
    // structure tensor: products of the gradients, each smoothed by brute force at 2 sigma
    const double outer = StructureTensorOuterRatio * sigma;
    const std::vector<double>* grads[3] = { &gx, &gy, &gz };
    std::vector<double> tensor[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b)
      {
        Reference product{ ref.n, std::vector<double>(count) };
        for (std::size_t i = 0; i < count; ++i)
        {
          // the pipeline multiplies float gradients
          product.v[i] = static_cast<double>(static_cast<float>((*grads[a])[i])) * static_cast<float>((*grads[b])[i]);
        }
        tensor[a][b] = tensor[b][a] =
          product.convolve(kernel(0, outer, 0), kernel(1, outer, 0), kernel(2, outer, 0));
      }
    const std::vector<double>* h[3][3] = { { &xx, &xy, &xz }, { &xy, &yy, &yz }, { &xz, &yz, &zz } };
    for (int c = 0; c < 3; ++c)
    {
      f["FB_StructureTensorEigenvalues_" + n + "_" + std::to_string(c)].resize(count);
      f["FB_HessianEigenvalues_" + n + "_" + std::to_string(c)].resize(count);
    }
    for (std::size_t i = 0; i < count; ++i)
    {
      std::array<std::array<double, 3>, 3> st{}, hs{};
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
        {
          st[a][b] = tensor[a][b][i];
          hs[a][b] = (*h[a][b])[i];
        }
      const auto es = jacobi(st), eh = jacobi(hs);
      for (int c = 0; c < 3; ++c)
      {
        f["FB_StructureTensorEigenvalues_" + n + "_" + std::to_string(c)][i] = es[static_cast<std::size_t>(c)];
        f["FB_HessianEigenvalues_" + n + "_" + std::to_string(c)][i] = eh[static_cast<std::size_t>(c)];
      }
    }
  }
  return f;
}

// Compares every feature with the reference, relative to the reference's value range.
void expectMatchesReference(const FilterBankSettings& s, const std::array<int, 3>& dims, std::uint64_t seed,
  double tolerance)
{
  const Extent whole = Extent::fromDimensions(dims[0], dims[1], dims[2]);
  const Volume v = noiseVolume(whole, seed, 1.0);
  Reference ref{ dims, std::vector<double>(v.begin(), v.end()) };
  const auto expected = referenceFeatures(s, ref);
  const auto names = featureNames(s);
  const auto got = run(s, v, whole, whole, whole);
  for (std::size_t f = 0; f < names.size(); ++f)
  {
    const auto& e = expected.at(names[f]);
    const double lo = *std::min_element(e.begin(), e.end()), hi = *std::max_element(e.begin(), e.end());
    double span = std::max(hi - lo, 1e-12);
    if (names[f].rfind("Eigenvalues_") != std::string::npos)
    {
      // an eigenvalue that is identically 0 (a 2D tensor) is compared relative to the largest one
      const std::string largest = names[f].substr(0, names[f].size() - 1) + "2";
      const auto& l = expected.at(largest);
      span = std::max(span, *std::max_element(l.begin(), l.end()) - *std::min_element(l.begin(), l.end()));
    }
    double worst = 0.0;
    std::size_t where = 0;
    for (std::size_t i = 0; i < e.size(); ++i)
    {
      const double d = std::fabs(got[f][i] - e[i]) / span;
      if (d > worst)
      {
        worst = d;
        where = i;
      }
    }
    EXPECT_LT(worst, tolerance) << names[f] << " at voxel " << where << ": " << got[f][where] << " against "
                                << e[where] << " (range " << span << ")";
  }
}
} // namespace

TEST(GaussianKernel, EqualsScipysWeights)
{
  // scipy.ndimage._gaussian_kernel1d(1.0, order, 4) (scipy 1.10), x = -4..4
  const double g0[] = { 1.3383062461474175e-04, 4.4318616200312664e-03, 5.3991127420704395e-02, 2.4197144565660073e-01,
    3.9894346935609776e-01 };
  const double g1[] = { 0.00053532249845897, 0.0132955848600938, 0.10798225484140879, 0.24197144565660073, 0.0 };
  const double g2[] = { 0.00200745936922113, 0.03545489296025013, 0.1619733822621132, 0.0, -0.39894346935609776 };
  const GaussianKernel k0(1.0, 0), k1(1.0, 1), k2(1.0, 2);
  ASSERT_EQ(k0.radius(), 4);
  for (int x = -4; x <= 4; ++x)
  {
    const std::size_t m = static_cast<std::size_t>(4 - (x < 0 ? -x : x));
    EXPECT_NEAR(k0.full()[static_cast<std::size_t>(x + 4)], g0[m], 1e-15);
    EXPECT_NEAR(k2.full()[static_cast<std::size_t>(x + 4)], g2[m], 1e-15);
    // k(x) = -x phi(x): negative for x > 0
    EXPECT_NEAR(k1.full()[static_cast<std::size_t>(x + 4)], x > 0 ? -g1[m] : g1[m], 1e-15);
  }
  EXPECT_EQ(GaussianKernel::radiusFor(0.7), 3);
  EXPECT_EQ(GaussianKernel::radiusFor(0.462), 2);
  EXPECT_EQ(GaussianKernel::radiusFor(5.0), 20);
  EXPECT_EQ(GaussianKernel::radiusFor(10.0), 40);
  // a trivial axis: identity and zero derivatives
  const GaussianKernel t0(3.0, 0, 1.0, true), t2(3.0, 2, 1.0, true);
  EXPECT_EQ(t0.radius(), 0);
  EXPECT_EQ(t0.half()[0], 1.0f);
  EXPECT_EQ(t2.half()[0], 0.0f);
  // derivative units: order n weights scale by unit^n
  const GaussianKernel u2(2.0, 2, 0.5);
  const GaussianKernel v2(2.0, 2);
  EXPECT_NEAR(u2.halfDouble()[3], 0.25 * v2.halfDouble()[3], 1e-15);
}

TEST(SeparableConvolution, ReflectsAsScipyDoes)
{
  EXPECT_EQ(reflectIndex(-1, 0, 4), 0);
  EXPECT_EQ(reflectIndex(-2, 0, 4), 1);
  EXPECT_EQ(reflectIndex(5, 0, 4), 4);
  EXPECT_EQ(reflectIndex(6, 0, 4), 3);
  EXPECT_EQ(reflectIndex(10, 0, 4), 0); // d c b a | a b c d e | e d c b a | a ...
  EXPECT_EQ(reflectIndex(-11, 0, 4), 0);
  EXPECT_EQ(reflectIndex(7, 3, 3), 3);
  for (int t = -40; t < 40; ++t)
  {
    EXPECT_EQ(reflectIndex(t + 10, 10, 16), bounce(t, 7) + 10) << t;
  }
  // scipy.ndimage.gaussian_filter1d([1, 2, 3, 4, 5], sigma) along each axis, also with a kernel
  // (radius 16) much longer than the line
  struct Case
  {
    double sigma;
    int order;
    double expected[5];
  };
  const Case cases[] = {
    { 1.0, 0, { 1.4270409503911736, 2.0678220347792573, 3.0, 3.9321779652207427, 4.572959049608826 } },
    { 4.0, 0, { 2.919483431978691, 2.950235024493936, 3.0000000000000004, 3.049764975506065, 3.08051656802131 } },
    { 1.0, 1, { 0.3637846078565623, 0.8488470554146272, 0.9701248951161298, 0.8488470554146272, 0.3637846078565623 } },
  };
  const std::vector<float> line{ 1, 2, 3, 4, 5 };
  for (const Case& c : cases)
  {
    const GaussianKernel k(c.sigma, c.order);
    for (int axis = 0; axis < 3; ++axis)
    {
      Extent e(0, 0, 0, 0, 0, 0);
      e.e[static_cast<std::size_t>(2 * axis + 1)] = 4;
      std::vector<float> out(5, 0.0f);
      if (axis == 0)
      {
        std::vector<float> pad;
        float* o[1] = { out.data() };
        convolveLineX(line.data(), 0, 5, 0, 4, { &k }, o, 0, 4, pad);
      }
      else
      {
        convolveRows(axis, line.data(), e, e, { &k }, { out.data() }, e);
      }
      for (int i = 0; i < 5; ++i)
      {
        EXPECT_NEAR(out[static_cast<std::size_t>(i)], c.expected[i], 2e-6)
          << "sigma " << c.sigma << " order " << c.order << " axis " << axis << " voxel " << i;
      }
    }
  }
}

TEST(SymmetricEigenvalues, KnownTensors)
{
  auto expectEigen = [](std::array<std::array<double, 3>, 3> a, std::array<double, 3> expected, double tol) {
    double e[3];
    symmetricEigenvalues(a[0][0], a[1][1], a[2][2], a[0][1], a[0][2], a[1][2], e[0], e[1], e[2]);
    std::sort(expected.begin(), expected.end());
    const double scale = std::max({ 1e-300, std::fabs(expected[0]), std::fabs(expected[2]) });
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(e[c], expected[static_cast<std::size_t>(c)], tol * scale) << "eigenvalue " << c;
    }
    EXPECT_LE(e[0], e[1]);
    EXPECT_LE(e[1], e[2]);
  };
  // the documented accuracy: 1.2e-8 of the eigenvalue spread, at most 2.4e-8 of the largest
  // |eigenvalue| (float32 LAPACK, as numpy.linalg.eigvalsh runs on float features, is 6e-8)
  const double tol = 3e-8;
  expectEigen({ { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } } }, { 0, 0, 0 }, 0.0);
  expectEigen({ { { 2, 0, 0 }, { 0, 2, 0 }, { 0, 0, 2 } } }, { 2, 2, 2 }, 1e-15);
  expectEigen({ { { -3, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } }, { -3, 1, 1 }, tol);
  expectEigen({ { { 5, 0, 0 }, { 0, -1, 0 }, { 0, 0, 2 } } }, { -1, 2, 5 }, tol);
  // rank one u u^T: eigenvalues 0, 0, |u|^2
  expectEigen({ { { 1, 2, 3 }, { 2, 4, 6 }, { 3, 6, 9 } } }, { 0, 0, 14 }, tol);
  // a 2D tensor (one axis absent) keeps a zero eigenvalue
  expectEigen({ { { 2, 1, 0 }, { 1, 2, 0 }, { 0, 0, 0 } } }, { 0, 1, 3 }, tol);
  // rotated tensors with repeated, nearly repeated and zero eigenvalues, tiny and huge scales
  Rng rng(7, 1);
  const std::array<double, 3> spectra[] = { { 1, 1, 2 }, { 1, 2, 2 }, { -1, -1, 3 }, { 1, 1 + 1e-9, 1 + 2e-9 },
    { 0, 0, 1 }, { 0, 1, 1 }, { -2, 0, 2 }, { 3, 3, 3 }, { 1e-20, 2e-20, 5e-20 }, { 1e20, -3e20, 7e20 } };
  for (const auto& d : spectra)
  {
    for (int trial = 0; trial < 50; ++trial)
    {
      // a random rotation from a normalised quaternion
      double q[4];
      double norm = 0.0;
      for (double& x : q)
      {
        x = rng.normal();
        norm += x * x;
      }
      norm = std::sqrt(norm);
      for (double& x : q)
      {
        x /= norm;
      }
      const double w = q[0], x = q[1], y = q[2], z = q[3];
      const double r[3][3] = { { 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y) },
        { 2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x) },
        { 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y) } };
      std::array<std::array<double, 3>, 3> a{};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k)
            a[i][j] += r[i][k] * d[static_cast<std::size_t>(k)] * r[j][k];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < i; ++j)
          a[i][j] = a[j][i];
      expectEigen(a, jacobi(a), tol);
    }
  }
}

TEST(SymmetricEigenvalues, LineEqualsScalar)
{
  const int n = 37;
  std::vector<float> m[6];
  for (int c = 0; c < 6; ++c)
  {
    m[c].resize(n);
    for (int i = 0; i < n; ++i)
    {
      m[c][static_cast<std::size_t>(i)] = static_cast<float>(hashNormal(11, static_cast<std::uint64_t>(c * n + i)));
    }
  }
  std::vector<float> e0(n), e1(n), e2(n);
  symmetricEigenvaluesOfLine(m[0].data(), m[1].data(), m[2].data(), m[3].data(), m[4].data(), m[5].data(), n,
    e0.data(), e1.data(), e2.data());
  for (int i = 0; i < n; ++i)
  {
    const auto u = static_cast<std::size_t>(i);
    const auto e = jacobi({ { { m[0][u], m[3][u], m[4][u] }, { m[3][u], m[1][u], m[5][u] }, { m[4][u], m[5][u], m[2][u] } } });
    EXPECT_NEAR(e0[u], e[0], 1e-6 * (std::fabs(e[0]) + std::fabs(e[2])));
    EXPECT_NEAR(e1[u], e[1], 1e-6 * (std::fabs(e[0]) + std::fabs(e[2])));
    EXPECT_NEAR(e2[u], e[2], 1e-6 * (std::fabs(e[0]) + std::fabs(e[2])));
  }
}

TEST(FilterBank, NamesOrderAndFormatting)
{
  FilterBankSettings s;
  const auto names = featureNames(s);
  ASSERT_EQ(names.size(), 50u);
  EXPECT_EQ(names[0], "FB_Gaussian_0.7");
  EXPECT_EQ(names[1], "FB_LaplacianOfGaussian_0.7");
  EXPECT_EQ(names[2], "FB_GradientMagnitude_0.7");
  EXPECT_EQ(names[3], "FB_DifferenceOfGaussians_0.7");
  EXPECT_EQ(names[4], "FB_StructureTensorEigenvalues_0.7_0");
  EXPECT_EQ(names[9], "FB_HessianEigenvalues_0.7_2");
  EXPECT_EQ(names[10], "FB_Gaussian_1");
  EXPECT_EQ(names[49], "FB_HessianEigenvalues_5_2");
  EXPECT_EQ(formatScale(1.6), "1.6");
  EXPECT_EQ(formatScale(12.25), "12.25");
  EXPECT_EQ(formatScale(1.0 / 3.0), "0.333");
  EXPECT_EQ(formatScale(10.0), "10");
  s.families = { { false, false, false, false, false, true } };
  s.scales = { 2.0 };
  EXPECT_EQ(featureNames(s), (std::vector<std::string>{ "FB_HessianEigenvalues_2_0", "FB_HessianEigenvalues_2_1",
                               "FB_HessianEigenvalues_2_2" }));
}

TEST(FilterBank, GhostLayers)
{
  FilterBankSettings s;
  const Extent whole = Extent::fromDimensions(64, 64, 64);
  // radius of sigma 5 (20) plus that of the tensor's outer scale 10 (40)
  EXPECT_EQ(ghostLayers(s, whole), (std::array<int, 3>{ { 60, 60, 60 } }));
  s.families[static_cast<std::size_t>(FilterFamily::StructureTensorEigenvalues)] = false;
  EXPECT_EQ(ghostLayers(s, whole), (std::array<int, 3>{ { 20, 20, 20 } }));
  EXPECT_EQ(ghostLayers(s, Extent::fromDimensions(64, 64, 1)), (std::array<int, 3>{ { 20, 20, 0 } }));
  // scales in units of the smallest spacing, z 12.5 times coarser: sigma_z = 5/12.5 < 0.7 is not filtered
  s.axisScale = axisScalesForSpacing({ { 1.0, 1.0, 12.5 } });
  EXPECT_EQ(ghostLayers(s, whole), (std::array<int, 3>{ { 20, 20, 0 } }));
  s.families[static_cast<std::size_t>(FilterFamily::StructureTensorEigenvalues)] = true;
  // the tensor's outer scale 10 becomes 0.8 voxels along z (radius 3)
  EXPECT_EQ(ghostLayers(s, whole), (std::array<int, 3>{ { 60, 60, 3 } }));
}

TEST(FilterBank, RefusesWhatTheVolumeCannotTake)
{
  const Extent whole = Extent::fromDimensions(64, 48, 16);
  auto message = [&](FilterBankSettings s) {
    try
    {
      validateFilterBank(s, whole);
    }
    catch (const InputError& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  FilterBankSettings s;
  s.scales = { 1.0, -2.0 };
  EXPECT_NE(message(s).find("Scale -2 (entry 2 of Scales) is not a positive number"), std::string::npos) << message(s);
  s.scales = { 0.5 };
  EXPECT_NE(message(s).find("Scale 0.5 is below 0.7"), std::string::npos) << message(s);
  s.families = { { true, false, false, true, false, false } };
  EXPECT_EQ(message(s), "");
  s.scales = { 0.2 };
  EXPECT_NE(message(s).find("below 0.3"), std::string::npos) << message(s);
  s = FilterBankSettings();
  // 4 * 5 = 20 voxels along z, which has 16: z is filtered per slice at that scale, not refused
  EXPECT_EQ(message(s), "");
  EXPECT_EQ(thinAxesNote(s, whole), "At scale 5 the Gaussian (4 sigma) reaches further than Z has voxels (16): across Z "
                                    "that scale's features are computed per slice (2D), as ilastik does for volumes too "
                                    "thin for a scale.");
  // a scale longer than every axis would filter none: refused, naming the scales that fit
  s.scales = { 17.0 };
  EXPECT_EQ(message(s), "Scale 17 is too large for this volume: its Gaussian reaches 68 voxels (4 sigma) along X, "
                        "which has only 64, and further along the other axes, so it would filter none. Scales below "
                        "16.125 fit X.");
  s.scales = { 16.1 };
  EXPECT_EQ(message(s), "");
  s.scales = { 1.0, 1.0004 };
  EXPECT_NE(message(s).find("are the same scale (1)"), std::string::npos) << message(s);
  s.scales = {};
  EXPECT_NE(message(s).find("at least one scale"), std::string::npos);
  s = FilterBankSettings();
  s.families = {};
  EXPECT_NE(message(s).find("every feature family turned off"), std::string::npos);
  // a one-slice volume is 2D: any scale that fits x and y
  s = FilterBankSettings();
  EXPECT_NO_THROW(validateFilterBank(s, Extent::fromDimensions(64, 48, 1)));
}

namespace
{
// The features of slice k of `v` (over `whole`) computed as a one-slice volume.
std::vector<std::vector<float>> sliceAlone(const FilterBankSettings& s, const Volume& v, const Extent& whole, int k)
{
  const Extent slice = Extent::fromDimensions(whole.dim(0), whole.dim(1), 1);
  const Volume plane(v.begin() + static_cast<std::ptrdiff_t>(whole.index(whole.lo(0), whole.lo(1), k)),
    v.begin() + static_cast<std::ptrdiff_t>(whole.index(whole.lo(0), whole.lo(1), k) + slice.count()));
  return run(s, plane, slice, slice, slice);
}
} // namespace

TEST(FilterBank, ThinVolumesAreFilteredPerSliceAtTheScalesTooLargeForThem)
{
  // a 512 x 512 x 2 volume was refused, and both remedies the message proposed
  // (a scale of 0.6, below the minimum 0.7; Smallest Spacing, which changes nothing on an
  // isotropic grid) were refused too. Now every scale is filtered per slice across the thin
  // axis: each slice's features are those of the slice alone, bit for bit
  FilterBankSettings s; // the defaults, 0.7 .. 5
  const Extent thin = Extent::fromDimensions(44, 40, 2);
  const Volume v = noiseVolume(thin, 31, 1.0);
  ASSERT_NO_THROW(validateFilterBank(s, thin));
  EXPECT_EQ(ghostLayers(s, thin)[2], 0);
  EXPECT_NE(thinAxesNote(s, thin).find("At scales 0.7, 1, 1.6, 3.5 and 5 the Gaussian (4 sigma) reaches further than Z "
                                       "has voxels (2): across Z those scales' features"),
    std::string::npos)
    << thinAxesNote(s, thin);
  const auto got = run(s, v, thin, thin, thin);
  const auto names = featureNames(s);
  const std::size_t plane = static_cast<std::size_t>(44 * 40);
  for (int k = 0; k < 2; ++k)
  {
    const auto alone = sliceAlone(s, v, thin, k);
    for (std::size_t f = 0; f < names.size(); ++f)
    {
      EXPECT_TRUE(std::equal(alone[f].begin(), alone[f].end(), got[f].begin() + static_cast<std::ptrdiff_t>(k * plane)))
        << names[f] << " of slice " << k;
    }
  }
  // 12 slices: scales 0.7 .. 1.6 (Gaussians of 3 to 6 voxels) stay 3D and unchanged; 3.5 and 5
  // (14 and 20 voxels) are per slice, each slice's features those of the slice alone
  const Extent some = Extent::fromDimensions(44, 40, 12);
  const Volume w = noiseVolume(some, 32, 1.0);
  const auto mixed = run(s, w, some, some, some);
  FilterBankSettings small;
  small.scales = { 0.7, 1.0, 1.6 };
  const auto threeD = run(small, w, some, some, some);
  for (std::size_t f = 0; f < threeD.size(); ++f)
  {
    EXPECT_TRUE(mixed[f] == threeD[f]) << names[f];
  }
  FilterBankSettings large;
  large.scales = { 3.5, 5.0 };
  for (int k : { 0, 5, 11 })
  {
    const auto alone = sliceAlone(large, w, some, k);
    for (std::size_t f = 0; f < alone.size(); ++f)
    {
      const std::size_t at = threeD.size() + f;
      EXPECT_TRUE(std::equal(alone[f].begin(), alone[f].end(), mixed[at].begin() + static_cast<std::ptrdiff_t>(k * plane)))
        << names[at] << " of slice " << k;
    }
  }
  // a piece of a thin volume still equals the whole's voxels (the thin axis reads no ghost layers)
  const Extent piece(10, 20, 5, 9, 1, 1);
  const auto part = runPiece(s, v, thin, piece);
  for (std::size_t f = 0; f < names.size(); ++f)
  {
    EXPECT_TRUE(equalOnPiece(part[f], piece, got[f], thin)) << names[f];
  }
}

TEST(FilterBank, EveryRemedyARefusalProposesIsAccepted)
{
  // volumes too small on every axis for the scales asked: the message names what fits, and that
  // is accepted (and computes)
  auto refusal = [](const FilterBankSettings& s, const Extent& whole) {
    try
    {
      validateFilterBank(s, whole);
    }
    catch (const InputError& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  auto number = [](const std::string& text, const std::string& key) {
    const std::size_t at = text.find(key);
    return at == std::string::npos ? -1.0 : std::stod(text.substr(at + key.size()));
  };
  auto accepted = [&](const FilterBankSettings& s, const Extent& whole) {
    if (refusal(s, whole) != "")
    {
      return false;
    }
    const auto f = run(s, noiseVolume(whole, 40, 1.0), whole, whole, whole);
    return allFinite(f);
  };
  for (const std::array<int, 3>& dims : { std::array<int, 3>{ 3, 3, 2 }, std::array<int, 3>{ 2, 2, 2 },
         std::array<int, 3>{ 9, 2, 1 }, std::array<int, 3>{ 15, 7, 5 } })
  {
    const Extent whole = Extent::fromDimensions(dims[0], dims[1], dims[2]);
    FilterBankSettings s; // the defaults
    const std::string message = refusal(s, whole);
    ASSERT_NE(message, "") << dims[0] << "x" << dims[1] << "x" << dims[2];
    const double below = number(message, "Scales below ");
    const double smoothingBelow = number(message, "with scales from 0.3 to below ");
    ASSERT_TRUE(below > 0.0 || smoothingBelow > 0.0) << message;
    FilterBankSettings remedy;
    if (below > 0.0)
    {
      remedy.scales = { 0.7, std::floor(below * 1000.0 - 1.0) / 1000.0 };
      if (remedy.scales[1] <= 0.7)
      {
        remedy.scales.pop_back();
      }
    }
    else
    {
      EXPECT_NE(message.find("No scale of the derivative families (0.7 at least) fits X: keep only GaussianSmoothing "
                             "and DifferenceOfGaussians"),
        std::string::npos)
        << message;
      remedy.families = { { true, false, false, true, false, false } };
      remedy.scales = { 0.3, std::floor(smoothingBelow * 1000.0 - 1.0) / 1000.0 };
    }
    EXPECT_TRUE(accepted(remedy, whole)) << message << " -> " << refusal(remedy, whole);
  }
}

TEST(FilterBank, EqualsBruteForceConvolutionWithMirroredBorders)
{
  FilterBankSettings s;
  s.scales = { 0.7, 1.0 };
  // 9 x 8 x 7: every voxel is within reach of a border; the tensor's outer kernel (radius 8)
  // is longer than every axis, so it reflects more than once
  expectMatchesReference(s, { 9, 8, 7 }, 3, 2e-6);
}

TEST(FilterBank, OneSliceVolumeIsTwoDimensional)
{
  FilterBankSettings s;
  s.scales = { 1.0, 1.6 };
  expectMatchesReference(s, { 13, 11, 1 }, 4, 2e-6);
  // z derivatives vanish: the Hessian and the tensor keep a zero eigenvalue for z
  const Extent whole = Extent::fromDimensions(13, 11, 1);
  const Volume v = noiseVolume(whole, 4, 1.0);
  const auto names = featureNames(s);
  const auto got = run(s, v, whole, whole, whole);
  for (std::size_t f = 0; f < names.size(); ++f)
  {
    if (names[f].rfind("FB_StructureTensorEigenvalues_", 0) == 0 && names[f].back() == '0')
    {
      for (float x : got[f])
      {
        EXPECT_NEAR(x, 0.0f, 1e-6f) << names[f];
      }
    }
  }
}

TEST(FilterBank, ThinAxisReflects)
{
  FilterBankSettings s;
  s.scales = { 0.7 }; // radius 3 on an axis of 4 voxels
  expectMatchesReference(s, { 10, 9, 4 }, 5, 2e-6);
}

TEST(FilterBank, ScalesInUnitsOfTheSmallestSpacing)
{
  FilterBankSettings s;
  s.scales = { 1.0, 2.0 };
  // z twice as coarse: sigma_z = 0.5 (not filtered at 1: below 0.7), 1.0 at 2 (and derivatives
  // along z per x voxel)
  s.axisScale = axisScalesForSpacing({ { 1.0, 1.0, 2.0 } });
  EXPECT_DOUBLE_EQ(s.axisScale[2], 0.5);
  expectMatchesReference(s, { 12, 10, 9 }, 6, 2e-6);
}

TEST(FilterBank, SmallestSpacingRefusesSpacingsThatAreNotPositive)
{
  // spacing 0 or -1 gave the voxel-units result without a word
  auto message = [](const std::array<double, 3>& spacing) {
    try
    {
      axisScalesForSpacing(spacing);
    }
    catch (const InputError& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message({ { 1.0, 1.0, 0.0 } }),
    "ScaleUnits Smallest Spacing needs a positive spacing on every axis, and this volume's spacing is 1 1 0 (Z: 0). "
    "Give the image its real spacing where it is read or made, or use ScaleUnits Voxels (scales in voxels; the "
    "spacing is not used).");
  EXPECT_NE(message({ { 1.0, -1.0, 2.0 } }).find("spacing is 1 -1 2 (Y: -1)"), std::string::npos);
  EXPECT_NE(message({ { std::nan(""), 1.0, 2.0 } }).find("(X: nan)"), std::string::npos);
  EXPECT_EQ(message({ { 0.5, 1.0, 2.0 } }), "");
}

TEST(FilterBank, GaussianBlobHasClosedFormFeatures)
{
  // v = exp(-|x - c|^2 / (2 s0^2)); G_sigma * v = (s0^2 / s^2)^(3/2) exp(-|x - c|^2 / (2 s^2)),
  // s^2 = s0^2 + sigma^2, so its derivatives, Laplacian, gradient magnitude and Hessian are
  // closed-form; so is the structure tensor (see below).
  const int n = 48;
  const double s0 = 3.0, c = 23.5;
  const Extent whole = Extent::fromDimensions(n, n, n);
  Volume v(whole.count());
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double r2 = (i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c);
        v[whole.index(i, j, k)] = static_cast<float>(std::exp(-r2 / (2 * s0 * s0)));
      }
  FilterBankSettings s;
  s.scales = { 1.0, 1.6, 3.5 };
  const auto names = featureNames(s);
  const auto got = run(s, v, whole, whole, whole);
  auto value = [&](const std::string& name, int i, int j, int k) {
    const auto it = std::find(names.begin(), names.end(), name);
    return static_cast<double>(got[static_cast<std::size_t>(it - names.begin())][whole.index(i, j, k)]);
  };
  for (double sigma : s.scales)
  {
    const std::string tag = formatScale(sigma);
    const double S = s0 * s0 + sigma * sigma;
    const double amplitude = std::pow(s0 * s0 / S, 1.5);
    const double inner = DoGInnerRatio * sigma, S66 = s0 * s0 + inner * inner;
    // structure tensor: grad G grad G^T = x x^T / S^2 G^2, G^2 a Gaussian of variance t = S/2;
    // smoothing x x^T g_t with a Gaussian of variance u = (2 sigma)^2 gives
    // (t/T)^(3/2) g_T [(t/T)^2 x x^T + (t u / T) I], T = t + u
    const double t = S / 2.0, u = 4.0 * sigma * sigma, T = t + u;
    const double tensorScale = amplitude * amplitude / (S * S) * std::pow(t / T, 1.5);
    const double peak = amplitude; // scale of G
    for (int k = 16; k <= 31; k += 3)
      for (int j = 18; j <= 29; j += 2)
        for (int i = 17; i <= 30; i += 3)
        {
          const double x = i - c, y = j - c, z = k - c, r2 = x * x + y * y + z * z;
          const double G = amplitude * std::exp(-r2 / (2 * S));
          EXPECT_NEAR(value("FB_Gaussian_" + tag, i, j, k), G, 2e-4 * peak) << sigma;
          EXPECT_NEAR(value("FB_GradientMagnitude_" + tag, i, j, k), std::sqrt(r2) / S * G, 2e-4 * peak / std::sqrt(S));
          // second derivatives: scipy's kernel, truncated at int(4 sigma + 0.5) (3.75 sigma at 1.6)
          // and not moment-corrected, loses ~0.3% of a second moment, hence the looser bound
          EXPECT_NEAR(value("FB_LaplacianOfGaussian_" + tag, i, j, k), (r2 / (S * S) - 3.0 / S) * G, 5e-3 * peak / S);
          const double G66 = std::pow(s0 * s0 / S66, 1.5) * std::exp(-r2 / (2 * S66));
          // the inner Gaussian (0.66 voxels at sigma 1) is undersampled: its sampled variance is off
          EXPECT_NEAR(value("FB_DifferenceOfGaussians_" + tag, i, j, k), G - G66, 1e-3 * peak);
          // Hessian (x x^T / S^2 - I / S) G: eigenvalues -G/S (twice) and (r^2/S^2 - 1/S) G
          std::array<double, 3> h{ -G / S, -G / S, (r2 / (S * S) - 1.0 / S) * G };
          std::sort(h.begin(), h.end());
          const double g = std::exp(-r2 / (2 * T));
          std::array<double, 3> st{ tensorScale * g * t * u / T, tensorScale * g * t * u / T,
            tensorScale * g * ((t / T) * (t / T) * r2 + t * u / T) };
          std::sort(st.begin(), st.end());
          for (int e = 0; e < 3; ++e)
          {
            EXPECT_NEAR(value("FB_HessianEigenvalues_" + tag + "_" + std::to_string(e), i, j, k), h[static_cast<std::size_t>(e)],
              5e-3 * peak / S)
              << "sigma " << sigma << " eigenvalue " << e << " at " << i << "," << j << "," << k;
            EXPECT_NEAR(value("FB_StructureTensorEigenvalues_" + tag + "_" + std::to_string(e), i, j, k),
              st[static_cast<std::size_t>(e)], 1e-3 * tensorScale * t * u / T)
              << "sigma " << sigma << " eigenvalue " << e << " at " << i << "," << j << "," << k;
          }
        }
  }
}

TEST(FilterBank, SameResultOnOneAndTwoThreads)
{
  const Extent whole = Extent::fromDimensions(37, 29, 23);
  const Volume v = noiseVolume(whole, 8, 0.5);
  FilterBankSettings s;
  s.scales = { 0.7, 1.6, 3.5 };
  std::vector<std::vector<float>> one, two;
  {
    ScopedThreadCount threads(1);
    one = run(s, v, whole, whole, whole);
  }
  {
    ScopedThreadCount threads(2);
    two = run(s, v, whole, whole, whole);
  }
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t f = 0; f < one.size(); ++f)
  {
    EXPECT_TRUE(one[f] == two[f]) << featureNames(s)[f];
  }
}

TEST(FilterBank, PieceWithGhostLayersEqualsTheWholeCropped)
{
  const Extent whole(-3, 41, 2, 36, 0, 27);
  const Volume v = noiseVolume(whole, 9, 0.7);
  FilterBankSettings s;
  s.scales = { 0.7, 1.6, 3.0 };
  const auto names = featureNames(s);
  const auto full = run(s, v, whole, whole, whole);
  const Extent pieces[] = { Extent(5, 20, 2, 36, 10, 12), Extent(-3, 0, 2, 5, 0, 27), Extent(30, 41, 20, 36, 25, 27),
    Extent(7, 7, 9, 9, 14, 14) };
  for (const Extent& out : pieces)
  {
    const auto piece = runPiece(s, v, whole, out);
    for (std::size_t f = 0; f < names.size(); ++f)
    {
      const bool equal = equalOnPiece(piece[f], out, full[f], whole);
      EXPECT_TRUE(equal) << names[f] << " differs in piece " << out.e[0] << ".." << out.e[1] << ", " << out.e[2] << ".."
                         << out.e[3] << ", " << out.e[4] << ".." << out.e[5];
    }
  }
  // a data block without the ghost layers is refused
  Volume small(Extent(5, 20, 2, 36, 10, 12).count());
  EXPECT_THROW(run(s, small, Extent(5, 20, 2, 36, 10, 12), whole, Extent(5, 20, 2, 36, 10, 12)), InputError);
}

TEST(FilterBank, ReportsProgressAndStopsWhenCancelled)
{
  class Recorder : public Progress
  {
  public:
    void report(double f) override { this->Fractions.push_back(f); }
    bool cancelRequested() override { return this->CancelAfter >= 0 && static_cast<int>(this->Fractions.size()) > this->CancelAfter; }
    std::vector<double> Fractions;
    int CancelAfter = -1;
  };
  const Extent whole = Extent::fromDimensions(24, 20, 16);
  const Volume v = noiseVolume(whole, 10);
  FilterBankSettings s;
  s.scales = { 0.7, 1.0, 1.6 };
  Recorder all;
  run(s, v, whole, whole, whole, ProgressRange(&all));
  // at least one report per stage (DoG's inner Gaussian, derivatives, tensor) and scale
  ASSERT_GE(all.Fractions.size(), 9u);
  EXPECT_TRUE(std::is_sorted(all.Fractions.begin(), all.Fractions.end()));
  EXPECT_NEAR(all.Fractions.back(), 1.0, 1e-9);
  Recorder cancelled;
  cancelled.CancelAfter = 3;
  EXPECT_THROW(run(s, v, whole, whole, whole, ProgressRange(&cancelled)), Cancelled);
  EXPECT_EQ(cancelled.Fractions.size(), 4u);
}

TEST(FilterBank, MemoryEstimateCoversTheOutputsAndWork)
{
  FilterBankSettings s;
  const Extent whole = Extent::fromDimensions(96, 96, 96);
  const FilterBankMemory m = estimateFilterBankMemory(s, whole, whole);
  EXPECT_EQ(m.outputs, 50u * whole.count() * sizeof(float));
  // the structure tensor's six product volumes, and a few planes per thread
  EXPECT_GE(m.work, 6u * whole.count() * sizeof(float));
  EXPECT_LT(m.work, 7u * whole.count() * sizeof(float));
  s.families = { { true, false, false, false, false, false } };
  EXPECT_LT(estimateFilterBankMemory(s, whole, whole).work, whole.count() * sizeof(float) / 2);
}

namespace
{
Volume times(const Volume& v, double factor)
{
  Volume r(v.size());
  std::transform(v.begin(), v.end(), r.begin(), [&](float x) { return static_cast<float>(x * factor); });
  return r;
}

std::string failure(const FilterBankSettings& s, const Volume& v, const Extent& whole)
{
  try
  {
    run(s, v, whole, whole, whole);
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return std::string();
}

// the factor a range message proposes ("multiply the Scalars by 1e-16 or less")
double proposedFactor(const std::string& message)
{
  const std::string key = "multiply the Scalars by ";
  std::size_t at = message.find(key);
  if (at == std::string::npos)
  {
    at = message.find("Multiply the Scalars by ");
  }
  return at == std::string::npos ? 0.0 : std::stod(message.substr(at + key.size()));
}

} // namespace

TEST(FilterBank, HugeInputsGiveTheScaledFeaturesOrARefusalNamingTheRange)
{
  // values near 1e30 (here up to 6e30) made the gradient magnitude and the
  // structure tensor inf/NaN at every voxel; 2^100 is exact, so the features must be those of
  // the unscaled volume times 2^100, bit for bit
  const Extent whole = Extent::fromDimensions(20, 18, 16);
  const Volume v = noiseVolume(whole, 11, 1.0);
  const Volume big = times(v, std::ldexp(1.0, 100));
  FilterBankSettings s;
  s.scales = { 0.7, 1.6 };
  s.families[static_cast<std::size_t>(FilterFamily::StructureTensorEigenvalues)] = false;
  const auto reference = run(s, v, whole, whole, whole);
  const auto got = run(s, big, whole, whole, whole);
  const auto names = featureNames(s);
  for (std::size_t f = 0; f < names.size(); ++f)
  {
    bool equal = true;
    for (std::size_t i = 0; i < got[f].size(); ++i)
    {
      equal = equal && got[f][i] == std::ldexp(reference[f][i], 100);
    }
    EXPECT_TRUE(equal) << names[f] << " is not the features of the unscaled volume times 2^100";
  }
  // the structure tensor grows as the square: 1e61 does not fit a float; refused by name, with
  // remedies that work
  s = FilterBankSettings();
  s.scales = { 0.7, 1.6 };
  const std::string message = failure(s, big, whole);
  EXPECT_NE(message.find("FB_StructureTensorEigenvalues_"), std::string::npos) << message;
  EXPECT_NE(message.find("more feature arrays) reaches "), std::string::npos) << message;
  EXPECT_NE(message.find("beyond the largest float (3.4e+38) a feature array holds: the Scalars reach 5.62e+30"),
    std::string::npos)
    << message;
  EXPECT_NE(message.find("Turn off StructureTensorEigenvalues, or multiply the Scalars by 1e-"), std::string::npos)
    << message;
  const double factor = proposedFactor(message);
  ASSERT_GT(factor, 0.0) << message;
  const auto remedied = run(s, times(big, factor), whole, whole, whole);
  EXPECT_TRUE(allFinite(remedied));
  s.families[static_cast<std::size_t>(FilterFamily::StructureTensorEigenvalues)] = false;
  EXPECT_EQ(failure(s, big, whole), "");
  // near float's largest value even the linear features overflow (a checkerboard of +-3.3e38: its
  // Laplacian reaches 1.13 times that at scale 0.7): the message proposes only the factor, and the
  // factor works
  Volume huge(whole.count());
  for (int k = 0; k < whole.dim(2); ++k)
    for (int j = 0; j < whole.dim(1); ++j)
      for (int i = 0; i < whole.dim(0); ++i)
        huge[whole.index(i, j, k)] = (i + j + k) % 2 == 0 ? 3.3e38f : -3.3e38f;
  const std::string linear = failure(s, huge, whole);
  EXPECT_NE(linear.find(". Multiply the Scalars by "), std::string::npos) << linear;
  EXPECT_EQ(linear.find("Turn off"), std::string::npos) << linear;
  EXPECT_TRUE(allFinite(run(s, times(huge, proposedFactor(linear)), whole, whole, whole)));
  // tiny inputs: the tensor's products (1e-60 here) underflowed float; scaled, they keep the
  // features of the unscaled volume times 2^-100 (2^-200 for the tensor, which float then
  // rounds to 0: no float is that small)
  s = FilterBankSettings();
  s.scales = { 0.7 };
  const auto unit = run(s, v, whole, whole, whole);
  const auto tiny = run(s, times(v, std::ldexp(1.0, -60)), whole, whole, whole);
  const auto tinyNames = featureNames(s);
  for (std::size_t f = 0; f < tinyNames.size(); ++f)
  {
    const int degree = tinyNames[f].rfind("FB_StructureTensorEigenvalues_", 0) == 0 ? 2 : 1;
    double worst = 0.0, span = 0.0;
    for (std::size_t i = 0; i < unit[f].size(); ++i)
    {
      worst = std::max(worst, std::fabs(std::ldexp(static_cast<double>(tiny[f][i]), 60 * degree) - unit[f][i]));
      span = std::max(span, std::fabs(static_cast<double>(unit[f][i])));
    }
    EXPECT_LT(worst, 1e-6 * span) << tinyNames[f];
  }
}

TEST(FilterBank, RangeScalingThresholdAndItsMemory)
{
  FilterBankSettings s;
  const Extent whole = Extent::fromDimensions(32, 32, 32);
  EXPECT_FALSE(needsRangeScaling(0.0));
  EXPECT_FALSE(needsRangeScaling(4096.0));
  EXPECT_FALSE(needsRangeScaling(1e-9));
  EXPECT_TRUE(needsRangeScaling(1.9e30));
  EXPECT_TRUE(needsRangeScaling(1e-20));
  // the scaled copy is in the estimate
  EXPECT_EQ(estimateFilterBankMemory(s, whole, whole, true).work - estimateFilterBankMemory(s, whole, whole).work,
    whole.count() * sizeof(float));
  EXPECT_EQ(formatFactor(1e-16), "1e-16");
  EXPECT_EQ(formatFactor(1000.0), "1e3");
  EXPECT_EQ(formatFactor(1.0), "1");
}

TEST(GaussianSmoothing, EqualsBruteForceConvolutionPerAxis)
{
  // anisotropic sigma, an axis shorter than its kernel (mirrored as scipy does), one axis unfiltered
  const std::array<int, 3> dims{ 13, 9, 6 };
  const Extent e = Extent::fromDimensions(dims[0], dims[1], dims[2]);
  const Volume v = noiseVolume(e, 21, 1.0);
  Reference ref{ dims, std::vector<double>(v.begin(), v.end()) };
  for (const std::array<double, 3>& sigma : { std::array<double, 3>{ 1.75, 3.0, 0.0 }, std::array<double, 3>{ 0.0, 0.0, 1.5 },
         std::array<double, 3>{ 2.5, 2.5, 2.5 } })
  {
    const std::vector<double> expected = ref.convolve(referenceKernel(sigma[0], 0, sigma[0] < 0.125),
      referenceKernel(sigma[1], 0, sigma[1] < 0.125), referenceKernel(sigma[2], 0, sigma[2] < 0.125));
    Volume out(e.count());
    std::vector<float> work;
    gaussianSmooth(v.data(), dims, sigma, out.data(), work);
    double worst = 0.0, range = 0.0;
    for (std::size_t i = 0; i < out.size(); ++i)
    {
      worst = std::max(worst, std::fabs(out[i] - expected[i]));
      range = std::max(range, std::fabs(expected[i]));
    }
    EXPECT_LT(worst, 2e-6 * range) << sigma[0] << " " << sigma[1] << " " << sigma[2];
    // in place gives the same
    Volume same = v;
    gaussianSmooth(same.data(), dims, sigma, same.data(), work);
    EXPECT_EQ(same, out);
  }
}
