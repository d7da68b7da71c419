// The VTK side of Auto's choice of feature families (csc/FamilyChoice.h) for Hierarchical CSC
// Features: the features a volume already carries, the seeds' stroke slices, and the field data
// that records the choice. Not wrapped: the CSC adapter uses it, users do not.
#ifndef vtkFeatureFamilyChoice_h
#define vtkFeatureFamilyChoice_h

#include "vtkForestHelpers.h"

#include "common/Progress.h"
#include "csc/FamilyChoice.h"
#include "forest/SliceValidation.h"

#include <string>
#include <vector>

class vtkFieldData;
class vtkImageData;

class vtkFeatureFamilyChoice
{
public:
  /// Reads the input's feature arrays (marked as SparseVR features) and the seeds (the point
  /// array `seedArray` of `seeds`, on the input's grid). False with `error` when the seeds do
  /// not fit.
  bool Prepare(vtkImageData* input, vtkImageData* seeds, const std::string& seedArray, std::string& error);

  /// The choice, made before coding (csc/FamilyChoice.h); with `chooseResolution` also the
  /// level resolution of the CSC computed (Auto's cheapest models).
  void ChooseBeforeCoding(const sparsevr::ProgressRange& progress, bool chooseResolution);

  const sparsevr::csc::FamilyChoice& Choice() const { return this->Result; }
  bool KeepsCSC() const { return this->Result.decision != sparsevr::csc::FamilyChoice::WithoutCSC; }

  /// AutoFeatures ("FilterBank"-like names of the families kept), AutoFeatureScores (the
  /// input's features' validation score; -1 = not measured), AutoFeatureConfidence (its held-out
  /// seeds' mean probability of their own class; -1 = not measured), AutoLevelResolution ("Full" or
  /// "Pyramid", when chosen and CSC is computed) and the reasons, appended to AutoModel.
  void AddFieldData(vtkFieldData* fieldData) const;

private:
  vtkForestHelpers::Features Present;
  sparsevr::forest::SliceFolds Folds;
  sparsevr::csc::FamilyChoiceOptions Options;
  sparsevr::csc::FamilyChoice Result;
};

#endif
