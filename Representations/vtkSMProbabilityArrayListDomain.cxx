#include "vtkSMProbabilityArrayListDomain.h"

#include "vtkObjectFactory.h"
#include "vtkSMPropertyHelper.h"

#include <cstring>

vtkStandardNewMacro(vtkSMProbabilityArrayListDomain);

vtkSMProbabilityArrayListDomain::vtkSMProbabilityArrayListDomain() = default;

vtkSMProbabilityArrayListDomain::~vtkSMProbabilityArrayListDomain() = default;

bool vtkSMProbabilityArrayListDomain::IsFilteredArray(
  vtkPVDataInformation*, int, const char* arrayName)
{
  const std::size_t n = std::strlen(Prefix());
  return !arrayName || std::strlen(arrayName) <= n || std::strncmp(arrayName, Prefix(), n) != 0;
}

int vtkSMProbabilityArrayListDomain::SetDefaultValues(
  vtkSMProperty* property, bool use_unchecked_values)
{
  vtkSMPropertyHelper helper(property);
  helper.SetUseUnchecked(use_unchecked_values);
  const unsigned int count = this->GetNumberOfStrings();
  helper.SetNumberOfElements(count);
  for (unsigned int i = 0; i < count; ++i)
  {
    helper.Set(i, this->GetString(i));
  }
  return 1;
}

void vtkSMProbabilityArrayListDomain::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
