#include "compositor/ProbabilisticCompositor.h"

#include "common/Errors.h"
#include "common/ProbabilityBytes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sparsevr
{
namespace compositor
{

ClassTable ClassTable::constantColor(float r, float g, float b, float maxAlpha)
{
  ClassTable table;
  table.rgba = { r, g, b, 0.0f, r, g, b, maxAlpha };
  return table;
}

namespace
{

inline float clamp01(float v)
{
  // written so that NaN maps to 0
  return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

// Rounds to nearest in the current (default: to-nearest-even) mode, as _mm_cvtps_epi32 does, so
// that the scalar and the SIMD paths give the same bytes.
inline std::uint8_t toByte(float v)
{
  return static_cast<std::uint8_t>(std::lrintf(clamp01(v) * 255.0f));
}

// A class's table as one linear function per interval: on [p_i, p_{i+1}], with x = p (T - 1) and
// i = floor(x), TF(p) = c_i + (x - i)(c_{i+1} - c_i) = alpha_i + beta_i p, where
// alpha_i = c_i - i (c_{i+1} - c_i) and beta_i = (T - 1)(c_{i+1} - c_i), for r, g, b, a. A lookup
// is then one index, one load of 8 floats and one multiply-add per channel, with no fraction to
// compute. The last entry (p = 1 exactly) is the constant c_{T-1}.
struct PreparedTable
{
  std::vector<float> entries; // alpha r g b a, beta r g b a; per sample
  float scale = 1.0f;         // T - 1
};

PreparedTable prepare(const ClassTable& table)
{
  const std::size_t samples = table.size();
  PreparedTable prepared;
  prepared.entries.assign(8 * samples, 0.0f);
  prepared.scale = static_cast<float>(samples - 1);
  for (std::size_t t = 0; t < samples; ++t)
  {
    for (int c = 0; c < 4; ++c)
    {
      const double value = clamp01(table.rgba[4 * t + c]);
      const double next = t + 1 < samples ? clamp01(table.rgba[4 * (t + 1) + c]) : value;
      const double slope = next - value;
      prepared.entries[8 * t + c] = static_cast<float>(value - static_cast<double>(t) * slope);
      prepared.entries[8 * t + 4 + c] = static_cast<float>(prepared.scale * slope);
    }
  }
  return prepared;
}

inline const float* entry(const PreparedTable& table, float p)
{
  // p in [0, 1], so truncation is floor and the index stays in [0, T - 1]
  return table.entries.data() + 8 * static_cast<std::size_t>(static_cast<int>(p * table.scale));
}

// Where the composition reads a voxel's probabilities and uncertainty: float arrays, or bytes
// (common/ProbabilityBytes.h) turned into the float they stand for by the same expression for
// one voxel and for four, so that both paths, and composing from bytes and from those floats,
// give the same RGBA bytes. Nothing else of the composition depends on the source.
struct FloatSource
{
  const std::vector<const float*>& probabilities;
  const float* uncertainties;

  float probability(std::size_t n, std::size_t v) const { return this->probabilities[n][v]; }
  float uncertainty(std::size_t v) const { return this->uncertainties[v]; }
#if defined(__SSE2__)
  __m128 four(std::size_t n, std::size_t v) const { return _mm_loadu_ps(this->probabilities[n] + v); }
#endif
};

struct ByteSource
{
  const std::vector<const std::uint8_t*>& probabilities;
  const std::uint8_t* uncertainties;

  float probability(std::size_t n, std::size_t v) const { return probabilityOfByte(this->probabilities[n][v]); }
  float uncertainty(std::size_t v) const { return probabilityOfByte(this->uncertainties[v]); }
#if defined(__SSE2__)
  __m128 four(std::size_t n, std::size_t v) const
  {
    // 4 bytes widened to 4 ints, then float(b) / 255 as probabilityOfByte (division is
    // correctly rounded in SSE as in scalar code)
    std::int32_t word;
    std::memcpy(&word, this->probabilities[n] + v, 4);
    const __m128i zero = _mm_setzero_si128();
    const __m128i ints = _mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(word), zero), zero);
    return _mm_div_ps(_mm_cvtepi32_ps(ints), _mm_set1_ps(255.0f));
  }
#endif
};

// Uncertainty display and 8-bit conversion of one voxel; shared by the SIMD and scalar paths so
// that both round identically.
inline void finishVoxel(float color[4], float u, const CompositionOptions& options,
  float strength, std::uint8_t* out)
{
  if (options.uncertaintyDisplay != UncertaintyDisplay::Off)
  {
    const float t = strength * u;
    if (options.uncertaintyDisplay == UncertaintyDisplay::Fade)
    {
      color[3] *= 1.0f - t;
    }
    else
    {
      // Rec. 709 luma weights
      const float luminance = 0.2126f * color[0] + 0.7152f * color[1] + 0.0722f * color[2];
      for (int c = 0; c < 3; ++c)
      {
        color[c] += t * (luminance - color[c]);
      }
    }
  }
  for (int c = 0; c < 4; ++c)
  {
    out[c] = toByte(color[c]);
  }
}

// One voxel, plain C++: the reference path, also used for the last count % 4 voxels.
template <bool OpacityWeighted, bool ComputedUncertainty, class Source>
void composeVoxel(const Source& source, const std::vector<PreparedTable>& tables,
  const CompositionOptions& options, float strength, std::size_t v, std::uint8_t* out)
{
  float color[4] = { 0.0f, 0.0f, 0.0f, 0.0f }; // Eq. 8 colour and Eq. 9 alpha
  float weightedColor[3] = { 0.0f, 0.0f, 0.0f }; // sum TC * TA * p
  float first = 0.0f, second = 0.0f;
  for (std::size_t n = 0; n < tables.size(); ++n)
  {
    const float p = clamp01(source.probability(n, v));
    if (ComputedUncertainty)
    {
      second = std::max(second, std::min(first, p));
      first = std::max(first, p);
    }
    if (!(p > 0.0f))
    {
      continue; // contributes exactly 0 to every sum
    }
    const float* e = entry(tables[n], p);
    float tf[4];
    for (int c = 0; c < 4; ++c)
    {
      tf[c] = e[c] + e[4 + c] * p;
      color[c] += tf[c] * p;
    }
    if (OpacityWeighted)
    {
      const float w = tf[3] * p;
      for (int c = 0; c < 3; ++c)
      {
        weightedColor[c] += tf[c] * w;
      }
    }
  }
  if (OpacityWeighted && color[3] > 0.0f)
  {
    for (int c = 0; c < 3; ++c)
    {
      color[c] = weightedColor[c] / color[3];
    }
  }
  float u = 0.0f;
  if (options.uncertaintyDisplay != UncertaintyDisplay::Off)
  {
    u = ComputedUncertainty ? 1.0f - (first - second) : clamp01(source.uncertainty(v));
  }
  finishVoxel(color, u, options, strength, out);
}

#if defined(__SSE2__)
// Adds voxel K's contribution TF(p) p (and TF TA p for the weighted colour) from its entry.
template <bool OpacityWeighted, int K>
inline void accumulate(const float* e, __m128 p, __m128 acc[4], __m128 weighted[4])
{
  const __m128 pk = _mm_shuffle_ps(p, p, _MM_SHUFFLE(K, K, K, K));
  const __m128 tf = _mm_add_ps(_mm_loadu_ps(e), _mm_mul_ps(_mm_loadu_ps(e + 4), pk));
  const __m128 contribution = _mm_mul_ps(tf, pk);
  acc[K] = _mm_add_ps(acc[K], contribution);
  if (OpacityWeighted)
  {
    const __m128 w = _mm_shuffle_ps(contribution, contribution, _MM_SHUFFLE(3, 3, 3, 3));
    weighted[K] = _mm_add_ps(weighted[K], _mm_mul_ps(tf, w));
  }
}

// Four voxels at a time: their probabilities of a class are one 4-wide load, the table index and
// fraction are computed 4-wide, and each voxel's RGBA is one 4-wide register. A class that is
// exactly 0 in all four voxels (most classes, away from their own region) is skipped. The
// arithmetic is the scalar path's, operation for operation, so both give the same bytes.
template <bool OpacityWeighted, bool ComputedUncertainty, class Source>
void composeFour(const Source& source, const std::vector<PreparedTable>& tables,
  const CompositionOptions& options, float strength, std::size_t v, std::uint8_t* out)
{
  const __m128 zero = _mm_setzero_ps();
  const __m128 one = _mm_set1_ps(1.0f);
  __m128 acc[4] = { zero, zero, zero, zero };
  __m128 weighted[4] = { zero, zero, zero, zero };
  __m128 first = zero, second = zero;
  for (std::size_t n = 0; n < tables.size(); ++n)
  {
    // max(NaN, 0) is 0 (SSE returns the second operand), as clamp01 does
    const __m128 p = _mm_min_ps(_mm_max_ps(source.four(n, v), zero), one);
    if (ComputedUncertainty)
    {
      second = _mm_max_ps(second, _mm_min_ps(first, p));
      first = _mm_max_ps(first, p);
    }
    if (_mm_movemask_ps(_mm_cmpgt_ps(p, zero)) == 0)
    {
      continue;
    }
    const PreparedTable& table = tables[n];
    alignas(16) int index[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(index),
      _mm_cvttps_epi32(_mm_mul_ps(p, _mm_set1_ps(table.scale))));
    const float* entries = table.entries.data();
    accumulate<OpacityWeighted, 0>(entries + 8 * index[0], p, acc, weighted);
    accumulate<OpacityWeighted, 1>(entries + 8 * index[1], p, acc, weighted);
    accumulate<OpacityWeighted, 2>(entries + 8 * index[2], p, acc, weighted);
    accumulate<OpacityWeighted, 3>(entries + 8 * index[3], p, acc, weighted);
  }
  if (!OpacityWeighted && options.uncertaintyDisplay == UncertaintyDisplay::Off)
  {
    // the common case stays 4-wide down to the bytes
    const __m128 scale = _mm_set1_ps(255.0f);
    __m128i bytes[4];
    for (int k = 0; k < 4; ++k)
    {
      bytes[k] = _mm_cvtps_epi32(_mm_mul_ps(_mm_min_ps(_mm_max_ps(acc[k], zero), one), scale));
    }
    const __m128i words = _mm_packs_epi32(bytes[0], bytes[1]);
    const __m128i words2 = _mm_packs_epi32(bytes[2], bytes[3]);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_packus_epi16(words, words2));
    return;
  }
  alignas(16) float us[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  if (ComputedUncertainty)
  {
    _mm_store_ps(us, _mm_sub_ps(one, _mm_sub_ps(first, second)));
  }
  for (int k = 0; k < 4; ++k)
  {
    alignas(16) float color[4];
    _mm_store_ps(color, acc[k]);
    if (OpacityWeighted && color[3] > 0.0f)
    {
      alignas(16) float w[4];
      _mm_store_ps(w, weighted[k]);
      for (int c = 0; c < 3; ++c)
      {
        color[c] = w[c] / color[3];
      }
    }
    float u = us[k];
    if (!ComputedUncertainty && options.uncertaintyDisplay != UncertaintyDisplay::Off)
    {
      u = clamp01(source.uncertainty(v + k));
    }
    finishVoxel(color, u, options, strength, out + 4 * k);
  }
}
#endif

template <bool OpacityWeighted, bool ComputedUncertainty, class Source>
ComposedRange composeRange(const Source& source, const std::vector<PreparedTable>& tables,
  const CompositionOptions& options, std::uint8_t* rgba, std::size_t count)
{
  const float strength = clamp01(options.uncertaintyStrength);
  ComposedRange range;
  range.min = { 255, 255, 255, 255 };
  range.max = { 0, 0, 0, 0 };
  auto merge = [&range](const ComposedRange& r) {
    for (int c = 0; c < 4; ++c)
    {
      range.min[c] = std::min(range.min[c], r.min[c]);
      range.max[c] = std::max(range.max[c], r.max[c]);
    }
  };
#if defined(__SSE2__)
  const std::size_t groups = count / 4;
#pragma omp parallel
  {
    // byte k of a group is component k % 4 of a voxel, so 16-lane min/max track all four
    __m128i lo = _mm_set1_epi8(static_cast<char>(0xFF));
    __m128i hi = _mm_setzero_si128();
#pragma omp for schedule(static)
    for (long long g = 0; g < static_cast<long long>(groups); ++g)
    {
      const std::size_t v = 4 * static_cast<std::size_t>(g);
      composeFour<OpacityWeighted, ComputedUncertainty>(source, tables, options, strength, v, rgba + 4 * v);
      const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rgba + 4 * v));
      lo = _mm_min_epu8(lo, bytes);
      hi = _mm_max_epu8(hi, bytes);
    }
    alignas(16) std::uint8_t l[16], h[16];
    _mm_store_si128(reinterpret_cast<__m128i*>(l), lo);
    _mm_store_si128(reinterpret_cast<__m128i*>(h), hi);
    ComposedRange local;
    local.min = { 255, 255, 255, 255 };
    local.max = { 0, 0, 0, 0 };
    for (int k = 0; k < 16; ++k)
    {
      local.min[k % 4] = std::min(local.min[k % 4], l[k]);
      local.max[k % 4] = std::max(local.max[k % 4], h[k]);
    }
#pragma omp critical(sparsevr_compose_range)
    merge(local);
  }
  const std::size_t first = 4 * groups;
#else
  const std::size_t first = 0;
#endif
  // the voxels left (all of them without SSE2), one by one
  const long long remaining = static_cast<long long>(count - first);
#pragma omp parallel
  {
    ComposedRange local;
    local.min = { 255, 255, 255, 255 };
    local.max = { 0, 0, 0, 0 };
#pragma omp for schedule(static)
    for (long long i = 0; i < remaining; ++i)
    {
      const std::size_t v = first + static_cast<std::size_t>(i);
      composeVoxel<OpacityWeighted, ComputedUncertainty>(source, tables, options, strength, v, rgba + 4 * v);
      for (int c = 0; c < 4; ++c)
      {
        local.min[c] = std::min(local.min[c], rgba[4 * v + c]);
        local.max[c] = std::max(local.max[c], rgba[4 * v + c]);
      }
    }
#pragma omp critical(sparsevr_compose_range)
    merge(local);
  }
  if (count == 0)
  {
    range.min = { 0, 0, 0, 0 };
  }
  return range;
}

