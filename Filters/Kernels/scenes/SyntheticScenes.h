#pragma once
// Synthetic volumes with ground truth, modelled on the paper's experiments and failure cases.
// Shapes are defined in a unit cube that spans the longest axis of the grid, so a scene keeps
// its look (in voxels) at any resolution and a one-slice grid is the scene's middle slice.
// Intensity is 0 for background and 1 inside structures (contrast 1), with partial-volume
// voxels at boundaries (Textures: every region, background included, has mean 0.5 and standard
// deviation 0.25, and only its texture differs); Gaussian noise of standard deviation `noise` (relative to that contrast)
// is a pure function of (seed, voxel index), so any piece of the grid can be generated alone.

#include "common/Extent.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sparsevr
{
namespace scenes
{

enum class SceneKind : int
{
  NoisySpiral = 0,         // the paper's Fig. 10 phantom: a conical spiral tube in noise
  Alphabet = 1,            // four separated block letters a, c, g, h of equal intensity
  OverlappingAlphabet = 2, // letters a and g interpenetrating at right angles (user-study task 2)
  Tubes = 3,               // a thick trunk with thin branches of the same intensity (MRI-Aneurysm)
  BallsAndRods = 4,        // balls and thin rods of equal intensity: only shape tells them apart
  Textures = 5,            // regions of equal mean and variance that differ only in texture
  Shells = 6,              // nested spherical shells of equal intensity, alternately thin and thick
  Helix = 7,               // a thin helix wound round a thick straight tube of the same intensity
};

constexpr int NumberOfScenes = 8;

const char* sceneName(SceneKind kind);
// Parses a name as printed by sceneName (case-sensitive); throws InputError when unknown.
SceneKind sceneFromName(const std::string& name);

struct SceneParameters
{
  SceneKind kind = SceneKind::NoisySpiral;
  std::array<int, 3> dims{ 64, 64, 64 };
  double noise = 0.25; // standard deviation of Gaussian noise relative to the contrast
  std::uint64_t seed = 0;
};

// Class names; entry n is the name of class n+1. Class 1 is always "background".
std::vector<std::string> classNames(SceneKind kind);

// Fills intensity and labels (classes 1..L) for the voxels of `piece`, which must lie inside the
// grid given by p.dims; both arrays are laid out over `piece`. Throws InputError on bad input.
void generateScene(const SceneParameters& p, const Extent& piece, float* intensity, int* labels);

} // namespace scenes
} // namespace sparsevr
