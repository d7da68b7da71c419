#include "features/ValueRange.h"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sparsevr
{
namespace features
{

double largestFloat()
{
  return static_cast<double>(FLT_MAX);
}

double remedyFactor(double peak, int degree)
{
  // the factor f with f^degree * peak <= FLT_MAX / 2, rounded down to a power of ten (the margin
  // covers a feature that is not exactly homogeneous in the input, e.g. through rounding)
  const double bound = std::pow(0.5 * largestFloat() / peak, 1.0 / degree);
  return std::pow(10.0, std::floor(std::log10(bound)));
}

std::string formatFactor(double factor)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "1e%+d", static_cast<int>(std::lround(std::log10(factor))));
  std::string s = buffer;
  return s == "1e+0" ? "1" : (s[2] == '+' ? "1e" + s.substr(3) : s);
}

std::string formatMagnitude(double value)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", value);
  return buffer;
}

std::string floatInputRangeError(const char* filter, const std::string& arrayName, const char* role, double largest)
{
  if (!(largest > largestFloat()))
  {
    return std::string();
  }
  std::ostringstream msg;
  msg << "The " << role << " array '" << arrayName << "' reaches " << formatMagnitude(largest) << ", beyond the largest float ("
      << formatMagnitude(largestFloat()) << ") " << filter
      << " computes in: multiply it by " << formatFactor(remedyFactor(largest, 1))
      << " or less first (e.g. with the Calculator).";
  return msg.str();
}

} // namespace features
} // namespace sparsevr
