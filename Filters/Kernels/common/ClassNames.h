#pragma once
// Which classes are "background": the class users do not want to see or score. A class is
// background when it is named "background", "outside" or "other" (case and surrounding blanks
// ignored); when the data names no class, class 1 is (SparseVR's convention, and the scenes').

#include <cctype>
#include <string>
#include <vector>

namespace sparsevr
{

inline bool isBackgroundName(const std::string& name)
{
  std::size_t b = 0, e = name.size();
  while (b < e && std::isspace(static_cast<unsigned char>(name[b])))
    ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(name[e - 1])))
    --e;
  std::string n;
  for (std::size_t i = b; i < e; ++i)
  {
    n += static_cast<char>(std::tolower(static_cast<unsigned char>(name[i])));
  }
  return n == "background" || n == "outside" || n == "other";
}

// Entry c-1 is true when class c (1..numberOfClasses) is background; `names[c-1]` names class c.
inline std::vector<bool> backgroundClasses(const std::vector<std::string>& names, int numberOfClasses)
{
  std::vector<bool> background(static_cast<std::size_t>(numberOfClasses > 0 ? numberOfClasses : 0), false);
  if (names.empty())
  {
    if (!background.empty())
    {
      background[0] = true;
    }
    return background;
  }
  for (std::size_t c = 0; c < background.size() && c < names.size(); ++c)
  {
    background[c] = isBackgroundName(names[c]);
  }
  return background;
}

} // namespace sparsevr
