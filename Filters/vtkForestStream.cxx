#include "vtkForestStream.h"

#include "vtkForestClassifier.h"
#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRKernelProgress.h"
#include "vtkSparseVRParallel.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"

#include "common/ClassNames.h"
#include "common/Errors.h"
#include "common/Memory.h"
#include "common/PieceLayout.h"
#include "common/Random.h"
#include "forest/DistributedForest.h"
#include "forest/ForestTrainer.h"
#include "forest/StridedCodes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <sstream>

namespace
{
double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// z-slabs of `planes` planes covering `e` (x and y whole)
std::vector<sparsevr::Extent> slabsOf(const sparsevr::Extent& e, int planes)
{
  std::vector<sparsevr::Extent> slabs;
  for (int z = e.lo(2); z <= e.hi(2); z += planes)
  {
    sparsevr::Extent s = e;
    s.e[4] = z;
    s.e[5] = std::min(e.hi(2), z + planes - 1);
    slabs.push_back(s);
  }
  return slabs;
}

// Empty when `features` holds the slab `asked`; else why the stream stops. Less than what was
// asked (an aborted or failed producer gives an empty output) ends the stream, or it would ask
// for the same slab for ever.
std::string missingSlabError(vtkImageData* features, const sparsevr::Extent& asked)
{
  const sparsevr::Extent given = features ? sparsevr::Extent::fromArray(features->GetExtent()) : sparsevr::Extent();
  if (given.contains(asked) && features && features->GetNumberOfPoints() > 0)
  {
    return std::string();
  }
  std::ostringstream msg;
  msg << "The features input gave extent " << given.lo(0) << ".." << given.hi(0) << " " << given.lo(1) << ".."
      << given.hi(1) << " " << given.lo(2) << ".." << given.hi(2) << " for the slab " << asked.lo(2) << ".."
      << asked.hi(2) << " the Forest Classifier asked for; the stream stops (see the producer's messages).";
  return msg.str();
}

// The codes (voxel-major, x fastest) of the voxels of `box` from features laid out over `data`.
void encodeBox(const sparsevr::forest::FeatureQuantiser& q, const vtkForestHelpers::Features& in,
  const sparsevr::Extent& data, const sparsevr::Extent& box, std::uint8_t* codes)
{
  const std::size_t F = q.edges.size();
  if (data.dim(0) == box.dim(0) && data.dim(1) == box.dim(1))
  {
    const std::size_t begin = data.index(box.lo(0), box.lo(1), box.lo(2));
    q.encode(in.columns, begin, begin + box.count(), codes);
    return;
  }
  std::size_t o = 0;
  for (int k = box.lo(2); k <= box.hi(2); ++k)
    for (int j = box.lo(1); j <= box.hi(1); ++j)
    {
      const std::size_t begin = data.index(box.lo(0), j, k);
      q.encode(in.columns, begin, begin + static_cast<std::size_t>(box.dim(0)), codes + o * F);
      o += static_cast<std::size_t>(box.dim(0));
    }
}

// Runs `work`, this rank's own part of a step on N ranks, and returns the error it raised:
// every rank must reach the step's next collective whatever its own work gave.
template <typename Work>
std::string localError(Work&& work)
{
  try
  {
    work();
  }
  catch (const sparsevr::InputError& e)
  {
    return e.what();
  }
  return std::string();
}


// The box of the voxels rank `r` owns (PieceLayout's rule: the lowest rank whose piece holds
// them): its piece without the layers it shares with lower ranks' pieces (the extent
// translator's pieces share a layer of points on each inner face). False when they form no box.
bool ownedBox(const std::vector<sparsevr::Extent>& pieces, int r, sparsevr::Extent& box)
{
  box = pieces[static_cast<std::size_t>(r)];
  for (bool cut = true; cut && !box.empty();)
  {
    cut = false;
    for (int q = 0; q < r && !cut; ++q)
    {
      const sparsevr::Extent shared = box.intersect(pieces[static_cast<std::size_t>(q)]);
      for (int a = 0; a < 3 && !cut && !shared.empty(); ++a)
      {
        // a layer across the whole box along axis a, on one of its faces
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        if (shared.dim(b) != box.dim(b) || shared.dim(c) != box.dim(c))
        {
          continue;
        }
        if (shared.lo(a) == box.lo(a))
        {
          box.e[2 * a] = shared.hi(a) + 1;
          cut = true;
        }
        else if (shared.hi(a) == box.hi(a))
        {
          box.e[2 * a + 1] = shared.lo(a) - 1;
          cut = true;
        }
      }
    }
  }
  for (int q = 0; q < r; ++q)
  {
    if (!box.intersect(pieces[static_cast<std::size_t>(q)]).empty())
    {
      return false;
    }
  }
  return true;
}

} // namespace

int vtkForestStream::PlanesFor(const sparsevr::Extent& whole, double bytesPerVoxel, double bytes)
{
  const double plane = static_cast<double>(whole.dim(0)) * static_cast<double>(whole.dim(1)) * std::max(1.0, bytesPerVoxel);
  return static_cast<int>(std::max(1.0, std::min(static_cast<double>(whole.dim(2)), std::floor(bytes / plane))));
}

double vtkForestStream::DeliveredBytesPerVoxel(vtkImageData* features)
{
  double bytes = 0.0;
  vtkPointData* pd = features ? features->GetPointData() : nullptr;
  for (int a = 0; pd && a < pd->GetNumberOfArrays(); ++a)
  {
    if (vtkAbstractArray* array = pd->GetAbstractArray(a))
    {
      bytes += static_cast<double>(array->GetDataTypeSize()) * static_cast<double>(array->GetNumberOfComponents());
    }
  }
  return bytes;
}

double vtkForestStream::OutputBytes(std::size_t voxels, std::size_t classes, bool bytes)
{
  return static_cast<double>(voxels) * vtkForestHelpers::ClassificationBytesPerVoxel(classes, bytes);
}

vtkForestStream::Budget vtkForestStream::WithPrecision(
  Budget budget, int precision, const sparsevr::Extent& whole, const sparsevr::Extent& target, std::size_t classes)
{
  budget.bytes = false;
  const bool floatFits = MemoryRefusal(budget, whole, target, classes, classes).empty();
  budget.bytes = vtkForestHelpers::UsesBytes(precision, floatFits);
  return budget;
}

int vtkForestStream::AutomaticPlanes(
  const Budget& budget, const sparsevr::Extent& whole, const sparsevr::Extent& target, std::size_t classes)
{
  const double rest = budget.available - OutputBytes(target.count(), classes, budget.bytes) - budget.codes;
  return PlanesFor(whole, budget.featureBytesPerVoxel, std::min(budget.available / 4.0, rest / 3.0));
}

