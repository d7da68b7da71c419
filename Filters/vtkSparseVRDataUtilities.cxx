#include "vtkSparseVRDataUtilities.h"

#include "vtkSparseVRKeys.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkExecutive.h"
#include "vtkInformationExecutivePortVectorKey.h"
#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include "common/ArrayRoles.h"
#include "common/Errors.h"
#include "common/HugePages.h"
#include "common/Memory.h"
#include "seeds/GridGeometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <iterator>
#include <limits>
#include <sstream>
#include <type_traits>

std::vector<std::string> vtkSparseVRDataUtilities::GetLabelNames(vtkFieldData* fieldData)
{
  std::vector<std::string> names;
  if (!fieldData)
  {
    return names;
  }
  auto* array = vtkStringArray::SafeDownCast(
    fieldData->GetAbstractArray(vtkSparseVRDataUtilities::LabelNamesArrayName()));
  if (array)
  {
    for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
    {
      names.push_back(array->GetValue(i));
    }
  }
  return names;
}

void vtkSparseVRDataUtilities::SetLabelNames(vtkFieldData* fieldData, const std::vector<std::string>& names)
{
  if (!fieldData)
  {
    return;
  }
  fieldData->RemoveArray(vtkSparseVRDataUtilities::LabelNamesArrayName());
  if (names.empty())
  {
    return;
  }
  vtkNew<vtkStringArray> array;
  array->SetName(vtkSparseVRDataUtilities::LabelNamesArrayName());
  array->SetNumberOfValues(static_cast<vtkIdType>(names.size()));
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), names[i]);
  }
  fieldData->AddArray(array);
}

std::string vtkSparseVRDataUtilities::ClassName(const std::vector<std::string>& names, int c)
{
  if (c >= 1 && static_cast<std::size_t>(c) <= names.size() && !names[static_cast<std::size_t>(c - 1)].empty())
  {
    return names[static_cast<std::size_t>(c - 1)];
  }
  return "class " + std::to_string(c);
}

namespace
{
struct LabelFault
{
  long long at = -1; // the first point whose value is not a label, or -1
  double value = 0.0;
  bool fractional = false; // not a whole number (else outside int's range)
};

// values[0..n) into labels as ints, or the first that is not a whole number in int's range
template <class Iterator>
LabelFault copyLabels(Iterator values, vtkIdType n, int* labels)
{
  using Value = typename std::iterator_traits<Iterator>::value_type;
  // types whose every value is an int (the Seed Editor's int, 8- and 16-bit labels) need no test
  constexpr bool checked = std::is_floating_point<Value>::value ||
    static_cast<double>(std::numeric_limits<Value>::max()) > static_cast<double>(std::numeric_limits<int>::max()) ||
    static_cast<double>(std::numeric_limits<Value>::lowest()) < static_cast<double>(std::numeric_limits<int>::min());
  LabelFault fault;
  for (vtkIdType i = 0; i < n; ++i, ++values)
  {
    const Value v = *values;
    if (checked)
    {
      const double d = static_cast<double>(v);
      const bool fractional = !std::isfinite(d) || d != std::floor(d);
      if (fractional || d < std::numeric_limits<int>::min() || d > std::numeric_limits<int>::max())
      {
        fault.at = i;
        fault.value = d;
        fault.fractional = fractional;
        return fault;
      }
    }
    labels[i] = static_cast<int>(v);
  }
  return fault;
}
}

