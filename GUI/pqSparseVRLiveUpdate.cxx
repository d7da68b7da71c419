#include "pqSparseVRLiveUpdate.h"

#include "pqSparseVRAbortBehavior.h"
#include "pqSparseVRClassColors.h"
#include "pqSparseVRObserver.h"
#include "pqSparseVRPipelineBuilder.h"
#include "pqSparseVRSliceOverlay.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkSMOutputPort.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSmartPointer.h"
#include "vtkLogger.h"
#include "vtkWeakPointer.h"

#include <QElapsedTimer>
#include <QPair>
#include <QPointer>
#include <QSet>
#include <QTimer>

#include <algorithm>
#include <cstring>

namespace
{
// A one-value field array of a source's output (its data information holds the value as the
// array's range); `fallback` when absent.
double fieldValue(pqPipelineSource* source, const char* name, double fallback, int port = 0)
{
  vtkPVDataInformation* info = source->getOutputPort(port)->getDataInformation();
  vtkPVArrayInformation* array = info ? info->GetFieldDataInformation()->GetArrayInformation(name) : nullptr;
  return array ? array->GetComponentRange(0)[0] : fallback;
}

// The status line's text, in the log as well, for scripts and tests that time the GUI (stderr at
// verbosity INFO).
QString logged(const QString& text)
{
  vtkLogF(INFO, "SparseVR live update: %s", text.toUtf8().constData());
  return text;
}

// The stride of a Forest Classifier's coarse preview for its volume (its PreviewStride
// information property): 2 or more when it has one.
int previewStride(pqPipelineSource* forest)
{
  vtkSMProxy* proxy = forest->getProxy();
  if (!proxy->GetProperty("PreviewStride"))
  {
    return 0;
  }
  proxy->UpdatePropertyInformation();
  return vtkSMPropertyHelper(proxy, "PreviewStride").GetAsInt();
}

// The representation of `forest`'s preview port in `full`'s view, made as Probabilistic Volume
// when missing, with `full`'s settings (its probability arrays and opacities; the colour and
// opacity curves are per array name, the same for both): the preview looks as the full
// resolution will.
pqDataRepresentation* previewOf(pqPipelineSource* forest, pqDataRepresentation* full)
{
  pqView* view = full->getView();
  pqDataRepresentation* preview = forest->getOutputPort(1)->getRepresentation(view);
  if (!preview)
  {
    preview = pqSparseVRPipelineBuilder::showProbabilisticVolume(forest, 1, view, false);
  }
  if (preview)
  {
    // (the proxy properties, its input among them, stay the preview's own)
    preview->getProxy()->Copy(full->getProxy(), "vtkSMProxyProperty");
    preview->getProxy()->UpdateVTKObjects();
  }
  return preview;
}

bool shows(pqView* view, const QList<pqPipelineSource*>& sources)
{
  for (pqRepresentation* r : view->getRepresentations())
  {
    auto repr = qobject_cast<pqDataRepresentation*>(r);
    if (repr && repr->isVisible() && sources.contains(repr->getInput()))
    {
      return true;
    }
  }
  return false;
}
} // namespace

struct pqSparseVRLiveUpdate::Internals
{
  QPointer<pqPipelineSource> Editor;
  vtkWeakPointer<vtkSMProxy> EditorProxy;
  unsigned long Tag = 0;
  vtkSmartPointer<pqSparseVRObserver> Observer;
  QPointer<pqRenderView> ClassificationView;
  bool Enabled = true;
  bool Scheduled = false;
  bool Running = false;
  bool Pending = false;
  QPointer<pqSparseVRSliceOverlay> Overlay;
  QElapsedTimer SinceStroke;
  Timing Last;
  // the 3D update: waiting for a pause in painting, and the edits it will take in
  QTimer* VolumeTimer = nullptr;
  bool VolumePending = false;
  int PendingEdits = 0;
  double PendingOverlay = 0; // the last edit's overlay, for the 3D update's summary
  // a stroke asked to abort the running 3D update; the 3D updates stopped since the last one
  // that completed (the 3D view shows no classification meanwhile: the forest's output is empty)
  bool Interrupted = false;
  int Interruptions = 0;
};

