#include "vtkProbabilisticVolumeCompositor.h"

#include "vtkDataArray.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationInformationVectorKey.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkScalarsToColors.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkSparseVRKeys.h"
#include "vtkUnsignedCharArray.h"

#include "compositor/ClassDefaults.h"
#include "compositor/ProbabilisticCompositor.h"

#include "common/ClassNames.h"
#include "common/Errors.h"
#include "common/Memory.h"
#include "common/ProbabilityBytes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

namespace
{
namespace pc = sparsevr::compositor;

struct ClassEntry
{
  std::string arrayName;
  std::string className;
  pc::ClassDefault defaults;
};

bool startsWith(const std::string& s, const std::string& prefix)
{
  return !prefix.empty() && s.size() > prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

// Classes in label order: by LabelNames when the data names its classes, each paired with the
// array sparsevr::classArrayNames gives it (the rule the Forest Classifier named it by), then
// any other array with the prefix in point-data order (the Forest Classifier writes them in
// label order).
std::vector<ClassEntry> findClasses(vtkImageData* image, const std::string& prefix)
{
  std::vector<std::string> arrays;
  vtkPointData* pd = image->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    const char* name = pd->GetArrayName(i);
    if (name && startsWith(name, prefix))
    {
      arrays.emplace_back(name);
    }
  }
  std::vector<std::string> ordered;
  std::vector<std::string> classNames;
  std::map<std::string, std::array<float, 3>> givenColors;
  bool namesGiven = false;
  if (auto labelNames =
        vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("LabelNames")))
  {
    namesGiven = labelNames->GetNumberOfValues() > 0;
    // the painted classes' colours (the Seed Editor's ClassColors, passed on by the forest), in
    // the order of LabelNames
    vtkDataArray* colors = image->GetFieldData()->GetArray("ClassColors");
    if (colors && colors->GetNumberOfComponents() != 3)
    {
      colors = nullptr;
    }
    std::vector<std::string> givenNames;
    for (vtkIdType i = 0; i < labelNames->GetNumberOfValues(); ++i)
    {
      givenNames.push_back(labelNames->GetValue(i));
    }
    const int L = static_cast<int>(givenNames.size());
    const std::vector<std::string> names = sparsevr::uniqueClassNames(givenNames, L);
    const std::vector<std::string> candidates = sparsevr::classArrayNames(givenNames, L, prefix);
    for (vtkIdType i = 0; i < labelNames->GetNumberOfValues(); ++i)
    {
      const std::string& candidate = candidates[static_cast<std::size_t>(i)];
      if (std::find(arrays.begin(), arrays.end(), candidate) != arrays.end())
      {
        ordered.push_back(candidate);
        classNames.push_back(names[static_cast<std::size_t>(i)]);
        if (colors && i < colors->GetNumberOfTuples())
        {
          const double* rgb = colors->GetTuple3(i);
          givenColors[candidate] = { static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
            static_cast<float>(rgb[2]) };
        }
      }
    }
  }
  for (const auto& a : arrays)
  {
    if (std::find(ordered.begin(), ordered.end(), a) == ordered.end())
    {
      ordered.push_back(a);
      classNames.push_back(a.substr(prefix.size()));
    }
  }
  const auto defaults = pc::defaultClassTransferFunctions(classNames, namesGiven);
  std::vector<ClassEntry> classes(ordered.size());
  for (std::size_t n = 0; n < ordered.size(); ++n)
  {
    classes[n] = { ordered[n], classNames[n], defaults[n] };
    auto given = givenColors.find(ordered[n]);
    if (given != givenColors.end())
    {
      classes[n].defaults.color = given->second;
    }
  }
  return classes;
}

std::string listPointArrays(vtkImageData* image)
{
  std::ostringstream s;
  vtkPointData* pd = image->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    s << (i ? ", " : "") << (pd->GetArrayName(i) ? pd->GetArrayName(i) : "(unnamed)");
  }
  return pd->GetNumberOfArrays() ? s.str() : std::string("no point arrays");
}

std::string voxelName(vtkImageData* image, std::size_t offset)
{
  int ext[6];
  image->GetExtent(ext);
  const std::size_t nx = static_cast<std::size_t>(ext[1] - ext[0] + 1);
  const std::size_t ny = static_cast<std::size_t>(ext[3] - ext[2] + 1);
  std::ostringstream s;
  s << "(" << ext[0] + static_cast<int>(offset % nx) << ", "
    << ext[2] + static_cast<int>((offset / nx) % ny) << ", "
    << ext[4] + static_cast<int>(offset / (nx * ny)) << ")";
  return s.str();
}

