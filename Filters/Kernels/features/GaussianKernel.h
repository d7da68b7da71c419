#pragma once
// One-dimensional sampled Gaussian derivative kernels, defined exactly as scipy.ndimage defines
// them (gaussian_filter1d with truncate 4): radius int(4 sigma + 0.5), the sampled Gaussian
// normalised to sum 1, and the derivative kernels the analytic derivative polynomial times those
// normalised samples. They are not moment-corrected (VIGRA's are: its second-derivative kernel
// sums to 0 and its first-derivative kernel answers 1 to a unit ramp); matching scipy keeps the
// filter bank equal to the reference pipeline the team compares with (README: Filter Bank
// Features, "Where ilastik differs").
//
// Convolution with the kernel k (not correlation): out[i] = sum_x k(x) in[i - x]. Orders 0 and 2
// are even, order 1 is odd, so a kernel is stored as its half w[0..radius]:
//   even: out[i] = w[0] in[i] + sum_m w[m] (in[i + m] + in[i - m])
//   odd:  out[i] =              sum_m w[m] (in[i + m] - in[i - m]),  w[m] = k(-m) = m/s^2 phi(m)
// which is how scipy's correlate1d evaluates symmetric kernels too (half the multiplications).

#include <vector>

namespace sparsevr
{
namespace features
{

class GaussianKernel
{
public:
  /// scipy.ndimage's truncation, in standard deviations
  static constexpr double Truncate = 4.0;

  /// scipy's radius for a standard deviation: int(4 sigma + 0.5)
  static int radiusFor(double sigma);

  GaussianKernel() = default;
  /**
   * Kernel of derivative `order` (0, 1 or 2) at `sigma` voxels, each weight multiplied by
   * `unit`^order (derivatives per `1/unit` voxels, for scales given in other units than the
   * voxel). A sigma whose radius is 0 (sigma < 0.125) or an axis one voxel long (`trivial`)
   * gives the identity for order 0 and zero for orders 1 and 2: the axis is not filtered.
   */
  GaussianKernel(double sigma, int order, double unit = 1.0, bool trivial = false);

  int radius() const { return this->Radius; }
  int order() const { return this->Order; }
  bool odd() const { return (this->Order & 1) != 0; }
  double sigma() const { return this->Sigma; }
  /// half weights w[0..radius] in float (what the passes use) and double (for tests)
  const std::vector<float>& half() const { return this->Half; }
  const std::vector<double>& halfDouble() const { return this->HalfDouble; }
  /// the full kernel k(x), x = -radius..radius, in double
  std::vector<double> full() const;

private:
  double Sigma = 0.0;
  int Order = 0;
  int Radius = 0;
  std::vector<float> Half{ 1.0f };
  std::vector<double> HalfDouble{ 1.0 };
};

} // namespace features
} // namespace sparsevr
