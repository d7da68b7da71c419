#include "vtkDefaultFeaturesPlan.h"

#include "common/Memory.h"
#include "csc/CodingPlan.h"
#include "csc/FriendlyGrid.h"
#include "features/FilterBank.h"

#include "vtkHierarchicalCSCFeatures.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSparseVRCommunicator.h"
#include "vtkSparseVRParallel.h"
#include "vtkType.h"

#include <algorithm>
#include <memory>
#include <sstream>

vtkStandardNewMacro(vtkDefaultFeaturesPlan);

namespace
{
std::string dimsText(const sparsevr::Extent& e)
{
  return std::to_string(e.dim(0)) + "x" + std::to_string(e.dim(1)) + "x" + std::to_string(e.dim(2));
}

std::string bytesText(std::size_t bytes)
{
  return sparsevr::formatBytes(static_cast<double>(bytes));
}

// What the default features need on this rank, from the filters' own estimates with their
// defaults: Hierarchical CSC Features' plan (one process: whole-volume coding, with the friendly
// grid's extension, the extended float copy and one cropped array beside it; N ranks: its
// default slab coding of this rank's share) and Filter Bank Features' arrays of the piece.
struct RankNeeds
{
  std::size_t available = 0; // 0: no limit known
  std::size_t csc = 0;
  std::size_t bank = 0;
  bool cscFits = true;  // CSC codes the volume in memory as it does when it fits (whole, or slabs)
  bool bankFits = true; // the bank's arrays of the piece fit
  bool bothFit = true;  // and beside CSC's
};

RankNeeds needsOnThisRank(const sparsevr::Extent& whole, const sparsevr::Extent& piece, int rank, int ranks,
  bool floatScalars, std::size_t available)
{
  // the filter's defaults (its properties start from csc::filterDefaults())
  vtkNew<vtkHierarchicalCSCFeatures> defaults;
  sparsevr::csc::CodingRequest request;
  request.parameters = sparsevr::csc::filterDefaults();
  request.appendPosition = defaults->GetAppendPosition();
  request.blockHalo = defaults->GetBlockHalo();
  // Boundary Circular codes the volume extended to FFT-friendly lengths: the extended float copy
  // of the piece, and one cropped array beside it
  const sparsevr::Extent coded = request.parameters.boundary == sparsevr::csc::Boundary::Circular
    ? sparsevr::csc::friendlyCodingExtent(whole)
    : whole;
  const sparsevr::Extent codedPiece = sparsevr::csc::extendAtHighFaces(piece, whole, coded);
  request.whole = coded;
  request.piece = codedPiece;
  request.inputVoxels = coded == whole ? piece.count() : codedPiece.count() + piece.count();
  request.convertsInput = !floatScalars || !(coded == whole);
  if (ranks > 1)
  {
    request.distributed = true;
    request.rank = rank;
    request.ranks = ranks;
    request.slabs = defaults->GetDistributedCoding() == vtkHierarchicalCSCFeatures::SLABS;
  }
  request.availableBytes = available;
  const sparsevr::csc::CodingPlan plan = sparsevr::csc::planCoding(request);
  RankNeeds needs;
  needs.available = available;
  needs.csc = ranks <= 1 ? plan.wholeBytes : plan.slabBytes;
  needs.bank = sparsevr::features::estimateFilterBankMemory(sparsevr::features::FilterBankSettings(), whole, piece).total() +
    (floatScalars ? 0 : piece.count() * sizeof(float));
  if (available > 0)
  {
    needs.cscFits = plan.mode == (ranks <= 1 ? sparsevr::csc::CodingMode::Whole : sparsevr::csc::CodingMode::Slabs);
    needs.bankFits = needs.bank <= available;
    needs.bothFit = needs.cscFits && sparsevr::addBytes(needs.bank, needs.csc) <= available;
  }
  return needs;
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
  // every rank of the server runs this command: each plans its own piece, and they agree on the
  // choice the tightest rank allows (each rank's filters check their own piece the same way)
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  std::unique_ptr<sparsevr::Communicator> comm;
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    comm.reset(new vtkSparseVRCommunicator(controller));
  }
  else
  {
    comm.reset(new sparsevr::SerialCommunicator);
  }
  const int ranks = comm->size();
  const sparsevr::Extent piece = vtkSparseVRParallel::TranslatorPiece(whole, comm->rank(), ranks);
  const RankNeeds local =
    needsOnThisRank(whole, piece, comm->rank(), ranks, this->ScalarType == VTK_FLOAT, sparsevr::availableMemoryBytes());
  const bool cscFits = comm->allTrue(local.cscFits);
  const bool bankFits = comm->allTrue(local.bankFits);
  const bool bothFit = comm->allTrue(local.bothFit);
  if (bothFit)
  {
    return;
  }
  // the figures of the notice: the largest needs of any rank and the least memory of any
  const std::size_t available = static_cast<std::size_t>(
    comm->allReduceMin(local.available > 0 ? static_cast<double>(local.available) : 1e300));
  const std::size_t cscNeed = static_cast<std::size_t>(comm->allReduceMax(static_cast<double>(local.csc)));
  const std::size_t bankNeed = static_cast<std::size_t>(comm->allReduceMax(static_cast<double>(local.bank)));
  const std::string size = dimsText(whole);
  const std::string where = ranks > 1 ? " on " + std::to_string(ranks) + " ranks" : "";
  const std::string perRank = ranks > 1 ? " on a rank" : "";
  std::ostringstream notice;
  if (!cscFits)
  {
    this->PlannedOrder = BANK_ALONE;
    this->PlannedComputeAtClassify = bankFits ? 1 : 0;
    notice << "Classify uses Filter Bank Features alone on this " << size << " volume" << where
           << ": Hierarchical CSC Features would need about " << bytesText(cscNeed) << perRank
           << (ranks > 1 ? " to code its share in slabs" : " to code it whole") << ", and " << bytesText(available)
           << " is available" << (ranks > 1 ? " on the tightest rank" : "")
           << " (in blocks it would take many times longer: 12x at 256^3)."
           << (bankFits ? "" : " The bank's arrays of the whole volume do not fit either (about " + bytesText(bankNeed) + perRank +
                 "): the Forest Classifier streams them in z-slabs.")
           << " To add CSC, insert Hierarchical CSC Features between the volume and the bank, with a FeatureFolder"
           << (ranks > 1 ? ", more ranks" : "") << " or a smaller volume.";
  }
  else
  {
    this->PlannedOrder = CSC_THEN_BANK;
    this->PlannedComputeAtClassify = 0;
    notice << "Classify puts Hierarchical CSC Features before Filter Bank Features on this " << size << " volume"
           << where << ": CSC codes it " << (ranks > 1 ? "in slabs" : "whole") << " (about " << bytesText(cscNeed)
           << perRank << "), but the bank's arrays of the whole volume (about " << bytesText(bankNeed) << perRank
           << ") do not fit beside CSC's in " << bytesText(available)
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
