#pragma once
// Which arrays hold answers rather than data: labels, seeds, ground truth and a classifier's
// outputs. Features computed from them would read the answer (a forest trained on TrueLabel
// scores perfectly and means nothing), so SparseVR never picks such an array by default; it uses
// one only when the user names it.

#include <cctype>
#include <string>

namespace sparsevr
{

inline std::string lowerCase(const std::string& text)
{
  std::string lower;
  for (const char c : text)
  {
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return lower;
}

// True for Label, TrueLabel, Labels, LabelNames, Seeds, SeedArray, Scribble, Probability_<class>,
// Uncertainty, Confidence, and VTK's own bookkeeping arrays (vtkGhostType, vtkValidPointMask).
inline bool isAnswerArrayName(const std::string& name)
{
  const std::string n = lowerCase(name);
  if (n.find("label") != std::string::npos || n.find("seed") != std::string::npos ||
    n.find("scribble") != std::string::npos || n.find("truth") != std::string::npos)
  {
    return true;
  }
  if (n.compare(0, 11, "probability") == 0 || n == "uncertainty" || n == "confidence")
  {
    return true;
  }
  return n.compare(0, 3, "vtk") == 0;
}

} // namespace sparsevr
