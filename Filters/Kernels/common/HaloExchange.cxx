#include "common/HaloExchange.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace sparsevr
{
namespace
{
// A run of virtual coordinates v0 .. v0 + length - 1 showing whole coordinates w0 + step (v - v0).
struct Segment
{
  int v0 = 0, length = 0, w0 = 0, step = 1;
  int wholeLo() const { return this->step > 0 ? this->w0 : this->w0 - (this->length - 1); }
  int wholeHi() const { return this->step > 0 ? this->w0 + this->length - 1 : this->w0; }
  int virtualOf(int w) const { return this->v0 + (w - this->w0) * this->step; }
};

std::vector<Segment> segments(int v0, int v1, int w0, int w1, int period)
{
  std::vector<Segment> out;
  for (int v = v0; v <= v1; ++v)
  {
    const int w = virtualToWhole(v, w0, w1, period);
    if (!out.empty())
    {
      Segment& s = out.back();
      const int last = s.w0 + s.step * (s.length - 1);
      if ((s.length == 1 && std::abs(w - last) == 1) || (s.length > 1 && w - last == s.step))
      {
        s.step = s.length == 1 ? w - last : s.step;
        ++s.length;
        continue;
      }
    }
    Segment s;
    s.v0 = v;
    s.length = 1;
    s.w0 = w;
    out.push_back(s);
  }
  return out;
}

Extent readExtent(ByteReader& in)
{
  Extent e;
  for (int& v : e.e)
  {
    v = in.get<int>();
  }
  return e;
}
} // namespace

int paddedIndex(int p, int n, int padded)
{
  if (p < n)
  {
    return p;
  }
  const int beyond = p - (n - 1); // distance past the high face
  const int before = padded - p;  // distance before the low face, through the wrap
  const int i = beyond <= before ? (n - 1) - beyond : before;
  return std::min(std::max(i, 0), n - 1);
}

int virtualToWhole(int v, int w0, int w1, int period)
{
  const int n = w1 - w0 + 1;
  if (n <= 1)
  {
    return w0;
  }
  period = std::max(period, n);
  const int q = ((v - w0) % period + period) % period;
  return w0 + paddedIndex(q, n, period);
}

HaloExchange::HaloExchange(const PieceLayout& layout, const Extent& computed, const Extent& box,
  const std::array<int, 3>& periods, Communicator& comm)
  : Layout(layout)
  , Periods(periods)
  , Comm(comm)
{
  if (!computed.empty() && !box.contains(computed))
  {
    throw std::invalid_argument("internal: a halo box must contain the box its rank computes");
  }
  ByteWriter out;
  for (int v : box.e)
  {
    out.put(v);
  }
  for (int v : computed.e)
  {
    out.put(v);
  }
  for (const std::string& bytes : comm.allGather(out.bytes()))
  {
    ByteReader in(bytes);
    const Extent b = readExtent(in);
    const Extent c = readExtent(in);
    this->Boxes.push_back(b); // a rank that computes nothing may still receive a box
    this->Computed.push_back(c);
  }
  for (int r = 0; r < layout.ranks(); ++r)
  {
    this->Pieces.push_back(layout.piece(r));
  }
}

template <class Visit>
void HaloExchange::forEachProvided(int sender, int receiver, const Visit& visit) const
{
  const Extent& b = this->Boxes[static_cast<std::size_t>(receiver)];
  const Extent& inner = this->Computed[static_cast<std::size_t>(receiver)];
  if (b.empty())
  {
    return;
  }
  const Extent& whole = this->Layout.whole();
  std::vector<Segment> seg[3];
  for (int a = 0; a < 3; ++a)
  {
    seg[a] = segments(b.lo(a), b.hi(a), whole.lo(a), whole.hi(a), this->Periods[static_cast<std::size_t>(a)]);
  }
  const PieceLayout view(whole, this->Pieces, sender);
  for (const Segment& sz : seg[2])
    for (const Segment& sy : seg[1])
      for (const Segment& sx : seg[0])
      {
        const Extent wb(sx.wholeLo(), sx.wholeHi(), sy.wholeLo(), sy.wholeHi(), sz.wholeLo(), sz.wholeHi());
        view.forEachOwnedRun(wb, [&](int j, int k, int x0, int x1) {
          const int vj = sy.virtualOf(j), vk = sz.virtualOf(k);
          for (int x = x0; x <= x1; ++x)
          {
            const int vi = sx.virtualOf(x);
            if (!inner.contains(vi, vj, vk))
            {
              visit(vi, vj, vk, x, j, k);
            }
          }
        });
      }
}

void HaloExchange::exchange(HaloBox& mine, int tag) const
{
  const int me = this->Comm.rank();
  auto pack = [&](int receiver) {
    std::vector<float> out;
    this->forEachProvided(me, receiver, [&](int, int, int, int i, int j, int k) { out.push_back(mine.at(i, j, k)); });
    return out;
  };
  auto unpack = [&](int sender, const std::vector<float>& in) {
    std::size_t n = 0;
    this->forEachProvided(sender, me, [&](int i, int j, int k, int, int, int) { mine.at(i, j, k) = in[n++]; });
  };
  auto count = [&](int sender, int receiver) {
    std::size_t n = 0;
    this->forEachProvided(sender, receiver, [&](int, int, int, int, int, int) { ++n; });
    return n;
  };
  // my own piece's continuation first (it reads only voxels inside my computed box)
  unpack(me, pack(me));
  exchangeWithEveryRank(
    this->Comm,
    [&](int other) {
      if (count(me, other) > 0)
      {
        const std::vector<float> out = pack(other);
        this->Comm.send(out.data(), out.size() * sizeof(float), other, tag);
      }
    },
    [&](int other) {
      const std::size_t fromOther = count(other, me);
      if (fromOther > 0)
      {
        std::vector<float> in(fromOther);
        this->Comm.receive(in.data(), in.size() * sizeof(float), other, tag);
        unpack(other, in);
      }
    });
}

std::vector<float> HaloExchange::gather(const HaloBox& mine, const Extent& region) const
{
  std::vector<float> out;
  this->Layout.forEachOwnedRun(region, [&](int j, int k, int x0, int x1) {
    for (int x = x0; x <= x1; ++x)
    {
      out.push_back(mine.at(x, j, k));
    }
  });
  ByteWriter w;
  w.putVector(out);
  const std::vector<std::string> parts = this->Comm.gather(w.bytes(), 0);
  std::vector<float> result;
  if (this->Comm.rank() != 0)
  {
    return result;
  }
  result.assign(region.count(), 0.0f);
  for (int s = 0; s < this->Comm.size(); ++s)
  {
    ByteReader in(parts[static_cast<std::size_t>(s)]);
    const std::vector<float> values = in.getVector<float>();
    std::size_t n = 0;
    const PieceLayout view(this->Layout.whole(), this->Pieces, s);
    view.forEachOwnedRun(region, [&](int j, int k, int x0, int x1) {
      for (int x = x0; x <= x1; ++x)
      {
        result[region.index(x, j, k)] = values[n++];
      }
    });
  }
  return result;
}

} // namespace sparsevr
