#include "common/HugePages.h"

#include "common/Memory.h"

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <new>

#include <sys/mman.h>

namespace sparsevr
{
namespace
{
constexpr std::size_t HugePage = std::size_t(2) << 20;
// what releaseHugePages needs, kept just before the buffer (64 bytes keep it cache-line aligned)
struct Header
{
  std::size_t bytes;
  bool mapped;
  bool reusable; // may be kept by a HugePageReuse scope when released
};
constexpr std::size_t HeaderBytes = 64;
static_assert(sizeof(Header) <= HeaderBytes, "the header fits its room");

// the mappings kept by HugePageReuse: mapped size -> base
struct Kept
{
  std::mutex lock;
  int scopes = 0;
  std::multimap<std::size_t, void*> mappings;
  std::size_t bytes = 0;

  // A kept mapping of nearly `total` bytes, else nullptr, and then every kept mapping is
  // unmapped: the allocations no longer repeat the released ones (the last, thinner slab of a
  // pass, the other buffers of another step), and what is kept would otherwise stay beside the
  // slabs in flight (at 256^3 in slabs of 50 planes a whole slab's features, +0.6 GiB of peak)
  void* take(std::size_t total)
  {
    std::multimap<std::size_t, void*> unmap;
    {
      std::lock_guard<std::mutex> guard(this->lock);
      auto it = this->mappings.lower_bound(total);
      if (it != this->mappings.end() && it->first <= total + total / 8)
      {
        void* base = it->second;
        this->bytes -= it->first;
        this->mappings.erase(it);
        return base;
      }
      unmap.swap(this->mappings);
      this->bytes = 0;
    }
    for (const auto& m : unmap)
    {
      munmap(m.second, m.first);
    }
    return nullptr;
  }

  bool keep(void* base, std::size_t total)
  {
    std::lock_guard<std::mutex> guard(this->lock);
    if (this->scopes == 0 || this->bytes + total > availableMemoryBytes() / 2)
    {
      return false;
    }
    this->mappings.emplace(total, base);
    this->bytes += total;
    return true;
  }
};

Kept& kept()
{
  static Kept k;
  return k;
}

// A buffer of `bytes`; a `reusable` one may be a kept mapping and may be kept when released.
void* allocate(std::size_t bytes, bool reusable)
{
  if (bytes == 0)
  {
    return nullptr;
  }
  const std::size_t total = bytes + HeaderBytes;
  const bool mapped = total >= HugePage;
  void* base = nullptr;
  if (mapped && reusable && (base = kept().take(total)))
  {
    return static_cast<char*>(base) + HeaderBytes; // its header holds its own mapped size
  }
  if (mapped)
  {
    base = mmap(nullptr, total, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (base == MAP_FAILED)
    {
      throw std::bad_alloc();
    }
    madvise(base, total, MADV_HUGEPAGE); // advice only: without it, 4 KiB pages
  }
  else if (!(base = std::aligned_alloc(HeaderBytes, (total + HeaderBytes - 1) / HeaderBytes * HeaderBytes)))
  {
    throw std::bad_alloc();
  }
  *static_cast<Header*>(base) = Header{ total, mapped, reusable };
  return static_cast<char*>(base) + HeaderBytes;
}
} // namespace

void* allocateOnHugePages(std::size_t bytes)
{
  return allocate(bytes, true);
}

void* allocateZeroedOnHugePages(std::size_t bytes)
{
  void* buffer = allocate(bytes, false);
  if (buffer && bytes + HeaderBytes < HugePage)
  {
    std::memset(buffer, 0, bytes); // from the heap; a fresh mapping is zero
  }
  return buffer;
}

void releaseHugePages(void* buffer)
{
  if (!buffer)
  {
    return;
  }
  void* base = static_cast<char*>(buffer) - HeaderBytes;
  const Header header = *static_cast<const Header*>(base);
  if (header.mapped)
  {
    if (!header.reusable || !kept().keep(base, header.bytes))
    {
      munmap(base, header.bytes);
    }
  }
  else
  {
    std::free(base);
  }
}

HugePageReuse::HugePageReuse()
{
  std::lock_guard<std::mutex> guard(kept().lock);
  ++kept().scopes;
}

HugePageReuse::~HugePageReuse()
{
  std::multimap<std::size_t, void*> unmap;
  {
    std::lock_guard<std::mutex> guard(kept().lock);
    if (--kept().scopes == 0)
    {
      unmap.swap(kept().mappings);
      kept().bytes = 0;
    }
  }
  for (const auto& m : unmap)
  {
    munmap(m.second, m.first);
  }
}

std::size_t HugePageReuse::keptBytes()
{
  std::lock_guard<std::mutex> guard(kept().lock);
  return kept().bytes;
}

} // namespace sparsevr
