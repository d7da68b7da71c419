#include "vtkForestClassifier.h"

#include "vtkForestHelpers.h"
#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRKernelProgress.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "common/ClassNames.h"
#include "common/Errors.h"
#include "common/Memory.h"
#include "common/Random.h"
#include "forest/ForestSerialisation.h"
#include "forest/ForestTrainer.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <tuple>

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
  int trees = -1, maxDepth = -1, minLeaf = -1, perSplit = -1, seed = 0;
  bool balance = false;
  bool operator==(const TrainingKey& o) const
  {
    return std::tie(codes, seedHash, seeds, trees, maxDepth, minLeaf, perSplit, seed, balance) ==
      std::tie(o.codes, o.seedHash, o.seeds, o.trees, o.maxDepth, o.minLeaf, o.perSplit, o.seed, o.balance);
  }
};

std::uint64_t hashLabels(const std::vector<int>& labels)
{
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (std::size_t v = 0; v < labels.size(); ++v)
  {
    if (labels[v] != 0)
    {
      h = sparsevr::splitmix64(h ^ (static_cast<std::uint64_t>(v) * 0x100000001B3ull) ^
        static_cast<std::uint64_t>(static_cast<std::uint32_t>(labels[v])));
    }
  }
  return h;
}

bool sameGrid(vtkImageData* a, vtkImageData* b)
{
  int ea[6], eb[6];
  a->GetExtent(ea);
  b->GetExtent(eb);
  for (int i = 0; i < 6; ++i)
  {
    if (ea[i] != eb[i])
    {
      return false;
    }
  }
  const double* sa = a->GetSpacing();
  const double* sb = b->GetSpacing();
  const double* oa = a->GetOrigin();
  const double* ob = b->GetOrigin();
  for (int i = 0; i < 3; ++i)
  {
    const double tolerance = 1e-6 * std::max(std::fabs(sa[i]), std::fabs(sb[i]));
    if (std::fabs(sa[i] - sb[i]) > tolerance || std::fabs(oa[i] - ob[i]) > tolerance)
    {
      return false;
    }
  }
  return true;
}

std::string describeGrid(vtkImageData* image)
{
  int e[6];
  image->GetExtent(e);
  const double* s = image->GetSpacing();
  const double* o = image->GetOrigin();
  std::ostringstream out;
  out << "extent " << e[0] << ".." << e[1] << " " << e[2] << ".." << e[3] << " " << e[4] << ".." << e[5]
      << ", spacing " << s[0] << " " << s[1] << " " << s[2] << ", origin " << o[0] << " " << o[1] << " " << o[2];
  return out.str();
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
  std::string savedFile;
  std::uint64_t savedModel = 0;
  std::vector<std::string> savedNames;
};

vtkStandardNewMacro(vtkForestClassifier);

vtkForestClassifier::vtkForestClassifier()
  : Cached(new Cache)
{
  this->SetNumberOfInputPorts(2);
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
}

int vtkForestClassifier::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  (void)port;
  return 1;
}

int vtkForestClassifier::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // training needs every seed and the features under them: the whole volume
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* in = inputVector[port]->GetInformationObject(0);
    if (in && in->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
      in->Set(vtkStreamingDemandDrivenPipeline::EXACT_EXTENT(), 1);
    }
  }
  return 1;
}

