// The Forest Classifier's streamed execution: its features asked for slab by slab through VTK's
// streaming loop (CONTINUE_EXECUTING, as vtkImageDataStreamer does), so that no more than one
// slab's features is ever held. A stream has three kinds of step, each one REQUEST_DATA:
//   plan     reads the seeds (their input is asked for whole) and decides which slabs training
//            still needs; the features input is asked for what it already holds, so that this
//            step computes nothing upstream;
//   train    adds a slab's features to the training sample (the quantiser's sample voxels, the
//            seeds, the probes: forest/TrainingSample), and after the last one trains the forest;
//   predict  codes and classifies a slab of the requested extent into the output's arrays.
// The training sample is kept between executions: another stroke needs only the slabs holding
// its voxels (and the probes that moved, with an automatic forest size). The 8-bit codes of the
// slabs predicted are kept too when the whole volume's codes fit in a third of the available
// memory (a quarter of the features' floats): once every plane is coded, another stroke or
// another forest trains and predicts from them, exactly as the whole-volume path does from its
// codes, and asks nothing of the features input.
// On N MPI ranks (ExecuteRanks) each rank streams the z-slabs of its own output piece (the
// extent translator's piece of the whole volume, the whole-volume path's pieces), and asks for
// them as one process does (piece 0 of 1; the seeds whole: vtkForestClassifier), so that the
// filters above compute each rank's slab on that rank alone, without collectives, and execute
// only when it does not hold the slab (a source asked for the whole volume by the seeds holds
// every slab). Neighbouring pieces share a layer of points (0..63 and 63..127): each rank
// streams the box of the voxels it owns (PieceLayout, the lowest rank's), and at the last step
// sends the codes of the other pieces' shared voxels to their ranks, which predict them. The ranks step in lockstep, so that every rank takes part in each step's
// agreement on errors and aborts: a rank with fewer slabs than another asks again for what it
// holds, which executes nothing. Training adds each rank's slabs to its sample, which rank 0
// completes with the others' values (forest/DistributedForest) to train the one forest and
// broadcast it; each rank predicts its own slabs. Each rank keeps the codes of its own box
// (KeepStreamedCodes): once every rank holds all of its box's, another stroke or forest is
// trained from them, gathered on rank 0 as the whole-volume path gathers its seeds' codes, and
// predicted from them, with no features computed.
// Not wrapped: the classifier uses it, users do not.
#ifndef vtkForestStream_h
#define vtkForestStream_h

#include "vtkForestHelpers.h"

#include "common/Communicator.h"
#include "common/Extent.h"
#include "common/HugePages.h"
#include "forest/ForestModel.h"
#include "forest/TrainingSample.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vtkSmartPointer.h"

class vtkForestClassifier;
class vtkImageData;
class vtkInformation;

/// What the automatic slab thickness (StreamVoxels 0) weighs, measured before anything is
/// allocated: the features' bytes per voxel with their codes (a quarter of their floats), the
/// memory available, the kept codes (0 when not kept) and the whole-volume path's need.
struct vtkForestStreamBudget
{
  double featureBytesPerVoxel = 0.0;
  double available = 0.0;
  double codes = 0.0;
  double wholeBytes = 0.0;
  bool bytes = false; // the classification arrays in 8 bits (ProbabilityPrecision)
};

class vtkForestStream
{
public:
  /// Slab thickness (z planes) for `bytesPerVoxel` of features under a budget of `bytes`.
  static int PlanesFor(const sparsevr::Extent& whole, double bytesPerVoxel, double bytes);

  using Budget = vtkForestStreamBudget;
  /// The classification arrays of `target` for `classes` classes, then slabs of at most a
  /// third of the rest (at most a quarter of all), so that the codes are not crowded out.
  static int AutomaticPlanes(
    const Budget& budget, const sparsevr::Extent& whole, const sparsevr::Extent& target, std::size_t classes);
  /// Empty when the classification arrays of `target` for `classes` classes and one z plane of
  /// features fit in the budget's memory; else the refusal, naming what would fit: how many z
  /// planes of `target` fit for `fitClasses` classes (the seeds' classes when known, else 8).
  static std::string MemoryRefusal(const Budget& budget, const sparsevr::Extent& whole, const sparsevr::Extent& target,
    std::size_t classes, std::size_t fitClasses);
  /// Bytes per voxel of the point arrays of `features` (every array, as a slab carries them).
  static double DeliveredBytesPerVoxel(vtkImageData* features);
  /// Bytes of the classification arrays (the classes' probabilities, label, confidence,
  /// uncertainty) of `voxels`, in float or in 8 bits (vtkForestHelpers::ClassificationBytesPerVoxel).
  static double OutputBytes(std::size_t voxels, std::size_t classes, bool bytes);
  /// The budget's precision for a ProbabilityPrecision setting: for Automatic, float when the
  /// float arrays of `classes` classes and one plane fit (MemoryRefusal), else 8-bit. Returns the
  /// budget with `bytes` set.
  static Budget WithPrecision(Budget budget, int precision, const sparsevr::Extent& whole,
    const sparsevr::Extent& target, std::size_t classes);

