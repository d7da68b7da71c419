// Conversions shared by SparseVR's VTK adapters: label arrays to plain integer vectors with the
// checks a user's file deserves, and the "LabelNames" field array that names classes 1..L.
// Not wrapped: the adapters use it, users do not.
#ifndef vtkSparseVRDataUtilities_h
#define vtkSparseVRDataUtilities_h

#include <string>
#include <vector>

class vtkDataArray;
class vtkDataObject;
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

  /// Names of the point arrays of `image`, for messages listing what is available.
  static std::string ListPointArrays(vtkImageData* image);
};

#endif
