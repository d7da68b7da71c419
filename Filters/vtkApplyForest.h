/**
 * @class   vtkApplyForest
 * @brief   Classifies a volume with a forest saved by the Forest Classifier ("Apply Forest").
 *
 * Loads ModelFileName (written by vtkForestClassifier's ModelFileName) and classifies every
 * voxel of the input, which must carry the point arrays the forest was trained on, by name (the
 * next time step, a second scan processed with the same feature filters and settings). The
 * features are quantised with the bin edges stored in the model, so the training volume gets
 * exactly the probabilities the Forest Classifier gave it. A model whose features are not all
 * in the input (one-component point arrays of the same names) is refused with a message naming
 * the missing and the extra ones; feature arrays of the input the model does not use are
 * ignored with a warning.
 *
 * Output: the input plus Probability_<name> per class, Label, Confidence and Uncertainty as
 * the Forest Classifier writes them, and field data LabelNames (the model's), OOBAccuracy,
 * FeatureNames, FeatureImportance, NumberOfTrees, MeanTreeDepth, SeedsPerClass (of training)
 * and PredictSeconds. ProbabilityPrecision as the Forest Classifier's (Float, 8-bit, Automatic:
 * float where it fits, else 8-bit with a warning). The model is read again only when the file name or the file's
 * modification time changes.
 */

#ifndef vtkApplyForest_h
#define vtkApplyForest_h

#include "SparseVRFiltersModule.h"
#include "vtkImageAlgorithm.h"

#include <memory>
#include <string>

class SPARSEVRFILTERS_EXPORT vtkApplyForest : public vtkImageAlgorithm
{
public:
  static vtkApplyForest* New();
  vtkTypeMacro(vtkApplyForest, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The forest model file. Default empty.
  vtkSetStdStringFromCharMacro(ModelFileName);
  vtkGetCharFromStdStringMacro(ModelFileName);
  ///@}

  ///@{
  /// How Probability_<class>, Confidence and Uncertainty are stored, as the Forest
  /// Classifier's ProbabilityPrecision (vtkForestHelpers::Precision). Default 2 (Automatic).
  vtkSetMacro(ProbabilityPrecision, int);
  vtkGetMacro(ProbabilityPrecision, int);
  ///@}

protected:
  vtkApplyForest();
  ~vtkApplyForest() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ModelFileName;
  int ProbabilityPrecision = 2; // vtkForestHelpers::AutomaticPrecision

private:
  vtkApplyForest(const vtkApplyForest&) = delete;
  void operator=(const vtkApplyForest&) = delete;

  struct Cache;
  std::unique_ptr<Cache> Cached;
};

#endif
