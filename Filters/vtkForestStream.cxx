#include "vtkForestStream.h"

#include "vtkForestClassifier.h"
#include "vtkSparseVRDataUtilities.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"

#include "common/ClassNames.h"
#include "common/Errors.h"
#include "common/Random.h"
#include "forest/ForestTrainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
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

// Kernel columns over the features image's extent; false with a message when an array is missing.
bool columnsOf(vtkImageData* features, const std::vector<std::string>& names, vtkForestHelpers::Features& out,
  std::string& error)
{
  return vtkForestHelpers::CollectFeatures(features, names, out, error);
}
} // namespace

int vtkForestStream::PlanesFor(const sparsevr::Extent& whole, double bytesPerVoxel, double bytes)
{
  const double plane = static_cast<double>(whole.dim(0)) * static_cast<double>(whole.dim(1)) * std::max(1.0, bytesPerVoxel);
  return static_cast<int>(std::max(1.0, std::min(static_cast<double>(whole.dim(2)), std::floor(bytes / plane))));
}

void vtkForestStream::Start(
  const sparsevr::Extent& target, const sparsevr::Extent& whole, int planes, const sparsevr::Extent& held)
{
  this->Target = target;
  this->Whole = whole;
  this->Planes = std::max(1, planes);
  this->Held = held.intersect(whole);
  this->TrainSlabs.clear();
  this->PredictSlabs = slabsOf(target, this->Planes);
  this->Next = 0;
  this->StepsDone = 0.0;
  this->Step = Steps::Plan;
  this->Recomputed[0] = this->Recomputed[1] = this->Recomputed[2] = 0;
}

sparsevr::Extent vtkForestStream::InputExtent() const
{
  switch (this->Step)
  {
    case Steps::Plan:
      // what the input holds already (nothing is computed for it), else the first slab to predict
      return this->Held.empty() ? this->PredictSlabs.front() : this->Held;
    case Steps::Train:
      return this->TrainSlabs[this->Next];
    case Steps::Predict:
      return this->PredictSlabs[this->Next];
    default:
      return this->Target;
  }
}

void vtkForestStream::Stop()
{
  this->Step = Steps::Idle;
  this->Out = vtkForestHelpers::Prediction();
}

void vtkForestStream::Release()
{
  this->Stop();
  this->Sample.reset();
  this->Model.reset();
  this->ModelKey.clear();
}