std::string vtkForestStream::MemoryRefusal(const Budget& budget, const sparsevr::Extent& whole,
  const sparsevr::Extent& target, std::size_t classes, std::size_t fitClasses)
{
  const double outputs = OutputBytes(target.count(), classes, budget.bytes);
  const double plane = static_cast<double>(whole.dim(0)) * static_cast<double>(whole.dim(1)) * budget.featureBytesPerVoxel;
  if (outputs + plane <= budget.available)
  {
    return std::string();
  }
  const double perPlane = OutputBytes(
    static_cast<std::size_t>(target.dim(0)) * static_cast<std::size_t>(target.dim(1)), fitClasses, budget.bytes);
  const long long fit = static_cast<long long>(std::floor((budget.available - plane) / perPlane));
  std::ostringstream msg;
  msg << "The Forest Classifier needs " << (classes == fitClasses ? "about " : "at least ")
      << sparsevr::formatBytes(outputs + plane) << " for this " << target.dim(0) << "x" << target.dim(1) << "x"
      << target.dim(2) << " extent (" << sparsevr::formatBytes(outputs) << " for its classification arrays"
      << (budget.bytes ? " in 8 bits" : "") << ", for "
      << classes << " classes" << (classes == fitClasses ? "" : ", the fewest") << ", and "
      << sparsevr::formatBytes(plane) << " for one z plane of the features beside them, the least it can stream) but "
      << "only " << sparsevr::formatBytes(budget.available) << " is available. Free memory (close other pipelines, or "
      << "delete a previous classification of this volume), or classify a part with Extract Subset: "
      << (fit >= 1 ? "at most " + std::to_string(fit) + " z planes of this extent fit" +
              (classes == fitClasses ? "." : " for up to " + std::to_string(fitClasses) + " classes.")
                   : "fewer voxels in x and y, since not even one z plane fits.");
  return msg.str();
}

void vtkForestStream::Start(const sparsevr::Extent& target, const sparsevr::Extent& whole, int planes,
  const sparsevr::Extent& held, double codesBudget, const Budget* automatic, const std::vector<sparsevr::Extent>& pieces,
  int rank)
{
  this->Automatic = automatic != nullptr;
  this->AutomaticBudget = automatic ? *automatic : Budget();
  this->CodesBudget = codesBudget;
  this->Target = target;
  this->Whole = whole;
  this->Planes = std::max(1, planes);
  this->Held = held.intersect(whole);
  this->TrainSlabs.clear();
  // (N ranks) the boxes each rank owns when they all are boxes, else every rank's whole piece
  this->Pieces = pieces;
  this->StreamedBoxes = pieces;
  for (int r = 0; r < static_cast<int>(pieces.size()); ++r)
  {
    if (!ownedBox(pieces, r, this->StreamedBoxes[static_cast<std::size_t>(r)]))
    {
      this->StreamedBoxes = pieces;
      break;
    }
  }
  this->Streamed = pieces.empty() ? target : this->StreamedBoxes[static_cast<std::size_t>(rank)];
  this->SharedCodes.assign(pieces.size(), {});
  this->PredictSlabs = this->Streamed.empty() ? std::vector<sparsevr::Extent>() : slabsOf(this->Streamed, this->Planes);
  this->Next = 0;
  this->LastAsked = sparsevr::Extent();
  this->PhaseSteps = this->PhaseStepsTaken = 0;
  this->StepsDone = 0.0;
  this->Step = Steps::Plan;
  this->Reuse = std::make_unique<sparsevr::HugePageReuse>();
  this->FromKeptCodes = false;
  this->ComputedSlabs = 0;
  this->Recomputed[0] = this->Recomputed[1] = this->Recomputed[2] = 0;
}

sparsevr::Extent vtkForestStream::InputExtent() const
{
  switch (this->Step)
  {
    case Steps::Plan:
      // what the input holds already (nothing is computed for it), else the first slab to predict
      // (on N ranks a rank with an empty piece asks for nothing). A forest's first stream on one
      // process (no training sample yet) reads every slab for training before it predicts, and
      // the slab to predict is then computed again: it asks for that slab's first voxel, whose
      // arrays give the names and bytes per voxel the plan needs (a fresh 512^3 slice computed
      // the slice with its 120 planes of halo, a quarter of the volume, for the plan alone)
      if (!this->Held.empty())
      {
        return this->Held;
      }
      if (this->PredictSlabs.empty())
      {
        return this->Streamed;
      }
      if (!this->Sample && this->Pieces.empty())
      {
        const sparsevr::Extent& first = this->PredictSlabs.front();
        return sparsevr::Extent(first.lo(0), first.lo(0), first.lo(1), first.lo(1), first.lo(2), first.lo(2));
      }
      return this->PredictSlabs.front();
    case Steps::Train:
      return this->Next < this->TrainSlabs.size() ? this->TrainSlabs[this->Next] : this->LastAsked;
    case Steps::Predict:
      return this->Next < this->PredictSlabs.size() ? this->PredictSlabs[this->Next] : this->LastAsked;
    default:
      return this->Target;
  }
}

void vtkForestStream::Stop()
{
  this->Step = Steps::Idle;
  this->SharedCodes.clear();
  this->Out = vtkForestHelpers::Prediction();
  this->Reuse.reset();
}

void vtkForestStream::Release()
{
  this->Stop();
  this->Sample.reset();
  this->Model.reset();
  this->ModelKey.clear();
  this->Kept = Codes();
}

bool vtkForestStream::Codes::holds(const sparsevr::Extent& slab) const
{
  if (this->codes.empty() || slab.dim(0) != this->box.dim(0) || slab.dim(1) != this->box.dim(1) ||
    !this->box.contains(slab))
  {
    return false;
  }
  for (int k = slab.lo(2); k <= slab.hi(2); ++k)
  {
    if (!this->planeCoded[static_cast<std::size_t>(k - this->box.lo(2))])
    {
      return false;
    }
  }
  return true;
}

bool vtkForestStream::KeptCodesValid(std::uint64_t featuresKey) const
{
  return this->Kept.complete() && this->Kept.features == featuresKey && this->Kept.names == this->FeatureNames &&
    this->Kept.box == this->CodesBox();
}

void vtkForestStream::KeepCodesFor(const sparsevr::forest::FeatureQuantiser& quantiser, std::uint64_t featuresKey)
{
  if (this->Kept.features != featuresKey || this->Kept.names != this->FeatureNames || this->Kept.edges != quantiser.edges ||
    this->Kept.box != this->CodesBox())
  {
    this->Kept = Codes();
    this->Kept.features = featuresKey;
    this->Kept.names = this->FeatureNames;
    this->Kept.edges = quantiser.edges;
    this->Kept.box = this->CodesBox();
  }
  if (!this->Kept.codes.empty())
  {
    return;
  }
  // a quarter of the features' floats, kept when the budget holds them
  const double bytes = static_cast<double>(this->Kept.box.count()) * static_cast<double>(this->FeatureNames.size());
  const double budget =
    this->CodesBudget < 0.0 ? static_cast<double>(sparsevr::availableMemoryBytes()) / 3.0 : this->CodesBudget;
  if (bytes > 0.0 && bytes <= budget)
  {
    this->Kept.codes.resize(static_cast<std::size_t>(bytes));
    this->Kept.planeCoded.assign(static_cast<std::size_t>(this->Kept.box.dim(2)), 0);
    this->Kept.planesCoded = 0;
  }
}

