#pragma once
// Seed (scribble) datasets: a label per voxel where 0 means "not labeled" and 1..L are classes.
// seedsFromLabels simulates a user's strokes from a ground-truth label volume the way the paper
// selects training voxels ("voxel selection (N slices)"): a few slices along one axis, on each
// the eroded interior of every class, thinned to a fraction or a maximum count.

#include "common/Communicator.h"
#include "common/Extent.h"
#include "common/PieceLayout.h"
#include "seeds/GridGeometry.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sparsevr
{
namespace seeds
{

struct SeedSamplingParameters
{
  int axis = 2;          // slices are normal to this axis (0 = x, 1 = y, 2 = z)
  int numberOfSlices = 3;
  int erosionRadius = 2; // voxels; a seed's (2r+1)^3 neighbourhood holds only its own class
  double fraction = 1.0; // of each class's eroded interior on a slice, in (0, 1]
  int maxPerClassAndSlice = 300; // 0 = no limit
  std::uint64_t seed = 0;
};

struct SeedSamplingResult
{
  std::vector<int> slices;               // chosen slice indices (global, along the axis)
  int numberOfClasses = 0;               // L: the largest label present
  std::vector<std::size_t> seedsPerClass; // entry c-1 counts class c
  std::vector<int> classesWithoutSeeds;  // classes present in the labels that got no seed
};

// `labels` and `seeds` are laid out over `extent`; labels <= 0 are "unknown" and never seeded.
// `seeds` is overwritten (0 where not seeded). Throws InputError when no class is present.
SeedSamplingResult seedsFromLabels(const int* labels, const Extent& extent,
  const SeedSamplingParameters& p, int* seeds);

// The same on a distributed volume: every rank passes its piece and gets its part of the one
// seed volume a single process would make of the whole (the same slices, voxels and counts).
// `labels` is laid out over `dataExtent`, which must hold every voxel within erosionRadius of
// the rank's owned voxels (inside layout.whole()); `seeds` is laid out over `outExtent` (inside
// dataExtent). Which slices hold every class and the random thinning per class and slice are
// decided over the whole volume through `comm` (a collective: every rank calls it). Every rank
// gets the whole volume's result; InputError is thrown on every rank alike.
SeedSamplingResult seedsFromLabels(const int* labels, const Extent& dataExtent,
  const Extent& outExtent, const PieceLayout& layout, const SeedSamplingParameters& p,
  Communicator& comm, int* seeds);

// A stroke: a polyline in world coordinates drawn with one label.
struct Stroke
{
  std::vector<std::array<double, 3>> points;
  int label = 1;
};

// Rasterises strokes with a ball brush into `seeds` (laid out over `piece`, a piece of
// grid.whole()): every voxel whose centre is within brushRadius of a stroke's polyline (world
// distance, through the grid's map: any direction matrix is honoured), and every voxel whose cell
// the polyline crosses, gets the stroke's label (so that a line always marks a connected path of
// voxels, on any grid); later strokes overwrite earlier ones. A radius below half the smallest
// voxel size is raised to it. Segments are clipped to the piece
// first (seeds/StrokeFootprint.h), so a segment reaching far outside paints its part inside.
// Returns, per stroke, the number of distinct voxels of `piece` it covers.
std::vector<std::size_t> rasterizeStrokes(const std::vector<Stroke>& strokes, double brushRadius,
  const GridGeometry& grid, const Extent& piece, int* seeds);

} // namespace seeds
} // namespace sparsevr
