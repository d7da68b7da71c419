#pragma once
// Halos of a volume split over ranks: each rank holds its piece of a scalar volume in a larger
// box (its "halo box", in virtual coordinates: whole-volume indices extended beyond the volume's
// faces), and fills the rest of that box from the ranks that own those voxels. Beyond the faces
// a virtual coordinate shows what a periodic grid of `period` voxels per axis shows there: the
// volume repeated when the period is the axis length (circular convolution's view), or the
// axis followed by a mirror-image band (HierarchicalCSC's padded grid: the first half of the
// band mirrors the high face, the second half the low face) when the period is longer. So a
// halo box may wrap onto the rank's own piece, or onto pieces of ranks that are not its
// neighbours.
//
// Exchanges are pairwise in one order for all ranks (a lower rank sends first), so blocking
// sends never wait in a cycle; a voxel in several pieces (shared layers) comes from its owner
// (PieceLayout).

#include "common/Communicator.h"
#include "common/Extent.h"
#include "common/PieceLayout.h"

#include <array>
#include <vector>

namespace sparsevr
{

/// Whole-volume index shown at virtual coordinate v of the axis [w0, w1] continued with a period
/// of `period` voxels (at least the axis length).
int virtualToWhole(int v, int w0, int w1, int period);

/// Grid position p (0 <= p < padded) of an axis of n voxels mirror padded to `padded`: the data,
/// then the high face's mirror image for the first half of the band and the low face's (through
/// the wrap) for the second half. HierarchicalCSC pads with this.
int paddedIndex(int p, int n, int padded);

/// A rank's values over its halo box (x fastest).
struct HaloBox
{
  Extent box;
  std::vector<float> values;
  float& at(int i, int j, int k) { return this->values[this->box.index(i, j, k)]; }
  float at(int i, int j, int k) const { return this->values[this->box.index(i, j, k)]; }
};

class HaloExchange
{
public:
  /// Collective: every rank passes its halo box and the box it computes itself (inside the
  /// halo box; empty when the rank holds nothing, whose halo box, when not empty, is then
  /// filled wholly from the other ranks). `layout` tells who owns each voxel; every
  /// owned voxel must lie in its owner's computed box.
  HaloExchange(const PieceLayout& layout, const Extent& computed, const Extent& box, const std::array<int, 3>& periods,
    Communicator& comm);

  /// Collective: fills every entry of this rank's halo box outside its computed box with the
  /// value its owner holds for the whole-volume voxel that the entry shows. `mine.box` must be
  /// this rank's halo box; values inside the computed box are left as they are.
  void exchange(HaloBox& mine, int tag) const;

  /// Collective: the values of a whole-volume box on rank 0 (x fastest), each from its owner's
  /// halo box; the other ranks get an empty vector.
  std::vector<float> gather(const HaloBox& mine, const Extent& region) const;

private:
  template <class Visit>
  void forEachProvided(int sender, int receiver, const Visit& visit) const;

  const PieceLayout& Layout;
  std::array<int, 3> Periods;
  Communicator& Comm;
  std::vector<Extent> Boxes, Computed, Pieces;
};

} // namespace sparsevr
