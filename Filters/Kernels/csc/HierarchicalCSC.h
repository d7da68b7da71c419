#pragma once
// Hierarchical 3D convolutional sparse coding features (paper Sec. 4.3): level 1 learns K atoms
// of size s_1 from the volume and codes it; level m+1 learns and codes the reconstruction
// a^m = sum_k d_k^m * x_k^m of level m with larger atoms. The features are the response maps
// r_k^m = d_k^m * x_k^m of every level, written straight into arrays the caller provides.
//
// Per level:
// - input: the volume (level 1, or every level when not hierarchical) or a^(m-1); with `normalize` it is shifted and scaled to zero
//   mean and unit variance first, at every level, so that lambda weighs the sparsity of a
//   unit-variance signal at every level (the responses are in those units);
// - atoms: s_m per axis, clamped to the axis length, so a one-slice volume gets 2D atoms
//   (s x s x 1) and a thin axis thin atoms, without padding or FFT work along it;
// - boundary: Circular codes the periodic volume as it is (the textbook formulation); Padded
//   codes the volume extended by s_m - 1 voxels (rounded up to an FFT-friendly size) of mirror
//   image on the high side of every axis whose atoms are longer than one voxel, and crops the
//   responses back;
// - learning: on the coding grid itself when it has at most `learningVoxels` voxels, otherwise
//   on a mosaic of sub-volumes of about that many voxels in all (cells of max(32, 2 s_m) voxels
//   per axis, FFT-friendly, the ones of highest variance among twice as many random candidates);
//   the whole volume is then coded from zero with the learned atoms, so that feeding the learned
//   dictionary back (setDictionaries) reproduces the features exactly;
// - coding: CBPDN from rho = 5 (lambda / sd)^0.7 (sd = the level input's standard deviation,
//   1 when normalised) with residual balancing every 10 iterations unless rho > 0 fixes it, at
//   most codingIterations iterations, stopping when both normalised residuals fall below the
//   tolerance, with zero-solution screening (lambda >= lambda_max is reported as an error).
//
// Memory (float32): beside the caller's feature arrays, the whole-volume coding needs about 2.5
// floats per atom and voxel (dictionary and work spectra, 16-bit dual; with Circular the sparse
// maps live in the level's feature arrays until they are overwritten by the responses), one more
// with Padded (the maps, on the larger grid), plus a few volumes.

