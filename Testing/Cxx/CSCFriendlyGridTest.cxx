// Unit tests of the grid Boundary Circular codes on (csc/FriendlyGrid.h): lengths that are not
// 7-smooth grow to the next 7-smooth length (even along x) at the high faces, only pieces on those faces grow,
// the band mirrors the voxels inside the face, and the crop returns the part asked for.

#include "common/Extent.h"
#include "csc/FriendlyGrid.h"

#include <gtest/gtest.h>

#include <vector>

using namespace sparsevr;
using namespace sparsevr::csc;

TEST(CSCFriendlyGrid, UnfriendlyLengthsGrowToTheNextSevenSmoothLength)
{
  // ct-tooth's 103 x 94 x 161 (103 prime, 2 x 47, 7 x 23): x to the next even 7-smooth length
  EXPECT_EQ(friendlyCodingExtent(Extent(0, 102, 0, 93, 0, 160)), Extent(0, 107, 0, 95, 0, 161));
  EXPECT_EQ(friendlyCodingExtent(Extent(0, 123, 0, 159, 0, 139)), Extent(0, 125, 0, 159, 0, 139)); // flair-lesion
  // friendly lengths, and a flat axis, stay
  EXPECT_EQ(friendlyCodingExtent(Extent(0, 127, 0, 95, 0, 0)), Extent(0, 127, 0, 95, 0, 0));
  // the extent's origin is kept: only the high face moves
  EXPECT_EQ(friendlyCodingExtent(Extent(5, 17, -3, 7, 10, 140)), Extent(5, 18, -3, 8, 10, 144));
}

TEST(CSCFriendlyGrid, OnlyPiecesOnAHighFaceGrow)
{
  const Extent whole(0, 21, 0, 18, 0, 12), extended(0, 23, 0, 19, 0, 13);
  EXPECT_EQ(extendAtHighFaces(Extent(0, 10, 0, 18, 0, 6), whole, extended), Extent(0, 10, 0, 19, 0, 6));
  EXPECT_EQ(extendAtHighFaces(Extent(10, 21, 0, 9, 6, 12), whole, extended), Extent(10, 23, 0, 9, 6, 13));
  EXPECT_TRUE(extendAtHighFaces(Extent(), whole, extended).empty());
  // a piece on the high face must hold the band's mirror voxels: 2 planes inside x's face
  EXPECT_TRUE(holdsMirroredVoxels(Extent(19, 21, 0, 18, 0, 12), whole, extended));
  EXPECT_FALSE(holdsMirroredVoxels(Extent(20, 21, 0, 18, 0, 12), whole, extended));
  EXPECT_TRUE(holdsMirroredVoxels(Extent(0, 5, 0, 18, 0, 12), whole, extended)); // not on x's face
}

TEST(CSCFriendlyGrid, TheBandMirrorsTheVoxelsInsideTheFaceAndTheCropReturnsThePart)
{
  // a piece (x 2..5, y 0..2, z 1..2) of a 6 x 3 x 3 volume extended to 7 x 3 x 3: the voxel at
  // x = 6 is x = 4's; value = 100 z + 10 y + x
  const Extent whole(0, 5, 0, 2, 0, 2), extended(0, 6, 0, 2, 0, 2), piece(2, 5, 0, 2, 1, 2);
  std::vector<float> in;
  for (int z = piece.lo(2); z <= piece.hi(2); ++z)
    for (int y = piece.lo(1); y <= piece.hi(1); ++y)
      for (int x = piece.lo(0); x <= piece.hi(0); ++x)
        in.push_back(static_cast<float>(100 * z + 10 * y + x));
  const Extent grown = extendAtHighFaces(piece, whole, extended);
  ASSERT_EQ(grown, Extent(2, 6, 0, 2, 1, 2));
  std::vector<float> out(grown.count(), -1.0f);
  mirrorExtend(in.data(), piece, whole, extended, out.data());
  for (int z = grown.lo(2); z <= grown.hi(2); ++z)
    for (int y = grown.lo(1); y <= grown.hi(1); ++y)
      for (int x = grown.lo(0); x <= grown.hi(0); ++x)
      {
        const int source = x <= 5 ? x : 10 - x;
        EXPECT_EQ(out[grown.index(x, y, z)], static_cast<float>(100 * z + 10 * y + source)) << x << " " << y << " " << z;
      }
  std::vector<float> back(piece.count(), -1.0f);
  copyPart(out.data(), grown, piece, back.data());
  EXPECT_EQ(back, in);
}