bool vtkSparseVRDataUtilities::ExtractLabels(
  vtkDataArray* array, const std::string& what, std::vector<int>& labels, std::string& error)
{
  if (!array)
  {
    error = what + " is missing.";
    return false;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    error = what + " '" + (array->GetName() ? array->GetName() : "") + "' has " +
      std::to_string(array->GetNumberOfComponents()) +
      " components; a label array needs exactly one (0 = not labeled, 1..L = classes).";
    return false;
  }
  const vtkIdType n = array->GetNumberOfTuples();
  labels.resize(static_cast<std::size_t>(n));
  // the values read through their own type where the memory is one block (a generic read was
  // half of a slice's prediction from kept codes at 256^3: every stroke converts the seeds)
  LabelFault fault;
  if (array->HasStandardMemoryLayout())
  {
    switch (array->GetDataType())
    {
      vtkTemplateMacro(fault = copyLabels(static_cast<const VTK_TT*>(array->GetVoidPointer(0)), n, labels.data()));
      default:
        fault = copyLabels(vtk::DataArrayValueRange<1>(array).begin(), n, labels.data());
    }
  }
  else
  {
    fault = copyLabels(vtk::DataArrayValueRange<1>(array).begin(), n, labels.data());
  }
  if (fault.at >= 0)
  {
    std::ostringstream msg;
    msg << what << " '" << array->GetName() << "' holds the value " << fault.value << " at point " << fault.at;
    if (fault.fractional)
    {
      msg << ": labels must be whole numbers (0 = not labeled, 1..L = classes). Convert the array "
             "to an integer type, or round it (e.g. with the Calculator filter's floor()).";
    }
    else
    {
      msg << ", outside the range of class labels.";
    }
    error = msg.str();
    return false;
  }
  return true;
}

bool vtkSparseVRDataUtilities::ExtractSeedLabels(
  vtkDataArray* array, const std::string& what, std::vector<int>& labels, std::string& error)
{
  if (!ExtractLabels(array, what, labels, error))
  {
    return false;
  }
  const auto negative = std::find_if(labels.begin(), labels.end(), [](int v) { return v < 0; });
  if (negative != labels.end())
  {
    error = what + " '" + (array->GetName() ? array->GetName() : "") + "' holds the label " +
      std::to_string(*negative) + " at point " + std::to_string(negative - labels.begin()) + " (and " +
      std::to_string(std::count_if(labels.begin(), labels.end(), [](int v) { return v < 0; })) +
      " negative values in all): seed labels are 0 (not labeled) or classes 1, 2, ... Replace the negative values "
      "(e.g. with a Calculator: max(Seeds, 0) to make them unlabeled).";
    return false;
  }
  return true;
}

bool vtkSparseVRDataUtilities::AllFinite(vtkDataArray* array, long long& firstBad)
{
  firstBad = -1;
  if (!array || array->GetDataType() != VTK_FLOAT && array->GetDataType() != VTK_DOUBLE)
  {
    return true;
  }
  if (auto f = vtkFloatArray::SafeDownCast(array))
  {
    // the common case, read directly (the generic range reads a value through a virtual call)
    const float* v = f->GetPointer(0);
    const long long n = static_cast<long long>(f->GetNumberOfValues());
    bool finite = true;
    for (long long i = 0; i < n; ++i)
    {
      finite &= std::isfinite(v[i]);
    }
    if (finite)
    {
      return true;
    }
  }
  const auto values = vtk::DataArrayValueRange(array);
  long long i = 0;
  for (const double v : values)
  {
    if (!std::isfinite(v))
    {
      firstBad = i / array->GetNumberOfComponents();
      return false;
    }
    ++i;
  }
  return true;
}

std::string vtkSparseVRDataUtilities::ListPointArrays(vtkImageData* image)
{
  std::string list;
  vtkPointData* pd = image ? image->GetPointData() : nullptr;
  for (int a = 0; pd && a < pd->GetNumberOfArrays(); ++a)
  {
    const char* name = pd->GetArrayName(a);
    list += (list.empty() ? "" : ", ") + std::string(name ? name : "(unnamed)");
  }
  return list.empty() ? std::string("none") : list;
}

