#pragma once
// What the feature kernels do about values near the ends of float's range. The features are
// stored as float (3.4e38 at most, 1.2e-38 the smallest normal number), and some grow faster than
// the input: the structure tensor as the square of the gradients (a gradient of 1.9e19 already
// overflows its products), derivatives in world units as 1 / spacing. A finite input must give
// finite features or a message that names the range and what would work; these are the shared
// pieces of those messages.

#include <string>

namespace sparsevr
{
namespace features
{

/// The largest finite float, which a feature array can hold.
double largestFloat();

/// The power of ten f (1e-12, 0.01, ...) such that multiplying the input by f brings a feature that
/// reaches `peak` and grows as the input's power `degree` (1: linear, 2: quadratic) to at most
/// half of largestFloat(): the factor a message proposes.
double remedyFactor(double peak, int degree);

/// "1e-12": a power of ten as messages write it.
std::string formatFactor(double factor);

/// "6.2e+30": a magnitude as messages write it (three significant digits).
std::string formatMagnitude(double value);

/// Empty, or the message for an input array whose values reach `largest` (> largestFloat()),
/// beyond the float the filter `filter` computes in: names the array (`role` the property that
/// chose it) and the factor that would bring it into range.
std::string floatInputRangeError(const char* filter, const std::string& arrayName, const char* role, double largest);

} // namespace features
} // namespace sparsevr
