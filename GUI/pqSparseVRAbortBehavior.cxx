#include "pqSparseVRAbortBehavior.h"

#include "pqSparseVRObserver.h"

#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqOutputPort.h"
#include "pqPipelineFilter.h"
#include "pqPipelineSource.h"
#include "pqProgressManager.h"
#include "pqProgressWidget.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "vtkAlgorithm.h"
#include "vtkPVXMLElement.h"
#include "vtkSMSourceProxy.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <QAbstractButton>
#include <QApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QMainWindow>
#include <QPointer>
#include <QStatusBar>
#include <QTimer>
#include <QToolButton>
#include <QWidget>

#include <algorithm>
#include <map>
#include <vector>

namespace
{
// Often enough that a click feels immediate, rarely enough that event processing costs nothing
// next to the computation (CSC reports every iteration, tens of milliseconds apart at 64^3).
constexpr qint64 PumpIntervalMs = 50;

bool isUserInput(QEvent::Type type)
{
  switch (type)
  {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
    case QEvent::Wheel:
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
    case QEvent::Shortcut:
    case QEvent::ShortcutOverride:
    case QEvent::ContextMenu:
    case QEvent::TouchBegin:
    case QEvent::TouchUpdate:
    case QEvent::TouchEnd:
    case QEvent::DragEnter:
    case QEvent::DragMove:
    case QEvent::Drop:
    case QEvent::TabletPress:
    case QEvent::TabletMove:
    case QEvent::TabletRelease:
    case QEvent::Close:
      return true;
    default:
      return false;
  }
}
} // namespace

struct pqSparseVRAbortBehavior::Internals
{
  struct Watched
  {
    QPointer<pqPipelineSource> Source;
    vtkWeakPointer<vtkAlgorithm> Algorithm;
    std::vector<unsigned long> Tags;
  };
  std::map<pqPipelineSource*, Watched> Sources;
  vtkSmartPointer<pqSparseVRObserver> Observer;
  std::vector<vtkWeakPointer<vtkAlgorithm>> Running;        // innermost last
  std::vector<QPointer<pqPipelineSource>> AbortedThisUpdate; // to mark modified when it ends
  std::vector<QPointer<pqPipelineSource>> Armed; // marked modified: the next apply clears the flag
  QElapsedTimer SincePump;
  bool Pumping = false;
  bool Started = false;
  QPointer<QAbstractButton> AbortButton;

  pqPipelineSource* sourceOf(vtkObject* algorithm) const
  {
    for (const auto& s : this->Sources)
    {
      if (s.second.Algorithm.GetPointer() == algorithm)
      {
        return s.first;
      }
    }
    return nullptr;
  }
};

pqSparseVRAbortBehavior::pqSparseVRAbortBehavior(QObject* parent)
  : Superclass(parent)
  , Internal(new Internals)
{
}

pqSparseVRAbortBehavior::~pqSparseVRAbortBehavior()
{
  this->shutdown();
}

bool pqSparseVRAbortBehavior::isSparseVRSource(pqPipelineSource* source)
{
  vtkSMProxy* proxy = source ? source->getProxy() : nullptr;
  vtkPVXMLElement* hints = proxy ? proxy->GetHints() : nullptr;
  vtkPVXMLElement* menu = hints ? hints->FindNestedElementByName("ShowInMenu") : nullptr;
  const char* category = menu ? menu->GetAttribute("category") : nullptr;
  return category && QString(category) == "SparseVR";
}

void pqSparseVRAbortBehavior::clearAbort(pqPipelineSource* source)
{
  vtkSMProxy* proxy = source ? source->getProxy() : nullptr;
  if (auto algorithm = vtkAlgorithm::SafeDownCast(proxy ? proxy->GetClientSideObject() : nullptr))
  {
    if (algorithm->GetAbortExecute())
    {
      algorithm->SetAbortExecute(0);
      // the server manager believes the aborted update done; make it update again
      proxy->MarkDirty(proxy);
    }
  }
}

bool pqSparseVRAbortBehavior::isAborted(pqPipelineSource* source)
{
  vtkSMProxy* proxy = source ? source->getProxy() : nullptr;
  auto algorithm = vtkAlgorithm::SafeDownCast(proxy ? proxy->GetClientSideObject() : nullptr);
  return algorithm && algorithm->GetAbortExecute();
}