namespace
{
std::string describeArrays(vtkFieldData* fd)
{
  std::string list;
  for (int a = 0; fd && a < fd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = fd->GetAbstractArray(a);
    if (!array)
    {
      continue;
    }
    std::string item = array->GetName() ? array->GetName() : "(unnamed)";
    if (array->GetNumberOfComponents() != 1)
    {
      item += " (" + std::to_string(array->GetNumberOfComponents()) + " components)";
    }
    list += (list.empty() ? "" : ", ") + item;
  }
  return list;
}

// one-component numeric point arrays; for data, not the label-like ones
std::string workingArrays(vtkDataSet* data, vtkSparseVRDataUtilities::ArrayRole role, std::string& answers)
{
  std::string list;
  vtkPointData* pd = data->GetPointData();
  for (int a = 0; pd && a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (!array || !array->GetName() || array->GetNumberOfComponents() != 1)
    {
      continue;
    }
    const std::string name = array->GetName();
    if (role == vtkSparseVRDataUtilities::ArrayRole::Labels && vtkSparseVRKeys::GetValueScale(array) > 0.0)
    {
      continue; // scaled values (the forest's 8-bit probabilities), not classes
    }
    if (role == vtkSparseVRDataUtilities::ArrayRole::Data && sparsevr::isAnswerArrayName(name))
    {
      answers += (answers.empty() ? "" : ", ") + name;
      continue;
    }
    list += (list.empty() ? "" : ", ") + name;
  }
  return list;
}
} // namespace

vtkDataArray* vtkSparseVRDataUtilities::GetNamedPointArray(
  vtkDataSet* data, const std::string& requested, const std::string& property, ArrayRole role, std::string& error)
{
  error.clear();
  if (!data)
  {
    error = "There is no input.";
    return nullptr;
  }
  std::string answers;
  const std::string working = workingArrays(data, role, answers);
  std::string choices;
  if (!working.empty())
  {
    choices = " Point arrays that would work: " + working + ".";
  }
  else
  {
    choices = role == ArrayRole::Data
      ? " No point array of the input would work: give it a one-component point array of intensities."
      : " No point array of the input would work: give it a one-component integer point array of classes.";
  }
  if (!answers.empty())
  {
    choices += " (" + answers + (answers.find(',') == std::string::npos ? " holds" : " hold") +
      " labels, seeds or classifier results, never used as data unless " + property + " names them.)";
  }
  vtkPointData* pd = data->GetPointData();
  std::string name = requested;
  if (name.empty())
  {
    // empty = the active point scalars, unless those hold answers
    vtkDataArray* active = pd->GetScalars();
    if (!active || !active->GetName() || !*active->GetName())
    {
      error = property + " is empty, which means the input's active point scalars, but the input has none: name "
        "the point array in " + property + "." + choices;
      return nullptr;
    }
    if (role == ArrayRole::Data && sparsevr::isAnswerArrayName(active->GetName()))
    {
      error = property + " is empty, which means the input's active point scalars, but those are '" +
        active->GetName() + "', labels or classifier results rather than data: name it in " + property +
        " to use it anyway, or name a data array." + choices;
      return nullptr;
    }
    name = active->GetName();
  }
  const std::string quoted = "'" + name + "' (" + property + ")";
  vtkAbstractArray* abstract = pd->GetAbstractArray(name.c_str());
  if (!abstract)
  {
    if (data->GetCellData()->GetAbstractArray(name.c_str()))
    {
      error = "The array " + quoted + " is cell data (one value per cell), not point data (one value per voxel): "
        "convert it first with the Cell Data to Point Data filter." + choices;
    }
    else if (data->GetFieldData()->GetAbstractArray(name.c_str()))
    {
      error = "The array " + quoted + " is field data (values for the whole dataset), not a point array (one value "
        "per voxel)." + choices;
    }
    else
    {
      const std::string points = describeArrays(pd);
      const std::string cells = describeArrays(data->GetCellData());
      error = "The input has no array " + quoted + ". Its point arrays: " + (points.empty() ? "none" : points) +
        (cells.empty() ? "" : "; cell arrays: " + cells) + "." + choices;
    }
    return nullptr;
  }
  vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
  if (!array)
  {
    error = "The point array " + quoted + " is not numeric." + choices;
    return nullptr;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    error = "The point array " + quoted + " has " + std::to_string(array->GetNumberOfComponents()) +
      " components; one value per voxel is needed: extract a component or the magnitude first (Calculator, e.g. " +
      name + "_X or mag(" + name + ")), or choose another array." + choices;
    return nullptr;
  }
  if (array->GetNumberOfTuples() != data->GetNumberOfPoints())
  {
    error = "The point array " + quoted + " has " + std::to_string(array->GetNumberOfTuples()) + " values for " +
      std::to_string(data->GetNumberOfPoints()) + " points.";
    return nullptr;
  }
  const double scale = vtkSparseVRKeys::GetValueScale(array);
  if (role == ArrayRole::Labels && scale > 0.0)
  {
    // integers that stand for fractions (the Forest Classifier's 8-bit probabilities, value/255)
    // would otherwise pass as classes 0..255
    std::ostringstream msg;
    msg << "The point array " << quoted << " holds scaled values (VALUE_SCALE " << scale
        << ": value x " << scale << ", e.g. the Forest Classifier's 8-bit probabilities), not classes: choose an "
        << "integer array of classes such as Label.";
    error = msg.str() + choices;
    return nullptr;
  }
  return array;
}

