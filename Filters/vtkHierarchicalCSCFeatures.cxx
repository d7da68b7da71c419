#include "vtkHierarchicalCSCFeatures.h"

#include "vtkFeatureFamilyChoice.h"
#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRParallel.h"
#include "vtkSparseVRKernelProgress.h"
#include "vtkSparseVRKeys.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include "common/Errors.h"
#include "common/MappedBuffer.h"
#include "common/Memory.h"
#include "csc/BlockwiseCoding.h"
#include "csc/CodingPlan.h"
#include "csc/FriendlyGrid.h"
#include "csc/HierarchicalCSC.h"
#include "csc/ModelChoice.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <new>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkHierarchicalCSCFeatures);

namespace
{
vtkSmartPointer<vtkDoubleArray> doubles(const std::string& name, const std::vector<double>& values)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name.c_str());
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    a->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  return a;
}

vtkSmartPointer<vtkIntArray> ints(const std::string& name, const std::vector<int>& values)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name.c_str());
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    a->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  return a;
}

// Reads one level's atoms from an image block: point arrays Atom_0 ... Atom_{K-1}.
bool readLevel(vtkImageData* block, int level, sparsevr::csc::Dictionary& d, std::string& error)
{
  std::ostringstream msg;
  int dims[3];
  block->GetDimensions(dims);
  vtkPointData* pd = block->GetPointData();
  int count = 0;
  while (pd->GetArray(("Atom_" + std::to_string(count)).c_str()))
  {
    ++count;
  }
  if (count == 0)
  {
    msg << "Dictionary level " << level << " has no point arrays Atom_0, Atom_1, ...: give the Dictionary "
        << "output of a Hierarchical CSC Features filter (or image blocks with arrays of those names).";
    error = msg.str();
    return false;
  }
  d = sparsevr::csc::Dictionary(count, { dims[0], dims[1], dims[2] });
  for (int k = 0; k < count; ++k)
  {
    vtkDataArray* a = pd->GetArray(("Atom_" + std::to_string(k)).c_str());
    if (a->GetNumberOfComponents() != 1 || a->GetNumberOfTuples() != static_cast<vtkIdType>(d.supportCount()))
    {
      msg << "Dictionary level " << level << ", array Atom_" << k << " must hold one value per voxel of the "
          << dims[0] << "x" << dims[1] << "x" << dims[2] << " block.";
      error = msg.str();
      return false;
    }
    for (std::size_t i = 0; i < d.supportCount(); ++i)
    {
      const double v = a->GetComponent(static_cast<vtkIdType>(i), 0);
      if (!std::isfinite(v))
      {
        msg << "Dictionary level " << level << ", array Atom_" << k << " holds a non-finite value.";
        error = msg.str();
        return false;
      }
      d.atom(k)[i] = static_cast<float>(v);
    }
  }
  return true;
}
// Per feature array, 1 when it is nonzero somewhere in `voxels` voxels.
std::vector<double> arraysInUse(const std::vector<float*>& features, std::size_t voxels)
{
  std::vector<double> used(features.size(), 0.0);
  for (std::size_t f = 0; f < features.size(); ++f)
  {
    used[f] = std::any_of(features[f], features[f] + voxels, [](float v) { return v != 0.0f; }) ? 1.0 : 0.0;
  }
  return used;
}

std::string unusedAtomsNotice(
  const std::vector<double>& used, const std::vector<std::string>& names, const sparsevr::csc::HierarchicalParameters& p)
{
  // an atom's arrays (raw, pooled) are zero together: look at the first of each atom's
  const std::size_t perLevel = used.size() / static_cast<std::size_t>(std::max(1, p.levels));
  // An atom the coding never uses gives a feature array that is zero everywhere: useless to the
  // forest, and a sign that the dictionary is larger than the volume's structure needs.
  std::ostringstream unused;
  int total = 0;
  for (int m = 0; m < p.levels; ++m)
  {
    int count = 0;
    std::string first;
    for (int k = 0; k < p.atoms; ++k)
    {
      const std::size_t j = static_cast<std::size_t>(m) * perLevel + static_cast<std::size_t>(k);
      if (used[j] == 0.0)
      {
        if (count++ == 0)
        {
          first = names[j];
        }
      }
    }
    if (count > 0)
    {
      unused << (total ? "; " : "") << "level " << m + 1 << ": " << count << " of " << p.atoms << " (e.g. " << first
             << ")";
      total += count;
    }
  }
  if (total == 0)
  {
    return std::string();
  }
  std::ostringstream notice;
  notice << total << " of the " << p.levels * p.atoms
         << " atoms are unused: their feature arrays are zero everywhere (" << unused.str()
         << "). Use fewer AtomsPerLevel (the atoms in use suffice for this volume), or a smaller Lambda (now "
         << p.lambda << ") so that more atoms take part.";
  return notice.str();
}

} // namespace

vtkHierarchicalCSCFeatures::vtkHierarchicalCSCFeatures()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
  this->ScalarsName = vtkSparseVRDataUtilities::IntensityArrayName();
  const sparsevr::csc::HierarchicalParameters d = sparsevr::csc::filterDefaults();
  this->Levels = d.levels;
  this->AtomsPerLevel = d.atoms;
  this->FilterSizes = d.filterSizes;
  this->Lambda = d.lambda;
  this->Rho = d.rho;
  this->Relaxation = d.relaxation;
  this->LearningIterations = d.learningIterations;
  this->CodingIterations = d.codingIterations;
  this->Tolerance = d.tolerance;
  this->BlackoutFraction = d.blackoutFraction;
  this->Boundary = d.boundary == sparsevr::csc::Boundary::Padded ? PADDED : CIRCULAR;
  this->LevelResolution = d.levelResolution == sparsevr::csc::LevelResolution::Pyramid ? PYRAMID : FULL;
  this->Responses = static_cast<int>(d.responses);
  this->InitialAtoms = d.patchInitialisation ? PATCHES : RANDOM;
  this->Normalize = d.normalize;
  this->Hierarchical = d.hierarchical;
  this->RandomSeed = static_cast<int>(d.seed);
  this->LearningVoxels = static_cast<int>(d.learningVoxels);
}