pqSparseVRLiveUpdate::pqSparseVRLiveUpdate(QObject* parent)
  : Superclass(parent)
  , Internal(new Internals)
{
  this->Internal->Observer = vtkSmartPointer<pqSparseVRObserver>::New();
  this->Internal->Observer->SetCallback([this](vtkObject*, unsigned long, vtkCommand*) { this->schedule(); });
  this->Internal->VolumeTimer = new QTimer(this);
  this->Internal->VolumeTimer->setSingleShot(true);
  this->Internal->VolumeTimer->setInterval(PauseMs);
  QObject::connect(this->Internal->VolumeTimer, &QTimer::timeout, this, &pqSparseVRLiveUpdate::classifyVolume);
}

pqSparseVRLiveUpdate::~pqSparseVRLiveUpdate()
{
  this->setEditor(nullptr);
}

void pqSparseVRLiveUpdate::setEditor(pqPipelineSource* editor)
{
  Internals& d = *this->Internal;
  if (d.EditorProxy && d.Tag)
  {
    d.EditorProxy->RemoveObserver(d.Tag);
  }
  d.Tag = 0;
  d.Editor = editor;
  d.EditorProxy = editor ? editor->getProxy() : nullptr;
  if (d.EditorProxy)
  {
    // fired once a changed property has been pushed to the server (painting, undo, scripts)
    d.Tag = d.EditorProxy->AddObserver(vtkCommand::UpdatePropertyEvent, d.Observer);
  }
}

pqPipelineSource* pqSparseVRLiveUpdate::editor() const
{
  return this->Internal->Editor;
}

void pqSparseVRLiveUpdate::setClassificationView(pqRenderView* view)
{
  this->Internal->ClassificationView = view;
}

void pqSparseVRLiveUpdate::setOverlay(pqSparseVRSliceOverlay* overlay)
{
  this->Internal->Overlay = overlay;
}

void pqSparseVRLiveUpdate::setEnabled(bool enabled)
{
  this->Internal->Enabled = enabled;
}

bool pqSparseVRLiveUpdate::isEnabled() const
{
  return this->Internal->Enabled;
}

void pqSparseVRLiveUpdate::strokeStarted()
{
  // painting goes on: the 3D update waits for the next pause
  this->Internal->VolumeTimer->stop();
}

void pqSparseVRLiveUpdate::strokeEnded()
{
  this->Internal->SinceStroke.start();
  // a stroke that changed nothing (refused, or painting no new seed) starts no run: the pause
  // counts from its end
  this->waitForPause();
}

void pqSparseVRLiveUpdate::waitForPause()
{
  Internals& d = *this->Internal;
  if (d.VolumePending && !d.Running)
  {
    d.VolumeTimer->start();
  }
}

pqSparseVRLiveUpdate::Timing pqSparseVRLiveUpdate::lastTiming() const
{
  return this->Internal->Last;
}

void pqSparseVRLiveUpdate::classifyNow()
{
  this->Internal->SinceStroke.start();
  this->run(true);
  // asked for: the 3D view too, without waiting for a pause
  if (this->Internal->VolumeTimer->isActive())
  {
    this->Internal->VolumeTimer->stop();
    this->classifyVolume();
  }
}

void pqSparseVRLiveUpdate::schedule()
{
  Internals& d = *this->Internal;
  if (!d.SinceStroke.isValid())
  {
    d.SinceStroke.start();
  }
  if (d.Running)
  {
    d.Pending = true; // run again once the current run (both steps) is over
    return;
  }
  if (d.Scheduled)
  {
    return;
  }
  // one run for all the properties an edit pushes (strokes, names, colours)
  d.Scheduled = true;
  QTimer::singleShot(0, this, [this]() {
    this->Internal->Scheduled = false;
    this->run(this->Internal->Enabled);
  });
}

