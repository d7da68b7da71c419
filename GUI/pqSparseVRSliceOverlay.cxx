#include "pqSparseVRSliceOverlay.h"

#include "pqSparseVRClassColors.h"
#include "pqSparseVRObserver.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"
#include "pqView.h"
#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkPVDataInformation.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <QTimer>

#include <algorithm>
#include <cstring>
#include <array>
#include <vector>

namespace
{
// SliceMode of a Slice representation: 5 XY plane (normal z), 6 YZ plane (normal x), 7 XZ plane (normal y)
int normalOfSliceMode(int mode)
{
  return mode == 6 ? 0 : (mode == 7 ? 1 : 2);
}
// The voxels a Slice representation shows of its input, as an extent one voxel thick.
std::array<int, 6> sliceExtent(vtkSMProxy* slice)
{
  vtkSMPropertyHelper input(slice, "Input");
  auto volume = vtkSMSourceProxy::SafeDownCast(input.GetAsProxy(0));
  vtkPVDataInformation* info = volume ? volume->GetDataInformation(input.GetOutputPort(0)) : nullptr;
  if (!info || info->GetNumberOfPoints() == 0)
  {
    return { 0, -1, 0, -1, 0, -1 };
  }
  const int* whole = info->GetExtent();
  const int axis = normalOfSliceMode(vtkSMPropertyHelper(slice, "SliceMode").GetAsInt());
  // the index counts from the extent's start and is clamped, as the slice mapper does
  const int last = whole[2 * axis + 1] - whole[2 * axis];
  const int index = std::max(0, std::min(last, vtkSMPropertyHelper(slice, "Slice").GetAsInt()));
  std::array<int, 6> voi{ whole[0], whole[1], whole[2], whole[3], whole[4], whole[5] };
  voi[2 * axis] = voi[2 * axis + 1] = whole[2 * axis] + index;
  return voi;
}

// A display of the forest's output in the classes' colours (its Label through the classes'
// lookup table), translucent over the grey slice.
void colourByPrediction(vtkSMProxy* display, double opacity)
{
  vtkSMPVRepresentationProxy::SetScalarColoring(display, pqSparseVRClassColors::PredictedClassArray, vtkDataObject::POINT);
  vtkSMPropertyHelper(display, "MapScalars", true).Set(1);
  vtkSMPropertyHelper(display, "Opacity").Set(opacity);
}
} // namespace

struct pqSparseVRSliceOverlay::Internals
{
  QPointer<pqPipelineSource> Subset;
  QPointer<pqPipelineSource> Forest;
  QPointer<pqRenderView> View;
  vtkWeakPointer<vtkSMProxy> Slice;
  vtkWeakPointer<vtkSMProxy> Display;
  std::vector<std::pair<vtkWeakPointer<vtkSMProperty>, unsigned long>> Tags;
  vtkSmartPointer<pqSparseVRObserver> Observer;
  bool Enabled = true;
  bool Classified = false;
  double Opacity = pqSparseVRSliceOverlay::DefaultOpacity;

  void unobserve()
  {
    for (auto& t : this->Tags)
    {
      if (t.first)
      {
        t.first->RemoveObserver(t.second);
      }
    }
    this->Tags.clear();
  }
};

pqSparseVRSliceOverlay::pqSparseVRSliceOverlay(QObject* parent)
  : Superclass(parent)
  , Internal(new Internals)
{
  this->Internal->Observer = vtkSmartPointer<pqSparseVRObserver>::New();
  this->Internal->Observer->SetCallback([this](vtkObject*, unsigned long, vtkCommand*) { this->followSlice(); });
  // the volume shown in an Orthographic Slice View after the classification: its panes too
  QObject::connect(pqApplicationCore::instance()->getServerManagerModel(), &pqServerManagerModel::representationAdded,
    this, [this]() { QTimer::singleShot(0, this, &pqSparseVRSliceOverlay::followOrthographicViews); });
}

bool pqSparseVRSliceOverlay::isOrthographicSliceView(vtkSMProxy* view)
{
  return view && std::strcmp(view->GetXMLName(), "OrthographicSliceView") == 0;
}

