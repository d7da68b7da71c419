#include "vtkSMStrictArrayListDomain.h"

#include "vtkObjectFactory.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMStringVectorProperty.h"

vtkStandardNewMacro(vtkSMStrictArrayListDomain);

vtkSMStrictArrayListDomain::vtkSMStrictArrayListDomain()
{
  this->PickFirstAvailableArrayByDefault = false;
}

vtkSMStrictArrayListDomain::~vtkSMStrictArrayListDomain() = default;

int vtkSMStrictArrayListDomain::SetDefaultValues(vtkSMProperty* property, bool use_unchecked_values)
{
  auto* svp = vtkSMStringVectorProperty::SafeDownCast(property);
  if (!svp || !svp->GetDefaultValue(0) || !*svp->GetDefaultValue(0))
  {
    return 0;
  }
  vtkSMPropertyHelper helper(property);
  helper.SetUseUnchecked(use_unchecked_values);
  if (helper.GetNumberOfElements() != 1)
  {
    return 0;
  }
  helper.Set(0, svp->GetDefaultValue(0));
  return 1;
}

void vtkSMStrictArrayListDomain::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
