#include "vtkSparseVRParallel.h"

#include "vtkSparseVRCommunicator.h"

#include "common/HaloExchange.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkExecutive.h"
#include "vtkExtentTranslator.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationExecutivePortVectorKey.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

namespace
{
// Rank 0 reports each line of an agreed text; the other ranks stay silent.
std::vector<std::string> linesOnRankZero(sparsevr::Communicator& comm, const std::string& text)
{
  std::vector<std::string> lines;
  if (comm.rank() != 0 || text.empty())
  {
    return lines;
  }
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
  {
    lines.push_back(line);
  }
  return lines;
}

// Removes COMBINED_UPDATE_EXTENT from `outInfo` and from the outputs of its direct consumers (in
// ParaView the source proxy's own post filter, whose output every downstream filter and view
// reads). No further: the CONSUMERS list holds executives without a reference, and ParaView
// leaves a deleted representation's executive in it (a view shown and deleted, then a feature
// filter upstream refused: the fuzz harness's render kind, seed 11 cases 200, 484, 487, 587 and
// 1356, crashed walking it).
void forgetCombinedExtents(vtkInformation* outInfo)
{
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::COMBINED_UPDATE_EXTENT());
  vtkInformationExecutivePortVectorKey* key = vtkExecutive::CONSUMERS();
  const int consumers = key->Length(outInfo);
  vtkExecutive** executives = key->GetExecutives(outInfo);
  for (int c = 0; c < consumers; ++c)
  {
    vtkExecutive* consumer = executives ? executives[c] : nullptr;
    for (int p = 0; consumer && p < consumer->GetNumberOfOutputPorts(); ++p)
    {
      consumer->GetOutputInformation(p)->Remove(vtkStreamingDemandDrivenPipeline::COMBINED_UPDATE_EXTENT());
    }
  }
}
} // namespace

std::unique_ptr<sparsevr::Communicator> vtkSparseVRParallel::ForRequest(vtkInformation* outInfo)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1 && outInfo &&
    outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) == controller->GetNumberOfProcesses() &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) == controller->GetLocalProcessId())
  {
    return std::unique_ptr<sparsevr::Communicator>(new vtkSparseVRCommunicator(controller));
  }
  return std::unique_ptr<sparsevr::Communicator>(new sparsevr::SerialCommunicator);
}

sparsevr::Extent vtkSparseVRParallel::TranslatorPiece(const sparsevr::Extent& whole, int piece, int pieces)
{
  vtkNew<vtkExtentTranslator> translator;
  int wholeExtent[6], extent[6];
  std::copy(whole.e.begin(), whole.e.end(), wholeExtent);
  translator->PieceToExtentThreadSafe(piece, pieces, 0, wholeExtent, extent, vtkExtentTranslator::BLOCK_MODE, 0);
  return sparsevr::Extent::fromArray(extent);
}

void vtkSparseVRParallel::RequestGhostLevels(vtkInformation* inInfo, vtkInformation* outInfo, int extra)
{
  if (!inInfo)
  {
    return;
  }
  const int requested = outInfo && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
    : 0;
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), requested + extra);
}

void vtkSparseVRParallel::RequestStencilExtent(
  vtkInformation* inInfo, vtkInformation* outInfo, const std::array<int, 3>& halfWidths)
{
  int extent[6], whole[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = std::max(whole[2 * a], extent[2 * a] - halfWidths[static_cast<std::size_t>(a)]);
    extent[2 * a + 1] = std::min(whole[2 * a + 1], extent[2 * a + 1] + halfWidths[static_cast<std::size_t>(a)]);
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  RequestGhostLevels(inInfo, outInfo, *std::max_element(halfWidths.begin(), halfWidths.end()));
}

sparsevr::Extent vtkSparseVRParallel::NonGhostExtent(vtkImageData* image)
{
  const sparsevr::Extent extent = sparsevr::Extent::fromArray(image->GetExtent());
  auto* ghosts = vtkUnsignedCharArray::SafeDownCast(
    image->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  if (extent.empty() || !ghosts || ghosts->GetNumberOfTuples() != static_cast<vtkIdType>(extent.count()))
  {
    return extent;
  }
  const unsigned char* flags = ghosts->GetPointer(0);
  sparsevr::Extent box(extent.hi(0) + 1, extent.lo(0) - 1, extent.hi(1) + 1, extent.lo(1) - 1, extent.hi(2) + 1,
    extent.lo(2) - 1);
  std::size_t o = 0;
  for (int k = extent.lo(2); k <= extent.hi(2); ++k)
    for (int j = extent.lo(1); j <= extent.hi(1); ++j)
      for (int i = extent.lo(0); i <= extent.hi(0); ++i, ++o)
      {
        if (!(flags[o] & vtkDataSetAttributes::DUPLICATEPOINT))
        {
          box.e[0] = std::min(box.e[0], i), box.e[1] = std::max(box.e[1], i);
          box.e[2] = std::min(box.e[2], j), box.e[3] = std::max(box.e[3], j);
          box.e[4] = std::min(box.e[4], k), box.e[5] = std::max(box.e[5], k);
        }
      }
  return box.empty() ? sparsevr::Extent() : box;
}

sparsevr::Extent vtkSparseVRParallel::OutputExtent(vtkImageData* input, vtkInformation* outInfo, bool followUpdateExtent)
{
  const sparsevr::Extent data = sparsevr::Extent::fromArray(input->GetExtent());
  sparsevr::Extent piece = NonGhostExtent(input);
  if (piece.empty())
  {
    return sparsevr::Extent();
  }
  const int ghosts = outInfo && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
    : 0;
  for (int a = 0; a < 3; ++a)
  {
    piece.e[2 * a] -= ghosts;
    piece.e[2 * a + 1] += ghosts;
  }
  piece = piece.intersect(data);
  if (followUpdateExtent && outInfo && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    int update[6];
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), update);
    piece = piece.intersect(sparsevr::Extent::fromArray(update));
  }
  return piece.empty() ? sparsevr::Extent() : piece;
}

