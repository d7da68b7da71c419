#include "vtkClassificationAccuracy.h"

#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRParallel.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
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
#include "vtkUnsignedCharArray.h"

#include "accuracy/ClassificationAccuracy.h"
#include "common/ClassNames.h"
#include "common/Errors.h"
#include "common/Memory.h"

#include <algorithm>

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
  const auto comm = vtkSparseVRParallel::ForRequest(outputVector->GetInformationObject(0));
  std::vector<int> predicted, truth;
  std::string error;
  if (!input)
  {
    error = "Classification Accuracy needs a dataset with a predicted and a true label array.";
  }
  else if (input->GetNumberOfPoints() > 0)
  {
    std::string predictedError, trueError;
    vtkDataArray* predictedArray = vtkSparseVRDataUtilities::GetNamedPointArray(input, this->PredictedArrayName,
      "PredictedArray", vtkSparseVRDataUtilities::ArrayRole::Labels, predictedError);
    vtkDataArray* trueArray = vtkSparseVRDataUtilities::GetNamedPointArray(
      input, this->TrueArrayName, "TrueArray", vtkSparseVRDataUtilities::ArrayRole::Labels, trueError);
    if (!predictedArray || !trueArray)
    {
      error = "Classification Accuracy needs two point arrays on the same dataset: the prediction (e.g. Label from "
              "the Forest Classifier) and the ground truth (e.g. TrueLabel). " +
        (!predictedArray ? "The predicted array: " + predictedError + " " : std::string()) +
        (!trueArray ? "The true label array: " + trueError + " " : std::string()) +
        "To compare arrays of two datasets on the same grid, first merge them with Append Attributes.";
    }
    else if (!vtkSparseVRDataUtilities::CheckMemory(
               sparsevr::bytesFor(static_cast<std::size_t>(input->GetNumberOfPoints()), 8), "Classification Accuracy",
               "both label arrays as ints, 8 bytes per voxel", "Compare a smaller volume (Extract Subset) or free memory.",
               error))
    {
    }
    else if (vtkSparseVRDataUtilities::ExtractLabels(predictedArray, "The predicted label array", predicted, error) &&
      vtkSparseVRDataUtilities::ExtractLabels(trueArray, "The true label array", truth, error) &&
      predicted.size() != truth.size())
    {
      error = "The predicted and true label arrays differ in length; both must be point arrays.";
    }
  }
  if (!vtkSparseVRParallel::Agree(*comm, this, error))
  {
    return vtkSparseVRParallel::Failed(*comm, { output });
  }

  // each voxel counted once: on a distributed image the lowest rank holding a voxel counts it,
  // elsewhere ghost points are left out
  std::vector<int> ownedTruth, ownedPredicted;
  if (comm->size() > 1)
  {
    std::vector<std::size_t> owned;
    if (auto* image = vtkImageData::SafeDownCast(input))
    {
      const sparsevr::Extent data = sparsevr::Extent::fromArray(image->GetExtent());
      const sparsevr::PieceLayout layout =
        vtkSparseVRParallel::Layout(*comm, inputVector[0]->GetInformationObject(0), image);
      layout.forEachOwnedRun(data, [&](int j, int k, int x0, int x1) {
        for (int x = x0; x <= x1; ++x)
        {
          owned.push_back(data.index(x, j, k));
        }
      });
    }
    else
    {
      auto* ghosts = vtkUnsignedCharArray::SafeDownCast(
        input->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
      for (std::size_t v = 0; v < truth.size(); ++v)
      {
        if (!ghosts || !(ghosts->GetValue(static_cast<vtkIdType>(v)) & vtkDataSetAttributes::DUPLICATEPOINT))
        {
          owned.push_back(v);
        }
      }
    }
    for (std::size_t v : owned)
    {
      ownedTruth.push_back(truth[v]);
      ownedPredicted.push_back(predicted[v]);
    }
    truth.swap(ownedTruth);
    predicted.swap(ownedPredicted);
  }
  int localClasses = 0;
  for (std::size_t v = 0; v < truth.size(); ++v)
  {
    localClasses = std::max(localClasses, std::max(truth[v], predicted[v]));
  }
  const int classes = static_cast<int>(comm->allReduceMax(static_cast<double>(localClasses)));

  sparsevr::accuracy::ConfusionMatrix matrix;
  try
  {
    if (classes <= 0)
    {
      throw sparsevr::InputError("Neither label array holds a class (all labels are <= 0).");
    }
    matrix = sparsevr::accuracy::confusionMatrix(truth.data(), predicted.data(), truth.size(), classes);
  }
  catch (const std::exception& e)
  {
    error = e.what();
  }
  if (!vtkSparseVRParallel::Agree(*comm, this, error))
  {
    return vtkSparseVRParallel::Failed(*comm, { output });
  }
  if (comm->size() > 1)
  {
    sparsevr::accuracy::allReduce(matrix, *comm);
  }
  const auto scores = sparsevr::accuracy::classScores(matrix);
  const auto givenNames =
    vtkSparseVRParallel::FirstNonEmpty(*comm, vtkSparseVRDataUtilities::GetLabelNames(input->GetFieldData()));
  const int L = matrix.numberOfClasses;
  // one column per class even when LabelNames repeats a name (the forest's rule, "same_3")
  const auto names = sparsevr::uniqueClassNames(givenNames, L, "class ");
  vtkSparseVRParallel::Warn(*comm, this, sparsevr::renamedClassesNotice(givenNames, names));
  // one table for the whole volume: its rows on rank 0, so that gathering the ranks' tables
  // (ParaView's spreadsheet, Fetch) shows them once; every rank has the columns and field data
  const int rows = comm->rank() == 0 ? L : 0;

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
  for (int c = 1; c <= rows; ++c)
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
  const double mean = sparsevr::accuracy::meanForegroundDice(scores, sparsevr::backgroundClasses(givenNames, L));
  meanDice->InsertNextValue(mean);
  output->GetFieldData()->AddArray(meanDice);
  // every NaN and every voxel left out explained: in the field data, and the essential ones warned
  vtkNew<vtkStringArray> notes;
  notes->SetName("AccuracyNotes");
  std::string warning;
  for (const auto& note : sparsevr::accuracy::scoreNotes(matrix, scores, names, mean))
  {
    notes->InsertNextValue(note.text);
    if (note.warn)
    {
      warning += (warning.empty() ? "" : "\n") + note.text;
    }
  }
  output->GetFieldData()->AddArray(notes);
  vtkSparseVRParallel::Warn(*comm, this, warning);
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
