#include "vtkProbabilisticVolumeRepresentation.h"

#include <cmath>

#include "vtkProbabilisticVolumeCompositor.h"

#include "vtkAlgorithmOutput.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPVLODVolume.h"
#include "vtkPVRenderView.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPolyDataMapper.h"
#include "vtkScalarsToColors.h"
#include "vtkStringArray.h"
#include "vtkVolumeProperty.h"

vtkStandardNewMacro(vtkProbabilisticVolumeRepresentation);

vtkProbabilisticVolumeRepresentation::vtkProbabilisticVolumeRepresentation()
{
  // The GPU ray caster itself rather than ParaView's multi-block/smart mapper, to set its range
  // type: with the default (SCALAR), the opacity of dependent 4-component data depends on the
  // data ranges of the components (measured here: a slab of uniform alpha 10/255 rendered with
  // 7% of the opacity a 1-component volume of the same alpha gets). NATIVE reads the opacity
  // table over its own range, 0..255, which makes alpha exactly the composed value.
  auto mapper = vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper>::New();
  mapper->SetScalarOpacityRangeType(vtkGPUVolumeRayCastMapper::NATIVE);
  this->VolumeMapper = mapper;

  this->Compositor->ComposeAllProbabilityArraysOff();
  this->AlphaRamp->AddPoint(0.0, 0.0);
  this->AlphaRamp->AddPoint(255.0, 1.0);
  // With independent components off, a 4-component unsigned-char array is drawn as direct RGB
  // with its 4th component through the scalar opacity function.
  this->CompositeProperty->SetIndependentComponents(false);
  this->CompositeProperty->SetScalarOpacity(this->AlphaRamp);
  this->CompositeProperty->SetInterpolationTypeToLinear();
  this->ClassDefaults->SetName("ClassDefaults");
}

vtkProbabilisticVolumeRepresentation::~vtkProbabilisticVolumeRepresentation() = default;

vtkProbabilisticVolumeCompositor* vtkProbabilisticVolumeRepresentation::GetCompositor()
{
  return this->Compositor;
}

void vtkProbabilisticVolumeRepresentation::AddProbabilityArray(const char* name)
{
  this->Compositor->AddProbabilityArray(name);
}

void vtkProbabilisticVolumeRepresentation::ClearProbabilityArrays()
{
  this->Compositor->ClearProbabilityArrays();
}

void vtkProbabilisticVolumeRepresentation::AddClassLookupTable(vtkScalarsToColors* lut)
{
  this->ClassLookupTables.emplace_back(lut);
  this->LookupTablesChanged = true;
}

void vtkProbabilisticVolumeRepresentation::RemoveAllClassLookupTables()
{
  this->ClassLookupTables.clear();
  this->LookupTablesChanged = true;
}

void vtkProbabilisticVolumeRepresentation::AddClassLookupTableArray(const char* arrayName)
{
  this->ClassLookupTableArrays.emplace_back(arrayName ? arrayName : "");
  this->LookupTablesChanged = true;
}

void vtkProbabilisticVolumeRepresentation::ClearClassLookupTableArrays()
{
  this->ClassLookupTableArrays.clear();
  this->LookupTablesChanged = true;
}

void vtkProbabilisticVolumeRepresentation::PassLookupTablesToCompositor()
{
  // The two lists arrive as separate properties; pair them once both are in, at render time.
  if (!this->LookupTablesChanged)
  {
    return;
  }
  this->LookupTablesChanged = false;
  if (this->ClassLookupTables.size() != this->ClassLookupTableArrays.size())
  {
    vtkWarningMacro("Probabilistic Volume got " << this->ClassLookupTables.size()
                                                << " class lookup tables for "
                                                << this->ClassLookupTableArrays.size()
                                                << " class arrays; only the pairs are used.");
  }
  this->Compositor->RemoveAllClassLookupTables();
  const std::size_t pairs =
    std::min(this->ClassLookupTables.size(), this->ClassLookupTableArrays.size());
  for (std::size_t i = 0; i < pairs; ++i)
  {
    this->Compositor->AddClassLookupTable(
      this->ClassLookupTableArrays[i].c_str(), this->ClassLookupTables[i]);
  }
}

void vtkProbabilisticVolumeRepresentation::SetUncertaintyDisplay(int mode)
{
  this->Compositor->SetUncertaintyDisplay(mode);
}

void vtkProbabilisticVolumeRepresentation::SetUncertaintyStrength(double strength)
{
  this->Compositor->SetUncertaintyStrength(strength);
}

void vtkProbabilisticVolumeRepresentation::SetUncertaintyArrayName(const char* name)
{
  this->Compositor->SetUncertaintyArrayName(name ? name : "");
}

void vtkProbabilisticVolumeRepresentation::SetOpacityWeightedColor(bool weighted)
{
  this->Compositor->SetOpacityWeightedColor(weighted);
}

void vtkProbabilisticVolumeRepresentation::SetOpacity(double opacity)
{
  opacity = opacity < 0.0 ? 0.0 : (opacity > 1.0 ? 1.0 : opacity);
  // the composed alpha (0..255) reaches the ray caster through this ramp
  this->AlphaRamp->RemoveAllPoints();
  this->AlphaRamp->AddPoint(0.0, 0.0);
  this->AlphaRamp->AddPoint(255.0, opacity);
}

