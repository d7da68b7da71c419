#include "pqSparseVRClassColors.h"

#include "common/ClassNames.h"
#include "compositor/ClassDefaults.h"

#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkDataObject.h"
#include "vtkSMCoreUtilities.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMTransferFunctionManager.h"
#include "vtkNew.h"

#include <map>
#include <string>
#include <vector>

namespace
{
std::vector<std::string> utf8(const QStringList& names)
{
  std::vector<std::string> strings;
  for (const QString& n : names)
  {
    strings.push_back(n.toStdString());
  }
  return strings;
}
} // namespace

QStringList pqSparseVRClassColors::names(vtkSMProxy* editor)
{
  QStringList list;
  if (!editor || !editor->GetProperty("ClassNames"))
  {
    return list;
  }
  vtkSMPropertyHelper helper(editor, "ClassNames");
  for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
  {
    list << QString::fromUtf8(helper.GetAsString(i));
  }
  return list;
}

QList<QColor> pqSparseVRClassColors::colors(vtkSMProxy* editor)
{
  const QStringList classes = names(editor);
  QList<QColor> list;
  std::vector<double> values;
  if (editor && editor->GetProperty("ClassColors"))
  {
    values = vtkSMPropertyHelper(editor, "ClassColors").GetDoubleArray();
  }
  for (int c = 0; c < classes.size(); ++c)
  {
    const std::size_t i = static_cast<std::size_t>(3 * c);
    if (i + 2 < values.size())
    {
      list << QColor::fromRgbF(qBound(0.0, values[i], 1.0), qBound(0.0, values[i + 1], 1.0),
        qBound(0.0, values[i + 2], 1.0));
    }
    else
    {
      list << defaultColor(classes, c);
    }
  }
  return list;
}

QColor pqSparseVRClassColors::defaultColor(const QStringList& names, int index)
{
  std::vector<std::string> classNames = utf8(names);
  while (static_cast<int>(classNames.size()) <= index)
  {
    classNames.push_back("class " + std::to_string(classNames.size() + 1));
  }
  const auto defaults = sparsevr::compositor::defaultClassTransferFunctions(classNames, true);
  const auto& d = defaults[static_cast<std::size_t>(index)];
  if (d.background)
  {
    // The Probabilistic Volume's background grey (transparent there) vanished on a grey CT
    // slice under the background's seeds and overlay: a colour of none of its foreground
    // classes instead (its palette has no cyan).
    return QColor::fromRgbF(0.0, 0.85, 0.95);
  }
  return QColor::fromRgbF(d.color[0], d.color[1], d.color[2]);
}

std::vector<double> pqSparseVRClassColors::colorValues(const QList<QColor>& colors)
{
  std::vector<double> values;
  for (const QColor& c : colors)
  {
    values.push_back(c.redF());
    values.push_back(c.greenF());
    values.push_back(c.blueF());
  }
  return values;
}

QStringList pqSparseVRClassColors::probabilityArrayNames(const QStringList& classNames)
{
  QStringList arrays;
  for (const std::string& a : sparsevr::classArrayNames(utf8(classNames), classNames.size()))
  {
    arrays << QString::fromStdString(a);
  }
  return arrays;
}

void pqSparseVRClassColors::showSeedsAsOverlay(
  vtkSMProxy* display, const QStringList& names, const QList<QColor>& colors)
{
  if (!display)
  {
    return;
  }
  // Only what differs is set: every change of a display's colouring is also seen by the
  // Properties panel, which records it as an undo step of its own.
  const char* colorBy = vtkSMPropertyHelper(display, "ColorArrayName", true).GetInputArrayNameToProcess();
  if (!colorBy || std::string(colorBy) != "Seeds")
  {
    vtkSMPVRepresentationProxy::SetScalarColoring(display, "Seeds", vtkDataObject::POINT);
  }
  configureClassLookupTable(display->GetSessionProxyManager(), "Seeds", names, colors);
  if (vtkSMPropertyHelper(display, "MapScalars", true).GetAsInt() != 1)
  {
    vtkSMPropertyHelper(display, "MapScalars", true).Set(1);
    display->UpdateVTKObjects();
  }
}

