#include "pqSparseVRSliceOverlay.h"

#include "pqSparseVRClassColors.h"
#include "pqSparseVRObserver.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqObjectBuilder.h"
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
#include <cmath>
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
int sliceModeOfNormal(int axis)
{
  return axis == 0 ? 6 : (axis == 1 ? 7 : 5);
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

// The voxels an Orthographic Slice View's pane at `position` shows along its normal `axis`: the
// fewest voxel planes that hold the position strictly inside (clamped to the volume): the two
// around it, or, on a plane, that plane and its neighbours. The view cuts each display with a
// plane at its slice position, interpolating between the planes around it; a plane that is a
// face of the subset cuts nothing: a subset one voxel thick left every pane empty, and the two
// planes from the one at the position left the panes empty whenever it was on a voxel plane.
// Each plane more is more voxels for the forest to predict and for the view to slice (four
// slice representations per subset, each building a point locator over all of its points).
std::array<int, 6> paneExtent(vtkSMProxy* volume, int port, const double position[3], int axis)
{
  auto source = vtkSMSourceProxy::SafeDownCast(volume);
  vtkPVDataInformation* info = source ? source->GetDataInformation(port) : nullptr;
  if (!info || info->GetNumberOfPoints() == 0)
  {
    return { 0, -1, 0, -1, 0, -1 };
  }
  const int* whole = info->GetExtent();
  double bounds[6];
  info->GetBounds(bounds);
  const int count = whole[2 * axis + 1] - whole[2 * axis];
  const double length = bounds[2 * axis + 1] - bounds[2 * axis];
  const double spacing = count > 0 && length > 0 ? length / count : 1.0;
  const double index = (position[axis] - bounds[2 * axis]) / spacing;
  // on a voxel plane to a millionth of a voxel (positions typed, or stepped a voxel at a time)
  const bool onPlane = std::abs(index - std::round(index)) < 1e-6;
  const double first = onPlane ? std::round(index) - 1 : std::floor(index);
  const double last = onPlane ? std::round(index) + 1 : std::floor(index) + 1;
  const auto clamp = [count](double i) { return static_cast<int>(std::max(0.0, std::min(static_cast<double>(count), i))); };
  std::array<int, 6> voi{ whole[0], whole[1], whole[2], whole[3], whole[4], whole[5] };
  voi[2 * axis] = whole[2 * axis] + clamp(first);
  voi[2 * axis + 1] = whole[2 * axis] + clamp(last);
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

// An Extract Subset of the forest on `voi`, registered as `name`: through it the pipeline asks
// the forest for those voxels only (the VOI is set before the filter's first pipeline pass,
// which would find its default VOI invalid).
pqPipelineSource* makeSubset(pqPipelineSource* forest, const std::array<int, 6>& voi, const char* name)
{
  vtkSMSessionProxyManager* pxm = forest->proxyManager();
  vtkSmartPointer<vtkSMProxy> subset;
  subset.TakeReference(pxm->NewProxy("filters", "ExtractGrid"));
  if (!subset)
  {
    return nullptr;
  }
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  controller->PreInitializeProxy(subset);
  vtkSMPropertyHelper(subset, "Input").Set(forest->getProxy(), 0);
  vtkSMPropertyHelper(subset, "VOI").Set(voi.data(), 6);
  controller->PostInitializeProxy(subset);
  controller->RegisterPipelineProxy(subset, name);
  auto source = pqApplicationCore::instance()->getServerManagerModel()->findItem<pqPipelineSource*>(subset);
  if (source)
  {
    source->setModifiedState(pqProxy::UNMODIFIED);
  }
  return source;
}

// `subset` shown in `view` as a Slice in the classes' colours, hidden. Not through the
// controller's Show, which updates the source to choose a representation: the forest cannot
// classify before two classes have strokes, so nothing may ask it yet.
vtkSmartPointer<vtkSMProxy> makeDisplay(pqPipelineSource* subset, pqView* view, double opacity, int normal)
{
  vtkSmartPointer<vtkSMProxy> display;
  display.TakeReference(subset->proxyManager()->NewProxy("representations", "UniformGridRepresentation"));
  if (!display)
  {
    return nullptr;
  }
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  controller->PreInitializeProxy(display);
  vtkSMPropertyHelper(display, "Input").Set(subset->getProxy(), 0);
  vtkSMPropertyHelper(display, "Visibility").Set(0);
  controller->PostInitializeProxy(display);
  controller->RegisterRepresentationProxy(display);
  vtkSMPropertyHelper(view->getProxy(), "Representations").Add(display);
  view->getProxy()->UpdateVTKObjects();
  vtkSMPropertyHelper(display, "Representation").Set("Slice");
  vtkSMPropertyHelper(display, "SliceMode").Set(sliceModeOfNormal(normal));
  colourByPrediction(display, opacity);
  vtkSMPropertyHelper(display, "Visibility").Set(0);
  display->UpdateVTKObjects();
  return display;
}

// `subset` shown in the Orthographic Slice View `view`, through the controller: the view's own
// representation (its panes cut it at the slice position; a plain UniformGridRepresentation added
// by hand showed in no pane). Only once the forest can classify, as showing updates the subset.
vtkSMProxy* showInPanes(pqPipelineSource* subset, pqView* view, double opacity)
{
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  vtkSMProxy* display = controller->Show(vtkSMSourceProxy::SafeDownCast(subset->getProxy()), 0, view->getViewProxy());
  if (display)
  {
    colourByPrediction(display, opacity);
    display->UpdateVTKObjects();
  }
  return display;
}

// Sets `voi` on `subset` when it differs; true if it did.
bool setExtent(pqPipelineSource* subset, const std::array<int, 6>& voi)
{
  vtkSMProxy* proxy = subset->getProxy();
  std::array<int, 6> current{};
  vtkSMPropertyHelper(proxy, "VOI").Get(current.data(), 6);
  if (current == voi || voi[1] < voi[0])
  {
    return false;
  }
  vtkSMPropertyHelper(proxy, "VOI").Set(voi.data(), 6);
  proxy->UpdateVTKObjects();
  subset->setModifiedState(pqProxy::UNMODIFIED);
  return true;
}

// Shows or hides `display` at `opacity`; true if anything changed.
bool setShownAndOpacity(vtkSMProxy* display, bool shown, double opacity)
{
  if (!display ||
    (vtkSMPropertyHelper(display, "Visibility").GetAsInt() == (shown ? 1 : 0) &&
      vtkSMPropertyHelper(display, "Opacity").GetAsDouble() == opacity))
  {
    return false;
  }
  vtkSMPropertyHelper(display, "Visibility").Set(shown ? 1 : 0);
  vtkSMPropertyHelper(display, "Opacity").Set(opacity);
  display->UpdateVTKObjects();
  return true;
}

const char* const PaneNames[3] = { "Prediction on the YZ pane", "Prediction on the XZ pane", "Prediction on the XY pane" };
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
  // per Orthographic Slice View: one subset per 2D pane (normal x, y, z) at the view's
  // SlicePosition, and the observer of that position
  struct Panes
  {
    QPointer<pqView> View;
    std::array<QPointer<pqPipelineSource>, 3> Subsets;
    std::array<vtkWeakPointer<vtkSMProxy>, 3> Displays;
    vtkWeakPointer<vtkSMProperty> Position;
    unsigned long Tag = 0;
  };
  std::vector<Panes> Orthographic;
  vtkSmartPointer<pqSparseVRObserver> PaneObserver;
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
    for (auto& panes : this->Orthographic)
    {
      if (panes.Position)
      {
        panes.Position->RemoveObserver(panes.Tag);
      }
    }
    this->Orthographic.clear();
  }
};

