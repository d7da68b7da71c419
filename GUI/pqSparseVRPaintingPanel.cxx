#include "pqSparseVRPaintingPanel.h"

#include "pqSparseVRAbortBehavior.h"
#include "pqSparseVRClassColors.h"
#include "pqSparseVRLiveUpdate.h"
#include "pqSparseVRObserver.h"
#include "pqSparseVRPaintTool.h"
#include "pqSparseVRPipelineBuilder.h"
#include "pqSparseVRSliceOverlay.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineFilter.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "pqView.h"
#include "pqUndoStack.h"
#include "vtkLogger.h"
#include "vtkOutputWindow.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTrace.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QColorDialog>
#include <QElapsedTimer>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QPixmap>
#include <QPointer>
#include <QPushButton>
#include <QMap>
#include <QScrollArea>
#include <QSet>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
const char* const PaintLabel = "Paint stroke";
const char* const EraseLabel = "Erase stroke";
const char* const WandLabel = "Magic wand stroke";
const char* const AddClassLabel = "Add class";
const char* const RenameClassLabel = "Rename class";
const char* const RecolorClassLabel = "Recolour class";

// What one panel edit changes: the Seed Editor's strokes and classes; and the edit's name.
struct PaintState
{
  std::vector<double> Strokes, Colors;
  QStringList Names;
  QString Label;

  static PaintState of(vtkSMProxy* editor, const QString& label)
  {
    PaintState state;
    state.Strokes = vtkSMPropertyHelper(editor, "Strokes").GetDoubleArray();
    state.Colors = vtkSMPropertyHelper(editor, "ClassColors").GetDoubleArray();
    state.Names = pqSparseVRClassColors::names(editor);
    state.Label = label;
    return state;
  }
};

// A check box that starts checked.
QCheckBox* checkedBox(const QString& name, const QString& text, const QString& tip, QWidget* parent)
{
  auto box = new QCheckBox(text, parent);
  box->setObjectName(name);
  box->setChecked(true);
  box->setToolTip(tip);
  return box;
}

QIcon swatch(const QColor& color)
{
  QPixmap pixmap(14, 14);
  pixmap.fill(color);
  QPainter painter(&pixmap);
  painter.setPen(Qt::black);
  painter.drawRect(0, 0, 13, 13);
  return QIcon(pixmap);
}

// Why `editor` cannot be painted in the GUI, or empty: its Input has a direction matrix. The
// paint tool picks strokes on world-axis planes and takes the grid from data information, which
// in ParaView 5.11 carries no direction matrix, so on an oblique volume every stroke would land
// on other voxels. The Seed Editor reports its Input's direction (InputDirection, filled when it
// runs), in built-in and client-server sessions alike. It is asked, not run: a Seed Editor added
// from the Filters menu must not execute before Apply; until it first runs it reports the
// identity, and the panel asks again each time it has run (dataUpdated).
QString obliqueRefusal(pqPipelineSource* editor, const QString& volumeName)
{
  auto proxy = vtkSMSourceProxy::SafeDownCast(editor->getProxy());
  if (!proxy || !proxy->GetProperty("InputDirection"))
  {
    return QString();
  }
  proxy->UpdatePropertyInformation(proxy->GetProperty("InputDirection"));
  const std::vector<double> direction = vtkSMPropertyHelper(proxy, "InputDirection").GetDoubleArray();
  bool identity = direction.size() == 9;
  for (std::size_t i = 0; identity && i < 9; ++i)
  {
    // the tolerance of vtkSparseVRDataUtilities::CheckSameGrid's direction comparison
    identity = std::fabs(direction[i] - (i % 4 == 0 ? 1.0 : 0.0)) <= 1e-6;
  }
  if (identity)
  {
    return QString();
  }
  return QCoreApplication::translate("pqSparseVRPaintingPanel",
    "%1 has a direction matrix (an oblique volume): painting on its slices in the GUI needs an axis-aligned "
    "volume; resample it first (e.g. Resample To Image) or paint it from Python (Seed Editor Strokes honour "
    "the direction).")
    .arg(volumeName);
}

QToolButton* toolButton(const QString& name, const QString& text, const QString& tip, QWidget* parent)
{
  auto button = new QToolButton(parent);
  button->setObjectName(name);
  button->setText(text);
  button->setToolTip(tip);
  button->setCheckable(true);
  button->setToolButtonStyle(Qt::ToolButtonTextOnly);
  button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  return button;
}
} // namespace

struct pqSparseVRPaintingPanel::Internals
{
  // The panel's own undo and redo stacks (the state before each edit, and after each undo):
  // ParaView's stack is one line, so any other property change (a slice moved in the
  // Properties panel, a Python command, a colour map edit) buried the strokes under it.
  std::vector<PaintState> Done, Undone;

  QPointer<pqPipelineSource> Editor;
  vtkWeakPointer<vtkSMProxy> EditorProxy;
  unsigned long EditorTag = 0;
  vtkSmartPointer<pqSparseVRObserver> EditorObserver;
  bool RefreshScheduled = false;

  pqSparseVRPaintTool* Tool = nullptr;
  pqSparseVRLiveUpdate* Live = nullptr;
  pqSparseVRSliceOverlay* Overlay = nullptr;