sparsevr::Extent vtkSparseVRParallel::WholeExtent(vtkInformation* inInfo, vtkImageData* image)
{
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    int whole[6];
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    return sparsevr::Extent::fromArray(whole);
  }
  return image ? sparsevr::Extent::fromArray(image->GetExtent()) : sparsevr::Extent();
}

std::string vtkSparseVRParallel::MissingGhostLayers(
  vtkImageData* input, const sparsevr::Extent& piece, const sparsevr::Extent& whole, int layers, const char* what)
{
  const sparsevr::Extent data = sparsevr::Extent::fromArray(input->GetExtent());
  sparsevr::Extent needed = piece;
  for (int a = 0; a < 3; ++a)
  {
    needed.e[2 * a] -= layers;
    needed.e[2 * a + 1] += layers;
  }
  needed = needed.intersect(whole);
  if (piece.empty() || needed.empty() || data.contains(needed))
  {
    return std::string();
  }
  std::ostringstream msg;
  msg << "The input piece (extent " << data.lo(0) << ".." << data.hi(0) << " " << data.lo(1) << ".." << data.hi(1)
      << " " << data.lo(2) << ".." << data.hi(2) << ") lacks the " << layers << " ghost layers " << what
      << " needs: its producer does not provide ghost levels. Insert a Ghost Cells Generator before this filter, or "
         "give every rank the whole volume.";
  return msg.str();
}

bool vtkSparseVRParallel::CompleteGhostLayers(sparsevr::Communicator& comm, const sparsevr::PieceLayout& layout,
  const float* values, const sparsevr::Extent& dataExtent, const sparsevr::Extent& needed, std::vector<float>& completed)
{
  completed.clear();
  if (comm.size() == 1 || comm.allTrue(needed.empty() || dataExtent.contains(needed)))
  {
    return false;
  }
  // A rank's halo box holds what it needs and what it owns of the others' needs: it provides
  // those voxels from it, and the exchange requires them inside its computed box. A rank that
  // needs nothing itself still provides (a slab asked of some ranks' pieces only: 2 ranks, slab
  // z 0..7 of 64^3, rank 1 needing nothing and owning z 31..63 of rank 0's halo; with the needed
  // box as its halo box it provided nothing, and rank 0's exchange read past its buffer).
  sparsevr::ByteWriter mine;
  mine.put(needed);
  sparsevr::Extent others;
  const std::vector<std::string> boxes = comm.allGather(mine.take());
  for (int r = 0; r < comm.size(); ++r)
  {
    sparsevr::ByteReader in(boxes[static_cast<std::size_t>(r)]);
    const sparsevr::Extent theirs = in.get<sparsevr::Extent>();
    others = r == comm.rank() ? others : sparsevr::boundingBox(others, theirs);
  }
  const sparsevr::Extent provided = layout.piece(comm.rank()).intersect(dataExtent).intersect(others);
  sparsevr::HaloBox box;
  box.box = sparsevr::boundingBox(needed, provided);
  const sparsevr::Extent held = box.box.intersect(dataExtent);
  box.values.assign(box.box.count(), 0.0f);
  for (int k = held.lo(2); k <= held.hi(2); ++k)
    for (int j = held.lo(1); j <= held.hi(1); ++j)
      for (int i = held.lo(0); i <= held.hi(0); ++i)
      {
        box.at(i, j, k) = values[dataExtent.index(i, j, k)];
      }
  const sparsevr::HaloExchange exchange(
    layout, held.empty() ? sparsevr::Extent() : held, box.box, layout.whole().dims(), comm);
  exchange.exchange(box, 0);
  if (box.box == needed)
  {
    completed.swap(box.values);
    return true;
  }
  completed.resize(needed.count());
  std::size_t o = 0;
  for (int k = needed.lo(2); k <= needed.hi(2); ++k)
    for (int j = needed.lo(1); j <= needed.hi(1); ++j)
      for (int i = needed.lo(0); i <= needed.hi(0); ++i)
      {
        completed[o++] = box.at(i, j, k);
      }
  return true;
}

