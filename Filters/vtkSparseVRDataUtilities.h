// Conversions shared by SparseVR's VTK adapters: label arrays to plain integer vectors with the
// checks a user's file deserves, the "LabelNames" field array that names classes 1..L, and the
// image grids (the map from world coordinates to voxels, and the one same-grid check of every
// filter that takes seeds). Not wrapped: the adapters use it, users do not.
#ifndef vtkSparseVRDataUtilities_h
#define vtkSparseVRDataUtilities_h

#include "vtkSmartPointer.h"

#include <cstddef>
#include <string>
#include <vector>

class vtkDataArray;
class vtkDataObject;
class vtkDataSet;
class vtkFloatArray;
class vtkFieldData;
class vtkImageData;
class vtkInformation;

namespace sparsevr
{
namespace seeds
{
class GridGeometry;
}
}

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

  /**
   * ExtractLabels for a seed array: also refuses a negative value (seeds are 0 = not labeled or
   * classes 1, 2, ...), as the Forest Classifier does, naming the value and its point. Every
   * filter that reads seeds (Seed Editor, Scribble, Hierarchical CSC Features' Auto) uses it, so
   * that a -3 is refused where it enters rather than passed on.
   */
  static bool ExtractSeedLabels(vtkDataArray* array, const std::string& what, std::vector<int>& labels,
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

  /**
   * A float array of `tuples` uninitialised values on transparent huge pages
   * (sparsevr::allocateOnHugePages, which it frees): for the arrays a filter fills completely. Through 4 KiB
   * pages the first touch of a new array was a sixth of a streamed classification's time
   * (perf, 256^3 in slabs), since every slab's arrays are new.
   */
  static vtkSmartPointer<vtkFloatArray> NewFloatArray(const std::string& name, std::size_t tuples);

  /**
   * vtkImageData::Crop, with each point array copied a row (an x run) at a time: VTK 9.2's
   * Crop copies every voxel of every array through vtkDataSetAttributes::CopyData, 7% of a
   * streamed classification (the input's arrays passed through each slab's features). Arrays
   * whose memory is not one contiguous block of values, and cell data, go through VTK's Crop.
   */
  static void CropImage(vtkImageData* image, const int extent[6]);

  /**
   * Empties the outputs of ParaView's post filters reading the output of `outInfo` (each a
   * shallow copy of it), so that a filter about to replace its arrays does not hold the old ones
   * beside the new: a re-classified 1024x1024x256 volume found its previous 6 GB of arrays still
   * held, and no plane of features fitted beside a second set. They are filled again when they
   * next execute, after this filter. Only direct consumers are visited (see forgetCombinedExtents
   * in vtkSparseVRParallel: ParaView leaves deleted executives further down the list).
   */
  static void ReleasePostFilterCopies(vtkInformation* outInfo);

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

  /**
   * An image's whole grid: whole extent (from the pipeline information when it has one, else the
   * image's extent), origin, spacing and direction matrix (row-major). These come from the image
   * when it holds points, else from the pipeline information (a rank with an empty piece, or a
   * request before any data): VTK 9.2's executive does not pass DIRECTION on to the outputs'
   * information, so the data is the more reliable source.
   */
  struct ImageGrid
  {
    int whole[6] = { 0, -1, 0, -1, 0, -1 };
    double origin[3] = { 0.0, 0.0, 0.0 };
    double spacing[3] = { 1.0, 1.0, 1.0 };
    double direction[9] = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
  };
  static ImageGrid GridOf(vtkInformation* info, vtkImageData* image);
  /// The same whole extent, and origin, spacing (relative tolerance 1e-6 of the spacing) and
  /// direction matrix (1e-6): seeds on grids that differ land on other voxels.
  static bool SameGrid(const ImageGrid& a, const ImageGrid& b);
  /// "dims 20 x 16 x 8 (extent 0..19 0..15 0..7), origin ..., spacing ..., direction ...".
  static std::string DescribeGrid(const ImageGrid& grid);
  /**
   * The one same-grid check of the filters that take seeds (Forest Classifier, Seed Editor,
   * Hierarchical CSC Features' Auto): false with `error` naming both grids when `other` (e.g. the
   * Seeds input, named `otherName`) is not on `volume`'s grid. `remedy` says what would work.
   * `volumeInfo` and `otherInfo` may be null (the images' own grids are used).
   */
  static bool CheckSameGrid(vtkInformation* volumeInfo, vtkImageData* volume, const std::string& volumeName,
    vtkInformation* otherInfo, vtkImageData* other, const std::string& otherName, const std::string& remedy,
    std::string& error);

  /**
   * The features (Filter Bank, Intensity Features) filter in voxel space with the spacing along
   * each image axis. That is exact for any direction matrix that is a rotation or reflection (an
   * oblique scan): the spacing is measured along the image's axes, and every feature is a
   * rotation invariant (Gaussians, gradient magnitude, Laplacian, sorted eigenvalues) or taken
   * along the image's own axes. A direction matrix that also scales or shears (VTK allows it)
   * makes a voxel's world size differ from the spacing: false with `error` naming the matrix and
   * `what` (the filter) then, rather than features at the wrong scale.
   */
  static bool CheckVoxelAxes(vtkInformation* info, vtkImageData* image, const std::string& what, std::string& error);

  /**
   * The map between world coordinates and voxels of `image`'s whole grid (see GridOf), for the
   * kernels that take world coordinates (strokes): VTK's IndexToPhysical matrix
   * (vtkImageData::ComputeIndexToPhysicalMatrix, which honours the direction matrix) and its
   * inverse (vtkMatrix4x4::Invert). Throws sparsevr::InputError, naming `what`, when the grid has
   * no such map (spacing 0 or not finite, a singular direction matrix).
   */
  static sparsevr::seeds::GridGeometry GetGridGeometry(vtkInformation* info, vtkImageData* image, const std::string& what);

  /// The voxel count of `image`, or false with `error` set when its extent is empty or the
  /// count overflows the indices.
  static bool CheckedVoxelCount(vtkImageData* image, const std::string& what, std::size_t& voxels,
    std::string& error);
};

#endif
