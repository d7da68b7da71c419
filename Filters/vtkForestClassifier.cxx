#include "vtkForestClassifier.h"

#include "vtkForestHelpers.h"
#include "vtkForestStream.h"
#include "vtkSparseVRStreamingExecutive.h"
#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRKernelProgress.h"
#include "vtkSparseVRKeys.h"
#include "vtkSparseVRParallel.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "common/ClassNames.h"
#include "common/Errors.h"
#include "common/Memory.h"
#include "common/Random.h"
#include "forest/DistributedForest.h"
#include "forest/ForestSerialisation.h"
#include "forest/ForestTrainer.h"
#include "forest/StridedCodes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <tuple>
#include <vector>

namespace
{
double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// what a trained forest depends on besides the codes
struct TrainingKey
{
  std::uint64_t codes = 0;
  std::uint64_t seedHash = 0;
  std::size_t seeds = 0;
  std::string parameters; // vtkForestHelpers::DescribeParameters
  bool operator==(const TrainingKey& o) const
  {
    return std::tie(codes, seedHash, seeds, parameters) == std::tie(o.codes, o.seedHash, o.seeds, o.parameters);
  }
};

std::string describeExtent(const sparsevr::Extent& e)
{
  std::ostringstream out;
  out << e.lo(0) << ".." << e.hi(0) << " " << e.lo(1) << ".." << e.hi(1) << " " << e.lo(2) << ".." << e.hi(2);
  return out.str();
}

struct Inputs
{
  vtkForestHelpers::Features features;
  const int* seedLabels = nullptr; // over dataExtent: the seed array's own ints, or ownedLabels
  std::vector<int> ownedLabels;    // the seed labels converted, or cut to dataExtent
  vtkSmartPointer<vtkDataArray> seedArray; // holds what seedLabels may point into
  bool labeledBoxKnown = false;    // the seed array's LABELED_EXTENT: no seed outside labeledBox
  sparsevr::Extent labeledBox;
  sparsevr::Extent dataExtent;     // this rank's piece of the Input
  sparsevr::PieceLayout layout;    // every rank's piece, for counting voxels once
  std::vector<std::string> classNames;
};

// What one execution reads from its inputs: this rank's piece of features and seeds, and the
// layout of all pieces. Collective; empty when every rank's piece is usable, else what is wrong.
std::string readInputs(vtkForestClassifier* self, vtkImageData* input, vtkImageData* seedsImage, vtkInformation* inInfo,
  vtkInformation* seedsInfo, sparsevr::Communicator& comm, Inputs& in)
{
  if (!input)
  {
    return "The Forest Classifier needs image data (vtkImageData) with feature arrays as Input.";
  }
  if (!seedsImage)
  {
    return "The Forest Classifier needs a seed dataset as its Seeds input (e.g. Scribble or Seeds From Labels on the "
           "same grid).";
  }
  // collectives first, so that every rank takes part whatever its piece holds
  in.layout = vtkSparseVRParallel::Layout(comm, inInfo, input);
  const std::uint64_t total = comm.allReduceSum(in.layout.ownedCount());
  std::vector<std::string> names;
  for (int f = 0; f < self->GetNumberOfFeatureArrays(); ++f)
  {
    names.emplace_back(self->GetFeatureArray(f));
  }
  if (names.empty())
  {
    names = vtkSparseVRParallel::FirstNonEmpty(comm, vtkForestHelpers::MarkedFeatureNames(input));
  }
  // Trees draw features by column index, so the column order is part of the forest: one order
  // (by name) whatever the order of FeatureArrays or of the input's arrays. Before, the same
  // pipeline gave mean Dice 0.561 or 0.621 (BallsAndRods 64^3, bank features, 100 trees)
  // depending on whether the script let ParaView fill FeatureArrays (sorted) or left it empty.
  std::sort(names.begin(), names.end());
  in.classNames = vtkSparseVRParallel::FirstNonEmpty(comm, vtkSparseVRDataUtilities::GetLabelNames(seedsImage->GetFieldData()));
  if (in.classNames.empty())
  {
    in.classNames = vtkSparseVRParallel::FirstNonEmpty(comm, vtkSparseVRDataUtilities::GetLabelNames(input->GetFieldData()));
  }
  if (total == 0)
  {
    return "The Input volume is empty.";
  }
  in.dataExtent = sparsevr::Extent::fromArray(input->GetExtent());
  std::string gridError;
  if (!vtkForestHelpers::CheckSeedsGrid(inInfo, input, seedsInfo, seedsImage, gridError))
  {
    return gridError;
  }
  if (names.empty())
  {
    return vtkForestHelpers::NoFeaturesError(input);
  }
  std::string error;
  if (!vtkForestHelpers::CollectFeatures(input, names, in.features, error) && input->GetNumberOfPoints() > 0)
  {
    return error;
  }
  if (input->GetNumberOfPoints() == 0)
  {
    in.features = vtkForestHelpers::Features();
    in.features.names = names;
    in.features.columns.resize(names.size());
    return std::string();
  }
  // the seeds of this rank's piece (their piece may be larger, e.g. with ghost layers)
  const sparsevr::Extent seedsExtent = sparsevr::Extent::fromArray(seedsImage->GetExtent());
  if (!seedsExtent.contains(in.dataExtent))
  {
    std::ostringstream msg;
    msg << "The Seeds piece (extent " << describeExtent(seedsExtent) << ") does not cover the Input piece (extent "
        << describeExtent(in.dataExtent) << "): make the seeds from the same volume, or from the Input.";
    return msg.str();
  }
  std::string arrayError;
  vtkDataArray* seedArray = vtkSparseVRDataUtilities::GetNamedPointArray(
    seedsImage, self->GetSeedArray(), "SeedArray", vtkSparseVRDataUtilities::ArrayRole::Labels, arrayError);
  if (!seedArray)
  {
    return "The Seeds input: " + arrayError;
  }
  // The Seed Editor's int array over the piece is read as it is: converting it into a new
  // vector faulted in 67 MB at 256^3 on every stroke (perf: 33% of a stroke's update in pvbatch,
  // in the vector's zero fill). Every int is a label; gatherSeeds refuses negative ones. Its
  // LABELED_EXTENT, while current (the Seed Editor's box of changed voxels), is where the seeds
  // are looked for: at 256^3 one slice, where the whole scan read and faulted in all 67 MB.
  auto ints = vtkIntArray::SafeDownCast(seedArray);
  if (ints && ints->GetNumberOfComponents() == 1 && seedsExtent == in.dataExtent &&
    ints->GetNumberOfTuples() == static_cast<vtkIdType>(in.dataExtent.count()))
  {
    in.seedArray = ints;
    in.seedLabels = ints->GetPointer(0);
    int box[6] = { 0, -1, 0, -1, 0, -1 };
    in.labeledBoxKnown = vtkSparseVRKeys::GetLabeledExtent(ints, box);
    in.labeledBox = sparsevr::Extent::fromArray(box);
    return std::string();
  }
  std::vector<int> labels;
  if (!vtkSparseVRDataUtilities::ExtractLabels(seedArray, "The seed array", labels, error))
  {
    return error;
  }
  if (seedsExtent == in.dataExtent)
  {
    in.ownedLabels.swap(labels);
  }
  else
  {
    in.ownedLabels.resize(in.dataExtent.count());
    std::size_t o = 0;
    for (int k = in.dataExtent.lo(2); k <= in.dataExtent.hi(2); ++k)
      for (int j = in.dataExtent.lo(1); j <= in.dataExtent.hi(1); ++j)
        for (int i = in.dataExtent.lo(0); i <= in.dataExtent.hi(0); ++i)
        {
          in.ownedLabels[o++] = labels[seedsExtent.index(i, j, k)];
        }
  }
  in.seedLabels = in.ownedLabels.data();
  return std::string();
}

// The part of this rank's piece a consumer asks for when it asks for less than the piece (the
// painting panel's overlay asks for the painted slice through Extract Subset), else empty.
// Training needs every seed, so the inputs stay whole; only prediction is restricted: on
// ct-tooth (103 x 94 x 161, 30 trees) a z slice is 1/161 of the voxels of a full prediction.
sparsevr::Extent requestedPart(vtkInformation* outInfo, const sparsevr::Extent& piece, int ranks)
{
  if (ranks != 1 || !outInfo || !outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    return sparsevr::Extent();
  }
  const sparsevr::Extent asked =
    sparsevr::Extent::fromArray(outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT())).intersect(piece);
  return asked.empty() || asked == piece ? sparsevr::Extent() : asked;
}