void vtkHierarchicalCSCFeatures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ScalarsName: " << this->ScalarsName << "\n";
  os << indent << "Levels: " << this->Levels << "\n";
  os << indent << "AtomsPerLevel: " << this->AtomsPerLevel << "\n";
  os << indent << "FilterSizes:";
  for (int s : this->FilterSizes)
  {
    os << " " << s;
  }
  os << "\n";
  os << indent << "Lambda: " << this->Lambda << "\n";
  os << indent << "Rho: " << this->Rho << "\n";
  os << indent << "Relaxation: " << this->Relaxation << "\n";
  os << indent << "LearningIterations: " << this->LearningIterations << "\n";
  os << indent << "CodingIterations: " << this->CodingIterations << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "BlackoutFraction: " << this->BlackoutFraction << "\n";
  os << indent << "Boundary: " << (this->Boundary == PADDED ? "Padded" : "Circular") << "\n";
  os << indent << "LevelResolution: " << (this->LevelResolution == PYRAMID ? "Pyramid" : "Full") << "\n";
  os << indent << "InitialAtoms: " << (this->InitialAtoms == PATCHES ? "Patches" : "Random") << "\n";
  os << indent << "Responses: " << (this->Responses == RAW ? "Raw" : (this->Responses == POOLED ? "Pooled" : "Raw and Pooled"))
     << "\n";
  os << indent << "Normalize: " << this->Normalize << "\n";
  os << indent << "Hierarchical: " << this->Hierarchical << "\n";
  os << indent << "Auto: " << this->Auto << "\n";
  os << indent << "AppendPosition: " << this->AppendPosition << "\n";
  os << indent << "SeedArray: " << this->SeedArray << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "LearningVoxels: " << this->LearningVoxels << "\n";
  os << indent << "BlockVoxels: " << this->BlockVoxels << "\n";
  os << indent << "BlockHalo: " << this->BlockHalo << "\n";
  os << indent << "DistributedCoding: " << (this->DistributedCoding == SLABS ? "Slabs" : "Blocks") << "\n";
  os << indent << "FeatureFolder: " << this->FeatureFolder << "\n";
}

void vtkHierarchicalCSCFeatures::SetNumberOfFilterSizes(int n)
{
  if (n >= 0 && n != static_cast<int>(this->FilterSizes.size()))
  {
    this->FilterSizes.resize(static_cast<std::size_t>(n), 7);
    this->Modified();
  }
}

void vtkHierarchicalCSCFeatures::SetFilterSize(int level, int size)
{
  if (level < 0)
  {
    return;
  }
  if (level >= static_cast<int>(this->FilterSizes.size()))
  {
    this->FilterSizes.resize(static_cast<std::size_t>(level) + 1, 7);
  }
  if (this->FilterSizes[static_cast<std::size_t>(level)] != size)
  {
    this->FilterSizes[static_cast<std::size_t>(level)] = size;
    this->Modified();
  }
}

int vtkHierarchicalCSCFeatures::GetFilterSize(int level) const
{
  return level >= 0 && level < static_cast<int>(this->FilterSizes.size())
    ? this->FilterSizes[static_cast<std::size_t>(level)]
    : 0;
}

void vtkHierarchicalCSCFeatures::AddFilterSize(int size)
{
  this->FilterSizes.push_back(size);
  this->Modified();
}

void vtkHierarchicalCSCFeatures::RemoveAllFilterSizes()
{
  if (!this->FilterSizes.empty())
  {
    this->FilterSizes.clear();
    this->Modified();
  }
}

vtkImageData* vtkHierarchicalCSCFeatures::GetOutput()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkMultiBlockDataSet* vtkHierarchicalCSCFeatures::GetDictionaryOutput()
{
  return vtkMultiBlockDataSet::SafeDownCast(this->GetOutputDataObject(1));
}

void vtkHierarchicalCSCFeatures::SetInputData(vtkDataObject* input)
{
  this->SetInputDataInternal(0, input);
}

void vtkHierarchicalCSCFeatures::SetDictionaryConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkHierarchicalCSCFeatures::SetDictionaryData(vtkDataObject* dictionary)
{
  this->SetInputDataInternal(1, dictionary);
}

void vtkHierarchicalCSCFeatures::SetSeedsConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(2, output);
}

int vtkHierarchicalCSCFeatures::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    return 1;
  }
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkHierarchicalCSCFeatures::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkMultiBlockDataSet");
  return 1;
}

vtkTypeBool vtkHierarchicalCSCFeatures::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    return this->RequestInformation(request, inputVector, outputVector);
  }
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    return this->RequestUpdateExtent(request, inputVector, outputVector);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    const int done = this->RequestData(request, inputVector, outputVector);
    this->MarkDictionaryMadeForFeatureRequest(outputVector);
    return done;
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkHierarchicalCSCFeatures::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* features = outputVector->GetInformationObject(0);
  if (!vtkImageData::SafeDownCast(features->Get(vtkDataObject::DATA_OBJECT())))
  {
    vtkNew<vtkImageData> image;
    features->Set(vtkDataObject::DATA_OBJECT(), image);
  }
  vtkInformation* dictionary = outputVector->GetInformationObject(1);
  if (!vtkMultiBlockDataSet::SafeDownCast(dictionary->Get(vtkDataObject::DATA_OBJECT())))
  {
    vtkNew<vtkMultiBlockDataSet> blocks;
    dictionary->Set(vtkDataObject::DATA_OBJECT(), blocks);
  }
  return 1;
}

int vtkHierarchicalCSCFeatures::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // the executive copies the image's information to both outputs; the dictionary is no image
  vtkInformation* dictionary = outputVector->GetInformationObject(1);
  dictionary->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  dictionary->Remove(vtkDataObject::SPACING());
  dictionary->Remove(vtkDataObject::ORIGIN());
  (void)inputVector;
  return 1;
}

