#pragma once
// N "ranks" as threads of one test process, so the distributed kernels are tested against a
// single process without MPI: runRanks(n, f) calls f(comm) on n threads, each with its own rank.

#include "common/Communicator.h"

#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <vector>

namespace sparsevr
{
namespace multirank
{

class ThreadGroup
{
public:
  explicit ThreadGroup(int n)
    : N(n)
    , Slots(static_cast<std::size_t>(n))
  {
  }

  std::vector<std::string> allGather(int rank, const std::string& bytes)
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    this->Slots[static_cast<std::size_t>(rank)] = bytes;
    const std::uint64_t generation = this->Generation;
    if (++this->Arrived == this->N)
    {
      this->Result = this->Slots;
      this->Arrived = 0;
      ++this->Generation;
      this->Changed.notify_all();
    }
    else
    {
      this->Changed.wait(lock, [&] { return this->Generation != generation; });
    }
    return this->Result;
  }

  void send(int from, int to, int tag, const void* data, std::size_t bytes)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Mail[std::make_tuple(from, to, tag)].emplace_back(static_cast<const char*>(data), bytes);
    this->Changed.notify_all();
  }

  void receive(int from, int to, int tag, void* data, std::size_t bytes)
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    auto& box = this->Mail[std::make_tuple(from, to, tag)];
    this->Changed.wait(lock, [&] { return !box.empty(); });
    if (box.front().size() != bytes)
    {
      throw std::runtime_error("test communicator: message of another length");
    }
    std::memcpy(data, box.front().data(), bytes);
    box.pop_front();
  }

  int size() const { return this->N; }

private:
  int N;
  std::mutex Mutex;
  std::condition_variable Changed;
  std::vector<std::string> Slots, Result;
  int Arrived = 0;
  std::uint64_t Generation = 0;
  std::map<std::tuple<int, int, int>, std::deque<std::string>> Mail;
};

class ThreadCommunicator final : public Communicator
{
public:
  ThreadCommunicator(ThreadGroup& group, int rank)
    : Group(group)
    , Rank(rank)
  {
  }
  int rank() const override { return this->Rank; }
  int size() const override { return this->Group.size(); }
  std::vector<std::string> allGather(const std::string& bytes) override { return this->Group.allGather(this->Rank, bytes); }
  void broadcast(std::string& bytes, int root) override
  {
    const auto all = this->Group.allGather(this->Rank, this->Rank == root ? bytes : std::string());
    bytes = all[static_cast<std::size_t>(root)];
  }
  void send(const void* data, std::size_t bytes, int destination, int tag) override
  {
    this->Group.send(this->Rank, destination, tag, data, bytes);
  }
  void receive(void* data, std::size_t bytes, int source, int tag) override
  {
    this->Group.receive(source, this->Rank, tag, data, bytes);
  }

private:
  ThreadGroup& Group;
  int Rank;
};

// Runs f on n ranks (threads) and rethrows the first exception one of them threw.
inline void runRanks(int n, const std::function<void(Communicator&)>& f)
{
  ThreadGroup group(n);
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
  std::vector<std::thread> threads;
  for (int r = 0; r < n; ++r)
  {
    threads.emplace_back([&, r] {
      ThreadCommunicator comm(group, r);
      try
      {
        f(comm);
      }
      catch (...)
      {
        errors[static_cast<std::size_t>(r)] = std::current_exception();
      }
    });
  }
  for (auto& t : threads)
  {
    t.join();
  }
  for (auto& e : errors)
  {
    if (e)
    {
      std::rethrow_exception(e);
    }
  }
}

} // namespace multirank
} // namespace sparsevr
