/**
 * @class   vtkSparseVRKeys
 * @brief   Information keys SparseVR puts on the arrays it produces.
 *
 * FEATURE_ARRAY marks a point array as a per-voxel feature (CSC response maps, intensity
 * features, positions). The Forest Classifier's array selection lists only arrays with this key,
 * and uses all of them when no selection is given, so ground-truth or seed arrays that travel
 * with the volume are never fed to the forest by accident.
 */

#ifndef vtkSparseVRKeys_h
#define vtkSparseVRKeys_h

#include "SparseVRFiltersModule.h"
#include "vtkObject.h"

class vtkAbstractArray;
class vtkInformation;
class vtkInformationDoubleKey;
class vtkInformationIdTypeKey;
class vtkInformationIntegerKey;
class vtkInformationIntegerVectorKey;

class SPARSEVRFILTERS_EXPORT vtkSparseVRKeys : public vtkObject
{
public:
  static vtkSparseVRKeys* New();
  vtkTypeMacro(vtkSparseVRKeys, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  static vtkInformationIntegerKey* FEATURE_ARRAY();
  static vtkInformationDoubleKey* EXTENT_BYTES_PER_VOXEL();
  static vtkInformationDoubleKey* VALUE_SCALE();
  static vtkInformationIntegerVectorKey* LABELED_EXTENT();
  static vtkInformationIdTypeKey* LABELED_EXTENT_TIME();

  /// Sets EXTENT_BYTES_PER_VOXEL on `outInfo` (in RequestInformation): `own` plus the input's
  /// (when it has one).
  static void SetExtentBytesPerVoxel(vtkInformation* inInfo, vtkInformation* outInfo, double own);
  /// EXTENT_BYTES_PER_VOXEL of an input, read through the post filter ParaView puts after every
  /// source's output (it passes the data on and does not copy this key); false when the
  /// producer does not say (it computes the whole volume whatever it is asked).
  static bool GetExtentBytesPerVoxel(vtkInformation* inInfo, double& bytes);

  /// Marks an array as a feature array.
  static void MarkAsFeature(vtkAbstractArray* array);
  /// True when the array carries FEATURE_ARRAY with a non-zero value.
  static bool IsFeature(vtkAbstractArray* array);

  /// Sets VALUE_SCALE on an array.
  static void SetValueScale(vtkAbstractArray* array, double scale);
  /// VALUE_SCALE of an array, 0 when it has none (its values are what they say).
  static double GetValueScale(vtkAbstractArray* array);

  /// Sets LABELED_EXTENT on a label array: the extent (of the array's data set) outside which
  /// every value is 0, for the array as it is now (LABELED_EXTENT_TIME keeps its MTime). The Seed
  /// Editor's seeds carry the box its strokes changed, so that the Forest Classifier finds the
  /// seeds of a 256^3 volume in one slice instead of reading all 16.8 M voxels every stroke.
  static void SetLabeledExtent(vtkAbstractArray* array, const int extent[6]);
  /// The array's LABELED_EXTENT; false when it has none, or when the array was modified since it
  /// was set (a copy of the array, or its values changed, no longer promise the extent).
  static bool GetLabeledExtent(vtkAbstractArray* array, int extent[6]);

protected:
  vtkSparseVRKeys() = default;
  ~vtkSparseVRKeys() override = default;

private:
  vtkSparseVRKeys(const vtkSparseVRKeys&) = delete;
  void operator=(const vtkSparseVRKeys&) = delete;
};

#endif
