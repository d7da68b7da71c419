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
#include "forest/FeatureQuantiser.h"
#include "forest/ForestModel.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class vtkFieldData;
class vtkForestClassifier;
class vtkImageData;
class vtkInformation;

namespace sparsevr
{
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

  /// The per-voxel results of one prediction, kept so that an execution that changes nothing
  /// the prediction depends on reuses them.
  struct Prediction
  {
    std::vector<vtkSmartPointer<vtkFloatArray>> probability;
    vtkSmartPointer<vtkIntArray> label;
    vtkSmartPointer<vtkFloatArray> confidence;
    vtkSmartPointer<vtkFloatArray> uncertainty;
    double seconds = 0.0;

    /// Allocates the arrays (names from the class names by sparsevr::classArrayNames, the rule the
    /// Probabilistic Volume finds them by) and returns where predict() writes.
    sparsevr::forest::PredictionOutput Allocate(std::size_t voxels, const std::vector<std::string>& classNames);
    /// Adds the arrays to the output's point data (replacing arrays of the same names).
    void Attach(vtkImageData* output) const;
    /// Caches the arrays' ranges (see vtkSparseVRDataUtilities::ComputeAndCacheRange); call
    /// once predict() has filled them.
    void CacheRanges() const;
  };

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
  /// Warnings about a forest that found no split, or a FeaturesPerSplit above the feature count.
  static std::string DegenerateForestNotice(
    const sparsevr::forest::ForestModel& model, vtkForestClassifier* classifier, std::size_t numberOfFeatures);
};

#endif