bool vtkForestStream::Plan(vtkForestClassifier* self, vtkImageData* features, vtkInformation* featuresInfo,
  vtkImageData* seeds, vtkInformation* seedsInfo, std::uint64_t featuresKey, std::string& error)
{
  if (!features || !seeds)
  {
    error = !features ? "The Forest Classifier needs image data (vtkImageData) with feature arrays as Input."
                      : "The Forest Classifier needs a seed dataset as its Seeds input (e.g. Scribble or Seeds From "
                        "Labels on the same grid).";
    return false;
  }
  if (!vtkSparseVRDataUtilities::CheckSameGrid(featuresInfo, features, "Input", seedsInfo, seeds, "Seeds dataset",
        "Make the seeds on the feature volume (e.g. Scribble or Seeds From Labels with it, or with the volume the "
        "features were computed from, as input) or resample them onto it (Resample To Image).",
        error))
  {
    return false;
  }
  if (sparsevr::Extent::fromArray(seeds->GetExtent()) != this->Whole)
  {
    error = "The Seeds dataset does not hold the whole volume; the streamed Forest Classifier needs every seed.";
    return false;
  }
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
  this->FeatureNames.clear();
  for (int f = 0; f < self->GetNumberOfFeatureArrays(); ++f)
  {
    this->FeatureNames.emplace_back(self->GetFeatureArray(f));
  }
  if (this->FeatureNames.empty())
  {
    this->FeatureNames = vtkForestHelpers::MarkedFeatureNames(features);
  }
  // one column order (by name), as the whole-volume path: the trees are the same
  std::sort(this->FeatureNames.begin(), this->FeatureNames.end());
  if (this->FeatureNames.empty())
  {
    error = "The Input has no feature arrays (none is marked as a SparseVR feature). Compute features first "
            "(Intensity Features or Filter Bank Features), or name the arrays to use in FeatureArrays. Point arrays: " +
      vtkSparseVRDataUtilities::ListPointArrays(features) + ".";
    return false;
  }
  std::vector<std::string> given = vtkSparseVRDataUtilities::GetLabelNames(seeds->GetFieldData());
  if (given.empty())
  {
    given = vtkSparseVRDataUtilities::GetLabelNames(features->GetFieldData());
  }

  // the training sample: bad seeds are refused here, before any slab is computed
  // probes only for an automatic forest size (a fixed size does not read them): another stroke
  // then needs only the slabs of its own voxels
  auto sample = std::make_unique<sparsevr::forest::TrainingSample>(this->SeedLabels.data(), this->Whole,
    this->FeatureNames, sparsevr::forest::QuantiserSampleSize, self->GetNumberOfTrees() <= 0 ? sparsevr::forest::MaxProbes : 0);
  if (this->Sample && this->SampleFeatures == featuresKey)
  {
    sample->carryOver(*this->Sample);
  }
  this->Sample = std::move(sample);
  this->SampleFeatures = featuresKey;
  this->ClassNames = vtkForestHelpers::CompleteClassNames(given, this->Sample->seedVoxels().numberOfClasses);
  self->WarnNotice(sparsevr::renamedClassesNotice(given, this->ClassNames));
  self->WarnNotice(vtkForestHelpers::SeedWarnings(this->Sample->seedVoxels(), this->ClassNames));

  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (std::size_t v = 0; v < this->SeedLabels.size(); ++v)
  {
    if (this->SeedLabels[v] != 0)
    {
      h = sparsevr::splitmix64(h ^ (static_cast<std::uint64_t>(v) * 0x100000001B3ull) ^
        static_cast<std::uint64_t>(this->SeedLabels[v] + 1));
    }
  }
  std::ostringstream key;
  key << featuresKey << " " << h << " " << vtkForestHelpers::DescribeParameters(vtkForestHelpers::ParametersOf(self));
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
    return true;
  }
  this->Model.reset();
  for (const sparsevr::Extent& slab : slabsOf(this->Whole, this->Planes))
  {
    if (this->Sample->wants(slab))
    {
      this->TrainSlabs.push_back(slab);
    }
  }
  this->SeedLabels.clear();
  return true;
}

void vtkForestStream::Train(vtkForestClassifier* self)
{
  auto start = std::chrono::steady_clock::now();
  const sparsevr::forest::FeatureQuantiser quantiser = this->Sample->quantiser();
  const sparsevr::forest::SeedSet seeds = this->Sample->seeds(quantiser);
  this->QuantiseSeconds = secondsSince(start);
  start = std::chrono::steady_clock::now();
  auto model = std::make_shared<sparsevr::forest::ForestModel>(
    sparsevr::forest::train(quantiser, seeds, vtkForestHelpers::ParametersOf(self), this->ClassNames));
  this->TrainSeconds = secondsSince(start);
  this->Model = model;
  this->Recomputed[0] = this->Recomputed[1] = 1;
  self->WarnNotice(vtkForestHelpers::DegenerateForestNotice(*model, self, this->FeatureNames.size()));
}

void vtkForestStream::Predict(vtkImageData* features, const sparsevr::Extent& slab)
{
  const auto start = std::chrono::steady_clock::now();
  vtkForestHelpers::Features in;
  std::string error;
  if (!columnsOf(features, this->FeatureNames, in, error))
  {
    throw sparsevr::InputError(error);
  }
  const sparsevr::Extent data = sparsevr::Extent::fromArray(features->GetExtent());
  const std::size_t F = this->FeatureNames.size();
  std::vector<std::uint8_t> codes(slab.count() * F);
  const sparsevr::forest::FeatureQuantiser& q = this->Model->quantiser;
  if (data.dim(0) == slab.dim(0) && data.dim(1) == slab.dim(1))
  {
    const std::size_t begin = data.index(slab.lo(0), slab.lo(1), slab.lo(2));
    q.encode(in.columns, begin, begin + slab.count(), codes.data());
  }
  else
  {
    std::size_t o = 0;
    for (int k = slab.lo(2); k <= slab.hi(2); ++k)
      for (int j = slab.lo(1); j <= slab.hi(1); ++j)
      {
        const std::size_t begin = data.index(slab.lo(0), j, k);
        q.encode(in.columns, begin, begin + static_cast<std::size_t>(slab.dim(0)), codes.data() + o * F);
        o += static_cast<std::size_t>(slab.dim(0));
      }
  }
  sparsevr::forest::PredictionOutput out;
  const std::size_t at = this->Target.index(slab.lo(0), slab.lo(1), slab.lo(2));
  for (const auto& p : this->Out.probability)
  {
    out.probability.push_back(p->GetPointer(0) + at);
  }
  out.label = this->Out.label->GetPointer(0) + at;
  out.confidence = this->Out.confidence->GetPointer(0) + at;
  out.uncertainty = this->Out.uncertainty->GetPointer(0) + at;
  sparsevr::forest::predict(*this->Model, codes.data(), slab.count(), out);
  this->PredictSeconds += secondsSince(start);
  this->Recomputed[2] = 1;
}