void pqSparseVRClassColors::configureClassLookupTable(
  vtkSMSessionProxyManager* pxm, const char* array, const QStringList& names, const QList<QColor>& colors)
{
  vtkNew<vtkSMTransferFunctionManager> manager;
  vtkSMProxy* lut = pxm ? manager->GetColorTransferFunction(array, pxm) : nullptr;
  if (!lut)
  {
    return;
  }
  std::vector<std::string> annotations;
  std::vector<double> indexed;
  for (int c = 0; c < names.size(); ++c)
  {
    annotations.push_back(std::to_string(c + 1));
    annotations.push_back(names[c].toStdString());
    const QColor color = c < colors.size() ? colors[c] : defaultColor(names, c);
    indexed.push_back(color.redF());
    indexed.push_back(color.greenF());
    indexed.push_back(color.blueF());
  }
  std::vector<std::string> currentAnnotations;
  {
    vtkSMPropertyHelper helper(lut, "Annotations");
    for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
    {
      currentAnnotations.emplace_back(helper.GetAsString(i));
    }
  }
  const std::vector<double> currentColors = vtkSMPropertyHelper(lut, "IndexedColors").GetDoubleArray();
  if (vtkSMPropertyHelper(lut, "IndexedLookup").GetAsInt() == 1 && currentAnnotations == annotations &&
    currentColors == indexed && vtkSMPropertyHelper(lut, "NanOpacity").GetAsDouble() == 0.0)
  {
    return;
  }
  vtkSMPropertyHelper(lut, "IndexedLookup").Set(1);
  vtkSMPropertyHelper annotationHelper(lut, "Annotations");
  annotationHelper.SetNumberOfElements(static_cast<unsigned int>(annotations.size()));
  for (unsigned int i = 0; i < annotations.size(); ++i)
  {
    annotationHelper.Set(i, annotations[i].c_str());
  }
  vtkSMPropertyHelper(lut, "IndexedColors").Set(indexed.data(), static_cast<unsigned int>(indexed.size()));
  // 0 (not labeled) is not a category: it takes the NaN colour, made fully transparent, so the
  // slice underneath shows through everywhere but on the seeds
  vtkSMPropertyHelper(lut, "NanOpacity").Set(0.0);
  lut->UpdateVTKObjects();
}

void pqSparseVRClassColors::applyToProbabilityTables(
  pqServer* server, const QStringList& names, const QList<QColor>& colors)
{
  vtkSMSessionProxyManager* pxm = server ? server->proxyManager() : nullptr;
  if (!pxm)
  {
    return;
  }
  const QStringList arrays = probabilityArrayNames(names);
  for (int c = 0; c < names.size() && c < colors.size(); ++c)
  {
    const std::string array = arrays[c].toStdString();
    const std::string registered = vtkSMCoreUtilities::SanitizeName(array) + ".PVLookupTable";
    vtkSMProxy* lut = pxm->GetProxy("lookup_tables", registered.c_str());
    if (!lut)
    {
      continue;
    }
    const QColor& q = colors[c];
    // a constant colour over the probability's whole range, as the Probabilistic Volume's defaults
    const std::vector<double> points = { 0.0, q.redF(), q.greenF(), q.blueF(), 1.0, q.redF(), q.greenF(), q.blueF() };
    if (vtkSMPropertyHelper(lut, "RGBPoints").GetDoubleArray() != points)
    {
      vtkSMPropertyHelper(lut, "RGBPoints").Set(points.data(), 8);
      lut->UpdateVTKObjects();
    }
  }
}

void pqSparseVRClassColors::renameProbabilityArrays(
  pqPipelineSource* forest, const QStringList& before, const QStringList& after)
{
  // the whole lists: a rename can move other classes' arrays too (a name that a lower class's
  // now collides with gets "_<c>", one that no longer collides loses it)
  const QStringList oldArrays = probabilityArrayNames(before);
  const QStringList newArrays = probabilityArrayNames(after);
  std::map<std::string, std::string> renamed;
  for (int c = 0; c < oldArrays.size() && c < newArrays.size(); ++c)
  {
    if (oldArrays[c] != newArrays[c])
    {
      renamed[oldArrays[c].toStdString()] = newArrays[c].toStdString();
    }
  }
  if (!forest || renamed.empty())
  {
    return;
  }
  for (pqDataRepresentation* repr : forest->getOutputPort(0)->getRepresentations(nullptr))
  {
    vtkSMProxy* display = repr->getProxy();
    bool changed = false;
    if (display->GetProperty("ProbabilityArrays"))
    {
      vtkSMPropertyHelper chosen(display, "ProbabilityArrays");
      std::vector<std::string> arrays;
      for (unsigned int i = 0; i < chosen.GetNumberOfElements(); ++i)
      {
        arrays.emplace_back(chosen.GetAsString(i));
      }
      for (unsigned int i = 0; i < arrays.size(); ++i)
      {
        const auto to = renamed.find(arrays[i]);
        if (to != renamed.end())
        {
          chosen.Set(i, to->second.c_str());
          changed = true;
        }
      }
    }
    const char* colorBy = vtkSMPropertyHelper(display, "ColorArrayName", true).GetInputArrayNameToProcess();
    const auto to = colorBy ? renamed.find(colorBy) : renamed.end();
    if (to != renamed.end())
    {
      vtkSMPVRepresentationProxy::SetScalarColoring(display, to->second.c_str(), vtkDataObject::POINT);
      changed = true;
    }
    if (changed)
    {
      display->UpdateVTKObjects();
    }
  }
}

