#include "vtkFilterBankFeatures.h"

#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRKernelProgress.h"
#include "vtkSparseVRParallel.h"
#include "vtkSparseVRKeys.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "common/Errors.h"
#include "common/Memory.h"
#include "features/FilterBank.h"
#include "features/ValueRange.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <new>
#include <sstream>

vtkStandardNewMacro(vtkFilterBankFeatures);

namespace
{
using sparsevr::features::FilterBankSettings;
using sparsevr::features::FilterFamily;

// The kernel's settings; `error` says why they cannot be made (a spacing Smallest Spacing cannot
// use), and the scales are then in voxels.
FilterBankSettings settingsOf(vtkFilterBankFeatures* self, const double spacing[3], std::string& error)
{
  FilterBankSettings s;
  s.scales = self->GetScales();
  s.families = { { self->GetGaussianSmoothing() != 0, self->GetLaplacianOfGaussian() != 0,
    self->GetGradientMagnitude() != 0, self->GetDifferenceOfGaussians() != 0,
    self->GetStructureTensorEigenvalues() != 0, self->GetHessianEigenvalues() != 0 } };
  if (self->GetScaleUnits() == vtkFilterBankFeatures::SMALLEST_SPACING && spacing)
  {
    try
    {
      s.axisScale = sparsevr::features::axisScalesForSpacing({ { spacing[0], spacing[1], spacing[2] } });
    }
    catch (const sparsevr::InputError& e)
    {
      error = e.what();
    }
  }
  return s;
}

// Empty, or the message naming the first voxel that is NaN or infinite (its index in the whole
// volume, as one process numbers it).
std::string firstNonFinite(vtkDataArray* scalars, const sparsevr::Extent& extent, const sparsevr::Extent& whole)
{
  long long bad = -1;
  if (vtkSparseVRDataUtilities::AllFinite(scalars, bad))
  {
    return std::string();
  }
  const long long nx = extent.dim(0), ny = extent.dim(1);
  const long long i = extent.lo(0) + bad % nx, j = extent.lo(1) + (bad / nx) % ny, k = extent.lo(2) + bad / (nx * ny);
  std::ostringstream msg;
  const long long index = whole.contains(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k))
    ? static_cast<long long>(whole.index(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k)))
    : bad;
  msg << "The Scalars array '" << scalars->GetName() << "' is " << scalars->GetComponent(bad, 0) << " at voxel " << index
      << " (i, j, k = " << i << ", " << j << ", " << k
      << "); the filter bank needs finite values (replace NaN and infinite values first, e.g. with the Calculator).";
  return msg.str();
}