  QPushButton* Classify = nullptr;
  QLabel* EditorLabel = nullptr;
  QListWidget* Classes = nullptr;
  QPushButton* AddClass = nullptr;
  QPushButton* Recolor = nullptr;
  QDoubleSpinBox* ClassOpacity = nullptr;
  // per class name: hidden classes and opacities other than 1 (a view setting, not an undo step)
  QSet<QString> HiddenClasses;
  QMap<QString, double> ClassOpacities;
  QButtonGroup* Tools = nullptr;
  QDoubleSpinBox* Radius = nullptr;
  QCheckBox* In3D = nullptr;
  QCheckBox* EraseSelectedOnly = nullptr;
  QDoubleSpinBox* Tolerance = nullptr;
  QDoubleSpinBox* MaxRadius = nullptr;
  QPushButton* Undo = nullptr;
  QPushButton* Redo = nullptr;
  QCheckBox* LiveUpdate = nullptr;
  QPushButton* Update = nullptr;
  QCheckBox* ShowPrediction = nullptr;
  QDoubleSpinBox* PredictionOpacity = nullptr;
  QLabel* Status = nullptr;
  // why the editor's volume cannot be painted (an oblique volume), or empty; the status line shows
  // it, and the Output Messages once per editor (WarnedEditor)
  QString Refusal;
  QPointer<pqPipelineSource> WarnedEditor;
  // each run of the editor: its Input's direction is known, or may have changed, only then
  QMetaObject::Connection EditorRan;
};

pqSparseVRPaintingPanel::pqSparseVRPaintingPanel(const QString& title, QWidget* parent, Qt::WindowFlags flags)
  : Superclass(title, parent, flags)
  , Internal(new Internals)
{
  this->constructor();
}

pqSparseVRPaintingPanel::pqSparseVRPaintingPanel(QWidget* parent, Qt::WindowFlags flags)
  : Superclass(parent, flags)
  , Internal(new Internals)
{
  this->constructor();
}

pqSparseVRPaintingPanel::~pqSparseVRPaintingPanel()
{
  this->setEditor(nullptr);
}

