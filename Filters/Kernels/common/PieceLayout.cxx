#include "common/PieceLayout.h"

#include <stdexcept>

namespace sparsevr
{

PieceLayout::PieceLayout(const Extent& whole)
  : Whole(whole)
  , Pieces{ whole }
  , Rank(0)
{
}

PieceLayout::PieceLayout(const Extent& whole, std::vector<Extent> pieces, int rank)
  : Whole(whole)
  , Pieces(std::move(pieces))
  , Rank(rank)
{
  if (this->Rank < 0 || this->Rank >= static_cast<int>(this->Pieces.size()))
  {
    throw std::invalid_argument("internal: a piece layout needs the piece of its own rank");
  }
}

PieceLayout PieceLayout::gather(Communicator& comm, const Extent& whole, const Extent& piece)
{
  if (comm.size() == 1)
  {
    return PieceLayout(whole, { piece }, 0);
  }
  ByteWriter out;
  for (int v : piece.e)
  {
    out.put(v);
  }
  std::vector<Extent> pieces;
  for (const std::string& bytes : comm.allGather(out.bytes()))
  {
    ByteReader in(bytes);
    Extent e;
    for (int& v : e.e)
    {
      v = in.get<int>();
    }
    pieces.push_back(e);
  }
  return PieceLayout(whole, std::move(pieces), comm.rank());
}

int PieceLayout::owner(int i, int j, int k) const
{
  for (std::size_t r = 0; r < this->Pieces.size(); ++r)
  {
    if (!this->Pieces[r].empty() && this->Pieces[r].contains(i, j, k))
    {
      return static_cast<int>(r);
    }
  }
  return -1;
}

std::uint64_t PieceLayout::ownedCount() const
{
  std::uint64_t n = 0;
  this->forEachOwnedRun(this->Whole, [&](int, int, int x0, int x1) { n += static_cast<std::uint64_t>(x1 - x0 + 1); });
  return n;
}

bool PieceLayout::coversWhole() const
{
  std::uint64_t total = 0;
  for (int r = 0; r < this->ranks(); ++r)
  {
    PieceLayout view(this->Whole, this->Pieces, r);
    total += view.ownedCount();
  }
  return total == static_cast<std::uint64_t>(this->Whole.count());
}

} // namespace sparsevr