// Empty, or why the computation would not fit in memory (before anything is allocated).
std::string memoryError(const FilterBankSettings& s, const sparsevr::Extent& whole, const sparsevr::Extent& out,
  std::size_t conversionBytes, bool rangeScaling)
{
  const sparsevr::features::FilterBankMemory need =
    sparsevr::features::estimateFilterBankMemory(s, whole, out, rangeScaling);
  const std::size_t total = need.total() + conversionBytes;
  const std::size_t available = sparsevr::availableMemoryBytes();
  if (available == 0 || total <= available)
  {
    return std::string();
  }
  // the request itself can be smaller: what one z slice of it would need, read with its halo
  sparsevr::Extent slice = out;
  slice.e[5] = slice.e[4];
  const std::array<int, 3> ghost = sparsevr::features::ghostLayers(s, whole);
  sparsevr::Extent read = slice;
  for (int a = 0; a < 3; ++a)
  {
    read.e[2 * a] -= ghost[static_cast<std::size_t>(a)];
    read.e[2 * a + 1] += ghost[static_cast<std::size_t>(a)];
  }
  const std::size_t sliceTotal = sparsevr::features::estimateFilterBankMemory(s, whole, slice, rangeScaling).total() +
    (conversionBytes > 0 ? read.intersect(whole).count() * sizeof(float) : 0);
  const std::size_t arrays = sparsevr::features::featureNames(s).size();
  std::ostringstream msg;
  msg << "Filter Bank Features needs about " << sparsevr::formatBytes(static_cast<double>(total)) << " for this "
      << out.dim(0) << "x" << out.dim(1) << "x" << out.dim(2) << " extent ("
      << sparsevr::formatBytes(static_cast<double>(need.outputs)) << " for the " << arrays << " feature arrays, "
      << sparsevr::formatBytes(static_cast<double>(need.work + conversionBytes)) << " of working memory) but only "
      << sparsevr::formatBytes(static_cast<double>(available))
      << " is available. Use fewer Scales or feature families (each array takes "
      << sparsevr::formatBytes(static_cast<double>(out.count() * sizeof(float))) << "), or a smaller volume";
  if (out.dim(2) > 1 && sliceTotal <= available)
  {
    msg << ", or ask for less of it: an Extract Subset after this filter computes only the extent it asks for (one z "
           "slice, "
        << slice.dim(0) << "x" << slice.dim(1) << "x1, needs about " << sparsevr::formatBytes(static_cast<double>(sliceTotal))
        << ")";
  }
  // the 512^3 default pipeline (bank, then CSC) is refused here: CSC asks its input whole, and
  // the forest's streaming cannot reach past it; the order that streams is the remedy
  msg << ". To classify all of it, let a Forest Classifier ask for it: directly after this filter it asks for z-slabs "
         "that fit (StreamVoxels 0); Hierarchical CSC Features asks for the whole extent, so put it before this filter "
         "(volume, Hierarchical CSC Features, Filter Bank Features, Forest Classifier).";
  return msg.str();
}
} // namespace

vtkFilterBankFeatures::vtkFilterBankFeatures() = default;

vtkFilterBankFeatures::~vtkFilterBankFeatures() = default;

void vtkFilterBankFeatures::AddScale(double sigma)
{
  this->Scales.push_back(sigma);
  this->Modified();
}

void vtkFilterBankFeatures::RemoveAllScales()
{
  if (!this->Scales.empty())
  {
    this->Scales.clear();
    this->Modified();
  }
}

void vtkFilterBankFeatures::SetScales(const std::vector<double>& scales)
{
  if (scales != this->Scales)
  {
    this->Scales = scales;
    this->Modified();
  }
}

void vtkFilterBankFeatures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ScalarsName: " << this->ScalarsName << "\n";
  os << indent << "Scales:";
  for (double s : this->Scales)
  {
    os << " " << s;
  }
  os << "\n";
  os << indent << "GaussianSmoothing: " << this->GaussianSmoothing << "\n";
  os << indent << "LaplacianOfGaussian: " << this->LaplacianOfGaussian << "\n";
  os << indent << "GradientMagnitude: " << this->GradientMagnitude << "\n";
  os << indent << "DifferenceOfGaussians: " << this->DifferenceOfGaussians << "\n";
  os << indent << "StructureTensorEigenvalues: " << this->StructureTensorEigenvalues << "\n";
  os << indent << "HessianEigenvalues: " << this->HessianEigenvalues << "\n";
  os << indent << "ScaleUnits: " << (this->ScaleUnits == SMALLEST_SPACING ? "SmallestSpacing" : "Voxels") << "\n";
}

int vtkFilterBankFeatures::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestInformation(request, inputVector, outputVector))
  {
    return 0;
  }
  // what a request costs per voxel, for a Forest Classifier below that chooses to stream
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  double spacing[3] = { 1.0, 1.0, 1.0 };
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), spacing);
  }
  std::string refused; // (RequestData reports it)
  const double arrays = static_cast<double>(sparsevr::features::featureNames(settingsOf(this, spacing, refused)).size());
  vtkSparseVRKeys::SetExtentBytesPerVoxel(inInfo, outputVector->GetInformationObject(0), arrays * sizeof(float));
  return 1;
}

