#include "vtkPVProbabilityClassInformation.h"

#include "vtkProbabilisticVolumeRepresentation.h"

#include "vtkClientServerStream.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"

#include <cstdlib>

vtkStandardNewMacro(vtkPVProbabilityClassInformation);

vtkPVProbabilityClassInformation::vtkPVProbabilityClassInformation()
{
  // every data-server rank sees the same arrays; the root's answer suffices
  this->RootOnly = 1;
}

vtkPVProbabilityClassInformation::~vtkPVProbabilityClassInformation() = default;

void vtkPVProbabilityClassInformation::CopyFromObject(vtkObject* object)
{
  this->Values.clear();
  auto representation = vtkProbabilisticVolumeRepresentation::SafeDownCast(object);
  if (!representation)
  {
    return;
  }
  vtkStringArray* defaults = representation->GetClassDefaults();
  for (vtkIdType i = 0; i < defaults->GetNumberOfValues(); ++i)
  {
    this->Values.push_back(defaults->GetValue(i));
  }
}

void vtkPVProbabilityClassInformation::AddInformation(vtkPVInformation* other)
{
  auto info = vtkPVProbabilityClassInformation::SafeDownCast(other);
  if (info && this->Values.empty())
  {
    this->Values = info->Values;
  }
}

void vtkPVProbabilityClassInformation::CopyToStream(vtkClientServerStream* stream)
{
  stream->Reset();
  *stream << vtkClientServerStream::Reply << static_cast<int>(this->Values.size());
  for (const auto& v : this->Values)
  {
    *stream << v.c_str();
  }
  *stream << vtkClientServerStream::End;
}

void vtkPVProbabilityClassInformation::CopyFromStream(const vtkClientServerStream* stream)
{
  this->Values.clear();
  int count = 0;
  if (!stream->GetArgument(0, 0, &count))
  {
    vtkErrorMacro("Error parsing the number of values.");
    return;
  }
  for (int i = 0; i < count; ++i)
  {
    const char* value = nullptr;
    if (!stream->GetArgument(0, i + 1, &value))
    {
      vtkErrorMacro("Error parsing value " << i << ".");
      this->Values.clear();
      return;
    }
    this->Values.emplace_back(value ? value : "");
  }
}

double vtkPVProbabilityClassInformation::GetDefault(int c, int component) const
{
  if (c < 0 || c >= this->GetNumberOfClasses() || component < 0 || component > 3)
  {
    return 0.0;
  }
  return std::atof(this->Values[6 * c + 2 + component].c_str());
}

void vtkPVProbabilityClassInformation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (int c = 0; c < this->GetNumberOfClasses(); ++c)
  {
    os << indent << this->GetArrayName(c) << " (" << this->GetLabelName(c) << ")\n";
  }
}