void vtkForestStream::PlanSample(std::uint64_t featuresKey, bool probes)
{
  // the training sample: bad seeds are refused here, before any slab is computed; probes only
  // for an automatic forest size (a fixed size does not read them), so that another stroke then
  // needs only the slabs of its own voxels
  auto sample = std::make_unique<sparsevr::forest::TrainingSample>(this->SeedLabels.data(), this->Whole,
    this->FeatureNames, sparsevr::forest::QuantiserSampleSize, probes ? sparsevr::forest::MaxProbes : 0);
  if (this->Sample && this->SampleFeatures == featuresKey)
  {
    sample->carryOver(*this->Sample);
  }
  this->Sample = std::move(sample);
  this->SampleFeatures = featuresKey;
}

bool vtkForestStream::Plan(vtkForestClassifier* self, vtkImageData* features, vtkInformation* featuresInfo,
  vtkImageData* seeds, vtkInformation* seedsInfo, std::uint64_t featuresKey, std::string& error, bool seedsRead)
{
  if (!features || !seeds)
  {
    error = !features ? "The Forest Classifier needs image data (vtkImageData) with feature arrays as Input."
                      : "The Forest Classifier needs a seed dataset as its Seeds input (e.g. Scribble or Seeds From "
                        "Labels on the same grid).";
    return false;
  }
  if (!vtkForestHelpers::CheckSeedsGrid(featuresInfo, features, seedsInfo, seeds, error))
  {
    return false;
  }
  if (!seedsRead && sparsevr::Extent::fromArray(seeds->GetExtent()) != this->Whole)
  {
    error = "The Seeds dataset does not hold the whole volume; the streamed Forest Classifier needs every seed.";
    return false;
  }
  if (!seedsRead)
  {
    vtkDataArray* seedArray = vtkSparseVRDataUtilities::GetNamedPointArray(
      seeds, self->GetSeedArray(), "SeedArray", vtkSparseVRDataUtilities::ArrayRole::Labels, error);
    if (!seedArray)
    {
      error = "The Seeds input: " + error;
      return false;
    }
    if (!vtkSparseVRDataUtilities::ExtractLabels(seedArray, "The seed array", this->SeedLabels, error))
    {
      return false;
    }
  }
  if (!seedsRead)
  {
    this->FeatureNames = FeatureNamesOf(self, features);
    this->GivenClassNames = vtkSparseVRDataUtilities::GetLabelNames(seeds->GetFieldData());
    if (this->GivenClassNames.empty())
    {
      this->GivenClassNames = vtkSparseVRDataUtilities::GetLabelNames(features->GetFieldData());
    }
  }
  if (this->FeatureNames.empty())
  {
    error = vtkForestHelpers::NoFeaturesError(features);
    return false;
  }
  const std::vector<std::string>& given = this->GivenClassNames;

  // the kept codes of every plane when there are (the features unchanged): the whole-volume
  // path's training, from codes
  if (!self->GetKeepStreamedCodes())
  {
    this->Kept = Codes();
  }
  sparsevr::forest::SeedSet kept;
  if (this->KeptCodesValid(featuresKey))
  {
    this->FromKeptCodes = true;
    kept = sparsevr::forest::seedVoxels(
      this->SeedLabels.data(), this->Whole.count(), static_cast<int>(this->FeatureNames.size()));
  }
  else
  {
    this->PlanSample(featuresKey, self->GetNumberOfTrees() <= 0);
  }
  const sparsevr::forest::SeedSet& seedSet = this->FromKeptCodes ? kept : this->Sample->seedVoxels();
  this->ClassNames = vtkForestHelpers::CompleteClassNames(given, seedSet.numberOfClasses);
  self->WarnNotice(sparsevr::renamedClassesNotice(given, this->ClassNames));
  self->WarnNotice(vtkForestHelpers::SeedWarnings(seedSet, this->ClassNames));
  if (this->Automatic)
  {
    // the slabs were sized for up to 8 classes before the seeds were read; nothing is predicted
    // yet, so they are sized again for the seeds' classes (thicker slabs read fewer halo planes),
    // and a request that fits for 2 classes but not for these is refused before any allocation.
    // The bytes per voxel too are those of the slab delivered, not the producer's estimate: the
    // bank passes on its input's arrays, whose count no information key gives (Hierarchical CSC
    // Features before the bank: 72 more floats per voxel by default)
    const double measured = DeliveredBytesPerVoxel(features) + static_cast<double>(this->FeatureNames.size());
    // the memory available now, with the slab the features input holds counted as free: the next
    // slab replaces it, and the thirds of the plan already allow for two slabs in flight (without
    // it the first slab of a 1024x1024x256 stream, 2.8 GiB, made the slabs 12 planes, not 17).
    // Kept codes of these features are in use already (not counted again); those of other
    // features are freed when this stream keeps its own
    const bool codesHeld = !this->Kept.codes.empty() && this->Kept.features == featuresKey && this->Kept.names == this->FeatureNames;
    const std::size_t staleCodes = !this->Kept.codes.empty() && !codesHeld ? this->Kept.codes.size() : 0;
    this->AutomaticBudget.available = static_cast<double>(
      sparsevr::availableMemoryBytes(static_cast<std::size_t>(features->GetActualMemorySize()) * 1024 + staleCodes));
    const double codes = static_cast<double>(this->Whole.count()) * static_cast<double>(this->FeatureNames.size());
    const bool keep = self->GetKeepStreamedCodes() && (codesHeld || codes <= this->AutomaticBudget.available / 3.0);
    const std::size_t L = this->ClassNames.size();
    const int precision = self->GetProbabilityPrecision();
    this->AutomaticBudget.featureBytesPerVoxel = measured;
    this->AutomaticBudget.codes = keep && !codesHeld ? codes : 0.0;
    this->AutomaticBudget.wholeBytes = static_cast<double>(this->Whole.count()) * measured +
      OutputBytes(this->Whole.count(), L, vtkForestHelpers::UsesBytes(precision, true));
    this->CodesBudget = keep ? codes : 0.0;
    // the precision for the seeds' classes: Automatic keeps float when its arrays and one plane fit
    this->AutomaticBudget = WithPrecision(this->AutomaticBudget, precision, this->Whole, this->Target, L);
    error = MemoryRefusal(this->AutomaticBudget, this->Whole, this->Target, L, L);
    if (!error.empty())
    {
      return false;
    }
    this->Planes = std::max(1, AutomaticPlanes(this->AutomaticBudget, this->Whole, this->Target, L));
    this->PredictSlabs = slabsOf(this->Target, this->Planes);
    if (this->AutomaticBudget.bytes && precision == vtkForestHelpers::AutomaticPrecision)
    {
      const double plane =
        static_cast<double>(this->Whole.dim(0)) * static_cast<double>(this->Whole.dim(1)) * measured;
      self->WarnNotice(vtkForestHelpers::BytePrecisionNotice("The Forest Classifier", this->Target.count(), L,
        "the float ones and one z plane of features would need " +
          sparsevr::formatBytes(OutputBytes(this->Target.count(), L, false) + plane) + " but " +
          sparsevr::formatBytes(this->AutomaticBudget.available) + " is available; in 8 bits the slabs are " +
          std::to_string(this->Planes) + (this->Planes == 1 ? " plane" : " planes") + " thick"));
    }
    // in float, what 8 bits would buy: thicker slabs (fewer halo planes computed)
    Budget inBytes = this->AutomaticBudget;
    inBytes.bytes = true;
    const int bytePlanes = this->AutomaticBudget.bytes ? this->Planes : AutomaticPlanes(inBytes, this->Whole, this->Target, L);
    std::ostringstream notice;
    notice << "The whole volume's features, their codes and the classification need about "
           << sparsevr::formatBytes(this->AutomaticBudget.wholeBytes) << " but "
           << sparsevr::formatBytes(this->AutomaticBudget.available)
           << " is available: the Forest Classifier streams them in z-slabs of " << this->Planes << " planes ("
           << (this->Whole.dim(2) + this->Planes - 1) / this->Planes << " slabs, chosen by StreamVoxels 0 for "
           << L << " classes and " << measured << " bytes per voxel of arrays and codes, with "
           << sparsevr::formatBytes(OutputBytes(this->Target.count(), L, this->AutomaticBudget.bytes))
           << " of classification arrays in " << (this->AutomaticBudget.bytes ? "8 bits" : "float")
           << (bytePlanes > this->Planes ? "; in 8 bits (ProbabilityPrecision 8-bit) the slabs would be " +
                   std::to_string(bytePlanes) + " planes"
                                         : std::string())
           << "; -1 reads the whole volume at once)"
           << (keep ? ", and keeps their 8-bit codes (" + sparsevr::formatBytes(codes) +
                    ") for the next strokes."
                  : ".");
    self->WarnNotice(notice.str());
  }

  std::ostringstream key;
  key << featuresKey << " " << vtkForestHelpers::HashSeeds(seedSet) << " " << vtkForestHelpers::DescribeParameters(vtkForestHelpers::ParametersOf(self));
  for (const auto& n : this->FeatureNames)
  {
    key << " " << n;
  }
  const bool trained = this->Model && this->ModelKey == key.str();
  this->ModelKey = key.str();
  if (trained)
  {
    this->Model->classNames = this->ClassNames;
    this->SeedLabels.clear();
    this->FromKeptCodes = false;
    return true;
  }
  this->Model.reset();
  if (this->FromKeptCodes)
  {
    return true; // Train() reads the seeds' codes from the kept codes
  }
  for (const sparsevr::Extent& slab : slabsOf(this->Whole, this->Planes))
  {
    if (this->Sample->wants(slab))
    {
      this->TrainSlabs.push_back(slab);
    }
  }
  // the slabs under the requested extent last: the last one read for training is then predicted
  // from the features the input holds (a slice through Extract Subset computed its slab twice,
  // 9 slab computations for 7 slabs at 512^3)
  std::stable_partition(this->TrainSlabs.begin(), this->TrainSlabs.end(),
    [this](const sparsevr::Extent& slab) { return slab.intersect(this->Target).empty(); });
  this->SeedLabels.clear();
  return true;
}

