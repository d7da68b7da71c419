// The Hierarchical CSC Features filter's defaults live in csc::filterDefaults(); its properties
// start from them, and this test checks that the XML's default_values (what ParaView's panel and
// Python set) say the same.

#include "csc/HierarchicalCSC.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace sparsevr::csc;

namespace
{
std::string xmlText()
{
  std::ifstream in(SPARSEVR_CSC_XML);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// the default_values of the property element named `name` (its opening tag)
std::vector<double> xmlDefaults(const std::string& xml, const std::string& name)
{
  const std::size_t at = xml.find("VectorProperty name=\"" + name + "\"");
  if (at == std::string::npos)
  {
    ADD_FAILURE() << "no property " << name << " in " << SPARSEVR_CSC_XML;
    return {};
  }
  const std::size_t end = xml.find('>', at);
  const std::size_t key = xml.find("default_values=\"", at);
  if (key == std::string::npos || key > end)
  {
    ADD_FAILURE() << "property " << name << " has no default_values";
    return {};
  }
  const std::size_t first = key + std::string("default_values=\"").size();
  std::istringstream values(xml.substr(first, xml.find('"', first) - first));
  std::vector<double> out;
  for (double v; values >> v;)
  {
    out.push_back(v);
  }
  return out;
}
} // namespace

TEST(CSCDefaults, XmlDefaultsAreTheFilterDefaults)
{
  const std::string xml = xmlText();
  ASSERT_FALSE(xml.empty()) << "cannot read " << SPARSEVR_CSC_XML;
  const HierarchicalParameters d = filterDefaults();
  std::vector<double> sizes(d.filterSizes.begin(), d.filterSizes.end());
  const std::vector<std::pair<std::string, std::vector<double>>> expected = {
    { "Levels", { static_cast<double>(d.levels) } },
    { "AtomsPerLevel", { static_cast<double>(d.atoms) } },
    { "FilterSizes", sizes },
    { "Lambda", { d.lambda } },
    { "Rho", { d.rho } },
    { "Relaxation", { d.relaxation } },
    { "LearningIterations", { static_cast<double>(d.learningIterations) } },
    { "CodingIterations", { static_cast<double>(d.codingIterations) } },
    { "Tolerance", { d.tolerance } },
    { "BlackoutFraction", { d.blackoutFraction } },
    { "Boundary", { static_cast<double>(static_cast<int>(d.boundary)) } },
    { "LevelResolution", { static_cast<double>(static_cast<int>(d.levelResolution)) } },
    { "Responses", { static_cast<double>(static_cast<int>(d.responses)) } },
    { "InitialAtoms", { d.patchInitialisation ? 1.0 : 0.0 } },
    { "Normalize", { d.normalize ? 1.0 : 0.0 } },
    { "Hierarchical", { d.hierarchical ? 1.0 : 0.0 } },
    { "RandomSeed", { static_cast<double>(d.seed) } },
    { "LearningVoxels", { static_cast<double>(d.learningVoxels) } },
  };
  for (const auto& property : expected)
  {
    EXPECT_EQ(xmlDefaults(xml, property.first), property.second) << property.first;
  }
}