// Samples a class's lookup table and opacity function at TableSize probabilities over [0, 1].
pc::ClassTable sampleTable(vtkScalarsToColors* lut, const pc::ClassDefault& defaults, int samples)
{
  if (!lut)
  {
    return pc::ClassTable::constantColor(
      defaults.color[0], defaults.color[1], defaults.color[2], defaults.maxOpacity);
  }
  vtkPiecewiseFunction* opacity = nullptr;
  if (auto dctf = vtkDiscretizableColorTransferFunction::SafeDownCast(lut))
  {
    opacity = dctf->GetScalarOpacityFunction();
    // a discretized table is rebuilt only by Build(); ParaView calls it after each edit, a
    // script editing the object directly may not
    dctf->Build();
  }
  pc::ClassTable table;
  table.rgba.resize(4 * static_cast<std::size_t>(samples));
  for (int t = 0; t < samples; ++t)
  {
    const double p = static_cast<double>(t) / (samples - 1);
    double rgb[3];
    lut->GetColor(p, rgb);
    const double alpha = opacity ? opacity->GetValue(p) : defaults.maxOpacity * p;
    for (int c = 0; c < 3; ++c)
    {
      table.rgba[4 * t + c] = static_cast<float>(rgb[c]);
    }
    table.rgba[4 * t + 3] = static_cast<float>(alpha);
  }
  return table;
}

// Records each component's range in the array's range cache, where vtkDataArray::GetRange and
// GetFiniteRange look first: the GPU mapper asks for them before every texture upload, and
// computing them anew took longer than the composition itself (about 0.6 s at 256^3 here).
void storeComponentRanges(vtkUnsignedCharArray* array, const pc::ComposedRange& range)
{
  vtkInformation* info = array->GetInformation();
  for (vtkInformationInformationVectorKey* key :
    { vtkAbstractArray::PER_COMPONENT(), vtkAbstractArray::PER_FINITE_COMPONENT() })
  {
    vtkNew<vtkInformationVector> perComponent;
    perComponent->SetNumberOfInformationObjects(4);
    for (int c = 0; c < 4; ++c)
    {
      const double componentRange[2] = { static_cast<double>(range.min[c]),
        static_cast<double>(range.max[c]) };
      perComponent->GetInformationObject(c)->Set(vtkDataArray::COMPONENT_RANGE(), componentRange, 2);
    }
    info->Set(key, perComponent);
  }
}

// The forest's 8-bit values (ProbabilityPrecision 8-bit: unsigned char with VALUE_SCALE 1/255),
// read in place by the compositor's byte path; null for any other array.
const std::uint8_t* probabilityBytes(vtkDataArray* array)
{
  auto bytes = vtkUnsignedCharArray::SafeDownCast(array);
  const double scale = bytes ? vtkSparseVRKeys::GetValueScale(bytes) : 0.0;
  return bytes && std::fabs(scale / sparsevr::ProbabilityByteScale - 1.0) < 1e-9 ? bytes->GetPointer(0) : nullptr;
}

// A one-component array as float values: the array's own memory when it is float already, else a
// converted copy kept until the array changes (8-bit values as value/255, an array with another
// VALUE_SCALE s as value * s). Only arrays that do not go to the byte path are copied: a volume
// whose composed probabilities (and uncertainty) are all 8-bit is composed from the bytes.
struct FloatView
{
  vtkSmartPointer<vtkDataArray> source;
  vtkMTimeType sourceTime = 0;
  std::vector<float> copy;

