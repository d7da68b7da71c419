#include "vtkForestHelpers.h"

#include "vtkForestClassifier.h"
#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRKeys.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include "common/ClassNames.h"
#include "common/HugePages.h"
#include "common/Memory.h"
#include "common/ProbabilityBytes.h"
#include "common/Communicator.h"
#include "common/Errors.h"
#include "common/Random.h"
#include "forest/DistributedForest.h"
#include "forest/ForestTrainer.h"

#include <algorithm>
#include <sstream>

std::vector<std::string> vtkForestHelpers::MarkedFeatureNames(vtkImageData* image)
{
  std::vector<std::string> names;
  vtkPointData* pd = image ? image->GetPointData() : nullptr;
  for (int a = 0; pd && a < pd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = pd->GetAbstractArray(a);
    if (array && array->GetName() && vtkSparseVRKeys::IsFeature(array))
    {
      names.emplace_back(array->GetName());
    }
  }
  return names;
}

bool vtkForestHelpers::CollectFeatures(
  vtkImageData* image, const std::vector<std::string>& names, Features& features, std::string& error)
{
  features = Features();
  features.voxels = static_cast<std::size_t>(image->GetNumberOfPoints());
  vtkPointData* pd = image->GetPointData();
  for (const std::string& name : names)
  {
    vtkAbstractArray* abstract = pd->GetAbstractArray(name.c_str());
    vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
    if (!abstract && image->GetCellData()->GetAbstractArray(name.c_str()))
    {
      error = "The feature array '" + name + "' is cell data (one value per cell), not point data (one value per "
        "voxel): convert it first with the Cell Data to Point Data filter, or leave it out of FeatureArrays.";
      return false;
    }
    if (!abstract)
    {
      const auto marked = MarkedFeatureNames(image);
      error = "The input has no point array '" + name + "'. Feature arrays available: ";
      for (std::size_t i = 0; i < marked.size(); ++i)
      {
        error += (i ? ", " : "") + marked[i];
      }
      error += marked.empty() ? "none (compute features first, e.g. with Intensity Features or "
                                "Hierarchical CSC Features)."
                              : ".";
      return false;
    }
    if (!array)
    {
      error = "The feature array '" + name + "' is not numeric; choose numeric point arrays.";
      return false;
    }
    if (array->GetNumberOfComponents() != 1)
    {
      error = "The feature array '" + name + "' has " + std::to_string(array->GetNumberOfComponents()) +
        " components; the forest takes one-component arrays (split it, e.g. with Calculator).";
      return false;
    }
    if (static_cast<std::size_t>(array->GetNumberOfTuples()) != features.voxels)
    {
      error = "The feature array '" + name + "' is not a point array of the input's grid.";
      return false;
    }
    sparsevr::forest::FeatureColumn column;
    if (auto* f = vtkFloatArray::SafeDownCast(array))
    {
      column.f32 = f->GetPointer(0);
    }
    else if (auto* d = vtkDoubleArray::SafeDownCast(array))
    {
      column.f64 = d->GetPointer(0);
    }
    else
    {
      vtkNew<vtkFloatArray> copy;
      copy->DeepCopy(array);
      column.f32 = copy->GetPointer(0);
      features.converted.emplace_back(copy);
    }
    features.names.push_back(name);
    features.columns.push_back(column);
    features.arrays.emplace_back(array);
    features.key.emplace_back(static_cast<const void*>(array), array->GetMTime());
  }
  return true;
}

std::vector<std::string> vtkForestHelpers::CompleteClassNames(const std::vector<std::string>& names, int classes)
{
  return sparsevr::uniqueClassNames(names, classes, "class");
}

std::string vtkForestHelpers::CheckPrecision(int precision, const char* filter)
{
  if (precision >= FloatPrecision && precision <= AutomaticPrecision)
  {
    return std::string();
  }
  return std::string(filter) + ": ProbabilityPrecision " + std::to_string(precision) +
    " is not valid: 0 (Float), 1 (8-bit) or 2 (Automatic: float where it fits, else 8-bit).";
}

double vtkForestHelpers::ClassificationBytesPerVoxel(std::size_t classes, bool bytes)
{
  // the probabilities, Confidence and Uncertainty in float or in bytes, and the int Label
  const double value = bytes ? 1.0 : 4.0;
  return value * static_cast<double>(classes + 2) + 4.0;
}