void vtkForestStream::Train(vtkForestClassifier* self)
{
  auto start = std::chrono::steady_clock::now();
  sparsevr::forest::FeatureQuantiser quantiser;
  sparsevr::forest::SeedSet seeds;
  const std::size_t probes = self->GetNumberOfTrees() <= 0 ? sparsevr::forest::MaxProbes : 0;
  if (this->FromKeptCodes)
  {
    quantiser.names = this->FeatureNames;
    quantiser.edges = this->Kept.edges;
    seeds = sparsevr::forest::gatherSeeds(this->Kept.codes.data(), this->Kept.box.count(),
      static_cast<int>(this->FeatureNames.size()), this->SeedLabels.data(), probes);
    this->SeedLabels.clear();
  }
  else
  {
    quantiser = this->Sample->quantiser();
    seeds = this->Sample->seeds(quantiser);
    if (self->GetKeepStreamedCodes())
    {
      this->KeepCodesFor(quantiser, this->SampleFeatures);
    }
    else
    {
      this->Kept = Codes();
    }
  }
  this->QuantiseSeconds = secondsSince(start);
  start = std::chrono::steady_clock::now();
  auto model = std::make_shared<sparsevr::forest::ForestModel>(
    sparsevr::forest::train(quantiser, seeds, vtkForestHelpers::ParametersOf(self), this->ClassNames));
  this->TrainSeconds = secondsSince(start);
  this->Model = model;
  this->Recomputed[0] = this->FromKeptCodes ? 0 : 1;
  this->Recomputed[1] = 1;
  self->WarnNotice(vtkForestHelpers::DegenerateForestNotice(*model, self, this->FeatureNames.size()));
}

void vtkForestStream::Predict(vtkImageData* features, const sparsevr::Extent& slab)
{
  const auto start = std::chrono::steady_clock::now();
  vtkForestHelpers::Features in;
  std::string error;
  if (!vtkForestHelpers::CollectFeatures(features, this->FeatureNames, in, error))
  {
    throw sparsevr::InputError(error);
  }
  const sparsevr::Extent data = sparsevr::Extent::fromArray(features->GetExtent());
  const std::size_t F = this->FeatureNames.size();
  const sparsevr::forest::FeatureQuantiser& q = this->Model->quantiser;
  // whole planes go to the kept codes (when kept), anything else to a buffer of its own
  const bool keep = !this->Kept.codes.empty() && this->Kept.edges == q.edges && this->Kept.box.contains(slab) &&
    slab.dim(0) == this->Kept.box.dim(0) && slab.dim(1) == this->Kept.box.dim(1);
  std::vector<std::uint8_t> buffer;
  std::uint8_t* codes = nullptr;
  if (keep)
  {
    codes = this->Kept.at(slab.lo(0), slab.lo(1), slab.lo(2), F);
  }
  else
  {
    buffer.resize(slab.count() * F);
    codes = buffer.data();
  }
  encodeBox(q, in, data, slab, codes);
  if (keep)
  {
    for (int k = slab.lo(2); k <= slab.hi(2); ++k)
    {
      std::uint8_t& coded = this->Kept.planeCoded[static_cast<std::size_t>(k - this->Kept.box.lo(2))];
      this->Kept.planesCoded += coded ? 0 : 1;
      coded = 1;
    }
  }
  this->PredictSeconds += secondsSince(start);
  this->PredictSlab(codes, slab);
}

