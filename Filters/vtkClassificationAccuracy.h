/**
 * @class   vtkClassificationAccuracy
 * @brief   Dice, precision, recall and confusion matrix of a predicted label array.
 *
 * Compares two integer point arrays of the input: the prediction (PredictedArrayName, default
 * "Label", as the Forest Classifier writes it) and the ground truth (TrueArrayName, default
 * "TrueLabel"). Voxels whose truth is 0 or less are not counted. Output: a vtkTable with one row
 * per class 1..L: Class, Name (from the input's "LabelNames"), Dice, Precision, Recall,
 * TruePositives, PredictedVoxels, TrueVoxels, then one column "Predicted <name>" per class
 * holding the confusion matrix (row = true class, column = predicted class). Field data:
 * "MeanDice" (mean Dice over the classes that are not background: classes named "background",
 * "outside" or "other", or class 1 when the input names no class), "EvaluatedVoxels",
 * "IgnoredVoxels" (truth 0 or less) and "UnclassifiedVoxels" (prediction outside 1..L), and
 * "AccuracyNotes", one sentence per thing a reader must know: negative true labels (left out like
 * 0, and warned), a truth that labels no voxel (nothing to score: every score NaN, warned), the
 * classes whose Dice, Precision or Recall is NaN and why, and why MeanDice is NaN (warned).
 * Undefined ratios are NaN, never without a note.
 */

#ifndef vtkClassificationAccuracy_h
#define vtkClassificationAccuracy_h

#include "SparseVRFiltersModule.h"
#include "vtkTableAlgorithm.h"

#include <string>

class SPARSEVRFILTERS_EXPORT vtkClassificationAccuracy : public vtkTableAlgorithm
{
public:
  static vtkClassificationAccuracy* New();
  vtkTypeMacro(vtkClassificationAccuracy, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Point array with the predicted classes. Default "Label".
  vtkSetStdStringFromCharMacro(PredictedArrayName);
  vtkGetCharFromStdStringMacro(PredictedArrayName);
  ///@}

  ///@{
  /// Point array with the true classes (0 or less = not labeled). Default "TrueLabel".
  vtkSetStdStringFromCharMacro(TrueArrayName);
  vtkGetCharFromStdStringMacro(TrueArrayName);
  ///@}

protected:
  vtkClassificationAccuracy() = default;
  ~vtkClassificationAccuracy() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string PredictedArrayName = "Label";
  std::string TrueArrayName = "TrueLabel";

private:
  vtkClassificationAccuracy(const vtkClassificationAccuracy&) = delete;
  void operator=(const vtkClassificationAccuracy&) = delete;
};

#endif
