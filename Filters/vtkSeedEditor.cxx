#include "vtkSeedEditor.h"

#include "vtkSparseVRDataUtilities.h"
#include "vtkSparseVRKeys.h"

#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "common/Errors.h"
#include "common/HugePages.h"
#include "common/Memory.h"
#include "compositor/ClassDefaults.h"
#include "seeds/LabelCounts.h"
#include "seeds/PaintStrokes.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

namespace
{
namespace ss = sparsevr::seeds;

// Copies the seed array of `image` over `box` (which its extent must contain) into `seeds`.
bool copySeeds(vtkImageData* image, vtkDataArray* array, const sparsevr::Extent& box, int* seeds, std::string& error)
{
  std::vector<int> labels;
  if (!vtkSparseVRDataUtilities::ExtractSeedLabels(array, "The Seeds input's seed array", labels, error))
  {
    return false;
  }
  const sparsevr::Extent have = sparsevr::Extent::fromArray(image->GetExtent());
  if (!have.contains(box))
  {
    error = "The Seeds input did not provide the requested extent.";
    return false;
  }
  for (int k = box.lo(2); k <= box.hi(2); ++k)
    for (int j = box.lo(1); j <= box.hi(1); ++j)
    {
      std::copy_n(labels.data() + have.index(box.lo(0), j, k), box.dim(0), seeds + box.index(box.lo(0), j, k));
    }
  return true;
}

// The region grows' intensity over the whole volume, as floats.
bool readIntensity(vtkImageData* input, const std::string& name, std::vector<float>& converted,
  const float*& values, std::string& error)
{
  // the named array or an error naming what would work: never another array in its place
  vtkDataArray* array = vtkSparseVRDataUtilities::GetNamedPointArray(
    input, name, "Scalars", vtkSparseVRDataUtilities::ArrayRole::Data, error);
  if (!array)
  {
    error = "Region grows compare the Scalars array: " + error;
    return false;
  }
  if (auto floats = vtkFloatArray::SafeDownCast(array))
  {
    values = floats->GetPointer(0);
    return true;
  }
  converted.resize(static_cast<std::size_t>(array->GetNumberOfTuples()));
  std::size_t i = 0;
  for (const double v : vtk::DataArrayValueRange<1>(array))
  {
    converted[i++] = static_cast<float>(v);
  }
  values = converted.data();
  return true;
}
// ClassColors must hold 3 values in [0, 1] per class; a bad colour is reported, never replaced silently.
std::vector<ss::StrokeProblem> checkClassColors(const std::vector<double>& colors)
{
  std::vector<ss::StrokeProblem> problems;
  if (colors.size() % 3 != 0)
  {
    problems.push_back({ ss::StrokeProblem::NoStroke,
      "ClassColors has " + std::to_string(colors.size()) +
        " values, not 3 (red, green, blue) per class; the incomplete last colour is not used." });
  }
  for (std::size_t c = 0; c + 2 < colors.size(); c += 3)
  {
    const double* rgb = colors.data() + c;
    if (!std::all_of(rgb, rgb + 3, [](double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; }))
    {
      std::ostringstream msg;
      msg << "ClassColors gives class " << c / 3 + 1 << " the colour " << rgb[0] << " " << rgb[1] << " "
          << rgb[2] << "; a colour is red, green and blue in [0, 1]. The class's default colour is used.";
      problems.push_back({ ss::StrokeProblem::NoStroke, msg.str() });
    }
  }
  return problems;
}

// LabelNames (the class names, then the starting seeds' names, then "class <c>"), ClassColors
// (the given colour of a class, else the Probabilistic Volume's default), SeedsPerClass over the
// output's voxels and SeededClasses.
void addClassFieldData(vtkFieldData* fd, const std::vector<std::string>& classNames,
  const std::vector<std::string>& startingNames, const std::vector<double>& classColors, const ss::LabelCounts& counts)
{
  const int classes = std::max(counts.largest(), static_cast<int>(classNames.size()));
  std::vector<std::string> names(static_cast<std::size_t>(classes));
  for (int c = 1; c <= classes; ++c)
  {
    const std::size_t n = static_cast<std::size_t>(c - 1);
    names[n] = n < classNames.size()                    ? classNames[n]
      : n < startingNames.size() && !startingNames[n].empty() ? startingNames[n]
                                                              : "class " + std::to_string(c);
  }
  vtkSparseVRDataUtilities::SetLabelNames(fd, names);

  const auto defaults = sparsevr::compositor::defaultClassTransferFunctions(names, true);
  vtkNew<vtkDoubleArray> colors;
  colors->SetName("ClassColors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(classes);
  for (int c = 0; c < classes; ++c)
  {
    const std::size_t first = static_cast<std::size_t>(3 * c);
    const bool given = first + 3 <= classColors.size() &&
      std::all_of(classColors.begin() + first, classColors.begin() + first + 3,
        [](double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; });
    for (int ch = 0; ch < 3; ++ch)
    {
      colors->SetComponent(c, ch, given ? classColors[first + ch] : defaults[static_cast<std::size_t>(c)].color[ch]);
    }
  }
  fd->AddArray(colors);

  vtkNew<vtkIdTypeArray> perClass;
  perClass->SetName("SeedsPerClass");
  perClass->SetNumberOfTuples(classes);
  perClass->Fill(0);
  for (std::size_t c = 0; c < counts.perClass.size(); ++c)
  {
    perClass->SetValue(static_cast<vtkIdType>(c), static_cast<vtkIdType>(counts.perClass[c]));
  }
  int seeded = 0;
  for (int c = 0; c < classes; ++c)
  {
    seeded += perClass->GetValue(c) > 0;
  }
  fd->AddArray(perClass);
  vtkNew<vtkIntArray> seededClasses;
  seededClasses->SetName("SeededClasses");
  seededClasses->InsertNextValue(seeded);
  fd->AddArray(seededClasses);
}
// The memory guard: one int per voxel for the seeds being painted and one for the output, and for
// region grows a visited byte and possibly a float copy of the intensity. Empty when it fits.
std::string memoryShortage(std::size_t voxelCount, bool regionGrows)
{
  const double voxels = static_cast<double>(voxelCount);
  const double needed = voxels * (2.0 * sizeof(int)) + (regionGrows ? voxels * (1.0 + sizeof(float)) : 0.0);
  const std::size_t available = sparsevr::availableMemoryBytes();
  if (available == 0 || needed <= static_cast<double>(available))
  {
    return std::string();
  }
  std::ostringstream msg;
  msg << "The Seed Editor needs about " << sparsevr::formatBytes(needed) << " for " << voxelCount
      << " voxels (one int per voxel for the seeds and the output"
      << (regionGrows ? ", a byte and a float per voxel for the region grows" : "") << ") but only "
      << sparsevr::formatBytes(static_cast<double>(available))
      << " is available. Paint on a smaller volume (Extract Subset) or free memory.";
  return msg.str();
}

// One message for all problems, class problems first, then by stroke.
std::string describeProblems(std::vector<ss::StrokeProblem> problems, std::size_t applied)
{
  std::stable_sort(problems.begin(), problems.end(),
    [](const ss::StrokeProblem& a, const ss::StrokeProblem& b) { return a.stroke + 1 < b.stroke + 1; });
  std::ostringstream msg;
  msg << "The Seed Editor applied " << applied << " stroke(s) and found " << problems.size() << " problem(s):";
  for (const auto& p : problems)
  {
    msg << "\n  " << p.message;
  }
  return msg.str();
}

// An int array of n zeros on a fresh mapping advised onto huge pages, zeroed by the kernel at its
// first touch (nothing clears it here). The editor writes only the strokes' voxels and reads only
// the box they changed (describeSeeds); the first reader of the whole array (the Forest
// Classifier finding its seeds) faults it in, 2 MiB at a time. From calloc's 4 KiB pages, the
// range's pass over a stroke's new 67 MB at 256^3 took a page fault every 4 KiB: 36% of a
// stroke's update in pvbatch (perf, ComputeRange under asm_exc_page_fault); the editor's update
// took 0.49-0.60 s a stroke there, 0.07-0.10 s on huge pages, 0.004-0.022 s reading only the
// changed box (load 6-7).
vtkSmartPointer<vtkIntArray> zeroedSeeds(std::size_t n, const std::string& name)
{
  auto seeds = vtkSmartPointer<vtkIntArray>::New();
  seeds->SetName(name.c_str());
  int* values = static_cast<int*>(sparsevr::allocateZeroedOnHugePages((n > 0 ? n : 1) * sizeof(int)));
  seeds->SetArray(values, static_cast<vtkIdType>(n), 0, vtkAbstractArray::VTK_DATA_ARRAY_USER_DEFINED);
  seeds->SetArrayFreeFunction(&sparsevr::releaseHugePages);
  return seeds;
}

// The output's seeds: the painted ones themselves when the request is what was painted (no
// region grow), else the requested extent cut from them.
vtkSmartPointer<vtkIntArray> cutSeeds(
  vtkIntArray* painted, const sparsevr::Extent& work, const sparsevr::Extent& piece, const std::string& name)
{
  if (piece == work)
  {
    return painted;
  }
  auto out = vtkSmartPointer<vtkIntArray>::New();
  out->SetName(name.c_str());
  out->SetNumberOfTuples(static_cast<vtkIdType>(piece.count()));
  const int* seeds = painted->GetPointer(0);
  int* o = out->GetPointer(0);
  for (int k = piece.lo(2); k <= piece.hi(2); ++k)
  {
    for (int j = piece.lo(1); j <= piece.hi(1); ++j)
    {
      std::copy_n(seeds + work.index(piece.lo(0), j, k), piece.dim(0), o + piece.index(piece.lo(0), j, k));
    }
  }
  return out;
}

// The classes of the output's seeds, and their range cached in the array (ParaView asks for it
// after every stroke). Painted on zeros, the seeds are zero outside the box the strokes changed:
// only that box is read (at 256^3 a slice stroke's box is one slice of the 16.8 M voxels), and
// the array carries it (LABELED_EXTENT) for the Forest Classifier to find the seeds in.
ss::LabelCounts describeSeeds(vtkIntArray* out, const sparsevr::Extent& outputExtent, const sparsevr::Extent& changed,
  bool paintedOnZeros)
{
  const ss::LabelCounts counts =
    ss::countLabels(out->GetPointer(0), outputExtent, paintedOnZeros ? changed : outputExtent);
  const double range[2] = { static_cast<double>(counts.smallest()), static_cast<double>(counts.largest()) };
  vtkSparseVRDataUtilities::CacheRange(out, range, range);
  if (paintedOnZeros)
  {
    vtkSparseVRKeys::SetLabeledExtent(out, changed.e.data());
  }
  return counts;
}
} // namespace

vtkStandardNewMacro(vtkSeedEditor);

vtkSeedEditor::vtkSeedEditor()
{
  this->SetNumberOfInputPorts(2);
}

void vtkSeedEditor::AddClassName(const char* name)
{
  this->ClassNames.emplace_back(name ? name : "");
  this->Modified();
}

void vtkSeedEditor::ClearClassNames()
{
  if (!this->ClassNames.empty())
  {
    this->ClassNames.clear();
    this->Modified();
  }
}

const char* vtkSeedEditor::GetClassNameAt(int i) const
{
  return i >= 0 && i < static_cast<int>(this->ClassNames.size()) ? this->ClassNames[static_cast<std::size_t>(i)].c_str()
                                                                 : nullptr;
}

void vtkSeedEditor::SetNumberOfClassColorValues(int n)
{
  const std::size_t size = static_cast<std::size_t>(std::max(0, n));
  if (size != this->ClassColors.size())
  {
    this->ClassColors.resize(size, 0.0);
    this->Modified();
  }
}

void vtkSeedEditor::SetClassColorValue(int i, double value)
{
  if (i >= 0 && i < static_cast<int>(this->ClassColors.size()) && this->ClassColors[static_cast<std::size_t>(i)] != value)
  {
    this->ClassColors[static_cast<std::size_t>(i)] = value;
    this->Modified();
  }
}

double vtkSeedEditor::GetClassColorValue(int i) const
{
  return i >= 0 && i < static_cast<int>(this->ClassColors.size()) ? this->ClassColors[static_cast<std::size_t>(i)] : 0.0;
}

void vtkSeedEditor::SetNumberOfStrokeValues(int n)
{
  const std::size_t size = static_cast<std::size_t>(std::max(0, n));
  if (size != this->Strokes.size())
  {
    this->Strokes.resize(size, 0.0);
    this->Modified();
  }
}

void vtkSeedEditor::SetStrokeValue(int i, double value)
{
  if (i < 0 || i >= static_cast<int>(this->Strokes.size()))
  {
    return;
  }
  double& v = this->Strokes[static_cast<std::size_t>(i)];
  // NaN != NaN: compare bit for bit so that re-sending a NaN does not re-execute
  if (!(v == value) && !(std::isnan(v) && std::isnan(value)))
  {
    v = value;
    this->Modified();
  }
}

double vtkSeedEditor::GetStrokeValue(int i) const
{
  return i >= 0 && i < static_cast<int>(this->Strokes.size()) ? this->Strokes[static_cast<std::size_t>(i)] : 0.0;
}

void vtkSeedEditor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ClassNames:";
  for (const auto& n : this->ClassNames)
  {
    os << " '" << n << "'";
  }
  os << "\n" << indent << "ClassColors: " << this->ClassColors.size() << " values\n";
  os << indent << "Strokes: " << this->Strokes.size() << " values\n";
  os << indent << "ScalarsName: " << this->ScalarsName << "\n";
  os << indent << "SeedArrayName: " << this->SeedArrayName << "\n";
}