void vtkForestStream::PredictSlab(const std::uint8_t* codes, const sparsevr::Extent& slab)
{
  const std::size_t F = this->FeatureNames.size();
  for (std::size_t r = 0; r < this->SharedCodes.size(); ++r)
  {
    // (N ranks) the voxels of this slab that another rank's piece holds but does not stream
    const sparsevr::Extent part = this->Pieces[r].intersect(slab);
    if (!part.empty() && !this->StreamedBoxes[r].contains(part))
    {
      this->SharedCodes[r].emplace_back(part, vtkForestHelpers::CodesOf(codes, slab, part, F));
    }
  }
  this->PredictCodes(codes, slab);
}

void vtkForestStream::PredictCodes(const std::uint8_t* codes, const sparsevr::Extent& box)
{
  // in runs as long as the box is contiguous in Target: one call for slabs as wide as Target,
  // else one per plane or row (a rank's owned box inside its piece)
  const auto start = std::chrono::steady_clock::now();
  const std::size_t F = this->FeatureNames.size();
  const bool rows = box.dim(0) != this->Target.dim(0);
  const bool planes = !rows && box.dim(1) != this->Target.dim(1);
  const std::size_t run = rows ? static_cast<std::size_t>(box.dim(0))
    : planes ? static_cast<std::size_t>(box.dim(0)) * static_cast<std::size_t>(box.dim(1))
             : box.count();
  for (std::size_t o = 0; o < box.count(); o += run)
  {
    const std::size_t row = o / static_cast<std::size_t>(box.dim(0));
    const int j = box.lo(1) + static_cast<int>(row % static_cast<std::size_t>(box.dim(1)));
    const int k = box.lo(2) + static_cast<int>(row / static_cast<std::size_t>(box.dim(1)));
    sparsevr::forest::predict(*this->Model, codes + o * F, run, this->Out.Output(this->Target.index(box.lo(0), j, k)));
  }
  this->PredictSeconds += secondsSince(start);
  this->Recomputed[2] = 1;
}

std::string vtkForestStream::ExchangeSharedCodes(sparsevr::Communicator& comm)
{
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::pair<sparsevr::Extent, std::vector<std::uint8_t>>> received;
  const int tag = 7301;
  sparsevr::exchangeWithEveryRank(
    comm,
    [&](int other) {
      sparsevr::ByteWriter out;
      out.put(static_cast<std::uint64_t>(this->SharedCodes[static_cast<std::size_t>(other)].size()));
      for (const auto& part : this->SharedCodes[static_cast<std::size_t>(other)])
      {
        out.put(part.first).putVector(part.second);
      }
      const std::string bytes = out.take();
      const std::uint64_t size = bytes.size();
      comm.send(&size, sizeof(size), other, tag);
      comm.send(bytes.data(), bytes.size(), other, tag + 1);
    },
    [&](int other) {
      std::uint64_t size = 0;
      comm.receive(&size, sizeof(size), other, tag);
      std::string bytes(static_cast<std::size_t>(size), '\0');
      comm.receive(&bytes[0], bytes.size(), other, tag + 1);
      sparsevr::ByteReader in(bytes);
      for (std::uint64_t n = in.get<std::uint64_t>(); n > 0; --n)
      {
        const sparsevr::Extent part = in.get<sparsevr::Extent>();
        received.emplace_back(part, in.getVector<std::uint8_t>());
      }
    });
  this->SharedCodes.assign(this->SharedCodes.size(), {});
  std::size_t predicted = this->Streamed.count();
  for (const auto& part : received)
  {
    this->PredictCodes(part.second.data(), part.first);
    predicted += part.first.count();
  }
  this->PredictSeconds += secondsSince(start);
  if (predicted != this->Target.count())
  {
    return "The Forest Classifier predicted " + std::to_string(predicted) + " voxels of this rank's piece of " +
      std::to_string(this->Target.count()) + ": its streamed box and the shared voxels other ranks sent do not tile "
      "it; the stream stops.";
  }
  return std::string();
}

void vtkForestStream::Finish(vtkImageData* geometry, vtkImageData* seeds, vtkImageData* output)
{
  this->Out.CacheRanges();
  this->Out.seconds = this->PredictSeconds;
  vtkForestHelpers::InitializeOnGrid(output, geometry, this->Target);
  this->Out.Attach(output);
  vtkForestHelpers::AddClassificationFieldData(output->GetFieldData(), *this->Model, seeds->GetFieldData(),
    this->QuantiseSeconds, this->TrainSeconds, this->PredictSeconds, this->Recomputed);
  vtkForestHelpers::AddValue(output->GetFieldData(), "StreamedSlabs", static_cast<double>(this->TrainSlabs.size() + this->PredictSlabs.size()));
  vtkForestHelpers::AddValue(output->GetFieldData(), "TrainedSlabs", static_cast<double>(this->TrainSlabs.size()));
  vtkForestHelpers::AddValue(output->GetFieldData(), "ComputedSlabs", static_cast<double>(this->ComputedSlabs));
  vtkForestHelpers::AddValue(output->GetFieldData(), "KeptCodePlanes", static_cast<double>(this->Kept.planesCoded));
  this->Out = vtkForestHelpers::Prediction();
  this->Step = Steps::Idle;
  this->Reuse.reset();
}

