#include "vtkApplyForest.h"

#include "vtkForestHelpers.h"
#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRKernelProgress.h"
#include "vtkSparseVRParallel.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include "common/Errors.h"
#include "common/Memory.h"
#include "forest/DistributedForest.h"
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
  os << indent << "ProbabilityPrecision: " << this->ProbabilityPrecision << "\n";
}

int vtkApplyForest::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  const auto comm = vtkSparseVRParallel::ForRequest(outputVector->GetInformationObject(0));
  if (!vtkSparseVRParallel::Agree(*comm, this,
        !input || !output ? "Apply Forest needs image data (vtkImageData) with feature arrays as input."
          : this->ModelFileName.empty() ? "Apply Forest needs a model file: set ModelFileName to a file the Forest "
                                          "Classifier saved (its ModelFileName)."
                                        : vtkForestHelpers::CheckPrecision(this->ProbabilityPrecision, "Apply Forest")))
  {
    return vtkSparseVRParallel::Failed(*comm, { output });
  }
  const std::size_t voxels = static_cast<std::size_t>(input->GetNumberOfPoints());
  Cache& cache = *this->Cached;
  std::string error;
  try
  {
    // 1. the model, read on rank 0 (the file may exist there only) again when the file changes,
    // and sent to the other ranks
    std::string changed;
    if (comm->rank() == 0)
    {
      try
      {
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
          cache.model =
            std::make_shared<sparsevr::forest::ForestModel>(sparsevr::forest::loadModel(this->ModelFileName));
          cache.file = this->ModelFileName;
          cache.fileTime = mtime;
          cache.fileSize = static_cast<long long>(info.st_size);
          changed = "changed";
        }
      }
      catch (const sparsevr::InputError& e)
      {
        changed = std::string("!") + e.what();
      }
    }
    comm->broadcast(changed, 0);
    if (!changed.empty() && changed[0] == '!')
    {
      cache.model.reset();
      throw sparsevr::InputError(changed.substr(1));
    }
    if (comm->anyTrue(!changed.empty() || !cache.model))
    {
      if (!cache.model)
      {
        cache.model = std::make_shared<sparsevr::forest::ForestModel>();
      }
      if (comm->size() > 1)
      {
        sparsevr::forest::broadcastModel(*cache.model, *comm);
      }
      cache.codes = vtkForestHelpers::Codes();
      cache.modelGeneration = cache.nextGeneration++;
    }
    const sparsevr::forest::ForestModel& model = *cache.model;

    // 2. the model's features, by name
    const std::vector<std::string>& wanted = model.quantiser.names;
    const auto marked = vtkSparseVRParallel::FirstNonEmpty(*comm, vtkForestHelpers::MarkedFeatureNames(input));
    std::ostringstream unused;
    std::size_t unusedCount = 0;
    for (const auto& name : marked)
    {
      if (std::find(wanted.begin(), wanted.end(), name) == wanted.end())
      {
        unused << (unusedCount++ ? ", " : " ") << name;
      }
    }
    vtkForestHelpers::Features features;
    std::string local, precisionNotice;
    bool bytes = false;
    if (voxels > 0)
    {
      try
      {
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
        if (!vtkForestHelpers::CollectFeatures(input, wanted, features, local))
        {
          throw sparsevr::InputError(local);
        }
        // memory guard: 8-bit codes per feature, then the probabilities per class, Label,
        // Confidence and Uncertainty per voxel (in float or in 8 bits)
        bytes = vtkForestHelpers::RequireClassificationMemory(this->ProbabilityPrecision, "Apply Forest", voxels,
          static_cast<std::size_t>(model.numberOfClasses), wanted.size(),
          std::to_string(voxels) + " voxels: the 8-bit codes of " + std::to_string(wanted.size()) +
            " features and the output arrays",
          "Classify a smaller volume (Extract Subset) or free memory.", precisionNotice);
      }
      catch (const sparsevr::InputError& e)
      {
        local = e.what();
      }
    }
    comm->raiseIfAny(local);
    bytes = comm->anyTrue(bytes); // one precision on every rank
    vtkSparseVRParallel::Warn(*comm, this, precisionNotice);
    vtkSparseVRParallel::Warn(*comm, this,
      unusedCount ? "The input has " + std::to_string(unusedCount) +
          " feature array(s) the forest was not trained on; they are ignored:" + unused.str() + "."
                  : std::string());

    // 3. codes and prediction of this rank's piece
    vtkSparseVRKernelProgress progress(this, comm->size() == 1);
    const sparsevr::ProgressRange range(&progress);
    if (voxels > 0 &&
      (!vtkForestHelpers::SameData(cache.codes, features) || cache.codes.quantiserOwner != cache.modelGeneration))
    {
      cache.codes = vtkForestHelpers::Codes();
      cache.codes.codes.resize(voxels * wanted.size());
      try
      {
        model.quantiser.encode(features.columns, 0, voxels, cache.codes.codes.data(), range.sub(0.0, 0.25));
      }
      catch (const sparsevr::InputError& e)
      {
        local = e.what();
      }
      cache.codes.names = features.names;
      cache.codes.key = features.key;
      cache.codes.voxels = voxels;
      cache.codes.quantiserOwner = cache.modelGeneration;
    }
    comm->raiseIfAny(local);
    if (comm->size() > 1 && vtkSparseVRParallel::AbortRequested(*comm, this))
    {
      throw sparsevr::Cancelled();
    }
    const auto names = vtkForestHelpers::CompleteClassNames(model.classNames, model.numberOfClasses);
    vtkForestHelpers::Prediction prediction;
    const auto start = std::chrono::steady_clock::now();
    const auto out = prediction.Allocate(voxels, names, bytes);
    if (voxels > 0)
    {
      sparsevr::forest::predict(model, cache.codes.codes.data(), voxels, out, range.sub(0.25, 1.0));
    }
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
    error = e.what();
  }
  catch (const sparsevr::Cancelled&)
  {
    output->Initialize();
    return 1;
  }
  catch (const std::bad_alloc&)
  {
    this->Cached.reset(new Cache);
    error = "Apply Forest ran out of memory. Use a smaller volume.";
  }
  if (!vtkSparseVRParallel::Agree(*comm, this, error))
  {
    return vtkSparseVRParallel::Failed(*comm, { output });
  }
  return 1;
}
