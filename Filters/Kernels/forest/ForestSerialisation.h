#pragma once
// Saving and loading a trained forest with its quantiser, so "Apply Forest" classifies another
// volume (the next time step, a second scan) exactly as the training volume was classified.
// The file is a small binary format ("SPARSEVR-FOREST", version, little-endian fields); loading
// checks every index it will follow, so a truncated or foreign file is refused, never crashed on.

#include "forest/ForestModel.h"

#include <string>

namespace sparsevr
{
namespace forest
{

/// Throws InputError when the file cannot be written.
void saveModel(const ForestModel& model, const std::string& fileName);

/// Throws InputError when the file cannot be read or is not a valid SparseVR forest.
ForestModel loadModel(const std::string& fileName);

/// The bytes saveModel writes, and the model back from them (`origin` names their source in
/// messages): for handing a model from one rank to the others.
std::string modelBytes(const ForestModel& model);
ForestModel modelFromBytes(const std::string& bytes, const std::string& origin);

} // namespace forest
} // namespace sparsevr
