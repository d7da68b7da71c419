#include "vtkApplyForest.h"

#include "vtkForestHelpers.h"
#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRKernelProgress.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include "common/Errors.h"
#include "common/Memory.h"
#include "forest/ForestSerialisation.h"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <sstream>

struct vtkApplyForest::Cache
{
  std::string file;
  long long fileTime = -1;
  long long fileSize = -1;
  std::shared_ptr<sparsevr::forest::ForestModel> model;
  std::uint64_t modelGeneration = 0;
  std::uint64_t nextGeneration = 1;
  vtkForestHelpers::Codes codes;
};

vtkStandardNewMacro(vtkApplyForest);

vtkApplyForest::vtkApplyForest()
  : Cached(new Cache)
{
}

vtkApplyForest::~vtkApplyForest() = default;

void vtkApplyForest::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ModelFileName: " << this->ModelFileName << "\n";
}

int vtkApplyForest::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("Apply Forest needs image data (vtkImageData) with feature arrays as input.");
    return 0;
  }
  if (this->ModelFileName.empty())
  {
    vtkErrorMacro("Apply Forest needs a model file: set ModelFileName to a file the Forest "
                  "Classifier saved (its ModelFileName).");
    return 0;
  }
  const std::size_t voxels = static_cast<std::size_t>(input->GetNumberOfPoints());
  Cache& cache = *this->Cached;
  try
  {
    // the model, read again when the file changes
    struct stat info;
    if (stat(this->ModelFileName.c_str(), &info) != 0)
    {
      throw sparsevr::InputError("The forest model '" + this->ModelFileName +
        "' does not exist. Save one with the Forest Classifier's ModelFileName first.");
    }
    if (S_ISDIR(info.st_mode))
    {
      throw sparsevr::InputError("The forest model '" + this->ModelFileName +
        "' is a folder, not a model file: set ModelFileName to the .svrf file the Forest Classifier saved.");
    }
    const long long mtime = static_cast<long long>(info.st_mtim.tv_sec) * 1000000000LL + info.st_mtim.tv_nsec;
    if (!cache.model || cache.file != this->ModelFileName || cache.fileTime != mtime ||
      cache.fileSize != static_cast<long long>(info.st_size))
    {
      cache.model.reset();
      cache.codes = vtkForestHelpers::Codes();
      cache.model = std::make_shared<sparsevr::forest::ForestModel>(sparsevr::forest::loadModel(this->ModelFileName));
      cache.file = this->ModelFileName;
      cache.fileTime = mtime;
      cache.fileSize = static_cast<long long>(info.st_size);
      cache.modelGeneration = cache.nextGeneration++;
    }
    const sparsevr::forest::ForestModel& model = *cache.model;

    // the model's features, by name
    const std::vector<std::string>& wanted = model.quantiser.names;
    const auto marked = vtkForestHelpers::MarkedFeatureNames(input);
    std::vector<std::string> offered;
    for (const auto& name : wanted)
    {
      vtkDataArray* a = input->GetPointData()->GetArray(name.c_str());
      if (a && a->GetNumberOfComponents() == 1)
      {
        offered.push_back(name);
      }
    }
    if (offered.size() != wanted.size())
    {
      // name what the model misses, and what the input offers instead
      std::vector<std::string> candidates = offered;
      for (const auto& name : marked)
      {
        if (std::find(wanted.begin(), wanted.end(), name) == wanted.end())
        {
          candidates.push_back(name);
        }
      }
      model.checkFeatures(candidates);
    }
    std::ostringstream unused;
    std::size_t unusedCount = 0;
    for (const auto& name : marked)
    {
      if (std::find(wanted.begin(), wanted.end(), name) == wanted.end())
      {
        unused << (unusedCount++ ? ", " : " ") << name;
      }
    }
    if (unusedCount)
    {
      vtkWarningMacro("The input has " << unusedCount << " feature array(s) the forest was not trained on;"
        << " they are ignored:" << unused.str() << ".");
    }
    vtkForestHelpers::Features features;
    std::string error;
    if (!vtkForestHelpers::CollectFeatures(input, wanted, features, error))
    {
      throw sparsevr::InputError(error);
    }
    // memory guard: 8-bit codes per feature, then float probabilities per class, Label,
    // Confidence and Uncertainty per voxel
    const std::size_t perVoxel = wanted.size() + 4 * (static_cast<std::size_t>(model.numberOfClasses) + 3);
    sparsevr::requireMemory(sparsevr::bytesFor(voxels, perVoxel), "Apply Forest",
      std::to_string(voxels) + " voxels, " + std::to_string(perVoxel) + " bytes each for the 8-bit codes of " +
        std::to_string(wanted.size()) + " features and the output arrays",
      "Classify a smaller volume (Extract Subset) or free memory.");

    vtkSparseVRKernelProgress progress(this);
    const sparsevr::ProgressRange range(&progress);
    if (!vtkForestHelpers::SameData(cache.codes, features) || cache.codes.quantiserOwner != cache.modelGeneration)
    {
      cache.codes = vtkForestHelpers::Codes();
      cache.codes.codes.resize(voxels * wanted.size());
      model.quantiser.encode(features.columns, 0, voxels, cache.codes.codes.data(), range.sub(0.0, 0.25));
      cache.codes.names = features.names;
      cache.codes.key = features.key;
      cache.codes.voxels = voxels;
      cache.codes.quantiserOwner = cache.modelGeneration;
    }
    const auto names = vtkForestHelpers::CompleteClassNames(model.classNames, model.numberOfClasses);
    vtkForestHelpers::Prediction prediction;
    const auto start = std::chrono::steady_clock::now();
    const auto out = prediction.Allocate(voxels, names);
    sparsevr::forest::predict(model, cache.codes.codes.data(), voxels, out, range.sub(0.25, 1.0));
    prediction.CacheRanges();
    prediction.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    output->ShallowCopy(input);
    prediction.Attach(output);
    vtkFieldData* fd = output->GetFieldData();
    vtkSparseVRDataUtilities::SetLabelNames(fd, names);
    vtkForestHelpers::AddModelFieldData(fd, model);
    vtkForestHelpers::AddValue(fd, "PredictSeconds", prediction.seconds);
  }
  catch (const sparsevr::InputError& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  catch (const sparsevr::Cancelled&)
  {
    output->Initialize();
    return 1;
  }
  catch (const std::bad_alloc&)
  {
    this->Cached.reset(new Cache);
    vtkErrorMacro("Apply Forest ran out of memory. Use a smaller volume.");
    return 0;
  }
  return 1;
}
