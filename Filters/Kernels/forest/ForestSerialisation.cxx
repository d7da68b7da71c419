#include "forest/ForestSerialisation.h"

#include "common/Errors.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <type_traits>

namespace sparsevr
{
namespace forest
{
namespace
{
constexpr char Magic[16] = { 'S', 'P', 'A', 'R', 'S', 'E', 'V', 'R', '-', 'F', 'O', 'R', 'E', 'S', 'T', '\n' };
// 2: the payload's length after the version, and a CRC-32 of everything before it at the end
// (version 1 had neither: 212 of 400 random byte flips of a 13 kB model loaded, 22 of them with
// other labels, as only the tree indices were checked)
constexpr std::uint32_t Version = 2;
constexpr std::uint32_t UncheckedVersion = 1;
constexpr std::size_t HeaderBytes = sizeof(Magic) + sizeof(std::uint32_t) + sizeof(std::uint64_t);
constexpr std::size_t ChecksumBytes = sizeof(std::uint32_t);

std::uint32_t checksumOf(const char* data, std::size_t size)
{
  return static_cast<std::uint32_t>(
    crc32_z(crc32_z(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(data), static_cast<z_size_t>(size)));
}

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
void writePayload(const ForestModel& model, std::ostream& out)
{
  Writer w(out);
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

// the file's bytes: header, payload length, payload, checksum
std::string fileBytes(const ForestModel& model)
{
  std::ostringstream payload(std::ios::binary);
  writePayload(model, payload);
  std::ostringstream out(std::ios::binary);
  Writer w(out);
  out.write(Magic, sizeof(Magic));
  w.put(Version);
  w.put(static_cast<std::uint64_t>(payload.str().size()));
  out << payload.str();
  std::string bytes = out.str();
  const std::uint32_t checksum = checksumOf(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&checksum), sizeof(checksum));
  return bytes;
}

std::uint64_t checkHeader(const std::string& head, std::uint64_t fileSize, const std::string& fileName);
ForestModel readModel(const std::string& bytes, const std::string& fileName);
} // namespace

void saveModel(const ForestModel& model, const std::string& fileName)
{
  std::ofstream out(fileName, std::ios::binary | std::ios::trunc);
  if (!out)
  {
    throw InputError("Cannot write the forest model to '" + fileName +
      "': check that the folder exists and is writable.");
  }
  const std::string bytes = fileBytes(model);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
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
  std::string bytes;
  auto readUpTo = [&](std::uint64_t end) {
    const std::size_t begin = bytes.size();
    bytes.resize(static_cast<std::size_t>(end));
    if (end > begin && !in.read(&bytes[begin], static_cast<std::streamsize>(end - begin)))
    {
      throw InputError("Reading the forest model '" + fileName + "' failed: check that it is a readable file.");
    }
  };
  // the header first: a foreign file (a 10 GB volume named by mistake) is refused unread
  readUpTo(std::min<std::uint64_t>(size, HeaderBytes));
  checkHeader(bytes, size, fileName);
  readUpTo(size);
  return readModel(bytes, fileName);
}

std::string modelBytes(const ForestModel& model)
{
  return fileBytes(model);
}

ForestModel modelFromBytes(const std::string& bytes, const std::string& origin)
{
  return readModel(bytes, origin);
}

namespace
{
// The magic, version and payload length of a file of `fileSize` bytes from its first bytes
// (`head`, up to HeaderBytes): throws InputError naming what does not fit, returns the length.
std::uint64_t checkHeader(const std::string& head, std::uint64_t fileSize, const std::string& fileName)
{
  std::istringstream header(head.substr(0, HeaderBytes), std::ios::binary);
  Reader h(header, fileName, std::min<std::uint64_t>(head.size(), HeaderBytes));
  if (head.size() < sizeof(Magic) || std::memcmp(head.data(), Magic, sizeof(Magic)) != 0)
  {
    h.fail(head.size() < sizeof(Magic) ? "too short for a header: " + std::to_string(fileSize) + " bytes"
                                       : std::string("no SPARSEVR-FOREST header"));
  }
  char magic[sizeof(Magic)];
  h.bytes(magic, sizeof(magic));
  const auto version = h.get<std::uint32_t>();
  if (version == UncheckedVersion)
  {
    throw InputError("'" + fileName + "' is a SparseVR forest model of format version 1, saved before models "
      "carried a checksum, so a damaged file cannot be told from a sound one; this build reads version " +
      std::to_string(Version) + ". Train the forest again and save it with the Forest Classifier's ModelFileName.");
  }
  if (version != Version)
  {
    h.fail("format version " + std::to_string(version) + " (damaged, or written by a newer SparseVR), this build "
      "reads version " + std::to_string(Version));
  }
  const auto payload = h.get<std::uint64_t>();
  const std::uint64_t expected =
    payload > fileSize ? std::numeric_limits<std::uint64_t>::max() : HeaderBytes + payload + ChecksumBytes;
  if (fileSize < expected)
  {
    h.fail("the file is truncated: " + std::to_string(fileSize) + " bytes, its header announces " +
      (expected == std::numeric_limits<std::uint64_t>::max() ? "more than that" : std::to_string(expected)));
  }
  if (fileSize > expected)
  {
    const std::uint64_t extra = fileSize - expected;
    h.fail(std::to_string(extra) + (extra == 1 ? " byte" : " bytes") + " after the model's end");
  }
  return payload;
}

// The header, length and checksum, then the payload's structure: a file that passes the checksum
// was written as it is, the structural checks keep a file written by a faulty writer from being
// followed out of its arrays.
ForestModel readModel(const std::string& bytes, const std::string& fileName)
{
  const std::uint64_t payload = checkHeader(bytes.substr(0, HeaderBytes), bytes.size(), fileName);
  std::istringstream in(bytes.substr(HeaderBytes, static_cast<std::size_t>(payload)), std::ios::binary);
  Reader r(in, fileName, payload);
  std::uint32_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - ChecksumBytes, ChecksumBytes);
  if (stored != checksumOf(bytes.data(), bytes.size() - ChecksumBytes))
  {
    r.fail("its CRC-32 checksum does not match its contents: the file is damaged");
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
  if (r.remaining() != 0)
  {
    r.fail(std::to_string(r.remaining()) + " bytes of the model left unread");
  }
  return m;
}
} // namespace

} // namespace forest
} // namespace sparsevr