sparsevr::Extent streamTarget(const sparsevr::Extent& whole, vtkInformation* outInfo)
{
  // what the output is asked for (on N ranks: this rank's piece), the whole volume if nothing
  if (!outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    return whole;
  }
  const sparsevr::Extent asked =
    sparsevr::Extent::fromArray(outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT())).intersect(whole);
  return asked.empty() ? whole : asked;
}

// This rank's output piece on N ranks.
sparsevr::Extent rankPiece(const sparsevr::Extent& whole, vtkInformation* outInfo)
{
  return vtkSparseVRParallel::TranslatorPiece(whole, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()),
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
}

// StreamPlanes for StreamVoxels 0 on N ranks, with the notice when it streams.
int streamPlanesOnRanks(const sparsevr::Extent& whole, double perVoxel, vtkInformation* outInfo, int precision,
  std::string& noticeText)
{
  // Collective (every rank plans a stream at the same request): each rank's share of the
  // whole-volume path is its piece's features, codes and classification arrays; when that does
  // not fit on some rank, every rank streams, in slabs as thick as the tightest rank allows. A
  // rank holds a slab of its own piece beside its piece's arrays.
  const auto comm = vtkSparseVRParallel::ForRequest(outInfo);
  const sparsevr::Extent piece = rankPiece(whole, outInfo);
  const bool wholeBytes = vtkForestHelpers::UsesBytes(precision, true);
  const double need =
    static_cast<double>(piece.count()) * (perVoxel * 1.25 + vtkForestHelpers::ClassificationBytesPerVoxel(8, wholeBytes));
  const double available = static_cast<double>(sparsevr::availableMemoryBytes());
  const bool fits = available <= 0.0 || need <= available;
  const double mostNeeded = comm->allReduceMax(need);
  const double leastAvailable = comm->allReduceMin(available > 0.0 ? available : mostNeeded);
  if (comm->allTrue(fits))
  {
    return 0;
  }
  vtkForestStreamBudget budget;
  budget.featureBytesPerVoxel = perVoxel * 1.25;
  budget.available = available;
  budget.wholeBytes = need;
  budget = vtkForestStream::WithPrecision(budget, precision, piece, piece, 8);
  const int planes = static_cast<int>(comm->allReduceMin(
    static_cast<double>(piece.empty() ? whole.dim(2) : std::max(1, vtkForestStream::AutomaticPlanes(budget, piece, piece, 8)))));
  const int slabs = static_cast<int>(comm->allReduceMax(static_cast<double>((piece.dim(2) + planes - 1) / planes)));
  std::ostringstream notice;
  notice << "Each rank's piece of the whole volume's features, their codes and the classification needs up to "
         << sparsevr::formatBytes(mostNeeded) << " but as little as " << sparsevr::formatBytes(leastAvailable)
         << " is available on some rank: the Forest Classifier streams them on " << comm->size()
         << " ranks in z-slabs of " << planes << " planes (up to " << slabs
         << " slabs of its own piece on each rank, chosen by StreamVoxels 0 for up to 8 classes; -1 reads each rank's "
            "piece whole).";
  noticeText = notice.str();
  return planes;
}

// The output port a request is for (0 when it names none).
int fromOutputPort(vtkInformation* request)
{
  return request && request->Has(vtkDemandDrivenPipeline::FROM_OUTPUT_PORT())
    ? request->Get(vtkDemandDrivenPipeline::FROM_OUTPUT_PORT())
    : 0;
}

