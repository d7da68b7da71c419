#include "vtkDefaultFeaturesPlan.h"

#include "common/Memory.h"
#include "csc/CodingPlan.h"
#include "csc/FriendlyGrid.h"
#include "features/FilterBank.h"

#include "vtkObjectFactory.h"
#include "vtkType.h"

#include <sstream>

vtkStandardNewMacro(vtkDefaultFeaturesPlan);

namespace
{
std::string dimsText(const sparsevr::Extent& e)
{
  return std::to_string(e.dim(0)) + "x" + std::to_string(e.dim(1)) + "x" + std::to_string(e.dim(2));
}

// Hierarchical CSC Features' plan for the whole volume with its defaults, on one process: the
// request its adapter makes (the friendly grid's extension included: the extended float copy and
// one cropped array beside it)
sparsevr::csc::CodingPlan cscPlan(const sparsevr::Extent& whole, bool floatScalars, std::size_t available)
{
  sparsevr::csc::CodingRequest request;
  request.parameters = sparsevr::csc::filterDefaults();
  const sparsevr::Extent coded = request.parameters.boundary == sparsevr::csc::Boundary::Circular
    ? sparsevr::csc::friendlyCodingExtent(whole)
    : whole;
  request.whole = request.piece = coded;
  request.inputVoxels = coded == whole ? whole.count() : coded.count() + whole.count();
  request.convertsInput = !floatScalars || !(coded == whole);
  request.availableBytes = available;
  return sparsevr::csc::planCoding(request);
}
} // namespace

void vtkDefaultFeaturesPlan::Plan()
{
  const sparsevr::Extent whole = sparsevr::Extent::fromArray(this->WholeExtent);
  this->PlannedOrder = BANK_THEN_CSC;
  this->PlannedComputeAtClassify = 1;
  this->PlannedNotice.clear();
  if (whole.empty())
  {
    return;
  }
  const bool floatScalars = this->ScalarType == VTK_FLOAT;
  const std::size_t available = sparsevr::availableMemoryBytes();
  if (available == 0)
  {
    return; // no limit known: as always
  }
  const sparsevr::csc::CodingPlan csc = cscPlan(whole, floatScalars, available);
  const std::size_t bank = sparsevr::features::estimateFilterBankMemory(sparsevr::features::FilterBankSettings(), whole, whole).total() +
    (floatScalars ? 0 : whole.count() * sizeof(float));
  const std::string size = dimsText(whole);
  std::ostringstream notice;
  if (csc.mode != sparsevr::csc::CodingMode::Whole)
  {
    this->PlannedOrder = BANK_ALONE;
    this->PlannedComputeAtClassify = bank <= available ? 1 : 0;
    notice << "Classify uses Filter Bank Features alone on this " << size
           << " volume: Hierarchical CSC Features would need about " << sparsevr::formatBytes(static_cast<double>(csc.wholeBytes))
           << " to code it whole, and " << sparsevr::formatBytes(static_cast<double>(available))
           << " is available (in blocks it would take many times longer: 12x at 256^3)."
           << (this->PlannedComputeAtClassify ? "" : " The bank's arrays of the whole volume do not fit either (about " +
                 sparsevr::formatBytes(static_cast<double>(bank)) + "): the Forest Classifier streams them in z-slabs.")
           << " To add CSC, insert Hierarchical CSC Features between the volume and the bank, with a FeatureFolder "
              "or a smaller volume.";
  }
  else if (sparsevr::addBytes(bank, csc.wholeBytes) > available)
  {
    this->PlannedOrder = CSC_THEN_BANK;
    this->PlannedComputeAtClassify = 0;
    notice << "Classify puts Hierarchical CSC Features before Filter Bank Features on this " << size
           << " volume: CSC codes it whole (about " << sparsevr::formatBytes(static_cast<double>(csc.wholeBytes))
           << "), but the bank's arrays of the whole volume (about " << sparsevr::formatBytes(static_cast<double>(bank))
           << ") do not fit beside CSC's in " << sparsevr::formatBytes(static_cast<double>(available))
           << ", so the Forest Classifier asks the bank for z-slabs (the classification is the same).";
  }
  this->PlannedNotice = notice.str();
}

int vtkDefaultFeaturesPlan::GetOrder()
{
  return this->PlannedOrder;
}

int vtkDefaultFeaturesPlan::GetComputeAtClassify()
{
  return this->PlannedComputeAtClassify;
}

const char* vtkDefaultFeaturesPlan::GetNotice()
{
  return this->PlannedNotice.c_str();
}

void vtkDefaultFeaturesPlan::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "WholeExtent: " << this->WholeExtent[0] << " " << this->WholeExtent[1] << " " << this->WholeExtent[2]
     << " " << this->WholeExtent[3] << " " << this->WholeExtent[4] << " " << this->WholeExtent[5] << "\n";
  os << indent << "ScalarType: " << this->ScalarType << "\n";
}