int vtkFilterBankFeatures::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // as vtkImageGradient does: the requested extent grown by the stencils' half-widths, clipped to
  // the whole extent
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  double spacing[3] = { 1.0, 1.0, 1.0 };
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), spacing);
  }
  std::string refused; // (RequestData reports it)
  vtkSparseVRParallel::RequestStencilExtent(inInfo, outInfo,
    sparsevr::features::ghostLayers(settingsOf(this, spacing, refused), sparsevr::Extent::fromArray(whole)));
  return 1;
}

int vtkFilterBankFeatures::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const auto start = std::chrono::steady_clock::now();
  // VTK 9.2's executive leaves the abort flag set after an aborted run; an abort applies to the
  // run in progress, not to every later one
  this->SetAbortExecute(0);
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const auto comm = vtkSparseVRParallel::ForRequest(outInfo);
  std::string error;
  vtkDataArray* scalars = nullptr;
  FilterBankSettings settings;
  sparsevr::Extent wholeExtent, dataExtent, outExtent;
  if (!input || !output)
  {
    error = "Filter Bank Features needs image data (vtkImageData) as input.";
  }
  else
  {
    wholeExtent = vtkSparseVRParallel::WholeExtent(inInfo, input);
    dataExtent = sparsevr::Extent::fromArray(input->GetExtent());
    outExtent = vtkSparseVRParallel::OutputExtent(input, outInfo, true);
    double spacing[3] = { 1.0, 1.0, 1.0 };
    if (inInfo->Has(vtkDataObject::SPACING()))
    {
      inInfo->Get(vtkDataObject::SPACING(), spacing); // (a rank without a piece may lack it on its image)
    }
    else
    {
      input->GetSpacing(spacing);
    }
    settings = settingsOf(this, spacing, error);
    try
    {
      if (error.empty())
      {
        sparsevr::features::validateFilterBank(settings, wholeExtent);
      }
    }
    catch (const sparsevr::InputError& e)
    {
      error = e.what();
    }
    if (error.empty())
    {
      vtkSparseVRDataUtilities::CheckVoxelAxes(inInfo, input, "Filter Bank Features", error);
    }
    if (error.empty() && input->GetNumberOfPoints() > 0)
    {
      // the named array or an error naming what would work: never another array in its place
      scalars = vtkSparseVRDataUtilities::GetNamedPointArray(
        input, this->ScalarsName, "Scalars", vtkSparseVRDataUtilities::ArrayRole::Data, error);
      if (scalars)
      {
        error = firstNonFinite(scalars, dataExtent, wholeExtent);
      }
      double largest = 0.0;
      if (error.empty())
      {
        const double* range = scalars->GetRange(0);
        largest = std::max(std::fabs(range[0]), std::fabs(range[1]));
        // (a double array beyond float's range would become infinite in the float copy)
        error = sparsevr::features::floatInputRangeError(
          "the filter bank", scalars->GetName() ? scalars->GetName() : "", "Scalars", largest);
      }
      if (error.empty())
      {
        const bool converting = scalars->GetDataType() != VTK_FLOAT;
        error = memoryError(settings, wholeExtent, outExtent, converting ? dataExtent.count() * sizeof(float) : 0,
          sparsevr::features::needsRangeScaling(largest));
      }
      if (error.empty() && comm->size() == 1)
      {
        const std::array<int, 3> ghost = sparsevr::features::ghostLayers(settings, wholeExtent);
        error = vtkSparseVRParallel::MissingGhostLayers(input, outExtent, wholeExtent,
          *std::max_element(ghost.begin(), ghost.end()), "the filter bank's kernels");
      }
    }
  }
  if (!vtkSparseVRParallel::Agree(*comm, this, error))
  {
    return vtkSparseVRParallel::Failed(*comm, { output }, outInfo);
  }
  // scales computed per slice across a thin axis (a few slices of a scan) are said, not silent
  vtkSparseVRParallel::Warn(*comm, this, sparsevr::features::thinAxesNote(settings, wholeExtent));

  // the kernel reads float; other types are converted into a copy (the input is never modified)
  vtkSmartPointer<vtkFloatArray> values = vtkFloatArray::SafeDownCast(scalars);
  if (!values && scalars)
  {
    values = vtkSmartPointer<vtkFloatArray>::New();
    values->DeepCopy(scalars);
  }
  // the kernels' ghost layers, from the neighbouring ranks when the producer gave fewer
  const std::array<int, 3> ghost = sparsevr::features::ghostLayers(settings, wholeExtent);
  sparsevr::Extent needed = outExtent;
  for (int a = 0; a < 3; ++a)
  {
    needed.e[2 * a] -= ghost[static_cast<std::size_t>(a)];
    needed.e[2 * a + 1] += ghost[static_cast<std::size_t>(a)];
  }
  needed = outExtent.empty() ? sparsevr::Extent() : needed.intersect(wholeExtent);
  const sparsevr::PieceLayout layout = vtkSparseVRParallel::Layout(*comm, inInfo, input);
  const float* data = values ? values->GetPointer(0) : nullptr;
  std::vector<float> completed;
  sparsevr::Extent readExtent = dataExtent;
  if (vtkSparseVRParallel::CompleteGhostLayers(*comm, layout, data, dataExtent, needed, completed))
  {
    data = completed.data();
    readExtent = needed;
  }

  const auto names = sparsevr::features::featureNames(settings);
  std::vector<vtkSmartPointer<vtkFloatArray>> arrays;
  std::vector<float*> pointers;
  vtkSparseVRKernelProgress progress(this, comm->size() == 1);
  try
  {
    for (const auto& name : names)
    {
      auto a = vtkSparseVRDataUtilities::NewFloatArray(name, outExtent.count());
      vtkSparseVRKeys::MarkAsFeature(a);
      pointers.push_back(a->GetPointer(0));
      arrays.push_back(a);
    }
    if (!outExtent.empty())
    {
      sparsevr::features::computeFilterBank(
        settings, data, readExtent, wholeExtent, outExtent, pointers, sparsevr::ProgressRange(&progress));
    }
  }
  catch (const sparsevr::InputError& e)
  {
    error = e.what();
  }
  catch (const sparsevr::Cancelled&)
  {
    // an abort leaves an empty output and no error
    output->Initialize();
    return 1;
  }
  catch (const std::bad_alloc&)
  {
    error = "Filter Bank Features ran out of memory: use fewer Scales or feature families, or close other programs.";
  }
  if (!vtkSparseVRParallel::Agree(*comm, this, error))
  {
    return vtkSparseVRParallel::Failed(*comm, { output }, outInfo);
  }
  if (outExtent.empty())
  {
    // this rank holds no part of the volume
    output->Initialize();
    return 1;
  }

  output->ShallowCopy(input);
  if (outExtent != dataExtent)
  {
    // drop the ghost layers read for the kernels (and those another consumer asked for)
    vtkSparseVRDataUtilities::CropImage(output, outExtent.e.data());
  }
  vtkPointData* pd = output->GetPointData();
  for (auto& a : arrays)
  {
    pd->RemoveArray(a->GetName());
    pd->AddArray(a);
  }
  vtkSparseVRDataUtilities::ComputeAndCacheRanges(std::vector<vtkDataArray*>(arrays.begin(), arrays.end()));
  vtkNew<vtkDoubleArray> seconds;
  seconds->SetName("FilterBankSeconds");
  seconds->InsertNextValue(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  output->GetFieldData()->RemoveArray(seconds->GetName());
  output->GetFieldData()->AddArray(seconds);
  vtkSparseVRParallel::RecordExtents(output, "FilterBank", outExtent, needed);
  return 1;
}