// What `info`'s data object holds (empty when nothing).
sparsevr::Extent heldExtentOf(vtkInformation* info)
{
  vtkImageData* held = vtkImageData::SafeDownCast(info->Get(vtkDataObject::DATA_OBJECT()));
  return held && held->GetNumberOfPoints() > 0 ? sparsevr::Extent::fromArray(held->GetExtent()) : sparsevr::Extent();
}

// On N ranks a stream asks its inputs as one process does (piece 0 of 1, no ghost levels).
void askAsOneProcess(vtkInformation* inInfo)
{
  if (inInfo)
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
}

// True when `held` was computed for a request as one process's (askAsOneProcess).
bool heldOneProcessSlab(vtkImageData* held)
{
  return held && held->GetNumberOfPoints() > 0 &&
    held->GetInformation()->Get(vtkDataObject::DATA_NUMBER_OF_PIECES()) == 1;
}

} // namespace

struct vtkForestClassifier::Cache
{
  std::uint64_t nextGeneration = 1;
  vtkForestHelpers::Codes codes;
  std::shared_ptr<sparsevr::forest::ForestModel> model;
  TrainingKey modelKey;
  std::uint64_t modelGeneration = 0;
  double trainSeconds = 0.0;
  vtkForestHelpers::Prediction prediction;
  std::uint64_t predictionModel = 0, predictionCodes = 0;
  std::vector<std::string> predictionNames;
  int predictionPrecision = -1; // the ProbabilityPrecision setting it was made with
  std::string savedFile;
  std::uint64_t savedModel = 0;
  std::vector<std::string> savedNames;
};

vtkStandardNewMacro(vtkForestClassifier);

vtkForestClassifier::vtkForestClassifier()
  : Cached(new Cache)
  , Stream(new vtkForestStream)
  , StreamBudget(new vtkForestStreamBudget)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2); // the classification, its coarse preview
}

vtkForestClassifier::~vtkForestClassifier() = default;

void vtkForestClassifier::AddFeatureArray(const char* name)
{
  if (name && *name)
  {
    this->FeatureArrays.emplace_back(name);
    this->Modified();
  }
}

void vtkForestClassifier::ClearFeatureArrays()
{
  if (!this->FeatureArrays.empty())
  {
    this->FeatureArrays.clear();
    this->Modified();
  }
}

const char* vtkForestClassifier::GetFeatureArray(int i) const
{
  return i >= 0 && i < static_cast<int>(this->FeatureArrays.size()) ? this->FeatureArrays[static_cast<std::size_t>(i)].c_str()
                                                                    : nullptr;
}

void vtkForestClassifier::ReleaseCaches()
{
  this->Cached.reset(new Cache);
  this->Stream->Release();
  this->Modified();
}

void vtkForestClassifier::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureArrays:";
  for (const auto& name : this->FeatureArrays)
  {
    os << " " << name;
  }
  os << (this->FeatureArrays.empty() ? " (every feature array)" : "") << "\n";
  os << indent << "SeedArray: " << this->SeedArray << "\n";
  os << indent << "NumberOfTrees: " << this->NumberOfTrees << "\n";
  os << indent << "MaxDepth: " << this->MaxDepth << "\n";
  os << indent << "MinSamplesLeaf: " << this->MinSamplesLeaf << "\n";
  os << indent << "FeaturesPerSplit: " << this->FeaturesPerSplit << "\n";
  os << indent << "BalanceClasses: " << this->BalanceClasses << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "ModelFileName: " << this->ModelFileName << "\n";
  os << indent << "StreamVoxels: " << this->StreamVoxels << "\n";
  os << indent << "KeepStreamedCodes: " << this->KeepStreamedCodes << "\n";
  os << indent << "ProbabilityPrecision: " << this->ProbabilityPrecision << "\n";
  os << indent << "PreviewVoxels: " << this->PreviewVoxels << "\n";
}

vtkTypeBool vtkForestClassifier::ProcessRequest(
  vtkInformation* request, vtkInformationVector* inputVector[], vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_NOT_GENERATED()))
  {
    // the port not asked for keeps its data and stays out of date, so that it executes when it
    // is asked for: the preview's execution predicts 1/s^3 of the voxels and leaves the full
    // output as it was, the full output's leaves the preview. Where no preview is needed the
    // full output's execution makes the empty preview port too, so that updating both ports
    // (vtkSMSourceProxy::UpdatePipeline) executes once, as before the preview
    const int asked = fromOutputPort(request);
    for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
    {
      vtkInformation* info = outputVector->GetInformationObject(port);
      if (port == asked || (port == 1 && this->PreviewStride < 2))
      {
        info->Remove(vtkDemandDrivenPipeline::DATA_NOT_GENERATED());
      }
      else
      {
        info->Set(vtkDemandDrivenPipeline::DATA_NOT_GENERATED(), 1);
      }
    }
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkForestClassifier::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestInformation(request, inputVector, outputVector))
  {
    return 0;
  }
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* previewInfo = outputVector->GetInformationObject(1);
  this->PreviewStride = 0;
  sparsevr::Extent grid; // empty: no preview
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    const sparsevr::Extent whole =
      sparsevr::Extent::fromArray(inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()));
    this->PreviewStride = sparsevr::forest::strideForBudget(whole, static_cast<std::size_t>(this->PreviewVoxels));
    if (this->PreviewStride >= 2)
    {
      grid = sparsevr::forest::stridedExtent(whole, this->PreviewStride);
    }
  }
  previewInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), grid.e.data(), 6);
  if (inInfo && inInfo->Has(vtkDataObject::SPACING()) && this->PreviewStride >= 2)
  {
    const double* spacing = inInfo->Get(vtkDataObject::SPACING());
    const double s = this->PreviewStride;
    previewInfo->Set(vtkDataObject::SPACING(), spacing[0] * s, spacing[1] * s, spacing[2] * s);
  }
  return 1;
}

