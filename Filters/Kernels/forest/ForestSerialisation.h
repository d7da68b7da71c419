#pragma once
// Saving and loading a trained forest with its quantiser, so "Apply Forest" classifies another
// volume (the next time step, a second scan) exactly as the training volume was classified.
// The file is a small binary format, little-endian: the 16 bytes "SPARSEVR-FOREST\n", the format
// version (uint32, 2), the payload's length (uint64), the payload, and the CRC-32 (zlib's, uint32)
// of all the bytes before it. Loading refuses, naming the file, a file whose length or checksum
// does not match (every single-bit flip, truncation and appended byte), a version-1 file (it had
// no checksum: train and save again), and then checks every index it will follow, so a foreign or
// damaged file is refused, never crashed on nor used.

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
