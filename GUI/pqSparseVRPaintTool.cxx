#include "pqSparseVRPaintTool.h"

#include <QCoreApplication>
#include <QEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWidget>

#include "pqSparseVRObserver.h"

#include "pqApplicationCore.h"
#include "pqProgressManager.h"
#include "pqRenderView.h"
#include "pqServerManagerModel.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <QPointer>
#include <QTimer>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace
{
constexpr double Priority = 10.0; // ahead of the interactor style (0) and ParaView's helpers
constexpr int CircleSegments = 48;
} // namespace

struct pqSparseVRPaintTool::Internals
{
  struct Watched
  {
    vtkWeakPointer<vtkRenderWindowInteractor> Interactor;
    std::vector<unsigned long> Tags;
  };
  pqSparseVRPaintTool::Mode Mode = pqSparseVRPaintTool::Navigate;
  pqSparseVRGrid Grid;
  double Radius = 1.0;
  QColor Color = Qt::yellow;
  std::map<pqView*, Watched> Views;
  vtkSmartPointer<pqSparseVRObserver> Observer;

  // the stroke being painted
  QPointer<pqView> StrokeView;
  pqSparseVRSlicePlane Plane;
  std::vector<std::array<double, 3>> Points;
  std::array<double, 3> Cursor{ 0, 0, 0 };
  vtkNew<vtkPolyData> Feedback;
  vtkNew<vtkPolyDataMapper> FeedbackMapper;
  vtkNew<vtkActor> FeedbackActor;
  vtkWeakPointer<vtkRenderer> FeedbackRenderer;

  // while the 3D update runs: the press that interrupted it and the mouse events after it
  bool Holding = false;
  std::vector<std::pair<QPointer<QObject>, std::unique_ptr<QMouseEvent>>> Held;
  std::vector<QPointer<QWidget>> Unblocked;

  bool isViewWidget(QObject* object) const
  {
    for (const auto& v : this->Views)
    {
      QWidget* widget = v.first->widget();
      for (QObject* o = object; widget && o; o = o->parent())
      {
        if (o == widget)
        {
          return true;
        }
      }
    }
    return false;
  }

  pqView* viewOf(vtkObject* interactor) const
  {
    for (const auto& v : this->Views)
    {
      if (v.second.Interactor.GetPointer() == interactor)
      {
        return v.first;
      }
    }
    return nullptr;
  }
};

pqSparseVRPaintTool::pqSparseVRPaintTool(QObject* parent)
  : Superclass(parent)
  , Internal(new Internals)
{
  this->Internal->Observer = vtkSmartPointer<pqSparseVRObserver>::New();
  this->Internal->Observer->SetCallback(
    [this](vtkObject* caller, unsigned long event, vtkCommand* command) { this->onEvent(caller, event, command); });
  this->Internal->FeedbackMapper->SetInputData(this->Internal->Feedback);
  this->Internal->FeedbackActor->SetMapper(this->Internal->FeedbackMapper);
  this->Internal->FeedbackActor->GetProperty()->SetLineWidth(2.0);
  this->Internal->FeedbackActor->GetProperty()->LightingOff();
  this->Internal->FeedbackActor->PickableOff();

  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  // a new view's interactor exists once its widget does: look again when control is back
  QObject::connect(model, &pqServerManagerModel::viewAdded, this,
    [this](pqView*) { QTimer::singleShot(0, this, &pqSparseVRPaintTool::watchViews); });
  QObject::connect(model, &pqServerManagerModel::viewRemoved, this, &pqSparseVRPaintTool::unwatchView);
  this->watchViews();
}

pqSparseVRPaintTool::~pqSparseVRPaintTool()
{
  this->updateFeedback(false);
  for (auto& v : this->Internal->Views)
  {
    if (v.second.Interactor)
    {
      for (unsigned long tag : v.second.Tags)
      {
        v.second.Interactor->RemoveObserver(tag);
      }
    }
  }
}

void pqSparseVRPaintTool::setMode(Mode mode)
{
  this->Internal->Mode = mode;
  this->watchViews();
}

pqSparseVRPaintTool::Mode pqSparseVRPaintTool::mode() const
{
  return this->Internal->Mode;
}