void vtkHierarchicalCSCFeatures::MarkDictionaryMadeForFeatureRequest(vtkInformationVector* outputVector)
{
  // On N ranks ParaView updates the two output ports one after the other and asks the dictionary
  // port (it has no extent) for ghost levels, the features port for none. The executive marks both
  // outputs as made with the features' ghost levels, and the dictionary's request then ran the
  // whole coding a second time (measured: twice per update on 2 ranks). Every rank holds the whole
  // dictionary, so it meets any ghost-level request; saying so lets one execution serve both.
  vtkDataObject* dictionary = outputVector->GetInformationObject(1)->Get(vtkDataObject::DATA_OBJECT());
  if (dictionary)
  {
    dictionary->GetInformation()->Set(vtkDataObject::DATA_NUMBER_OF_GHOST_LEVELS(), AllGhostLevels);
  }
}

int vtkHierarchicalCSCFeatures::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole input is asked for, so its ghost levels carry nothing; a request of the dictionary
  // port (ParaView asks it for ghost levels) must not make the source upstream run again.
  for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
  {
    for (int c = 0; c < inputVector[port]->GetNumberOfInformationObjects(); ++c)
    {
      inputVector[port]->GetInformationObject(c)->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    }
  }
  // coding couples every voxel with every other: the whole volume is needed
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  if (in && in->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    in->Set(vtkStreamingDemandDrivenPipeline::EXACT_EXTENT(), 1);
  }
  if (inputVector[1]->GetNumberOfInformationObjects() > 0)
  {
    vtkInformation* d = inputVector[1]->GetInformationObject(0);
    d->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT());
    if (d->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      d->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        d->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  // Auto validates on every seed: the whole seed volume
  vtkInformation* seeds = inputVector[2]->GetInformationObject(0);
  if (seeds && seeds->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    seeds->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      seeds->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    seeds->Set(vtkStreamingDemandDrivenPipeline::EXACT_EXTENT(), 1);
  }
  return 1;
}

namespace
{
std::string checkScalars(vtkImageData* input, const sparsevr::Extent& whole, const std::string& name, vtkDataArray*& scalars)
{
  std::string error;
  std::size_t counted = 0;
  if (!vtkSparseVRDataUtilities::CheckedVoxelCount(input, "The input volume", counted, error))
  {
    return error;
  }
  scalars = vtkSparseVRDataUtilities::GetNamedPointArray(
    input, name, "Scalars", vtkSparseVRDataUtilities::ArrayRole::Data, error);
  if (!scalars)
  {
    return error;
  }
  long long firstBad = -1;
  if (!vtkSparseVRDataUtilities::AllFinite(scalars, firstBad))
  {
    std::ostringstream msg;
    msg << "The scalars hold a non-finite value (NaN or infinity) at voxel "
        << vtkSparseVRParallel::WholeVoxel(input, firstBad, whole)
        << ": CSC needs finite values; replace them first (e.g. with a Calculator filter).";
    return msg.str();
  }
  return std::string();
}

// The optional Dictionary input as levels; `error` says what is wrong with it.
std::vector<sparsevr::csc::Dictionary> readDictionaryInput(vtkDataObject* given, std::string& error)
{
  std::vector<sparsevr::csc::Dictionary> levels;
  if (auto* image = vtkImageData::SafeDownCast(given))
  {
    if (image->GetNumberOfPoints() == 0)
    {
      return levels;
    }
    levels.emplace_back();
    if (!readLevel(image, 1, levels.back(), error))
    {
      levels.clear();
    }
  }
  else if (auto* blocks = vtkMultiBlockDataSet::SafeDownCast(given))
  {
    for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
    {
      auto* image = vtkImageData::SafeDownCast(blocks->GetBlock(b));
      if (!image)
      {
        error = "Block " + std::to_string(b) + " of the Dictionary input is not image data: the Dictionary input "
                "takes one vtkImageData block of atoms per level.";
        return {};
      }
      if (image->GetNumberOfPoints() == 0)
      {
        return {}; // a rank without the dictionary (it lives on rank 0)
      }
      levels.emplace_back();
      if (!readLevel(image, static_cast<int>(b) + 1, levels.back(), error))
      {
        return {};
      }
    }
  }
  else if (given)
  {
    error = "The Dictionary input must be a multiblock of image blocks (one per level) or one image.";
  }
  return levels;
}

// Every rank gets the dictionary of the first rank whose Dictionary input holds one.
std::vector<sparsevr::csc::Dictionary> shareDictionary(
  sparsevr::Communicator& comm, const std::vector<sparsevr::csc::Dictionary>& local)
{
  if (comm.size() == 1)
  {
    return local;
  }
  sparsevr::ByteWriter out;
  out.put(static_cast<std::uint64_t>(local.size()));
  for (const auto& d : local)
  {
    out.put(d.count).put(d.support[0]).put(d.support[1]).put(d.support[2]).putVector(d.atoms);
  }
  for (const std::string& bytes : comm.allGather(out.bytes()))
  {
    sparsevr::ByteReader in(bytes);
    const std::uint64_t n = in.get<std::uint64_t>();
    if (n == 0)
    {
      continue;
    }
    std::vector<sparsevr::csc::Dictionary> levels(static_cast<std::size_t>(n));
    for (auto& d : levels)
    {
      d.count = in.get<int>();
      for (int& v : d.support)
      {
        v = in.get<int>();
      }
      d.atoms = in.getVector<float>();
    }
    return levels;
  }
  return {};
}

void freeMapped(void* pointer)
{
  sparsevr::MappedBuffer::free(pointer);
}

// A float feature array of n values, in memory or (folder not empty) in a file of that folder.
vtkSmartPointer<vtkFloatArray> featureArray(const std::string& name, std::size_t n, const std::string& folder)
{
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name.c_str());
  if (folder.empty())
  {
    a->SetNumberOfTuples(static_cast<vtkIdType>(n));
  }
  else if (n > 0)
  {
    sparsevr::MappedBuffer buffer(folder, n * sizeof(float));
    a->SetArray(static_cast<float*>(buffer.detach()), static_cast<vtkIdType>(n), 0,
      vtkAbstractArray::VTK_DATA_ARRAY_USER_DEFINED);
    // after SetArray: VTK 9.2's SetArray gives user-defined memory free() (vtkAOSDataArrayTemplate.txx)
    a->SetArrayFreeFunction(&freeMapped);
  }
  vtkSparseVRKeys::MarkAsFeature(a);
  return a;
}