vtkStringArray* vtkProbabilisticVolumeRepresentation::GetClassDefaults()
{
  return this->ClassDefaults;
}

int vtkProbabilisticVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // the composite carries its own opacity; a separate opacity array has no meaning here
  this->UseSeparateOpacityArray = false;
  const int result = this->Superclass::RequestData(request, inputVector, outputVector);

  this->ClassDefaults->Reset();
  if (auto image = vtkImageData::SafeDownCast(this->Cache))
  {
    for (const std::string& s : vtkProbabilisticVolumeCompositor::DescribeClasses(
           image, this->Compositor->GetProbabilityArrayPrefix()))
    {
      this->ClassDefaults->InsertNextValue(s);
    }
  }
  return result;
}

int vtkProbabilisticVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (request_type != vtkPVView::REQUEST_RENDER())
  {
    return this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo);
  }
  // REQUEST_RENDER is handled here rather than by vtkImageVolumeRepresentation, which would
  // connect the mapper to the raw data first and so modify it on every frame.
  if (!this->vtkVolumeRepresentation::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  this->OutlineMapper->SetInputConnection(vtkPVRenderView::GetPieceProducer(inInfo, this, 1));
  this->UpdateMapperParameters();

  // The delivered piece exists only once its producer has run (on this process it is the data;
  // on a client without data, an empty placeholder).
  vtkAlgorithmOutput* producer = vtkPVRenderView::GetPieceProducer(inInfo, this, 0);
  vtkImageData* piece = nullptr;
  if (producer && producer->GetProducer())
  {
    producer->GetProducer()->Update(producer->GetIndex());
    piece = vtkImageData::SafeDownCast(
      producer->GetProducer()->GetOutputDataObject(producer->GetIndex()));
  }
  if (piece && piece->GetNumberOfPoints() > 0)
  {
    // Composing here, in the render pass, is what makes an edit of any class's transfer
    // function take effect: the compositor's MTime includes them all.
    this->PassLookupTablesToCompositor();
    this->Compositor->SetInputConnection(producer);
    this->VolumeMapper->SetInputConnection(this->Compositor->GetOutputPort());
    this->Compositor->Update();
    this->Actor->SetVisibility(this->Compositor->HasComposite());
  }
  else
  {
    // a process without data (the client of a client-server session) draws the outline only
    this->VolumeMapper->RemoveAllInputConnections(0);
    this->Actor->SetVisibility(true);
  }
  return 1;
}

void vtkProbabilisticVolumeRepresentation::UpdateMapperParameters()
{
  this->VolumeMapper->SelectScalarArray(vtkProbabilisticVolumeCompositor::OutputArrayName());
  this->VolumeMapper->SetScalarMode(VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
  this->Actor->SetMapper(this->VolumeMapper);

  if (this->VolumeMapper->GetCropping())
  {
    double planes[6];
    for (int i = 0; i < 6; i++)
    {
      planes[i] = this->CroppingOrigin[i / 2] + this->DataBounds[i] * this->CroppingScale[i / 2];
    }
    this->VolumeMapper->SetCroppingRegionPlanes(planes);
  }

  // Lighting and sampling follow the representation's (shared) volume properties. They are set on
  // all four component slots: for dependent 4-component data VTK 9.2's GPU ray caster reads the
  // opacity unit distance from another slot than 0 (measured: with slot 0 only, it ignored it).
  vtkVolumeProperty* from = this->Property;
  vtkVolumeProperty* to = this->CompositeProperty;
  double unitDistance = from->GetScalarOpacityUnitDistance();
  if (!(unitDistance > 0.0) || !std::isfinite(unitDistance))
  {
    // the GPU ray caster divides by it: NaN crashed the render, 0 gives a black or blank volume
    vtkErrorMacro("OpacityUnitDistance (Scalar Opacity Unit Distance) must be a positive, finite length in world "
                  "units; got "
      << unitDistance << ". Rendering with 1 instead; set it to about the voxel diagonal.");
    unitDistance = 1.0;
  }
  for (int c = 0; c < 4; ++c)
  {
    to->SetShade(c, from->GetShade());
    to->SetAmbient(c, from->GetAmbient());
    to->SetDiffuse(c, from->GetDiffuse());
    to->SetSpecular(c, from->GetSpecular());
    to->SetSpecularPower(c, from->GetSpecularPower());
    to->SetScalarOpacityUnitDistance(c, unitDistance);
  }
  to->SetInterpolationType(from->GetInterpolationType());
  to->SetScatteringAnisotropy(from->GetScatteringAnisotropy());
  to->SetSliceFunction(from->GetSliceFunction());
  to->SetTransferFunctionMode(vtkVolumeProperty::TF_1D);
  this->Actor->SetProperty(to);
}

void vtkProbabilisticVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ClassLookupTableArrays:";
  for (const auto& s : this->ClassLookupTableArrays)
  {
    os << " " << s;
  }
  os << "\n" << indent << "Compositor:\n";
  this->Compositor->PrintSelf(os, indent.GetNextIndent());
}