void vtkForestClassifier::RequestPreviewUpdateExtent(vtkInformation* featuresInfo, vtkInformation* outInfo)
{
  this->PreviewFrom = PreviewCodes::None;
  bool whole = false;
  if (this->PreviewStride >= 2 && !this->Stream->Running() &&
    vtkSparseVRParallel::ForRequest(outInfo)->size() == 1 &&
    featuresInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    if (this->Stream->HoldsCompleteCodes(this->FeaturesKey()))
    {
      this->PreviewFrom = PreviewCodes::KeptStreamCodes;
    }
    else if (this->StreamPlanes(featuresInfo, outInfo) == 0)
    {
      this->PreviewFrom = PreviewCodes::WholeVolume;
      whole = true;
    }
    // (a refusal is the full output's to report)
    this->StreamRefusal.clear();
  }
  // the whole volume's features for the whole-volume path (what its full output asks), else
  // what the input holds, so that nothing is computed for the preview: a stream's kept codes
  // hold every feature, and a streamed volume whose codes are not complete gets no preview
  const sparsevr::Extent asked = whole
    ? sparsevr::Extent::fromArray(featuresInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    : heldExtentOf(featuresInfo);
  featuresInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), asked.e.data(), 6);
  featuresInfo->Set(vtkStreamingDemandDrivenPipeline::EXACT_EXTENT(), 1);
}

int vtkForestClassifier::RequestStreamedPreview(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* preview = vtkImageData::GetData(outputVector, 1);
  preview->Initialize();
  if (this->PreviewFrom == PreviewCodes::KeptStreamCodes)
  {
    vtkInformation* featuresInfo = inputVector[0]->GetInformationObject(0);
    const sparsevr::Extent whole =
      sparsevr::Extent::fromArray(featuresInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()));
    std::string error;
    bool made = false;
    try
    {
      made = this->Stream->Preview(this, vtkImageData::GetData(inputVector[0]), featuresInfo,
        vtkImageData::GetData(inputVector[1]), inputVector[1]->GetInformationObject(0), whole, this->PreviewStride,
        this->FeaturesKey(), preview, error);
    }
    catch (const sparsevr::Cancelled&)
    {
      this->Stream->Stop();
      preview->Initialize();
      return 1;
    }
    catch (const sparsevr::InputError& e)
    {
      this->Stream->Stop();
      error = e.what();
    }
    catch (const std::bad_alloc&)
    {
      this->Stream->Stop();
      error = "The Forest Classifier ran out of memory while predicting its preview. Set a smaller PreviewVoxels "
              "(or 0: no preview).";
    }
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      sparsevr::SerialCommunicator one;
      return vtkSparseVRParallel::Failed(one, { preview });
    }
    if (made)
    {
      vtkForestHelpers::AddValue(preview->GetFieldData(), "PreviewStride", this->PreviewStride);
      return 1;
    }
  }
  // no preview: a streamed volume whose codes do not cover every plane yet (its first full
  // classification codes them), a stream running, several ranks, or none needed
  preview->Initialize();
  vtkForestHelpers::AddValue(preview->GetFieldData(), "PreviewStride", 0);
  return 1;
}

int vtkForestClassifier::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  (void)port;
  return 1;
}

vtkExecutive* vtkForestClassifier::CreateDefaultExecutive()
{
  return vtkSparseVRStreamingExecutive::New();
}

int vtkForestClassifier::StreamPlanes(vtkInformation* featuresInfo, vtkInformation* outInfo)
{
  this->AutomaticStream = false;
  this->StreamRefusal.clear();
  if (this->StreamVoxels < 0 || !featuresInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return 0;
  }
  const sparsevr::Extent whole =
    sparsevr::Extent::fromArray(featuresInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()));
  if (whole.empty())
  {
    return 0;
  }
  const bool ranks = vtkSparseVRParallel::ForRequest(outInfo)->size() > 1;
  this->StreamCodesBudget = this->KeepStreamedCodes ? -1.0 : 0.0;
  if (this->StreamVoxels > 0)
  {
    // (on N ranks slabs of StreamVoxels voxels of each rank's own piece)
    return vtkForestStream::PlanesFor(ranks ? rankPiece(whole, outInfo) : whole, 1.0, static_cast<double>(this->StreamVoxels));
  }
  double perVoxel = 0.0;
  if (!vtkSparseVRKeys::GetExtentBytesPerVoxel(featuresInfo, perVoxel))
  {
    return 0; // a producer that computes the whole volume whatever it is asked: nothing to gain
  }
  if (ranks)
  {
    std::string notice;
    const int planes = streamPlanesOnRanks(whole, perVoxel, outInfo, this->ProbabilityPrecision, notice);
    this->WarnNotice(notice);
    return planes;
  }
  // the whole-volume path holds the features, their 8-bit codes (a quarter of their floats) and
  // the classification arrays (about 8 classes and 3 summaries, as the classifier's own guard);
  // with ProbabilityPrecision Automatic in float: where they do not fit, streaming keeps the
  // float results (bit for bit) before 8 bits are taken
  const bool wholeBytes = vtkForestHelpers::UsesBytes(this->ProbabilityPrecision, true);
  const double whole_bytes =
    static_cast<double>(whole.count()) * (perVoxel * 1.25 + vtkForestHelpers::ClassificationBytesPerVoxel(8, wholeBytes));
  const double available = static_cast<double>(sparsevr::availableMemoryBytes());
  if (available <= 0.0 || whole_bytes <= available)
  {
    return 0;
  }
  // Memory for the stream, planned before anything is allocated (vtkForestStream::AutomaticPlanes);
  // the seeds are not read yet, so this plan is for up to 8 classes, and the stream's plan step
  // sizes the slabs again for the seeds' classes
  const sparsevr::Extent target = streamTarget(whole, outInfo);
  const double codes = static_cast<double>(whole.count()) * perVoxel / 4.0;
  this->StreamBudget->featureBytesPerVoxel = perVoxel * 1.25;
  this->StreamBudget->available = available;
  this->StreamBudget->wholeBytes = whole_bytes;
  // not even one plane of features beside the classification of the fewest classes (in 8 bits
  // when Automatic finds that the float arrays do not fit): the whole-volume path would not fit
  // either, so the features are not asked for, and the refusal says what would fit (the plan
  // step refuses likewise for the seeds' classes, and chooses the precision again for them)
  *this->StreamBudget = vtkForestStream::WithPrecision(*this->StreamBudget, this->ProbabilityPrecision, whole, target, 2);
  this->StreamRefusal = vtkForestStream::MemoryRefusal(*this->StreamBudget, whole, target, 2, 8);
  if (!this->StreamRefusal.empty())
  {
    return -1;
  }
  const bool keep = this->KeepStreamedCodes && codes <= available / 3.0;
  this->StreamCodesBudget = keep ? codes : 0.0;
  this->StreamBudget->codes = keep ? codes : 0.0;
  this->AutomaticStream = true;
  return vtkForestStream::AutomaticPlanes(*this->StreamBudget, whole, target, 8);
}