void pqSparseVRPaintingPanel::constructor()
{
  Internals& d = *this->Internal;
  this->setWindowTitle(tr("SparseVR Painting"));
  auto body = new QWidget(this);
  body->setObjectName("Body");
  auto layout = new QVBoxLayout(body);

  d.Classify = new QPushButton(tr("Classify"), body);
  d.Classify->setObjectName("Classify");
  d.Classify->setToolTip(tr("Build the default pipeline for the active volume: Hierarchical CSC Features, Seed "
                            "Editor, Forest Classifier, Probabilistic Volume. Then paint strokes on the slice."));
  layout->addWidget(d.Classify);
  d.EditorLabel = new QLabel(body);
  d.EditorLabel->setObjectName("EditorLabel");
  d.EditorLabel->setWordWrap(true);
  layout->addWidget(d.EditorLabel);

  auto classBox = new QGroupBox(tr("Classes"), body);
  classBox->setObjectName("ClassBox");
  auto classLayout = new QVBoxLayout(classBox);
  d.Classes = new QListWidget(classBox);
  d.Classes->setObjectName("Classes");
  d.Classes->setToolTip(tr("The class painted; double-click a name to rename it."));
  d.Classes->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  classLayout->addWidget(d.Classes);
  auto classButtons = new QHBoxLayout;
  d.AddClass = new QPushButton(tr("Add Class"), classBox);
  d.AddClass->setObjectName("AddClass");
  d.Recolor = new QPushButton(tr("Colour..."), classBox);
  d.Recolor->setObjectName("RecolorClass");
  classButtons->addWidget(d.AddClass);
  classButtons->addWidget(d.Recolor);
  classLayout->addLayout(classButtons);
  auto opacityRow = new QHBoxLayout;
  d.ClassOpacity = new QDoubleSpinBox(classBox);
  d.ClassOpacity->setObjectName("ClassOpacity");
  d.ClassOpacity->setRange(0.0, 1.0);
  d.ClassOpacity->setSingleStep(0.1);
  d.ClassOpacity->setDecimals(2);
  d.ClassOpacity->setValue(1.0);
  d.ClassOpacity->setToolTip(tr("Opacity of the selected class in the prediction overlay and the Probabilistic Volume "
                                "(its opacity curve scaled); its check box in the list shows or hides it."));
  opacityRow->addWidget(new QLabel(tr("Class opacity"), classBox));
  opacityRow->addWidget(d.ClassOpacity);
  classLayout->addLayout(opacityRow);
  layout->addWidget(classBox);

  auto toolBox = new QGroupBox(tr("Tool"), body);
  toolBox->setObjectName("ToolBox");
  auto toolLayout = new QVBoxLayout(toolBox);
  auto toolRow = new QHBoxLayout;
  d.Tools = new QButtonGroup(this);
  d.Tools->setExclusive(true);
  const struct
  {
    pqSparseVRPaintTool::Mode mode;
    const char* name;
    const char* text;
    const char* tip;
  } tools[] = {
    { pqSparseVRPaintTool::Navigate, "Navigate", "Navigate", "The left button moves the camera." },
    { pqSparseVRPaintTool::Brush, "Brush", "Brush", "Left-drag on a slice paints the selected class." },
    { pqSparseVRPaintTool::Erase, "Erase", "Erase", "Left-drag on a slice erases seeds." },
    { pqSparseVRPaintTool::RegionGrow, "RegionGrow", "Wand",
      "Magic wand: a click on a slice takes the connected voxels of similar intensity." },
  };
  for (const auto& t : tools)
  {
    QToolButton* button = toolButton(t.name, tr(t.text), tr(t.tip), toolBox);
    d.Tools->addButton(button, t.mode);
    toolRow->addWidget(button);
  }
  d.Tools->button(pqSparseVRPaintTool::Navigate)->setChecked(true);
  toolLayout->addLayout(toolRow);
  auto form = new QFormLayout;
  d.Radius = new QDoubleSpinBox(toolBox);
  d.Radius->setObjectName("Radius");
  d.Radius->setDecimals(2);
  d.Radius->setRange(0.0, 1e6);
  d.Radius->setValue(2.0);
  d.Radius->setToolTip(tr("Brush radius in world units; even 0 marks the voxels under the stroke."));
  form->addRow(tr("Radius"), d.Radius);
  d.In3D = new QCheckBox(tr("3D (ball brush, 3D wand)"), toolBox);
  d.In3D->setObjectName("Brush3D");
  form->addRow(d.In3D);
  d.EraseSelectedOnly = new QCheckBox(tr("Erase the selected class only"), toolBox);
  d.EraseSelectedOnly->setObjectName("EraseSelectedOnly");
  form->addRow(d.EraseSelectedOnly);
  d.Tolerance = new QDoubleSpinBox(toolBox);
  d.Tolerance->setObjectName("Tolerance");
  d.Tolerance->setRange(0.0, 100.0);
  d.Tolerance->setSingleStep(0.1);
  d.Tolerance->setValue(1.0);
  d.Tolerance->setToolTip(tr("Magic wand: largest intensity difference from the clicked voxel, in "
                             "units of the volume's standard deviation."));
  form->addRow(tr("Wand tolerance"), d.Tolerance);
  d.MaxRadius = new QDoubleSpinBox(toolBox);
  d.MaxRadius->setObjectName("MaxRadius");
  d.MaxRadius->setRange(0.0, 1e6);
  d.MaxRadius->setValue(0.0);
  d.MaxRadius->setToolTip(tr("Magic wand: how far from the click it grows (world units; 0 = no limit)."));
  form->addRow(tr("Wand reach"), d.MaxRadius);
  toolLayout->addLayout(form);
  layout->addWidget(toolBox);

  auto undoRow = new QHBoxLayout;
  d.Undo = new QPushButton(tr("Undo"), body);
  d.Undo->setObjectName("Undo");
  d.Redo = new QPushButton(tr("Redo"), body);
  d.Redo->setObjectName("Redo");
  undoRow->addWidget(d.Undo);
  undoRow->addWidget(d.Redo);
  layout->addLayout(undoRow);

  auto updateRow = new QHBoxLayout;
  d.LiveUpdate = checkedBox("LiveUpdate", tr("Live Update"),
    tr("Re-train the Forest Classifier and re-render at the end of every stroke (the features are not recomputed)."),
    body);
  d.Update = new QPushButton(tr("Update"), body);
  d.Update->setObjectName("UpdateClassification");
  updateRow->addWidget(d.LiveUpdate);
  updateRow->addWidget(d.Update);
  layout->addLayout(updateRow);

  auto overlayRow = new QHBoxLayout;
  d.ShowPrediction = checkedBox("ShowPrediction", tr("Prediction on the slice"),
    tr("Show each voxel of the painted slice in the colour of its predicted class; after a stroke this slice is "
       "classified first, the 3D view follows once painting pauses (key O in the view)."),
    body);
  d.PredictionOpacity = new QDoubleSpinBox(body);
  d.PredictionOpacity->setObjectName("PredictionOpacity");
  d.PredictionOpacity->setRange(0.0, 1.0);
  d.PredictionOpacity->setSingleStep(0.1);
  d.PredictionOpacity->setDecimals(2);
  d.PredictionOpacity->setValue(pqSparseVRSliceOverlay::DefaultOpacity);
  d.PredictionOpacity->setToolTip(tr("Opacity of the prediction over the grey slice."));
  overlayRow->addWidget(d.ShowPrediction);
  overlayRow->addWidget(new QLabel(tr("Opacity"), body));
  overlayRow->addWidget(d.PredictionOpacity);
  layout->addLayout(overlayRow);

  d.Status = new QLabel(body);
  d.Status->setObjectName("Status");
  d.Status->setWordWrap(true);
  d.Status->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(d.Status);
  layout->addStretch(1);
  // In a scroll area: laid out in full the panel needs 612 px of height, and docked on the right
  // it left the Color Map Editor below it 160 px (Edit Class showed no curve)
  auto scroll = new QScrollArea(this);
  scroll->setObjectName("Scroll");
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(body);
  this->setWidget(scroll);

  d.Tool = new pqSparseVRPaintTool(this);
  d.Live = new pqSparseVRLiveUpdate(this);
  d.Overlay = new pqSparseVRSliceOverlay(this);
  d.Live->setOverlay(d.Overlay);
  d.EditorObserver = vtkSmartPointer<pqSparseVRObserver>::New();
  d.EditorObserver->SetCallback([this](vtkObject*, unsigned long, vtkCommand*) {
    if (!this->Internal->RefreshScheduled)
    {
      this->Internal->RefreshScheduled = true;
      QTimer::singleShot(0, this, &pqSparseVRPaintingPanel::refreshClasses);
    }
  });

  QObject::connect(d.Classify, &QPushButton::clicked, this, &pqSparseVRPaintingPanel::classify);
  QObject::connect(d.AddClass, &QPushButton::clicked, this, &pqSparseVRPaintingPanel::addClass);
  QObject::connect(d.Recolor, &QPushButton::clicked, this, &pqSparseVRPaintingPanel::recolorSelectedClass);
  QObject::connect(d.Classes, &QListWidget::itemChanged, this, &pqSparseVRPaintingPanel::classRenamed);
  QObject::connect(d.Classes, &QListWidget::currentRowChanged, this, &pqSparseVRPaintingPanel::selectedClassChanged);
  QObject::connect(d.ClassOpacity, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    &pqSparseVRPaintingPanel::classOpacityChanged);
  QObject::connect(d.Tools, &QButtonGroup::idClicked, this, &pqSparseVRPaintingPanel::toolChanged);
  QObject::connect(d.Radius, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, &pqSparseVRPaintingPanel::brushChanged);
  QObject::connect(d.Tool, &pqSparseVRPaintTool::strokeStarted, d.Live, &pqSparseVRLiveUpdate::strokeStarted);
  QObject::connect(d.Tool, &pqSparseVRPaintTool::strokeFinished, this, &pqSparseVRPaintingPanel::strokeFinished);
  QObject::connect(d.Tool, &pqSparseVRPaintTool::message, this, &pqSparseVRPaintingPanel::showStatus);
  QObject::connect(d.Tool, &pqSparseVRPaintTool::sliceStep, this, &pqSparseVRPaintingPanel::stepSlice);
  QObject::connect(d.Tool, &pqSparseVRPaintTool::brushStep, this, &pqSparseVRPaintingPanel::stepBrush);
  QObject::connect(d.Tool, &pqSparseVRPaintTool::overlayToggled, d.ShowPrediction, &QCheckBox::toggle);
  QObject::connect(d.Tool, &pqSparseVRPaintTool::undoRequested, this, [this](bool redo) { redo ? this->redo() : this->undo(); });
  QObject::connect(d.Live, &pqSparseVRLiveUpdate::finished, this, &pqSparseVRPaintingPanel::showStatus);
  // a stroke begun during the 3D update stops it, and begins once it has unwound
  QObject::connect(d.Live, &pqSparseVRLiveUpdate::volumeUpdateStarted, d.Tool, [this]() { this->Internal->Tool->setHoldingPresses(true); });
  QObject::connect(d.Live, &pqSparseVRLiveUpdate::volumeUpdateEnded, d.Tool, [this]() { this->Internal->Tool->setHoldingPresses(false); });
  QObject::connect(d.Tool, &pqSparseVRPaintTool::updateInterrupted, d.Live, &pqSparseVRLiveUpdate::volumeUpdateInterrupted);
  // a Probabilistic Volume shown, or a class's array made, since the classes were hidden or faded
  QObject::connect(d.Live, &pqSparseVRLiveUpdate::finished, this, [this]() {
    if (!this->Internal->HiddenClasses.isEmpty() || !this->Internal->ClassOpacities.isEmpty())
    {
      this->applyClassVisibility();
    }
  });
  QObject::connect(d.LiveUpdate, &QCheckBox::toggled, d.Live, &pqSparseVRLiveUpdate::setEnabled);
  QObject::connect(d.Update, &QPushButton::clicked, d.Live, &pqSparseVRLiveUpdate::classifyNow);
  QObject::connect(d.ShowPrediction, &QCheckBox::toggled, d.Overlay, &pqSparseVRSliceOverlay::setEnabled);
  QObject::connect(d.PredictionOpacity, QOverload<double>::of(&QDoubleSpinBox::valueChanged), d.Overlay,
    &pqSparseVRSliceOverlay::setOpacity);

  QObject::connect(d.Undo, &QPushButton::clicked, this, &pqSparseVRPaintingPanel::undo);
  QObject::connect(d.Redo, &QPushButton::clicked, this, &pqSparseVRPaintingPanel::redo);
  QObject::connect(&pqActiveObjects::instance(), &pqActiveObjects::sourceChanged, this,
    &pqSparseVRPaintingPanel::activeSourceChanged);
  QObject::connect(&pqActiveObjects::instance(), &pqActiveObjects::portChanged, this,
    &pqSparseVRPaintingPanel::activePortChanged);
  QObject::connect(pqApplicationCore::instance()->getServerManagerModel(), &pqServerManagerModel::sourceRemoved,
    this, &pqSparseVRPaintingPanel::editorRemoved);
  this->setEditor(nullptr);
  this->refreshUndo();
}