void vtkForestStream::Finish(vtkForestClassifier* self, vtkImageData* features, vtkImageData* seeds, vtkImageData* output)
{
  this->Out.CacheRanges();
  this->Out.seconds = this->PredictSeconds;
  output->Initialize();
  output->SetOrigin(features->GetOrigin());
  output->SetSpacing(features->GetSpacing());
  output->SetDirectionMatrix(features->GetDirectionMatrix());
  output->SetExtent(const_cast<int*>(this->Target.e.data()));
  output->GetFieldData()->ShallowCopy(features->GetFieldData());
  this->Out.Attach(output);
  vtkForestHelpers::AddClassificationFieldData(output->GetFieldData(), *this->Model, seeds->GetFieldData(),
    this->QuantiseSeconds, this->TrainSeconds, this->PredictSeconds, this->Recomputed);
  vtkForestHelpers::AddValue(output->GetFieldData(), "StreamedSlabs", static_cast<double>(this->Slabs()));
  vtkForestHelpers::AddValue(output->GetFieldData(), "TrainedSlabs", static_cast<double>(this->TrainSlabs.size()));
  this->Out = vtkForestHelpers::Prediction();
  this->Step = Steps::Idle;
  (void)self;
}

bool vtkForestStream::Execute(vtkForestClassifier* self, vtkImageData* features, vtkInformation* featuresInfo,
  vtkImageData* seeds, vtkInformation* seedsInfo, vtkImageData* output, std::uint64_t featuresKey, std::string& error)
{
  const double total = 1.0 + static_cast<double>(this->PredictSlabs.size()) + static_cast<double>(this->TrainSlabs.size());
  if (this->Step == Steps::Plan)
  {
    this->PredictSeconds = 0.0;
    if (!this->Plan(self, features, featuresInfo, seeds, seedsInfo, featuresKey, error))
    {
      this->Stop();
      return false;
    }
    this->Out.Allocate(this->Target.count(), this->ClassNames);
    this->Step = Steps::Train;
    this->Next = 0;
  }
  // every slab the features input holds now, then ask for the next
  const sparsevr::Extent data = features ? sparsevr::Extent::fromArray(features->GetExtent()) : sparsevr::Extent();
  vtkForestHelpers::Features columns;
  bool haveColumns = false;
  while (true)
  {
    self->CheckStreamAbort(this->StepsDone / total);
    if (this->Step == Steps::Train)
    {
      if (!haveColumns && !data.empty())
      {
        if (!columnsOf(features, this->FeatureNames, columns, error))
        {
          this->Stop();
          return false;
        }
        haveColumns = true;
      }
      if (haveColumns)
      {
        // whatever this data holds of the sample (the plan step's data included)
        this->Sample->add(columns.columns, data);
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
    }
    if (this->Step == Steps::Predict)
    {
      if (this->Next >= this->PredictSlabs.size())
      {
        this->Finish(self, features, seeds, output);
        return false;
      }
      const sparsevr::Extent& slab = this->PredictSlabs[this->Next];
      if (!data.contains(slab))
      {
        return true; // ask for it
      }
      this->Predict(features, slab);
      ++this->Next;
      this->StepsDone += 1.0;
    }
  }
}