#include "common/Extent.h"
#include "common/Progress.h"
#include "csc/Dictionary.h"
#include "csc/SparseCoding.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sparsevr
{
namespace csc
{

enum class Boundary : int
{
  Circular = 0,
  Padded = 1,
};

// What a level outputs per atom. Raw: the response map r_k = d_k * x_k (the paper's feature).
// Pooled: |r_k| smoothed by a Gaussian of poolingScale times the atom's size per axis, the local
// energy of the atom's use around a voxel: a response map is sparse and changes from voxel to
// voxel with where the coefficients fall, which a forest cannot use well. Appended to the filter
// bank (38 cases: 19 scene/noise volumes at 64^3, each with interior and boundary-near seeds;
// scikit-learn's forest, 3 x 24 atoms): bank 0.774, + raw 0.805, + raw and pooled 0.826 mean
// Dice; on the textures, bank 0.75, + raw 0.77-0.79, + pooled 0.89-0.92.
enum class Responses : int
{
  Raw = 0,
  Pooled = 1,
  RawAndPooled = 2,
};

// The grid a level is coded on. Full: the volume's, at every level (the paper's). Pyramid: level m
// (from 1) codes its input reduced by 2^(m-1) per axis (binomial prefilter, then every other
// voxel; csc/Pyramid.h), with atoms of FilterSizes[m] / 2^(m-1) voxels (rounded up), and its
// responses are interpolated back (trilinearly) to the volume's grid: the coarse levels' atoms
// describe large structures, which the reduced grid still holds, at 1/8 and 1/64 of the voxels.
// Hierarchical: level m+1's input is level m's reconstruction on level m's grid, reduced once.
// Blocks and slabs (csc/BlockwiseCoding.h) code each level on the same reduced grid.
enum class LevelResolution : int
{
  Full = 0,
  Pyramid = 1,
};

struct HierarchicalParameters
{
  int levels = 3;
  int atoms = 24;
  std::vector<int> filterSizes{ 7, 15, 31 };
  double lambda = 1.0;
  double rho = 0.0; // 0: adaptive (residual balancing); > 0: fixed
  double relaxation = 1.8;
  int learningIterations = 20;
  int codingIterations = 20;
  double tolerance = 0.01;
  double blackoutFraction = 0.125;
  bool patchInitialisation = false; // initial atoms from the signal's peaks of local energy, not random
  Boundary boundary = Boundary::Circular;
  Responses responses = Responses::Raw;
  LevelResolution levelResolution = LevelResolution::Full;
  double poolingScale = 0.25; // pooling sigma per axis, in units of the atom's size along it
  bool normalize = true;
  bool hierarchical = true; // false: every level codes the volume, not the previous approximation
  std::uint64_t seed = 0;
  std::size_t learningVoxels = 64 * 64 * 64;
  // the random streams (initial atoms, blackout, mosaic) of level m are those of level
  // firstLevel + m: a run of one level of a deeper hierarchy learns as that level would
  int firstLevel = 0;
};

// The Hierarchical CSC Features filter's defaults, in this one place: its properties start from
// them and its XML's default_values match them (CSCDefaultsTest). The kernel's own (above, the
// paper's) but for 12 atoms per level (24 took twice the time for the same Dice once the filter
// bank carries the small scales), raw and pooled responses and patch initial atoms (README).
HierarchicalParameters filterDefaults();

struct LevelReport
{
  std::array<int, 3> support{ 0, 0, 0 };
  std::array<int, 3> codingGrid{ 0, 0, 0 };
  std::array<int, 3> learningGrid{ 0, 0, 0 }; // zeros when the dictionary was given
  int learningCells = 0;                      // sub-volumes in the mosaic; 1 = the coding grid
  bool learned = false;
  double inputMean = 0.0, inputScale = 1.0; // level input = (raw - mean) / scale
  double lambdaMax = 0.0;
  // per outer learning iteration: sparse coding step and dictionary update step
  std::vector<double> learningObjective, learningPrimal, learningDual, learningRho;
  std::vector<double> updateFidelity, updatePrimal, updateDual, updateRho;
  // per whole-volume coding iteration
  std::vector<double> codingObjective, codingPrimal, codingDual, codingRho;
  int learningIterations = 0;
  int codingIterations = 0;
  bool converged = false;
  double finalObjective = 0.0; // at the returned sparse maps, over the coding grid
  double finalDataFidelity = 0.0;
  double learningSeconds = 0.0;
  double codingSeconds = 0.0;
};

// A level input's mean and standard deviation, computed by the caller over the whole volume
// (see HierarchicalCSC::setLevelStatistics).
struct LevelStatistics
{
  double mean = 0.0;
  double deviation = 1.0;
};

struct MemoryEstimate
{
  std::size_t features = 0; // the caller's feature arrays (levels x atoms volumes)
  std::size_t work = 0;     // peak of what the kernel allocates itself
  std::size_t total() const { return features + work; }
};

class HierarchicalCSC
{
public:
  explicit HierarchicalCSC(const HierarchicalParameters& parameters);

  const HierarchicalParameters& parameters() const { return this->Parameters; }

  // Atoms per level, clamped to the grid.
  static std::array<int, 3> supportFor(const std::array<int, 3>& dims, int filterSize);
  // The grid level m (from 0) of a volume of `dims` voxels is coded on: dims, or with Pyramid
  // dims reduced m times (csc/Pyramid.h); 1 << levelShift(m) is its voxels' size in the volume's.
  std::array<int, 3> levelGrid(const std::array<int, 3>& dims, int level) const;
  int levelShift(int level) const;
  // Level m's atoms: FilterSizes[m] (with Pyramid divided by 2^m, rounded up), clamped to levelGrid.
  std::array<int, 3> levelSupport(const std::array<int, 3>& dims, int level) const;

  // Dictionaries to code with instead of learning: one per level, each with `atoms` atoms of the
  // support supportFor(dims, filterSizes[m]) (checked by validate()).
  void setDictionaries(std::vector<Dictionary> dictionaries);

  // For coding a block of a larger volume (csc/BlockwiseCoding.h): each level's input is
  // standardised with these statistics of the whole volume instead of its own, and a level whose
  // codes come out zero (lambda >= lambda_max of this block) is a result, not an error; the
  // caller checks the whole volume's constancy and lambda_max.
  void setLevelStatistics(std::vector<LevelStatistics> statistics);
  // Keep the last level's reconstruction (sum of its responses, in its standardised units, on
  // the level's grid), the next level's input, for reconstruction() after run().
  void setKeepReconstruction(bool keep) { this->KeepReconstruction = keep; }
  const std::vector<float>& reconstruction() const { return this->Reconstruction; }

  // Throws InputError, with what is wrong and what to do, for settings that cannot work on a
  // grid of `dims` voxels.
  void validate(const std::array<int, 3>& dims) const;

  MemoryEstimate estimateMemory(const std::array<int, 3>& dims) const;
  // "AtomsPerLevel 12, or Boundary Circular, or Levels 2"-like advice for a budget (empty when
  // nothing smaller fits).
  std::string settingsThatFit(const std::array<int, 3>& dims, std::size_t availableBytes) const;

  // Feature arrays per level: atoms, or 2 atoms for RawAndPooled.
  int outputsPerLevel() const;

  // Computes the features of `data` (one float per voxel, laid out over `extent`). Level m's
  // arrays are features[m * outputsPerLevel() + j] (dense over extent): for Raw j = k receives
  // r_k^(m+1), for Pooled the pooled |r_k^(m+1)|, for RawAndPooled j = k the raw and
  // j = atoms + k the pooled response. Throws InputError on bad input or when the memory
  // estimate exceeds what is available, Cancelled on abort.
  void run(const float* data, const Extent& extent, const std::vector<float*>& features,
    const ProgressRange& progress);

  const std::vector<Dictionary>& dictionaries() const { return this->Dictionaries; }
  const std::vector<LevelReport>& reports() const { return this->Reports; }

private:
  HierarchicalParameters Parameters;
  std::vector<Dictionary> Given;
  std::vector<LevelStatistics> Statistics;
  bool KeepReconstruction = false;
  std::vector<float> Reconstruction;
  std::vector<Dictionary> Dictionaries;
  std::vector<LevelReport> Reports;
};

// The ADMM settings of a level's coding (learning = inside dictionary learning): the initial
// penalty 5 (lambda / spread)^0.7 for a level input of standard deviation `spread` (1 when
// normalised), or the fixed Rho, and the relaxation; shared by whole-volume and slab coding.
CodingOptions levelCodingOptions(const HierarchicalParameters& parameters, double spread, bool learning);
// Appends one coding iteration's objective, residuals and penalty to the report's histories.
void recordCodingIteration(LevelReport& report, const IterationRecord& record);
// Codes level m (0-based) with `coder`, whose signal, dictionary and options are set, to
// p.tolerance in at most p.codingIterations iterations (solveADMM, csc/ADMMSolve.h): each
// iteration goes to the report's histories and codingIterations, convergence sets converged.
// A zero solution is refused (InputError, zeroSolutionMessage) unless `acceptZero`: a block of
// blockwise coding without structure above lambda, whose codes are then zero. `checkpoint`
// runs before every iteration, `progress` after every one that did not stop the coding.
void codeToTolerance(SparseCoder& coder, const HierarchicalParameters& p, int m, bool acceptZero, LevelReport& report,
  const std::function<void()>& checkpoint, const std::function<void(int)>& progress);

// Feature array names: CSC_L<level from 1>_<atom, two digits>, and CSC_L<level>_<atom>_Pooled.
std::string featureName(int level, int atom);
std::string pooledFeatureName(int level, int atom);
// The names of the arrays run() fills, in its order.
std::vector<std::string> featureNames(const HierarchicalParameters& parameters);

// Voxel indices normalised to [0, 1] over `whole` (0 on an axis of one voxel), for the voxels of
// `piece`, x fastest.
void writePositions(const Extent& piece, const Extent& whole, float* x, float* y, float* z);

// The smaller settings that pass `fits`, tried in one order (Boundary Circular for Padded, the
// most AtomsPerLevel below the current, the most Levels below the current), as "Boundary
// Circular, or AtomsPerLevel 12, or Levels 2"; empty when none does. Whole-volume coding and
// the coding plan (csc/CodingPlan.h) each give their own fit test.
std::string settingsThatFit(
  const HierarchicalParameters& parameters, const std::function<bool(const HierarchicalParameters&)>& fits);

} // namespace csc
} // namespace sparsevr