// Field data per level (prefix CSC_L<m>_): the histories and figures of its report; the
// penalty's histories only when it was adaptive.
void addLevelReports(vtkFieldData* fd, const std::vector<sparsevr::csc::LevelReport>& reports, bool adaptive)
{
  for (std::size_t m = 0; m < reports.size(); ++m)
  {
    const sparsevr::csc::LevelReport& r = reports[m];
    const std::string prefix = "CSC_L" + std::to_string(m + 1) + "_";
    std::vector<vtkSmartPointer<vtkAbstractArray>> level = {
      doubles(prefix + "LearningObjective", r.learningObjective),
      doubles(prefix + "LearningPrimalResidual", r.learningPrimal),
      doubles(prefix + "LearningDualResidual", r.learningDual),
      doubles(prefix + "UpdateDataFidelity", r.updateFidelity),
      doubles(prefix + "UpdatePrimalResidual", r.updatePrimal),
      doubles(prefix + "UpdateDualResidual", r.updateDual),
      doubles(prefix + "CodingObjective", r.codingObjective),
      doubles(prefix + "CodingPrimalResidual", r.codingPrimal),
      doubles(prefix + "CodingDualResidual", r.codingDual),
      ints(prefix + "Iterations", { r.learningIterations, r.codingIterations }),
      doubles(prefix + "Seconds", { r.learningSeconds, r.codingSeconds }),
      doubles(prefix + "FinalObjective", { r.finalObjective }),
      doubles(prefix + "LambdaMax", { r.lambdaMax }),
      ints(prefix + "Converged", { r.converged ? 1 : 0 }),
      doubles(prefix + "InputScale", { r.inputMean, r.inputScale }),
      ints(prefix + "LearningGrid", { r.learningGrid[0], r.learningGrid[1], r.learningGrid[2] }),
      ints(prefix + "CodingGrid", { r.codingGrid[0], r.codingGrid[1], r.codingGrid[2] }),
      ints(prefix + "LearningCells", { r.learningCells }),
    };
    if (adaptive)
    {
      level.push_back(doubles(prefix + "LearningRho", r.learningRho));
      level.push_back(doubles(prefix + "UpdateRho", r.updateRho));
      level.push_back(doubles(prefix + "CodingRho", r.codingRho));
    }
    for (auto& a : level)
    {
      fd->RemoveArray(a->GetName());
      fd->AddArray(a);
    }
  }
}

// The dictionary output: one image block per level (Level1, ...) with the atoms centred on the
// origin, their voxels of the size they were coded at (the volume's spacing times 2^(m-1) for a
// Pyramid level m); a rank that does not hold the atoms (on N ranks, all but rank 0) leaves its
// blocks empty, so gathering the ranks' outputs shows them once.
void writeDictionary(vtkMultiBlockDataSet* dictionaryOut, const std::vector<sparsevr::csc::Dictionary>& dictionaries,
  const sparsevr::csc::HierarchicalCSC& csc, const double volumeSpacing[3], bool holdsAtoms)
{
  dictionaryOut->Initialize();
  dictionaryOut->SetNumberOfBlocks(static_cast<unsigned int>(dictionaries.size()));
  for (std::size_t m = 0; m < dictionaries.size(); ++m)
  {
    const sparsevr::csc::Dictionary& d = dictionaries[m];
    vtkNew<vtkImageData> block;
    const double factor = static_cast<double>(1 << csc.levelShift(static_cast<int>(m)));
    const double spacing[3] = { volumeSpacing[0] * factor, volumeSpacing[1] * factor, volumeSpacing[2] * factor };
    if (holdsAtoms)
    {
      block->SetDimensions(d.support[0], d.support[1], d.support[2]);
      block->SetSpacing(spacing);
      block->SetOrigin(-(d.support[0] / 2) * spacing[0], -(d.support[1] / 2) * spacing[1],
        -(d.support[2] / 2) * spacing[2]);
      for (int k = 0; k < d.count; ++k)
      {
        vtkNew<vtkFloatArray> atom;
        atom->SetName(("Atom_" + std::to_string(k)).c_str());
        atom->SetNumberOfTuples(static_cast<vtkIdType>(d.supportCount()));
        std::copy(d.atom(k), d.atom(k) + d.supportCount(), atom->GetPointer(0));
        block->GetPointData()->AddArray(atom);
        if (k == 0)
        {
          block->GetPointData()->SetActiveScalars(atom->GetName());
        }
      }
    }
    dictionaryOut->SetBlock(static_cast<unsigned int>(m), block);
    dictionaryOut->GetMetaData(static_cast<unsigned int>(m))
      ->Set(vtkCompositeDataSet::NAME(), ("Level" + std::to_string(m + 1)).c_str());
  }
}

} // namespace

