#include "forest/ForestSerialisation.h"

#include "common/Errors.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>

namespace sparsevr
{
namespace forest
{
namespace
{
constexpr char Magic[16] = { 'S', 'P', 'A', 'R', 'S', 'E', 'V', 'R', '-', 'F', 'O', 'R', 'E', 'S', 'T', '\n' };
constexpr std::uint32_t Version = 1;

static_assert(sizeof(float) == 4 && sizeof(double) == 8, "the format stores IEEE floats");

class Writer
{
public:
  explicit Writer(std::ostream& out)
    : Out(out)
  {
  }
  template <class T>
  void put(T v)
  {
    static_assert(std::is_arithmetic<T>::value, "arithmetic only");
    this->Out.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void put(const std::string& s)
  {
    this->put(static_cast<std::uint32_t>(s.size()));
    this->Out.write(s.data(), static_cast<std::streamsize>(s.size()));
  }
  template <class T>
  void putVector(const std::vector<T>& v)
  {
    this->put(static_cast<std::uint64_t>(v.size()));
    if (!v.empty())
    {
      this->Out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
    }
  }

private:
  std::ostream& Out;
};

class Reader
{
public:
  Reader(std::istream& in, const std::string& fileName, std::uint64_t size)
    : In(in)
    , FileName(fileName)
    , Remaining(size)
  {
  }
  [[noreturn]] void fail(const std::string& why) const
  {
    throw InputError("'" + this->FileName + "' is not a valid SparseVR forest model (" + why +
      "). Save the model again with the Forest Classifier's ModelFileName.");
  }
  void bytes(void* dst, std::uint64_t n)
  {
    if (n > this->Remaining)
    {
      this->fail("the file is truncated");
    }
    this->In.read(static_cast<char*>(dst), static_cast<std::streamsize>(n));
    if (!this->In)
    {
      this->fail("read error");
    }
    this->Remaining -= n;
  }
  template <class T>
  T get()
  {
    T v;
    this->bytes(&v, sizeof(T));
    return v;
  }
  std::string getString()
  {
    const auto n = this->get<std::uint32_t>();
    if (n > this->Remaining)
    {
      this->fail("the file is truncated");
    }
    std::string s(n, '\0');
    if (n)
    {
      this->bytes(&s[0], n);
    }
    return s;
  }
  template <class T>
  std::vector<T> getVector()
  {
    const auto n = this->get<std::uint64_t>();
    if (n > this->Remaining / sizeof(T))
    {
      this->fail("the file is truncated");
    }
    std::vector<T> v(static_cast<std::size_t>(n));
    if (n)
    {
      this->bytes(v.data(), n * sizeof(T));
    }
    return v;
  }
  std::uint64_t remaining() const { return this->Remaining; }

private:
  std::istream& In;
  std::string FileName;
  std::uint64_t Remaining;
};
} // namespace

namespace
{
void writeModel(const ForestModel& model, std::ostream& out)
{
  Writer w(out);
  out.write(Magic, sizeof(Magic));
  w.put(Version);
  // features and their quantiser
  w.put(static_cast<std::uint32_t>(model.quantiser.names.size()));
  for (std::size_t f = 0; f < model.quantiser.names.size(); ++f)
  {
    w.put(model.quantiser.names[f]);
    w.putVector(model.quantiser.edges[f]);
  }
  // classes
  w.put(static_cast<std::int32_t>(model.numberOfClasses));
  w.put(static_cast<std::uint32_t>(model.classNames.size()));
  for (const auto& name : model.classNames)
  {
    w.put(name);
  }
  // how it was trained
  const ForestParameters& p = model.parameters;
  w.put(static_cast<std::int32_t>(p.numberOfTrees));
  w.put(static_cast<std::int32_t>(p.maxDepth));
  w.put(static_cast<std::int32_t>(p.minSamplesLeaf));
  w.put(static_cast<std::int32_t>(p.featuresPerSplit));
  w.put(static_cast<std::uint8_t>(p.balanceClasses ? 1 : 0));
  w.put(static_cast<std::uint64_t>(p.seed));
  w.put(static_cast<std::int32_t>(p.batchTrees));
  w.put(static_cast<std::int32_t>(p.maxTrees));
  w.put(p.oobTolerance);
  w.put(model.oobAccuracy);
  w.putVector(model.oobCurve);
  w.putVector(model.importance);
  w.put(static_cast<std::uint64_t>(model.numberOfSeeds));
  std::vector<std::uint64_t> perClass(model.seedsPerClass.begin(), model.seedsPerClass.end());
  w.putVector(perClass);
  // trees
  w.putVector(model.treeBegin);
  w.putVector(model.treeDepth);
  std::vector<std::uint16_t> feature(model.nodes.size());
  std::vector<std::uint8_t> threshold(model.nodes.size()), leaf(model.nodes.size());
  std::vector<std::uint32_t> child(model.nodes.size());
  for (std::size_t k = 0; k < model.nodes.size(); ++k)
  {
    feature[k] = model.nodes[k].feature;
    threshold[k] = model.nodes[k].threshold;
    leaf[k] = model.nodes[k].leaf;
    child[k] = model.nodes[k].child;
  }
  w.putVector(feature);
  w.putVector(threshold);
  w.putVector(leaf);
  w.putVector(child);
  w.putVector(model.leafValue);
  w.putVector(model.leafValues);
}

ForestModel readModel(std::istream& in, std::uint64_t size, const std::string& fileName);
} // namespace

void saveModel(const ForestModel& model, const std::string& fileName)
{
  std::ofstream out(fileName, std::ios::binary | std::ios::trunc);
  if (!out)
  {
    throw InputError("Cannot write the forest model to '" + fileName +
      "': check that the folder exists and is writable.");
  }
  writeModel(model, out);
  out.flush();
  if (!out)
  {
    throw InputError("Writing the forest model to '" + fileName + "' failed (disk full?).");
  }
}

ForestModel loadModel(const std::string& fileName)
{
  std::ifstream in(fileName, std::ios::binary | std::ios::ate);
  if (!in)
  {
    throw InputError("Cannot open the forest model '" + fileName +
      "'. Give the file a Forest Classifier saved (its ModelFileName).");
  }
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  return readModel(in, size, fileName);
}

std::string modelBytes(const ForestModel& model)
{
  std::ostringstream out(std::ios::binary);
  writeModel(model, out);
  return out.str();
}

ForestModel modelFromBytes(const std::string& bytes, const std::string& origin)
{
  std::istringstream in(bytes, std::ios::binary);
  return readModel(in, bytes.size(), origin);
}

namespace
{
ForestModel readModel(std::istream& in, std::uint64_t size, const std::string& fileName)
{
  Reader r(in, fileName, size);
  char magic[sizeof(Magic)];
  if (size < sizeof(Magic))
  {
    r.fail("too short");
  }
  r.bytes(magic, sizeof(magic));
  if (std::memcmp(magic, Magic, sizeof(Magic)) != 0)
  {
    r.fail("no SPARSEVR-FOREST header");
  }
  const auto version = r.get<std::uint32_t>();
  if (version != Version)
  {
    r.fail("format version " + std::to_string(version) + ", this build reads version " + std::to_string(Version));
  }
  ForestModel m;
  const auto F = r.get<std::uint32_t>();
  if (F == 0 || F > 65535)
  {
    r.fail("bad number of features");
  }
  for (std::uint32_t f = 0; f < F; ++f)
  {
    m.quantiser.names.push_back(r.getString());
    m.quantiser.edges.push_back(r.getVector<float>());
    const auto& e = m.quantiser.edges.back();
    if (e.size() > static_cast<std::size_t>(FeatureQuantiser::MaxEdges))
    {
      r.fail("bad bin edges");
    }
    for (std::size_t k = 1; k < e.size(); ++k)
    {
      if (!(e[k - 1] < e[k]))
      {
        r.fail("bin edges not ascending");
      }
    }
  }
  m.numberOfClasses = r.get<std::int32_t>();
  if (m.numberOfClasses < 2 || m.numberOfClasses > 255)
  {
    r.fail("bad number of classes");
  }
  const auto names = r.get<std::uint32_t>();
  if (names > 255)
  {
    r.fail("bad class names");
  }
  for (std::uint32_t c = 0; c < names; ++c)
  {
    m.classNames.push_back(r.getString());
  }
  ForestParameters& p = m.parameters;
  p.numberOfTrees = r.get<std::int32_t>();
  p.maxDepth = r.get<std::int32_t>();
  p.minSamplesLeaf = r.get<std::int32_t>();
  p.featuresPerSplit = r.get<std::int32_t>();
  p.balanceClasses = r.get<std::uint8_t>() != 0;
  p.seed = r.get<std::uint64_t>();
  p.batchTrees = r.get<std::int32_t>();
  p.maxTrees = r.get<std::int32_t>();
  p.oobTolerance = r.get<double>();
  m.oobAccuracy = r.get<double>();
  m.oobCurve = r.getVector<double>();
  m.importance = r.getVector<double>();
  m.numberOfSeeds = static_cast<std::size_t>(r.get<std::uint64_t>());
  const auto perClass = r.getVector<std::uint64_t>();
  m.seedsPerClass.assign(perClass.begin(), perClass.end());
  m.treeBegin = r.getVector<std::uint32_t>();
  m.treeDepth = r.getVector<std::uint16_t>();
  const auto feature = r.getVector<std::uint16_t>();
  const auto threshold = r.getVector<std::uint8_t>();
  const auto leaf = r.getVector<std::uint8_t>();
  const auto child = r.getVector<std::uint32_t>();
  m.leafValue = r.getVector<std::uint32_t>();
  m.leafValues = r.getVector<float>();

  // everything the predictor follows must stay inside the arrays
  const std::size_t nodes = feature.size();
  if (threshold.size() != nodes || leaf.size() != nodes || child.size() != nodes ||
    m.leafValue.size() != nodes || m.treeBegin.size() < 2 || m.treeDepth.size() + 1 != m.treeBegin.size() ||
    m.treeBegin.front() != 0 || m.treeBegin.back() != nodes || m.importance.size() != F)
  {
    r.fail("inconsistent tree arrays");
  }
  m.nodes.resize(nodes);
  const std::size_t L = static_cast<std::size_t>(m.numberOfClasses);
  for (std::size_t t = 0; t + 1 < m.treeBegin.size(); ++t)
  {
    const std::uint32_t b = m.treeBegin[t], e = m.treeBegin[t + 1];
    if (e <= b)
    {
      r.fail("empty tree");
    }
    for (std::uint32_t k = b; k < e; ++k)
    {
      FlatNode& n = m.nodes[k];
      n.feature = feature[k];
      n.threshold = threshold[k];
      n.leaf = leaf[k];
      n.child = child[k];
      const std::uint32_t local = k - b;
      if (n.leaf > 1)
      {
        r.fail("bad node flag");
      }
      if (n.leaf)
      {
        if (n.child != local || n.threshold != 255 || n.feature != 0 ||
          static_cast<std::size_t>(m.leafValue[k]) + L > m.leafValues.size())
        {
          r.fail("bad leaf");
        }
      }
      // children come after their parent (so every walk ends) and both lie inside the tree
      else if (n.feature >= F || n.child <= local || static_cast<std::uint64_t>(n.child) + 1 >= e - b)
      {
        r.fail("bad split node");
      }
    }
  }
  return m;
}
} // namespace

} // namespace forest
} // namespace sparsevr
