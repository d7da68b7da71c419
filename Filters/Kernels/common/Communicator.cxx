#include "common/Communicator.h"

#include "common/Errors.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>

namespace sparsevr
{
namespace
{
template <class Combine>
void reduce(Communicator& comm, std::vector<double>& values, Combine combine)
{
  if (comm.size() == 1)
  {
    return;
  }
  ByteWriter out;
  out.putVector(values);
  const std::vector<std::string> all = comm.allGather(out.bytes());
  for (std::size_t r = 0; r < all.size(); ++r)
  {
    ByteReader in(all[r]);
    const std::vector<double> theirs = in.getVector<double>();
    if (theirs.size() != values.size())
    {
      throw std::runtime_error("internal: ranks reduced vectors of different lengths");
    }
    if (r == 0)
    {
      values = theirs;
      continue;
    }
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      values[i] = combine(values[i], theirs[i]);
    }
  }
}
} // namespace

std::vector<std::string> Communicator::gather(const std::string& bytes, int root)
{
  std::vector<std::string> all = this->allGather(bytes);
  if (this->rank() != root)
  {
    all.clear();
  }
  return all;
}

void Communicator::allReduceSum(std::vector<double>& values)
{
  reduce(*this, values, [](double a, double b) { return a + b; });
}

void Communicator::allReduceMax(std::vector<double>& values)
{
  reduce(*this, values, [](double a, double b) { return std::max(a, b); });
}

void Communicator::allReduceMin(std::vector<double>& values)
{
  reduce(*this, values, [](double a, double b) { return std::min(a, b); });
}

double Communicator::allReduceSum(double value)
{
  std::vector<double> v{ value };
  this->allReduceSum(v);
  return v[0];
}

double Communicator::allReduceMax(double value)
{
  std::vector<double> v{ value };
  this->allReduceMax(v);
  return v[0];
}

double Communicator::allReduceMin(double value)
{
  std::vector<double> v{ value };
  this->allReduceMin(v);
  return v[0];
}

std::uint64_t Communicator::allReduceSum(std::uint64_t value)
{
  if (this->size() == 1)
  {
    return value;
  }
  ByteWriter out;
  out.put(value);
  std::uint64_t total = 0;
  for (const std::string& bytes : this->allGather(out.bytes()))
  {
    ByteReader in(bytes);
    total += in.get<std::uint64_t>();
  }
  return total;
}

bool Communicator::allTrue(bool value)
{
  return this->allReduceMin(value ? 1.0 : 0.0) > 0.5;
}

bool Communicator::anyTrue(bool value)
{
  return this->allReduceMax(value ? 1.0 : 0.0) > 0.5;
}

std::string Communicator::agree(const std::string& localError)
{
  if (this->size() == 1)
  {
    return localError;
  }
  const std::vector<std::string> all = this->allGather(localError);
  std::vector<std::string> order;
  std::map<std::string, std::vector<int>> ranksOf;
  for (std::size_t r = 0; r < all.size(); ++r)
  {
    if (all[r].empty())
    {
      continue;
    }
    if (!ranksOf.count(all[r]))
    {
      order.push_back(all[r]);
    }
    ranksOf[all[r]].push_back(static_cast<int>(r));
  }
  std::string text;
  for (const std::string& message : order)
  {
    const std::vector<int>& ranks = ranksOf[message];
    std::ostringstream line;
    if (static_cast<int>(ranks.size()) != this->size())
    {
      line << (ranks.size() == 1 ? "Rank " : "Ranks ");
      for (std::size_t i = 0; i < ranks.size(); ++i)
      {
        line << (i == 0 ? "" : ", ") << ranks[i];
      }
      line << " of " << this->size() << ": ";
    }
    line << message;
    text += (text.empty() ? "" : "\n") + line.str();
  }
  return text;
}

void Communicator::raiseIfAny(const std::string& localError)
{
  const std::string text = this->agree(localError);
  if (!text.empty())
  {
    throw InputError(text);
  }
}

void SerialCommunicator::send(const void*, std::size_t, int, int)
{
  throw std::logic_error("internal: a single process has no other rank to send to");
}

void SerialCommunicator::receive(void*, std::size_t, int, int)
{
  throw std::logic_error("internal: a single process has no other rank to receive from");
}

void ByteReader::read(void* out, std::size_t n)
{
  if (this->Position + n > this->Bytes.size())
  {
    throw std::runtime_error("internal: a message between ranks ended early");
  }
  std::memcpy(out, this->Bytes.data() + this->Position, n);
  this->Position += n;
}

} // namespace sparsevr
