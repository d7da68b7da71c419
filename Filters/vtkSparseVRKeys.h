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
class vtkInformationIntegerKey;

class SPARSEVRFILTERS_EXPORT vtkSparseVRKeys : public vtkObject
{
public:
  static vtkSparseVRKeys* New();
  vtkTypeMacro(vtkSparseVRKeys, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  static vtkInformationIntegerKey* FEATURE_ARRAY();
  static vtkInformationDoubleKey* EXTENT_BYTES_PER_VOXEL();
  static vtkInformationDoubleKey* VALUE_SCALE();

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

protected:
  vtkSparseVRKeys() = default;
  ~vtkSparseVRKeys() override = default;

private:
  vtkSparseVRKeys(const vtkSparseVRKeys&) = delete;
  void operator=(const vtkSparseVRKeys&) = delete;
};

#endif