void pqSparseVRLiveUpdate::run(bool classify)
{
  Internals& d = *this->Internal;
  if (!d.Editor || d.Running)
  {
    return;
  }
  d.Running = true;
  d.Pending = false;
  // showing the classification and rendering are consequences of the edit, not edits to undo
  pqScopedUndoExclude notUndoable;
  if (!d.SinceStroke.isValid())
  {
    d.SinceStroke.start();
  }
  Timing t;
  QElapsedTimer step;
  step.start();
  d.Editor->updatePipeline();
  t.Seeds = step.nsecsElapsed() * 1e-9;
  const int seeded = static_cast<int>(fieldValue(d.Editor, "SeededClasses", 0.0));

  const QList<pqPipelineSource*> forests = pqSparseVRPipelineBuilder::classifiersOf(d.Editor);
  t.Classified = classify && seeded >= 2 && !forests.isEmpty();
  QString summary;
  if (classify && !t.Classified && !forests.isEmpty())
  {
    summary = seeded == 1 ? tr("One class has strokes: paint a second class to classify.")
                          : tr("Paint strokes of two classes to classify.");
  }
  else if (!classify)
  {
    summary = tr("Live update is off: press Update to classify.");
  }
  for (pqPipelineSource* forest : t.Classified ? forests : QList<pqPipelineSource*>())
  {
    pqSparseVRAbortBehavior::clearAbort(forest); // a new stroke asks for a new run
  }
  QList<pqPipelineSource*> first = { d.Editor };
  if (d.Overlay && d.Overlay->source())
  {
    // the overlay shows the classification or nothing: never a prediction of older strokes
    t.Classified ? d.Overlay->update() : d.Overlay->hide();
    first << d.Overlay->sources();
  }

  // 1. the views of the seeds and the overlays, the painted slice's first, then the
  //    Orthographic Slice Views' panes: the forest trains and predicts their slices only
  const QList<pqView*> views = pqApplicationCore::instance()->getServerManagerModel()->findItems<pqView*>();
  for (bool panes : { false, true })
  {
    step.start();
    for (pqView* view : views)
    {
      if (pqSparseVRSliceOverlay::isOrthographicSliceView(view->getProxy()) == panes && shows(view, first))
      {
        view->forceRender();
        t.PaneViews += panes ? 1 : 0;
      }
    }
    (panes ? t.Panes : t.Slice) = step.nsecsElapsed() * 1e-9;
  }
  t.Overlay = d.SinceStroke.nsecsElapsed() * 1e-9;
  t.Waiting = std::max(0.0, t.Overlay - t.Seeds - t.Slice - t.Panes);
  d.Last = t;
  d.Running = false;
  if (!t.Classified)
  {
    // nothing for the 3D view to follow (it keeps its last classification)
    d.VolumeTimer->stop();
    d.VolumePending = false;
    d.PendingEdits = 0;
    d.SinceStroke.invalidate();
    Q_EMIT this->finished(summary);
    this->runPending();
    return;
  }
  d.VolumePending = true;
  d.PendingEdits += 1;
  d.PendingOverlay = t.Overlay;
  Q_EMIT this->finished(this->summary(false));
  // 2. the whole volume, once painting pauses (the overlay is on screen meanwhile)
  this->waitForPause();
  this->runPending();
}

