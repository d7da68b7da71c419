#include "vtkSparseVRKeys.h"

#include "vtkAbstractArray.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSparseVRKeys);
vtkInformationKeyMacro(vtkSparseVRKeys, FEATURE_ARRAY, Integer);

void vtkSparseVRKeys::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

void vtkSparseVRKeys::MarkAsFeature(vtkAbstractArray* array)
{
  if (array)
  {
    array->GetInformation()->Set(vtkSparseVRKeys::FEATURE_ARRAY(), 1);
  }
}

bool vtkSparseVRKeys::IsFeature(vtkAbstractArray* array)
{
  if (!array || !array->HasInformation())
  {
    return false;
  }
  vtkInformation* info = array->GetInformation();
  return info->Has(vtkSparseVRKeys::FEATURE_ARRAY()) && info->Get(vtkSparseVRKeys::FEATURE_ARRAY()) != 0;
}
