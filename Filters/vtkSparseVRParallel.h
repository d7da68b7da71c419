// How SparseVR's filters run on ParaView's MPI ranks (pvbatch or pvserver on N ranks): each
// rank holds a piece of the volume, as VTK's extent translator splits it, plus the ghost layers
// a filter asks for; the filters exchange only what their results depend on beyond the piece.
//
// - Distributed is a request for one piece per rank (UPDATE_NUMBER_OF_PIECES equal to the
//   global controller's ranks); any other request runs on this process alone.
// - A filter's output piece is the input's piece without the ghost layers the filter asked for
//   itself (those the request asked for are kept): the box of the input's points that are not
//   ghosts (vtkGhostType), grown by the requested ghost levels. Without a ghost array the whole
//   input is the piece, so a volume held whole by every rank, or by one, works too.
// - Messages: every rank takes part in Agree() before and after each collective stage, so that
//   a failure on one rank lets every rank leave together instead of waiting for it. Rank 0
//   reports each distinct message once: as is when every rank has it, prefixed with the ranks
//   that have it otherwise. The other ranks print nothing.
// Not wrapped: the adapters use it, users do not.
#ifndef vtkSparseVRParallel_h
#define vtkSparseVRParallel_h

#include "common/Communicator.h"
#include "common/Extent.h"
#include "common/PieceLayout.h"

#include <array>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;
class vtkImageData;
class vtkInformation;
class vtkObject;

class vtkSparseVRParallel
{
public:
  /// The ranks an execution with this output request runs on (one process when not distributed).
  static std::unique_ptr<sparsevr::Communicator> ForRequest(vtkInformation* outInfo);

  /// Asks the input for the ghost levels the output was asked for plus `extra`.
  static void RequestGhostLevels(vtkInformation* inInfo, vtkInformation* outInfo, int extra);

  /// A stencil filter's request, as vtkImageGradient makes it: the output's UPDATE_EXTENT grown
  /// by the stencil's half-width along each axis, clipped to the input's whole extent, and on MPI
  /// ranks the largest half-width as ghost levels (the pieces' faces inside the volume).
  static void RequestStencilExtent(vtkInformation* inInfo, vtkInformation* outInfo, const std::array<int, 3>& halfWidths);

  /// Bounding box of the points that are not ghosts (DUPLICATEPOINT in vtkGhostType); the whole
  /// extent of the image when it has no ghost array; empty when every point is a ghost.
  static sparsevr::Extent NonGhostExtent(vtkImageData* image);

  /// The output piece for `input` (see above); with followUpdateExtent, also inside the
  /// request's UPDATE_EXTENT (streaming on one process).
  static sparsevr::Extent OutputExtent(vtkImageData* input, vtkInformation* outInfo, bool followUpdateExtent = false);

  /// The whole extent from the input's pipeline information (the image's extent if absent).
  static sparsevr::Extent WholeExtent(vtkInformation* inInfo, vtkImageData* image);

  /// Piece `piece` of `pieces` of the whole volume as VTK's extent translator makes it (BLOCK
  /// mode, no ghost levels), as a source splits a request for the whole volume: the piece a
  /// rank's filters compute on N ranks.
  static sparsevr::Extent TranslatorPiece(const sparsevr::Extent& whole, int piece, int pieces);

  /// Empty when `input` holds `piece` grown by `layers` voxels (inside `whole`); else a message
  /// saying that its producer ignored the ghost levels `what` (e.g. "the derivatives") needs.
  static std::string MissingGhostLayers(
    vtkImageData* input, const sparsevr::Extent& piece, const sparsevr::Extent& whole, int layers, const char* what);

  /// Collective. Ghost layers a producer did not deliver: when some rank's input (`values`, laid
  /// out over `dataExtent`) lacks voxels of its `needed` box (inside the whole extent), every
  /// rank gets its `needed` box in `completed`, the missing voxels from the ranks that own them,
  /// and true is returned. This happens with producers that ignore ghost-level requests, and
  /// when another consumer of the same producer asked for fewer ghost levels later in the same
  /// update (VTK passes a producer one request, the last). False when every rank has its box.
  static bool CompleteGhostLayers(sparsevr::Communicator& comm, const sparsevr::PieceLayout& layout,
    const float* values, const sparsevr::Extent& dataExtent, const sparsevr::Extent& needed, std::vector<float>& completed);

  /// The voxel index one process would give voxel `local` of `image` (a piece of `whole`), so
  /// that messages name the same voxel on every rank.
  static long long WholeVoxel(vtkImageData* image, long long local, const sparsevr::Extent& whole);

  /// Every rank's non-ghost piece of `input`, for counting each voxel once (a collective).
  static sparsevr::PieceLayout Layout(sparsevr::Communicator& comm, vtkInformation* inInfo, vtkImageData* input);

  /// Collective: the first rank's list that is not empty (e.g. class names, which a rank
  /// without a piece lacks).
  static std::vector<std::string> FirstNonEmpty(sparsevr::Communicator& comm, const std::vector<std::string>& local);

  /// Collective: true on every rank when `localError` is empty on every rank; rank 0 reports
  /// the errors (see above) through `reporter`.
  static bool Agree(sparsevr::Communicator& comm, vtkObject* reporter, const std::string& localError);

  /// After a failed Agree(): empties the outputs and returns what RequestData returns, 0 on rank
  /// 0 and 1 elsewhere, so that VTK's executive reports the failure once, not once per rank.
  /// With `outInfo` (the output's request), also forgets the failed request's extent here and
  /// on the outputs of the direct consumers (ParaView's post filter): VTK 9.2 keeps it as
  /// COMBINED_UPDATE_EXTENT on the outputs of the failed chain and unites the next request with
  /// it, so that one z slice asked for through Extract Subset after a refused whole volume was
  /// the whole volume again.
  static int Failed(
    sparsevr::Communicator& comm, std::initializer_list<vtkDataObject*> outputs, vtkInformation* outInfo = nullptr);

  /// False on the ranks other than 0 of an MPI run: for messages every rank would give alike
  /// where no request tells whether the execution is distributed (RequestInformation).
  static bool IsReportingRank();

  /// Collective: true on every rank when the user asked some rank's algorithm to abort.
  static bool AbortRequested(sparsevr::Communicator& comm, vtkAlgorithm* algorithm);
  /// After an abort agreed over the ranks: sets this rank's abort flag and abort time as the
  /// aborted rank's are (AbortRequested does it itself).
  static void MarkAborted(sparsevr::Communicator& comm, vtkAlgorithm* algorithm);

  /// Records in `output`'s field data what an execution cost on this rank: `<prefix>ComputedVoxels`,
  /// the voxels of `computed` (the requested piece or extent, whose results it computed), and
  /// `<prefix>ReadVoxels`, those of `read` (what it read: that extent plus its halo), replacing
  /// earlier values. Requests for one slice can so be checked to cost one slice plus its halo.
  static void RecordExtents(vtkDataObject* output, const std::string& prefix, const sparsevr::Extent& computed,
    const sparsevr::Extent& read);

  /// Collective: rank 0 reports the distinct warnings (empty = none) as warnings.
  static void Warn(sparsevr::Communicator& comm, vtkObject* reporter, const std::string& localWarning);
};

#endif
