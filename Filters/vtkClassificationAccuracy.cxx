#include "vtkClassificationAccuracy.h"

#include "vtkSparseVRDataUtilities.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include "accuracy/ClassificationAccuracy.h"
#include "common/ClassNames.h"
#include "common/Memory.h"

#include <string>
#include <vector>

vtkStandardNewMacro(vtkClassificationAccuracy);

void vtkClassificationAccuracy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PredictedArrayName: " << this->PredictedArrayName << "\n";
  os << indent << "TrueArrayName: " << this->TrueArrayName << "\n";
}

int vtkClassificationAccuracy::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkClassificationAccuracy::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkTable* output = vtkTable::GetData(outputVector);
  if (!input)
  {
    vtkErrorMacro("Classification Accuracy needs a dataset with a predicted and a true label array.");
    return 0;
  }
  std::string predictedError, trueError;
  vtkDataArray* predictedArray = vtkSparseVRDataUtilities::GetNamedPointArray(input, this->PredictedArrayName,
    "PredictedArray", vtkSparseVRDataUtilities::ArrayRole::Labels, predictedError);
  vtkDataArray* trueArray = vtkSparseVRDataUtilities::GetNamedPointArray(
    input, this->TrueArrayName, "TrueArray", vtkSparseVRDataUtilities::ArrayRole::Labels, trueError);
  if (!predictedArray || !trueArray)
  {
    vtkErrorMacro("Classification Accuracy needs two point arrays on the same dataset: the "
                  "prediction (e.g. Label from the Forest Classifier) and the ground truth (e.g. "
                  "TrueLabel). "
      << (!predictedArray ? "The predicted array: " + predictedError + " " : "")
      << (!trueArray ? "The true label array: " + trueError + " " : "")
      << "To compare arrays of two datasets on the same grid, first merge them with Append "
         "Attributes.");
    return 0;
  }
  std::string error;
  if (!vtkSparseVRDataUtilities::CheckMemory(sparsevr::bytesFor(static_cast<std::size_t>(input->GetNumberOfPoints()), 8),
        "Classification Accuracy", "both label arrays as ints, 8 bytes per voxel",
        "Compare a smaller volume (Extract Subset) or free memory.", error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  std::vector<int> predicted, truth;
  if (!vtkSparseVRDataUtilities::ExtractLabels(predictedArray, "The predicted label array", predicted, error) ||
    !vtkSparseVRDataUtilities::ExtractLabels(trueArray, "The true label array", truth, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (predicted.size() != truth.size())
  {
    vtkErrorMacro("The predicted and true label arrays differ in length; both must be point arrays.");
    return 0;
  }

  sparsevr::accuracy::ConfusionMatrix matrix;
  try
  {
    matrix = sparsevr::accuracy::confusionMatrix(truth.data(), predicted.data(), truth.size());
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  const auto scores = sparsevr::accuracy::classScores(matrix);
  const auto givenNames = vtkSparseVRDataUtilities::GetLabelNames(input->GetFieldData());
  const int L = matrix.numberOfClasses;
  // one column per class even when LabelNames repeats a name (the forest's rule, "same_3")
  const auto names = sparsevr::uniqueClassNames(givenNames, L, "class ");
  const std::string renamed = sparsevr::renamedClassesNotice(givenNames, names);
  if (!renamed.empty())
  {
    vtkWarningMacro(<< renamed);
  }

  auto makeDouble = [](const char* name) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    return a;
  };
  auto makeCount = [](const std::string& name) {
    vtkNew<vtkIdTypeArray> a;
    a->SetName(name.c_str());
    return a;
  };
  vtkNew<vtkIntArray> classColumn;
  classColumn->SetName("Class");
  vtkNew<vtkStringArray> nameColumn;
  nameColumn->SetName("Name");
  auto dice = makeDouble("Dice");
  auto precision = makeDouble("Precision");
  auto recall = makeDouble("Recall");
  auto tp = makeCount("TruePositives");
  auto predictedCount = makeCount("PredictedVoxels");
  auto trueCount = makeCount("TrueVoxels");
  std::vector<vtkSmartPointer<vtkIdTypeArray>> confusion;
  for (int c = 1; c <= L; ++c)
  {
    confusion.push_back(makeCount("Predicted " + vtkSparseVRDataUtilities::ClassName(names, c)));
  }
  for (int c = 1; c <= L; ++c)
  {
    const auto& s = scores[static_cast<std::size_t>(c - 1)];
    classColumn->InsertNextValue(c);
    nameColumn->InsertNextValue(vtkSparseVRDataUtilities::ClassName(names, c));
    dice->InsertNextValue(s.dice);
    precision->InsertNextValue(s.precision);
    recall->InsertNextValue(s.recall);
    tp->InsertNextValue(static_cast<vtkIdType>(s.truePositives));
    predictedCount->InsertNextValue(static_cast<vtkIdType>(s.predictedVoxels));
    trueCount->InsertNextValue(static_cast<vtkIdType>(s.trueVoxels));
    for (int p = 1; p <= L; ++p)
    {
      confusion[static_cast<std::size_t>(p - 1)]->InsertNextValue(static_cast<vtkIdType>(matrix.at(c, p)));
    }
  }
  output->AddColumn(classColumn);
  output->AddColumn(nameColumn);
  output->AddColumn(dice);
  output->AddColumn(precision);
  output->AddColumn(recall);
  output->AddColumn(tp);
  output->AddColumn(predictedCount);
  output->AddColumn(trueCount);
  for (auto& column : confusion)
  {
    output->AddColumn(column);
  }

  auto meanDice = makeDouble("MeanDice");
  meanDice->InsertNextValue(
    sparsevr::accuracy::meanForegroundDice(scores, sparsevr::backgroundClasses(givenNames, L)));
  output->GetFieldData()->AddArray(meanDice);
  std::uint64_t evaluated = 0;
  for (auto count : matrix.counts)
  {
    evaluated += count;
  }
  auto addCount = [&](const char* name, std::uint64_t value) {
    auto a = makeCount(name);
    a->InsertNextValue(static_cast<vtkIdType>(value));
    output->GetFieldData()->AddArray(a);
  };
  addCount("EvaluatedVoxels", evaluated + matrix.unclassified);
  addCount("IgnoredVoxels", matrix.ignored);
  addCount("UnclassifiedVoxels", matrix.unclassified);
  vtkSparseVRDataUtilities::SetLabelNames(output->GetFieldData(), givenNames.empty() ? givenNames : names);
  return 1;
}
