#include "compositor/ClassDefaults.h"

#include "common/ClassNames.h"

#include <cctype>

namespace sparsevr
{
namespace compositor
{

namespace
{
std::string normalised(const std::string& name)
{
  std::size_t b = 0, e = name.size();
  while (b < e && std::isspace(static_cast<unsigned char>(name[b])))
    ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(name[e - 1])))
    --e;
  std::string out;
  for (std::size_t i = b; i < e; ++i)
  {
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(name[i])));
  }
  return out;
}

// ColorBrewer "Set1" (9 colours, Brewer 2002, designed to be told apart) with its yellow darkened
// to stay visible on white, plus a teal: distinct hues in a fixed order.
constexpr std::array<std::array<float, 3>, 10> Palette = { {
  { 0.894f, 0.102f, 0.110f }, // red
  { 0.216f, 0.494f, 0.722f }, // blue
  { 0.302f, 0.686f, 0.290f }, // green
  { 0.596f, 0.306f, 0.639f }, // purple
  { 1.000f, 0.498f, 0.000f }, // orange
  { 0.850f, 0.780f, 0.150f }, // dark yellow
  { 0.651f, 0.337f, 0.157f }, // brown
  { 0.969f, 0.506f, 0.749f }, // pink
  { 0.100f, 0.650f, 0.650f }, // teal
  { 0.400f, 0.400f, 0.400f }, // dark grey
} };

// Names a tool makes up for class 1 when it has none ("class 1" is what SparseVR's filters write).
bool isPlaceholderNameOfClassOne(const std::string& name)
{
  const std::string n = normalised(name);
  for (const char* placeholder : { "1", "class 1", "class1", "class_1", "label 1", "label1", "label_1" })
  {
    if (n == placeholder)
    {
      return true;
    }
  }
  return false;
}
} // namespace

std::array<float, 3> foregroundColor(std::size_t k)
{
  return Palette[k % Palette.size()];
}

std::array<float, 3> backgroundColor()
{
  return { 0.6f, 0.6f, 0.6f };
}

std::vector<ClassDefault> defaultClassTransferFunctions(
  const std::vector<std::string>& classNames, bool namesGiven)
{
  std::vector<ClassDefault> defaults(classNames.size());
  std::size_t foreground = 0;
  for (std::size_t n = 0; n < classNames.size(); ++n)
  {
    const bool background = sparsevr::isBackgroundName(classNames[n]) ||
      (n == 0 && (!namesGiven || isPlaceholderNameOfClassOne(classNames[n])));
    defaults[n].background = background;
    defaults[n].color = background ? backgroundColor() : foregroundColor(foreground++);
    defaults[n].maxOpacity = background ? 0.0f : 1.0f;
  }
  return defaults;
}

} // namespace compositor
} // namespace sparsevr