int vtkSeedEditor::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

bool vtkSeedEditor::NeedsWholeExtent() const
{
  return ss::parseStrokes(this->Strokes, this->ClassNames).hasRegionGrow();
}

int vtkSeedEditor::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const bool whole = this->NeedsWholeExtent();
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* inInfo = inputVector[port]->GetInformationObject(0);
    if (!inInfo)
    {
      continue;
    }
    int extent[6];
    // seeds on another grid are refused in RequestData, naming both grids: ask for all of them,
    // so that their producer is not asked for a piece of a grid that is not the volume's
    vtkInformation* volumeInfo = inputVector[0]->GetInformationObject(0);
    const bool otherGrid = port == 1 && volumeInfo &&
      !vtkSparseVRDataUtilities::SameGrid(
        vtkSparseVRDataUtilities::GridOf(volumeInfo, nullptr), vtkSparseVRDataUtilities::GridOf(inInfo, nullptr));
    if ((whole || otherGrid) && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
    }
    else
    {
      outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
    }
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::EXACT_EXTENT(), 1);
  }
  return 1;
}

int vtkSeedEditor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* seedsInfo = inputVector[1]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* startingSeeds = seedsInfo ? vtkImageData::GetData(inputVector[1]) : nullptr;
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("The Seed Editor needs image data (vtkImageData) as its Input: the volume to paint on.");
    return 0;
  }
  std::copy_n(input->GetDirectionMatrix()->GetData(), 9, this->InputDirection);
  if (this->SeedArrayName.empty())
  {
    vtkErrorMacro("The seed array needs a name (SeedArrayName).");
    return 0;
  }
  std::string gridError;
  if (startingSeeds &&
    !vtkSparseVRDataUtilities::CheckSameGrid(inInfo, input, "Input volume", seedsInfo, startingSeeds, "Seeds input",
      "Start from seeds made on this volume, or resample them onto it (Resample To Image).", gridError))
  {
    vtkErrorMacro(<< gridError);
    return 0;
  }

  // the map from world coordinates to voxels (origin, spacing and direction matrix)
  std::unique_ptr<ss::GridGeometry> geometry;
  try
  {
    geometry.reset(new ss::GridGeometry(vtkSparseVRDataUtilities::GetGridGeometry(inInfo, input, "The Input volume")));
  }
  catch (const sparsevr::InputError& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  const ss::GridGeometry& grid = *geometry;
  int requested[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested);
  const sparsevr::Extent outputExtent = sparsevr::Extent::fromArray(requested).intersect(grid.whole());
  if (outputExtent.empty())
  {
    output->Initialize();
    return 1;
  }

  // 1. the strokes and classes, checked
  std::vector<ss::StrokeProblem> problems = ss::checkClassNames(this->ClassNames);
  ss::StrokeList strokes = ss::parseStrokes(this->Strokes, this->ClassNames);
  problems.insert(problems.end(), strokes.problems.begin(), strokes.problems.end());
  const std::vector<ss::StrokeProblem> colorProblems = checkClassColors(this->ClassColors);
  problems.insert(problems.end(), colorProblems.begin(), colorProblems.end());
  const bool regionGrows = strokes.hasRegionGrow();
  const sparsevr::Extent work = regionGrows ? grid.whole() : outputExtent;

  // 2. memory, before allocating
  const std::string memory = memoryShortage(work.count(), regionGrows);
  if (!memory.empty())
  {
    vtkErrorMacro(<< memory);
    return 0;
  }

  // 3. the seeds to start from
  vtkSmartPointer<vtkIntArray> painted = zeroedSeeds(work.count(), this->SeedArrayName);
  int* seeds = painted->GetPointer(0);
  std::vector<std::string> startingNames;
  if (startingSeeds)
  {
    vtkDataArray* array = startingSeeds->GetPointData()->GetArray(this->SeedArrayName.c_str());
    std::string error;
    if (!array)
    {
      vtkErrorMacro("The Seeds input has no point array '" << this->SeedArrayName
        << "' (SeedArrayName). Its point arrays: " << vtkSparseVRDataUtilities::ListPointArrays(startingSeeds) << ".");
      return 0;
    }
    if (!copySeeds(startingSeeds, array, work, seeds, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    startingNames = vtkSparseVRDataUtilities::GetLabelNames(startingSeeds->GetFieldData());
  }

  // 4. the strokes, in order
  std::vector<float> converted;
  const float* intensity = nullptr;
  double intensityStd = 0.0;
  if (regionGrows)
  {
    std::string error;
    if (!readIntensity(input, this->ScalarsName, converted, intensity, error))
    {
      problems.push_back({ ss::StrokeProblem::NoStroke, error + " The region grows were not applied." });
      auto& list = strokes.strokes;
      list.erase(std::remove_if(list.begin(), list.end(),
                   [](const ss::PaintStroke& s) { return s.kind == ss::StrokeKind::RegionGrow; }),
        list.end());
    }
    else
    {
      intensityStd = ss::standardDeviation(intensity, grid.whole().count());
    }
  }
  std::size_t applied = 0;
  sparsevr::Extent changed;
  try
  {
    const ss::PaintResult painted = ss::paintStrokes(strokes.strokes, grid, work, seeds, intensity, intensityStd);
    problems.insert(problems.end(), painted.problems.begin(), painted.problems.end());
    applied = strokes.strokes.size() - painted.problems.size();
    changed = painted.changed;
  }
  catch (const sparsevr::InputError& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  if (!problems.empty())
  {
    vtkErrorMacro(<< describeProblems(problems, applied));
  }

  // 5. the output: the requested extent of the painted seeds, on the volume's grid
  output->Initialize();
  output->SetExtent(const_cast<int*>(outputExtent.e.data()));
  output->SetOrigin(input->GetOrigin());
  output->SetSpacing(input->GetSpacing());
  output->SetDirectionMatrix(input->GetDirectionMatrix());
  vtkSmartPointer<vtkIntArray> out = cutSeeds(painted, work, outputExtent, this->SeedArrayName);
  output->GetPointData()->AddArray(out);
  output->GetPointData()->SetActiveScalars(this->SeedArrayName.c_str());
  const ss::LabelCounts counts = describeSeeds(out, outputExtent, changed, !startingSeeds && out == painted);

  // 6. field data: class names and colours, seed counts
  addClassFieldData(output->GetFieldData(), this->ClassNames, startingNames, this->ClassColors, counts);
  return 1;
}
