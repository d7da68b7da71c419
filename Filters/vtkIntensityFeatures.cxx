#include "vtkIntensityFeatures.h"

#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRParallel.h"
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
#include "features/ValueRange.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkIntensityFeatures);

void vtkIntensityFeatures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << sparsevr::features::methodName(static_cast<sparsevr::features::IntensityMethod>(this->Method))
     << "\n";
  os << indent << "IntensityArrayName: " << this->IntensityArrayName << "\n";
}

int vtkIntensityFeatures::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestInformation(request, inputVector, outputVector))
  {
    return 0;
  }
  // what a request costs per voxel, for a Forest Classifier below that chooses to stream
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  const double arrays = static_cast<double>(
    sparsevr::features::featureNames(static_cast<sparsevr::features::IntensityMethod>(this->Method)).size());
  vtkSparseVRKeys::SetExtentBytesPerVoxel(inInfo, outputVector->GetInformationObject(0), arrays * sizeof(float));
  return 1;
}

int vtkIntensityFeatures::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // the stencils read two voxels around each output voxel (inside the whole extent): as ghost
  // levels when the request is for a piece, as a larger extent when it is for an extent
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  const int g = sparsevr::features::GhostLayers;
  vtkSparseVRParallel::RequestStencilExtent(inInfo, outInfo, { g, g, g });
  return 1;
}

int vtkIntensityFeatures::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const auto comm = vtkSparseVRParallel::ForRequest(outInfo);
  const std::string error = input && output ? this->CheckInput(input, inInfo, outInfo, comm->size() == 1)
                                            : "Intensity Features needs image data (vtkImageData) as input.";
  if (!vtkSparseVRParallel::Agree(*comm, this, error))
  {
    return vtkSparseVRParallel::Failed(*comm, { output }, outInfo);
  }
  sparsevr::Extent dataExtent = sparsevr::Extent::fromArray(input->GetExtent());
  const sparsevr::Extent outPiece = vtkSparseVRParallel::OutputExtent(input, outInfo, true);
  const sparsevr::Extent whole = vtkSparseVRParallel::WholeExtent(inInfo, input);
  std::string unused;
  vtkDataArray* intensity = outPiece.empty() ? nullptr
                                             : vtkSparseVRDataUtilities::GetNamedPointArray(input, this->IntensityArrayName,
                                                 "IntensityArray", vtkSparseVRDataUtilities::ArrayRole::Data, unused);
  vtkSmartPointer<vtkFloatArray> values = vtkFloatArray::SafeDownCast(intensity);
  if (!values && intensity)
  {
    values = vtkSmartPointer<vtkFloatArray>::New();
    values->DeepCopy(intensity);
  }
  // the stencils' ghost layers, from the neighbouring ranks when the producer gave fewer
  sparsevr::Extent needed = outPiece;
  for (int a = 0; a < 3; ++a)
  {
    needed.e[2 * a] -= sparsevr::features::GhostLayers;
    needed.e[2 * a + 1] += sparsevr::features::GhostLayers;
  }
  needed = outPiece.empty() ? sparsevr::Extent() : needed.intersect(whole);
  std::vector<float> completed;
  const sparsevr::PieceLayout layout = vtkSparseVRParallel::Layout(*comm, inInfo, input);
  const float* intensities = values ? values->GetPointer(0) : nullptr;
  if (vtkSparseVRParallel::CompleteGhostLayers(*comm, layout, intensities, dataExtent, needed, completed))
  {
    intensities = completed.data();
    dataExtent = needed;
  }
  const auto method = static_cast<sparsevr::features::IntensityMethod>(this->Method);
  const auto names = sparsevr::features::featureNames(method);
  std::vector<vtkSmartPointer<vtkFloatArray>> arrays;
  std::vector<float*> outputs;
  for (const auto& name : names)
  {
    auto a = vtkSparseVRDataUtilities::NewFloatArray(name, outPiece.count());
    vtkSparseVRKeys::MarkAsFeature(a);
    outputs.push_back(a->GetPointer(0));
    arrays.push_back(a);
  }
  vtkSparseVRKernelProgress progress(this, comm->size() == 1);
  const double* spacing = input->GetSpacing();
  std::string failure;
  try
  {
    if (!outPiece.empty())
    {
      sparsevr::features::computeIntensityFeatures(method, intensities, dataExtent, whole, outPiece,
        { spacing[0], spacing[1], spacing[2] }, outputs, sparsevr::ProgressRange(&progress));
    }
  }
  catch (const sparsevr::InputError& e)
  {
    failure = e.what();
  }
  catch (const sparsevr::Cancelled&)
  {
    output->Initialize();
    return 1;
  }
  if (!vtkSparseVRParallel::Agree(*comm, this, failure))
  {
    return vtkSparseVRParallel::Failed(*comm, { output }, outInfo);
  }
  if (outPiece.empty())
  {
    // this rank holds no part of the volume
    output->Initialize();
    return 1;
  }

  output->ShallowCopy(input);
  if (outPiece != sparsevr::Extent::fromArray(input->GetExtent()))
  {
    // drop the ghost layers read for the stencils
    vtkSparseVRDataUtilities::CropImage(output, outPiece.e.data());
  }
  vtkPointData* pd = output->GetPointData();
  for (auto& a : arrays)
  {
    pd->RemoveArray(a->GetName());
    pd->AddArray(a);
  }
  vtkSparseVRDataUtilities::ComputeAndCacheRanges(std::vector<vtkDataArray*>(arrays.begin(), arrays.end()));
  vtkSparseVRParallel::RecordExtents(output, "IntensityFeatures", outPiece, needed);
  return 1;
}

