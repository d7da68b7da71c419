#include "vtkSparseVRCommunicator.h"

#include "vtkMultiProcessController.h"

#include <algorithm>
#include <stdexcept>

namespace
{
// MPI counts are ints: large messages go in pieces of at most 1 GiB
constexpr std::size_t Chunk = std::size_t(1) << 30;
// tags of SparseVR's point-to-point messages start here, clear of ParaView's own
constexpr int TagBase = 31700;

void check(int ok, const char* what)
{
  if (!ok)
  {
    throw std::runtime_error(std::string("communication between ranks failed (") + what + ")");
  }
}
} // namespace

vtkSparseVRCommunicator::vtkSparseVRCommunicator(vtkMultiProcessController* controller)
  : Controller(controller)
{
}

int vtkSparseVRCommunicator::rank() const
{
  return this->Controller->GetLocalProcessId();
}

int vtkSparseVRCommunicator::size() const
{
  return this->Controller->GetNumberOfProcesses();
}

std::vector<std::string> vtkSparseVRCommunicator::allGather(const std::string& bytes)
{
  const int n = this->size();
  long long length = static_cast<long long>(bytes.size());
  std::vector<long long> lengths(static_cast<std::size_t>(n), 0);
  check(this->Controller->AllGather(&length, lengths.data(), 1), "all-gather of lengths");
  std::vector<vtkIdType> counts(static_cast<std::size_t>(n)), offsets(static_cast<std::size_t>(n));
  vtkIdType total = 0;
  for (int r = 0; r < n; ++r)
  {
    counts[static_cast<std::size_t>(r)] = static_cast<vtkIdType>(lengths[static_cast<std::size_t>(r)]);
    offsets[static_cast<std::size_t>(r)] = total;
    total += counts[static_cast<std::size_t>(r)];
  }
  std::vector<std::string> all(static_cast<std::size_t>(n));
  if (total > 0)
  {
    std::string buffer(static_cast<std::size_t>(total), '\0');
    check(this->Controller->AllGatherV(bytes.data(), &buffer[0], static_cast<vtkIdType>(bytes.size()), counts.data(),
            offsets.data()),
      "all-gather");
    for (int r = 0; r < n; ++r)
    {
      all[static_cast<std::size_t>(r)] = buffer.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
        static_cast<std::size_t>(counts[static_cast<std::size_t>(r)]));
    }
  }
  return all;
}

std::vector<std::string> vtkSparseVRCommunicator::gather(const std::string& bytes, int root)
{
  const int n = this->size();
  long long length = static_cast<long long>(bytes.size());
  std::vector<long long> lengths(static_cast<std::size_t>(n), 0);
  check(this->Controller->AllGather(&length, lengths.data(), 1), "gather of lengths");
  std::vector<vtkIdType> counts(static_cast<std::size_t>(n)), offsets(static_cast<std::size_t>(n));
  vtkIdType total = 0;
  for (int r = 0; r < n; ++r)
  {
    counts[static_cast<std::size_t>(r)] = static_cast<vtkIdType>(lengths[static_cast<std::size_t>(r)]);
    offsets[static_cast<std::size_t>(r)] = total;
    total += counts[static_cast<std::size_t>(r)];
  }
  std::vector<std::string> all;
  if (total == 0)
  {
    if (this->rank() == root)
    {
      all.resize(static_cast<std::size_t>(n));
    }
    return all;
  }
  std::string buffer(this->rank() == root ? static_cast<std::size_t>(total) : std::size_t(1), '\0');
  check(this->Controller->GatherV(bytes.data(), &buffer[0], static_cast<vtkIdType>(bytes.size()), counts.data(),
          offsets.data(), root),
    "gather");
  if (this->rank() == root)
  {
    all.resize(static_cast<std::size_t>(n));
    for (int r = 0; r < n; ++r)
    {
      all[static_cast<std::size_t>(r)] = buffer.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
        static_cast<std::size_t>(counts[static_cast<std::size_t>(r)]));
    }
  }
  return all;
}

void vtkSparseVRCommunicator::broadcast(std::string& bytes, int root)
{
  long long length = static_cast<long long>(bytes.size());
  check(this->Controller->Broadcast(&length, 1, root), "broadcast of a length");
  bytes.resize(static_cast<std::size_t>(length));
  for (std::size_t at = 0; at < bytes.size(); at += Chunk)
  {
    const std::size_t n = std::min(Chunk, bytes.size() - at);
    check(this->Controller->Broadcast(&bytes[at], static_cast<vtkIdType>(n), root), "broadcast");
  }
}

void vtkSparseVRCommunicator::send(const void* data, std::size_t bytes, int destination, int tag)
{
  const char* p = static_cast<const char*>(data);
  for (std::size_t at = 0; at < bytes; at += Chunk)
  {
    const std::size_t n = std::min(Chunk, bytes - at);
    check(this->Controller->Send(p + at, static_cast<vtkIdType>(n), destination, TagBase + tag), "send");
  }
}

void vtkSparseVRCommunicator::receive(void* data, std::size_t bytes, int source, int tag)
{
  char* p = static_cast<char*>(data);
  for (std::size_t at = 0; at < bytes; at += Chunk)
  {
    const std::size_t n = std::min(Chunk, bytes - at);
    check(this->Controller->Receive(p + at, static_cast<vtkIdType>(n), source, TagBase + tag), "receive");
  }
}