void pqSparseVRLiveUpdate::classifyVolume()
{
  Internals& d = *this->Internal;
  if (!d.VolumePending || d.Running)
  {
    return;
  }
  d.Running = true;
  pqScopedUndoExclude notUndoable;
  QElapsedTimer step;
  step.start();
  const QList<pqPipelineSource*> forests = d.Editor ? pqSparseVRPipelineBuilder::classifiersOf(d.Editor) : QList<pqPipelineSource*>();
  for (pqPipelineSource* forest : forests)
  {
    bool visible = false;
    for (pqView* view : pqApplicationCore::instance()->getServerManagerModel()->findItems<pqView*>())
    {
      // an Orthographic Slice View shows the forest as the slice overlay, not as the classification
      visible = visible || (!pqSparseVRSliceOverlay::isOrthographicSliceView(view->getProxy()) && shows(view, { forest }));
    }
    if (!visible && d.ClassificationView)
    {
      pqSparseVRPipelineBuilder::showClassification(forest, d.ClassificationView);
      pqSparseVRClassColors::applyToProbabilityTables(forest->getServer(),
        pqSparseVRClassColors::names(d.EditorProxy), pqSparseVRClassColors::colors(d.EditorProxy));
    }
  }
  // rendering a view updates its representations, which ask the forest for the whole volume
  // (the forest proxy's own update would repeat the last request, the overlay's slice)
  d.Interrupted = false;
  d.Last.PreviewStride = 0;
  d.Last.Preview = 0;
  Q_EMIT this->volumeUpdateStarted();
  this->showPreviews(forests);
  for (pqView* view : pqApplicationCore::instance()->getServerManagerModel()->findItems<pqView*>())
  {
    if (shows(view, forests) && !d.Interrupted)
    {
      view->forceRender();
    }
  }
  bool aborted = false;
  for (pqPipelineSource* forest : d.Interrupted ? forests : QList<pqPipelineSource*>())
  {
    // stopped for the stroke, which re-runs it: no Apply to ask for (the abort behaviour marks
    // only what is still aborted once control is back in the event loop)
    aborted = pqSparseVRAbortBehavior::isAborted(forest) || aborted;
    pqSparseVRAbortBehavior::clearAbort(forest);
  }
  d.Interrupted = false;
  if (aborted)
  {
    // the edits stay pending, all of them in one update once painting pauses: the pause starts
    // now, and the held press, delivered next, stops it again if it begins a stroke (a press
    // off the slices paints nothing, and the 3D update then follows after the pause)
    d.Interruptions += 1;
    d.Running = false;
    Q_EMIT this->finished(this->interruptedSummary());
    this->waitForPause();
    Q_EMIT this->volumeUpdateEnded();
    this->runPending();
    return;
  }
  d.Last.Forest = step.nsecsElapsed() * 1e-9;
  d.Last.Volume = d.SinceStroke.nsecsElapsed() * 1e-9;
  d.Last.Paused = std::max(0.0, d.Last.Volume - d.Last.Forest);
  d.Last.Edits = d.PendingEdits;
  d.Last.Interrupted = d.Interruptions;
  d.VolumePending = false;
  d.PendingEdits = 0;
  d.Interruptions = 0;
  d.SinceStroke.invalidate();
  d.Running = false;
  Q_EMIT this->finished(this->summary(true));
  Q_EMIT this->volumeUpdateEnded();
  this->runPending();
}

void pqSparseVRLiveUpdate::showPreviews(const QList<pqPipelineSource*>& forests)
{
  // 1. the coarse preview of each forest that has one (a volume above its PreviewVoxels), in
  //    place of its full resolution: the forest predicts 1/s^3 of the voxels (1/64 at 512^3)
  Internals& d = *this->Internal;
  QList<QPair<pqDataRepresentation*, pqDataRepresentation*>> shown; // (full, preview)
  QSet<pqView*> views;
  int stride = 0;
  for (pqPipelineSource* forest : forests)
  {
    const int s = previewStride(forest);
    for (pqView* view : s >= 2 ? pqApplicationCore::instance()->getServerManagerModel()->findItems<pqView*>() : QList<pqView*>())
    {
      pqDataRepresentation* full = forest->getOutputPort(0)->getRepresentation(view);
      if (!full || !full->isVisible() || pqSparseVRSliceOverlay::isOrthographicSliceView(view->getProxy()))
      {
        continue;
      }
      if (pqDataRepresentation* preview = previewOf(forest, full))
      {
        full->setVisible(false);
        preview->setVisible(true);
        shown << qMakePair(full, preview);
        views << view;
        stride = std::max(stride, s);
      }
    }
  }
  if (shown.isEmpty())
  {
    return;
  }
  for (pqView* view : views)
  {
    if (!d.Interrupted)
    {
      view->forceRender();
    }
  }
  // what the previews hold: a streamed volume whose codes are not complete yet has none (its
  // port is empty rather than a prediction of older strokes)
  bool held = false;
  for (const auto& pair : shown)
  {
    // (the port's data information gathered again, for what this render made: read as the
    // previous update left it, the 512^3 session's status said "no coarse preview" for the
    // preview on screen after the first full update; gathered again, it reports the preview)
    pqOutputPort* port = pair.second->getOutputPortFromInput();
    port->getOutputPortProxy()->InvalidateDataInformation();
    held = fieldValue(port->getSource(), "PreviewStride", 0.0, 1) >= 2 || held;
  }
  d.Last.PreviewStride = held ? stride : -1;
  d.Last.Preview = d.SinceStroke.nsecsElapsed() * 1e-9;
  Q_EMIT this->finished(this->previewSummary());
  // 2. then the full resolution, in place of the preview (the caller renders the views; a stroke
  //    stops that update, and the 3D view then shows no classification, as before the preview)
  for (const auto& pair : shown)
  {
    pair.second->setVisible(false);
    pair.first->setVisible(true);
  }
}

