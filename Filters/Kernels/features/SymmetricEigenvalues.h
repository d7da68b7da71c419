#pragma once
// Eigenvalues of real symmetric 3x3 matrices in closed form (the trigonometric solution of the
// characteristic cubic, Smith 1961), sorted ascending: e0 <= e1 <= e2, as numpy.linalg.eigvalsh
// returns them (VIGRA, and so ilastik, lists them descending).
//
// Why it is robust: the matrix is first divided by its largest entry (no overflow or underflow
// in the cubes), the shifted matrix B = (A - q I) / p has eigenvalues 2 cos(phi + 2 pi k / 3)
// with cos(3 phi) = det(B) / 2 clamped to [-1, 1], and the middle eigenvalue comes from the
// trace. Near a repeated eigenvalue det(B)/2 approaches +-1 where acos is steep, but the
// eigenvalues depend on cos(phi), whose error stays of the order of the rounding error of
// det(B); a triple eigenvalue (p = 0) gives q three times. The unit tests check repeated, zero
// and triple eigenvalues against a double-precision Jacobi solver.
//
// Why not libm: acos and cos were 40% of the filter bank's time at 96^3, and scalar. Here
// acos(x) = sqrt(1 - x) P7(x) on [0, 1] (Abramowitz & Stegun 4.4.46, |error| <= 2e-8 rad) and
// cos is its Taylor series to phi^12 on [0, pi/3] (error < 3e-11), both branch-free, so a line
// of voxels vectorises. The angle error moves an eigenvalue by at most 1.2e-8 of the eigenvalue
// spread: below float32 resolution, which is what the features are stored in.

#include <algorithm>
#include <cmath>

namespace sparsevr
{
namespace features
{

inline void symmetricEigenvalues(double a00, double a11, double a22, double a01, double a02, double a12, double& e0,
  double& e1, double& e2)
{
  const double scale = std::max(std::max(std::max(std::fabs(a00), std::fabs(a11)), std::max(std::fabs(a22), std::fabs(a01))),
    std::max(std::fabs(a02), std::fabs(a12)));
  const double inv = scale > 0.0 ? 1.0 / scale : 0.0;
  a00 *= inv, a11 *= inv, a22 *= inv, a01 *= inv, a02 *= inv, a12 *= inv;
  const double q = (a00 + a11 + a22) * (1.0 / 3.0);
  const double b00 = a00 - q, b11 = a11 - q, b22 = a22 - q;
  const double p2 = (b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * (a01 * a01 + a02 * a02 + a12 * a12)) * (1.0 / 6.0);
  const double p = std::sqrt(p2);
  const double det = b00 * (b11 * b22 - a12 * a12) - a01 * (a01 * b22 - a12 * a02) + a02 * (a01 * a12 - b11 * a02);
  const double denominator = 2.0 * p2 * p;
  double h = denominator > 1e-290 ? det / (denominator > 1e-290 ? denominator : 1.0) : 0.0;
  h = std::min(1.0, std::max(-1.0, h));
  // acos(|h|) (Abramowitz & Stegun 4.4.46), then acos(h)
  const double x = std::fabs(h);
  const double poly = 1.5707963050 +
    x * (-0.2145988016 + x * (0.0889789874 + x * (-0.0501743046 + x * (0.0308918810 +
    x * (-0.0170881256 + x * (0.0066700901 + x * -0.0012624911))))));
  const double acosAbs = std::sqrt(std::max(0.0, 1.0 - x)) * poly;
  const double angle = h >= 0.0 ? acosAbs : 3.14159265358979323846 - acosAbs;
  const double phi = angle * (1.0 / 3.0);
  const double f = phi * phi;
  // cos(phi), phi in [0, pi/3]
  const double c = 1.0 +
    f * (-1.0 / 2.0 + f * (1.0 / 24.0 + f * (-1.0 / 720.0 + f * (1.0 / 40320.0 + f * (-1.0 / 3628800.0 +
    f * (1.0 / 479001600.0))))));
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  const double largest = q + 2.0 * p * c;
  const double smallest = q + 2.0 * p * (-0.5 * c - 0.86602540378443864676 * s);
  const double middle = std::min(std::max(3.0 * q - largest - smallest, smallest), largest);
  e0 = smallest * scale;
  e1 = middle * scale;
  e2 = largest * scale;
}

/// The eigenvalues of n matrices given by their six entries (arrays of n), e.g. a line of voxels;
/// vectorised (AVX2 / AVX-512 where the processor has them).
void symmetricEigenvaluesOfLine(const float* a00, const float* a11, const float* a22, const float* a01,
  const float* a02, const float* a12, int n, float* e0, float* e1, float* e2);

} // namespace features
} // namespace sparsevr
