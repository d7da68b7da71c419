#include "vtkSMProbabilisticVolumeRepresentationProxy.h"

#include "vtkNew.h"
#include "vtkSMPropertyLink.h"

#include "vtkPVProbabilityClassInformation.h"

#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkPVSession.h"
#include "vtkSMCoreUtilities.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionManager.h"
#include "vtkSMViewProxy.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace
{
const std::string Prefix = "Probability_";

std::vector<std::string> stringsOf(vtkSMProxy* proxy, const char* name)
{
  std::vector<std::string> values;
  vtkSMPropertyHelper helper(proxy, name);
  for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
  {
    const char* s = helper.GetAsString(i);
    values.emplace_back(s ? s : "");
  }
  return values;
}

void setStrings(vtkSMProxy* proxy, const char* name, const std::vector<std::string>& values)
{
  vtkSMPropertyHelper helper(proxy, name);
  helper.SetNumberOfElements(static_cast<unsigned int>(values.size()));
  for (unsigned int i = 0; i < values.size(); ++i)
  {
    helper.Set(i, values[i].c_str());
  }
}
// Writes the class arrays and their lookup tables as two properties that the representation pairs
// by index. vtkSIProxyProperty pushes a proxy list to the server as a set ordered by global id,
// not in the order given, so both lists are written in global-id order: then they line up
// whichever of the two orders the proxy property arrives in.
void setPairs(vtkSMProxy* proxy, std::vector<std::string> arrays, std::vector<vtkSMProxy*> luts)
{
  std::vector<std::size_t> order(arrays.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    order[i] = i;
  }
  std::stable_sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return luts[a]->GetGlobalID() < luts[b]->GetGlobalID(); });
  std::vector<std::string> sortedArrays;
  std::vector<vtkSMProxy*> sortedLuts;
  for (std::size_t i : order)
  {
    sortedArrays.push_back(arrays[i]);
    sortedLuts.push_back(luts[i]);
  }
  setStrings(proxy, "ClassLookupTableArrays", sortedArrays);
  vtkSMPropertyHelper(proxy, "ClassLookupTables")
    .Set(sortedLuts.data(), static_cast<unsigned int>(sortedLuts.size()));
  // the parent's copy makes the tables producers of the representation the state saves
  vtkSMProxy* parent = proxy->GetParentProxy();
  if (parent && parent->GetProperty("ProbabilisticClassLookupTables"))
  {
    vtkSMPropertyHelper(parent, "ProbabilisticClassLookupTables")
      .Set(sortedLuts.data(), static_cast<unsigned int>(sortedLuts.size()));
  }
}

bool sortedByGlobalId(const std::vector<vtkSMProxy*>& luts)
{
  for (std::size_t i = 1; i < luts.size(); ++i)
  {
    if (luts[i - 1]->GetGlobalID() >= luts[i]->GetGlobalID())
    {
      return false;
    }
  }
  return true;
}
} // namespace

vtkStandardNewMacro(vtkSMProbabilisticVolumeRepresentationProxy);

vtkSMProbabilisticVolumeRepresentationProxy::vtkSMProbabilisticVolumeRepresentationProxy() =
  default;

vtkSMProbabilisticVolumeRepresentationProxy::~vtkSMProbabilisticVolumeRepresentationProxy() =
  default;

bool vtkSMProbabilisticVolumeRepresentationProxy::IsShown()
{
  vtkSMProxy* parent = this->GetParentProxy();
  if (!parent || !parent->GetProperty("Representation"))
  {
    return false;
  }
  const char* type = vtkSMPropertyHelper(parent, "Representation").GetAsString();
  return type && strcmp(type, RepresentationTypeName()) == 0;
}

void vtkSMProbabilisticVolumeRepresentationProxy::CreateVTKObjects()
{
  const bool created = this->ObjectsCreated != 0;
  this->Superclass::CreateVTKObjects();
  vtkSMProxy* parent = this->GetParentProxy();
  if (created || !this->ObjectsCreated || !parent)
  {
    return;
  }
  for (const auto& pair : { std::make_pair("Shading", "Shade"),
         std::make_pair("OpacityUnitDistance", "ScalarOpacityUnitDistance") })
  {
    if (this->GetProperty(pair.first) && parent->GetProperty(pair.second))
    {
      // each copies into the other when modified. A property link does it once per change: two
      // LinkProperty calls copied back and forth until the values compared equal, which NaN
      // never does (OpacityUnitDistance = nan overflowed the stack)
      vtkNew<vtkSMPropertyLink> link;
      link->AddLinkedProperty(this, pair.first, vtkSMLink::INPUT);
      link->AddLinkedProperty(parent, pair.second, vtkSMLink::OUTPUT);
      link->AddLinkedProperty(parent, pair.second, vtkSMLink::INPUT);
      link->AddLinkedProperty(this, pair.first, vtkSMLink::OUTPUT);
      this->SharedPropertyLinks.emplace_back(link);
    }
  }
}

