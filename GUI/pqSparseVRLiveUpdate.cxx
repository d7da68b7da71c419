#include "pqSparseVRLiveUpdate.h"

#include "pqSparseVRAbortBehavior.h"
#include "pqSparseVRClassColors.h"
#include "pqSparseVRObserver.h"
#include "pqSparseVRPipelineBuilder.h"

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
#include "vtkSMProxy.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <QElapsedTimer>
#include <QPointer>
#include <QTimer>

#include <cstring>

namespace
{
// A one-value field array of a source's output (its data information holds the value as the
// array's range); `fallback` when absent.
double fieldValue(pqPipelineSource* source, const char* name, double fallback)
{
  vtkPVDataInformation* info = source->getOutputPort(0)->getDataInformation();
  vtkPVArrayInformation* array = info ? info->GetFieldDataInformation()->GetArrayInformation(name) : nullptr;
  return array ? array->GetComponentRange(0)[0] : fallback;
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
  QElapsedTimer SinceStroke;
  Timing Last;
};

pqSparseVRLiveUpdate::pqSparseVRLiveUpdate(QObject* parent)
  : Superclass(parent)
  , Internal(new Internals)
{
  this->Internal->Observer = vtkSmartPointer<pqSparseVRObserver>::New();
  this->Internal->Observer->SetCallback([this](vtkObject*, unsigned long, vtkCommand*) { this->schedule(); });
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

void pqSparseVRLiveUpdate::setEnabled(bool enabled)
{
  this->Internal->Enabled = enabled;
}

bool pqSparseVRLiveUpdate::isEnabled() const
{
  return this->Internal->Enabled;
}

void pqSparseVRLiveUpdate::strokeEnded()
{
  this->Internal->SinceStroke.start();
}

pqSparseVRLiveUpdate::Timing pqSparseVRLiveUpdate::lastTiming() const
{
  return this->Internal->Last;
}

void pqSparseVRLiveUpdate::classifyNow()
{
  this->Internal->SinceStroke.start();
  this->run(true);
}

void pqSparseVRLiveUpdate::schedule()
{
  Internals& d = *this->Internal;
  if (!d.SinceStroke.isValid())
  {
    d.SinceStroke.start();
  }
  if (d.Scheduled || d.Running)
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

  QList<pqPipelineSource*> shown = { d.Editor };
  QString summary;
  const QList<pqPipelineSource*> forests = pqSparseVRPipelineBuilder::classifiersOf(d.Editor);
  if (classify && seeded >= 2 && !forests.isEmpty())
  {
    step.start();
    for (pqPipelineSource* forest : forests)
    {
      pqSparseVRAbortBehavior::clearAbort(forest); // a new stroke asks for a new run
      forest->updatePipeline();
      t.Train += fieldValue(forest, "TrainSeconds", 0.0);
      t.Predict += fieldValue(forest, "PredictSeconds", 0.0);
      bool visible = false;
      for (pqView* view : pqApplicationCore::instance()->getServerManagerModel()->findItems<pqView*>())
      {
        visible = visible || shows(view, { forest });
      }
      if (!visible && d.ClassificationView)
      {
        pqSparseVRPipelineBuilder::showClassification(forest, d.ClassificationView);
        pqSparseVRClassColors::applyToProbabilityTables(forest->getServer(),
          pqSparseVRClassColors::names(d.EditorProxy), pqSparseVRClassColors::colors(d.EditorProxy));
      }
      shown << forest;
    }
    t.Forest = step.nsecsElapsed() * 1e-9;
    t.Classified = true;
  }
  else if (classify && !forests.isEmpty())
  {
    summary = seeded == 1 ? tr("One class has strokes: paint a second class to classify.")
                          : tr("Paint strokes of two classes to classify.");
  }
  else if (!classify)
  {
    summary = tr("Live update is off: press Update to classify.");
  }

  step.start();
  for (pqView* view : pqApplicationCore::instance()->getServerManagerModel()->findItems<pqView*>())
  {
    if (shows(view, shown))
    {
      view->forceRender();
    }
  }
  t.Render = step.nsecsElapsed() * 1e-9;
  t.Total = d.SinceStroke.nsecsElapsed() * 1e-9;
  d.SinceStroke.invalidate();
  d.Last = t;
  if (t.Classified)
  {
    summary = tr("Classified in %1 s (seeds %2 s, forest %3 s: train %4 s, predict %5 s; render %6 s).")
                .arg(t.Total, 0, 'f', 2)
                .arg(t.Seeds, 0, 'f', 2)
                .arg(t.Forest, 0, 'f', 2)
                .arg(t.Train, 0, 'f', 2)
                .arg(t.Predict, 0, 'f', 2)
                .arg(t.Render, 0, 'f', 2);
  }
  d.Running = false;
  Q_EMIT this->finished(summary);
}