// One execution of RequestData: what its steps share. Each step returns false when the
// request ends there, with what RequestData returns in Status (a failure agreed by every rank,
// an abort, or the input alone when Auto finds CSC not worth computing).
struct vtkHierarchicalCSCFeatures::Run
{
  Run(vtkHierarchicalCSCFeatures* filter, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
    : F(filter)
    , InputVector(inputVector)
    , InInfo(inputVector[0]->GetInformationObject(0))
    , OutInfo(outputVector->GetInformationObject(0))
    , Input(vtkImageData::GetData(inputVector[0]))
    , Output(vtkImageData::GetData(outputVector, 0))
    , DictionaryOut(vtkMultiBlockDataSet::GetData(outputVector, 1))
    , Comm(vtkSparseVRParallel::ForRequest(OutInfo))
    , Distributed(Comm->size() > 1)
    , Progress(filter, !Distributed)
    , Range(&Progress)
  {
  }

  vtkHierarchicalCSCFeatures* F;
  vtkInformationVector** InputVector;
  vtkInformation* InInfo;
  vtkInformation* OutInfo;
  vtkImageData* Input;
  vtkImageData* Output;
  vtkMultiBlockDataSet* DictionaryOut;
  std::unique_ptr<sparsevr::Communicator> Comm;
  const bool Distributed;
  vtkSparseVRKernelProgress Progress;
  const sparsevr::ProgressRange Range;
  int Status = 1;

  std::string Error;
  vtkDataArray* Scalars = nullptr;
  sparsevr::PieceLayout Layout;
  sparsevr::csc::HierarchicalParameters P;
  // what this rank holds (DataExtent), codes (Piece) and the volume it is a piece of (Whole)
  sparsevr::Extent DataExtent, Piece, Whole;
  std::vector<float> Converted;
  const float* Data = nullptr;
  // Boundary Circular on a length that is not FFT-friendly: what this rank codes and holds
  // before the extension to the friendly grid (csc/FriendlyGrid.h), and the extended input
  sparsevr::Extent OutputPiece, OutputDataExtent;
  std::vector<float> Extended;
  vtkDataObject* Given = nullptr;
  vtkFeatureFamilyChoice Family;
  bool ChoosingFamilies = false;
  double Choosing = 0.0;
  std::vector<std::string> AutoReasons;
  std::unique_ptr<sparsevr::csc::HierarchicalCSC> CSC;
  std::vector<sparsevr::csc::Dictionary> GivenLevels;
  sparsevr::csc::CodingPlan Plan;
  std::vector<vtkSmartPointer<vtkFloatArray>> Arrays;
  std::vector<float*> Pointers;
  std::vector<std::string> Names;
  std::vector<sparsevr::csc::Dictionary> Dictionaries;
  std::vector<sparsevr::csc::LevelReport> Reports;
  int Blocks = 0;

  // every rank learns whether any failed; false (the request ends) when one did
  bool agree(const std::string& error)
  {
    if (vtkSparseVRParallel::Agree(*this->Comm, this->F, error))
    {
      return true;
    }
    this->Status = vtkSparseVRParallel::Failed(*this->Comm, { this->Output, this->DictionaryOut });
    return false;
  }

  // an abort leaves empty outputs and no error
  bool aborted()
  {
    vtkSparseVRParallel::MarkAborted(*this->Comm, this->F);
    this->Output->Initialize();
    this->DictionaryOut->Initialize();
    this->Status = 1;
    return false;
  }

  // every rank checks its piece, the volume must not be empty
  bool checkInput()
  {
    std::string& error = this->Error;
    if (!this->Input || !this->Output || !this->DictionaryOut)
    {
      error = "Hierarchical CSC Features needs image data (vtkImageData) as input; resample other data onto an image "
              "first (e.g. with Resample To Image).";
    }
    else if (F->Boundary != CIRCULAR && F->Boundary != PADDED)
    {
      error = "Boundary must be 0 (Circular) or 1 (Padded); got " + std::to_string(F->Boundary) + ".";
    }
    else if (F->Auto < AUTO_OFF || F->Auto > AUTO_CHEAPEST_MODELS)
    {
      error = "Auto must be 0 (Off), 1 (Model size) or 2 (Cheapest models); got " + std::to_string(F->Auto) + ".";
    }
    else if (F->LevelResolution != FULL && F->LevelResolution != PYRAMID)
    {
      error = "LevelResolution must be 0 (Full) or 1 (Pyramid); got " + std::to_string(F->LevelResolution) + ".";
    }
    else if (F->LearningVoxels < 4096)
    {
      error = "LearningVoxels must be at least 4096 (a 16x16x16 block); got " + std::to_string(F->LearningVoxels) + ".";
    }
    else if (F->Responses < RAW || F->Responses > RAW_AND_POOLED)
    {
      error = "Responses must be 0 (Raw), 1 (Pooled) or 2 (Raw and Pooled); got " + std::to_string(F->Responses) + ".";
    }
    else if (F->InitialAtoms != RANDOM && F->InitialAtoms != PATCHES)
    {
      error = "InitialAtoms must be 0 (Random) or 1 (Patches); got " + std::to_string(F->InitialAtoms) + ".";
    }
    else if (this->Input->GetNumberOfPoints() > 0)
    {
      error = checkScalars(this->Input, vtkSparseVRParallel::WholeExtent(this->InInfo, this->Input), F->ScalarsName,
        this->Scalars);
    }
    if (!this->agree(error))
    {
      return false;
    }
    this->Layout = vtkSparseVRParallel::Layout(*this->Comm, this->InInfo, this->Input);
    return this->agree(this->Comm->allReduceSum(this->Layout.ownedCount()) == 0 ? "The input image is empty." : "");
  }

  // the properties as the kernel's parameters, the extents and the scalars as floats
  bool readParameters()
  {
    sparsevr::csc::HierarchicalParameters& p = this->P;
    p.levels = F->Levels;
    p.atoms = F->AtomsPerLevel;
    p.filterSizes = F->FilterSizes;
    p.lambda = F->Lambda;
    p.rho = F->Rho;
    p.relaxation = F->Relaxation;
    p.learningIterations = F->LearningIterations;
    p.codingIterations = F->CodingIterations;
    p.tolerance = F->Tolerance;
    p.blackoutFraction = F->BlackoutFraction;
    p.boundary = F->Boundary == PADDED ? sparsevr::csc::Boundary::Padded : sparsevr::csc::Boundary::Circular;
    p.responses = static_cast<sparsevr::csc::Responses>(F->Responses);
    p.levelResolution = static_cast<sparsevr::csc::LevelResolution>(F->LevelResolution);
    p.patchInitialisation = F->InitialAtoms == PATCHES;
    p.normalize = F->Normalize;
    p.hierarchical = F->Hierarchical;
    p.seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(F->RandomSeed));
    p.learningVoxels = static_cast<std::size_t>(F->LearningVoxels);

    this->DataExtent = sparsevr::Extent::fromArray(this->Input->GetExtent());
    this->Piece =
      this->Distributed ? vtkSparseVRParallel::OutputExtent(this->Input, this->OutInfo) : this->DataExtent;
    this->Whole = this->Distributed ? this->Layout.whole() : this->DataExtent;
    const std::size_t voxels = static_cast<std::size_t>(this->Input->GetNumberOfPoints());
    if (this->Scalars && this->Scalars->GetDataType() == VTK_FLOAT)
    {
      this->Data = static_cast<const float*>(this->Scalars->GetVoidPointer(0));
    }
    else if (this->Scalars)
    {
      this->Converted.resize(voxels);
      for (std::size_t i = 0; i < this->Converted.size(); ++i)
      {
        this->Converted[i] = static_cast<float>(this->Scalars->GetComponent(static_cast<vtkIdType>(i), 0));
      }
      this->Data = this->Converted.data();
    }
    this->Given = this->InputVector[1]->GetNumberOfInformationObjects() > 0
      ? vtkDataObject::GetData(this->InputVector[1], 0)
      : nullptr;
    if (this->Comm->anyTrue(F->CheckAbort()))
    {
      return this->aborted(); // an upstream filter was aborted: nothing to code
    }
    return true;
  }

