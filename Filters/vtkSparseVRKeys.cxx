#include "vtkSparseVRKeys.h"

#include "vtkAbstractArray.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkAlgorithm.h"
#include "vtkInformationExecutivePortKey.h"
#include "vtkInformationDoubleKey.h"
#include "vtkInformationIdTypeKey.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationIntegerVectorKey.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSparseVRKeys);
vtkInformationKeyMacro(vtkSparseVRKeys, FEATURE_ARRAY, Integer);
vtkInformationKeyMacro(vtkSparseVRKeys, EXTENT_BYTES_PER_VOXEL, Double);
vtkInformationKeyMacro(vtkSparseVRKeys, VALUE_SCALE, Double);
vtkInformationKeyMacro(vtkSparseVRKeys, LABELED_EXTENT, IntegerVector);
vtkInformationKeyMacro(vtkSparseVRKeys, LABELED_EXTENT_TIME, IdType);

void vtkSparseVRKeys::SetExtentBytesPerVoxel(vtkInformation* inInfo, vtkInformation* outInfo, double own)
{
  const double upstream = inInfo && inInfo->Has(EXTENT_BYTES_PER_VOXEL()) ? inInfo->Get(EXTENT_BYTES_PER_VOXEL()) : 0.0;
  outInfo->Set(EXTENT_BYTES_PER_VOXEL(), own + upstream);
}

bool vtkSparseVRKeys::GetExtentBytesPerVoxel(vtkInformation* info, double& bytes)
{
  for (int hop = 0; info && hop < 4; ++hop)
  {
    if (info->Has(EXTENT_BYTES_PER_VOXEL()))
    {
      bytes = info->Get(EXTENT_BYTES_PER_VOXEL());
      return true;
    }
    vtkExecutive* producer = nullptr;
    int port = 0;
    vtkExecutive::PRODUCER()->Get(info, producer, port);
    vtkAlgorithm* algorithm = producer ? producer->GetAlgorithm() : nullptr;
    if (!algorithm || !algorithm->IsA("vtkPVPostFilter") || algorithm->GetNumberOfInputConnections(0) < 1)
    {
      return false;
    }
    info = algorithm->GetInputInformation(0, 0);
  }
  return false;
}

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

void vtkSparseVRKeys::SetValueScale(vtkAbstractArray* array, double scale)
{
  if (array)
  {
    array->GetInformation()->Set(vtkSparseVRKeys::VALUE_SCALE(), scale);
  }
}

double vtkSparseVRKeys::GetValueScale(vtkAbstractArray* array)
{
  if (!array || !array->HasInformation() || !array->GetInformation()->Has(vtkSparseVRKeys::VALUE_SCALE()))
  {
    return 0.0;
  }
  return array->GetInformation()->Get(vtkSparseVRKeys::VALUE_SCALE());
}

void vtkSparseVRKeys::SetLabeledExtent(vtkAbstractArray* array, const int extent[6])
{
  if (!array)
  {
    return;
  }
  // the information first: making it modifies the array, whose MTime the key then keeps
  vtkInformation* info = array->GetInformation();
  info->Set(LABELED_EXTENT(), extent, 6);
  info->Set(LABELED_EXTENT_TIME(), static_cast<vtkIdType>(array->GetMTime()));
}

bool vtkSparseVRKeys::GetLabeledExtent(vtkAbstractArray* array, int extent[6])
{
  vtkInformation* info = array && array->HasInformation() ? array->GetInformation() : nullptr;
  if (!info || !info->Has(LABELED_EXTENT()) || info->Length(LABELED_EXTENT()) != 6 || !info->Has(LABELED_EXTENT_TIME()) ||
    info->Get(LABELED_EXTENT_TIME()) != static_cast<vtkIdType>(array->GetMTime()))
  {
    return false;
  }
  info->Get(LABELED_EXTENT(), extent);
  return true;
}