int vtkForestClassifier::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* featuresInfo = inputVector[0]->GetInformationObject(0);
  // training needs every seed: the seeds whole
  vtkInformation* seedsInfo = inputVector[1]->GetInformationObject(0);
  if (seedsInfo && seedsInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    seedsInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      seedsInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    seedsInfo->Set(vtkStreamingDemandDrivenPipeline::EXACT_EXTENT(), 1);
  }
  if (!featuresInfo || !featuresInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return 1;
  }
  if (fromOutputPort(request) == 1)
  {
    this->RequestPreviewUpdateExtent(featuresInfo, outInfo);
    return 1;
  }
  const sparsevr::Extent whole =
    sparsevr::Extent::fromArray(featuresInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()));
  // a stream left unfinished (an upstream filter failed mid-stream) is continued only for what
  // it was started for: the same features, this filter unchanged
  const std::string streamKey = this->StreamKey(outInfo);
  if (this->Stream->Running() && streamKey != this->RunningStreamKey)
  {
    this->Stream->Stop();
  }
  this->RunningStreamKey = streamKey;
  const bool ranks = vtkSparseVRParallel::ForRequest(outInfo)->size() > 1;
  if (!this->Stream->Running())
  {
    const int planes = this->StreamPlanes(featuresInfo, outInfo);
    if (planes < 0)
    {
      // nothing fits: ask for no features (RequestData refuses with StreamRefusal)
      const int none[6] = { 0, -1, 0, -1, 0, -1 };
      featuresInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), none, 6);
      featuresInfo->Set(vtkStreamingDemandDrivenPipeline::EXACT_EXTENT(), 1);
      return 1;
    }
    if (planes == 0)
    {
      // the whole volume's features, for training and for every voxel's prediction
      featuresInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole.e.data(), 6);
      featuresInfo->Set(vtkStreamingDemandDrivenPipeline::EXACT_EXTENT(), 1);
      return 1;
    }
    const sparsevr::Extent target = ranks ? rankPiece(whole, outInfo) : streamTarget(whole, outInfo);
    vtkImageData* held = vtkImageData::SafeDownCast(featuresInfo->Get(vtkDataObject::DATA_OBJECT()));
    sparsevr::Extent heldExtent = heldExtentOf(featuresInfo);
    if (ranks && !(heldOneProcessSlab(held) && target.contains(heldExtent) && heldExtent.dim(2) <= planes))
    {
      // on N ranks only a slab of this rank's piece that an earlier stream asked for (a piece
      // of N the whole-volume path asked would be computed again, whole, as one process's)
      heldExtent = sparsevr::Extent();
    }
    std::vector<sparsevr::Extent> pieces;
    const int count = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
    for (int piece = 0; ranks && piece < count; ++piece)
    {
      pieces.push_back(vtkSparseVRParallel::TranslatorPiece(whole, piece, count));
    }
    this->Stream->Start(target, whole, planes, heldExtent, this->StreamCodesBudget,
      this->AutomaticStream ? this->StreamBudget.get() : nullptr, pieces,
      outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()));
  }
  featuresInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), this->Stream->InputExtent().e.data(), 6);
  featuresInfo->Set(vtkStreamingDemandDrivenPipeline::EXACT_EXTENT(), 1);
  if (ranks)
  {
    // On N ranks each rank asks for the slabs of its own piece, and for the seeds whole, as one
    // process does (vtkForestStream): the filters above then compute each rank's request on
    // that rank alone, and execute only for what it does not hold. Asked as piece r of N, a
    // source or reader splits every request over the ranks (CAN_PRODUCE_SUB_EXTENT), so that
    // every rank had to ask for the same slab, every filter above had to run its collectives
    // at every step, and a source that held its part on one rank only left the others waiting.
    askAsOneProcess(featuresInfo);
    askAsOneProcess(seedsInfo);
  }
  return 1;
}

vtkMTimeType vtkForestClassifier::FeaturesKey()
{
  vtkDemandDrivenPipeline* producer = vtkDemandDrivenPipeline::SafeDownCast(this->GetInputExecutive(0, 0));
  return producer ? producer->GetPipelineMTime() : 0;
}


std::string vtkForestClassifier::StreamKey(vtkInformation* outInfo)
{
  // the features, the seeds (a stroke restarts the stream: its forest would ignore the stroke)
  // and this filter
  std::ostringstream key;
  for (int port = 0; port < 2; ++port)
  {
    vtkDemandDrivenPipeline* producer = this->GetNumberOfInputConnections(port) > 0
      ? vtkDemandDrivenPipeline::SafeDownCast(this->GetInputExecutive(port, 0))
      : nullptr;
    key << (producer ? producer->GetPipelineMTime() : 0) << " ";
  }
  key << this->GetMTime();
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    const int* e = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT());
    for (int i = 0; i < 6; ++i)
    {
      key << " " << e[i];
    }
  }
  return key.str();
}