void pqSparseVRClassColors::applyClassVisibility(pqServer* server, const QList<pqPipelineSource*>& forests,
  const QStringList& names, const QList<bool>& shown, const QList<double>& opacities)
{
  vtkSMSessionProxyManager* pxm = server ? server->proxyManager() : nullptr;
  if (!pxm || shown.size() != names.size() || opacities.size() != names.size())
  {
    return;
  }
  vtkNew<vtkSMTransferFunctionManager> manager;
  // 1. the overlay: a per-class opacity in the Label lookup table (in annotation order)
  if (vtkSMProxy* lut = manager->GetColorTransferFunction(PredictedClassArray, pxm))
  {
    std::vector<double> alpha;
    bool all = true;
    for (int c = 0; c < names.size(); ++c)
    {
      alpha.push_back(shown[c] ? opacities[c] : 0.0);
      all = all && alpha.back() == 1.0;
    }
    vtkSMPropertyHelper(lut, "IndexedOpacities").Set(alpha.data(), static_cast<unsigned int>(alpha.size()));
    vtkSMPropertyHelper(lut, "EnableOpacityMapping").Set(all ? 0 : 1);
    lut->UpdateVTKObjects();
  }
  // 2. the Probabilistic Volume: each class's opacity ramp, its default scaled
  const QStringList arrays = probabilityArrayNames(names);
  const auto defaults = sparsevr::compositor::defaultClassTransferFunctions(utf8(names), true);
  for (int c = 0; c < names.size(); ++c)
  {
    const std::string array = arrays[c].toStdString();
    const std::string registered = vtkSMCoreUtilities::SanitizeName(array) + ".PiecewiseFunction";
    if (vtkSMProxy* pwf = pxm->GetProxy("piecewise_functions", registered.c_str()))
    {
      const double top = opacities[c] * defaults[static_cast<std::size_t>(c)].maxOpacity;
      const std::vector<double> points = { 0.0, 0.0, 0.5, 0.0, 1.0, top, 0.5, 0.0 };
      if (vtkSMPropertyHelper(pwf, "Points").GetDoubleArray() != points)
      {
        vtkSMPropertyHelper(pwf, "Points").Set(points.data(), 8);
        pwf->UpdateVTKObjects();
      }
    }
  }
  // 3. the Probabilistic Volume: the shown classes whose arrays the forest makes
  for (pqPipelineSource* forest : forests)
  {
    vtkPVDataInformation* info = forest ? forest->getOutputPort(0)->getDataInformation() : nullptr;
    std::vector<std::string> chosen;
    for (int c = 0; c < names.size(); ++c)
    {
      const std::string array = arrays[c].toStdString();
      if (shown[c] && info && info->GetPointDataInformation()->GetArrayInformation(array.c_str()))
      {
        chosen.push_back(array);
      }
    }
    for (pqDataRepresentation* repr : forest ? forest->getOutputPort(0)->getRepresentations(nullptr) : QList<pqDataRepresentation*>())
    {
      vtkSMProxy* display = repr->getProxy();
      if (!display->GetProperty("ProbabilityArrays"))
      {
        continue;
      }
      vtkSMPropertyHelper helper(display, "ProbabilityArrays");
      std::vector<std::string> current;
      for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
      {
        current.emplace_back(helper.GetAsString(i));
      }
      if (current != chosen)
      {
        helper.SetNumberOfElements(static_cast<unsigned int>(chosen.size()));
        for (std::size_t i = 0; i < chosen.size(); ++i)
        {
          helper.Set(static_cast<unsigned int>(i), chosen[i].c_str());
        }
        display->UpdateVTKObjects();
      }
    }
  }
}
