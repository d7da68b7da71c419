#pragma once
// Which classes are "background": the class users do not want to see or score. A class is
// background when it is named "background", "outside" or "other" (case and surrounding blanks
// ignored); when the data names no class, class 1 is (SparseVR's convention, and the scenes').

#include <algorithm>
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

// Names of classes 1..numberOfClasses that tell every class apart, the one rule the forest's
// arrays and LabelNames, Classification Accuracy's rows and columns and the Probabilistic
// Volume's classes follow: names[c-1] where given and not blank, else `unnamedPrefix` + c
// ("class3"); a name a lower class already has gets "_<c>" appended (LabelNames "bg, same,
// same" give bg, same, same_3), so two classes never share an array, a column or a legend.
inline std::vector<std::string> uniqueClassNames(
  const std::vector<std::string>& names, int numberOfClasses, const std::string& unnamedPrefix = "class")
{
  std::vector<std::string> unique;
  for (int c = 1; c <= numberOfClasses; ++c)
  {
    const std::size_t i = static_cast<std::size_t>(c - 1);
    const bool given = i < names.size() &&
      std::any_of(names[i].begin(), names[i].end(), [](char ch) { return !std::isspace(static_cast<unsigned char>(ch)); });
    std::string name = given ? names[i] : unnamedPrefix + std::to_string(c);
    const std::string base = name;
    for (int extra = 0; std::find(unique.begin(), unique.end(), name) != unique.end(); ++extra)
    {
      name = base + "_" + std::to_string(c) + (extra ? "_" + std::to_string(extra) : std::string());
    }
    unique.push_back(name);
  }
  return unique;
}

// A sentence naming the classes whose names uniqueClassNames had to change ("" when none did).
inline std::string renamedClassesNotice(const std::vector<std::string>& names, const std::vector<std::string>& unique)
{
  std::string notice;
  for (std::size_t i = 0; i < unique.size() && i < names.size(); ++i)
  {
    if (!names[i].empty() && names[i] != unique[i])
    {
      notice += (notice.empty() ? "" : ", ") + std::string("class ") + std::to_string(i + 1) + " '" + names[i] +
        "' is called '" + unique[i] + "'";
    }
  }
  if (notice.empty())
  {
    return notice;
  }
  return "LabelNames gives two classes the same name, so that no class is lost: " + notice +
    " in the output. Give every class its own name to choose the names yourself.";
}

} // namespace sparsevr