  // Auto with seeds: first whether CSC can add anything to the input's features at all
  bool chooseFamilies()
  {
    vtkImageData* seedsImage = vtkImageData::GetData(this->InputVector[2]);
    const bool cheapest = F->Auto == AUTO_CHEAPEST_MODELS;
    if (cheapest && !seedsImage)
    {
      return this->agree("Auto 2 (Cheapest models) chooses between the input's features alone and them with CSC "
                         "at LevelResolution Pyramid or Full from the strokes, and there is no Seeds input: connect "
                         "the seeds the Forest Classifier trains on, or set Auto to 1 (Model size), which chooses "
                         "the levels, atoms and filter sizes from the volume alone.");
    }
    // On several ranks the seeds and the features under them lie on different ranks, and the
    // validation needs them all on one: not made there (yet), and said so, rather than each rank
    // validating its own piece's seeds
    this->ChoosingFamilies = F->Auto && seedsImage && !this->Distributed;
    if (F->Auto && seedsImage && this->Distributed)
    {
      const std::string notChosen = "On " + std::to_string(this->Comm->size()) +
        " ranks Auto does not choose between the input's features alone and them with CSC (the validation across "
        "stroke slices needs every seed's features on one rank): the CSC features are computed" +
        (cheapest ? std::string(" at LevelResolution ") + (F->LevelResolution == PYRAMID ? "Pyramid" : "Full") +
              " (the property's)."
                  : std::string("."));
      this->AutoReasons.push_back(notChosen);
      vtkSparseVRParallel::Warn(*this->Comm, this->F, notChosen);
    }
    if (!this->ChoosingFamilies)
    {
      return true;
    }
    this->Family.Prepare(this->Input, seedsImage, F->SeedArray, this->Error);
    if (!this->agree(this->Error))
    {
      return false;
    }
    bool cancelled = false;
    try
    {
      this->Family.ChooseBeforeCoding(this->Range.sub(0.0, 0.02), cheapest);
    }
    catch (const sparsevr::Cancelled&)
    {
      cancelled = true;
    }
    if (this->Comm->anyTrue(cancelled))
    {
      return this->aborted();
    }
    if (!this->Comm->anyTrue(this->Family.KeepsCSC()))
    {
      // the input alone, with the reasons why (CSC was not worth computing)
      this->Output->ShallowCopy(this->Input);
      this->Output->GetFieldData()->RemoveArray("AutoModel");
      this->Family.AddFieldData(this->Output->GetFieldData());
      this->DictionaryOut->Initialize();
      this->Status = 1;
      return false;
    }
    if (cheapest)
    {
      this->P.levelResolution = this->Family.Choice().resolution;
    }
    return true;
  }

  // Auto: one choice of levels, atoms and filter sizes for the whole volume
  bool chooseModel()
  {
    if (!F->Auto)
    {
      return true;
    }
    if (this->Given)
    {
      return this->agree(std::string("Auto chooses ") +
        (F->Auto == AUTO_MODEL_SIZE ? "the levels, atoms and filter sizes" : "the level resolution") +
        ", but a Dictionary input fixes them: turn Auto off to code with the given dictionary.");
    }
    if (F->Auto != AUTO_MODEL_SIZE)
    {
      // Cheapest models codes with the properties' model: on the evaluation's cases where
      // Model size coded, its probe's model took 0.97-1.00 of the default's CPU time and lost
      // 0.11 and 0.16 Dice on overlapping letters with 10 atoms (README, "Auto with cheaper
      // models")
      return true;
    }
    this->Choosing = 0.05;
    try
    {
      const sparsevr::csc::ModelChoiceOptions options;
      const sparsevr::csc::ModelChoice choice = this->Distributed
        ? sparsevr::csc::chooseModelAcrossRanks(
            this->Data, this->DataExtent, this->Layout, this->P, options, *this->Comm, this->Range.sub(0.02, this->Choosing))
        : sparsevr::csc::chooseModel(this->Data, this->Piece, this->P, options, this->Range.sub(0.02, this->Choosing));
      this->P = choice.parameters;
      this->AutoReasons.insert(this->AutoReasons.end(), choice.reasons.begin(), choice.reasons.end());
    }
    catch (const sparsevr::InputError& e)
    {
      this->Error = e.what();
    }
    catch (const sparsevr::Cancelled&)
    {
      return this->aborted();
    }
    return this->agree(this->Error);
  }

