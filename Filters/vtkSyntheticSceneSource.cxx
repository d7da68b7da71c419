#include "vtkSyntheticSceneSource.h"

#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRKernelProgress.h"
#include "vtkSparseVRParallel.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "common/Errors.h"
#include "common/Memory.h"
#include "scenes/SyntheticScenes.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkSyntheticSceneSource);

namespace
{
std::string memoryDetail(const int* dims, std::size_t voxels)
{
  return std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " = " +
    std::to_string(voxels) + " voxels of a float Intensity and an int TrueLabel, 8 bytes each";
}

// the largest cube that fits in the available memory, for the refusal's advice
std::string fittingDimensions()
{
  const double available = static_cast<double>(sparsevr::availableMemoryBytes());
  const int side = static_cast<int>(std::floor(std::cbrt(available / 8.0 * 0.9)));
  if (side < 1)
  {
    return "Free memory first.";
  }
  return "Use smaller Dimensions: about " + std::to_string(side) + "x" + std::to_string(side) + "x" +
    std::to_string(side) + " voxels fit.";
}
} // namespace

vtkSyntheticSceneSource::vtkSyntheticSceneSource()
{
  this->SetNumberOfInputPorts(0);
}

void vtkSyntheticSceneSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scene: " << sparsevr::scenes::sceneName(static_cast<sparsevr::scenes::SceneKind>(this->Scene)) << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " " << this->Dimensions[2] << "\n";
  os << indent << "NoiseLevel: " << this->NoiseLevel << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "Spacing: " << this->Spacing[0] << " " << this->Spacing[1] << " " << this->Spacing[2] << "\n";
}

int vtkSyntheticSceneSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (this->Scene < NOISY_SPIRAL || this->Scene > HELIX)
  {
    std::ostringstream known;
    for (int k = 0; k < sparsevr::scenes::NumberOfScenes; ++k)
    {
      known << (k == 0 ? "" : (k + 1 == sparsevr::scenes::NumberOfScenes ? " or " : ", ")) << k << " ("
            << sparsevr::scenes::sceneName(static_cast<sparsevr::scenes::SceneKind>(k)) << ")";
    }
    vtkErrorMacro("Scene must be one of " << known.str() << "; got " << this->Scene << ".");
    return 0;
  }
  if (!(this->NoiseLevel >= 0.0) || !std::isfinite(this->NoiseLevel))
  {
    vtkErrorMacro("NoiseLevel is the standard deviation of the noise relative to the contrast: it must be 0 or "
                  "positive and finite; got "
      << this->NoiseLevel << ".");
    return 0;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (this->Dimensions[a] < 1 || this->Dimensions[a] > 4096)
    {
      // every rank finds this alike: rank 0 says it
      if (vtkSparseVRParallel::IsReportingRank())
      {
        vtkErrorMacro("Dimensions must be between 1 and 4096 voxels per axis; got "
          << this->Dimensions[0] << " x " << this->Dimensions[1] << " x " << this->Dimensions[2] << ".");
      }
      return 0;
    }
    if (!(this->Spacing[a] > 0.0))
    {
      if (vtkSparseVRParallel::IsReportingRank())
      {
        vtkErrorMacro("Spacing must be positive on every axis.");
      }
      return 0;
    }
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int whole[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0, this->Dimensions[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole, 6);
  outInfo->Set(vtkDataObject::SPACING(), this->Spacing, 3);
  const double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

int vtkSyntheticSceneSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  output->SetExtent(extent);
  output->SetSpacing(this->Spacing);
  output->SetOrigin(0.0, 0.0, 0.0);

  const sparsevr::Extent piece = sparsevr::Extent::fromArray(extent);
  sparsevr::scenes::SceneParameters params;
  params.kind = static_cast<sparsevr::scenes::SceneKind>(this->Scene);
  params.dims = { this->Dimensions[0], this->Dimensions[1], this->Dimensions[2] };
  params.noise = this->NoiseLevel;
  params.seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->RandomSeed));

  if (piece.empty() && outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
  {
    // a rank whose piece is empty (more ranks than the volume can be split into): no voxels, the
    // arrays still there, and no error, so that the filters downstream run on every rank
    output->GetPointData()->SetScalars(vtkNew<vtkFloatArray>().GetPointer());
    output->GetPointData()->GetScalars()->SetName(vtkSparseVRDataUtilities::IntensityArrayName());
    vtkNew<vtkIntArray> none;
    none->SetName(vtkSparseVRDataUtilities::TrueLabelArrayName());
    output->GetPointData()->AddArray(none);
    vtkSparseVRDataUtilities::SetLabelNames(output->GetFieldData(), sparsevr::scenes::classNames(params.kind));
    return 1;
  }
  // memory guard: a float intensity and an int label per voxel, refused before allocating
  std::string error;
  std::size_t voxels = 0;
  if (!vtkSparseVRDataUtilities::CheckedVoxelCount(output, "The Synthetic Scene", voxels, error) ||
    !vtkSparseVRDataUtilities::CheckMemory(sparsevr::bytesFor(voxels, sizeof(float) + sizeof(int)),
      "Synthetic Scene", memoryDetail(this->Dimensions, voxels), fittingDimensions(), error))
  {
    output->Initialize();
    vtkErrorMacro(<< error);
    return 0;
  }

  vtkNew<vtkFloatArray> intensity;
  intensity->SetName(vtkSparseVRDataUtilities::IntensityArrayName());
  vtkNew<vtkIntArray> labels;
  labels->SetName(vtkSparseVRDataUtilities::TrueLabelArrayName());
  const vtkIdType n = static_cast<vtkIdType>(piece.count());
  intensity->SetNumberOfTuples(n);
  labels->SetNumberOfTuples(n);

  vtkSparseVRKernelProgress progress(this);
  const sparsevr::ProgressRange range(&progress);
  try
  {
    // slabs of slices, so that progress moves and an abort is honoured on large grids
    const int nz = piece.dim(2);
    const int slab = std::max(1, nz / 16);
    for (int z0 = piece.lo(2); z0 <= piece.hi(2); z0 += slab)
    {
      const int z1 = std::min(piece.hi(2), z0 + slab - 1);
      const sparsevr::Extent part(piece.lo(0), piece.hi(0), piece.lo(1), piece.hi(1), z0, z1);
      const std::size_t offset = piece.index(piece.lo(0), piece.lo(1), z0);
      sparsevr::scenes::generateScene(params, part, intensity->GetPointer(0) + offset, labels->GetPointer(0) + offset);
      range.reportAndCheck(static_cast<double>(z1 - piece.lo(2) + 1) / nz);
    }
  }
  catch (const sparsevr::Cancelled&)
  {
    output->Initialize();
    return 1;
  }
  catch (const std::exception& e)
  {
    // (a function of the properties: every rank fails alike, rank 0 says it)
    output->Initialize();
    if (vtkSparseVRParallel::IsReportingRank())
    {
      vtkErrorMacro(<< e.what());
      return 0;
    }
    return 1;
  }

  output->GetPointData()->SetScalars(intensity);
  output->GetPointData()->AddArray(labels);
  vtkSparseVRDataUtilities::SetLabelNames(output->GetFieldData(), sparsevr::scenes::classNames(params.kind));
  return 1;
}