bool vtkSparseVRDataUtilities::CheckMemory(std::size_t bytes, const std::string& what, const std::string& detail,
  const std::string& advice, std::string& error)
{
  try
  {
    sparsevr::requireMemory(bytes, what, detail, advice);
  }
  catch (const sparsevr::InputError& e)
  {
    error = e.what();
    return false;
  }
  return true;
}

vtkSparseVRDataUtilities::ImageGrid vtkSparseVRDataUtilities::GridOf(vtkInformation* info, vtkImageData* image)
{
  ImageGrid grid;
  if (info && info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), grid.whole);
  }
  else if (image)
  {
    image->GetExtent(grid.whole);
  }
  if (image)
  {
    image->GetOrigin(grid.origin);
    image->GetSpacing(grid.spacing);
    std::copy_n(image->GetDirectionMatrix()->GetData(), 9, grid.direction);
    if (image->GetNumberOfPoints() > 0)
    {
      return grid; // the data's own geometry; the pipeline information only stands in for an empty one
    }
  }
  if (info && info->Has(vtkDataObject::ORIGIN()))
  {
    info->Get(vtkDataObject::ORIGIN(), grid.origin);
  }
  if (info && info->Has(vtkDataObject::SPACING()))
  {
    info->Get(vtkDataObject::SPACING(), grid.spacing);
  }
  if (info && info->Has(vtkDataObject::DIRECTION()))
  {
    info->Get(vtkDataObject::DIRECTION(), grid.direction);
  }
  return grid;
}

bool vtkSparseVRDataUtilities::SameGrid(const ImageGrid& a, const ImageGrid& b)
{
  if (!std::equal(a.whole, a.whole + 6, b.whole))
  {
    return false;
  }
  for (int d = 0; d < 3; ++d)
  {
    const double tolerance = 1e-6 * std::max(std::fabs(a.spacing[d]), std::fabs(b.spacing[d]));
    if (!(std::fabs(a.spacing[d] - b.spacing[d]) <= tolerance) || !(std::fabs(a.origin[d] - b.origin[d]) <= tolerance))
    {
      return false;
    }
  }
  for (int e = 0; e < 9; ++e)
  {
    if (!(std::fabs(a.direction[e] - b.direction[e]) <= 1e-6))
    {
      return false;
    }
  }
  return true;
}

std::string vtkSparseVRDataUtilities::DescribeGrid(const ImageGrid& g)
{
  std::ostringstream out;
  const int* e = g.whole;
  out << "dims " << e[1] - e[0] + 1 << " x " << e[3] - e[2] + 1 << " x " << e[5] - e[4] + 1 << " (extent " << e[0]
      << ".." << e[1] << " " << e[2] << ".." << e[3] << " " << e[4] << ".." << e[5] << "), origin " << g.origin[0]
      << " " << g.origin[1] << " " << g.origin[2] << ", spacing " << g.spacing[0] << " " << g.spacing[1] << " "
      << g.spacing[2] << ", direction ";
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  if (std::equal(g.direction, g.direction + 9, identity))
  {
    out << "identity";
  }
  else
  {
    for (int r = 0; r < 3; ++r)
    {
      out << (r ? "; " : "") << g.direction[3 * r] << " " << g.direction[3 * r + 1] << " " << g.direction[3 * r + 2];
    }
  }
  return out.str();
}

