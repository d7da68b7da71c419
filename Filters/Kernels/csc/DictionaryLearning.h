#pragma once
// Convolutional dictionary learning as in SPORCO's ConvBPDNDictLearn: each outer iteration is
// one ADMM iteration of sparse coding (CBPDN) with the current atoms followed by one ADMM
// iteration of the dictionary update (CCMOD) with the sparse maps y of that step; both solvers
// keep their states (y, u and g, h) from one outer iteration to the next.
//
// Blackout (paper Sec. 4.2.2): before every dictionary update, round(q K) sparse maps are
// dropped from it: half of them (rounded up) the maps of highest energy ||y_k||^2 ("maximal"),
// the others drawn at random among the remaining atoms ("random"). With q = 0 nothing is drawn
// and the iteration is plain CSC dictionary learning.

#include "common/Progress.h"
#include "common/Random.h"
#include "csc/DictionaryUpdate.h"
#include "csc/SparseCoding.h"

#include <cstdint>
#include <vector>

namespace sparsevr
{
namespace csc
{

struct LearningOptions
{
  int iterations = 40;
  CodingOptions coding = CodingOptions::learningDefaults(0.1);
  UpdateOptions update = UpdateOptions::learningDefaults();
  double blackoutFraction = 0.125;
  std::uint64_t seed = 0;
  std::uint64_t stream = 0; // e.g. the level, so that levels draw independent blackouts
};

struct LearningHistory
{
  std::vector<IterationRecord> coding;
  std::vector<IterationRecord> update;
  std::vector<std::vector<int>> dropped; // per outer iteration, the blacked-out atoms
};

// Atoms with i.i.d. standard normal values (Rng stream (seed, stream)), scaled to unit norm.
Dictionary randomDictionary(int atoms, const std::array<int, 3>& support, std::uint64_t seed,
  std::uint64_t stream);

// Patches of `values` (dense over `shape`, periodic) of the atoms' support around the `count`
// largest entries of `score`, each chosen outside the support-sized boxes of those before;
// patch[a] = values[p + a - support / 2], so that the atom centred at a code at p reproduces
// the values there. Fewer when `score` is zero everywhere else.
std::vector<std::vector<float>> patchesAtPeaks(const float* values, const float* score, const Shape& shape,
  const std::array<int, 3>& support, int count);

// Atoms from the signal itself: patches around the peaks of its local energy (s^2 smoothed by a
// Gaussian of a quarter of the support), unit norm; random atoms (randomDictionary with `seed`,
// `stream`) where the signal has fewer distinct peaks than atoms. Depends on the signal only,
// so the learned dictionary depends less on the random seed.
Dictionary patchDictionary(int atoms, const std::array<int, 3>& support, const float* signal, const Shape& shape,
  std::uint64_t seed, std::uint64_t stream);

// Which maps blackout drops given their energies (see above); empty when q = 0.
std::vector<int> blackoutSelection(const std::vector<double>& energies, double fraction, Rng& rng);

// Learns from the coder's signal (set by the caller), starting from `initial`; the coder is
// left with its state after the last sparse coding step and the returned atoms set as its
// dictionary, so that coding can continue warm. Honours progress/cancel between iterations.
Dictionary learnDictionary(SparseCoder& coder, const float* signal, const Dictionary& initial,
  const LearningOptions& options, const ProgressRange& progress, LearningHistory* history = nullptr);


} // namespace csc
} // namespace sparsevr