void vtkForestClassifier::WarnNotice(const std::string& text)
{
  // (on N ranks from rank 0 only: every rank would give it)
  if (!text.empty() && vtkSparseVRParallel::IsReportingRank())
  {
    vtkWarningMacro(<< text);
  }
}

void vtkForestClassifier::CheckStreamAbort(double fraction)
{
  this->UpdateProgress(fraction);
  if (this->CheckAbort())
  {
    throw sparsevr::Cancelled();
  }
}

int vtkForestClassifier::RequestStreamedData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* features = vtkImageData::GetData(inputVector[0]);
  vtkImageData* seedsImage = vtkImageData::GetData(inputVector[1]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  const auto comm = vtkSparseVRParallel::ForRequest(outputVector->GetInformationObject(0));
  if (comm->size() > 1 ? vtkSparseVRParallel::AbortRequested(*comm, this) : this->CheckAbort())
  {
    // this filter or the features above it were aborted: the stream ends, an empty output
    this->Stream->Stop();
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    output->Initialize();
    return 1;
  }
  if (comm->size() > 1)
  {
    return this->RequestStreamedDataOnRanks(request, inputVector, outputVector);
  }
  const std::uint64_t featuresKey = this->FeaturesKey();
  std::string error;
  bool more = false;
  try
  {
    more = this->Stream->Execute(this, features, inputVector[0]->GetInformationObject(0), seedsImage,
      inputVector[1]->GetInformationObject(0), output, outputVector->GetInformationObject(0), featuresKey, error);
  }
  catch (const sparsevr::Cancelled&)
  {
    this->Stream->Stop();
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    output->Initialize();
    return 1;
  }
  catch (const sparsevr::InputError& e)
  {
    error = e.what();
  }
  catch (const std::bad_alloc&)
  {
    error = "The Forest Classifier ran out of memory while streaming. Use fewer features, a smaller StreamVoxels or "
            "a smaller volume.";
  }
  if (!error.empty())
  {
    this->Stream->Stop();
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    vtkErrorMacro(<< error);
    // (with the request, so that a part the message proposes is not merged with this one)
    sparsevr::SerialCommunicator one;
    return vtkSparseVRParallel::Failed(one, { output }, outputVector->GetInformationObject(0));
  }
  if (more)
  {
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
  }
  else
  {
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  }
  return 1;
}