std::string vtkForestHelpers::BytePrecisionNotice(
  const char* filter, std::size_t voxels, std::size_t classes, const std::string& why)
{
  const double n = static_cast<double>(voxels);
  std::ostringstream msg;
  msg << filter << " stores its classification arrays in 8 bits (ProbabilityPrecision Automatic): in float they "
      << "would take " << sparsevr::formatBytes(n * ClassificationBytesPerVoxel(classes, false)) << " for "
      << classes << " classes, in 8 bits they take " << sparsevr::formatBytes(n * ClassificationBytesPerVoxel(classes, true))
      << ", and " << why << ". Probability_<class>, Confidence and Uncertainty hold round(255 p) (unsigned char, "
      << "VALUE_SCALE 1/255: p = value/255, within 0.002); Label is unchanged. Free memory for Float, or set "
      << "ProbabilityPrecision to 8-bit to say so.";
  return msg.str();
}

bool vtkForestHelpers::RequireClassificationMemory(int precision, const char* filter, std::size_t voxels,
  std::size_t classes, std::size_t besidesPerVoxel, const std::string& what, const std::string& advice,
  std::string& notice)
{
  auto need = [&](bool bytes) {
    return sparsevr::bytesFor(voxels,
      besidesPerVoxel + static_cast<std::size_t>(ClassificationBytesPerVoxel(classes, bytes)));
  };
  const std::size_t available = sparsevr::availableMemoryBytes();
  const bool floatFits = available == 0 || need(false) <= available;
  const bool bytes = UsesBytes(precision, floatFits);
  const std::string precisionText = bytes ? ", the classification arrays in 8 bits" : "";
  sparsevr::requireMemory(need(bytes), filter, what + precisionText, advice);
  notice.clear();
  if (bytes && precision == AutomaticPrecision)
  {
    notice = BytePrecisionNotice(filter, voxels, classes,
      "with them " + what + " would need " + sparsevr::formatBytes(static_cast<double>(need(false))) + " but " +
        sparsevr::formatBytes(static_cast<double>(available)) + " is available");
  }
  return bytes;
}

namespace
{
// Arrays on huge pages, as vtkSparseVRDataUtilities::NewFloatArray: every prediction's arrays
// are new, and their first touch on 4 KiB pages was a sixth of a streamed classification's time.
vtkSmartPointer<vtkUnsignedCharArray> newByteArray(const std::string& name, std::size_t tuples)
{
  auto a = vtkSmartPointer<vtkUnsignedCharArray>::New();
  a->SetName(name.c_str());
  if (tuples > 0)
  {
    auto* values = static_cast<unsigned char*>(sparsevr::allocateOnHugePages(tuples));
    a->SetArray(values, static_cast<vtkIdType>(tuples), 0, vtkAbstractArray::VTK_DATA_ARRAY_USER_DEFINED);
    a->SetArrayFreeFunction(&sparsevr::releaseHugePages);
  }
  vtkSparseVRKeys::SetValueScale(a, sparsevr::ProbabilityByteScale);
  return a;
}

vtkSmartPointer<vtkDataArray> newValueArray(const std::string& name, std::size_t tuples, bool bytes)
{
  if (bytes)
  {
    return newByteArray(name, tuples);
  }
  return vtkSparseVRDataUtilities::NewFloatArray(name, tuples);
}

template <class T>
T* valuesAt(vtkDataArray* array, std::size_t at)
{
  return static_cast<T*>(array->GetVoidPointer(0)) + at;
}
} // namespace

sparsevr::forest::PredictionOutput vtkForestHelpers::Prediction::Allocate(
  std::size_t voxels, const std::vector<std::string>& classNames, bool inBytes)
{
  this->probability.clear();
  this->bytes = inBytes;
  for (const std::string& name : sparsevr::classArrayNames(classNames, static_cast<int>(classNames.size())))
  {
    this->probability.emplace_back(newValueArray(name, voxels, inBytes));
  }
  this->label = vtkSmartPointer<vtkIntArray>::New();
  this->label->SetName(vtkSparseVRDataUtilities::LabelArrayName());
  this->label->SetNumberOfTuples(static_cast<vtkIdType>(voxels));
  this->confidence = newValueArray("Confidence", voxels, inBytes);
  this->uncertainty = newValueArray("Uncertainty", voxels, inBytes);
  return this->Output(0);
}

