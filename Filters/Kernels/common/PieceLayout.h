#pragma once
// Where each rank's piece of a distributed volume lies, and which rank owns each voxel.
//
// Pieces overlap: VTK's extent translator gives neighbouring pieces a shared layer of points
// (a 32-point axis on 2 ranks: 0..15 and 15..31), and a volume every rank holds whole overlaps
// completely. A voxel is owned by the lowest rank whose piece contains it; counting, sampling
// and gathering only owned voxels counts each voxel once, whatever the layout.

#include "common/Communicator.h"
#include "common/Extent.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace sparsevr
{

class PieceLayout
{
public:
  /// One rank holding the whole volume.
  explicit PieceLayout(const Extent& whole = Extent());
  /// pieces[r] is rank r's piece (may be empty); `rank` is this process.
  PieceLayout(const Extent& whole, std::vector<Extent> pieces, int rank);
  /// Every rank passes its own piece; every rank gets the whole layout (a collective).
  static PieceLayout gather(Communicator& comm, const Extent& whole, const Extent& piece);

  const Extent& whole() const { return this->Whole; }
  int rank() const { return this->Rank; }
  int ranks() const { return static_cast<int>(this->Pieces.size()); }
  const Extent& piece(int r) const { return this->Pieces[static_cast<std::size_t>(r)]; }
  const Extent& myPiece() const { return this->Pieces[static_cast<std::size_t>(this->Rank)]; }

  /// The lowest rank whose piece contains the voxel, -1 for none.
  int owner(int i, int j, int k) const;
  bool owns(int i, int j, int k) const { return this->owner(i, j, k) == this->Rank; }

  /// Linear index of a voxel in the whole volume, x fastest: the index one rank would use.
  std::size_t wholeIndex(int i, int j, int k) const { return this->Whole.index(i, j, k); }

  /// Calls f(j, k, x0, x1) for every maximal run x0..x1 of voxels of `region` this rank owns,
  /// rows in (k, j) order.
  template <class F>
  void forEachOwnedRun(const Extent& region, F&& f) const;

  /// Voxels this rank owns.
  std::uint64_t ownedCount() const;
  /// True when every voxel of the whole extent lies in some rank's piece.
  bool coversWhole() const;

private:
  Extent Whole;
  std::vector<Extent> Pieces;
  int Rank = 0;
};

template <class F>
void PieceLayout::forEachOwnedRun(const Extent& region, F&& f) const
{
  const Extent mine = region.intersect(this->myPiece());
  if (mine.empty())
  {
    return;
  }
  std::vector<std::pair<int, int>> taken;
  for (int k = mine.lo(2); k <= mine.hi(2); ++k)
  {
    for (int j = mine.lo(1); j <= mine.hi(1); ++j)
    {
      taken.clear();
      for (int r = 0; r < this->Rank; ++r)
      {
        const Extent& p = this->Pieces[static_cast<std::size_t>(r)];
        if (!p.empty() && j >= p.lo(1) && j <= p.hi(1) && k >= p.lo(2) && k <= p.hi(2))
        {
          taken.emplace_back(p.lo(0), p.hi(0));
        }
      }
      std::sort(taken.begin(), taken.end());
      int x = mine.lo(0);
      for (const auto& t : taken)
      {
        if (t.first > x)
        {
          const int end = std::min(mine.hi(0), t.first - 1);
          if (end >= x)
          {
            f(j, k, x, end);
          }
        }
        x = std::max(x, t.second + 1);
        if (x > mine.hi(0))
        {
          break;
        }
      }
      if (x <= mine.hi(0))
      {
        f(j, k, x, mine.hi(0));
      }
    }
  }
}

} // namespace sparsevr
