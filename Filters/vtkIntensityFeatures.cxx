#include "vtkIntensityFeatures.h"

#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRKernelProgress.h"
#include "vtkSparseVRKeys.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "common/Errors.h"
#include "common/Memory.h"
#include "features/IntensityFeatures.h"

#include <algorithm>

vtkStandardNewMacro(vtkIntensityFeatures);

void vtkIntensityFeatures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << sparsevr::features::methodName(static_cast<sparsevr::features::IntensityMethod>(this->Method))
     << "\n";
  os << indent << "IntensityArrayName: " << this->IntensityArrayName << "\n";
}

int vtkIntensityFeatures::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // the stencils read two voxels around each output voxel (inside the whole extent)
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int extent[6], whole[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = std::max(whole[2 * a], extent[2 * a] - sparsevr::features::GhostLayers);
    extent[2 * a + 1] = std::min(whole[2 * a + 1], extent[2 * a + 1] + sparsevr::features::GhostLayers);
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  return 1;
}

int vtkIntensityFeatures::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!input || !output)
  {
    vtkErrorMacro("Intensity Features needs image data (vtkImageData) as input.");
    return 0;
  }
  if (this->Method != TZENG11 && this->Method != KNISS3)
  {
    vtkErrorMacro("Method must be 0 (Tzeng11) or 1 (Kniss3); got " << this->Method << ".");
    return 0;
  }
  std::string arrayError;
  vtkDataArray* intensity = vtkSparseVRDataUtilities::GetNamedPointArray(input, this->IntensityArrayName,
    "IntensityArray", vtkSparseVRDataUtilities::ArrayRole::Data, arrayError);
  if (!intensity)
  {
    vtkErrorMacro(<< arrayError);
    return 0;
  }
  long long firstBad = -1;
  if (!vtkSparseVRDataUtilities::AllFinite(intensity, firstBad))
  {
    vtkErrorMacro("The intensity array '" << intensity->GetName() << "' is not finite at voxel " << firstBad
      << "; features need finite intensities (replace the NaN or infinite values first).");
    return 0;
  }

  int whole[6], outExtent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), outExtent);
  const sparsevr::Extent dataExtent = sparsevr::Extent::fromArray(input->GetExtent());
  const sparsevr::Extent outPiece = sparsevr::Extent::fromArray(outExtent).intersect(dataExtent);

  const auto method = static_cast<sparsevr::features::IntensityMethod>(this->Method);
  const auto names = sparsevr::features::featureNames(method);
  {
    // memory guard: one float array per feature, plus a float copy of a non-float intensity
    std::string error;
    const std::size_t voxels = static_cast<std::size_t>(input->GetNumberOfPoints());
    const std::size_t perVoxel = 4 * (names.size() + (vtkFloatArray::SafeDownCast(intensity) ? 0 : 1));
    if (!vtkSparseVRDataUtilities::CheckMemory(sparsevr::bytesFor(voxels, perVoxel), "Intensity Features",
          std::to_string(voxels) + " voxels, " + std::to_string(names.size()) + " float feature arrays",
          "Use a smaller volume (Extract Subset) or free memory.", error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }
  vtkSmartPointer<vtkFloatArray> values = vtkFloatArray::SafeDownCast(intensity);
  if (!values)
  {
    values = vtkSmartPointer<vtkFloatArray>::New();
    values->DeepCopy(intensity);
  }
  std::vector<vtkSmartPointer<vtkFloatArray>> arrays;
  std::vector<float*> outputs;
  for (const auto& name : names)
  {
    auto a = vtkSmartPointer<vtkFloatArray>::New();
    a->SetName(name.c_str());
    a->SetNumberOfTuples(static_cast<vtkIdType>(outPiece.count()));
    vtkSparseVRKeys::MarkAsFeature(a);
    outputs.push_back(a->GetPointer(0));
    arrays.push_back(a);
  }
  vtkSparseVRKernelProgress progress(this);
  const double* spacing = input->GetSpacing();
  try
  {
    sparsevr::features::computeIntensityFeatures(method, values->GetPointer(0), dataExtent,
      sparsevr::Extent::fromArray(whole), outPiece, { spacing[0], spacing[1], spacing[2] }, outputs,
      sparsevr::ProgressRange(&progress));
  }
  catch (const sparsevr::InputError& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  catch (const sparsevr::Cancelled&)
  {
    output->Initialize();
    return 1;
  }

  output->ShallowCopy(input);
  if (outPiece != dataExtent)
  {
    // drop the ghost layers read for the stencils
    output->Crop(outPiece.e.data());
  }
  vtkPointData* pd = output->GetPointData();
  for (auto& a : arrays)
  {
    pd->RemoveArray(a->GetName());
    pd->AddArray(a);
  }
  return 1;
}