sparsevr::forest::PredictionOutput vtkForestHelpers::Prediction::Output(std::size_t at) const
{
  sparsevr::forest::PredictionOutput out;
  out.label = this->label->GetPointer(0) + at;
  for (const auto& p : this->probability)
  {
    if (this->bytes)
    {
      out.probabilityBytes.push_back(valuesAt<std::uint8_t>(p, at));
    }
    else
    {
      out.probability.push_back(valuesAt<float>(p, at));
    }
  }
  if (this->bytes)
  {
    out.confidenceBytes = valuesAt<std::uint8_t>(this->confidence, at);
    out.uncertaintyBytes = valuesAt<std::uint8_t>(this->uncertainty, at);
  }
  else
  {
    out.confidence = valuesAt<float>(this->confidence, at);
    out.uncertainty = valuesAt<float>(this->uncertainty, at);
  }
  return out;
}

void vtkForestHelpers::Prediction::Attach(vtkImageData* output) const
{
  vtkPointData* pd = output->GetPointData();
  auto add = [pd](vtkDataArray* a) {
    pd->RemoveArray(a->GetName());
    pd->AddArray(a);
  };
  for (const auto& p : this->probability)
  {
    add(p);
  }
  add(this->label);
  add(this->confidence);
  add(this->uncertainty);
}

void vtkForestHelpers::Prediction::CacheRanges() const
{
  std::vector<vtkDataArray*> arrays = { this->label, this->confidence, this->uncertainty };
  for (const auto& p : this->probability)
  {
    arrays.push_back(p);
  }
  vtkSparseVRDataUtilities::ComputeAndCacheRanges(arrays);
}

void vtkForestHelpers::AddValue(vtkFieldData* fieldData, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fieldData->RemoveArray(name);
  fieldData->AddArray(a);
}

void vtkForestHelpers::AddModelFieldData(vtkFieldData* fd, const sparsevr::forest::ForestModel& model)
{
  vtkNew<vtkStringArray> names;
  names->SetName("FeatureNames");
  vtkNew<vtkDoubleArray> importance;
  importance->SetName("FeatureImportance");
  for (int f = 0; f < model.numberOfFeatures(); ++f)
  {
    names->InsertNextValue(model.quantiser.names[static_cast<std::size_t>(f)]);
    importance->InsertNextValue(f < static_cast<int>(model.importance.size()) ? model.importance[static_cast<std::size_t>(f)] : 0.0);
  }
  for (vtkAbstractArray* a : { static_cast<vtkAbstractArray*>(names), static_cast<vtkAbstractArray*>(importance) })
  {
    fd->RemoveArray(a->GetName());
    fd->AddArray(a);
  }
  AddValue(fd, "OOBAccuracy", model.oobAccuracy);
  AddValue(fd, "MeanTreeDepth", model.meanDepth());
  vtkNew<vtkIntArray> trees;
  trees->SetName("NumberOfTrees");
  trees->InsertNextValue(model.numberOfTrees());
  fd->RemoveArray("NumberOfTrees");
  fd->AddArray(trees);
  vtkNew<vtkIdTypeArray> perClass;
  perClass->SetName("SeedsPerClass");
  for (std::size_t c : model.seedsPerClass)
  {
    perClass->InsertNextValue(static_cast<vtkIdType>(c));
  }
  fd->RemoveArray("SeedsPerClass");
  fd->AddArray(perClass);
  auto addCurve = [fd](const char* name, const std::vector<double>& values) {
    fd->RemoveArray(name);
    if (!values.empty())
    {
      vtkNew<vtkDoubleArray> curve;
      curve->SetName(name);
      for (double a : values)
      {
        curve->InsertNextValue(a);
      }
      fd->AddArray(curve);
    }
  };
  addCurve("OOBAccuracyCurve", model.oobCurve);
  addCurve("LabelChangeCurve", model.probeChangeCurve);
}