bool vtkForestStream::Execute(vtkForestClassifier* self, vtkImageData* features, vtkInformation* featuresInfo,
  vtkImageData* seeds, vtkInformation* seedsInfo, vtkImageData* output, vtkInformation* outputInfo,
  std::uint64_t featuresKey, std::string& error)
{
  const double total = 1.0 + static_cast<double>(this->PredictSlabs.size()) + static_cast<double>(this->TrainSlabs.size());
  // the features input computed what this step asked (the plan step asks for what it holds)
  const sparsevr::Extent asked = this->InputExtent();
  error = missingSlabError(features, asked);
  if (!error.empty())
  {
    this->Stop();
    return false;
  }
  this->ComputedSlabs += this->Step != Steps::Plan || this->Held.empty() ? 1 : 0;
  if (this->Step == Steps::Plan)
  {
    this->PredictSeconds = 0.0;
    // the previous classification's arrays go first, before the plan measures the memory: this
    // output's reference and the copy ParaView's post filter holds (a re-classified
    // 1024x1024x256 volume had 6 GB of them counted as taken, and was planned in 3-plane slabs)
    output->GetPointData()->Initialize();
    vtkSparseVRDataUtilities::ReleasePostFilterCopies(outputInfo);
    if (!this->Plan(self, features, featuresInfo, seeds, seedsInfo, featuresKey, error))
    {
      this->Stop();
      return false;
    }
    // an automatic plan chose the precision already (for its budget); a stream of given slabs
    // chooses it here
    const int precision = !this->Automatic      ? self->GetProbabilityPrecision()
      : this->AutomaticBudget.bytes ? vtkForestHelpers::BytePrecision
                                    : vtkForestHelpers::FloatPrecision;
    std::string notice;
    const bool bytes = vtkForestHelpers::RequireClassificationMemory(precision, "The Forest Classifier",
      this->Target.count(), this->ClassNames.size(), 0,
      "the classification arrays of " + std::to_string(this->Target.count()) + " voxels",
      "Ask for less of the volume (Extract Subset) or free memory.", notice);
    self->WarnNotice(notice);
    this->Out.Allocate(this->Target.count(), this->ClassNames, bytes);
    this->OutBytes = bytes;
    this->Step = Steps::Train;
    this->Next = 0;
  }
  // every slab the features input holds now, then ask for the next
  const sparsevr::Extent data = features ? sparsevr::Extent::fromArray(features->GetExtent()) : sparsevr::Extent();
  bool added = false;
  while (true)
  {
    self->CheckStreamAbort(this->StepsDone / total);
    if (this->Step == Steps::Train)
    {
      if (!added && !data.empty() && this->Sample && !this->FromKeptCodes)
      {
        // whatever this data holds of the sample (the plan step's data included); an error is
        // thrown (the caller stops the stream)
        this->AddToSample(features);
        added = true;
      }
      while (this->Next < this->TrainSlabs.size() && !this->Sample->wants(this->TrainSlabs[this->Next]))
      {
        ++this->Next;
        this->StepsDone += 1.0;
      }
      if (this->Next < this->TrainSlabs.size())
      {
        return true; // ask for that slab
      }
      if (!this->Model)
      {
        this->Train(self);
      }
      this->Step = Steps::Predict;
      this->Next = 0;
      this->TrainSlabs.shrink_to_fit();
      // the slabs the input holds now first: the last slab read for training is predicted
      // before any other is asked for, instead of computed again at the end of the pass
      std::stable_partition(this->PredictSlabs.begin(), this->PredictSlabs.end(),
        [&data](const sparsevr::Extent& slab) { return data.contains(slab); });
    }
    if (this->Step == Steps::Predict)
    {
      if (this->Next >= this->PredictSlabs.size())
      {
        this->Finish(features, seeds, output);
        return false;
      }
      const sparsevr::Extent& slab = this->PredictSlabs[this->Next];
      if (this->Kept.holds(slab) && this->Kept.edges == this->Model->quantiser.edges)
      {
        this->PredictSlab(this->Kept.at(slab.lo(0), slab.lo(1), slab.lo(2), this->FeatureNames.size()), slab);
      }
      else if (!data.contains(slab))
      {
        return true; // ask for it
      }
      else
      {
        this->Predict(features, slab);
      }
      ++this->Next;
      this->StepsDone += 1.0;
    }
  }
}

bool vtkForestStream::HoldsCompleteCodes(std::uint64_t featuresKey) const
{
  return this->Pieces.empty() && this->Kept.complete() && this->Kept.features == featuresKey &&
    this->Kept.box == this->Whole;
}