bool vtkSparseVRDataUtilities::CheckSameGrid(vtkInformation* volumeInfo, vtkImageData* volume,
  const std::string& volumeName, vtkInformation* otherInfo, vtkImageData* other, const std::string& otherName,
  const std::string& remedy, std::string& error)
{
  const ImageGrid a = GridOf(volumeInfo, volume), b = GridOf(otherInfo, other);
  if (SameGrid(a, b))
  {
    return true;
  }
  error = "The " + otherName + " is not on the " + volumeName + "'s grid (" + volumeName + ": " + DescribeGrid(a) +
    "; " + otherName + ": " + DescribeGrid(b) + "), so its voxels are not the " + volumeName + "'s. " + remedy;
  return false;
}

bool vtkSparseVRDataUtilities::CheckVoxelAxes(
  vtkInformation* info, vtkImageData* image, const std::string& what, std::string& error)
{
  const ImageGrid g = GridOf(info, image);
  for (int a = 0; a < 3; ++a)
  {
    for (int b = 0; b < 3; ++b)
    {
      // columns a and b of the direction matrix: unit length, at right angles
      double dot = 0.0;
      for (int r = 0; r < 3; ++r)
      {
        dot += g.direction[3 * r + a] * g.direction[3 * r + b];
      }
      if (!(std::fabs(dot - (a == b ? 1.0 : 0.0)) <= 1e-6))
      {
        error = what + " filters along the image's axes with its spacing, but the volume's direction matrix (" +
          DescribeGrid(g) + ") is not a rotation: it scales or shears the axes, so a voxel's world size is not the "
          "spacing. Resample the volume onto an image without that scaling (Resample To Image), or fold the "
          "scaling into the spacing.";
        return false;
      }
    }
  }
  return true;
}

sparsevr::seeds::GridGeometry vtkSparseVRDataUtilities::GetGridGeometry(
  vtkInformation* info, vtkImageData* image, const std::string& what)
{
  const ImageGrid g = GridOf(info, image);
  double toWorld[16], toIndex[16];
  vtkImageData::ComputeIndexToPhysicalMatrix(g.origin, g.spacing, g.direction, toWorld);
  // vtkMatrix4x4::Invert leaves a singular matrix's inverse unwritten: NaN then fails the check
  std::fill_n(toIndex, 16, std::numeric_limits<double>::quiet_NaN());
  vtkMatrix4x4::Invert(toWorld, toIndex);
  std::array<double, 12> forward, inverse;
  std::copy_n(toWorld, 12, forward.begin());
  std::copy_n(toIndex, 12, inverse.begin());
  return sparsevr::seeds::GridGeometry::fromMaps(sparsevr::Extent::fromArray(g.whole), forward, inverse, what);
}

bool vtkSparseVRDataUtilities::CheckedVoxelCount(
  vtkImageData* image, const std::string& what, std::size_t& voxels, std::string& error)
{
  int e[6];
  image->GetExtent(e);
  try
  {
    voxels = sparsevr::checkedVoxelCount(static_cast<long long>(e[1]) - e[0] + 1,
      static_cast<long long>(e[3]) - e[2] + 1, static_cast<long long>(e[5]) - e[4] + 1, what);
  }
  catch (const sparsevr::InputError& ex)
  {
    error = ex.what();
    return false;
  }
  return true;
}

namespace
{
template <class T>
bool plainRange(const T* v, vtkIdType n, double range[2], double finite[2])
{
  double lo = std::numeric_limits<double>::max(), hi = -lo, flo = lo, fhi = -lo;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double x = static_cast<double>(v[i]);
    if (x != x)
    {
      return false; // NaN: leave it to VTK, which defines the range with NaN
    }
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    if (std::isfinite(x))
    {
      flo = std::min(flo, x);
      fhi = std::max(fhi, x);
    }
  }
  range[0] = lo;
  range[1] = hi;
  finite[0] = flo;
  finite[1] = fhi;
  return n > 0;
}

