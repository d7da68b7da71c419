// Conversions shared by SparseVR's VTK adapters: label arrays to plain integer vectors with the
// checks a user's file deserves, and the "LabelNames" field array that names classes 1..L.
// Not wrapped: the adapters use it, users do not.
#ifndef vtkSparseVRDataUtilities_h
#define vtkSparseVRDataUtilities_h

#include <cstddef>
#include <string>
#include <vector>

class vtkDataArray;
class vtkDataObject;
class vtkDataSet;
class vtkFieldData;
class vtkImageData;

class vtkSparseVRDataUtilities
{
public:
  /// Names of the point arrays and field arrays SparseVR reads and writes by default.
  static const char* IntensityArrayName() { return "Intensity"; }
  static const char* TrueLabelArrayName() { return "TrueLabel"; }
  static const char* SeedArrayName() { return "Seeds"; }
  static const char* LabelArrayName() { return "Label"; }
  static const char* LabelNamesArrayName() { return "LabelNames"; }

  /// Entry n of the result names class n+1; empty when the field data has no LabelNames.
  static std::vector<std::string> GetLabelNames(vtkFieldData* fieldData);
  static void SetLabelNames(vtkFieldData* fieldData, const std::vector<std::string>& names);
  /// The class's name, or "class <c>" when none is given.
  static std::string ClassName(const std::vector<std::string>& names, int c);

  /**
   * Copies a one-component label array into `labels`. Integer arrays are taken as they are;
   * floating-point arrays are accepted only when every value is a whole number (label volumes
   * saved as float by other tools). On failure returns false and explains why in `error`,
   * naming the array as `what`.
   */
  static bool ExtractLabels(vtkDataArray* array, const std::string& what, std::vector<int>& labels,
    std::string& error);

  /// True when every value of a one-component array is finite; `firstBad` gets the first index
  /// that is not.
  static bool AllFinite(vtkDataArray* array, long long& firstBad);

  /**
   * Computes the range of a one-component float or int array in one plain pass and stores it
   * where vtkDataArray caches its range (and finite range). ParaView gathers the range of every
   * new array after each update; VTK 9.2's own computation cost about 50 ns a value on this
   * project's machine (0.16 s for the Forest Classifier's six new arrays at 64^3, on every
   * stroke), a plain pass about 1 ns. The cache lasts until the array is modified.
   */
  static void ComputeAndCacheRange(vtkDataArray* array);
  /// The two halves of it: the pass (thread-safe, for different arrays at once) and the cache.
  static bool ComputeRange(vtkDataArray* array, double range[2], double finiteRange[2]);
  static void CacheRange(vtkDataArray* array, const double range[2], const double finiteRange[2]);
  /// ComputeAndCacheRange for many arrays, the passes in parallel (OpenMP, one array per task).
  /// Every filter that adds feature arrays calls it: ParaView gathers the range of each one
  /// before the next filter can be set up (e.g. when a Forest Classifier is added).
  static void ComputeAndCacheRanges(const std::vector<vtkDataArray*>& arrays);

  /// Names of the point arrays of `image`, for messages listing what is available.
  static std::string ListPointArrays(vtkImageData* image);

  /// What an array picked by name is for: data (an intensity to code or compute features from)
  /// or labels (classes, seeds, ground truth).
  enum class ArrayRole
  {
    Data,
    Labels
  };

  /**
   * The one-component point array `name` of `data`, named by the filter property `property`
   * (e.g. "Scalars"). An array that does not fit is an error, never a reason to take another:
   * returns nullptr with `error` saying whether the array is missing, cell or field data only,
   * or has several components, listing the arrays present and those that would work. For data
   * arrays, label-like arrays (sparsevr::isAnswerArrayName) are not offered as working choices.
   * An empty name means the active point scalars, refused for data when they hold labels.
   */
  static vtkDataArray* GetNamedPointArray(vtkDataSet* data, const std::string& name, const std::string& property,
    ArrayRole role, std::string& error);

  /**
   * The memory guard of the adapters: false with `error` set (the estimate, what is available
   * and `advice`) when `bytes` cannot be allocated. `what` names the filter, `detail` what the
   * bytes are for.
   */
  static bool CheckMemory(std::size_t bytes, const std::string& what, const std::string& detail,
    const std::string& advice, std::string& error);

  /// The voxel count of `image`, or false with `error` set when its extent is empty or the
  /// count overflows the indices.
  static bool CheckedVoxelCount(vtkImageData* image, const std::string& what, std::size_t& voxels,
    std::string& error);
};

#endif