  bool Running() const { return this->Step != Steps::Idle; }
  /// The first REQUEST_UPDATE_EXTENT of a stream: the extent to classify, the whole extent,
  /// the slab thickness, and the extent the features input holds now (may be empty).
  /// `codesBudget`: bytes the kept codes may take (0: not kept; negative: a third of the memory
  /// available when the forest is trained).
  /// `automatic`: the budget of an automatic plan, which the plan step sizes again for the
  /// seeds' classes (null: `planes` as given). On N ranks (ExecuteRanks) `target` is this
  /// rank's output piece.
  /// `pieces`: on N ranks, every rank's output piece (`target` is this rank's, pieces[rank]).
  void Start(const sparsevr::Extent& target, const sparsevr::Extent& whole, int planes, const sparsevr::Extent& held,
    double codesBudget, const Budget* automatic = nullptr, const std::vector<sparsevr::Extent>& pieces = {},
    int rank = 0);
  /// What the current step asks of the features input (on N ranks, a rank without a slab in
  /// this step asks again for what the last step asked).
  sparsevr::Extent InputExtent() const;
  /// One REQUEST_DATA. Returns true when the stream goes on (the caller sets
  /// CONTINUE_EXECUTING), false when it is done (the output is complete) or failed (`error`).
  /// Throws sparsevr::Cancelled on an abort (the stream is then stopped).
  bool Execute(vtkForestClassifier* self, vtkImageData* features, vtkInformation* featuresInfo, vtkImageData* seeds,
    vtkInformation* seedsInfo, vtkImageData* output, vtkInformation* outputInfo, std::uint64_t featuresKey,
    std::string& error);
  /// One REQUEST_DATA on N ranks (collective; see above). Returns 1 when the stream goes on, 0
  /// when it is done on every rank, -1 when it failed on some rank (every rank returns -1, and
  /// rank 0 has reported the errors through `self`). Throws sparsevr::InputError alike on every
  /// rank (training refused), and the stream is then to be stopped.
  int ExecuteRanks(vtkForestClassifier* self, vtkImageData* features, vtkInformation* featuresInfo, vtkImageData* seeds,
    vtkInformation* seedsInfo, vtkImageData* output, vtkInformation* outputInfo, std::uint64_t featuresKey,
    sparsevr::Communicator& comm);
  /// Whether the kept codes cover every plane of the whole volume (one process) for the features
  /// of `featuresKey`: a preview can then be predicted from them.
  bool HoldsCompleteCodes(std::uint64_t featuresKey) const;
  /// The coarse preview from the kept codes (no stream running, HoldsCompleteCodes): the forest
  /// of the current seeds (trained from the kept codes, as a stream's plan and training steps
  /// do, when the seeds or parameters changed), then the voxels at `stride` on every axis of
  /// the whole extent `whole` predicted into `preview` (forest/StridedCodes' grid). `features`
  /// is what the features input holds (read for its arrays' names and grid only). Returns false
  /// with `error` when the seeds are refused, false without one when the kept codes are not those
  /// of these features (no preview: never one of other codes).
  bool Preview(vtkForestClassifier* self, vtkImageData* features, vtkInformation* featuresInfo, vtkImageData* seeds,
    vtkInformation* seedsInfo, const sparsevr::Extent& whole, int stride, std::uint64_t featuresKey,
    vtkImageData* preview, std::string& error);
  /// Ends a stream (after an error or an abort); the training sample and forest are kept.
  void Stop();
  /// Drops everything kept between executions.
  void Release();


private:
  enum class Steps { Idle, Plan, Train, Predict };
  Steps Step = Steps::Idle;
  sparsevr::Extent Target, Whole, Held;
  int Planes = 1;
  double CodesBudget = -1.0;
  bool Automatic = false;
  Budget AutomaticBudget;
  std::vector<sparsevr::Extent> TrainSlabs, PredictSlabs;
  std::size_t Next = 0; // index of the current slab in its list
  double StepsDone = 0.0;
  int ComputedSlabs = 0; // slabs the features input computed for this execution
  // the extent the last step asked for; (N ranks) the lockstep steps of the current phase, the
  // same on every rank, and those taken
  sparsevr::Extent LastAsked;
  std::size_t PhaseSteps = 0, PhaseStepsTaken = 0;
  // the part of Target this rank streams (Target on one process); (N ranks) every rank's output
  // piece and streamed box, and the codes of the other pieces' voxels this rank streamed, by rank
  sparsevr::Extent Streamed;
  std::vector<sparsevr::Extent> Pieces, StreamedBoxes;
  std::vector<std::vector<std::pair<sparsevr::Extent, std::vector<std::uint8_t>>>> SharedCodes;

