// What the Forest Classifier and Apply Forest share on the VTK side: reading feature arrays as
// kernel columns (with a key that tells when they changed), caching their 8-bit codes, and
// making and attaching the classification arrays. Not wrapped: the adapters use it, users do not.
#ifndef vtkForestHelpers_h
#define vtkForestHelpers_h

#include "vtkDataArray.h"
#include "vtkFloatArray.h" // held by smart pointers in Prediction
#include "vtkIntArray.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include "common/CodeBuffer.h"
#include "common/Extent.h"
#include "forest/FeatureQuantiser.h"
#include "forest/ForestModel.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkFieldData;
class vtkForestClassifier;
class vtkImageData;
class vtkInformation;

namespace sparsevr
{
class Communicator;
namespace forest
{
struct ForestParameters;
struct SeedSet;
}
}

class vtkForestHelpers
{
public:
  /// Point arrays of `image` carrying vtkSparseVRKeys::FEATURE_ARRAY, in point-data order.
  static std::vector<std::string> MarkedFeatureNames(vtkImageData* image);

  /// The named point arrays as kernel columns. Float and double arrays are read in place; other
  /// numeric types are converted to float copies held here.
  struct Features
  {
    std::vector<std::string> names;
    std::vector<sparsevr::forest::FeatureColumn> columns;
    std::vector<vtkSmartPointer<vtkDataArray>> arrays;
    std::vector<vtkSmartPointer<vtkDataArray>> converted;
    // identity of the data: (array, modification time) per feature, and the voxel count
    std::vector<std::pair<const void*, vtkMTimeType>> key;
    std::size_t voxels = 0;
  };

  /// False (with a message saying what to do) when an array is missing, not a point array,
  /// has several components, or is not numeric.
  static bool CollectFeatures(vtkImageData* image, const std::vector<std::string>& names,
    Features& features, std::string& error);

  /// 8-bit codes of a volume's features, kept between executions: when only the seeds change,
  /// the forest re-trains on these instead of quantising the volume again.
  struct Codes
  {
    std::vector<std::string> names;
    std::vector<std::pair<const void*, vtkMTimeType>> key;
    std::size_t voxels = 0;
    std::uint64_t quantiserOwner = 0; // Apply Forest: the model whose quantiser made the codes
    sparsevr::forest::FeatureQuantiser quantiser;
    sparsevr::CodeBuffer codes; // voxel-major, F per voxel
    double seconds = 0.0;
    std::uint64_t generation = 0;
  };

  static bool SameData(const Codes& codes, const Features& features)
  {
    return codes.voxels == features.voxels && codes.names == features.names && codes.key == features.key;
  }

  /// Class names 1..L for arrays and LabelNames (sparsevr::uniqueClassNames): the given names
  /// where present and not empty, else "class<c>", a repeated name made unique ("same_3").
  static std::vector<std::string> CompleteClassNames(const std::vector<std::string>& names, int classes);

  ///@{
  /// ProbabilityPrecision of the Forest Classifier and Apply Forest: how Probability_<class>,
  /// Confidence and Uncertainty are stored (Label is an int in every case). Float: 4 bytes a
  /// value. 8-bit: unsigned char round(255 p), the array's VALUE_SCALE 1/255
  /// (common/ProbabilityBytes.h). Automatic: float where the float arrays fit, else 8-bit with
  /// a warning naming both sizes.
  enum Precision
  {
    FloatPrecision = 0,
    BytePrecision = 1,
    AutomaticPrecision = 2
  };
  /// Empty when `precision` is one of the three, else the error naming them.
  static std::string CheckPrecision(int precision, const char* filter);
  /// Whether `precision` stores bytes, for Automatic given whether the float arrays fit.
  static bool UsesBytes(int precision, bool floatFits)
  {
    return precision == BytePrecision || (precision == AutomaticPrecision && !floatFits);
  }
  /// Bytes per voxel of the classification arrays of `classes` classes (probabilities, label,
  /// confidence, uncertainty) in float or in bytes.
  static double ClassificationBytesPerVoxel(std::size_t classes, bool bytes);
  /// The warning of an Automatic precision that chose 8-bit: the float and 8-bit sizes of the
  /// arrays of `voxels` voxels and `classes` classes, and `why` the float ones do not fit.
  static std::string BytePrecisionNotice(
    const char* filter, std::size_t voxels, std::size_t classes, const std::string& why);
  /// The memory guard of a classification of `voxels` voxels and `classes` classes whose
  /// allocation also holds `besidesPerVoxel` bytes a voxel (e.g. the features' 8-bit codes):
  /// returns whether its arrays are bytes (for Automatic: float when those fit, else 8-bit and
  /// `notice` says so); throws requireMemory's InputError, with `what` and `advice`, naming the
  /// bytes of the precision chosen, when they do not fit.
  static bool RequireClassificationMemory(int precision, const char* filter, std::size_t voxels, std::size_t classes,
    std::size_t besidesPerVoxel, const std::string& what, const std::string& advice, std::string& notice);
  ///@}

