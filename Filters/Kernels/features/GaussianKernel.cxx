#include "features/GaussianKernel.h"

#include "common/Errors.h"

#include <cmath>
#include <string>

namespace sparsevr
{
namespace features
{

int GaussianKernel::radiusFor(double sigma)
{
  return sigma > 0.0 ? static_cast<int>(Truncate * sigma + 0.5) : 0;
}

GaussianKernel::GaussianKernel(double sigma, int order, double unit, bool trivial)
  : Sigma(sigma)
  , Order(order)
{
  if (order < 0 || order > 2)
  {
    throw InputError("internal: Gaussian kernels of order 0, 1 and 2 only (asked for " + std::to_string(order) + ")");
  }
  const int r = trivial ? 0 : radiusFor(sigma);
  this->Radius = r;
  this->HalfDouble.assign(static_cast<std::size_t>(r) + 1, 0.0);
  if (r == 0)
  {
    this->HalfDouble[0] = order == 0 ? 1.0 : 0.0;
  }
  else
  {
    // scipy.ndimage's _gaussian_kernel1d: normalised samples, then the derivative polynomial
    const double s2 = sigma * sigma;
    const double a = -0.5 / s2;
    std::vector<double> phi(static_cast<std::size_t>(r) + 1);
    double sum = 0.0;
    for (int x = -r; x <= r; ++x)
    {
      sum += std::exp(a * static_cast<double>(x) * static_cast<double>(x));
    }
    for (int m = 0; m <= r; ++m)
    {
      phi[static_cast<std::size_t>(m)] = std::exp(a * static_cast<double>(m) * static_cast<double>(m)) / sum;
    }
    const double scale = std::pow(unit, order);
    for (int m = 0; m <= r; ++m)
    {
      const double x = static_cast<double>(m);
      double q = 1.0;
      if (order == 1)
      {
        q = x / s2; // k(-m) = (m / s^2) phi(m): the odd half as the passes use it
      }
      else if (order == 2)
      {
        q = -1.0 / s2 + x * x / (s2 * s2);
      }
      this->HalfDouble[static_cast<std::size_t>(m)] = scale * q * phi[static_cast<std::size_t>(m)];
    }
    if (order == 1)
    {
      this->HalfDouble[0] = 0.0;
    }
  }
  this->Half.assign(this->HalfDouble.begin(), this->HalfDouble.end());
}

std::vector<double> GaussianKernel::full() const
{
  const int r = this->Radius;
  std::vector<double> k(static_cast<std::size_t>(2 * r + 1));
  for (int x = -r; x <= r; ++x)
  {
    const double w = this->HalfDouble[static_cast<std::size_t>(x < 0 ? -x : x)];
    // the odd half holds k(-m); k(x) = -k(-x)
    k[static_cast<std::size_t>(x + r)] = this->odd() ? (x < 0 ? w : -w) : w;
  }
  return k;
}

} // namespace features
} // namespace sparsevr
