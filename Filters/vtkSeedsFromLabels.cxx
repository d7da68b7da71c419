#include "vtkSeedsFromLabels.h"

#include "vtkSparseVRDataUtilities.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include "common/Errors.h"
#include "common/Memory.h"
#include "seeds/SeedSampling.h"

#include <sstream>

vtkStandardNewMacro(vtkSeedsFromLabels);

void vtkSeedsFromLabels::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SliceAxis: " << this->SliceAxis << "\n";
  os << indent << "NumberOfSlices: " << this->NumberOfSlices << "\n";
  os << indent << "ErosionRadius: " << this->ErosionRadius << "\n";
  os << indent << "Fraction: " << this->Fraction << "\n";
  os << indent << "MaxSeedsPerClassAndSlice: " << this->MaxSeedsPerClassAndSlice << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "LabelArrayName: " << this->LabelArrayName << "\n";
  os << indent << "SeedArrayName: " << this->SeedArrayName << "\n";
}

int vtkSeedsFromLabels::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!input)
  {
    vtkErrorMacro("Seeds From Labels needs image data (vtkImageData) as input.");
    return 0;
  }
  if (this->SeedArrayName.empty())
  {
    vtkErrorMacro("The seed array needs a name.");
    return 0;
  }
  std::ostringstream bad;
  if (this->SliceAxis < 0 || this->SliceAxis > 2)
  {
    bad << "SliceAxis must be 0 (X), 1 (Y) or 2 (Z); got " << this->SliceAxis << ".";
  }
  else if (this->NumberOfSlices < 1)
  {
    bad << "NumberOfSlices must be at least 1; got " << this->NumberOfSlices << ".";
  }
  else if (this->ErosionRadius < 0)
  {
    bad << "ErosionRadius must be 0 (no erosion) or positive; got " << this->ErosionRadius << ".";
  }
  else if (!(this->Fraction > 0.0 && this->Fraction <= 1.0))
  {
    bad << "Fraction must lie in (0, 1] (the share of each class's interior kept); got " << this->Fraction << ".";
  }
  else if (this->MaxSeedsPerClassAndSlice < 0)
  {
    bad << "MaxSeedsPerClassAndSlice must be 0 (no bound) or positive; got " << this->MaxSeedsPerClassAndSlice << ".";
  }
  if (!bad.str().empty())
  {
    vtkErrorMacro(<< bad.str());
    return 0;
  }
  std::string arrayError;
  vtkDataArray* labelArray = vtkSparseVRDataUtilities::GetNamedPointArray(input, this->LabelArrayName, "LabelArray",
    vtkSparseVRDataUtilities::ArrayRole::Labels, arrayError);
  if (!labelArray)
  {
    vtkErrorMacro(<< arrayError << " Seeds From Labels draws seeds from the point array of classes (e.g. TrueLabel).");
    return 0;
  }
  std::string error;
  std::size_t voxels = 0;
  if (!vtkSparseVRDataUtilities::CheckedVoxelCount(input, "The input", voxels, error) ||
    !vtkSparseVRDataUtilities::CheckMemory(sparsevr::bytesFor(voxels, 2 * sizeof(int)), "Seeds From Labels",
      std::to_string(voxels) + " voxels: the labels as ints and the seed array, 8 bytes each",
      "Use a smaller volume (Extract Subset) or free memory.", error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  std::vector<int> labels;
  if (!vtkSparseVRDataUtilities::ExtractLabels(labelArray, "The label array", labels, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  sparsevr::seeds::SeedSamplingParameters params;
  params.axis = this->SliceAxis;
  params.numberOfSlices = this->NumberOfSlices;
  params.erosionRadius = this->ErosionRadius;
  params.fraction = this->Fraction;
  params.maxPerClassAndSlice = this->MaxSeedsPerClassAndSlice;
  params.seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->RandomSeed));

  vtkNew<vtkIntArray> seeds;
  seeds->SetName(this->SeedArrayName.c_str());
  seeds->SetNumberOfTuples(input->GetNumberOfPoints());
  sparsevr::seeds::SeedSamplingResult result;
  try
  {
    result = sparsevr::seeds::seedsFromLabels(
      labels.data(), sparsevr::Extent::fromArray(input->GetExtent()), params, seeds->GetPointer(0));
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  if (!result.classesWithoutSeeds.empty())
  {
    const auto names = vtkSparseVRDataUtilities::GetLabelNames(input->GetFieldData());
    std::ostringstream msg;
    msg << "No slice normal to axis " << this->SliceAxis << " holds every class; no seeds for:";
    for (int c : result.classesWithoutSeeds)
    {
      msg << " " << vtkSparseVRDataUtilities::ClassName(names, c);
    }
    msg << ". Try another slice axis.";
    vtkWarningMacro(<< msg.str());
  }

  output->ShallowCopy(input);
  output->GetPointData()->RemoveArray(this->SeedArrayName.c_str());
  output->GetPointData()->AddArray(seeds);

  vtkNew<vtkIntArray> slices;
  slices->SetName("SeedSlices");
  for (int s : result.slices)
  {
    slices->InsertNextValue(s);
  }
  vtkNew<vtkIdTypeArray> perClass;
  perClass->SetName("SeedsPerClass");
  for (std::size_t c : result.seedsPerClass)
  {
    perClass->InsertNextValue(static_cast<vtkIdType>(c));
  }
  output->GetFieldData()->AddArray(slices);
  output->GetFieldData()->AddArray(perClass);
  return 1;
}
