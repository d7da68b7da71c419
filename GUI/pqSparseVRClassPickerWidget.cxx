#include "pqSparseVRClassPickerWidget.h"

#include "pqApplicationCore.h"
#include "pqColorMapEditor.h"
#include "pqCoreUtilities.h"
#include "pqPropertiesPanel.h"
#include "pqUndoStack.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <QComboBox>
#include <QDockWidget>
#include <QMainWindow>
#include <QTimer>
#include <QHBoxLayout>
#include <QPushButton>
#include <QTimer>

pqSparseVRClassPickerWidget::pqSparseVRClassPickerWidget(vtkSMProxy* proxy, vtkSMProperty*, QWidget* parent)
  : Superclass(proxy, parent)
{
  this->setShowLabel(true);
  auto layout = new QHBoxLayout(this);
  layout->setMargin(pqPropertiesPanel::suggestedMargin());
  layout->setSpacing(pqPropertiesPanel::suggestedHorizontalSpacing());
  this->Classes = new QComboBox(this);
  this->Classes->setObjectName("Classes");
  this->Classes->setToolTip(tr("The class whose colour and opacity over its probability to edit"));
  // The combo box's width followed its longest entry (the class names, or the hint shown before
  // any), and in the Properties panel's width the button was squeezed to "E": the combo box
  // gives way instead, the button keeps its text.
  this->Classes->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  this->Classes->setMinimumContentsLength(8);
  this->Classes->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  auto editButton = new QPushButton(tr("Edit"), this);
  editButton->setObjectName("EditClass");
  editButton->setToolTip(tr("Open this class's colour and opacity curves in the Color Map Editor"));
  editButton->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
  layout->addWidget(this->Classes, 1);
  layout->addWidget(editButton);
  QObject::connect(editButton, &QPushButton::clicked, this, &pqSparseVRClassPickerWidget::edit);
  QObject::connect(this->Classes, QOverload<int>::of(&QComboBox::activated), this, &pqSparseVRClassPickerWidget::edit);
  if (vtkSMProperty* defaults = this->classDefaults())
  {
    // the classes are known once the representation has rendered its data
    this->Tag = defaults->AddObserver(vtkCommand::ModifiedEvent, this, &pqSparseVRClassPickerWidget::refresh);
  }
  this->refresh();
}

pqSparseVRClassPickerWidget::~pqSparseVRClassPickerWidget()
{
  if (vtkSMProperty* defaults = this->classDefaults())
  {
    defaults->RemoveObserver(this->Tag);
  }
}

vtkSMProperty* pqSparseVRClassPickerWidget::classDefaults() const
{
  // exposed by the display (UniformGridRepresentation) from its Probabilistic Volume part
  vtkSMProxy* proxy = this->proxy();
  return proxy ? proxy->GetProperty("ClassDefaults") : nullptr;
}

void pqSparseVRClassPickerWidget::refresh()
{
  vtkSMProperty* property = this->classDefaults();
  if (!property)
  {
    return;
  }
  // six strings per class, in label order: array, class name, red, green, blue, max opacity
  vtkSMPropertyHelper defaults(property);
  QStringList arrays, names;
  for (unsigned int i = 0; i + 5 < defaults.GetNumberOfElements(); i += 6)
  {
    arrays << defaults.GetAsString(i);
    names << defaults.GetAsString(i + 1);
  }
  QStringList current;
  for (int i = 0; i < this->Classes->count(); ++i)
  {
    current << this->Classes->itemData(i).toString();
  }
  if (current == arrays)
  {
    return;
  }
  const QString selected = this->Classes->currentData().toString();
  this->Classes->clear();
  for (int c = 0; c < arrays.size(); ++c)
  {
    this->Classes->addItem(names[c], arrays[c]);
  }
  const int keep = arrays.indexOf(selected);
  this->Classes->setCurrentIndex(keep >= 0 ? keep : 0);
  this->Classes->setEnabled(!arrays.isEmpty());
  if (arrays.isEmpty())
  {
    this->Classes->addItem(tr("(classes appear once the volume is rendered)"));
  }
}

void pqSparseVRClassPickerWidget::giveRoom(QDockWidget* dock)
{
  auto window = qobject_cast<QMainWindow*>(dock->parentWidget());
  if (!window || dock->isFloating() || !dock->isVisible())
  {
    return;
  }
  const int wanted = window->height() * 2 / 3;
  if (dock->height() < wanted)
  {
    window->resizeDocks({ dock }, { wanted }, Qt::Vertical);
  }
}

void pqSparseVRClassPickerWidget::edit()
{
  const QString array = this->Classes->currentData().toString();
  vtkSMProxy* repr = this->proxy();
  if (array.isEmpty() || !repr)
  {
    return;
  }
  {
    pqScopedUndoSet undo(tr("Edit class %1").arg(this->Classes->currentText()));
    vtkSMPVRepresentationProxy::SetScalarColoring(repr, array.toUtf8().constData(), vtkDataObject::POINT);
    repr->UpdateVTKObjects();
  }
  if (QWidget* main = pqCoreUtilities::mainWidget())
  {
    if (auto editor = main->findChild<pqColorMapEditor*>())
    {
      for (QWidget* w = editor; w; w = w->parentWidget())
      {
        if (auto dock = qobject_cast<QDockWidget*>(w))
        {
          dock->show();
          dock->raise();
          // Docked on the right above the painting panel it opened 160 px high, its curves
          // squeezed out of sight (EditClassGUI under Xvfb): two thirds of the window's height
          // asked for, as much as the docks beside it leave (318 px there)
          QTimer::singleShot(0, dock, [dock]() { pqSparseVRClassPickerWidget::giveRoom(dock); });
          break;
        }
      }
    }
  }
  pqApplicationCore::instance()->render();
}