void pqSparseVRPaintTool::setGrid(const pqSparseVRGrid& grid)
{
  this->Internal->Grid = grid;
}

const pqSparseVRGrid& pqSparseVRPaintTool::grid() const
{
  return this->Internal->Grid;
}

void pqSparseVRPaintTool::setBrush(double radius, const QColor& color)
{
  this->Internal->Radius = radius;
  this->Internal->Color = color;
}

void pqSparseVRPaintTool::watchViews()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  for (pqRenderView* view : model->findItems<pqRenderView*>())
  {
    vtkRenderWindowInteractor* interactor = view->getRenderViewProxy()->GetInteractor();
    auto it = this->Internal->Views.find(view);
    if (!interactor || (it != this->Internal->Views.end() && it->second.Interactor.GetPointer() == interactor))
    {
      continue;
    }
    Internals::Watched w;
    w.Interactor = interactor;
    if (QWidget* widget = view->widget())
    {
      // the view's widget takes the keys' focus; its children in case it is a container
      widget->installEventFilter(this);
      for (QWidget* child : widget->findChildren<QWidget*>())
      {
        child->installEventFilter(this);
      }
    }
    for (unsigned long event : { vtkCommand::LeftButtonPressEvent, vtkCommand::MouseMoveEvent,
           vtkCommand::LeftButtonReleaseEvent, vtkCommand::MouseWheelForwardEvent,
           vtkCommand::MouseWheelBackwardEvent, vtkCommand::KeyPressEvent })
    {
      w.Tags.push_back(interactor->AddObserver(event, this->Internal->Observer, Priority));
    }
    this->Internal->Views[view] = w;
  }
}

void pqSparseVRPaintTool::setHoldingPresses(bool on)
{
  Internals& d = *this->Internal;
  if (on == d.Holding)
  {
    return;
  }
  d.Holding = on;
  pqProgressManager* progress = pqApplicationCore::instance()->getProgressManager();
  if (on)
  {
    for (const auto& v : d.Views)
    {
      if (QWidget* widget = v.first->widget())
      {
        progress->addNonBlockableObject(widget);
        d.Unblocked.emplace_back(widget);
      }
    }
    return;
  }
  for (const auto& widget : d.Unblocked)
  {
    progress->removeNonBlockableObject(widget);
  }
  d.Unblocked.clear();
  // the update has unwound: the held stroke begins now, its events in the order they came
  auto held = std::move(d.Held);
  d.Held.clear();
  for (auto& e : held)
  {
    if (e.first)
    {
      QCoreApplication::sendEvent(e.first, e.second.get());
    }
  }
}

bool pqSparseVRPaintTool::holdOrDrop(QObject* watched, QEvent* event)
{
  Internals& d = *this->Internal;
  const QEvent::Type type = event->type();
  const bool mouse = type == QEvent::MouseButtonPress || type == QEvent::MouseButtonRelease ||
    type == QEvent::MouseButtonDblClick || type == QEvent::MouseMove;
  if (!d.Holding || !d.isViewWidget(watched))
  {
    return false;
  }
  if (!mouse)
  {
    // keys, the wheel, a context menu on a view would render it in the middle of the update
    return dynamic_cast<QInputEvent*>(event) != nullptr;
  }
  auto m = static_cast<QMouseEvent*>(event);
  const bool interrupting = d.Held.empty() && type == QEvent::MouseButtonPress && m->button() == Qt::LeftButton &&
    d.Mode != Navigate && d.Grid.Valid;
  if (!interrupting && d.Held.empty())
  {
    return true; // no stroke begun: the camera waits for the update, as any input does
  }
  d.Held.emplace_back(watched, std::unique_ptr<QMouseEvent>(new QMouseEvent(type, m->localPos(), m->windowPos(),
                                 m->screenPos(), m->button(), m->buttons(), m->modifiers(), m->source())));
  if (interrupting)
  {
    // only the flag is set here: the algorithm stops at its next checkpoint and the update
    // unwinds; nothing of the pipeline runs inside this progress callback
    pqApplicationCore::instance()->getProgressManager()->triggerAbort();
    Q_EMIT this->updateInterrupted();
  }
  return true;
}

