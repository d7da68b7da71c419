#pragma once
// OpenMP helpers whose results do not depend on the number of threads: reductions are done over
// fixed-size chunks, each summed in double in index order, and the chunk sums are added in chunk
// order. Floating-point addition is not associative, so an ordinary "reduction(+:...)" would
// make adaptive solvers (whose step sizes depend on norms) diverge between thread counts.

#include <array>
#include <cstddef>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sparsevr
{

inline int maxThreads()
{
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

// Sets the OpenMP thread count for the lifetime of the object (0 or less keeps the current one).
class ScopedThreadCount
{
public:
  explicit ScopedThreadCount(int n)
    : Previous(maxThreads())
  {
#ifdef _OPENMP
    if (n > 0)
    {
      omp_set_num_threads(n);
    }
#else
    (void)n;
#endif
  }
  ~ScopedThreadCount()
  {
#ifdef _OPENMP
    omp_set_num_threads(this->Previous);
#endif
  }
  ScopedThreadCount(const ScopedThreadCount&) = delete;
  ScopedThreadCount& operator=(const ScopedThreadCount&) = delete;

private:
  int Previous;
};

constexpr std::size_t DeterministicChunk = 1 << 14;

// Sum of f(i) for i in [0, n), identical for any thread count. f must be thread-safe.
template <class F>
double deterministicSum(std::size_t n, F&& f)
{
  const std::size_t chunks = (n + DeterministicChunk - 1) / DeterministicChunk;
  std::vector<double> partial(chunks, 0.0);
#pragma omp parallel for schedule(static)
  for (long long c = 0; c < static_cast<long long>(chunks); ++c)
  {
    const std::size_t b = static_cast<std::size_t>(c) * DeterministicChunk;
    const std::size_t e = b + DeterministicChunk < n ? b + DeterministicChunk : n;
    double s = 0.0;
    for (std::size_t i = b; i < e; ++i)
    {
      s += f(i);
    }
    partial[static_cast<std::size_t>(c)] = s;
  }
  double total = 0.0;
  for (double p : partial)
  {
    total += p;
  }
  return total;
}

// Several sums at once (e.g. three norms in one pass over memory): f(i, acc) adds into acc[0..M).
template <std::size_t M, class F>
std::array<double, M> deterministicSums(std::size_t n, F&& f)
{
  const std::size_t chunks = (n + DeterministicChunk - 1) / DeterministicChunk;
  std::vector<std::array<double, M>> partial(chunks);
#pragma omp parallel for schedule(static)
  for (long long c = 0; c < static_cast<long long>(chunks); ++c)
  {
    const std::size_t b = static_cast<std::size_t>(c) * DeterministicChunk;
    const std::size_t e = b + DeterministicChunk < n ? b + DeterministicChunk : n;
    std::array<double, M> acc{};
    for (std::size_t i = b; i < e; ++i)
    {
      f(i, acc);
    }
    partial[static_cast<std::size_t>(c)] = acc;
  }
  std::array<double, M> total{};
  for (const auto& p : partial)
  {
    for (std::size_t m = 0; m < M; ++m)
    {
      total[m] += p[m];
    }
  }
  return total;
}

} // namespace sparsevr
