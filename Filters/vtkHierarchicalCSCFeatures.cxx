#include "vtkHierarchicalCSCFeatures.h"

#include "vtkFeatureFamilyChoice.h"
#include "vtkSparseVRDataUtilities.h"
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
#include "common/Memory.h"
#include "csc/HierarchicalCSC.h"
#include "csc/ModelChoice.h"

#include <algorithm>
#include <cmath>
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
std::string unusedAtomsNotice(const std::vector<float*>& features, const std::vector<std::string>& names,
  std::size_t voxels, const sparsevr::csc::HierarchicalParameters& p)
{
  // an atom's arrays (raw, pooled) are zero together: look at the first of each atom's
  const std::size_t perLevel = features.size() / static_cast<std::size_t>(std::max(1, p.levels));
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
      const float* f = features[j];
      if (std::all_of(f, f + voxels, [](float v) { return v == 0.0f; }))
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
                    << "). Use fewer AtomsPerLevel (the atoms in use suffice for this volume), or a smaller Lambda "
                       "(now "
                    << p.lambda << ") so that more atoms take part.";
  return notice.str();
}

} // namespace

vtkHierarchicalCSCFeatures::vtkHierarchicalCSCFeatures()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
  this->ScalarsName = vtkSparseVRDataUtilities::IntensityArrayName();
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
    return this->RequestData(request, inputVector, outputVector);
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

int vtkHierarchicalCSCFeatures::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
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