long long vtkSparseVRParallel::WholeVoxel(vtkImageData* image, long long local, const sparsevr::Extent& whole)
{
  const sparsevr::Extent e = sparsevr::Extent::fromArray(image->GetExtent());
  if (e == whole || local < 0 || e.empty())
  {
    return local;
  }
  const long long nx = e.dim(0), ny = e.dim(1);
  const int i = e.lo(0) + static_cast<int>(local % nx);
  const int j = e.lo(1) + static_cast<int>((local / nx) % ny);
  const int k = e.lo(2) + static_cast<int>(local / (nx * ny));
  return whole.contains(i, j, k) ? static_cast<long long>(whole.index(i, j, k)) : local;
}

sparsevr::PieceLayout vtkSparseVRParallel::Layout(sparsevr::Communicator& comm, vtkInformation* inInfo, vtkImageData* input)
{
  const sparsevr::Extent whole = WholeExtent(inInfo, input);
  const sparsevr::Extent piece = input ? NonGhostExtent(input).intersect(whole) : sparsevr::Extent();
  return sparsevr::PieceLayout::gather(comm, whole, piece.empty() ? sparsevr::Extent() : piece);
}

std::vector<std::string> vtkSparseVRParallel::FirstNonEmpty(
  sparsevr::Communicator& comm, const std::vector<std::string>& local)
{
  if (comm.size() == 1)
  {
    return local;
  }
  sparsevr::ByteWriter out;
  out.put(static_cast<std::uint64_t>(local.size()));
  for (const std::string& s : local)
  {
    out.putString(s);
  }
  for (const std::string& bytes : comm.allGather(out.bytes()))
  {
    sparsevr::ByteReader in(bytes);
    const std::uint64_t n = in.get<std::uint64_t>();
    if (n > 0)
    {
      std::vector<std::string> list;
      for (std::uint64_t i = 0; i < n; ++i)
      {
        list.push_back(in.getString());
      }
      return list;
    }
  }
  return local;
}

bool vtkSparseVRParallel::Agree(sparsevr::Communicator& comm, vtkObject* reporter, const std::string& localError)
{
  const std::string text = comm.agree(localError);
  for (const std::string& line : linesOnRankZero(comm, text))
  {
    vtkErrorWithObjectMacro(reporter, << line);
  }
  return text.empty();
}

int vtkSparseVRParallel::Failed(
  sparsevr::Communicator& comm, std::initializer_list<vtkDataObject*> outputs, vtkInformation* outInfo)
{
  for (vtkDataObject* output : outputs)
  {
    if (output)
    {
      output->Initialize();
    }
  }
  if (outInfo)
  {
    forgetCombinedExtents(outInfo);
  }
  return comm.rank() == 0 ? 0 : 1;
}

void vtkSparseVRParallel::RecordExtents(
  vtkDataObject* output, const std::string& prefix, const sparsevr::Extent& computed, const sparsevr::Extent& read)
{
  for (const auto& entry : { std::make_pair(std::string("ComputedVoxels"), &computed), std::make_pair(std::string("ReadVoxels"), &read) })
  {
    vtkNew<vtkIdTypeArray> count;
    count->SetName((prefix + entry.first).c_str());
    count->InsertNextValue(entry.second->empty() ? 0 : static_cast<vtkIdType>(entry.second->count()));
    output->GetFieldData()->RemoveArray(count->GetName());
    output->GetFieldData()->AddArray(count);
  }
}

bool vtkSparseVRParallel::IsReportingRank()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return !controller || controller->GetLocalProcessId() == 0;
}

bool vtkSparseVRParallel::AbortRequested(sparsevr::Communicator& comm, vtkAlgorithm* algorithm)
{
  const bool aborted = comm.anyTrue(algorithm->GetAbortExecute() != 0);
  if (aborted)
  {
    MarkAborted(comm, algorithm);
  }
  return aborted;
}

void vtkSparseVRParallel::MarkAborted(sparsevr::Communicator& comm, vtkAlgorithm* algorithm)
{
  // An abort on one rank (the GUI's, on the rank it reaches) stops every rank; each marks itself
  // aborted as that rank is, so that downstream filters see an aborted input on every rank (not
  // an empty one they would run their collectives on) and the next update executes on every
  // rank (the abort time), not only where the flag was set. Measured without it: after clearing
  // the flag, rank 1 kept its empty output as up to date and rank 0 waited for it.
  if (comm.size() > 1 && !algorithm->GetAbortExecute())
  {
    algorithm->SetAbortExecuteAndUpdateTime();
  }
}

void vtkSparseVRParallel::Warn(sparsevr::Communicator& comm, vtkObject* reporter, const std::string& localWarning)
{
  for (const std::string& line : linesOnRankZero(comm, comm.agree(localWarning)))
  {
    vtkWarningWithObjectMacro(reporter, << line);
  }
}
