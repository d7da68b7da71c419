#pragma once
// How classes are named (uniqueClassNames), how their probability arrays are named
// (classArrayNames), and which classes are "background": the class users do not want to see or
// score. A class is background when it is named "background", "outside" or "other" (case and
// surrounding blanks ignored); when the data names no class, class 1 is (SparseVR's convention,
// and the scenes').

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

// True when `name` has a character other than a blank: a blank name ("", "  ") names no class.
inline bool isGivenName(const std::string& name)
{
  return std::any_of(name.begin(), name.end(), [](char ch) { return !std::isspace(static_cast<unsigned char>(ch)); });
}

// `base`, or, when an entry of `taken` has it already, base + "_<c>" (then base + "_<c>_1", ...):
// how class c is told apart from the lower classes, for its name and for its array name alike.
inline std::string distinctName(const std::string& base, int c, const std::vector<std::string>& taken)
{
  std::string name = base;
  for (int extra = 0; std::find(taken.begin(), taken.end(), name) != taken.end(); ++extra)
  {
    name = base + "_" + std::to_string(c) + (extra ? "_" + std::to_string(extra) : std::string());
  }
  return name;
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
    const bool given = i < names.size() && isGivenName(names[i]);
    unique.push_back(distinctName(given ? names[i] : unnamedPrefix + std::to_string(c), c, unique));
  }
  return unique;
}

// The part of an array name that stands for a class name: ASCII letters, digits and '_' kept,
// other ASCII characters '_', every other character (UTF-8) "U" and its code point in at least
// four hex digits ("Zähne" -> "ZU00E4hne", "骨" -> "U9AA8"), a byte that is not UTF-8 "X" and
// two hex digits. Only [A-Za-z0-9_] is kept because ParaView registers a lookup table under the
// array name with every other character dropped (vtkSMCoreUtilities::SanitizeName: "Probability_骨"
// and "Probability_肉" both give "Probability_"), so two classes would share one colour map.
inline std::string classArraySuffix(const std::string& name)
{
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (std::size_t i = 0; i < name.size();)
  {
    const unsigned char b = static_cast<unsigned char>(name[i]);
    if (b < 0x80)
    {
      // explicit ranges, not std::isalnum: the GUI's locale must not change an array's name
      const bool kept = (b >= 'A' && b <= 'Z') || (b >= 'a' && b <= 'z') || (b >= '0' && b <= '9') || b == '_';
      out += kept ? static_cast<char>(b) : '_';
      ++i;
      continue;
    }
    // a UTF-8 sequence: its length from the lead byte, then continuation bytes 10xxxxxx
    const std::size_t length = (b & 0xE0) == 0xC0 ? 2 : (b & 0xF0) == 0xE0 ? 3 : (b & 0xF8) == 0xF0 ? 4 : 0;
    unsigned long code = length == 2 ? (b & 0x1Fu) : length == 3 ? (b & 0x0Fu) : (b & 0x07u);
    bool valid = length > 0 && i + length <= name.size();
    for (std::size_t k = 1; valid && k < length; ++k)
    {
      const unsigned char next = static_cast<unsigned char>(name[i + k]);
      valid = (next & 0xC0) == 0x80;
      code = (code << 6) | (next & 0x3Fu);
    }
    if (!valid)
    {
      out += std::string("X") + hex[b >> 4] + hex[b & 0xF];
      ++i;
      continue;
    }
    std::string digits;
    for (unsigned long v = code; v > 0 || digits.size() < 4; v >>= 4)
    {
      digits.insert(digits.begin(), hex[v & 0xF]);
    }
    out += "U" + digits;
    i += length;
  }
  return out;
}

// The probability array of each class 1..numberOfClasses: prefix + classArraySuffix of its
// uniqueClassNames name, made distinct as the names are (distinctName: a suffix a lower class
// has gets "_<c>"), so names that map alike ("a b", "a-b", "a_b") keep one array each. Class c's
// array depends on classes 1..c only, so a list with more classes names the first ones alike.
// Every component that names or finds a class's array calls this: the Forest Classifier and
// Apply Forest write the arrays, the Probabilistic Volume pairs LabelNames with them (and tells
// the Python helper), the painting panel finds each class's lookup table.
inline std::vector<std::string> classArrayNames(
  const std::vector<std::string>& names, int numberOfClasses, const std::string& prefix = "Probability_")
{
  std::vector<std::string> arrays;
  const std::vector<std::string> unique = uniqueClassNames(names, numberOfClasses);
  for (std::size_t i = 0; i < unique.size(); ++i)
  {
    arrays.push_back(distinctName(prefix + classArraySuffix(unique[i]), static_cast<int>(i + 1), arrays));
  }
  return arrays;
}

// A sentence naming the classes whose names uniqueClassNames had to change ("" when none did).
inline std::string renamedClassesNotice(const std::vector<std::string>& names, const std::vector<std::string>& unique)
{
  std::string notice;
  for (std::size_t i = 0; i < unique.size() && i < names.size(); ++i)
  {
    // a blank name is no name: it becomes "class<c>" silently, as an empty one does
    if (isGivenName(names[i]) && names[i] != unique[i])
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