void vtkSMProbabilisticVolumeRepresentationProxy::ViewUpdated(vtkSMProxy* view)
{
  this->Superclass::ViewUpdated(view);
  if (this->InConnect)
  {
    return;
  }
  const bool recolored = this->ConnectClassLookupTables();
  auto viewProxy = vtkSMViewProxy::SafeDownCast(view);
  if (recolored && viewProxy)
  {
    // Changing the colouring array marks the representation modified on the server, after the
    // view's update this call is part of; the view would then render without its data, and
    // believe itself up to date. Updating again now (ours is a no-op this time) keeps both sides
    // in step, so the very first render shows the classes.
    this->InConnect = true;
    viewProxy->Update();
    this->InConnect = false;
  }
}

bool vtkSMProbabilisticVolumeRepresentationProxy::GatherClasses(
  vtkPVProbabilityClassInformation* classes)
{
  // The class order and names come from the data (field data LabelNames, array order), which
  // stays on the data server; the client's data information lists arrays alphabetically.
  this->GatherInformation(classes, vtkPVSession::DATA_SERVER);
  setStrings(this, "ClassDefaults", classes->GetValues());
  return classes->GetNumberOfClasses() > 0;
}

void vtkSMProbabilisticVolumeRepresentationProxy::ApplyDefaults(
  vtkSMProxy* lut, const double rgb[3], double maxOpacity)
{
  // A constant colour over the class's whole probability range [0, 1], which never follows the
  // data range: TableColor(n, p) must mean the same p whatever values the data happens to have.
  const double points[8] = { 0.0, rgb[0], rgb[1], rgb[2], 1.0, rgb[0], rgb[1], rgb[2] };
  vtkSMPropertyHelper(lut, "RGBPoints").Set(points, 8);
  vtkSMPropertyHelper(lut, "ColorSpace").Set(0); // RGB
  vtkSMPropertyHelper(lut, "AutomaticRescaleRangeMode").Set(vtkSMTransferFunctionManager::NEVER);
  vtkSMPropertyHelper(lut, "ScalarRangeInitialized", true).Set(1);
  if (vtkSMProxy* opacity = vtkSMPropertyHelper(lut, "ScalarOpacityFunction").GetAsProxy())
  {
    const double ramp[8] = { 0.0, 0.0, 0.5, 0.0, 1.0, maxOpacity, 0.5, 0.0 };
    vtkSMPropertyHelper(opacity, "Points").Set(ramp, 8);
    vtkSMPropertyHelper(opacity, "ScalarRangeInitialized", true).Set(1);
    opacity->UpdateVTKObjects();
  }
  lut->UpdateVTKObjects();
}