// Floats, the features' type: one branch-free vector pass for the range and whether a NaN is
// there (2.5 ns a value became about 0.2 in a streamed classification, where every slab's 50
// arrays are new); the finite range needs a second pass only when the range is infinite.
bool plainRange(const float* v, vtkIdType n, double range[2], double finite[2])
{
  if (n <= 0)
  {
    return false;
  }
  constexpr int Lanes = 8;
  float lo[Lanes], hi[Lanes];
  bool nan = false;
  for (int l = 0; l < Lanes; ++l)
  {
    lo[l] = std::numeric_limits<float>::infinity();
    hi[l] = -std::numeric_limits<float>::infinity();
  }
  vtkIdType i = 0;
  for (; i + Lanes <= n; i += Lanes)
  {
    for (int l = 0; l < Lanes; ++l)
    {
      const float x = v[i + l];
      nan |= x != x;
      lo[l] = x < lo[l] ? x : lo[l];
      hi[l] = x > hi[l] ? x : hi[l];
    }
  }
  for (; i < n; ++i)
  {
    const float x = v[i];
    nan |= x != x;
    lo[0] = x < lo[0] ? x : lo[0];
    hi[0] = x > hi[0] ? x : hi[0];
  }
  if (nan)
  {
    return false; // NaN: leave it to VTK, which defines the range with NaN
  }
  range[0] = *std::min_element(lo, lo + Lanes);
  range[1] = *std::max_element(hi, hi + Lanes);
  if (std::isfinite(range[0]) && std::isfinite(range[1]))
  {
    finite[0] = range[0];
    finite[1] = range[1];
    return true;
  }
  double r[2];
  return plainRange<float>(v, n, r, finite);
}

void cache(vtkDataArray* array, vtkInformationInformationVectorKey* key, const double range[2])
{
  vtkNew<vtkInformationVector> components;
  components->SetNumberOfInformationObjects(1);
  components->GetInformationObject(0)->Set(vtkDataArray::COMPONENT_RANGE(), range, 2);
  array->GetInformation()->Set(key, components);
}
} // namespace

bool vtkSparseVRDataUtilities::ComputeRange(vtkDataArray* array, double range[2], double finite[2])
{
  if (!array || array->GetNumberOfComponents() != 1)
  {
    return false;
  }
  if (auto f = vtkFloatArray::SafeDownCast(array))
  {
    return plainRange(static_cast<const float*>(f->GetPointer(0)), f->GetNumberOfTuples(), range, finite);
  }
  if (auto i = vtkIntArray::SafeDownCast(array))
  {
    return plainRange<int>(i->GetPointer(0), i->GetNumberOfTuples(), range, finite);
  }
  if (auto b = vtkUnsignedCharArray::SafeDownCast(array))
  {
    // the forest's 8-bit probabilities (ProbabilityPrecision)
    return plainRange<unsigned char>(b->GetPointer(0), b->GetNumberOfTuples(), range, finite);
  }
  return false;
}

void vtkSparseVRDataUtilities::CacheRange(vtkDataArray* array, const double range[2], const double finite[2])
{
  cache(array, vtkAbstractArray::PER_COMPONENT(), range);
  cache(array, vtkAbstractArray::PER_FINITE_COMPONENT(), finite);
}

void vtkSparseVRDataUtilities::ComputeAndCacheRanges(const std::vector<vtkDataArray*>& arrays)
{
  std::vector<std::array<double, 4>> ranges(arrays.size());
  std::vector<char> computed(arrays.size(), 0);
  // the passes in parallel; the cache's VTK objects (information vectors) made on this thread
#pragma omp parallel for schedule(dynamic, 1)
  for (long long a = 0; a < static_cast<long long>(arrays.size()); ++a)
  {
    auto& r = ranges[static_cast<std::size_t>(a)];
    computed[static_cast<std::size_t>(a)] = ComputeRange(arrays[static_cast<std::size_t>(a)], r.data(), r.data() + 2);
  }
  for (std::size_t a = 0; a < arrays.size(); ++a)
  {
    if (computed[a])
    {
      CacheRange(arrays[a], ranges[a].data(), ranges[a].data() + 2);
    }
  }
}

void vtkSparseVRDataUtilities::ComputeAndCacheRange(vtkDataArray* array)
{
  double range[2], finite[2];
  if (ComputeRange(array, range, finite))
  {
    CacheRange(array, range, finite);
  }
}