int vtkForestClassifier::RequestStreamedDataOnRanks(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  const auto ranks = vtkSparseVRParallel::ForRequest(outputVector->GetInformationObject(0));
  sparsevr::Communicator& comm = *ranks;
  const std::uint64_t featuresKey = this->FeaturesKey();
  std::string error;
  int state = -1;
  try
  {
    state = this->Stream->ExecuteRanks(this, vtkImageData::GetData(inputVector[0]),
      inputVector[0]->GetInformationObject(0), vtkImageData::GetData(inputVector[1]),
      inputVector[1]->GetInformationObject(0), output, outputVector->GetInformationObject(0), featuresKey, comm);
  }
  catch (const sparsevr::Cancelled&)
  {
    state = -2;
  }
  catch (const sparsevr::InputError& e)
  {
    // (thrown alike on every rank: the training's refusal, broadcast from rank 0)
    error = e.what();
  }
  if (state == 1)
  {
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  if (state == 0)
  {
    return 1;
  }
  this->Stream->Stop();
  if (state == -2)
  {
    output->Initialize();
    return 1;
  }
  if (!error.empty())
  {
    vtkSparseVRParallel::Agree(comm, this, error);
  }
  return vtkSparseVRParallel::Failed(comm, { output }, outputVector->GetInformationObject(0));
}

int vtkForestClassifier::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // the preview (output port 1) from the whole-volume path's codes, here; from a stream's kept
  // codes (or none) in RequestStreamedPreview
  const bool preview = fromOutputPort(request) == 1;
  if (!preview && this->PreviewStride < 2)
  {
    // (the empty preview port, made with the full output: ProcessRequest)
    vtkForestHelpers::AddValue(vtkImageData::GetData(outputVector, 1)->GetFieldData(), "PreviewStride", 0);
  }
  if (preview && this->PreviewFrom != PreviewCodes::WholeVolume)
  {
    return this->RequestStreamedPreview(inputVector, outputVector);
  }
  if (!preview && this->Stream->Running())
  {
    return this->RequestStreamedData(request, inputVector, outputVector);
  }
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* seedsImage = vtkImageData::GetData(inputVector[1]);
  vtkImageData* output = vtkImageData::GetData(outputVector, preview ? 1 : 0);
  const auto comm = vtkSparseVRParallel::ForRequest(outputVector->GetInformationObject(0));
  if (output && this->CheckAbort())
  {
    // an upstream filter (the features) was aborted: an empty output, no error
    output->Initialize();
    return 1;
  }

  if (!this->StreamRefusal.empty())
  {
    vtkErrorMacro(<< this->StreamRefusal);
    this->StreamRefusal.clear();
    // (with the request, so that the part its message proposes is not merged with this one)
    return vtkSparseVRParallel::Failed(*comm, { output }, outputVector->GetInformationObject(0));
  }
  if (this->StreamVoxels < -1)
  {
    vtkErrorMacro(<< "StreamVoxels " << this->StreamVoxels
                  << " is not valid: 0 (stream when the whole volume's features do not fit), -1 (never stream) or a "
                     "number of voxels per slab.");
    return vtkSparseVRParallel::Failed(*comm, { output });
  }
  const std::string precisionError = vtkForestHelpers::CheckPrecision(this->ProbabilityPrecision, "The Forest Classifier");
  if (!precisionError.empty())
  {
    vtkErrorMacro(<< precisionError);
    return vtkSparseVRParallel::Failed(*comm, { output });
  }

  // 0. inputs: every rank checks its piece; no rank goes on unless all can
  Inputs in;
  std::string error = readInputs(this, 
    input, seedsImage, inputVector[0]->GetInformationObject(0), inputVector[1]->GetInformationObject(0), *comm, in);
  if (!vtkSparseVRParallel::Agree(*comm, this, error))
  {
    return vtkSparseVRParallel::Failed(*comm, { output });
  }
  const std::size_t voxels = in.features.voxels;

  Cache& cache = *this->Cached;
  vtkSparseVRKernelProgress progress(this, comm->size() == 1);
  const sparsevr::ProgressRange range(&progress);
  int recomputed[3] = { 0, 0, 0 };
  std::vector<std::string> classNames;
  sparsevr::Extent part; // not empty: only these voxels predicted, into partPrediction
  sparsevr::Extent coarse; // the preview: the voxels at PreviewStride, into partPrediction
  vtkForestHelpers::Prediction partPrediction;
  // progress, and an abort on any rank stops every rank here
  auto stage = [&](double fraction) {
    range.reportAndCheck(fraction);
    if (comm->size() > 1 && vtkSparseVRParallel::AbortRequested(*comm, this))
    {
      throw sparsevr::Cancelled();
    }
  };
  try
  {
    // 1. codes of the volume's features (kept while the feature arrays are unchanged on every rank)
    if (comm->anyTrue(!vtkForestHelpers::SameData(cache.codes, in.features)))
    {
      cache.codes = vtkForestHelpers::Codes(); // free the old codes first
      cache.prediction = vtkForestHelpers::Prediction();
      const std::size_t F = in.features.names.size();
      const std::size_t L = 8; // typical class count, for the estimate only
      std::string tooLarge, notice;
      try
      {
        // (the precision is chosen again for the seeds' classes when the arrays are allocated)
        vtkForestHelpers::RequireClassificationMemory(this->ProbabilityPrecision, "The Forest Classifier", voxels, L,
          F, "classifying " + std::to_string(voxels) + " voxels with " + std::to_string(F) +
            " features: 8-bit codes and the output arrays",
          "Use fewer features, a smaller volume (Extract Subset) or free memory.", notice);
      }
      catch (const sparsevr::InputError& e)
      {
        tooLarge = e.what();
      }
      comm->raiseIfAny(tooLarge);
      const auto start = std::chrono::steady_clock::now();
      cache.codes.quantiser = comm->size() > 1
        ? sparsevr::forest::fitAcrossRanks(in.features.columns, in.features.names, in.dataExtent, in.layout, *comm)
        : sparsevr::forest::FeatureQuantiser::fit(in.features.columns, in.features.names, voxels);
      cache.codes.codes.resize(voxels * F);
      std::string nan;
      try
      {
        cache.codes.quantiser.encode(in.features.columns, 0, voxels, cache.codes.codes.data(), range.sub(0.0, 0.2));
      }
      catch (const sparsevr::InputError& e)
      {
        nan = e.what();
      }
      comm->raiseIfAny(nan);
      cache.codes.names = in.features.names;
      cache.codes.key = in.features.key;
      cache.codes.voxels = voxels;
      cache.codes.seconds = secondsSince(start);
      cache.codes.generation = cache.nextGeneration++;
      recomputed[0] = 1;
    }
    stage(0.2);

    // 2. the forest, trained once (on rank 0) and kept while codes, seeds and parameters are unchanged
    const int F = static_cast<int>(in.features.names.size());
    const sparsevr::forest::SeedSet seeds = comm->size() > 1
      ? sparsevr::forest::gatherSeedsAcrossRanks(
          cache.codes.codes.data(), in.seedLabels, in.dataExtent, in.layout, F, *comm)
      : in.labeledBoxKnown
      ? sparsevr::forest::gatherSeedsInBox(cache.codes.codes.data(), in.dataExtent, in.labeledBox, F, in.seedLabels)
      : sparsevr::forest::gatherSeeds(cache.codes.codes.data(), voxels, F, in.seedLabels);
    TrainingKey key;
    key.codes = cache.codes.generation;
    key.seedHash = comm->rank() == 0 ? vtkForestHelpers::HashSeeds(seeds) : 0;
    key.parameters = vtkForestHelpers::DescribeParameters(vtkForestHelpers::ParametersOf(this));
    key.seeds = seeds.n;
    const int L = seeds.numberOfClasses;
    classNames = vtkForestHelpers::CompleteClassNames(in.classNames, L);
    vtkSparseVRParallel::Warn(*comm, this, sparsevr::renamedClassesNotice(in.classNames, classNames));
    vtkSparseVRParallel::Warn(*comm, this, vtkForestHelpers::SeedWarnings(seeds, classNames));
    const bool retrain = comm->anyTrue(!cache.model || !(cache.modelKey == key));
    if (retrain)
    {
      cache.model.reset();
      cache.prediction = vtkForestHelpers::Prediction();
      const sparsevr::forest::ForestParameters params = vtkForestHelpers::ParametersOf(this);
      const auto start = std::chrono::steady_clock::now();
      cache.model = vtkForestHelpers::TrainOnRankZero(*comm,
        [&]() { return sparsevr::forest::train(cache.codes.quantiser, seeds, params, classNames, range.sub(0.2, 0.45)); });
      cache.trainSeconds = secondsSince(start);
      cache.modelKey = key;
      cache.modelGeneration = cache.nextGeneration++;
      recomputed[1] = 1;
    }
    cache.model->classNames = classNames;
    if (recomputed[1])
    {
      vtkSparseVRParallel::Warn(
        *comm, this, vtkForestHelpers::DegenerateForestNotice(*cache.model, this, in.features.names.size()));
    }
    stage(0.45);

    // 3. every voxel of this rank's piece (kept while the forest and the codes are unchanged), or
    //    only the part asked for while the whole piece's prediction is not at hand
    const bool predicted = cache.predictionModel == cache.modelGeneration &&
      cache.predictionCodes == cache.codes.generation && cache.predictionNames == classNames &&
      cache.predictionPrecision == this->ProbabilityPrecision && !cache.prediction.probability.empty();
    part = predicted || preview
      ? sparsevr::Extent()
      : requestedPart(outputVector->GetInformationObject(0), in.dataExtent, comm->size());
    // the arrays' precision for the seeds' classes, the same on every rank
    bool bytes = cache.prediction.bytes;
    if (!predicted)
    {
      cache.prediction = vtkForestHelpers::Prediction();
      const std::size_t arrays = part.empty() ? voxels : part.count();
      std::string tooLarge, notice;
      try
      {
        bytes = vtkForestHelpers::RequireClassificationMemory(this->ProbabilityPrecision, "The Forest Classifier",
          arrays, classNames.size(), 0,
          "the classification arrays of " + std::to_string(arrays) + " voxels for " + std::to_string(classNames.size()) +
            " classes",
          "Ask for less of the volume (Extract Subset) or free memory.", notice);
      }
      catch (const sparsevr::InputError& e)
      {
        tooLarge = e.what();
      }
      comm->raiseIfAny(tooLarge);
      bytes = comm->anyTrue(bytes);
      vtkSparseVRParallel::Warn(*comm, this, notice);
    }
    if (preview && predicted)
    {
      // the full prediction is current (e.g. a class renamed): its values at these voxels, which
      // is what predicting them gives, without the prediction (about 1.4 s at 256^3 under load)
      const auto start = std::chrono::steady_clock::now();
      coarse = sparsevr::forest::stridedExtent(in.dataExtent, this->PreviewStride);
      partPrediction.TakeVoxels(
        cache.prediction, sparsevr::forest::stridedIndices(in.dataExtent, this->PreviewStride), classNames);
      partPrediction.seconds = secondsSince(start);
    }
    else if (preview)
    {
      // (the arrays in the precision the full output takes: the same values at these voxels)
      const auto start = std::chrono::steady_clock::now();
      coarse = sparsevr::forest::stridedExtent(in.dataExtent, this->PreviewStride);
      const std::vector<std::uint8_t> codes = sparsevr::forest::stridedCodes(
        cache.codes.codes.data(), in.dataExtent, this->PreviewStride, in.features.names.size());
      const auto out = partPrediction.Allocate(coarse.count(), classNames, bytes);
      sparsevr::forest::predict(*cache.model, codes.data(), coarse.count(), out, range.sub(0.45, 1.0));
      partPrediction.CacheRanges();
      partPrediction.seconds = secondsSince(start);
      recomputed[2] = 1;
    }
    else if (!part.empty())
    {
      const auto start = std::chrono::steady_clock::now();
      const std::vector<std::uint8_t> codes = vtkForestHelpers::CodesOf(cache.codes.codes.data(), in.dataExtent, part, in.features.names.size());
      const auto out = partPrediction.Allocate(part.count(), classNames, bytes);
      sparsevr::forest::predict(*cache.model, codes.data(), part.count(), out, range.sub(0.45, 1.0));
      partPrediction.CacheRanges();
      partPrediction.seconds = secondsSince(start);
      recomputed[2] = 1;
    }
    else if (!predicted)
    {
      const auto start = std::chrono::steady_clock::now();
      const auto out = cache.prediction.Allocate(voxels, classNames, bytes);
      sparsevr::forest::predict(*cache.model, cache.codes.codes.data(), voxels, out, range.sub(0.45, 1.0));
      cache.prediction.CacheRanges();
      cache.prediction.seconds = secondsSince(start);
      cache.predictionModel = cache.modelGeneration;
      cache.predictionCodes = cache.codes.generation;
      cache.predictionNames = classNames;
      cache.predictionPrecision = this->ProbabilityPrecision;
      recomputed[2] = 1;
    }
    error.clear();
  }
  catch (const sparsevr::InputError& e)
  {
    error = e.what();
  }
  catch (const sparsevr::Cancelled&)
  {
    if (!preview)
    {
      cache.prediction = vtkForestHelpers::Prediction();
    }
    output->Initialize();
    return 1;
  }
  catch (const std::bad_alloc&)
  {
    this->Cached.reset(new Cache);
    error = "The Forest Classifier ran out of memory. Use fewer features or a smaller volume.";
  }
  if (!vtkSparseVRParallel::Agree(*comm, this, error))
  {
    return vtkSparseVRParallel::Failed(*comm, { output });
  }

  const bool whole = part.empty() && !preview;
  if (whole)
  {
    output->ShallowCopy(input);
    cache.prediction.Attach(output);
  }
  else
  {
    // The part holds the prediction's arrays only: a part is asked for to be looked at (the
    // overlay), and cropping ct-tooth's 131 feature arrays to the slice and gathering their
    // information took longer than training and predicting it. The preview likewise.
    vtkForestHelpers::InitializeOnGrid(output, input, preview ? coarse : part, preview ? this->PreviewStride : 1);
    partPrediction.Attach(output);
  }
  vtkForestHelpers::AddClassificationFieldData(output->GetFieldData(), *cache.model, seedsImage->GetFieldData(),
    cache.codes.seconds, cache.trainSeconds, whole ? cache.prediction.seconds : partPrediction.seconds, recomputed);
  if (preview)
  {
    vtkForestHelpers::AddValue(output->GetFieldData(), "PreviewStride", this->PreviewStride);
    return 1; // (the full output's execution saves the forest)
  }

  // 4. save for Apply Forest (rank 0 writes the one file)
  if (!this->ModelFileName.empty() &&
    (cache.savedModel != cache.modelGeneration || cache.savedFile != this->ModelFileName ||
      cache.savedNames != cache.model->classNames))
  {
    std::string saveError;
    if (comm->rank() == 0)
    {
      try
      {
        sparsevr::forest::saveModel(*cache.model, this->ModelFileName);
      }
      catch (const sparsevr::InputError& e)
      {
        saveError = e.what();
      }
    }
    comm->broadcast(saveError, 0);
    if (saveError.empty())
    {
      cache.savedModel = cache.modelGeneration;
      cache.savedFile = this->ModelFileName;
      cache.savedNames = cache.model->classNames;
    }
    else
    {
      // the classification itself is fine: keep the output, report the file
      vtkSparseVRParallel::Agree(*comm, this, saveError);
    }
  }
  return 1;
}