QString pqSparseVRLiveUpdate::previewSummary() const
{
  const Internals& d = *this->Internal;
  const auto s = [](double seconds) { return QString::number(seconds, 'f', 2); };
  if (d.Last.PreviewStride > 0)
  {
    return logged(tr("3D view: a preview at 1/%1 resolution, %2 s after the last stroke; the full resolution is "
                     "computing (a stroke stops it).")
                    .arg(d.Last.PreviewStride)
                    .arg(s(d.Last.Preview)));
  }
  return logged(tr("3D view: no coarse preview this time, the streamed features are not all coded yet (this "
                   "update codes them); the full resolution is computing (a stroke stops it)."));
}

void pqSparseVRLiveUpdate::volumeUpdateInterrupted()
{
  this->Internal->Interrupted = true;
}

void pqSparseVRLiveUpdate::runPending()
{
  if (this->Internal->Pending)
  {
    this->Internal->Pending = false;
    this->schedule();
  }
}

QString pqSparseVRLiveUpdate::interruptedSummary() const
{
  return logged(tr("The 3D view is out of date: a stroke stopped its update, %n edit(s) behind; it is computed "
                   "again, with every stroke, once painting pauses.", "", this->Internal->PendingEdits));
}

QString pqSparseVRLiveUpdate::summary(bool volume) const
{
  const Internals& d = *this->Internal;
  const Timing& t = d.Last;
  const auto s = [](double seconds) { return QString::number(seconds, 'f', 2); };
  QString text;
  if (volume)
  {
    const QString restarted =
      t.Interrupted > 0 ? tr(" (after %n update(s) stopped by a stroke)", "", t.Interrupted) : QString();
    const QString preview = t.PreviewStride > 0
      ? tr(" Its preview at 1/%1 resolution came %2 s after the last stroke.").arg(t.PreviewStride).arg(s(t.Preview))
      : t.PreviewStride < 0 ? tr(" No coarse preview: the streamed features were not all coded yet.") : QString();
    text = tr("Overlay and 3D view current. 3D view %1 s after the last stroke (its overlay and the pause %2 s, the "
              "volume predicted and rendered %3 s), %n edit(s) in one update%5; that edit's overlay %4 s after its stroke.",
             "", t.Edits)
             .arg(s(t.Volume), s(t.Paused), s(t.Forest), s(d.PendingOverlay), restarted) +
      preview;
  }
  else
  {
    const QString panes = t.PaneViews > 0 ? tr(", the Orthographic Slice View's panes %1 s").arg(s(t.Panes)) : QString();
    const QString behind = d.Interruptions > 0
      ? tr("the 3D view is out of date (its update was stopped by a stroke), %n edit(s) behind: it is computed again "
           "once painting pauses.", "", d.PendingEdits)
      : tr("the 3D view shows an older classification, %n edit(s) behind: it follows once painting pauses.", "",
          d.PendingEdits);
    text = tr("Overlay current, %1 s after the stroke (seeds %2 s, slice: train, predict, render %3 s%4, waiting %5 s); %6")
             .arg(s(t.Overlay), s(t.Seeds), s(t.Slice), panes, s(t.Waiting), behind);
  }
  return logged(text);
}