  // the optional dictionary input, from the first rank that holds it, checked against the settings
  bool readDictionary()
  {
    this->CSC.reset(new sparsevr::csc::HierarchicalCSC(this->P));
    if (this->Given)
    {
      this->GivenLevels = readDictionaryInput(this->Given, this->Error);
      if (!this->agree(this->Error))
      {
        return false;
      }
      this->GivenLevels = shareDictionary(*this->Comm, this->GivenLevels);
      if (!this->agree(this->GivenLevels.empty() ? "The Dictionary input has no blocks: give the Dictionary output "
                                                   "of a Hierarchical CSC Features filter."
                                                 : ""))
      {
        return false;
      }
      this->CSC->setDictionaries(this->GivenLevels);
    }
    try
    {
      this->CSC->validate(this->Whole.dims());
    }
    catch (const sparsevr::InputError& e)
    {
      this->Error = e.what();
    }
    return this->agree(this->Error);
  }

  // Boundary Circular codes periodically over the volume, and a length with a prime factor above
  // 7 makes every Fourier transform slower (csc/FriendlyGrid.h): the volume is coded extended
  // past its high faces by its mirror image to FFT-friendly lengths, on every rank alike, and
  // cropped back in code()
  bool extendToFriendlyGrid()
  {
    this->OutputPiece = this->Piece;
    this->OutputDataExtent = this->DataExtent;
    const sparsevr::Extent extended = sparsevr::csc::friendlyCodingExtent(this->Whole);
    if (this->P.boundary != sparsevr::csc::Boundary::Circular || extended == this->Whole)
    {
      return true;
    }
    // a rank whose piece is thinner than the band cannot fill it from its own voxels (a few
    // planes: only many ranks on a small volume); then no rank extends, and the lengths stay
    if (this->Comm->anyTrue(!sparsevr::csc::holdsMirroredVoxels(this->DataExtent, this->Whole, extended)))
    {
      return true;
    }
    std::vector<sparsevr::Extent> pieces;
    for (int r = 0; r < this->Layout.ranks(); ++r)
    {
      pieces.push_back(sparsevr::csc::extendAtHighFaces(this->Layout.piece(r), this->Whole, extended));
    }
    const sparsevr::Extent data = sparsevr::csc::extendAtHighFaces(this->DataExtent, this->Whole, extended);
    this->Extended.resize(data.count());
    sparsevr::csc::mirrorExtend(this->Data, this->DataExtent, this->Whole, extended, this->Extended.data());
    std::vector<float>().swap(this->Converted);
    this->Data = this->Extended.data();
    this->Layout = sparsevr::PieceLayout(extended, pieces, this->Layout.rank());
    this->Piece = sparsevr::csc::extendAtHighFaces(this->Piece, this->Whole, extended);
    this->DataExtent = data;
    this->Whole = extended;
    return true;
  }

  // the feature arrays of the extended piece cropped to the output piece, one at a time (the
  // plan counted one array more for it)
  void cropToOutputPiece()
  {
    if (this->Piece == this->OutputPiece)
    {
      return;
    }
    for (std::size_t f = 0; f < this->Arrays.size(); ++f)
    {
      auto cropped = featureArray(this->Names[f], this->OutputPiece.count(), F->FeatureFolder);
      sparsevr::csc::copyPart(this->Pointers[f], this->Piece, this->OutputPiece, cropped->GetPointer(0));
      sparsevr::MappedBuffer::release(cropped->GetPointer(0));
      this->Arrays[f] = cropped;
      this->Pointers[f] = cropped->GetPointer(0);
    }
    std::vector<float>().swap(this->Extended);
    this->Piece = this->OutputPiece;
    this->DataExtent = this->OutputDataExtent;
  }

  // whole-volume coding when one process can hold it, else blocks (or this rank's piece)
  bool plan()
  {
    sparsevr::csc::CodingRequest request;
    request.parameters = this->P;
    request.whole = this->Whole;
    request.piece = this->Piece;
    request.inputVoxels = static_cast<std::size_t>(this->Input->GetNumberOfPoints());
    request.convertsInput = this->Scalars && this->Scalars->GetDataType() != VTK_FLOAT;
    if (!this->Extended.empty())
    {
      // the extended float copy, and one feature array of the output piece while cropping
      request.inputVoxels = this->Extended.size() + this->OutputPiece.count();
      request.convertsInput = true;
    }
    request.appendPosition = F->AppendPosition;
    request.distributed = this->Distributed;
    request.rank = this->Comm->rank();
    request.ranks = this->Comm->size();
    request.slabs = F->DistributedCoding == SLABS;
    request.blockHalo = F->BlockHalo;
    request.blockVoxels = static_cast<std::size_t>(F->BlockVoxels);
    request.featureFolder = F->FeatureFolder;
    request.given = this->GivenLevels;
    request.availableBytes = sparsevr::availableMemoryBytes();
    request.folderFreeBytes = F->FeatureFolder.empty() ? 0 : sparsevr::MappedBuffer::freeBytes(F->FeatureFolder);
    if (!F->Normalize)
    {
      double magnitude = 0.0;
      if (this->Scalars)
      {
        const double* range = this->Scalars->GetRange(0);
        magnitude = std::max(std::fabs(range[0]), std::fabs(range[1]));
      }
      request.inputMagnitude = this->Comm->allReduceMax(magnitude);
    }
    this->Plan = sparsevr::csc::planCoding(request);
    if (!this->agree(this->Plan.error))
    {
      return false;
    }
    vtkSparseVRParallel::Warn(*this->Comm, this->F, this->Plan.notice);
    return true;
  }

