#pragma once
// Probabilities stored in one byte: value round(255 p), read back as value / 255. The Forest
// Classifier writes its Probability_<class>, Confidence and Uncertainty arrays so when memory
// demands (ProbabilityPrecision), and the Probabilistic Volume composes from such bytes without
// a float copy; both take the scale and the rounding from here.
//
// Why bytes: per voxel the float classification of 3 classes takes 24 bytes (21 B of it
// probabilities and summaries), 8-bit takes 9 (the Label stays a 4-byte int); a 2048^2 x 500
// stack needs 50 GB in float, 19 GB in 8-bit. The error is at most 0.5/255 = 0.002 per value,
// below what a transfer function over [0, 1] shows.

#include <cmath>
#include <cstdint>

namespace sparsevr
{

// value / 255 is the probability a byte stands for
constexpr double ProbabilityByteScale = 1.0 / 255.0;

// round(255 p) (to nearest, ties to even as the compositor's own conversion), p clamped to
// [0, 1] with NaN as 0
inline std::uint8_t probabilityByte(float p)
{
  const float clamped = p > 0.0f ? (p < 1.0f ? p : 1.0f) : 0.0f;
  return static_cast<std::uint8_t>(std::lrintf(clamped * 255.0f));
}

// the float a byte stands for: the same expression wherever bytes are read, so that composing
// from bytes equals composing from these floats bit for bit
inline float probabilityOfByte(std::uint8_t b)
{
  return static_cast<float>(b) / 255.0f;
}

} // namespace sparsevr