bool pqSparseVRPaintTool::eventFilter(QObject* watched, QEvent* event)
{
  if (this->holdOrDrop(watched, event))
  {
    return true;
  }
  const QEvent::Type type = event->type();
  if (this->Internal->Mode == Navigate || (type != QEvent::ShortcutOverride && type != QEvent::KeyPress))
  {
    return Superclass::eventFilter(watched, event);
  }
  auto key = static_cast<QKeyEvent*>(event);
  if (key->key() != Qt::Key_Z || !(key->modifiers() & Qt::ControlModifier))
  {
    return Superclass::eventFilter(watched, event);
  }
  if (type == QEvent::ShortcutOverride)
  {
    // claimed by the view, so that Edit > Undo's shortcut (the same keys) does not take it and
    // Qt delivers the key press here
    event->accept();
    return true;
  }
  Q_EMIT this->undoRequested((key->modifiers() & Qt::ShiftModifier) != 0);
  return true;
}

void pqSparseVRPaintTool::unwatchView(pqView* view)
{
  auto it = this->Internal->Views.find(view);
  if (it == this->Internal->Views.end())
  {
    return;
  }
  if (it->second.Interactor)
  {
    for (unsigned long tag : it->second.Tags)
    {
      it->second.Interactor->RemoveObserver(tag);
    }
  }
  if (this->Internal->StrokeView == view)
  {
    this->updateFeedback(false);
    this->Internal->StrokeView = nullptr;
    this->Internal->Points.clear();
  }
  this->Internal->Views.erase(it);
}

void pqSparseVRPaintTool::onEvent(vtkObject* caller, unsigned long event, vtkCommand* command)
{
  Internals& d = *this->Internal;
  auto interactor = vtkRenderWindowInteractor::SafeDownCast(caller);
  pqView* view = d.viewOf(caller);
  if (!interactor || !view)
  {
    return;
  }
  const int* position = interactor->GetEventPosition();
  const bool stroking = d.StrokeView == view && !d.Points.empty();
  if (!stroking && this->onKeyOrWheel(caller, view, event))
  {
    command->AbortFlagOn();
    return;
  }

  if (event == vtkCommand::LeftButtonPressEvent)
  {
    if (d.Mode == Navigate || !d.Grid.Valid)
    {
      return;
    }
    const pqSparseVRSlicePlane plane = pqSparseVRSlicePlane::find(view, d.Grid, position[0], position[1]);
    double world[3];
    if (!plane.Valid || !plane.pick(position[0], position[1], world))
    {
      Q_EMIT this->message(tr("Paint on a slice of the volume: show it as Slice in a render view, or use "
                              "a 2D pane of the Orthographic Slice View."));
      return;
    }
    d.StrokeView = view;
    d.Plane = plane;
    d.Points.assign(1, { world[0], world[1], world[2] });
    d.Cursor = d.Points.back();
    command->AbortFlagOn();
    Q_EMIT this->strokeStarted();
    this->updateFeedback(true);
  }
  else if (event == vtkCommand::MouseMoveEvent && stroking)
  {
    double world[3];
    if (d.Mode != RegionGrow && d.Plane.pick(position[0], position[1], world))
    {
      d.Cursor = { world[0], world[1], world[2] };
      // points closer than a third of a voxel add nothing to the stroke's voxels
      const auto& last = d.Points.back();
      const double step = d.Grid.smallestSpacing(d.Plane.Axis) / 3.0;
      const double dx = world[0] - last[0], dy = world[1] - last[1], dz = world[2] - last[2];
      if (dx * dx + dy * dy + dz * dz >= step * step)
      {
        d.Points.push_back(d.Cursor);
      }
      this->updateFeedback(true);
    }
    command->AbortFlagOn();
  }
  else if (event == vtkCommand::LeftButtonReleaseEvent && stroking)
  {
    if (d.Mode != RegionGrow)
    {
      const auto& last = d.Points.back();
      if (last != d.Cursor)
      {
        d.Points.push_back(d.Cursor);
      }
    }
    QVector<double> values;
    for (const auto& p : d.Points)
    {
      values << p[0] << p[1] << p[2];
    }
    const int axis = d.Plane.Axis;
    this->updateFeedback(false);
    d.Points.clear();
    d.StrokeView = nullptr;
    command->AbortFlagOn();
    Q_EMIT this->strokeFinished(axis, values);
  }
}

