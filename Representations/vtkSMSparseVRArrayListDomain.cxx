#include "vtkSMSparseVRArrayListDomain.h"

#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkObjectFactory.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkPVXMLElement.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMStringVectorProperty.h"

#include "common/ArrayRoles.h"

#include <cstring>
#include <string>

vtkStandardNewMacro(vtkSMSparseVRArrayListDomain);

vtkSMSparseVRArrayListDomain::vtkSMSparseVRArrayListDomain() = default;

vtkSMSparseVRArrayListDomain::~vtkSMSparseVRArrayListDomain() = default;

int vtkSMSparseVRArrayListDomain::ReadXMLAttributes(vtkSMProperty* prop, vtkPVXMLElement* element)
{
  if (!this->Superclass::ReadXMLAttributes(prop, element))
  {
    return 0;
  }
  const char* role = element->GetAttribute("role");
  if (role && std::strcmp(role, "labels") != 0 && std::strcmp(role, "data") != 0)
  {
    vtkErrorMacro("SparseVRArrayListDomain role must be 'data' or 'labels', not '" << role << "'.");
    return 0;
  }
  this->LabelRole = role && std::strcmp(role, "labels") == 0;
  return 1;
}

int vtkSMSparseVRArrayListDomain::SetDefaultValues(vtkSMProperty* property, bool use_unchecked_values)
{
  auto* svp = vtkSMStringVectorProperty::SafeDownCast(property);
  if (!svp || svp->GetNumberOfElements() != 1)
  {
    return this->Superclass::SetDefaultValues(property, use_unchecked_values);
  }
  vtkSMPropertyHelper helper(property);
  helper.SetUseUnchecked(use_unchecked_values);
  const char* xmlDefault = svp->GetDefaultValue(0);
  const std::string fallback = xmlDefault ? xmlDefault : "";

  vtkPVDataInformation* info = this->GetInputDataInformation("Input");
  if (!fallback.empty())
  {
    // present in any form: keep it, and let the filter say what is wrong with it
    for (int association : { vtkDataObject::POINT, vtkDataObject::CELL, vtkDataObject::FIELD })
    {
      if (info && info->GetArrayInformation(fallback.c_str(), association))
      {
        helper.Set(0, fallback.c_str());
        return 1;
      }
    }
  }
  if (!this->LabelRole && info)
  {
    std::string pick;
    vtkPVArrayInformation* active =
      info->GetPointDataInformation()->GetAttributeInformation(vtkDataSetAttributes::SCALARS);
    unsigned int index = 0;
    if (active && active->GetName() && !sparsevr::isAnswerArrayName(active->GetName()) &&
      this->IsInDomain(active->GetName(), index) && this->GetFieldAssociation(index) == vtkDataObject::POINT)
    {
      pick = active->GetName();
    }
    for (unsigned int i = 0; pick.empty() && i < this->GetNumberOfStrings(); ++i)
    {
      const char* name = this->GetString(i);
      if (name && this->GetFieldAssociation(i) == vtkDataObject::POINT && !sparsevr::isAnswerArrayName(name))
      {
        pick = name;
      }
    }
    if (!pick.empty())
    {
      helper.Set(0, pick.c_str());
      return 1;
    }
  }
  helper.Set(0, fallback.c_str());
  return 1;
}

void vtkSMSparseVRArrayListDomain::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LabelRole: " << this->LabelRole << "\n";
}