void vtkForestHelpers::AddClassificationFieldData(vtkFieldData* fd, const sparsevr::forest::ForestModel& model,
  vtkFieldData* seedsFieldData, double quantiseSeconds, double trainSeconds, double predictSeconds,
  const int recomputed[3])
{
  vtkSparseVRDataUtilities::SetLabelNames(fd, model.classNames);
  fd->RemoveArray("ClassColors");
  if (vtkDataArray* colors = seedsFieldData ? seedsFieldData->GetArray("ClassColors") : nullptr)
  {
    fd->AddArray(colors);
  }
  vtkForestHelpers::AddModelFieldData(fd, model);
  vtkForestHelpers::AddValue(fd, "QuantiseSeconds", quantiseSeconds);
  vtkForestHelpers::AddValue(fd, "TrainSeconds", trainSeconds);
  vtkForestHelpers::AddValue(fd, "PredictSeconds", predictSeconds);
  vtkNew<vtkIntArray> recomputedArray;
  recomputedArray->SetName("Recomputed");
  for (int r = 0; r < 3; ++r)
  {
    recomputedArray->InsertNextValue(recomputed[r]);
  }
  fd->RemoveArray("Recomputed");
  fd->AddArray(recomputedArray);
}

sparsevr::forest::ForestParameters vtkForestHelpers::ParametersOf(vtkForestClassifier* self)
{
  sparsevr::forest::ForestParameters params;
  params.numberOfTrees = self->GetNumberOfTrees();
  params.maxDepth = self->GetMaxDepth();
  params.minSamplesLeaf = self->GetMinSamplesLeaf();
  params.featuresPerSplit = self->GetFeaturesPerSplit();
  params.balanceClasses = self->GetBalanceClasses();
  params.seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(self->GetRandomSeed()));
  return params;
}

std::uint64_t vtkForestHelpers::HashSeeds(const sparsevr::forest::SeedSet& seeds)
{
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (std::size_t i = 0; i < seeds.voxels.size(); ++i)
  {
    h = sparsevr::splitmix64(h ^ (static_cast<std::uint64_t>(seeds.voxels[i]) * 0x100000001B3ull) ^
      static_cast<std::uint64_t>(seeds.labels[i] + 1));
  }
  return h;
}

std::string vtkForestHelpers::DescribeParameters(const sparsevr::forest::ForestParameters& p)
{
  std::ostringstream out;
  out << "trees " << p.numberOfTrees << " depth " << p.maxDepth << " leaf " << p.minSamplesLeaf << " split "
      << p.featuresPerSplit << " balance " << p.balanceClasses << " seed " << p.seed;
  return out.str();
}

std::string vtkForestHelpers::SeedWarnings(
  const sparsevr::forest::SeedSet& seeds, const std::vector<std::string>& classNames)
{
  std::ostringstream unseeded, single;
  const int L = seeds.numberOfClasses;
  for (int c = 1; c <= L; ++c)
  {
    const std::size_t count = seeds.perClass[static_cast<std::size_t>(c - 1)];
    if (count == 0)
    {
      unseeded << " " << classNames[static_cast<std::size_t>(c - 1)];
    }
    else if (count == 1)
    {
      single << " " << classNames[static_cast<std::size_t>(c - 1)];
    }
  }
  std::string text;
  if (!unseeded.str().empty())
  {
    text = "No seeds for class(es)" + unseeded.str() + " (labels below the largest seeded label " + std::to_string(L) +
      "): their probability is 0 everywhere.";
  }
  if (!single.str().empty())
  {
    text += (text.empty() ? "" : "\n") + std::string("Only one seed voxel for class(es)") + single.str() +
      ": their probabilities rest on that voxel alone; add strokes.";
  }
  return text;
}

std::string vtkForestHelpers::DegenerateForestNotice(
  const sparsevr::forest::ForestModel& model, vtkForestClassifier* self, std::size_t numberOfFeatures)
{
  std::string degenerate;
  const int minLeaf = self->GetMinSamplesLeaf(), perSplit = self->GetFeaturesPerSplit();
  if (model.meanDepth() == 0.0)
  {
    degenerate = "No tree found a split (MeanTreeDepth 0), so every voxel gets the seeds' class shares and the "
                 "same class. The feature arrays do not tell the seeded classes apart" +
      (minLeaf > 1 ? " with MinSamplesLeaf " + std::to_string(minLeaf) + " (try 1, the default)" : std::string()) +
      ": use other features (e.g. Hierarchical CSC Features), or strokes on the structures themselves.";
  }
  if (perSplit > static_cast<int>(numberOfFeatures))
  {
    degenerate += (degenerate.empty() ? "" : "\n") + std::string("FeaturesPerSplit ") + std::to_string(perSplit) +
      " is more than the " + std::to_string(numberOfFeatures) + " feature arrays: every split tries all " +
      std::to_string(numberOfFeatures) + ".";
  }
  return degenerate;
}