  // the feature arrays, filled by the plan's coder
  bool code()
  {
    const std::size_t n = this->Piece.count();
    const sparsevr::ProgressRange progress = this->Range.sub(this->Choosing, this->ChoosingFamilies ? 0.98 : 1.0);
    this->Names = sparsevr::csc::featureNames(this->P);
    try
    {
      for (const std::string& name : this->Names)
      {
        auto a = featureArray(name, n, F->FeatureFolder);
        this->Pointers.push_back(a->GetPointer(0));
        this->Arrays.push_back(a);
      }
      if (this->Plan.blockwise())
      {
        sparsevr::csc::BlockwiseOptions options = this->Plan.options;
        if (!F->FeatureFolder.empty())
        {
          // what a block wrote goes to the files, so that memory holds one block's coding
          options.blockWritten = [this]() {
            for (float* p : this->Pointers)
            {
              sparsevr::MappedBuffer::release(p);
            }
          };
        }
        sparsevr::csc::BlockwiseCoding coding(this->P, options);
        coding.setDictionaries(this->GivenLevels);
        // one process codes its input as the whole volume, as whole-volume coding does
        const sparsevr::PieceLayout codingLayout =
          this->Distributed ? this->Layout : sparsevr::PieceLayout(this->DataExtent);
        coding.run(this->Data, this->DataExtent, this->Piece, codingLayout, *this->Comm, this->Pointers, progress,
          [this]() { return this->F->GetAbortExecute() != 0; });
        this->Dictionaries = coding.dictionaries();
        this->Reports = coding.reports();
        this->Blocks = coding.blocks();
      }
      else
      {
        this->CSC->run(this->Data, this->Piece, this->Pointers, progress);
        this->Dictionaries = this->CSC->dictionaries();
        this->Reports = this->CSC->reports();
      }
      this->cropToOutputPiece();
    }
    catch (const sparsevr::InputError& e)
    {
      this->Error = e.what();
    }
    catch (const sparsevr::Cancelled&)
    {
      return this->aborted();
    }
    catch (const std::bad_alloc&)
    {
      this->Error = "Hierarchical CSC Features ran out of memory (its estimate was " +
        sparsevr::formatBytes(static_cast<double>(this->Plan.estimateBytes())) +
        "): close other programs, or use fewer AtomsPerLevel, fewer Levels or Boundary Circular.";
    }
    catch (const std::exception& e)
    {
      this->Error = std::string("Hierarchical CSC Features failed: ") + e.what();
    }
    return this->agree(this->Error);
  }

  // this rank's piece of the input with the feature arrays (and positions) added
  void attachFeatures()
  {
    const std::size_t n = this->Piece.count();
    std::vector<double> used = arraysInUse(this->Pointers, n);
    this->Comm->allReduceMax(used);
    vtkSparseVRParallel::Warn(*this->Comm, this->F, unusedAtomsNotice(used, this->Names, this->P));
    this->Output->ShallowCopy(this->Input);
    if (this->Piece.empty())
    {
      this->Output->Initialize();
    }
    else if (this->Piece != this->DataExtent)
    {
      vtkSparseVRDataUtilities::CropImage(this->Output, this->Piece.e.data());
    }
    vtkPointData* pd = this->Output->GetPointData();
    std::vector<vtkDataArray*> added(this->Arrays.begin(), this->Arrays.end());
    for (auto& a : this->Arrays)
    {
      pd->RemoveArray(a->GetName());
      pd->AddArray(a);
    }
    if (F->AppendPosition)
    {
      auto px = featureArray("Position_X", n, F->FeatureFolder);
      auto py = featureArray("Position_Y", n, F->FeatureFolder);
      auto pz = featureArray("Position_Z", n, F->FeatureFolder);
      sparsevr::csc::writePositions(this->Piece, vtkSparseVRParallel::WholeExtent(this->InInfo, this->Input),
        px->GetPointer(0), py->GetPointer(0), pz->GetPointer(0));
      for (vtkFloatArray* a : { px.GetPointer(), py.GetPointer(), pz.GetPointer() })
      {
        pd->RemoveArray(a->GetName());
        pd->AddArray(a);
        sparsevr::MappedBuffer::release(a->GetPointer(0));
        added.push_back(a);
      }
    }
    if (F->FeatureFolder.empty())
    {
      // ParaView gathers every new array's range before the next filter can be added; VTK's own
      // pass is serial and slow (vtkSparseVRDataUtilities.h). Arrays on disk are not read back
      // here, so that the resident memory stays that of one block.
      vtkSparseVRDataUtilities::ComputeAndCacheRanges(added);
    }
  }

  // field data: Auto's reasons, the levels' reports, the blocks coded
  void writeReports()
  {
    vtkFieldData* fd = this->Output->GetFieldData();
    fd->RemoveArray("AutoModel");
    if (F->Auto)
    {
      vtkNew<vtkStringArray> reasons;
      reasons->SetName("AutoModel");
      for (const std::string& reason : this->AutoReasons)
      {
        reasons->InsertNextValue(reason);
      }
      fd->AddArray(reasons);
      if (this->ChoosingFamilies)
      {
        this->Family.AddFieldData(fd);
      }
    }
    addLevelReports(fd, this->Reports, F->Rho <= 0.0);
    fd->RemoveArray("CSC_Blocks");
    fd->AddArray(ints("CSC_Blocks", { this->Blocks, this->Comm->size() }));
  }

  // the dictionary on rank 0
  void writeDictionaryOutput()
  {
    double spacing[3];
    this->Input->GetSpacing(spacing);
    writeDictionary(this->DictionaryOut, this->Dictionaries, *this->CSC, spacing, this->Comm->rank() == 0);
  }
};

int vtkHierarchicalCSCFeatures::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Run run(this, inputVector, outputVector);
  // 0. the input and the settings
  if (!run.checkInput() || !run.readParameters())
  {
    return run.Status;
  }
  // 1. Auto: whether CSC is worth computing, and its model
  if (!run.chooseFamilies() || !run.chooseModel())
  {
    return run.Status;
  }
  // 2. the dictionary input
  if (!run.readDictionary())
  {
    return run.Status;
  }
  // 3. the coding plan and 4. the coding (on FFT-friendly lengths)
  if (!run.extendToFriendlyGrid() || !run.plan() || !run.code())
  {
    return run.Status;
  }
  // 5. outputs: this rank's piece of the features, its reports, the dictionary on rank 0
  run.attachFeatures();
  run.writeReports();
  run.writeDictionaryOutput();
  return 1;
}
