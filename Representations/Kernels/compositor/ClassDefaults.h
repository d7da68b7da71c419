#pragma once
// Default transfer functions of the Probabilistic Volume (the paper's, section 4.5): a constant,
// distinct colour per class and a linear opacity ramp TableAlpha(p) = p, except for a
// background class, which starts fully transparent. One place decides them, so the server-side
// fallback, the lookup tables the client creates and the Python helper agree. Which names mean
// "background" is decided in common/ClassNames.h, shared with Classification Accuracy.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace sparsevr
{
namespace compositor
{

struct ClassDefault
{
  bool background = false;
  std::array<float, 3> color{ 0.0f, 0.0f, 0.0f };
  float maxOpacity = 1.0f; // TableAlpha(p) = maxOpacity * p; 0 for a background class
};

// Defaults for classes 1..L in label order. `classNames[n]` names class n+1; `namesGiven` is
// false when the data carries no class names (no LabelNames); then, or when class 1 only has a
// placeholder name such as "class 1", class 1 is taken as the background (SparseVR's convention). Foreground classes take the colours of a
// qualitative palette in label order (cycling after 10 classes); background classes are grey.
std::vector<ClassDefault> defaultClassTransferFunctions(
  const std::vector<std::string>& classNames, bool namesGiven);

// The palette: colour of the k-th foreground class (k = 0, 1, ...), and the background grey.
std::array<float, 3> foregroundColor(std::size_t k);
std::array<float, 3> backgroundColor();

} // namespace compositor
} // namespace sparsevr