pqPipelineSource* pqSparseVRPaintingPanel::editor() const
{
  return this->Internal->Editor;
}

void pqSparseVRPaintingPanel::setEditor(pqPipelineSource* editor)
{
  Internals& d = *this->Internal;
  if (d.EditorProxy && d.EditorTag)
  {
    d.EditorProxy->RemoveObserver(d.EditorTag);
  }
  d.EditorTag = 0;
  if (d.Editor != editor)
  {
    d.Done.clear();
    d.Undone.clear();
  }
  QObject::disconnect(d.EditorRan);
  if (editor)
  {
    d.EditorRan = QObject::connect(editor, QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated), this,
      [this](pqPipelineSource*) { this->updateGrid(); });
  }
  d.Editor = editor;
  d.EditorProxy = editor ? editor->getProxy() : nullptr;
  d.Live->setEditor(editor);
  if (d.EditorProxy)
  {
    d.EditorTag = d.EditorProxy->AddObserver(vtkCommand::PropertyModifiedEvent, d.EditorObserver);
  }
  const bool enabled = editor != nullptr;
  for (QWidget* w : std::vector<QWidget*>{ d.Classes, d.AddClass, d.Recolor, d.Radius, d.In3D, d.EraseSelectedOnly,
         d.Tolerance, d.MaxRadius, d.Update })
  {
    w->setEnabled(enabled);
  }
  for (QAbstractButton* b : d.Tools->buttons())
  {
    b->setEnabled(enabled);
  }
  d.EditorLabel->setText(editor ? tr("Painting the seeds of %1.").arg(editor->getSMName())
                                : tr("Select a volume and press Classify, or select a Seed Editor."));
  this->updateGrid();
  this->refreshClasses();
  if (editor && d.Classes->count() > 0 && d.Classes->currentRow() < 0)
  {
    // the first class that is not the background: what one paints first
    d.Classes->setCurrentRow(d.Classes->count() > 1 ? 1 : 0);
  }
}