std::string vtkIntensityFeatures::CheckInput(
  vtkImageData* input, vtkInformation* inInfo, vtkInformation* outInfo, bool alone)
{
  std::ostringstream msg;
  if (this->Method != TZENG11 && this->Method != KNISS3)
  {
    msg << "Method must be 0 (Tzeng11) or 1 (Kniss3); got " << this->Method << ".";
    return msg.str();
  }
  if (input->GetNumberOfPoints() == 0)
  {
    return std::string(); // a rank without a piece has nothing to check
  }
  std::string arrayError;
  vtkDataArray* intensity = vtkSparseVRDataUtilities::GetNamedPointArray(
    input, this->IntensityArrayName, "IntensityArray", vtkSparseVRDataUtilities::ArrayRole::Data, arrayError);
  if (!intensity)
  {
    return arrayError;
  }
  long long firstBad = -1;
  if (!vtkSparseVRDataUtilities::AllFinite(intensity, firstBad))
  {
    msg << "The intensity array '" << intensity->GetName() << "' is not finite at voxel "
        << vtkSparseVRParallel::WholeVoxel(input, firstBad, vtkSparseVRParallel::WholeExtent(inInfo, input))
        << "; features need finite intensities (replace the NaN or infinite values first).";
    return msg.str();
  }
  std::string axesError;
  if (!vtkSparseVRDataUtilities::CheckVoxelAxes(inInfo, input, "Intensity Features", axesError))
  {
    return axesError;
  }
  {
    // a double array beyond float's range would become infinite in the float copy
    const double* range = intensity->GetRange(0);
    const std::string rangeError = sparsevr::features::floatInputRangeError("Intensity Features",
      intensity->GetName() ? intensity->GetName() : "", "IntensityArray", std::max(std::fabs(range[0]), std::fabs(range[1])));
    if (!rangeError.empty())
    {
      return rangeError;
    }
  }
  {
    // memory guard: one float array per feature over the requested extent, plus a float copy of
    // a non-float intensity over what the input holds
    std::string error;
    const std::size_t names = sparsevr::features::featureNames(static_cast<sparsevr::features::IntensityMethod>(this->Method)).size();
    const std::size_t voxels = vtkSparseVRParallel::OutputExtent(input, outInfo, true).count();
    const std::size_t copied = vtkFloatArray::SafeDownCast(intensity) ? 0 : static_cast<std::size_t>(input->GetNumberOfPoints());
    if (!vtkSparseVRDataUtilities::CheckMemory(
          sparsevr::addBytes(sparsevr::bytesFor(voxels, 4 * names), sparsevr::bytesFor(copied, 4)), "Intensity Features",
          std::to_string(voxels) + " voxels, " + std::to_string(names) + " float feature arrays",
          "Use a smaller volume (Extract Subset) or free memory.", error))
    {
      return error;
    }
  }
  // a producer that ignores ghost-level requests leaves the stencils short at the piece's faces
  // (on several ranks the neighbours then provide them)
  return !alone ? std::string()
                : vtkSparseVRParallel::MissingGhostLayers(input, vtkSparseVRParallel::OutputExtent(input, outInfo, true),
                    vtkSparseVRParallel::WholeExtent(inInfo, input), sparsevr::features::GhostLayers, "the derivatives");
}