pqSparseVRSliceOverlay::~pqSparseVRSliceOverlay()
{
  this->Internal->unobserve();
}

void pqSparseVRSliceOverlay::create(pqPipelineSource* forest, vtkSMProxy* slice, pqRenderView* view)
{
  Internals& d = *this->Internal;
  d.unobserve();
  d.Subset = nullptr;
  d.Display = nullptr;
  d.Classified = false;
  if (!forest || !slice || !view)
  {
    return;
  }
  // the VOI set before the filter's first pipeline pass, which would find its default VOI invalid
  vtkSMSessionProxyManager* pxm = forest->proxyManager();
  vtkSmartPointer<vtkSMProxy> subset;
  subset.TakeReference(pxm->NewProxy("filters", "ExtractGrid"));
  if (!subset)
  {
    return;
  }
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  controller->PreInitializeProxy(subset);
  vtkSMPropertyHelper(subset, "Input").Set(forest->getProxy(), 0);
  const std::array<int, 6> voi = sliceExtent(slice);
  vtkSMPropertyHelper(subset, "VOI").Set(voi.data(), 6);
  controller->PostInitializeProxy(subset);
  controller->RegisterPipelineProxy(subset, "Prediction on the slice");
  d.Subset = pqApplicationCore::instance()->getServerManagerModel()->findItem<pqPipelineSource*>(subset);
  if (!d.Subset)
  {
    return;
  }
  d.Subset->setModifiedState(pqProxy::UNMODIFIED);
  d.Forest = forest;
  d.Slice = slice;
  d.View = view;
  // Not through the controller's Show, which updates the source to choose a representation:
  // the forest cannot classify before two classes have strokes, so nothing may ask it yet.
  vtkSmartPointer<vtkSMProxy> display;
  display.TakeReference(pxm->NewProxy("representations", "UniformGridRepresentation"));
  if (!display)
  {
    return;
  }
  controller->PreInitializeProxy(display);
  vtkSMPropertyHelper(display, "Input").Set(d.Subset->getProxy(), 0);
  vtkSMPropertyHelper(display, "Visibility").Set(0);
  controller->PostInitializeProxy(display);
  controller->RegisterRepresentationProxy(display);
  vtkSMPropertyHelper(view->getProxy(), "Representations").Add(display);
  view->getProxy()->UpdateVTKObjects();
  d.Display = display;
  vtkSMPropertyHelper(d.Display, "Representation").Set("Slice");
  colourByPrediction(d.Display, d.Opacity);
  vtkSMPropertyHelper(d.Display, "Visibility").Set(0);
  d.Display->UpdateVTKObjects();
  for (const char* name : { "Slice", "SliceMode" })
  {
    if (vtkSMProperty* property = slice->GetProperty(name))
    {
      d.Tags.emplace_back(property, property->AddObserver(vtkCommand::ModifiedEvent, d.Observer));
    }
  }
}

pqPipelineSource* pqSparseVRSliceOverlay::source() const
{
  return this->Internal->Subset;
}

pqRenderView* pqSparseVRSliceOverlay::view() const
{
  return this->Internal->View;
}

void pqSparseVRSliceOverlay::followSlice()
{
  Internals& d = *this->Internal;
  if (!d.Subset || !d.Slice)
  {
    return;
  }
  const std::array<int, 6> voi = sliceExtent(d.Slice);
  if (voi[1] < voi[0])
  {
    return; // no volume (yet)
  }
  const int mode = vtkSMPropertyHelper(d.Slice, "SliceMode").GetAsInt();
  vtkSMProxy* subset = d.Subset->getProxy();
  std::array<int, 6> current{};
  vtkSMPropertyHelper(subset, "VOI").Get(current.data(), 6);
  // a consequence of the slice shown, not an edit of its own
  pqScopedUndoExclude notUndoable;
  if (current != voi)
  {
    vtkSMPropertyHelper(subset, "VOI").Set(voi.data(), 6);
    subset->UpdateVTKObjects();
    d.Subset->setModifiedState(pqProxy::UNMODIFIED);
  }
  if (d.Display && vtkSMPropertyHelper(d.Display, "SliceMode").GetAsInt() != mode)
  {
    vtkSMPropertyHelper(d.Display, "SliceMode").Set(mode);
    d.Display->UpdateVTKObjects();
  }
}