// The tables prepared for composition; throws InputError on what composeRGBA refuses.
template <class T>
std::vector<PreparedTable> prepareTables(
  const std::vector<const T*>& probabilities, std::size_t count, const std::vector<ClassTable>& tables)
{
  if (probabilities.size() != tables.size())
  {
    std::ostringstream msg;
    msg << "The compositor got " << probabilities.size() << " probability arrays but "
        << tables.size() << " transfer-function tables; it needs one table per class.";
    throw InputError(msg.str());
  }
  std::vector<PreparedTable> prepared;
  prepared.reserve(tables.size());
  for (std::size_t n = 0; n < tables.size(); ++n)
  {
    if (tables[n].size() < 2 || tables[n].rgba.size() % 4 != 0)
    {
      std::ostringstream msg;
      msg << "The transfer-function table of class " << n
          << " must hold at least 2 RGBA samples (it has " << tables[n].rgba.size()
          << " values).";
      throw InputError(msg.str());
    }
    if (!probabilities[n] && count > 0)
    {
      throw InputError("A probability array of the compositor is missing (null pointer).");
    }
    prepared.push_back(prepare(tables[n]));
  }
  return prepared;
}

template <class Source>
ComposedRange composeFrom(const Source& source, bool haveUncertainty, std::size_t count,
  const std::vector<PreparedTable>& prepared, const CompositionOptions& options, std::uint8_t* rgba)
{
  const bool computeUncertainty = options.uncertaintyDisplay != UncertaintyDisplay::Off && !haveUncertainty;
  if (options.opacityWeightedColor)
  {
    return computeUncertainty ? composeRange<true, true>(source, prepared, options, rgba, count)
                              : composeRange<true, false>(source, prepared, options, rgba, count);
  }
  return computeUncertainty ? composeRange<false, true>(source, prepared, options, rgba, count)
                            : composeRange<false, false>(source, prepared, options, rgba, count);
}

} // namespace