  const float* get(vtkDataArray* array)
  {
    if (auto f = vtkFloatArray::SafeDownCast(array))
    {
      this->source = array;
      this->copy.clear();
      return f->GetPointer(0);
    }
    if (this->source != array || this->sourceTime != array->GetMTime() || this->copy.empty())
    {
      const vtkIdType n = array->GetNumberOfTuples();
      this->copy.resize(static_cast<std::size_t>(n));
      if (const std::uint8_t* bytes = probabilityBytes(array))
      {
        std::transform(bytes, bytes + n, this->copy.begin(), sparsevr::probabilityOfByte);
      }
      else
      {
        const double scale = vtkSparseVRKeys::GetValueScale(array);
        for (vtkIdType i = 0; i < n; ++i)
        {
          const double value = array->GetComponent(i, 0);
          this->copy[static_cast<std::size_t>(i)] = static_cast<float>(scale > 0.0 ? value * scale : value);
        }
      }
      this->source = array;
      this->sourceTime = array->GetMTime();
    }
    return this->copy.data();
  }
};
// A sentence about the uncertainty values outside [0, 1], or "" when there are none.
std::string uncertaintyRangeNotice(
  vtkImageData* input, const std::string& arrayName, const float* uncertainty, std::size_t count)
{
  std::size_t outside = 0, first = 0;
  float value = 0.0f;
  for (std::size_t v = 0; v < count; ++v)
  {
    const float u = uncertainty[v];
    if (!(u >= 0.0f && u <= 1.0f))
    {
      if (outside++ == 0)
      {
        first = v;
        value = u;
      }
    }
  }
  if (outside == 0)
  {
    return std::string();
  }
  std::ostringstream msg;
  msg << "The uncertainty array " << arrayName << " holds " << outside
      << " values outside [0, 1] (e.g. " << value << " at voxel " << voxelName(input, first)
      << "): Uncertainty Display takes values above 1 as 1 (Fade makes such voxels fully transparent) and values "
         "below 0 or NaN as 0. Give an uncertainty in [0, 1], as the Forest Classifier's Uncertainty, or rescale it "
         "(e.g. with Calculator).";
  return msg.str();
}

} // namespace

struct vtkProbabilisticVolumeCompositor::vtkInternals
{
  std::vector<std::string> Selected;
  std::vector<std::pair<std::string, vtkSmartPointer<vtkScalarsToColors>>> LookupTables;
  std::map<std::string, FloatView> Views;

  // what the last check of the input's probabilities was about, to check again only on change
  std::vector<std::pair<vtkDataArray*, vtkMTimeType>> CheckedArrays;
  bool CheckPassed = false;
  std::string LastNotice; // the last warning about the selection, to say it once
  std::pair<vtkDataArray*, vtkMTimeType> CheckedUncertainty{ nullptr, 0 };
  std::string UncertaintyRangeNotice;
  std::string LastUncertaintyNotice;
  vtkSmartPointer<vtkUnsignedCharArray> Composite;

  vtkScalarsToColors* lookupTableOf(const std::string& arrayName) const
  {
    for (const auto& entry : this->LookupTables)
    {
      if (entry.first == arrayName)
      {
        return entry.second;
      }
    }
    return nullptr;
  }
};

vtkStandardNewMacro(vtkProbabilisticVolumeCompositor);

vtkProbabilisticVolumeCompositor::vtkProbabilisticVolumeCompositor()
  : Internals(new vtkInternals)
{
}

vtkProbabilisticVolumeCompositor::~vtkProbabilisticVolumeCompositor() = default;

void vtkProbabilisticVolumeCompositor::AddProbabilityArray(const char* name)
{
  if (name && *name)
  {
    this->Internals->Selected.emplace_back(name);
    this->Modified();
  }
}

void vtkProbabilisticVolumeCompositor::ClearProbabilityArrays()
{
  if (!this->Internals->Selected.empty())
  {
    this->Internals->Selected.clear();
    this->Modified();
  }
}

void vtkProbabilisticVolumeCompositor::AddClassLookupTable(
  const char* arrayName, vtkScalarsToColors* lut)
{
  if (arrayName && *arrayName)
  {
    this->Internals->LookupTables.emplace_back(arrayName, lut);
    this->Modified();
  }
}

void vtkProbabilisticVolumeCompositor::RemoveAllClassLookupTables()
{
  if (!this->Internals->LookupTables.empty())
  {
    this->Internals->LookupTables.clear();
    this->Modified();
  }
}

vtkMTimeType vtkProbabilisticVolumeCompositor::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (const auto& entry : this->Internals->LookupTables)
  {
    if (vtkScalarsToColors* lut = entry.second)
    {
      t = std::max(t, lut->GetMTime());
      if (auto dctf = vtkDiscretizableColorTransferFunction::SafeDownCast(lut))
      {
        if (vtkPiecewiseFunction* opacity = dctf->GetScalarOpacityFunction())
        {
          t = std::max(t, opacity->GetMTime());
        }
      }
    }
  }
  return t;
}

