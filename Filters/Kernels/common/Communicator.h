#pragma once
// The few collective operations SparseVR's distributed kernels need, without MPI or VTK: the VTK
// adapters implement it over vtkMultiProcessController (MPI under pvbatch/pvserver), the unit
// tests over threads, and a single process uses SerialCommunicator.
//
// Every rank must call the same collectives in the same order. Reductions are gathers followed
// by a sum in rank order on every rank, so every rank holds bit-identical results (an MPI
// all-reduce may add in a different order on different ranks) and they depend only on the
// number of ranks, never on timing.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sparsevr
{

class Communicator
{
public:
  virtual ~Communicator() = default;

  virtual int rank() const = 0;
  virtual int size() const = 0;

  /// Every rank's bytes, in rank order, on every rank.
  virtual std::vector<std::string> allGather(const std::string& bytes) = 0;
  /// Every rank's bytes on `root` (in rank order); the other ranks get an empty list.
  virtual std::vector<std::string> gather(const std::string& bytes, int root);
  /// `bytes` of `root` on every rank.
  virtual void broadcast(std::string& bytes, int root) = 0;
  /// Point to point, for halo exchanges: a send is matched by exactly one receive of the same
  /// length and tag. Blocking; callers order their pairs so that no cycle waits.
  virtual void send(const void* data, std::size_t bytes, int destination, int tag) = 0;
  virtual void receive(void* data, std::size_t bytes, int source, int tag) = 0;

  // Helpers built on the above.
  void allReduceSum(std::vector<double>& values);
  void allReduceMax(std::vector<double>& values);
  void allReduceMin(std::vector<double>& values);
  double allReduceSum(double value);
  double allReduceMax(double value);
  double allReduceMin(double value);
  std::uint64_t allReduceSum(std::uint64_t value);
  /// True on every rank when `value` is true on every rank.
  bool allTrue(bool value);
  /// True on every rank when `value` is true on some rank.
  bool anyTrue(bool value);
  void barrier() { this->allGather(std::string()); }

  /// Collective agreement on failure, so that no rank waits in a later collective for a rank
  /// that gave up: every rank passes its own message (empty = fine) and gets the same text,
  /// empty when every rank is fine, else each distinct message once, one per line, as is when
  /// every rank has it and prefixed with the ranks that have it otherwise ("Rank 1 of 3: ...").
  std::string agree(const std::string& localError);
  /// agree(), then InputError with that text on every rank when it is not empty.
  void raiseIfAny(const std::string& localError);
};

/// Point-to-point exchanges with every other rank, safe with blocking sends: the pairs (a, b),
/// a < b, are visited in one global order, and in each the lower rank sends first, so no two
/// ranks ever wait for each other in a cycle. sendTo(other) and receiveFrom(other) are called
/// once per other rank, in that order for the lower rank of a pair and the reverse for the other.
template <class SendTo, class ReceiveFrom>
void exchangeWithEveryRank(Communicator& comm, const SendTo& sendTo, const ReceiveFrom& receiveFrom)
{
  const int me = comm.rank();
  for (int a = 0; a < comm.size(); ++a)
  {
    for (int b = a + 1; b < comm.size(); ++b)
    {
      if (me == a)
      {
        sendTo(b);
        receiveFrom(b);
      }
      else if (me == b)
      {
        receiveFrom(a);
        sendTo(a);
      }
    }
  }
}

/// One process: rank 0 of 1.
class SerialCommunicator final : public Communicator
{
public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::vector<std::string> allGather(const std::string& bytes) override { return { bytes }; }
  void broadcast(std::string&, int) override {}
  void send(const void*, std::size_t, int, int) override;
  void receive(void*, std::size_t, int, int) override;
};

/// Packing of plain values and vectors into byte strings for the collectives.
class ByteWriter
{
public:
  template <class T>
  ByteWriter& put(const T& value)
  {
    this->Bytes.append(reinterpret_cast<const char*>(&value), sizeof(T));
    return *this;
  }
  template <class T>
  ByteWriter& putVector(const std::vector<T>& values)
  {
    this->put(static_cast<std::uint64_t>(values.size()));
    if (!values.empty())
    {
      this->Bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    }
    return *this;
  }
  ByteWriter& putString(const std::string& text)
  {
    this->put(static_cast<std::uint64_t>(text.size()));
    this->Bytes += text;
    return *this;
  }
  const std::string& bytes() const { return this->Bytes; }
  std::string take() { return std::move(this->Bytes); }

private:
  std::string Bytes;
};

/// Reads what ByteWriter wrote, in the same order; throws std::runtime_error past the end.
class ByteReader
{
public:
  explicit ByteReader(const std::string& bytes)
    : Bytes(bytes)
  {
  }
  template <class T>
  T get()
  {
    T value;
    this->read(&value, sizeof(T));
    return value;
  }
  template <class T>
  std::vector<T> getVector()
  {
    const std::uint64_t n = this->get<std::uint64_t>();
    std::vector<T> values(static_cast<std::size_t>(n));
    if (n > 0)
    {
      this->read(values.data(), static_cast<std::size_t>(n) * sizeof(T));
    }
    return values;
  }
  std::string getString()
  {
    const std::uint64_t n = this->get<std::uint64_t>();
    std::string text(static_cast<std::size_t>(n), '\0');
    if (n > 0)
    {
      this->read(&text[0], static_cast<std::size_t>(n));
    }
    return text;
  }
  bool atEnd() const { return this->Position == this->Bytes.size(); }

private:
  void read(void* out, std::size_t n);
  const std::string& Bytes;
  std::size_t Position = 0;
};

} // namespace sparsevr
