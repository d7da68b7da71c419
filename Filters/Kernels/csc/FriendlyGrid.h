#pragma once
// The grid Boundary Circular codes on. Circular coding is periodic over the volume, so its
// Fourier transforms have the volume's lengths, and FFTW is much slower on a length with a prime
// factor above 7: the default CSC features of 128 x 128 x 131 took 1.96x the CPU time of
// 128 x 128 x 128 and those of ct-tooth's 103 x 94 x 161 2.8x those of 104 x 96 x 160. So an
// axis whose length is not 7-smooth is coded over the volume continued past its high face by its
// mirror image (voxel hi + t is voxel hi - t) to the next 7-smooth length, even along x
// (103 x 94 x 161 -> 108 x 96 x 162), and the features are cropped back: a band of a few voxels between the high
// face and the periodic wrap to the low face, which whole, blockwise and distributed coding all
// see alike, since each codes the extended volume. A rank whose piece reaches a high face fills
// the band from its own voxels.

#include "common/Extent.h"

namespace sparsevr
{
namespace csc
{

/// The extent Circular coding codes for a volume of extent `whole`: each high face moved out to
/// the next FFT-friendly length (csc/FFT.h fftFriendlySize; along x the next even one) along
/// every axis longer than one voxel whose length is not one already; `whole` itself when every
/// length is.
Extent friendlyCodingExtent(const Extent& whole);

/// `box` (a piece of `whole`, or the voxels a rank holds) with each side that lies on a high face
/// of `whole` moved to that face of `extended`; other sides unchanged.
Extent extendAtHighFaces(const Extent& box, const Extent& whole, const Extent& extended);

/// Whether `box` holds every voxel the band beyond its high faces mirrors (as many planes inside
/// the face as the band is wide), so that mirrorExtend can fill it.
bool holdsMirroredVoxels(const Extent& box, const Extent& whole, const Extent& extended);

/// `out` (dense over extendAtHighFaces(box, whole, extended)) from `in` (dense over `box`): the
/// voxels of `box`, and at position whole.hi(a) + t beyond a high face the voxel whole.hi(a) - t.
/// Needs holdsMirroredVoxels(box, whole, extended).
void mirrorExtend(const float* in, const Extent& box, const Extent& whole, const Extent& extended, float* out);

/// The values of `part` (inside `box`) from `in`, dense over `box`, into `out`, dense over `part`.
void copyPart(const float* in, const Extent& box, const Extent& part, float* out);

} // namespace csc
} // namespace sparsevr