void pqSparseVRSliceOverlay::followOrthographicViews()
{
  Internals& d = *this->Internal;
  if (!d.Forest || !d.Slice)
  {
    return;
  }
  vtkSMProxy* volume = vtkSMPropertyHelper(d.Slice, "Input").GetAsProxy(0);
  const bool shown = d.Enabled && d.Classified;
  pqScopedUndoExclude notUndoable;
  for (pqView* view : pqApplicationCore::instance()->getServerManagerModel()->findItems<pqView*>())
  {
    if (!isOrthographicSliceView(view->getProxy()))
    {
      continue;
    }
    bool showsVolume = false;
    vtkSMProxy* display = nullptr;
    for (pqRepresentation* r : view->getRepresentations())
    {
      auto repr = qobject_cast<pqDataRepresentation*>(r);
      pqPipelineSource* input = repr ? repr->getInput() : nullptr;
      showsVolume = showsVolume || (input && input->getProxy() == volume && repr->isVisible());
      display = input == d.Forest ? repr->getProxy() : display;
    }
    if (!display && !(showsVolume && shown))
    {
      continue;
    }
    bool changed = false;
    if (!display)
    {
      // only once the forest can classify: showing asks it for its output
      vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
      display = controller->Show(vtkSMSourceProxy::SafeDownCast(d.Forest->getProxy()), 0, view->getViewProxy());
      if (!display)
      {
        continue;
      }
      colourByPrediction(display, d.Opacity);
      changed = true;
    }
    const int visibility = showsVolume && shown ? 1 : 0;
    if (vtkSMPropertyHelper(display, "Visibility").GetAsInt() != visibility ||
      vtkSMPropertyHelper(display, "Opacity").GetAsDouble() != d.Opacity)
    {
      vtkSMPropertyHelper(display, "Visibility").Set(visibility);
      vtkSMPropertyHelper(display, "Opacity").Set(d.Opacity);
      changed = true;
    }
    if (changed)
    {
      display->UpdateVTKObjects();
      view->render();
    }
  }
}

void pqSparseVRSliceOverlay::setShown(bool shown)
{
  Internals& d = *this->Internal;
  if (!d.Display || vtkSMPropertyHelper(d.Display, "Visibility").GetAsInt() == (shown ? 1 : 0))
  {
    return;
  }
  pqScopedUndoExclude notUndoable;
  vtkSMPropertyHelper(d.Display, "Visibility").Set(shown ? 1 : 0);
  d.Display->UpdateVTKObjects();
}

void pqSparseVRSliceOverlay::setEnabled(bool enabled)
{
  Internals& d = *this->Internal;
  d.Enabled = enabled;
  this->setShown(d.Enabled && d.Classified);
  this->followOrthographicViews();
  if (d.View)
  {
    d.View->render();
  }
}

bool pqSparseVRSliceOverlay::isEnabled() const
{
  return this->Internal->Enabled;
}

void pqSparseVRSliceOverlay::setOpacity(double opacity)
{
  Internals& d = *this->Internal;
  d.Opacity = opacity;
  this->followOrthographicViews();
  if (d.Display && vtkSMPropertyHelper(d.Display, "Opacity").GetAsDouble() != opacity)
  {
    pqScopedUndoExclude notUndoable;
    vtkSMPropertyHelper(d.Display, "Opacity").Set(opacity);
    d.Display->UpdateVTKObjects();
    if (d.View)
    {
      d.View->render();
    }
  }
}

double pqSparseVRSliceOverlay::opacity() const
{
  return this->Internal->Opacity;
}

void pqSparseVRSliceOverlay::update()
{
  Internals& d = *this->Internal;
  d.Classified = true;
  this->followSlice();
  this->setShown(d.Enabled);
  this->followOrthographicViews();
}

void pqSparseVRSliceOverlay::hide()
{
  this->Internal->Classified = false;
  this->setShown(false);
  this->followOrthographicViews();
}
