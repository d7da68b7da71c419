/**
 * @class   vtkProbabilisticVolumeCompositor
 * @brief   Composes per-class probabilities into RGBA with one 1D transfer function per class.
 *
 * The input is image data with one point array per class, named ProbabilityArrayPrefix + the
 * class name ("Probability_<name>", as the Forest Classifier writes them, in label order), with
 * values in [0, 1] that sum to 1 per voxel. For each class n a lookup table gives TableColor(n, p)
 * and its scalar opacity function TableAlpha(n, p) over p in [0, 1] (a ParaView lookup table
 * carries its opacity function; for another vtkScalarsToColors, or a class without a table, the
 * defaults of the paper apply: a constant distinct colour and TableAlpha(p) = p, transparent for
 * a background class). Per voxel (paper, Eq. 8-9):
 *   colour = sum_n TableColor(n, p_n) p_n,   alpha = sum_n TableAlpha(n, p_n) p_n,
 * written as the 4-component unsigned-char point array OutputArrayName() of the output, which
 * has the input's geometry and no other array.
 *
 * GetMTime() includes every lookup table and opacity function, so a pipeline that renders the
 * output recomposes after any transfer-function edit, not only when the data changes. The input
 * is checked (values in [0, 1], sums to 1) only when its probability arrays change.
 */

#ifndef vtkProbabilisticVolumeCompositor_h
#define vtkProbabilisticVolumeCompositor_h

#include "SparseVRRepresentationsModule.h"
#include "vtkImageAlgorithm.h"

#include <memory>
#include <string>
#include <vector>

class vtkDataArray;
class vtkScalarsToColors;

class SPARSEVRREPRESENTATIONS_EXPORT vtkProbabilisticVolumeCompositor : public vtkImageAlgorithm
{
public:
  static vtkProbabilisticVolumeCompositor* New();
  vtkTypeMacro(vtkProbabilisticVolumeCompositor, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Name of the composed RGBA point array of the output.
  static const char* OutputArrayName() { return "ProbabilisticRGBA"; }

  ///@{
  /// Point arrays whose names start with this are class probabilities. Default "Probability_".
  vtkSetStdStringFromCharMacro(ProbabilityArrayPrefix);
  vtkGetCharFromStdStringMacro(ProbabilityArrayPrefix);
  ///@}

  ///@{
  /**
   * Which classes to compose. With ComposeAllProbabilityArrays on (the default), every array
   * with the prefix; otherwise exactly the arrays added here (none: an empty composite). A class
   * left out contributes neither colour nor opacity.
   */
  vtkSetMacro(ComposeAllProbabilityArrays, bool);
  vtkGetMacro(ComposeAllProbabilityArrays, bool);
  vtkBooleanMacro(ComposeAllProbabilityArrays, bool);
  void AddProbabilityArray(const char* name);
  void ClearProbabilityArrays();
  ///@}

  ///@{
  /// The lookup table (with, for a ParaView/VTK discretizable colour transfer function, its
  /// scalar opacity function) that is the transfer function of the class of array `arrayName`.
  void AddClassLookupTable(const char* arrayName, vtkScalarsToColors* lut);
  void RemoveAllClassLookupTables();
  ///@}

  ///@{
  /// 0 = off, 1 = fade (alpha *= 1 - s u), 2 = desaturate (colour towards grey by s u), with u
  /// the voxel's uncertainty and s = UncertaintyStrength. Default 0.
  vtkSetMacro(UncertaintyDisplay, int);
  vtkGetMacro(UncertaintyDisplay, int);
  vtkSetMacro(UncertaintyStrength, double);
  vtkGetMacro(UncertaintyStrength, double);
  ///@}

  ///@{
  /// Point array with the uncertainty in [0, 1]; when absent, 1 - (p_first - p_second) over the
  /// composed classes is used. Default "Uncertainty" (the Forest Classifier's).
  vtkSetStdStringFromCharMacro(UncertaintyArrayName);
  vtkGetCharFromStdStringMacro(UncertaintyArrayName);
  ///@}

  ///@{
  /// Off (default): colour exactly as Eq. 8. On: each class's colour is weighted by its opacity
  /// as well, so transparent classes do not tint the fringe of visible ones.
  vtkSetMacro(OpacityWeightedColor, bool);
  vtkGetMacro(OpacityWeightedColor, bool);
  ///@}

  /// Tolerance of the "probabilities sum to 1" check. Default 0.01.
  vtkSetMacro(SumTolerance, double);
  vtkGetMacro(SumTolerance, double);

  /// Number of samples per class table taken from a lookup table over [0, 1].
  static int GetTableSize() { return 1024; }

  /// True when the last execution produced a composite (its input had probability arrays that
  /// passed the checks and at least one class was composed).
  bool HasComposite() const { return this->CompositeValid; }

#if !defined(__VTK_WRAP__)
  /**
   * The classes found in `image`, in label order: the arrays with `prefix` in the order of its
   * point data, each with the class name (the array name without the prefix) and the defaults of
   * the paper (ClassDefaults.h); class names come from the LabelNames field data when present.
   * Flattened as 6 strings per class: array name, class name, red, green, blue, max opacity.
   */
  static std::vector<std::string> DescribeClasses(vtkImageData* image, const std::string& prefix);
#endif

  vtkMTimeType GetMTime() override;

protected:
  vtkProbabilisticVolumeCompositor();
  ~vtkProbabilisticVolumeCompositor() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ProbabilityArrayPrefix = "Probability_";
  bool ComposeAllProbabilityArrays = true;
  int UncertaintyDisplay = 0;
  double UncertaintyStrength = 1.0;
  std::string UncertaintyArrayName = "Uncertainty";
  bool OpacityWeightedColor = false;
  double SumTolerance = 0.01;
  bool CompositeValid = false;

private:
  vtkProbabilisticVolumeCompositor(const vtkProbabilisticVolumeCompositor&) = delete;
  void operator=(const vtkProbabilisticVolumeCompositor&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