bool vtkForestStream::Preview(vtkForestClassifier* self, vtkImageData* features, vtkInformation* featuresInfo,
  vtkImageData* seeds, vtkInformation* seedsInfo, const sparsevr::Extent& whole, int stride,
  std::uint64_t featuresKey, vtkImageData* preview, std::string& error)
{
  if (this->Running() || !features || !self->GetKeepStreamedCodes() || whole != this->Whole ||
    !this->HoldsCompleteCodes(featuresKey) ||
    FeatureNamesOf(self, features) != this->Kept.names)
  {
    return false;
  }
  // the plan and training steps of a stream of the whole volume, which read no slab when the kept
  // codes hold every plane (Plan: FromKeptCodes), so that the forest is the next stream's
  this->Start(whole, whole, whole.dim(2), sparsevr::Extent(), this->CodesBudget);
  if (!this->Plan(self, features, featuresInfo, seeds, seedsInfo, featuresKey, error))
  {
    this->Stop();
    return false;
  }
  if (!this->Model)
  {
    this->Train(self);
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::uint8_t> codes =
    sparsevr::forest::stridedCodes(this->Kept.codes.data(), this->Kept.box, stride, this->FeatureNames.size());
  const sparsevr::Extent coarse = sparsevr::forest::stridedExtent(whole, stride);
  // the arrays in the precision of the stream that coded the volume, so that they are the full
  // output's values at the strided voxels
  const bool bytes = self->GetProbabilityPrecision() == vtkForestHelpers::AutomaticPrecision
    ? this->OutBytes
    : self->GetProbabilityPrecision() == vtkForestHelpers::BytePrecision;
  vtkForestHelpers::Prediction prediction;
  vtkSparseVRKernelProgress progress(self);
  sparsevr::forest::predict(*this->Model, codes.data(), coarse.count(),
    prediction.Allocate(coarse.count(), this->ClassNames, bytes), sparsevr::ProgressRange(&progress));
  prediction.CacheRanges();
  this->Recomputed[2] = 1;
  vtkForestHelpers::InitializeOnGrid(preview, features, coarse, stride);
  prediction.Attach(preview);
  vtkForestHelpers::AddClassificationFieldData(preview->GetFieldData(), *this->Model, seeds->GetFieldData(),
    this->QuantiseSeconds, this->TrainSeconds, secondsSince(start), this->Recomputed);
  this->Stop();
  return true;
}

std::vector<std::string> vtkForestStream::FeatureNamesOf(vtkForestClassifier* self, vtkImageData* features)
{
  std::vector<std::string> names;
  for (int f = 0; f < self->GetNumberOfFeatureArrays(); ++f)
  {
    names.emplace_back(self->GetFeatureArray(f));
  }
  if (names.empty())
  {
    names = vtkForestHelpers::MarkedFeatureNames(features);
  }
  // one column order (by name), as the whole-volume path: the trees are the same
  std::sort(names.begin(), names.end());
  return names;
}

std::string vtkForestStream::GatherSeeds(vtkForestClassifier* self, vtkImageData* seeds, sparsevr::Communicator& comm)
{
  // each rank's seeds (the piece its Seeds input gives, or the whole volume), as (voxel of the
  // whole volume, label) pairs of the seeded voxels only: strokes are sparse
  std::string error;
  std::vector<std::uint64_t> voxels;
  std::vector<int> labels;
  const sparsevr::Extent extent = seeds ? sparsevr::Extent::fromArray(seeds->GetExtent()) : sparsevr::Extent();
  if (!seeds)
  {
    error = "The Forest Classifier needs a seed dataset as its Seeds input (e.g. Scribble or Seeds From Labels on the "
            "same grid).";
  }
  else if (seeds->GetNumberOfPoints() > 0)
  {
    vtkDataArray* seedArray = vtkSparseVRDataUtilities::GetNamedPointArray(
      seeds, self->GetSeedArray(), "SeedArray", vtkSparseVRDataUtilities::ArrayRole::Labels, error);
    std::vector<int> piece;
    if (!seedArray)
    {
      error = "The Seeds input: " + error;
    }
    else if (!this->Whole.contains(extent))
    {
      error = "The Seeds piece (extent " + std::to_string(extent.lo(2)) + ".." + std::to_string(extent.hi(2)) +
        " in z) is not inside the features' whole extent: make the seeds from the same volume.";
    }
    else if (vtkSparseVRDataUtilities::ExtractLabels(seedArray, "The seed array", piece, error))
    {
      std::size_t o = 0;
      for (int k = extent.lo(2); k <= extent.hi(2); ++k)
        for (int j = extent.lo(1); j <= extent.hi(1); ++j)
          for (int i = extent.lo(0); i <= extent.hi(0); ++i, ++o)
          {
            if (piece[o] != 0)
            {
              voxels.push_back(this->Whole.index(i, j, k));
              labels.push_back(piece[o]);
            }
          }
    }
  }
  sparsevr::ByteWriter out;
  out.putVector(voxels).putVector(labels);
  const std::vector<std::string> parts = comm.allGather(out.take());
  this->SeedLabels.assign(this->Whole.count(), 0);
  for (const std::string& part : parts)
  {
    sparsevr::ByteReader in(part);
    const std::vector<std::uint64_t> v = in.getVector<std::uint64_t>();
    const std::vector<int> l = in.getVector<int>();
    for (std::size_t s = 0; s < v.size(); ++s)
    {
      this->SeedLabels[static_cast<std::size_t>(v[s])] = l[s];
    }
  }
  return error;
}

void vtkForestStream::AddToSample(vtkImageData* features)
{
  vtkForestHelpers::Features columns;
  std::string error;
  if (!vtkForestHelpers::CollectFeatures(features, this->FeatureNames, columns, error))
  {
    throw sparsevr::InputError(error);
  }
  this->Sample->add(columns.columns, sparsevr::Extent::fromArray(features->GetExtent()));
}

std::string vtkForestStream::PlanSlabsRanks(vtkImageData* features, sparsevr::Communicator& comm)
{
  // trained already on every rank (the same features, seeds and parameters), or trained anew
  // from the slabs of each rank's own piece that its sample still needs (each rank's sample
  // holds the values its piece gave earlier streams; rank 0's also those it gathered)
  if (!comm.allTrue(this->Model != nullptr))
  {
    this->Model.reset();
  }
  this->TrainSlabs.clear();
  const std::string error = localError([&]() {
    if (!this->Model && this->Sample && !this->FromKeptCodes)
    {
      if (features && features->GetNumberOfPoints() > 0)
      {
        this->AddToSample(features); // (the plan step's slab)
      }
      for (const sparsevr::Extent& slab : this->PredictSlabs)
      {
        if (this->Sample->wants(slab))
        {
          this->TrainSlabs.push_back(slab);
        }
      }
    }
  });
  this->PhaseSteps = static_cast<std::size_t>(comm.allReduceMax(static_cast<double>(this->TrainSlabs.size())));
  this->PhaseStepsTaken = 0;
  return error;
}

std::string vtkForestStream::StartPredictingRanks(vtkImageData* features, sparsevr::Communicator& comm)
{
  this->Step = Steps::Predict;
  this->Next = 0;
  // the slabs of the kept codes and the slab this rank holds now (the last one read for
  // training, or the plan step's) first: predicted in this step, not computed again at the end
  const sparsevr::Extent data = features && features->GetNumberOfPoints() > 0
    ? sparsevr::Extent::fromArray(features->GetExtent())
    : sparsevr::Extent();
  const bool codes = !this->Kept.codes.empty() && this->Kept.edges == this->Model->quantiser.edges;
  auto kept = [&](const sparsevr::Extent& slab) { return codes && this->Kept.holds(slab); };
  auto held = [&](const sparsevr::Extent& slab) { return kept(slab) || (!data.empty() && data.contains(slab)); };
  std::stable_partition(this->PredictSlabs.begin(), this->PredictSlabs.end(), held);
  const std::string error = localError([&]() {
    for (; this->Next < this->PredictSlabs.size() && held(this->PredictSlabs[this->Next]); ++this->Next)
    {
      const sparsevr::Extent& slab = this->PredictSlabs[this->Next];
      if (kept(slab))
      {
        this->PredictSlab(this->Kept.at(slab.lo(0), slab.lo(1), slab.lo(2), this->FeatureNames.size()), slab);
      }
      else
      {
        this->Predict(features, slab);
      }
      this->StepsDone += 1.0;
    }
  });
  this->PhaseSteps =
    static_cast<std::size_t>(comm.allReduceMax(static_cast<double>(this->PredictSlabs.size() - this->Next)));
  this->PhaseStepsTaken = 0;
  return error;
}

void vtkForestStream::TrainRanks(vtkForestClassifier* self, sparsevr::Communicator& comm)
{
  auto start = std::chrono::steady_clock::now();
  std::function<sparsevr::forest::ForestModel()> train;
  sparsevr::forest::SeedSet seeds;
  if (this->FromKeptCodes)
  {
    // every rank's kept codes of its seeds gathered on rank 0 in voxel order, as the
    // whole-volume path gathers its own (the streamed boxes are the layout), with the quantiser
    // that made them
    const sparsevr::Extent& box = this->Kept.box;
    std::vector<int> labels(box.count());
    std::size_t o = 0;
    for (int k = box.lo(2); k <= box.hi(2); ++k)
      for (int j = box.lo(1); j <= box.hi(1); ++j)
        for (int i = box.lo(0); i <= box.hi(0); ++i)
        {
          labels[o++] = this->SeedLabels[this->Whole.index(i, j, k)];
        }
    const sparsevr::PieceLayout layout(this->Whole, this->StreamedBoxes, comm.rank());
    seeds = sparsevr::forest::gatherSeedsAcrossRanks(this->Kept.codes.data(), labels.data(), box, layout,
      static_cast<int>(this->FeatureNames.size()), comm, self->GetNumberOfTrees() <= 0 ? sparsevr::forest::MaxProbes : 0);
    this->SeedLabels.clear();
    train = [&]() {
      sparsevr::forest::FeatureQuantiser quantiser;
      quantiser.names = this->FeatureNames;
      quantiser.edges = this->Kept.edges;
      this->QuantiseSeconds = secondsSince(start);
      start = std::chrono::steady_clock::now();
      return sparsevr::forest::train(quantiser, seeds, vtkForestHelpers::ParametersOf(self), this->ClassNames);
    };
  }
  else
  {
    sparsevr::forest::gatherSampleOnRoot(*this->Sample, comm);
    const std::size_t missing = this->Sample->missingVoxels();
    train = [&]() {
      if (missing > 0)
      {
        throw sparsevr::InputError("On " + std::to_string(comm.size()) +
          " ranks the streamed Forest Classifier trains from the slabs of every rank's piece, and the pieces asked for "
          "miss " + std::to_string(missing) + " of the voxels training needs (a part asked through Extract Subset?): "
          "classify the whole volume, or use StreamVoxels -1 (each rank reads its piece whole).");
      }
      const sparsevr::forest::FeatureQuantiser quantiser = this->Sample->quantiser();
      seeds = this->Sample->seeds(quantiser);
      this->QuantiseSeconds = secondsSince(start);
      start = std::chrono::steady_clock::now();
      return sparsevr::forest::train(quantiser, seeds, vtkForestHelpers::ParametersOf(self), this->ClassNames);
    };
  }
  this->Model = vtkForestHelpers::TrainOnRankZero(comm, train);
  this->TrainSeconds = secondsSince(start);
  if (!self->GetKeepStreamedCodes())
  {
    this->Kept = Codes();
  }
  else if (!this->FromKeptCodes)
  {
    // the codes of this rank's box, made with the quantiser every rank now holds (the model's)
    this->KeepCodesFor(this->Model->quantiser, this->SampleFeatures);
  }
  this->Recomputed[0] = this->FromKeptCodes ? 0 : 1;
  this->Recomputed[1] = 1;
  self->WarnNotice(vtkForestHelpers::DegenerateForestNotice(*this->Model, self, this->FeatureNames.size()));
}

int vtkForestStream::ExecuteRanks(vtkForestClassifier* self, vtkImageData* features, vtkInformation* featuresInfo,
  vtkImageData* seeds, vtkInformation* seedsInfo, vtkImageData* output, vtkInformation* outputInfo,
  std::uint64_t featuresKey, sparsevr::Communicator& comm)
{
  // Every rank runs every collective below in the same order whatever its own work gave (that
  // work's errors are caught and agreed at the next Agree), so that no rank waits for another
  // that gave up; a rank whose slabs ran out in a phase asks again for what it holds.
  const Steps phase = this->Step;
  const sparsevr::Extent asked = this->InputExtent();
  const bool slab = phase == Steps::Plan ? !asked.empty()
    : phase == Steps::Train             ? this->Next < this->TrainSlabs.size()
                                        : this->Next < this->PredictSlabs.size();
  const double total = 1.0 + static_cast<double>(this->PredictSlabs.size() + this->TrainSlabs.size());
  self->UpdateProgress(this->StepsDone / total);
  std::string error;
  if (phase == Steps::Plan)
  {
    // the seeds, the feature names and the class names of every rank (a rank with an empty
    // piece has no features)
    error = this->GatherSeeds(self, seeds, comm);
    this->FeatureNames = vtkSparseVRParallel::FirstNonEmpty(comm, FeatureNamesOf(self, features));
    this->GivenClassNames = vtkSparseVRParallel::FirstNonEmpty(
      comm, seeds ? vtkSparseVRDataUtilities::GetLabelNames(seeds->GetFieldData()) : std::vector<std::string>());
    const std::vector<std::string> fromFeatures = vtkSparseVRParallel::FirstNonEmpty(
      comm, features ? vtkSparseVRDataUtilities::GetLabelNames(features->GetFieldData()) : std::vector<std::string>());
    if (this->GivenClassNames.empty())
    {
      this->GivenClassNames = fromFeatures;
    }
  }
  if (error.empty() && slab)
  {
    error = missingSlabError(features, asked);
  }
  if (!vtkSparseVRParallel::Agree(comm, self, error))
  {
    this->Stop();
    return -1;
  }
  this->ComputedSlabs += slab && (phase != Steps::Plan || this->Held.empty()) ? 1 : 0;
  if (phase == Steps::Plan)
  {
    this->PredictSeconds = 0.0;
    output->GetPointData()->Initialize();
    vtkSparseVRDataUtilities::ReleasePostFilterCopies(outputInfo);
    bool bytes = false;
    std::string notice;
    // the kept codes train and predict only when every rank holds all of its box's
    if (!comm.allTrue(self->GetKeepStreamedCodes() && this->KeptCodesValid(featuresKey)))
    {
      this->Kept = Codes();
    }
    std::string refused;
    error = localError([&]() {
      if (this->Plan(self, features, featuresInfo, seeds, seedsInfo, featuresKey, refused, true))
      {
        bytes = vtkForestHelpers::RequireClassificationMemory(self->GetProbabilityPrecision(), "The Forest Classifier",
          this->Target.count(), this->ClassNames.size(), 0,
          "the classification arrays of " + std::to_string(this->Target.count()) + " voxels",
          "Ask for less of the volume (Extract Subset) or free memory.", notice);
      }
    });
    error = error.empty() ? refused : error;
    if (!vtkSparseVRParallel::Agree(comm, self, error))
    {
      this->Stop();
      return -1;
    }
    vtkSparseVRParallel::Warn(comm, self, notice);
    this->Out.Allocate(this->Target.count(), this->ClassNames, comm.anyTrue(bytes));
    this->Step = Steps::Train;
    this->Next = 0;
    error = this->PlanSlabsRanks(features, comm);
  }
  else if (phase == Steps::Train && slab)
  {
    // 1. training: this rank's slabs that its sample needs
    error = localError([&]() { this->AddToSample(features); });
    ++this->Next;
    this->StepsDone += 1.0;
  }
  else if (phase == Steps::Predict && slab)
  {
    // 3. prediction: this rank's slabs
    error = localError([&]() { this->Predict(features, asked); });
    ++this->Next;
    this->StepsDone += 1.0;
  }
  if (!vtkSparseVRParallel::Agree(comm, self, error))
  {
    this->Stop();
    return -1;
  }
  this->PhaseStepsTaken += phase == Steps::Plan ? 0 : 1;
  if (this->Step == Steps::Train)
  {
    if (this->PhaseStepsTaken < this->PhaseSteps)
    {
      this->LastAsked = asked;
      return 1;
    }
    // 2. the sample completed on rank 0, the forest trained there and broadcast
    if (!this->Model)
    {
      this->TrainRanks(self, comm);
    }
    error = this->StartPredictingRanks(features, comm);
    if (!vtkSparseVRParallel::Agree(comm, self, error))
    {
      this->Stop();
      return -1;
    }
  }
  if (this->PhaseStepsTaken < this->PhaseSteps)
  {
    this->LastAsked = asked;
    return 1;
  }
  // 4. the shared voxels: codes to the ranks whose pieces hold them
  if (!vtkSparseVRParallel::Agree(comm, self, this->ExchangeSharedCodes(comm)))
  {
    this->Stop();
    return -1;
  }
  vtkNew<vtkImageData> none;
  this->Finish(features ? features : none.GetPointer(), seeds, output);
  return 0;
}
