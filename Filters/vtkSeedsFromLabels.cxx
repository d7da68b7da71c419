#include "vtkSeedsFromLabels.h"

#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRParallel.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "common/Errors.h"
#include "common/Memory.h"
#include "seeds/SeedSampling.h"

#include <algorithm>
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

int vtkSeedsFromLabels::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // a seed's depth inside its class looks ErosionRadius voxels around it
  vtkSparseVRParallel::RequestGhostLevels(
    inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0), std::max(0, this->ErosionRadius));
  return 1;
}

std::string vtkSeedsFromLabels::CheckParameters() const
{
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
  return bad.str();
}

int vtkSeedsFromLabels::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const auto comm = vtkSparseVRParallel::ForRequest(outInfo);

  std::string error;
  std::vector<int> labels;
  if (!input)
  {
    error = "Seeds From Labels needs image data (vtkImageData) as input.";
  }
  else if (this->SeedArrayName.empty())
  {
    error = "The seed array needs a name.";
  }
  else if (!(error = this->CheckParameters()).empty())
  {
  }
  else if (input->GetNumberOfPoints() > 0)
  {
    std::string arrayError;
    std::size_t voxels = 0;
    vtkDataArray* labelArray = vtkSparseVRDataUtilities::GetNamedPointArray(
      input, this->LabelArrayName, "LabelArray", vtkSparseVRDataUtilities::ArrayRole::Labels, arrayError);
    if (!labelArray)
    {
      error = arrayError + " Seeds From Labels draws seeds from the point array of classes (e.g. TrueLabel).";
    }
    else if (!vtkSparseVRDataUtilities::CheckedVoxelCount(input, "The input", voxels, error) ||
      !vtkSparseVRDataUtilities::CheckMemory(sparsevr::bytesFor(voxels, 2 * sizeof(int)), "Seeds From Labels",
        std::to_string(voxels) + " voxels: the labels as ints and the seed array, 8 bytes each",
        "Use a smaller volume (Extract Subset) or free memory.", error))
    {
    }
    else if (vtkSparseVRDataUtilities::ExtractLabels(labelArray, "The label array", labels, error) &&
      comm->size() == 1)
    {
      // (on several ranks the neighbours provide missing ghost layers)
      error = vtkSparseVRParallel::MissingGhostLayers(input, vtkSparseVRParallel::NonGhostExtent(input),
        vtkSparseVRParallel::WholeExtent(inInfo, input), this->ErosionRadius, "the erosion radius");
    }
  }
  if (!vtkSparseVRParallel::Agree(*comm, this, error))
  {
    return vtkSparseVRParallel::Failed(*comm, { output });
  }

  sparsevr::seeds::SeedSamplingParameters params;
  params.axis = this->SliceAxis;
  params.numberOfSlices = this->NumberOfSlices;
  params.erosionRadius = this->ErosionRadius;
  params.fraction = this->Fraction;
  params.maxPerClassAndSlice = this->MaxSeedsPerClassAndSlice;
  params.seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->RandomSeed));

  sparsevr::Extent dataExtent = sparsevr::Extent::fromArray(input->GetExtent());
  const sparsevr::Extent outExtent = vtkSparseVRParallel::OutputExtent(input, outInfo);
  const sparsevr::PieceLayout layout = vtkSparseVRParallel::Layout(*comm, inInfo, input);
  {
    // the erosion's ghost layers, from the neighbouring ranks when the producer gave fewer
    // (labels travel as floats: exact up to 2^24)
    sparsevr::Extent needed = outExtent;
    for (int a = 0; a < 3; ++a)
    {
      needed.e[2 * a] -= this->ErosionRadius;
      needed.e[2 * a + 1] += this->ErosionRadius;
    }
    needed = outExtent.empty() ? sparsevr::Extent() : needed.intersect(layout.whole());
    const std::vector<float> asFloat(labels.begin(), labels.end());
    std::vector<float> completed;
    if (vtkSparseVRParallel::CompleteGhostLayers(*comm, layout, asFloat.data(), dataExtent, needed, completed))
    {
      labels.assign(completed.begin(), completed.end());
      dataExtent = needed;
    }
  }
  vtkNew<vtkIntArray> seeds;
  seeds->SetName(this->SeedArrayName.c_str());
  seeds->SetNumberOfTuples(static_cast<vtkIdType>(outExtent.count()));
  sparsevr::seeds::SeedSamplingResult result;
  try
  {
    result = sparsevr::seeds::seedsFromLabels(
      labels.data(), dataExtent, outExtent, layout, params, *comm, seeds->GetPointer(0));
  }
  catch (const std::exception& e)
  {
    error = e.what();
  }
  if (!vtkSparseVRParallel::Agree(*comm, this, error))
  {
    return vtkSparseVRParallel::Failed(*comm, { output });
  }
  std::string warning;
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
    warning = msg.str();
  }
  vtkSparseVRParallel::Warn(*comm, this, warning);

  output->ShallowCopy(input);
  if (outExtent.empty())
  {
    output->Initialize();
  }
  else if (outExtent != sparsevr::Extent::fromArray(input->GetExtent()))
  {
    // drop the ghost layers read for the erosion
    vtkSparseVRDataUtilities::CropImage(output, outExtent.e.data());
  }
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