ComposedRange composeRGBA(const std::vector<const float*>& probabilities, std::size_t count,
  const std::vector<ClassTable>& tables, const float* uncertainty,
  const CompositionOptions& options, std::uint8_t* rgba)
{
  const std::vector<PreparedTable> prepared = prepareTables(probabilities, count, tables);
  return composeFrom(FloatSource{ probabilities, uncertainty }, uncertainty != nullptr, count, prepared, options, rgba);
}

ComposedRange composeRGBA(const std::vector<const std::uint8_t*>& probabilities, std::size_t count,
  const std::vector<ClassTable>& tables, const std::uint8_t* uncertainty,
  const CompositionOptions& options, std::uint8_t* rgba)
{
  const std::vector<PreparedTable> prepared = prepareTables(probabilities, count, tables);
  return composeFrom(ByteSource{ probabilities, uncertainty }, uncertainty != nullptr, count, prepared, options, rgba);
}

namespace
{
template <class Source>
ProbabilityCheck checkFrom(const Source& source, std::size_t classes, std::size_t count, double tolerance)
{
  // Fixed chunks merged in chunk order keep "first" and "worst" independent of the thread count.
  constexpr std::size_t chunk = 1 << 15;
  const std::size_t chunks = (count + chunk - 1) / chunk;
  std::vector<ProbabilityCheck> partial(chunks);

#pragma omp parallel for schedule(static)
  for (long long k = 0; k < static_cast<long long>(chunks); ++k)
  {
    ProbabilityCheck& r = partial[static_cast<std::size_t>(k)];
    const std::size_t begin = static_cast<std::size_t>(k) * chunk;
    const std::size_t end = std::min(count, begin + chunk);
    double worstDeviation = 0.0;
    for (std::size_t v = begin; v < end; ++v)
    {
      double sum = 0.0;
      for (std::size_t n = 0; n < classes; ++n)
      {
        const float p = source.probability(n, v);
        if (!(p >= -tolerance && p <= 1.0 + tolerance)) // also catches NaN
        {
          if (r.outOfRange == 0)
          {
            r.firstOutOfRangeVoxel = v;
            r.firstOutOfRangeClass = static_cast<int>(n);
            r.firstOutOfRangeValue = p;
          }
          ++r.outOfRange;
        }
        sum += p;
      }
      // a NaN sum is the worst possible; ">" keeps the first voxel among equally bad ones
      const double deviation = std::isnan(sum) ? HUGE_VAL : std::fabs(sum - 1.0);
      if (deviation > tolerance)
      {
        if (r.sumOff == 0 || deviation > worstDeviation)
        {
          worstDeviation = deviation;
          r.worstSumVoxel = v;
          r.worstSum = sum;
        }
        ++r.sumOff;
      }
    }
  }

  ProbabilityCheck total;
  total.voxels = count;
  double worstDeviation = -1.0;
  for (const ProbabilityCheck& r : partial)
  {
    if (r.outOfRange > 0 && total.outOfRange == 0)
    {
      total.firstOutOfRangeVoxel = r.firstOutOfRangeVoxel;
      total.firstOutOfRangeClass = r.firstOutOfRangeClass;
      total.firstOutOfRangeValue = r.firstOutOfRangeValue;
    }
    total.outOfRange += r.outOfRange;
    if (r.sumOff > 0)
    {
      const double deviation = std::isnan(r.worstSum) ? HUGE_VAL : std::fabs(r.worstSum - 1.0);
      if (deviation > worstDeviation)
      {
        worstDeviation = deviation;
        total.worstSumVoxel = r.worstSumVoxel;
        total.worstSum = r.worstSum;
      }
    }
    total.sumOff += r.sumOff;
  }
  return total;
}
} // namespace

ProbabilityCheck checkProbabilities(
  const std::vector<const float*>& probabilities, std::size_t count, double tolerance)
{
  return checkFrom(FloatSource{ probabilities, nullptr }, probabilities.size(), count, tolerance);
}

ProbabilityCheck checkProbabilities(
  const std::vector<const std::uint8_t*>& probabilities, std::size_t count, double tolerance)
{
  return checkFrom(ByteSource{ probabilities, nullptr }, probabilities.size(), count, tolerance);
}

} // namespace compositor
} // namespace sparsevr