std::vector<std::string> vtkProbabilisticVolumeCompositor::DescribeClasses(
  vtkImageData* image, const std::string& prefix)
{
  std::vector<std::string> out;
  if (!image)
  {
    return out;
  }
  for (const ClassEntry& c : findClasses(image, prefix))
  {
    out.push_back(c.arrayName);
    out.push_back(c.className);
    for (float v : c.defaults.color)
    {
      std::ostringstream s;
      s << v;
      out.push_back(s.str());
    }
    std::ostringstream s;
    s << c.defaults.maxOpacity;
    out.push_back(s.str());
  }
  return out;
}

int vtkProbabilisticVolumeCompositor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  this->CompositeValid = false;
  if (!input || !output)
  {
    return 1;
  }
  output->Initialize();
  output->CopyStructure(input);
  const vtkIdType count = input->GetNumberOfPoints();
  if (count == 0)
  {
    return 1;
  }
  vtkInternals& in = *this->Internals;

  if (this->UncertaintyDisplay < 0 || this->UncertaintyDisplay > 2)
  {
    vtkErrorMacro("UncertaintyDisplay must be 0 (Off), 1 (Fade) or 2 (Desaturate); got " << this->UncertaintyDisplay
                                                                                         << ".");
    return 1;
  }
  if (!(this->UncertaintyStrength >= 0.0 && this->UncertaintyStrength <= 1.0))
  {
    vtkErrorMacro("UncertaintyStrength must lie in [0, 1] (0 = no effect, 1 = full); got " << this->UncertaintyStrength
                                                                                          << ".");
    return 1;
  }
  if (!(this->SumTolerance >= 0.0 && this->SumTolerance <= 1.0))
  {
    vtkErrorMacro("SumTolerance must lie in [0, 1]; got " << this->SumTolerance << ".");
    return 1;
  }

  const std::vector<ClassEntry> classes = findClasses(input, this->ProbabilityArrayPrefix);
  if (classes.empty())
  {
    vtkErrorMacro("Probabilistic Volume found no class probabilities: the input has no point "
                  "array named "
      << this->ProbabilityArrayPrefix << "<class> (it has: " << listPointArrays(input)
      << "). Classify the volume first (Forest Classifier), or show a scalar array with the "
         "Volume representation.");
    return 1;
  }

  // Float views of arrays the input no longer has would keep those arrays alive.
  for (auto it = in.Views.begin(); it != in.Views.end();)
  {
    const bool current = it->first == this->UncertaintyArrayName ||
      std::any_of(classes.begin(), classes.end(),
        [&](const ClassEntry& c) { return c.arrayName == it->first; });
    it = current ? std::next(it) : in.Views.erase(it);
  }

  // Check every class probability (not only the composed ones) whenever one of them changed.
  std::vector<vtkDataArray*> all;
  std::vector<std::pair<vtkDataArray*, vtkMTimeType>> stamp;
  for (const ClassEntry& c : classes)
  {
    vtkDataArray* a = input->GetPointData()->GetArray(c.arrayName.c_str());
    if (!a || a->GetNumberOfComponents() != 1)
    {
      vtkErrorMacro("The class probability array " << c.arrayName
                                                   << " must be a numeric point array with one "
                                                      "component (one probability per voxel).");
      in.CheckedArrays.clear();
      return 1;
    }
    all.push_back(a);
    stamp.emplace_back(a, a->GetMTime());
  }
  if (stamp != in.CheckedArrays)
  {
    in.CheckedArrays = stamp;
    // all 8-bit: checked in place; each 8-bit value is off its float by up to 0.5/255, so the
    // sums' tolerance is widened by that per 8-bit array (3 classes: 0.0059)
    std::vector<const std::uint8_t*> bytes;
    for (vtkDataArray* a : all)
    {
      if (const std::uint8_t* b = probabilityBytes(a))
      {
        bytes.push_back(b);
      }
    }
    const double tolerance = this->SumTolerance + 0.5 * sparsevr::ProbabilityByteScale * static_cast<double>(bytes.size());
    pc::ProbabilityCheck check;
    if (bytes.size() == all.size())
    {
      check = pc::checkProbabilities(bytes, static_cast<std::size_t>(count), tolerance);
    }
    else
    {
      std::vector<const float*> values;
      for (vtkDataArray* a : all)
      {
        values.push_back(in.Views[a->GetName()].get(a));
      }
      check = pc::checkProbabilities(values, static_cast<std::size_t>(count), tolerance);
    }
    in.CheckPassed = check.valuesInRange();
    if (!check.valuesInRange())
    {
      vtkErrorMacro("The class probabilities must lie in [0, 1], but "
        << check.outOfRange << " values do not (e.g. "
        << classes[static_cast<std::size_t>(check.firstOutOfRangeClass)].arrayName << " = "
        << check.firstOutOfRangeValue << " at voxel "
        << voxelName(input, check.firstOutOfRangeVoxel)
        << "). Probabilistic Volume renders the probabilities of a classifier such as the Forest "
           "Classifier; rescale other data to [0, 1] first.");
    }
    else if (!check.sumsToOne())
    {
      vtkWarningMacro("The class probabilities do not sum to 1 in "
        << check.sumOff << " of " << check.voxels << " voxels (e.g. " << check.worstSum
        << " at voxel " << voxelName(input, check.worstSumVoxel) << "; tolerance "
        << tolerance << "), so colours and opacities are not those of Eq. 8-9. Give "
        << "the input one " << this->ProbabilityArrayPrefix
        << "<class> array for every class, each voxel's summing to 1, as the Forest "
           "Classifier writes them.");
    }
  }
  if (!in.CheckPassed)
  {
    return 1;
  }

  // The composed classes, in label order.
  std::vector<const ClassEntry*> composed;
  std::string notice;
  if (this->ComposeAllProbabilityArrays)
  {
    for (const ClassEntry& c : classes)
    {
      composed.push_back(&c);
    }
  }
  else
  {
    for (const ClassEntry& c : classes)
    {
      if (std::find(in.Selected.begin(), in.Selected.end(), c.arrayName) != in.Selected.end())
      {
        composed.push_back(&c);
      }
    }
    for (const std::string& s : in.Selected)
    {
      const bool found = std::any_of(
        classes.begin(), classes.end(), [&](const ClassEntry& c) { return c.arrayName == s; });
      if (!found)
      {
        notice += "The probability array " + s + " chosen for Probabilistic Volume is not in the "
          "input; it is left out. ";
      }
    }
    if (composed.empty())
    {
      notice += "No class is chosen in Probability Arrays, so Probabilistic Volume shows nothing.";
    }
  }
  if (!notice.empty() && notice != in.LastNotice)
  {
    vtkWarningMacro(<< notice);
  }
  in.LastNotice = notice;
  if (composed.empty())
  {
    return 1;
  }

  std::vector<vtkDataArray*> composedArrays;
  std::vector<pc::ClassTable> tables;
  for (const ClassEntry* c : composed)
  {
    composedArrays.push_back(input->GetPointData()->GetArray(c->arrayName.c_str()));
    tables.push_back(
      sampleTable(in.lookupTableOf(c->arrayName), c->defaults, vtkProbabilisticVolumeCompositor::GetTableSize()));
  }

  vtkDataArray* uncertaintyArray = nullptr;
  std::string uncertaintyNotice;
  if (this->UncertaintyDisplay != 0 && !this->UncertaintyArrayName.empty())
  {
    vtkDataArray* u = input->GetPointData()->GetArray(this->UncertaintyArrayName.c_str());
    if (u && u->GetNumberOfComponents() == 1)
    {
      uncertaintyArray = u;
      // scanned once per change of the array, not at every transfer-function edit (8-bit
      // values are in [0, 1] by construction)
      if (probabilityBytes(u))
      {
        in.CheckedUncertainty = { u, u->GetMTime() };
        in.UncertaintyRangeNotice.clear();
      }
      else if (in.CheckedUncertainty != std::make_pair(u, u->GetMTime()))
      {
        const float* uncertainty = in.Views[this->UncertaintyArrayName].get(u);
        in.CheckedUncertainty = { u, u->GetMTime() };
        in.UncertaintyRangeNotice =
          uncertaintyRangeNotice(input, this->UncertaintyArrayName, uncertainty, static_cast<std::size_t>(count));
      }
      uncertaintyNotice = in.UncertaintyRangeNotice;
    }
    else if (u)
    {
      uncertaintyNotice = "The uncertainty array " + this->UncertaintyArrayName + " has " +
        std::to_string(u->GetNumberOfComponents()) + " components; Uncertainty Display needs one value per voxel, " +
        "so the uncertainty is computed from the shown classes (1 - (p_first - p_second)) instead. Choose a " +
        "one-component array in Uncertainty Array.";
    }
    else if (this->UncertaintyArrayName != "Uncertainty")
    {
      uncertaintyNotice = "The uncertainty array " + this->UncertaintyArrayName + " is not a point array of the " +
        "input (it has: " + listPointArrays(input) + "), so the uncertainty is computed from the shown classes " +
        "(1 - (p_first - p_second)) instead.";
    }
  }
  if (!uncertaintyNotice.empty() && uncertaintyNotice != in.LastUncertaintyNotice)
  {
    vtkWarningMacro(<< uncertaintyNotice);
  }
  in.LastUncertaintyNotice = uncertaintyNotice;

  pc::CompositionOptions options;
  options.opacityWeightedColor = this->OpacityWeightedColor;
  options.uncertaintyDisplay = static_cast<pc::UncertaintyDisplay>(this->UncertaintyDisplay);
  options.uncertaintyStrength = static_cast<float>(this->UncertaintyStrength);

  // The same array is refilled on every edit: a fresh one costs page faults over its whole size.
  if (!in.Composite || in.Composite->GetNumberOfTuples() != count)
  {
    in.Composite = nullptr;
    try
    {
      sparsevr::requireMemory(sparsevr::bytesFor(static_cast<std::size_t>(count), 4), "Probabilistic Volume",
        "the composed RGBA colours, 4 bytes per voxel", "Show a smaller volume (Extract Subset) or free memory.");
    }
    catch (const sparsevr::InputError& e)
    {
      vtkErrorMacro(<< e.what());
      return 1;
    }
    in.Composite = vtkSmartPointer<vtkUnsignedCharArray>::New();
    in.Composite->SetName(vtkProbabilisticVolumeCompositor::OutputArrayName());
    in.Composite->SetNumberOfComponents(4);
    in.Composite->SetNumberOfTuples(count);
  }
  vtkUnsignedCharArray* rgba = in.Composite;
  pc::ComposedRange range;
  try
  {
    // 8-bit probabilities (and uncertainty) are composed in place: a float copy would cost 4
    // bytes a voxel and class, what 8 bits saved; any other array goes through a float view
    std::vector<const std::uint8_t*> bytes;
    for (vtkDataArray* a : composedArrays)
    {
      if (const std::uint8_t* b = probabilityBytes(a))
      {
        bytes.push_back(b);
      }
    }
    const std::uint8_t* uncertaintyBytes = uncertaintyArray ? probabilityBytes(uncertaintyArray) : nullptr;
    if (bytes.size() == composedArrays.size() && (!uncertaintyArray || uncertaintyBytes))
    {
      range = pc::composeRGBA(bytes, static_cast<std::size_t>(count), tables, uncertaintyBytes, options, rgba->GetPointer(0));
    }
    else
    {
      std::vector<const float*> probabilities;
      for (vtkDataArray* a : composedArrays)
      {
        probabilities.push_back(in.Views[a->GetName()].get(a));
      }
      const float* uncertainty = uncertaintyArray ? in.Views[this->UncertaintyArrayName].get(uncertaintyArray) : nullptr;
      range = pc::composeRGBA(probabilities, static_cast<std::size_t>(count), tables, uncertainty, options, rgba->GetPointer(0));
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 1;
  }
  rgba->Modified();
  storeComponentRanges(rgba, range); // after Modified(), so the cached ranges count as current
  output->GetPointData()->SetScalars(rgba);
  this->CompositeValid = true;
  return 1;
}

void vtkProbabilisticVolumeCompositor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ProbabilityArrayPrefix: " << this->ProbabilityArrayPrefix << "\n";
  os << indent << "ComposeAllProbabilityArrays: " << this->ComposeAllProbabilityArrays << "\n";
  os << indent << "ProbabilityArrays:";
  for (const auto& s : this->Internals->Selected)
  {
    os << " " << s;
  }
  os << "\n" << indent << "ClassLookupTables: " << this->Internals->LookupTables.size() << "\n";
  os << indent << "UncertaintyDisplay: " << this->UncertaintyDisplay << "\n";
  os << indent << "UncertaintyStrength: " << this->UncertaintyStrength << "\n";
  os << indent << "UncertaintyArrayName: " << this->UncertaintyArrayName << "\n";
  os << indent << "OpacityWeightedColor: " << this->OpacityWeightedColor << "\n";
  os << indent << "SumTolerance: " << this->SumTolerance << "\n";
}