void pqSparseVRPaintingPanel::editorRemoved(pqPipelineSource* source)
{
  if (source == this->Internal->Editor)
  {
    this->setEditor(nullptr);
  }
}

void pqSparseVRPaintingPanel::activeSourceChanged(pqPipelineSource* source)
{
  if (pqSparseVRPipelineBuilder::isSeedEditor(source) && source != this->Internal->Editor)
  {
    this->setEditor(source);
  }
}

void pqSparseVRPaintingPanel::activePortChanged()
{
  this->updateGrid();
}

void pqSparseVRPaintingPanel::updateGrid()
{
  Internals& d = *this->Internal;
  pqSparseVRGrid grid;
  QString refusal;
  if (auto filter = qobject_cast<pqPipelineFilter*>(d.Editor.data()))
  {
    const QList<pqOutputPort*> inputs = filter->getInputs("Input");
    if (!inputs.isEmpty())
    {
      grid = pqSparseVRGrid::fromDataInformation(inputs.first()->getDataInformation());
    }
    if (!grid.Valid)
    {
      grid = pqSparseVRGrid::fromDataInformation(filter->getOutputPort(0)->getDataInformation());
    }
    refusal = grid.Valid
      ? obliqueRefusal(filter, inputs.isEmpty() ? filter->getSMName() : inputs.first()->getSource()->getSMName())
      : QString();
    if (!refusal.isEmpty())
    {
      grid = pqSparseVRGrid(); // the tool paints nothing on an invalid grid
      if (d.WarnedEditor != filter)
      {
        vtkOutputWindowDisplayWarningText(qPrintable(refusal));
        d.WarnedEditor = filter;
      }
      this->showStatus(refusal);
    }
  }
  d.Refusal = refusal;
  d.Tool->setGrid(grid);
}

void pqSparseVRPaintingPanel::classify()
{
  Internals& d = *this->Internal;
  pqOutputPort* port = pqActiveObjects::instance().activePort();
  QString error;
  QElapsedTimer clock;
  clock.start();
  const pqSparseVRPipelineBuilder::Pipeline pipeline = pqSparseVRPipelineBuilder::classify(port, d.Overlay, error);
  if (!pipeline.Editor)
  {
    this->showStatus(error);
    return;
  }
  // the features are computed here, before the first stroke can be classified: the part of
  // "Classify to the first overlay" that the user waits for (the latency benchmarks read it)
  vtkLogF(INFO, "SparseVR: Classify built the pipeline and computed its features in %.2f s", clock.elapsed() / 1000.0);
  if (!pipeline.FeaturesNotice.isEmpty())
  {
    vtkLogF(INFO, "SparseVR: %s", pipeline.FeaturesNotice.toUtf8().constData());
  }
  this->setEditor(pipeline.Editor);
  d.Live->setClassificationView(pipeline.ClassificationView);
  if (pipeline.Volume)
  {
    const pqSparseVRGrid grid = pqSparseVRGrid::fromDataInformation(pipeline.Volume->getOutputPort(pipeline.Port)->getDataInformation());
    if (grid.Valid)
    {
      d.Radius->setValue(2.0 * grid.smallestSpacing());
    }
  }
  d.Tools->button(pqSparseVRPaintTool::Brush)->setChecked(true);
  this->toolChanged();
  const QString aborted = pqSparseVRAbortBehavior::abortedNotice(pipeline.Features);
  this->showStatus(!d.Refusal.isEmpty() ? d.Refusal
      : !aborted.isEmpty()               ? aborted
                                         : pipeline.FeaturesNotice + (pipeline.FeaturesNotice.isEmpty() ? "" : " ") +
          tr("Paint a stroke of each class on the slice (left-drag); the classification appears on the right once "
             "two classes have strokes."));
}