bool vtkSMProbabilisticVolumeRepresentationProxy::ConnectClassLookupTables()
{
  if (this->InConnect || !this->IsShown())
  {
    return false;
  }
  vtkSMPropertyHelper inputHelper(this, "Input");
  auto input = vtkSMSourceProxy::SafeDownCast(inputHelper.GetAsProxy(0));
  if (!input)
  {
    return false;
  }
  // Cheap check first, on the client: does any probability array lack a lookup table?
  std::vector<std::string> present;
  vtkPVDataSetAttributesInformation* pointInfo =
    input->GetDataInformation(inputHelper.GetOutputPort(0))->GetPointDataInformation();
  for (int i = 0; i < pointInfo->GetNumberOfArrays(); ++i)
  {
    const std::string name = pointInfo->GetArrayInformation(i)->GetName();
    if (name.size() > Prefix.size() && name.compare(0, Prefix.size(), Prefix) == 0)
    {
      present.push_back(name);
    }
  }
  std::vector<std::string> known = stringsOf(this, "ClassLookupTableArrays");
  std::vector<vtkSMProxy*> luts;
  {
    vtkSMPropertyHelper lutHelper(this, "ClassLookupTables");
    for (unsigned int i = 0; i < lutHelper.GetNumberOfElements(); ++i)
    {
      luts.push_back(lutHelper.GetAsProxy(i));
    }
  }
  known.resize(std::min(known.size(), luts.size()));
  luts.resize(known.size());
  for (std::size_t i = known.size(); i-- > 0;)
  {
    if (!luts[i])
    {
      known.erase(known.begin() + i);
      luts.erase(luts.begin() + i);
    }
  }
  const bool anyMissing = std::any_of(present.begin(), present.end(),
    [&](const std::string& a) { return std::find(known.begin(), known.end(), a) == known.end(); });
  if (!anyMissing)
  {
    if (!sortedByGlobalId(luts))
    {
      // e.g. after loading a state file, whose proxies get new ids
      setPairs(this, known, luts);
      this->UpdateVTKObjects();
    }
    return false;
  }

  vtkNew<vtkPVProbabilityClassInformation> classes;
  if (!this->GatherClasses(classes))
  {
    return false;
  }
  this->InConnect = true;
  vtkSMSessionProxyManager* pxm = this->GetSessionProxyManager();
  vtkNew<vtkSMTransferFunctionManager> manager;
  std::vector<std::string> shown = stringsOf(this, "ProbabilityArrays");
  std::string firstVisible;
  bool recolored = false;
  for (int c = 0; c < classes->GetNumberOfClasses(); ++c)
  {
    const std::string array = classes->GetArrayName(c);
    if (firstVisible.empty() && classes->GetDefault(c, 3) > 0.0)
    {
      firstVisible = array;
    }
    if (std::find(known.begin(), known.end(), array) != known.end())
    {
      continue;
    }
    const std::string registered = vtkSMCoreUtilities::SanitizeName(array) + ".PVLookupTable";
    const bool fresh = pxm->GetProxy("lookup_tables", registered.c_str()) == nullptr;
    vtkSMProxy* lut = manager->GetColorTransferFunction(array.c_str(), pxm);
    if (!lut)
    {
      continue;
    }
    if (fresh)
    {
      const double rgb[3] = { classes->GetDefault(c, 0), classes->GetDefault(c, 1),
        classes->GetDefault(c, 2) };
      ApplyDefaults(lut, rgb, classes->GetDefault(c, 3));
    }
    known.push_back(array);
    luts.push_back(lut);
    if (std::find(shown.begin(), shown.end(), array) == shown.end())
    {
      shown.push_back(array);
    }
  }
  setPairs(this, known, luts);
  setStrings(this, "ProbabilityArrays", shown);
  this->UpdateVTKObjects();

  // Open the Color Map Editor on a class: colour by the first visible class unless a class
  // array is the colouring array already.
  if (auto parent = vtkSMPVRepresentationProxy::SafeDownCast(this->GetParentProxy()))
  {
    vtkSMPropertyHelper colorHelper(parent, "ColorArrayName", true);
    const char* colored = colorHelper.GetNumberOfElements() == 5 ? colorHelper.GetAsString(4) : nullptr;
    const bool coloredByClass =
      colored && std::find(known.begin(), known.end(), std::string(colored)) != known.end();
    if (!coloredByClass && !firstVisible.empty())
    {
      parent->SetScalarColoring(firstVisible.c_str(), vtkDataObject::POINT);
      parent->UpdateVTKObjects();
      recolored = true;
    }
  }
  this->InConnect = false;
  return recolored;
}

void vtkSMProbabilisticVolumeRepresentationProxy::ResetClassLookupTables()
{
  vtkNew<vtkPVProbabilityClassInformation> classes;
  if (!this->GatherClasses(classes))
  {
    return;
  }
  vtkSMSessionProxyManager* pxm = this->GetSessionProxyManager();
  vtkNew<vtkSMTransferFunctionManager> manager;
  for (int c = 0; c < classes->GetNumberOfClasses(); ++c)
  {
    if (vtkSMProxy* lut = manager->GetColorTransferFunction(classes->GetArrayName(c), pxm))
    {
      const double rgb[3] = { classes->GetDefault(c, 0), classes->GetDefault(c, 1),
        classes->GetDefault(c, 2) };
      ApplyDefaults(lut, rgb, classes->GetDefault(c, 3));
    }
  }
}

void vtkSMProbabilisticVolumeRepresentationProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
