#include "vtkScribbleSeeds.h"

#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRParallel.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "common/Errors.h"
#include "common/Memory.h"
#include "seeds/GridGeometry.h"
#include "seeds/SeedSampling.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
std::string collectStrokes(vtkInformationVector* strokeInputs, int defaultLabel, std::vector<sparsevr::seeds::Stroke>& strokes)
{
  // strokes in drawing order
  const int connections = strokeInputs->GetNumberOfInformationObjects();
  for (int c = 0; c < connections; ++c)
  {
    vtkPolyData* poly = vtkPolyData::GetData(strokeInputs, c);
    if (!poly)
    {
      return "Strokes must be polygonal data (vtkPolyData), e.g. from a Poly Line Source.";
    }
    std::vector<int> cellLabels;
    if (vtkDataArray* labelArray = poly->GetCellData()->GetArray(vtkSparseVRDataUtilities::LabelArrayName()))
    {
      std::string error;
      if (!vtkSparseVRDataUtilities::ExtractLabels(labelArray, "The strokes' Label cell array", cellLabels, error))
      {
        return error;
      }
    }
    vtkIdType cellId = 0;
    auto addCells = [&](vtkCellArray* cells) {
      if (!cells)
      {
        return;
      }
      vtkIdType npts = 0;
      const vtkIdType* ids = nullptr;
      for (cells->InitTraversal(); cells->GetNextCell(npts, ids); ++cellId)
      {
        sparsevr::seeds::Stroke stroke;
        stroke.label = cellLabels.empty() ? defaultLabel : cellLabels[static_cast<std::size_t>(cellId)];
        for (vtkIdType q = 0; q < npts; ++q)
        {
          double x[3];
          poly->GetPoint(ids[q], x);
          stroke.points.push_back({ x[0], x[1], x[2] });
        }
        if (!stroke.points.empty())
        {
          strokes.push_back(std::move(stroke));
        }
      }
    };
    // vtkPolyData numbers cells verts, lines, polys, strips; strokes are verts and lines.
    addCells(poly->GetVerts());
    addCells(poly->GetLines());
  }
  return std::string();
}
} // namespace

vtkStandardNewMacro(vtkScribbleSeeds);

vtkScribbleSeeds::vtkScribbleSeeds()
{
  this->SetNumberOfInputPorts(2);
}

void vtkScribbleSeeds::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Label: " << this->Label << "\n";
  os << indent << "BrushRadius: " << this->BrushRadius << "\n";
  os << indent << "SeedArrayName: " << this->SeedArrayName << "\n";
}

int vtkScribbleSeeds::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkScribbleSeeds::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The reference follows the requested extent; strokes are needed whole.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  for (int c = 0; c < inputVector[1]->GetNumberOfInformationObjects(); ++c)
  {
    vtkInformation* strokeInfo = inputVector[1]->GetInformationObject(c);
    strokeInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    strokeInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  }
  return 1;
}

int vtkScribbleSeeds::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* reference = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const auto comm = vtkSparseVRParallel::ForRequest(outInfo);
  std::string error;
  std::vector<sparsevr::seeds::Stroke> strokes;
  if (!reference)
  {
    error = "Scribble needs image data (vtkImageData) as its reference input.";
  }
  else if (this->SeedArrayName.empty())
  {
    error = "The seed array needs a name.";
  }
  else if (this->Label < 0)
  {
    error = "Label must be 0 (erase) or a class 1, 2, ...; got " + std::to_string(this->Label) + ".";
  }
  else if (!(this->BrushRadius >= 0.0) || !std::isfinite(this->BrushRadius))
  {
    std::ostringstream msg;
    msg << "BrushRadius must be 0 or positive and finite (world units; it is raised to half the smallest voxel "
           "spacing); got "
        << this->BrushRadius << ".";
    error = msg.str();
  }
  else
  {
    error = collectStrokes(inputVector[1], this->Label, strokes);
  }
  if (error.empty() && reference && reference->GetNumberOfPoints() > 0)
  {
    std::size_t voxels = 0;
    if (!vtkSparseVRDataUtilities::CheckedVoxelCount(reference, "The reference grid", voxels, error) ||
      !vtkSparseVRDataUtilities::CheckMemory(sparsevr::bytesFor(voxels, 2 * sizeof(int)), "Scribble",
        std::to_string(voxels) + " voxels: the seed array and the seeds drawn before, 8 bytes each",
        "Scribble on a smaller reference volume or free memory.", error))
    {
    }
  }
  const sparsevr::Extent piece = reference ? vtkSparseVRParallel::OutputExtent(reference, outInfo) : sparsevr::Extent();
  const sparsevr::Extent dataExtent = reference ? sparsevr::Extent::fromArray(reference->GetExtent()) : sparsevr::Extent();
  vtkNew<vtkIntArray> seeds;
  seeds->SetName(this->SeedArrayName.c_str());
  seeds->SetNumberOfTuples(static_cast<vtkIdType>(piece.count()));
  std::fill_n(seeds->GetPointer(0), piece.count(), 0);
  vtkDataArray* existing = reference ? reference->GetPointData()->GetArray(this->SeedArrayName.c_str()) : nullptr;
  if (error.empty() && existing && !piece.empty())
  {
    std::vector<int> previous;
    if (vtkSparseVRDataUtilities::ExtractSeedLabels(existing, "The reference's seed array", previous, error))
    {
      std::size_t o = 0;
      for (int k = piece.lo(2); k <= piece.hi(2); ++k)
        for (int j = piece.lo(1); j <= piece.hi(1); ++j)
          for (int i = piece.lo(0); i <= piece.hi(0); ++i)
          {
            seeds->SetValue(static_cast<vtkIdType>(o++), previous[dataExtent.index(i, j, k)]);
          }
    }
  }
  std::size_t covered = 0;
  if (error.empty() && !piece.empty())
  {
    try
    {
      // world coordinates to voxels through origin, spacing and direction matrix
      const sparsevr::seeds::GridGeometry grid = vtkSparseVRDataUtilities::GetGridGeometry(
        inputVector[0]->GetInformationObject(0), reference, "The reference volume");
      const auto written = sparsevr::seeds::rasterizeStrokes(strokes, this->BrushRadius, grid, piece, seeds->GetPointer(0));
      for (std::size_t w : written)
      {
        covered += w;
      }
    }
    catch (const std::exception& e)
    {
      error = e.what();
    }
  }
  if (!vtkSparseVRParallel::Agree(*comm, this, error))
  {
    return vtkSparseVRParallel::Failed(*comm, { output });
  }
  if (!strokes.empty() && comm->allReduceSum(static_cast<std::uint64_t>(covered)) == 0)
  {
    vtkSparseVRParallel::Warn(*comm, this,
      "No stroke touched the reference grid: check that the strokes lie inside the volume's bounds (or enlarge the "
      "brush).");
  }

  output->ShallowCopy(reference);
  if (piece.empty())
  {
    output->Initialize();
  }
  else if (piece != dataExtent)
  {
    vtkSparseVRDataUtilities::CropImage(output, piece.e.data());
  }
  output->GetPointData()->RemoveArray(this->SeedArrayName.c_str());
  output->GetPointData()->AddArray(seeds);
  return 1;
}