QString pqSparseVRAbortBehavior::abortedNotice(pqPipelineSource* source)
{
  for (pqPipelineSource* s = source; s;)
  {
    if (isAborted(s))
    {
      return tr("%1 was aborted: press Apply to run it again.").arg(s->getSMName());
    }
    auto filter = qobject_cast<pqPipelineFilter*>(s);
    s = filter && filter->getInputCount() > 0 ? filter->getInput(0) : nullptr;
  }
  return QString();
}

void pqSparseVRAbortBehavior::startup()
{
  if (this->Internal->Started)
  {
    return;
  }
  this->Internal->Started = true;
  this->Internal->Observer = vtkSmartPointer<pqSparseVRObserver>::New();
  this->Internal->Observer->SetCallback([this](vtkObject* caller, unsigned long event, vtkCommand*) {
    if (event == vtkCommand::StartEvent)
    {
      this->started(caller);
    }
    else if (event == vtkCommand::ProgressEvent)
    {
      this->progressed(caller);
    }
    else if (event == vtkCommand::EndEvent)
    {
      this->ended(caller);
    }
  });
  pqApplicationCore* core = pqApplicationCore::instance();
  pqServerManagerModel* model = core->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::sourceAdded, this, &pqSparseVRAbortBehavior::watch);
  QObject::connect(model, &pqServerManagerModel::sourceRemoved, this, &pqSparseVRAbortBehavior::unwatch);
  for (pqPipelineSource* source : model->findItems<pqPipelineSource*>())
  {
    this->watch(source);
  }
  pqProgressManager* progress = core->getProgressManager();
  QObject::connect(progress, &pqProgressManager::abort, this, &pqSparseVRAbortBehavior::abortRunning);
  QObject::connect(progress, &pqProgressManager::progressEndEvent, this, &pqSparseVRAbortBehavior::updateEnded);
}

void pqSparseVRAbortBehavior::shutdown()
{
  if (!this->Internal->Started)
  {
    return;
  }
  this->Internal->Started = false;
  for (auto& s : this->Internal->Sources)
  {
    if (s.second.Algorithm)
    {
      for (unsigned long tag : s.second.Tags)
      {
        s.second.Algorithm->RemoveObserver(tag);
      }
    }
  }
  this->Internal->Sources.clear();
  if (pqApplicationCore* core = pqApplicationCore::instance())
  {
    QObject::disconnect(core->getServerManagerModel(), nullptr, this, nullptr);
    QObject::disconnect(core->getProgressManager(), nullptr, this, nullptr);
  }
}

void pqSparseVRAbortBehavior::watch(pqPipelineSource* source)
{
  if (!source || this->Internal->Sources.count(source) || !isSparseVRSource(source) ||
    source->getServer()->isRemote())
  {
    return;
  }
  auto algorithm = vtkAlgorithm::SafeDownCast(source->getProxy()->GetClientSideObject());
  if (!algorithm)
  {
    return;
  }
  Internals::Watched w;
  w.Source = source;
  w.Algorithm = algorithm;
  for (unsigned long event : { vtkCommand::StartEvent, vtkCommand::ProgressEvent, vtkCommand::EndEvent })
  {
    w.Tags.push_back(algorithm->AddObserver(event, this->Internal->Observer));
  }
  this->Internal->Sources[source] = w;
  QObject::connect(source, &pqProxy::modifiedStateChanged, this, &pqSparseVRAbortBehavior::modifiedStateChanged);
}

void pqSparseVRAbortBehavior::unwatch(pqPipelineSource* source)
{
  auto it = this->Internal->Sources.find(source);
  if (it == this->Internal->Sources.end())
  {
    return;
  }
  if (it->second.Algorithm)
  {
    for (unsigned long tag : it->second.Tags)
    {
      it->second.Algorithm->RemoveObserver(tag);
    }
  }
  this->Internal->Sources.erase(it);
}

void pqSparseVRAbortBehavior::started(vtkObject* algorithm)
{
  this->Internal->Running.emplace_back(vtkAlgorithm::SafeDownCast(algorithm));
  this->Internal->SincePump.start();
  pqApplicationCore::instance()->getProgressManager()->setEnableAbort(true);
}

void pqSparseVRAbortBehavior::ended(vtkObject* algorithm)
{
  auto& running = this->Internal->Running;
  running.erase(std::remove_if(running.begin(), running.end(),
                  [&](const vtkWeakPointer<vtkAlgorithm>& a) { return !a || a.GetPointer() == algorithm; }),
    running.end());
  if (running.empty())
  {
    pqApplicationCore::instance()->getProgressManager()->setEnableAbort(false);
  }
}

