#include "vtkFeatureFamilyChoice.h"

#include "vtkSparseVRDataUtilities.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <sstream>

bool vtkFeatureFamilyChoice::Prepare(
  vtkImageData* input, vtkImageData* seeds, const std::string& seedArray, std::string& error)
{
  if (!vtkSparseVRDataUtilities::CheckSameGrid(nullptr, input, "Input", nullptr, seeds, "Seeds input",
        "Auto validates features on the seed voxels: give it the seeds the Forest Classifier uses, made on this volume.",
        error))
  {
    return false;
  }
  vtkDataArray* labels = vtkSparseVRDataUtilities::GetNamedPointArray(
    seeds, seedArray, "SeedArray", vtkSparseVRDataUtilities::ArrayRole::Labels, error);
  if (!labels)
  {
    return false;
  }
  std::vector<int> values;
  if (!vtkSparseVRDataUtilities::ExtractSeedLabels(labels, "The seed array", values, error))
  {
    return false;
  }
  this->Folds = sparsevr::forest::sliceFolds(values.data(), sparsevr::Extent::fromArray(input->GetExtent()));
  std::vector<std::string> names;
  for (const std::string& name : vtkForestHelpers::MarkedFeatureNames(input))
  {
    // a CSC filter upstream (e.g. another level of features) counts as present, positions do not
    // describe the data
    if (name.rfind("Position_", 0) != 0)
    {
      names.push_back(name);
    }
  }
  return names.empty() || vtkForestHelpers::CollectFeatures(input, names, this->Present, error);
}

void vtkFeatureFamilyChoice::ChooseBeforeCoding(const sparsevr::ProgressRange& progress, bool chooseResolution)
{
  this->Options.chooseResolution = chooseResolution;
  this->Result = sparsevr::csc::chooseBeforeCoding(this->Present.columns, this->Folds, this->Options, progress);
}

void vtkFeatureFamilyChoice::AddFieldData(vtkFieldData* fd) const
{
  vtkNew<vtkStringArray> kept;
  kept->SetName("AutoFeatures");
  // the present families by their arrays' prefixes (FB_..., Tzeng11_...), then CSC when kept
  std::vector<std::string> families;
  for (const std::string& name : this->Present.names)
  {
    const std::string family = name.substr(0, name.find('_'));
    if (std::find(families.begin(), families.end(), family) == families.end())
    {
      families.push_back(family);
      kept->InsertNextValue(family);
    }
  }
  if (this->KeepsCSC())
  {
    kept->InsertNextValue("CSC");
  }
  fd->RemoveArray("AutoFeatures");
  fd->AddArray(kept);
  vtkNew<vtkDoubleArray> scores;
  scores->SetName("AutoFeatureScores");
  scores->InsertNextValue(this->Result.scoreWithout);
  fd->RemoveArray("AutoFeatureScores");
  fd->AddArray(scores);
  vtkNew<vtkDoubleArray> confidence;
  confidence->SetName("AutoFeatureConfidence");
  confidence->InsertNextValue(this->Result.confidenceWithout);
  fd->RemoveArray("AutoFeatureConfidence");
  fd->AddArray(confidence);
  fd->RemoveArray("AutoLevelResolution");
  if (this->Options.chooseResolution && this->KeepsCSC())
  {
    vtkNew<vtkStringArray> resolution;
    resolution->SetName("AutoLevelResolution");
    resolution->InsertNextValue(
      this->Result.resolution == sparsevr::csc::LevelResolution::Pyramid ? "Pyramid" : "Full");
    fd->AddArray(resolution);
  }
  auto* reasons = vtkStringArray::SafeDownCast(fd->GetAbstractArray("AutoModel"));
  if (!reasons)
  {
    vtkNew<vtkStringArray> created;
    created->SetName("AutoModel");
    fd->AddArray(created);
    reasons = created;
  }
  for (const std::string& reason : this->Result.reasons)
  {
    reasons->InsertNextValue(reason);
  }
}