pqSparseVRSliceOverlay::pqSparseVRSliceOverlay(QObject* parent)
  : Superclass(parent)
  , Internal(new Internals)
{
  this->Internal->Observer = vtkSmartPointer<pqSparseVRObserver>::New();
  this->Internal->Observer->SetCallback([this](vtkObject*, unsigned long, vtkCommand*) { this->followSlice(); });
  this->Internal->PaneObserver = vtkSmartPointer<pqSparseVRObserver>::New();
  this->Internal->PaneObserver->SetCallback([this](vtkObject*, unsigned long, vtkCommand*) { this->followPanes(); });
  // the volume shown in an Orthographic Slice View after the classification: its panes too
  QObject::connect(pqApplicationCore::instance()->getServerManagerModel(), &pqServerManagerModel::representationAdded,
    this, [this]() { QTimer::singleShot(0, this, &pqSparseVRSliceOverlay::followOrthographicViews); });
  // closed (the frame's Close, or Delete from Python: both unregister the view)
  QObject::connect(pqApplicationCore::instance()->getServerManagerModel(), &pqServerManagerModel::preViewRemoved,
    this, &pqSparseVRSliceOverlay::removePanes);
}

void pqSparseVRSliceOverlay::removePanes(pqView* view)
{
  Internals& d = *this->Internal;
  auto panes = std::find_if(
    d.Orthographic.begin(), d.Orthographic.end(), [view](const Internals::Panes& p) { return p.View == view; });
  if (panes == d.Orthographic.end())
  {
    return;
  }
  if (panes->Position)
  {
    panes->Position->RemoveObserver(panes->Tag);
  }
  const auto subsets = panes->Subsets;
  d.Orthographic.erase(panes);
  // the subsets serve that view's panes only; part of the closing's undo set, if any, so that
  // its Undo brings them back with the view's displays of them
  for (const auto& subset : subsets)
  {
    if (subset)
    {
      pqApplicationCore::instance()->getObjectBuilder()->destroy(subset);
    }
  }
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
  d.Subset = makeSubset(forest, sliceExtent(slice), "Prediction on the slice");
  if (!d.Subset)
  {
    return;
  }
  d.Forest = forest;
  d.Slice = slice;
  d.View = view;
  d.Display = makeDisplay(d.Subset, view, d.Opacity, normalOfSliceMode(vtkSMPropertyHelper(slice, "SliceMode").GetAsInt()));
  if (!d.Display)
  {
    return;
  }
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

QList<pqPipelineSource*> pqSparseVRSliceOverlay::sources() const
{
  QList<pqPipelineSource*> sources;
  if (this->Internal->Subset)
  {
    sources << this->Internal->Subset;
  }
  for (const auto& panes : this->Internal->Orthographic)
  {
    for (const auto& subset : panes.Subsets)
    {
      if (subset)
      {
        sources << subset;
      }
    }
  }
  return sources;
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
  // a consequence of the slice shown, not an edit of its own
  pqScopedUndoExclude notUndoable;
  setExtent(d.Subset, voi);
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
  d.Orthographic.erase(std::remove_if(d.Orthographic.begin(), d.Orthographic.end(),
                         [](const Internals::Panes& panes) { return !panes.View; }),
    d.Orthographic.end());
  for (pqView* view : pqApplicationCore::instance()->getServerManagerModel()->findItems<pqView*>())
  {
    if (!isOrthographicSliceView(view->getProxy()))
    {
      continue;
    }
    bool showsVolume = false;
    for (pqRepresentation* r : view->getRepresentations())
    {
      auto repr = qobject_cast<pqDataRepresentation*>(r);
      pqPipelineSource* input = repr ? repr->getInput() : nullptr;
      showsVolume = showsVolume || (input && input->getProxy() == volume && repr->isVisible());
    }
    auto panes = std::find_if(d.Orthographic.begin(), d.Orthographic.end(),
      [view](const Internals::Panes& p) { return p.View == view; });
    if (panes == d.Orthographic.end())
    {
      if (!(showsVolume && shown))
      {
        continue;
      }
      // only once the forest can classify: the panes' first render asks it for their slices
      Internals::Panes created;
      created.View = view;
      double position[3];
      vtkSMPropertyHelper(view->getProxy(), "SlicePosition").Get(position, 3);
      for (int axis = 0; axis < 3; ++axis)
      {
        created.Subsets[axis] = makeSubset(d.Forest, paneExtent(volume, vtkSMPropertyHelper(d.Slice, "Input").GetOutputPort(0), position, axis), PaneNames[axis]);
        created.Displays[axis] = created.Subsets[axis] ? showInPanes(created.Subsets[axis], view, d.Opacity) : nullptr;
      }
      created.Position = view->getProxy()->GetProperty("SlicePosition");
      created.Tag = created.Position ? created.Position->AddObserver(vtkCommand::ModifiedEvent, d.PaneObserver) : 0;
      d.Orthographic.push_back(created);
      panes = d.Orthographic.end() - 1;
    }
    bool changed = false;
    for (const auto& display : panes->Displays)
    {
      changed = setShownAndOpacity(display, showsVolume && shown, d.Opacity) || changed;
    }
    if (changed)
    {
      view->render();
    }
  }
  this->followPanes();
}

void pqSparseVRSliceOverlay::followPanes()
{
  Internals& d = *this->Internal;
  if (!d.Slice)
  {
    return;
  }
  vtkSMPropertyHelper input(d.Slice, "Input");
  // a consequence of the view's slice position, not an edit of its own
  pqScopedUndoExclude notUndoable;
  for (const auto& panes : d.Orthographic)
  {
    if (!panes.View)
    {
      continue;
    }
    double position[3];
    vtkSMPropertyHelper(panes.View->getProxy(), "SlicePosition").Get(position, 3);
    for (int axis = 0; axis < 3; ++axis)
    {
      if (panes.Subsets[axis])
      {
        setExtent(panes.Subsets[axis], paneExtent(input.GetAsProxy(0), input.GetOutputPort(0), position, axis));
      }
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