  /// The per-voxel results of one prediction, kept so that an execution that changes nothing
  /// the prediction depends on reuses them.
  struct Prediction
  {
    // vtkFloatArray, or vtkUnsignedCharArray with VALUE_SCALE 1/255 (bytes)
    std::vector<vtkSmartPointer<vtkDataArray>> probability;
    vtkSmartPointer<vtkIntArray> label;
    vtkSmartPointer<vtkDataArray> confidence;
    vtkSmartPointer<vtkDataArray> uncertainty;
    bool bytes = false;
    double seconds = 0.0;

    /// Allocates the arrays (names from the class names by sparsevr::classArrayNames, the rule the
    /// Probabilistic Volume finds them by), in float or in bytes, and returns where predict() writes.
    sparsevr::forest::PredictionOutput Allocate(
      std::size_t voxels, const std::vector<std::string>& classNames, bool bytes);
    /// Where predict() writes voxels from `at` on.
    sparsevr::forest::PredictionOutput Output(std::size_t at) const;
    /// Adds the arrays to the output's point data (replacing arrays of the same names).
    void Attach(vtkImageData* output) const;
    /// Caches the arrays' ranges (see vtkSparseVRDataUtilities::ComputeAndCacheRange); call
    /// once predict() has filled them.
    void CacheRanges() const;
    /// The voxels `voxels` of `from` (allocated here as `from`'s arrays: names, precision,
    /// keys), in that order.
    void TakeVoxels(const Prediction& from, const std::vector<std::size_t>& voxels,
      const std::vector<std::string>& classNames);
  };

  /// Makes `output` an empty image on `extent` of `geometry`'s grid (its origin and direction, its
  /// spacing times `stride`: the coarse preview's grid at a stride above 1) with `geometry`'s
  /// field data, for the classification arrays to be attached to.
  static void InitializeOnGrid(vtkImageData* output, vtkImageData* geometry, const sparsevr::Extent& extent, int stride = 1);

  /// Field-data arrays describing a model: importance, OOB accuracy, trees, depth.
  static void AddModelFieldData(vtkFieldData* fieldData, const sparsevr::forest::ForestModel& model);
  static void AddValue(vtkFieldData* fieldData, const char* name, double value);

  /// What a classification's output carries in its field data: LabelNames, the seeds'
  /// ClassColors (for the Probabilistic Volume's defaults), the model's summaries, the seconds of
  /// its stages and Recomputed (quantise, train, predict: 1 where this execution did it).
  static void AddClassificationFieldData(vtkFieldData* fieldData, const sparsevr::forest::ForestModel& model,
    vtkFieldData* seedsFieldData, double quantiseSeconds, double trainSeconds, double predictSeconds,
    const int recomputed[3]);

  /// The classifier's training parameters.
  static sparsevr::forest::ForestParameters ParametersOf(vtkForestClassifier* classifier);
  /// The seeds' identity (for a cache key): their voxels (in the whole volume) and labels.
  static std::uint64_t HashSeeds(const sparsevr::forest::SeedSet& seeds);
  /// The parameters as text (for a cache key).
  static std::string DescribeParameters(const sparsevr::forest::ForestParameters& parameters);

  /// The seeds on the features' grid (vtkSparseVRDataUtilities::CheckSameGrid, with what to do).
  static bool CheckSeedsGrid(vtkInformation* inputInfo, vtkImageData* input, vtkInformation* seedsInfo,
    vtkImageData* seeds, std::string& error);
  /// Why an input without feature arrays cannot be classified, listing its point arrays.
  static std::string NoFeaturesError(vtkImageData* input);

  /// Warnings about classes without seeds or with a single seed voxel (empty when none).
  static std::string SeedWarnings(const sparsevr::forest::SeedSet& seeds, const std::vector<std::string>& classNames);
  /// The codes (voxel-major, F per voxel) of the voxels of `part`, from codes over `box`
  /// (`part` inside `box`).
  static std::vector<std::uint8_t> CodesOf(
    const std::uint8_t* codes, const sparsevr::Extent& box, const sparsevr::Extent& part, std::size_t F);

  /// Collective: `train` run on rank 0 only and its forest broadcast to every rank (complete,
  /// forest/DistributedForest's broadcastModel), so that every rank predicts with the one forest.
  /// A refusal on rank 0 is thrown as InputError on every rank, a cancel as Cancelled.
  static std::shared_ptr<sparsevr::forest::ForestModel> TrainOnRankZero(
    sparsevr::Communicator& comm, const std::function<sparsevr::forest::ForestModel()>& train);

  /// Warnings about a forest that found no split, or a FeaturesPerSplit above the feature count.
  static std::string DegenerateForestNotice(
    const sparsevr::forest::ForestModel& model, vtkForestClassifier* classifier, std::size_t numberOfFeatures);
};

#endif