int vtkHierarchicalCSCFeatures::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkMultiBlockDataSet* dictionaryOut = vtkMultiBlockDataSet::GetData(outputVector, 1);
  if (!input || !output || !dictionaryOut)
  {
    vtkErrorMacro("Hierarchical CSC Features needs image data (vtkImageData) as input; resample other "
                  "data onto an image first (e.g. with Resample To Image).");
    return 0;
  }
  const vtkIdType voxels = input->GetNumberOfPoints();
  if (voxels == 0)
  {
    vtkErrorMacro("The input image is empty.");
    return 0;
  }
  {
    std::size_t counted = 0;
    std::string error;
    if (!vtkSparseVRDataUtilities::CheckedVoxelCount(input, "The input volume", counted, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }
  std::string arrayError;
  vtkDataArray* scalars = vtkSparseVRDataUtilities::GetNamedPointArray(
    input, this->ScalarsName, "Scalars", vtkSparseVRDataUtilities::ArrayRole::Data, arrayError);
  if (!scalars)
  {
    vtkErrorMacro(<< arrayError);
    return 0;
  }
  long long firstBad = -1;
  if (!vtkSparseVRDataUtilities::AllFinite(scalars, firstBad))
  {
    vtkErrorMacro("The scalars hold a non-finite value (NaN or infinity) at voxel "
      << firstBad << ": CSC needs finite values; replace them first (e.g. with a Calculator filter).");
    return 0;
  }

  if (this->Responses < RAW || this->Responses > RAW_AND_POOLED)
  {
    vtkErrorMacro("Responses must be 0 (Raw), 1 (Pooled) or 2 (Raw and Pooled); got " << this->Responses << ".");
    return 0;
  }
  if (this->InitialAtoms != RANDOM && this->InitialAtoms != PATCHES)
  {
    vtkErrorMacro("InitialAtoms must be 0 (Random) or 1 (Patches); got " << this->InitialAtoms << ".");
    return 0;
  }
  if (this->Boundary != CIRCULAR && this->Boundary != PADDED)
  {
    vtkErrorMacro("Boundary must be 0 (Circular) or 1 (Padded); got " << this->Boundary << ".");
    return 0;
  }
  if (this->LearningVoxels < 4096)
  {
    vtkErrorMacro("LearningVoxels must be at least 4096 (a 16x16x16 block); got " << this->LearningVoxels << ".");
    return 0;
  }

  sparsevr::csc::HierarchicalParameters p;
  p.levels = this->Levels;
  p.atoms = this->AtomsPerLevel;
  p.filterSizes = this->FilterSizes;
  p.lambda = this->Lambda;
  p.rho = this->Rho;
  p.relaxation = this->Relaxation;
  p.learningIterations = this->LearningIterations;
  p.codingIterations = this->CodingIterations;
  p.tolerance = this->Tolerance;
  p.blackoutFraction = this->BlackoutFraction;
  p.boundary = this->Boundary == PADDED ? sparsevr::csc::Boundary::Padded : sparsevr::csc::Boundary::Circular;
  p.responses = static_cast<sparsevr::csc::Responses>(this->Responses);
  p.patchInitialisation = this->InitialAtoms == PATCHES;
  p.normalize = this->Normalize;
  p.hierarchical = this->Hierarchical;
  p.seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->RandomSeed));
  p.learningVoxels = static_cast<std::size_t>(this->LearningVoxels);

  int extent[6];
  input->GetExtent(extent);
  const sparsevr::Extent piece = sparsevr::Extent::fromArray(extent);
  const std::array<int, 3> dims = piece.dims();
  std::vector<float> converted;
  const float* data = nullptr;
  if (scalars->GetDataType() == VTK_FLOAT)
  {
    data = static_cast<const float*>(scalars->GetVoidPointer(0));
  }
  else
  {
    converted.resize(static_cast<std::size_t>(voxels));
    for (std::size_t i = 0; i < converted.size(); ++i)
    {
      converted[i] = static_cast<float>(scalars->GetComponent(static_cast<vtkIdType>(i), 0));
    }
    data = converted.data();
  }

  vtkDataObject* given =
    inputVector[1]->GetNumberOfInformationObjects() > 0 ? vtkDataObject::GetData(inputVector[1], 0) : nullptr;
  vtkSparseVRKernelProgress progress(this);
  const sparsevr::ProgressRange whole(&progress);
  // an abort leaves empty outputs and no error
  auto aborted = [&]() {
    output->Initialize();
    dictionaryOut->Initialize();
    return 1;
  };
  if (progress.cancelRequested())
  {
    return aborted(); // an upstream filter was aborted: nothing to code
  }
  double choosing = 0.0;
  std::vector<std::string> autoReasons;
  // Auto with seeds: first whether CSC can add anything to the input's features at all
  vtkImageData* seedsImage = vtkImageData::GetData(inputVector[2]);
  vtkFeatureFamilyChoice family;
  const bool choosingFamilies = this->Auto && seedsImage;
  // the input alone, with the reasons why (CSC was not worth computing)
  auto withoutCSC = [&]() {
    output->ShallowCopy(input);
    output->GetFieldData()->RemoveArray("AutoModel");
    family.AddFieldData(output->GetFieldData());
    dictionaryOut->Initialize();
    return 1;
  };
  if (choosingFamilies)
  {
    std::string error;
    if (!family.Prepare(input, seedsImage, this->SeedArray, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    try
    {
      family.ChooseBeforeCoding(whole.sub(0.0, 0.02));
    }
    catch (const sparsevr::Cancelled&)
    {
      return aborted();
    }
    if (!family.KeepsCSC())
    {
      return withoutCSC();
    }
  }
  if (this->Auto)
  {
    if (given)
    {
      vtkErrorMacro("Auto chooses the levels, atoms and filter sizes, but a Dictionary input fixes them: turn Auto "
                    "off to code with the given dictionary.");
      return 0;
    }
    choosing = 0.05;
    try
    {
      const sparsevr::csc::ModelChoice choice =
        sparsevr::csc::chooseModel(data, piece, p, sparsevr::csc::ModelChoiceOptions(), whole.sub(0.02, choosing));
      p = choice.parameters;
      autoReasons = choice.reasons;
    }
    catch (const sparsevr::InputError& e)
    {
      vtkErrorMacro(<< e.what());
      return 0;
    }
    catch (const sparsevr::Cancelled&)
    {
      return aborted();
    }
  }
  sparsevr::csc::HierarchicalCSC csc(p);

  // the optional dictionary input
  if (given)
  {
    std::vector<sparsevr::csc::Dictionary> levels;
    std::string error;
    if (auto* image = vtkImageData::SafeDownCast(given))
    {
      levels.emplace_back();
      if (!readLevel(image, 1, levels.back(), error))
      {
        vtkErrorMacro(<< error);
        return 0;
      }
    }
    else if (auto* blocks = vtkMultiBlockDataSet::SafeDownCast(given))
    {
      for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
      {
        auto* image = vtkImageData::SafeDownCast(blocks->GetBlock(b));
        if (!image)
        {
          vtkErrorMacro("Block " << b << " of the Dictionary input is not image data: the Dictionary input "
                                 << "takes one vtkImageData block of atoms per level.");
          return 0;
        }
        levels.emplace_back();
        if (!readLevel(image, static_cast<int>(b) + 1, levels.back(), error))
        {
          vtkErrorMacro(<< error);
          return 0;
        }
      }
      if (levels.empty())
      {
        vtkErrorMacro("The Dictionary input has no blocks: give the Dictionary output of a Hierarchical CSC "
                      "Features filter.");
        return 0;
      }
    }
    else
    {
      vtkErrorMacro("The Dictionary input must be a multiblock of image blocks (one per level) or one image.");
      return 0;
    }
    csc.setDictionaries(std::move(levels));
  }

  try
  {
    csc.validate(dims);
  }
  catch (const sparsevr::InputError& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }

  // memory guard: refuse before allocating the feature arrays
  const sparsevr::csc::MemoryEstimate need = csc.estimateMemory(dims);
  const std::size_t n = static_cast<std::size_t>(voxels);
  const std::size_t positions = this->AppendPosition ? 3 * n * sizeof(float) : 0;
  const std::size_t copy = scalars->GetDataType() == VTK_FLOAT ? 0 : n * sizeof(float);
  // the feature arrays alone, saturating: the kernel's sum could wrap around for absurd sizes
  const std::size_t featureBytes = sparsevr::bytesFor(
    sparsevr::bytesFor(n, static_cast<std::size_t>(std::max(1, p.levels)) *
        static_cast<std::size_t>(std::max(1, csc.outputsPerLevel()))),
    sizeof(float));
  const std::size_t total =
    std::max(featureBytes, sparsevr::addBytes(sparsevr::addBytes(need.total(), positions), copy));
  const std::size_t available = sparsevr::availableMemoryBytes();
  if (available > 0 && total > available)
  {
    const std::string fit = csc.settingsThatFit(dims, available > positions + copy ? available - positions - copy : 0);
    vtkErrorMacro("Hierarchical CSC Features needs about "
      << sparsevr::formatBytes(static_cast<double>(total)) << " for this " << dims[0] << "x" << dims[1] << "x"
      << dims[2] << " volume (" << sparsevr::formatBytes(static_cast<double>(need.features))
      << " for the feature arrays, " << sparsevr::formatBytes(static_cast<double>(need.work))
      << " of working memory) but only " << sparsevr::formatBytes(static_cast<double>(available))
      << " is available." << (fit.empty() ? std::string(" Use a smaller volume.") : " Settings that would fit: " + fit + "."));
    return 0;
  }

  std::vector<vtkSmartPointer<vtkFloatArray>> arrays;
  std::vector<float*> pointers;
  const std::vector<std::string> names = sparsevr::csc::featureNames(p);
  try
  {
    for (const std::string& name : names)
    {
      auto a = vtkSmartPointer<vtkFloatArray>::New();
      a->SetName(name.c_str());
      a->SetNumberOfTuples(voxels);
      vtkSparseVRKeys::MarkAsFeature(a);
      pointers.push_back(a->GetPointer(0));
      arrays.push_back(a);
    }
    csc.run(data, piece, pointers, whole.sub(choosing, choosingFamilies ? 0.98 : 1.0));
  }
  catch (const sparsevr::InputError& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  catch (const sparsevr::Cancelled&)
  {
    return aborted();
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("Hierarchical CSC Features ran out of memory (its estimate was "
      << sparsevr::formatBytes(static_cast<double>(total))
      << "): close other programs, or use fewer AtomsPerLevel, fewer Levels or Boundary Circular.");
    return 0;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Hierarchical CSC Features failed: " << e.what());
    return 0;
  }

  const std::string unused = unusedAtomsNotice(pointers, names, static_cast<std::size_t>(voxels), p);
  if (!unused.empty())
  {
    vtkWarningMacro(<< unused);
  }
  if (choosingFamilies)
  {
    try
    {
      family.ChooseAfterCoding(pointers, whole.sub(0.98, 1.0));
    }
    catch (const sparsevr::Cancelled&)
    {
      return aborted();
    }
    if (!family.KeepsCSC())
    {
      return withoutCSC();
    }
  }

  output->ShallowCopy(input);
  vtkPointData* pd = output->GetPointData();
  for (auto& a : arrays)
  {
    pd->RemoveArray(a->GetName());
    pd->AddArray(a);
  }
  if (this->AppendPosition)
  {
    int whole[6];
    if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    }
    else
    {
      input->GetExtent(whole);
    }
    vtkNew<vtkFloatArray> px, py, pz;
    px->SetName("Position_X");
    py->SetName("Position_Y");
    pz->SetName("Position_Z");
    for (vtkFloatArray* a : { px.GetPointer(), py.GetPointer(), pz.GetPointer() })
    {
      a->SetNumberOfTuples(voxels);
      vtkSparseVRKeys::MarkAsFeature(a);
    }
    sparsevr::csc::writePositions(piece, sparsevr::Extent::fromArray(whole), px->GetPointer(0), py->GetPointer(0),
      pz->GetPointer(0));
    for (vtkFloatArray* a : { px.GetPointer(), py.GetPointer(), pz.GetPointer() })
    {
      pd->RemoveArray(a->GetName());
      pd->AddArray(a);
    }
  }

  vtkFieldData* fd = output->GetFieldData();
  fd->RemoveArray("AutoModel");
  if (this->Auto)
  {
    vtkNew<vtkStringArray> reasons;
    reasons->SetName("AutoModel");
    for (const std::string& reason : autoReasons)
    {
      reasons->InsertNextValue(reason);
    }
    fd->AddArray(reasons);
    if (choosingFamilies)
    {
      family.AddFieldData(fd);
    }
  }
  const bool adaptive = this->Rho <= 0.0;
  for (std::size_t m = 0; m < csc.reports().size(); ++m)
  {
    const sparsevr::csc::LevelReport& r = csc.reports()[m];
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

  // the dictionary: one image block per level, atoms centred on the origin
  dictionaryOut->Initialize();
  double spacing[3];
  input->GetSpacing(spacing);
  const auto& dictionaries = csc.dictionaries();
  dictionaryOut->SetNumberOfBlocks(static_cast<unsigned int>(dictionaries.size()));
  for (std::size_t m = 0; m < dictionaries.size(); ++m)
  {
    const sparsevr::csc::Dictionary& d = dictionaries[m];
    vtkNew<vtkImageData> block;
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
    dictionaryOut->SetBlock(static_cast<unsigned int>(m), block);
    dictionaryOut->GetMetaData(static_cast<unsigned int>(m))
      ->Set(vtkCompositeDataSet::NAME(), ("Level" + std::to_string(m + 1)).c_str());
  }
  return 1;
}