int vtkForestClassifier::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* seedsImage = vtkImageData::GetData(inputVector[1]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (output && this->CheckAbort())
  {
    // an upstream filter (the features) was aborted: an empty output, no error
    output->Initialize();
    return 1;
  }
  if (!input || !output)
  {
    vtkErrorMacro("The Forest Classifier needs image data (vtkImageData) with feature arrays as Input.");
    return 0;
  }
  if (!seedsImage)
  {
    vtkErrorMacro("The Forest Classifier needs a seed dataset as its Seeds input (e.g. Scribble or "
                  "Seeds From Labels on the same grid).");
    return 0;
  }
  const std::size_t voxels = static_cast<std::size_t>(input->GetNumberOfPoints());
  if (voxels == 0)
  {
    vtkErrorMacro("The Input volume is empty.");
    return 0;
  }
  if (!sameGrid(input, seedsImage))
  {
    vtkErrorMacro("The Seeds dataset is not on the Input's grid (Input: "
      << describeGrid(input) << "; Seeds: " << describeGrid(seedsImage)
      << "). Make the seeds on the feature volume (e.g. Scribble or Seeds From Labels with it, or "
         "with the volume the features were computed from, as input) or resample them onto it "
         "(Resample To Image).");
    return 0;
  }

  // features
  std::vector<std::string> names = this->FeatureArrays;
  if (names.empty())
  {
    names = vtkForestHelpers::MarkedFeatureNames(input);
    if (names.empty())
    {
      vtkErrorMacro("The Input has no feature arrays (none is marked as a SparseVR feature). Compute "
                    "features first (Intensity Features or Hierarchical CSC Features), or name the "
                    "arrays to use in FeatureArrays. Point arrays: "
        << vtkSparseVRDataUtilities::ListPointArrays(input) << ".");
      return 0;
    }
  }
  vtkForestHelpers::Features features;
  std::string error;
  if (!vtkForestHelpers::CollectFeatures(input, names, features, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  // seeds
  vtkDataArray* seedArray = vtkSparseVRDataUtilities::GetNamedPointArray(seedsImage, this->SeedArray,
    "SeedArray", vtkSparseVRDataUtilities::ArrayRole::Labels, error);
  if (!seedArray)
  {
    vtkErrorMacro("The Seeds input: " << error);
    return 0;
  }
  std::vector<int> seedLabels;
  if (!vtkSparseVRDataUtilities::ExtractLabels(seedArray, "The seed array", seedLabels, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  Cache& cache = *this->Cached;
  vtkSparseVRKernelProgress progress(this);
  const sparsevr::ProgressRange range(&progress);
  int recomputed[3] = { 0, 0, 0 };
  try
  {
    // 1. codes of the volume's features (kept while the feature arrays are unchanged)
    if (!vtkForestHelpers::SameData(cache.codes, features))
    {
      cache.codes = vtkForestHelpers::Codes(); // free the old codes first
      cache.prediction = vtkForestHelpers::Prediction();
      const std::size_t F = features.names.size();
      const std::size_t L = 8; // typical class count, for the estimate only
      sparsevr::requireMemory(sparsevr::bytesFor(voxels, F + 4 * (L + 4)), "The Forest Classifier",
        "classifying " + std::to_string(voxels) + " voxels with " + std::to_string(F) +
          " features: 8-bit codes and the output arrays",
        "Use fewer features, a smaller volume (Extract Subset) or free memory.");
      const auto start = std::chrono::steady_clock::now();
      cache.codes.quantiser = sparsevr::forest::FeatureQuantiser::fit(features.columns, features.names, voxels);
      cache.codes.codes.resize(voxels * F);
      cache.codes.quantiser.encode(features.columns, 0, voxels, cache.codes.codes.data(), range.sub(0.0, 0.2));
      cache.codes.names = features.names;
      cache.codes.key = features.key;
      cache.codes.voxels = voxels;
      cache.codes.seconds = secondsSince(start);
      cache.codes.generation = cache.nextGeneration++;
      recomputed[0] = 1;
    }
    range.reportAndCheck(0.2);

    // 2. the forest (kept while codes, seeds and parameters are unchanged)
    TrainingKey key;
    key.codes = cache.codes.generation;
    key.seedHash = hashLabels(seedLabels);
    key.trees = this->NumberOfTrees;
    key.maxDepth = this->MaxDepth;
    key.minLeaf = this->MinSamplesLeaf;
    key.perSplit = this->FeaturesPerSplit;
    key.seed = this->RandomSeed;
    key.balance = this->BalanceClasses;
    const sparsevr::forest::SeedSet seeds = sparsevr::forest::gatherSeeds(
      cache.codes.codes.data(), voxels, static_cast<int>(features.names.size()), seedLabels.data());
    key.seeds = seeds.n;
    const int L = seeds.numberOfClasses;
    std::vector<std::string> classNames = vtkSparseVRDataUtilities::GetLabelNames(seedsImage->GetFieldData());
    if (classNames.empty())
    {
      classNames = vtkSparseVRDataUtilities::GetLabelNames(input->GetFieldData());
    }
    const std::vector<std::string> givenNames = classNames;
    classNames = vtkForestHelpers::CompleteClassNames(classNames, L);
    const std::string renamed = sparsevr::renamedClassesNotice(givenNames, classNames);
    if (!renamed.empty())
    {
      vtkWarningMacro(<< renamed);
    }
    {
      std::ostringstream unseeded, single;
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
      if (!unseeded.str().empty())
      {
        vtkWarningMacro("No seeds for class(es)" << unseeded.str()
          << " (labels below the largest seeded label " << L << "): their probability is 0 everywhere.");
      }
      if (!single.str().empty())
      {
        vtkWarningMacro("Only one seed voxel for class(es)" << single.str()
          << ": their probabilities rest on that voxel alone; add strokes.");
      }
    }
    if (!cache.model || !(cache.modelKey == key))
    {
      cache.model.reset();
      cache.prediction = vtkForestHelpers::Prediction();
      sparsevr::forest::ForestParameters params;
      params.numberOfTrees = this->NumberOfTrees;
      params.maxDepth = this->MaxDepth;
      params.minSamplesLeaf = this->MinSamplesLeaf;
      params.featuresPerSplit = this->FeaturesPerSplit;
      params.balanceClasses = this->BalanceClasses;
      params.seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->RandomSeed));
      const auto start = std::chrono::steady_clock::now();
      cache.model = std::make_shared<sparsevr::forest::ForestModel>(
        sparsevr::forest::train(cache.codes.quantiser, seeds, params, classNames, range.sub(0.2, 0.45)));
      cache.trainSeconds = secondsSince(start);
      cache.modelKey = key;
      cache.modelGeneration = cache.nextGeneration++;
      recomputed[1] = 1;
    }
    cache.model->classNames = classNames;
    if (recomputed[1] && cache.model->meanDepth() == 0.0)
    {
      vtkWarningMacro("No tree found a split (MeanTreeDepth 0), so every voxel gets the seeds' class shares and the "
                      "same class. The feature arrays do not tell the seeded classes apart"
        << (this->MinSamplesLeaf > 1
               ? " with MinSamplesLeaf " + std::to_string(this->MinSamplesLeaf) + " (try 1, the default)"
               : std::string())
        << ": use other features (e.g. Hierarchical CSC Features), or strokes on the structures themselves.");
    }
    if (recomputed[1] && this->FeaturesPerSplit > static_cast<int>(features.names.size()))
    {
      vtkWarningMacro("FeaturesPerSplit " << this->FeaturesPerSplit << " is more than the " << features.names.size()
                                          << " feature arrays: every split tries all " << features.names.size()
                                          << ".");
    }
    range.reportAndCheck(0.45);

    // 3. every voxel (kept while the forest and the codes are unchanged)
    if (cache.predictionModel != cache.modelGeneration || cache.predictionCodes != cache.codes.generation ||
      cache.predictionNames != classNames || cache.prediction.probability.empty())
    {
      cache.prediction = vtkForestHelpers::Prediction();
      const auto start = std::chrono::steady_clock::now();
      const auto out = cache.prediction.Allocate(voxels, classNames);
      sparsevr::forest::predict(*cache.model, cache.codes.codes.data(), voxels, out, range.sub(0.45, 1.0));
      cache.prediction.CacheRanges();
      cache.prediction.seconds = secondsSince(start);
      cache.predictionModel = cache.modelGeneration;
      cache.predictionCodes = cache.codes.generation;
      cache.predictionNames = classNames;
      recomputed[2] = 1;
    }
  }
  catch (const sparsevr::InputError& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  catch (const sparsevr::Cancelled&)
  {
    cache.prediction = vtkForestHelpers::Prediction();
    output->Initialize();
    return 1;
  }
  catch (const std::bad_alloc&)
  {
    this->Cached.reset(new Cache);
    vtkErrorMacro("The Forest Classifier ran out of memory. Use fewer features or a smaller volume.");
    return 0;
  }

  output->ShallowCopy(input);
  cache.prediction.Attach(output);
  vtkFieldData* fd = output->GetFieldData();
  vtkSparseVRDataUtilities::SetLabelNames(fd, cache.model->classNames);
  // the painted classes' colours (Seed Editor), for the Probabilistic Volume's defaults
  fd->RemoveArray("ClassColors");
  if (vtkDataArray* colors = seedsImage->GetFieldData()->GetArray("ClassColors"))
  {
    fd->AddArray(colors);
  }
  vtkForestHelpers::AddModelFieldData(fd, *cache.model);
  vtkForestHelpers::AddValue(fd, "QuantiseSeconds", cache.codes.seconds);
  vtkForestHelpers::AddValue(fd, "TrainSeconds", cache.trainSeconds);
  vtkForestHelpers::AddValue(fd, "PredictSeconds", cache.prediction.seconds);
  vtkNew<vtkIntArray> recomputedArray;
  recomputedArray->SetName("Recomputed");
  for (int r : recomputed)
  {
    recomputedArray->InsertNextValue(r);
  }
  fd->RemoveArray("Recomputed");
  fd->AddArray(recomputedArray);

  // 4. save for Apply Forest
  if (!this->ModelFileName.empty() &&
    (cache.savedModel != cache.modelGeneration || cache.savedFile != this->ModelFileName ||
      cache.savedNames != cache.model->classNames))
  {
    try
    {
      sparsevr::forest::saveModel(*cache.model, this->ModelFileName);
      cache.savedModel = cache.modelGeneration;
      cache.savedFile = this->ModelFileName;
      cache.savedNames = cache.model->classNames;
    }
    catch (const sparsevr::InputError& e)
    {
      // the classification itself is fine: keep the output, report the file
      vtkErrorMacro(<< e.what());
    }
  }
  return 1;
}