bool vtkForestHelpers::CheckSeedsGrid(
  vtkInformation* inputInfo, vtkImageData* input, vtkInformation* seedsInfo, vtkImageData* seeds, std::string& error)
{
  return vtkSparseVRDataUtilities::CheckSameGrid(inputInfo, input, "Input", seedsInfo, seeds, "Seeds dataset",
    "Make the seeds on the feature volume (e.g. Scribble or Seeds From Labels with it, or with the volume the "
    "features were computed from, as input) or resample them onto it (Resample To Image).",
    error);
}

std::string vtkForestHelpers::NoFeaturesError(vtkImageData* input)
{
  return "The Input has no feature arrays (none is marked as a SparseVR feature). Compute features first "
         "(Filter Bank Features, Intensity Features or Hierarchical CSC Features), or name the arrays to use in "
         "FeatureArrays. Point arrays: " +
    vtkSparseVRDataUtilities::ListPointArrays(input) + ".";
}

std::shared_ptr<sparsevr::forest::ForestModel> vtkForestHelpers::TrainOnRankZero(
  sparsevr::Communicator& comm, const std::function<sparsevr::forest::ForestModel()>& train)
{
  auto model = std::make_shared<sparsevr::forest::ForestModel>();
  std::string failed;
  if (comm.rank() == 0)
  {
    try
    {
      *model = train();
    }
    catch (const sparsevr::Cancelled&)
    {
      failed = "cancelled";
    }
    catch (const std::exception& e)
    {
      failed = e.what();
    }
  }
  comm.broadcast(failed, 0);
  if (failed == "cancelled")
  {
    throw sparsevr::Cancelled();
  }
  if (!failed.empty())
  {
    throw sparsevr::InputError(failed);
  }
  if (comm.size() > 1)
  {
    sparsevr::forest::broadcastModel(*model, comm);
  }
  return model;
}

std::vector<std::uint8_t> vtkForestHelpers::CodesOf(
  const std::uint8_t* codes, const sparsevr::Extent& box, const sparsevr::Extent& part, std::size_t F)
{
  std::vector<std::uint8_t> out(part.count() * F);
  std::uint8_t* o = out.data();
  for (int k = part.lo(2); k <= part.hi(2); ++k)
    for (int j = part.lo(1); j <= part.hi(1); ++j)
    {
      const std::size_t row = static_cast<std::size_t>(part.dim(0)) * F;
      std::copy_n(codes + box.index(part.lo(0), j, k) * F, row, o);
      o += row;
    }
  return out;
}

void vtkForestHelpers::InitializeOnGrid(
  vtkImageData* output, vtkImageData* geometry, const sparsevr::Extent& extent, int stride)
{
  output->Initialize();
  output->SetOrigin(geometry->GetOrigin());
  const double* spacing = geometry->GetSpacing();
  output->SetSpacing(spacing[0] * stride, spacing[1] * stride, spacing[2] * stride);
  output->SetDirectionMatrix(geometry->GetDirectionMatrix());
  output->SetExtent(const_cast<int*>(extent.e.data()));
  output->GetFieldData()->ShallowCopy(geometry->GetFieldData());
}

void vtkForestHelpers::Prediction::TakeVoxels(
  const Prediction& from, const std::vector<std::size_t>& voxels, const std::vector<std::string>& classNames)
{
  this->Allocate(voxels.size(), classNames, from.bytes);
  vtkNew<vtkIdList> ids;
  ids->SetNumberOfIds(static_cast<vtkIdType>(voxels.size()));
  for (std::size_t v = 0; v < voxels.size(); ++v)
  {
    ids->SetId(static_cast<vtkIdType>(v), static_cast<vtkIdType>(voxels[v]));
  }
  for (std::size_t c = 0; c < this->probability.size() && c < from.probability.size(); ++c)
  {
    from.probability[c]->GetTuples(ids, this->probability[c]);
  }
  from.label->GetTuples(ids, this->label);
  from.confidence->GetTuples(ids, this->confidence);
  from.uncertainty->GetTuples(ids, this->uncertainty);
  this->CacheRanges();
}
