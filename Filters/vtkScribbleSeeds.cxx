#include "vtkScribbleSeeds.h"

#include "vtkSparseVRDataUtilities.h"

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
#include "seeds/SeedSampling.h"

#include <algorithm>
#include <cmath>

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
  if (!reference)
  {
    vtkErrorMacro("Scribble needs image data (vtkImageData) as its reference input.");
    return 0;
  }
  if (this->SeedArrayName.empty())
  {
    vtkErrorMacro("The seed array needs a name.");
    return 0;
  }
  if (this->Label < 0)
  {
    vtkErrorMacro("Label must be 0 (erase) or a class 1, 2, ...; got " << this->Label << ".");
    return 0;
  }
  if (!(this->BrushRadius >= 0.0) || !std::isfinite(this->BrushRadius))
  {
    vtkErrorMacro("BrushRadius must be 0 or positive and finite (world units; it is raised to half the smallest "
                  "voxel spacing); got "
      << this->BrushRadius << ".");
    return 0;
  }

  // Collect strokes in drawing order.
  std::vector<sparsevr::seeds::Stroke> strokes;
  const int connections = inputVector[1]->GetNumberOfInformationObjects();
  for (int c = 0; c < connections; ++c)
  {
    vtkPolyData* poly = vtkPolyData::GetData(inputVector[1], c);
    if (!poly)
    {
      vtkErrorMacro("Strokes must be polygonal data (vtkPolyData), e.g. from a Poly Line Source.");
      return 0;
    }
    std::vector<int> cellLabels;
    if (vtkDataArray* labelArray = poly->GetCellData()->GetArray(vtkSparseVRDataUtilities::LabelArrayName()))
    {
      std::string error;
      if (!vtkSparseVRDataUtilities::ExtractLabels(labelArray, "The strokes' Label cell array", cellLabels, error))
      {
        vtkErrorMacro(<< error);
        return 0;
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
        stroke.label = cellLabels.empty() ? this->Label : cellLabels[static_cast<std::size_t>(cellId)];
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

  {
    std::string error;
    std::size_t voxels = 0;
    if (!vtkSparseVRDataUtilities::CheckedVoxelCount(reference, "The reference grid", voxels, error) ||
      !vtkSparseVRDataUtilities::CheckMemory(sparsevr::bytesFor(voxels, 2 * sizeof(int)), "Scribble",
        std::to_string(voxels) + " voxels: the seed array and the seeds drawn before, 8 bytes each",
        "Scribble on a smaller reference volume or free memory.", error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }
  vtkNew<vtkIntArray> seeds;
  seeds->SetName(this->SeedArrayName.c_str());
  seeds->SetNumberOfTuples(reference->GetNumberOfPoints());
  std::fill_n(seeds->GetPointer(0), reference->GetNumberOfPoints(), 0);
  if (vtkDataArray* existing = reference->GetPointData()->GetArray(this->SeedArrayName.c_str()))
  {
    std::vector<int> previous;
    std::string error;
    if (!vtkSparseVRDataUtilities::ExtractLabels(existing, "The reference's seed array", previous, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    std::copy(previous.begin(), previous.end(), seeds->GetPointer(0));
  }

  sparsevr::GridGeometry grid;
  reference->GetOrigin(grid.origin.data());
  reference->GetSpacing(grid.spacing.data());
  grid.whole = sparsevr::Extent::fromArray(reference->GetExtent());
  std::size_t covered = 0;
  try
  {
    const auto written = sparsevr::seeds::rasterizeStrokes(
      strokes, this->BrushRadius, grid, grid.whole, seeds->GetPointer(0));
    for (std::size_t w : written)
    {
      covered += w;
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  if (!strokes.empty() && covered == 0)
  {
    vtkWarningMacro("No stroke touched the reference grid: check that the strokes lie inside the "
                    "volume's bounds (or enlarge the brush).");
  }

  output->ShallowCopy(reference);
  output->GetPointData()->RemoveArray(this->SeedArrayName.c_str());
  output->GetPointData()->AddArray(seeds);
  return 1;
}