  // read by the plan step
  std::vector<int> SeedLabels;
  std::vector<std::string> FeatureNames, ClassNames;
  std::vector<std::string> GivenClassNames; // the seeds' (else the features') LabelNames
  /// FeatureArrays, else the features' marked arrays, in one order (by name).
  static std::vector<std::string> FeatureNamesOf(vtkForestClassifier* self, vtkImageData* features);
  std::uint64_t SeedHash = 0;

  // kept between executions
  std::unique_ptr<sparsevr::forest::TrainingSample> Sample;
  std::uint64_t SampleFeatures = 0; // features key the sample's values belong to
  std::shared_ptr<sparsevr::forest::ForestModel> Model;
  std::string ModelKey;

  // the codes of the whole volume (on N ranks of this rank's streamed box), plane by plane as
  // slabs are predicted (empty when not kept)
  struct Codes
  {
    std::uint64_t features = 0;
    std::vector<std::string> names;
    std::vector<std::vector<float>> edges; // the quantiser that made them
    sparsevr::Extent box;                  // what they cover: CodesBox()
    sparsevr::CodeBuffer codes; // voxel-major over box (pages touched as planes are coded)
    std::vector<std::uint8_t> planeCoded;  // per z plane of box
    std::size_t planesCoded = 0;
    bool complete() const { return !this->codes.empty() && this->planesCoded == this->planeCoded.size(); }
    bool holds(const sparsevr::Extent& slab) const;
    /// Where the codes of the voxels from (i, j, k) on are.
    std::uint8_t* at(int i, int j, int k, std::size_t F) { return this->codes.data() + this->box.index(i, j, k) * F; }
  };
  Codes Kept;
  bool FromKeptCodes = false; // this execution trains from the kept codes
  /// The extent kept codes cover: the whole volume, on N ranks this rank's streamed box.
  const sparsevr::Extent& CodesBox() const { return this->Pieces.empty() ? this->Whole : this->Streamed; }
  bool KeptCodesValid(std::uint64_t featuresKey) const;
  void KeepCodesFor(const sparsevr::forest::FeatureQuantiser& quantiser, std::uint64_t featuresKey);
  double QuantiseSeconds = 0.0, TrainSeconds = 0.0, PredictSeconds = 0.0;
  int Recomputed[3] = { 0, 0, 0 };

  vtkForestHelpers::Prediction Out;
  bool OutBytes = false; // the last stream's classification arrays in 8 bits (a preview's follow)
  // while the stream runs, each slab's arrays reuse the pages of the slab before
  std::unique_ptr<sparsevr::HugePageReuse> Reuse;

  void PlanSample(std::uint64_t featuresKey, bool probes);
  /// `seedsRead`: SeedLabels, FeatureNames and GivenClassNames hold every rank's already (N
  /// ranks: GatherSeeds).
  bool Plan(vtkForestClassifier* self, vtkImageData* features, vtkInformation* featuresInfo, vtkImageData* seeds,
    vtkInformation* seedsInfo, std::uint64_t featuresKey, std::string& error, bool seedsRead = false);
  void Train(vtkForestClassifier* self);
  /// (N ranks) the sample completed on rank 0, or the seeds' kept codes gathered there; the
  /// forest trained there and broadcast. Collective; throws InputError alike on every rank.
  void TrainRanks(vtkForestClassifier* self, sparsevr::Communicator& comm);
  std::string GatherSeeds(vtkForestClassifier* self, vtkImageData* seeds, sparsevr::Communicator& comm);
  /// (N ranks) after the plan: whether every rank holds the forest already, the slabs of this
  /// rank's piece training needs (the plan step's `features` added to the sample first), and
  /// the training steps every rank takes. Collective; returns this rank's error.
  std::string PlanSlabsRanks(vtkImageData* features, sparsevr::Communicator& comm);
  /// Adds whatever `features` hold of the training sample. Throws InputError.
  void AddToSample(vtkImageData* features);
  /// (N ranks) from training to prediction: the slabs `features` hold predicted first, then the
  /// prediction steps every rank takes for the rest. Collective; returns this rank's error.
  std::string StartPredictingRanks(vtkImageData* features, sparsevr::Communicator& comm);
  /// (N ranks, the last step) the shared voxels' codes sent to the ranks whose pieces hold
  /// them, and those received predicted. Collective; returns this rank's error.
  std::string ExchangeSharedCodes(sparsevr::Communicator& comm);
  void Predict(vtkImageData* features, const sparsevr::Extent& slab);
  /// `codes` of a slab of Streamed predicted, and (N ranks) the part other ranks' pieces hold
  /// kept for them (SharedCodes).
  void PredictSlab(const std::uint8_t* codes, const sparsevr::Extent& slab);
  /// `codes` (voxel-major) of the voxels of `box`, a box inside Target, predicted.
  void PredictCodes(const std::uint8_t* codes, const sparsevr::Extent& box);
  /// `geometry`: the image whose origin, spacing, direction and field data the output takes.
  void Finish(vtkImageData* geometry, vtkImageData* seeds, vtkImageData* output);
};

#endif