void pqSparseVRPaintingPanel::refreshClasses()
{
  Internals& d = *this->Internal;
  d.RefreshScheduled = false;
  const QStringList names = pqSparseVRClassColors::names(d.EditorProxy);
  const QList<QColor> colors = pqSparseVRClassColors::colors(d.EditorProxy);
  const int row = d.Classes->currentRow();
  {
    const QSignalBlocker blocker(d.Classes);
    d.Classes->clear();
    for (int c = 0; c < names.size(); ++c)
    {
      auto item = new QListWidgetItem(swatch(colors[c]), names[c], d.Classes);
      item->setFlags(item->flags() | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
      item->setCheckState(d.HiddenClasses.contains(names[c]) ? Qt::Unchecked : Qt::Checked);
      item->setToolTip(tr("Class %1 (label %1 in the seeds)").arg(c + 1));
    }
    if (row >= 0 && row < d.Classes->count())
    {
      d.Classes->setCurrentRow(row);
    }
  }
  this->updateOverlays();
  this->brushChanged();
}

void pqSparseVRPaintingPanel::updateOverlays()
{
  Internals& d = *this->Internal;
  if (!d.Editor)
  {
    return;
  }
  // derived from the classes, which are the undoable edit
  pqScopedUndoExclude notUndoable;
  const QStringList names = pqSparseVRClassColors::names(d.EditorProxy);
  const QList<QColor> colors = pqSparseVRClassColors::colors(d.EditorProxy);
  // every display coloured by Seeds shows them through this one lookup table
  pqSparseVRClassColors::configureClassLookupTable(d.Editor->getServer()->proxyManager(), "Seeds", names, colors);
  pqSparseVRClassColors::configureClassLookupTable(
    d.Editor->getServer()->proxyManager(), pqSparseVRClassColors::PredictedClassArray, names, colors);
  pqSparseVRClassColors::applyToProbabilityTables(d.Editor->getServer(), names, colors);
}

void pqSparseVRPaintingPanel::setClasses(const QStringList& names, const QList<QColor>& colors, const QString& undoLabel)
{
  Internals& d = *this->Internal;
  if (!d.EditorProxy)
  {
    return;
  }
  this->remember(undoLabel);
  BEGIN_UNDO_SET(undoLabel);
  // traced like an Apply, so that a Python trace replays the classes (ClassColors included)
  SM_SCOPED_TRACE(PropertiesModified).arg("proxy", d.EditorProxy);
  vtkSMPropertyHelper nameHelper(d.EditorProxy, "ClassNames");
  nameHelper.SetNumberOfElements(static_cast<unsigned int>(names.size()));
  for (int c = 0; c < names.size(); ++c)
  {
    nameHelper.Set(static_cast<unsigned int>(c), names[c].toUtf8().constData());
  }
  const std::vector<double> values = pqSparseVRClassColors::colorValues(colors);
  vtkSMPropertyHelper(d.EditorProxy, "ClassColors").Set(values.data(), static_cast<unsigned int>(values.size()));
  d.EditorProxy->UpdateVTKObjects();
  END_UNDO_SET();
}

void pqSparseVRPaintingPanel::addClass()
{
  Internals& d = *this->Internal;
  QStringList names = pqSparseVRClassColors::names(d.EditorProxy);
  QList<QColor> colors = pqSparseVRClassColors::colors(d.EditorProxy);
  QString name = tr("class %1").arg(names.size() + 1);
  for (int k = names.size() + 2; names.contains(name); ++k)
  {
    name = tr("class %1").arg(k);
  }
  names << name;
  colors << pqSparseVRClassColors::defaultColor(names, names.size() - 1);
  this->setClasses(names, colors, tr(AddClassLabel));
  this->refreshClasses();
  d.Classes->setCurrentRow(d.Classes->count() - 1);
}

void pqSparseVRPaintingPanel::recolorSelectedClass()
{
  Internals& d = *this->Internal;
  const int row = d.Classes->currentRow();
  QList<QColor> colors = pqSparseVRClassColors::colors(d.EditorProxy);
  if (row < 0 || row >= colors.size())
  {
    this->showStatus(tr("Select the class to recolour."));
    return;
  }
  QColorDialog dialog(colors[row], this);
  dialog.setObjectName("ClassColorDialog");
  dialog.setWindowTitle(tr("Colour of %1").arg(d.Classes->item(row)->text()));
  if (dialog.exec() != QDialog::Accepted || !dialog.currentColor().isValid())
  {
    return;
  }
  colors[row] = dialog.currentColor();
  this->setClasses(pqSparseVRClassColors::names(d.EditorProxy), colors, tr(RecolorClassLabel));
  this->refreshClasses();
  pqApplicationCore::instance()->render();
}

void pqSparseVRPaintingPanel::classRenamed(QListWidgetItem* item)
{
  Internals& d = *this->Internal;
  const int row = d.Classes->row(item);
  QStringList names = pqSparseVRClassColors::names(d.EditorProxy);
  if (row < 0 || row >= names.size())
  {
    return;
  }
  const QString name = item->text().trimmed();
  if (name == names[row])
  {
    // not renamed: its check box (shown or hidden)
    const bool hidden = item->checkState() == Qt::Unchecked;
    if (hidden != d.HiddenClasses.contains(name))
    {
      hidden ? (void)d.HiddenClasses.insert(name) : (void)d.HiddenClasses.remove(name);
      this->applyClassVisibility();
    }
    return;
  }
  if (name.isEmpty() || (names.contains(name) && names.indexOf(name) != row))
  {
    this->showStatus(name.isEmpty() ? tr("A class needs a name.") : tr("Another class is named %1.").arg(name));
    QTimer::singleShot(0, this, &pqSparseVRPaintingPanel::refreshClasses);
    return;
  }
  const QString from = names[row];
  const QStringList before = names;
  names[row] = name;
  if (d.HiddenClasses.remove(from))
  {
    d.HiddenClasses.insert(name);
  }
  if (d.ClassOpacities.contains(from))
  {
    d.ClassOpacities.insert(name, d.ClassOpacities.take(from));
  }
  BEGIN_UNDO_SET(tr(RenameClassLabel));
  this->setClasses(names, pqSparseVRClassColors::colors(d.EditorProxy), tr(RenameClassLabel));
  for (pqPipelineSource* forest : pqSparseVRPipelineBuilder::classifiersOf(d.Editor))
  {
    pqSparseVRClassColors::renameProbabilityArrays(forest, before, names);
  }
  END_UNDO_SET();
}

void pqSparseVRPaintingPanel::selectedClassChanged()
{
  Internals& d = *this->Internal;
  const QListWidgetItem* item = d.Classes->currentItem();
  const QSignalBlocker blocker(d.ClassOpacity);
  d.ClassOpacity->setValue(item ? d.ClassOpacities.value(item->text(), 1.0) : 1.0);
  this->brushChanged();
}

void pqSparseVRPaintingPanel::classOpacityChanged(double opacity)
{
  Internals& d = *this->Internal;
  const QListWidgetItem* item = d.Classes->currentItem();
  if (!item)
  {
    return;
  }
  d.ClassOpacities.insert(item->text(), opacity);
  this->applyClassVisibility();
}

void pqSparseVRPaintingPanel::applyClassVisibility()
{
  Internals& d = *this->Internal;
  if (!d.Editor)
  {
    return;
  }
  // a view setting, as the colour map editor's: not one of the strokes' undo steps
  pqScopedUndoExclude notUndoable;
  const QStringList names = pqSparseVRClassColors::names(d.EditorProxy);
  QList<bool> shown;
  QList<double> opacities;
  for (const QString& name : names)
  {
    shown << !d.HiddenClasses.contains(name);
    opacities << d.ClassOpacities.value(name, 1.0);
  }
  pqSparseVRClassColors::applyClassVisibility(
    d.Editor->getServer(), pqSparseVRPipelineBuilder::classifiersOf(d.Editor), names, shown, opacities);
  pqApplicationCore::instance()->render();
}

void pqSparseVRPaintingPanel::toolChanged()
{
  Internals& d = *this->Internal;
  this->updateGrid();
  d.Tool->setMode(static_cast<pqSparseVRPaintTool::Mode>(d.Tools->checkedId()));
  this->brushChanged();
}

void pqSparseVRPaintingPanel::brushChanged()
{
  Internals& d = *this->Internal;
  const QList<QColor> colors = pqSparseVRClassColors::colors(d.EditorProxy);
  const int row = d.Classes->currentRow();
  QColor color = row >= 0 && row < colors.size() ? colors[row] : QColor(Qt::yellow);
  if (d.Tools->checkedId() == pqSparseVRPaintTool::Erase)
  {
    color = Qt::white;
  }
  d.Tool->setBrush(d.Radius->value(), color);
}

void pqSparseVRPaintingPanel::strokeFinished(int axis, const QVector<double>& points)
{
  Internals& d = *this->Internal;
  const int mode = d.Tools->checkedId();
  const int selected = d.Classes->currentRow();
  // from here the next run's latency counts, and the 3D update's pause
  d.Live->strokeEnded();
  if (!d.EditorProxy || points.size() < 3 || mode == pqSparseVRPaintTool::Navigate)
  {
    return;
  }
  if (selected < 0 && !(mode == pqSparseVRPaintTool::Erase && !d.EraseSelectedOnly->isChecked()))
  {
    this->showStatus(tr("Select the class to paint."));
    return;
  }
  const int kind = mode == pqSparseVRPaintTool::Brush ? 0 : (mode == pqSparseVRPaintTool::Erase ? 1 : 2);
  const int label = mode == pqSparseVRPaintTool::Erase && !d.EraseSelectedOnly->isChecked() ? 0 : selected + 1;
  const int count = kind == 2 ? 1 : points.size() / 3;
  std::vector<double> stroke = { double(kind), double(label), kind == 2 ? 0.0 : d.Radius->value(),
    double(d.In3D->isChecked() ? -1 : axis), double(count) };
  for (int i = 0; i < 3 * count; ++i)
  {
    stroke.push_back(points[i]);
  }
  if (kind == 2)
  {
    stroke.push_back(d.Tolerance->value());
    stroke.push_back(d.MaxRadius->value());
  }
  std::vector<double> all = vtkSMPropertyHelper(d.EditorProxy, "Strokes").GetDoubleArray();
  all.insert(all.end(), stroke.begin(), stroke.end());
  const QString undoLabel = kind == 0 ? tr(PaintLabel) : (kind == 1 ? tr(EraseLabel) : tr(WandLabel));
  this->remember(undoLabel);
  BEGIN_UNDO_SET(undoLabel);
  // traced like an Apply (the whole Strokes list), so that a Python trace replays the strokes
  SM_SCOPED_TRACE(PropertiesModified).arg("proxy", d.EditorProxy);
  vtkSMPropertyHelper(d.EditorProxy, "Strokes").Set(all.data(), static_cast<unsigned int>(all.size()));
  d.EditorProxy->UpdateVTKObjects();
  END_UNDO_SET();
}

void pqSparseVRPaintingPanel::stepSlice(pqView* view, const pqSparseVRSlicePlane& plane, int delta)
{
  const pqSparseVRGrid& grid = this->Internal->Tool->grid();
  const int axis = plane.Axis;
  const int last = grid.dimension(axis) - 1;
  // a view change, not an edit: the strokes' undo stays on top of the stack
  pqScopedUndoExclude notUndoable;
  int index = 0;
  if (plane.Representation)
  {
    vtkSMPropertyHelper slice(plane.Representation, "Slice");
    index = std::max(0, std::min(last, slice.GetAsInt() + delta));
    slice.Set(index);
    plane.Representation->UpdateVTKObjects();
  }
  else
  {
    // a pane of the Orthographic Slice View: its slice position, one voxel on
    vtkSMProxy* proxy = view->getProxy();
    double position[3];
    vtkSMPropertyHelper(proxy, "SlicePosition").Get(position, 3);
    const double first = grid.Origin[axis] + grid.Extent[2 * axis] * grid.Spacing[axis];
    index = std::max(0, std::min(last, static_cast<int>(std::lround((position[axis] - first) / grid.Spacing[axis])) + delta));
    position[axis] = first + index * grid.Spacing[axis];
    vtkSMPropertyHelper(proxy, "SlicePosition").Set(position, 3);
    proxy->UpdateVTKObjects();
  }
  view->render();
  this->showStatus(tr("Slice %1 of %2 (normal %3).").arg(index).arg(last).arg(QChar('x' + axis)));
}

void pqSparseVRPaintingPanel::stepBrush(int delta)
{
  Internals& d = *this->Internal;
  // one voxel of the painted grid per key press
  const double step = d.Tool->grid().Valid ? d.Tool->grid().smallestSpacing() : 1.0;
  d.Radius->setValue(std::max(0.0, d.Radius->value() + delta * step));
}

void pqSparseVRPaintingPanel::remember(const QString& label)
{
  Internals& d = *this->Internal;
  d.Done.push_back(PaintState::of(d.EditorProxy, label));
  d.Undone.clear();
  this->refreshUndo();
}

void pqSparseVRPaintingPanel::undo()
{
  this->step(true);
}

void pqSparseVRPaintingPanel::redo()
{
  this->step(false);
}

void pqSparseVRPaintingPanel::step(bool back)
{
  Internals& d = *this->Internal;
  auto& from = back ? d.Done : d.Undone;
  auto& to = back ? d.Undone : d.Done;
  if (!d.EditorProxy || from.empty())
  {
    return;
  }
  const PaintState target = from.back();
  from.pop_back();
  to.push_back(PaintState::of(d.EditorProxy, target.Label));
  // one step of ParaView's stack too, so that Edit > Undo takes this step back
  BEGIN_UNDO_SET((back ? tr("Undo %1") : tr("Redo %1")).arg(target.Label));
  SM_SCOPED_TRACE(PropertiesModified).arg("proxy", d.EditorProxy);
  vtkSMPropertyHelper(d.EditorProxy, "Strokes").Set(target.Strokes.data(), static_cast<unsigned int>(target.Strokes.size()));
  vtkSMPropertyHelper names(d.EditorProxy, "ClassNames");
  names.SetNumberOfElements(static_cast<unsigned int>(target.Names.size()));
  for (int c = 0; c < target.Names.size(); ++c)
  {
    names.Set(static_cast<unsigned int>(c), target.Names[c].toUtf8().constData());
  }
  vtkSMPropertyHelper(d.EditorProxy, "ClassColors").Set(target.Colors.data(), static_cast<unsigned int>(target.Colors.size()));
  d.EditorProxy->UpdateVTKObjects();
  END_UNDO_SET();
  this->refreshClasses();
  this->refreshUndo();
}

void pqSparseVRPaintingPanel::refreshUndo()
{
  Internals& d = *this->Internal;
  const bool undo = !d.Done.empty();
  const bool redo = !d.Undone.empty();
  d.Undo->setEnabled(undo);
  d.Redo->setEnabled(redo);
  d.Undo->setToolTip(undo ? tr("Undo %1").arg(d.Done.back().Label) : tr("Nothing painted to undo"));
  d.Redo->setToolTip(redo ? tr("Redo %1").arg(d.Undone.back().Label) : tr("Nothing painted to redo"));
}

void pqSparseVRPaintingPanel::showStatus(const QString& text)
{
  if (!text.isEmpty())
  {
    this->Internal->Status->setText(text);
  }
}