vtkSmartPointer<vtkFloatArray> vtkSparseVRDataUtilities::NewFloatArray(const std::string& name, std::size_t tuples)
{
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name.c_str());
  if (tuples > 0)
  {
    float* values = static_cast<float*>(sparsevr::allocateOnHugePages(tuples * sizeof(float)));
    a->SetArray(values, static_cast<vtkIdType>(tuples), 0, vtkAbstractArray::VTK_DATA_ARRAY_USER_DEFINED);
    a->SetArrayFreeFunction(&sparsevr::releaseHugePages);
  }
  return a;
}

void vtkSparseVRDataUtilities::ReleasePostFilterCopies(vtkInformation* outInfo)
{
  vtkInformationExecutivePortVectorKey* key = vtkExecutive::CONSUMERS();
  const int consumers = outInfo ? key->Length(outInfo) : 0;
  vtkExecutive** executives = consumers > 0 ? key->GetExecutives(outInfo) : nullptr;
  for (int c = 0; executives && c < consumers; ++c)
  {
    vtkExecutive* consumer = executives[c];
    vtkAlgorithm* algorithm = consumer ? consumer->GetAlgorithm() : nullptr;
    if (!algorithm || !algorithm->IsA("vtkPVPostFilter"))
    {
      continue;
    }
    for (int p = 0; p < consumer->GetNumberOfOutputPorts(); ++p)
    {
      if (vtkDataObject* copy = consumer->GetOutputData(p))
      {
        copy->Initialize();
      }
    }
  }
}

void vtkSparseVRDataUtilities::CropImage(vtkImageData* image, const int extent[6])
{
  const sparsevr::Extent from = sparsevr::Extent::fromArray(image->GetExtent());
  const sparsevr::Extent to = sparsevr::Extent::fromArray(extent).intersect(from);
  if (from.empty() || to.empty() || to == from)
  {
    image->Crop(extent); // VTK's answers for these (nothing to do, or an empty image)
    return;
  }
  vtkPointData* pd = image->GetPointData();
  bool rows = image->GetCellData()->GetNumberOfArrays() == 0;
  for (int i = 0; rows && i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = pd->GetArray(i);
    rows = a && a->HasStandardMemoryLayout() && a->GetNumberOfTuples() == static_cast<vtkIdType>(from.count());
  }
  if (!rows)
  {
    image->Crop(extent);
    return;
  }
  vtkNew<vtkPointData> cropped;
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = pd->GetArray(i);
    vtkSmartPointer<vtkDataArray> c = vtkSmartPointer<vtkDataArray>::Take(a->NewInstance());
    c->SetNumberOfComponents(a->GetNumberOfComponents());
    c->SetName(a->GetName());
    c->CopyComponentNames(a);
    if (a->HasInformation())
    {
      c->CopyInformation(a->GetInformation(), 1); // without the cached ranges (VTK drops them)
    }
    c->SetNumberOfTuples(static_cast<vtkIdType>(to.count()));
    const std::size_t tuple = static_cast<std::size_t>(a->GetDataTypeSize()) * a->GetNumberOfComponents();
    const std::size_t row = tuple * static_cast<std::size_t>(to.dim(0));
    const char* src = static_cast<const char*>(a->GetVoidPointer(0));
    char* dst = static_cast<char*>(c->GetVoidPointer(0));
    for (int k = to.lo(2); k <= to.hi(2); ++k)
    {
      for (int j = to.lo(1); j <= to.hi(1); ++j)
      {
        std::memcpy(dst + tuple * to.index(to.lo(0), j, k), src + tuple * from.index(to.lo(0), j, k), row);
      }
    }
    const int added = cropped->AddArray(c);
    const int attribute = pd->IsArrayAnAttribute(i);
    if (attribute >= 0)
    {
      cropped->SetActiveAttribute(added, attribute);
    }
  }
  int cut[6] = { to.e[0], to.e[1], to.e[2], to.e[3], to.e[4], to.e[5] };
  image->SetExtent(cut);
  pd->ShallowCopy(cropped);
}