bool pqSparseVRAbortBehavior::isLetThrough(QObject* watched) const
{
  if (!this->Internal->AbortButton)
  {
    QWidget* main = pqCoreUtilities::mainWidget();
    pqProgressWidget* progress = main ? main->findChild<pqProgressWidget*>() : nullptr;
    this->Internal->AbortButton = progress ? progress->abortButton() : nullptr;
  }
  const QList<QPointer<QObject>>& unblocked =
    pqApplicationCore::instance()->getProgressManager()->nonBlockableObjects();
  for (QObject* o = watched; o; o = o->parent())
  {
    if (o == this->Internal->AbortButton || unblocked.contains(o))
    {
      return true;
    }
  }
  return false;
}

void pqSparseVRAbortBehavior::progressed(vtkObject*)
{
  if (this->Internal->Running.empty() || this->Internal->Pumping ||
    this->Internal->SincePump.elapsed() < PumpIntervalMs)
  {
    return;
  }
  this->Internal->Pumping = true;
  // Windows (QWidgetWindow) receive input first and route it to the widget under the mouse,
  // where eventFilter keeps only what goes to the abort button. No timers: pqView renders and
  // ParaView's delayed updates are timer-driven, and must not run in the middle of the pipeline.
  // pqProgressManager's own filter would swallow the click at the window, before it reaches the
  // button (it lets through only objects it knows, and the window is not one): this filter
  // does the blocking meanwhile.
  pqProgressManager* manager = pqApplicationCore::instance()->getProgressManager();
  const bool blocking = manager->unblockEvents(true);
  qApp->installEventFilter(this);
  QCoreApplication::processEvents(QEventLoop::ExcludeSocketNotifiers | QEventLoop::X11ExcludeTimers, 20);
  qApp->removeEventFilter(this);
  manager->unblockEvents(blocking);
  this->Internal->Pumping = false;
  this->Internal->SincePump.start();
}

bool pqSparseVRAbortBehavior::eventFilter(QObject* watched, QEvent* event)
{
  if (this->Internal->Pumping && isUserInput(event->type()) && watched->isWidgetType() &&
    !this->isLetThrough(watched))
  {
    return true;
  }
  return this->Superclass::eventFilter(watched, event);
}

void pqSparseVRAbortBehavior::abortRunning()
{
  if (this->Internal->Running.empty() || !this->Internal->Running.back())
  {
    return;
  }
  vtkAlgorithm* algorithm = this->Internal->Running.back();
  algorithm->SetAbortExecuteAndUpdateTime();
  if (pqPipelineSource* source = this->Internal->sourceOf(algorithm))
  {
    this->Internal->AbortedThisUpdate.emplace_back(source);
  }
  pqApplicationCore::instance()->getProgressManager()->setEnableAbort(false);
}

void pqSparseVRAbortBehavior::updateEnded()
{
  if (this->Internal->AbortedThisUpdate.empty())
  {
    return;
  }
  // The user action that ran the update may not be over: an Apply marks the filter unmodified
  // after its first update, then renders. Once control is back in the event loop, mark the
  // aborted filters modified, so that Apply (which marks them unmodified) runs them again.
  auto aborted = this->Internal->AbortedThisUpdate;
  this->Internal->AbortedThisUpdate.clear();
  QTimer::singleShot(0, this, [this, aborted]() {
    for (const auto& source : aborted)
    {
      if (!source || !isAborted(source))
      {
        continue; // run again already (the live update's restart after a stroke interrupted it)
      }
      source->setModifiedState(pqProxy::MODIFIED);
      this->Internal->Armed.push_back(source);
      if (auto main = qobject_cast<QMainWindow*>(pqCoreUtilities::mainWidget()))
      {
        main->statusBar()->showMessage(abortedNotice(source), 10000);
      }
    }
  });
}

void pqSparseVRAbortBehavior::modifiedStateChanged(pqServerManagerModelItem* item)
{
  auto source = qobject_cast<pqPipelineSource*>(item);
  auto& armed = this->Internal->Armed;
  if (!source || source->modifiedState() != pqProxy::UNMODIFIED ||
    std::find(armed.begin(), armed.end(), source) == armed.end())
  {
    return;
  }
  // applied again: the user asks for a new run. Run it even if no view shows it (Classify's
  // features feed the forest only): Apply updates only the views.
  armed.erase(std::remove(armed.begin(), armed.end(), source), armed.end());
  clearAbort(source);
  QPointer<pqPipelineSource> again(source);
  QTimer::singleShot(0, this, [again]() {
    if (again)
    {
      again->updatePipeline();
    }
  });
}
