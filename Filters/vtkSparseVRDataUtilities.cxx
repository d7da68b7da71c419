#include "vtkSparseVRDataUtilities.h"

#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <limits>
#include <sstream>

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
  const bool integral = array->GetDataType() != VTK_FLOAT && array->GetDataType() != VTK_DOUBLE;
  const auto values = vtk::DataArrayValueRange<1>(array);
  vtkIdType i = 0;
  for (const double v : values)
  {
    if (!integral && (!std::isfinite(v) || v != std::floor(v)))
    {
      std::ostringstream msg;
      msg << what << " '" << array->GetName() << "' holds the value " << v << " at point " << i
          << ": labels must be whole numbers (0 = not labeled, 1..L = classes). Convert the array "
             "to an integer type, or round it (e.g. with the Calculator filter's floor()).";
      error = msg.str();
      return false;
    }
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    {
      std::ostringstream msg;
      msg << what << " '" << array->GetName() << "' holds the value " << v << " at point " << i
          << ", outside the range of class labels.";
      error = msg.str();
      return false;
    }
    labels[static_cast<std::size_t>(i++)] = static_cast<int>(v);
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