bool pqSparseVRPaintTool::onKeyOrWheel(vtkObject* caller, pqView* view, unsigned long event)
{
  Internals& d = *this->Internal;
  auto interactor = vtkRenderWindowInteractor::SafeDownCast(caller);
  if (d.Mode == Navigate || !d.Grid.Valid)
  {
    return false;
  }
  const int* position = interactor->GetEventPosition();
  int slices = 0;
  if (event == vtkCommand::MouseWheelForwardEvent || event == vtkCommand::MouseWheelBackwardEvent)
  {
    if (interactor->GetControlKey())
    {
      return false; // Ctrl+wheel zooms, as the wheel does in Navigate mode
    }
    slices = event == vtkCommand::MouseWheelForwardEvent ? 1 : -1;
  }
  else if (event == vtkCommand::KeyPressEvent)
  {
    const std::string key = interactor->GetKeySym() ? interactor->GetKeySym() : "";
    if (key == "Prior" || key == "Next")
    {
      slices = key == "Prior" ? 1 : -1;
    }
    else if (key == "plus" || key == "equal" || key == "bracketright" || key == "KP_Add")
    {
      Q_EMIT this->brushStep(1);
      return true;
    }
    else if (key == "minus" || key == "bracketleft" || key == "KP_Subtract")
    {
      Q_EMIT this->brushStep(-1);
      return true;
    }
    else if (key == "o" || key == "O")
    {
      Q_EMIT this->overlayToggled();
      return true;
    }
  }
  if (slices == 0)
  {
    return false;
  }
  const pqSparseVRSlicePlane plane = pqSparseVRSlicePlane::find(view, d.Grid, position[0], position[1]);
  if (!plane.Valid)
  {
    return false;
  }
  Q_EMIT this->sliceStep(view, plane, slices);
  return true;
}

void pqSparseVRPaintTool::updateFeedback(bool visible)
{
  Internals& d = *this->Internal;
  if (!visible || !d.StrokeView || d.Points.empty())
  {
    if (d.FeedbackRenderer)
    {
      d.FeedbackRenderer->RemoveActor(d.FeedbackActor);
      d.FeedbackRenderer = nullptr;
      if (d.StrokeView)
      {
        d.StrokeView->render();
      }
    }
    return;
  }
  const int axis = d.Plane.Axis;
  // drawn a little in front of the slice (towards the camera), so that the slice and the seeds
  // overlay, which lie in the plane itself, do not hide it
  double lift = 0.2 * d.Grid.Spacing[axis];
  if (vtkCamera* camera = d.Plane.Renderer->GetActiveCamera())
  {
    lift = camera->GetPosition()[axis] >= d.Plane.Coordinate ? lift : -lift;
  }
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  auto add = [&](std::array<double, 3> p) {
    p[axis] = d.Plane.Coordinate + lift;
    return points->InsertNextPoint(p.data());
  };
  lines->InsertNextCell(static_cast<int>(d.Points.size()));
  for (const auto& p : d.Points)
  {
    lines->InsertCellPoint(add(p));
  }
  // the brush outline (at least the voxel, which a stroke of any radius marks)
  const double radius = std::max(d.Radius, 0.5 * d.Grid.smallestSpacing(axis));
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  lines->InsertNextCell(CircleSegments + 1);
  for (int s = 0; s <= CircleSegments; ++s)
  {
    const double angle = 2.0 * 3.14159265358979323846 * s / CircleSegments;
    std::array<double, 3> p = d.Cursor;
    p[u] += radius * std::cos(angle);
    p[v] += radius * std::sin(angle);
    lines->InsertCellPoint(add(p));
  }
  d.Feedback->Initialize();
  d.Feedback->SetPoints(points);
  d.Feedback->SetLines(lines);
  d.Feedback->Modified();
  d.FeedbackActor->GetProperty()->SetColor(d.Color.redF(), d.Color.greenF(), d.Color.blueF());
  if (d.FeedbackRenderer != d.Plane.Renderer)
  {
    if (d.FeedbackRenderer)
    {
      d.FeedbackRenderer->RemoveActor(d.FeedbackActor);
    }
    d.FeedbackRenderer = d.Plane.Renderer;
    d.FeedbackRenderer->AddActor(d.FeedbackActor);
  }
  d.StrokeView->render();
}
