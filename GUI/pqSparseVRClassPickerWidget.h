/**
 * @class   pqSparseVRClassPickerWidget
 * @brief   Probabilistic Volume panel: pick a class by name to edit its colour and opacity.
 *
 * A class's transfer function is ParaView's lookup table of its Probability_<class> array, so
 * the Color Map Editor edits it once the representation is coloured by that array; among the
 * many arrays of a classified volume (features, probabilities, ...) the colouring combo makes
 * that hard to find. This lists the classes by name, in label order (from ClassDefaults), and
 * on a choice colours by the class's array and brings up the Color Map Editor.
 */

#ifndef pqSparseVRClassPickerWidget_h
#define pqSparseVRClassPickerWidget_h

#include "pqPropertyWidget.h"

class QComboBox;
class vtkSMProperty;

class QDockWidget;

class pqSparseVRClassPickerWidget : public pqPropertyWidget
{
  Q_OBJECT
  typedef pqPropertyWidget Superclass;

public:
  pqSparseVRClassPickerWidget(vtkSMProxy* proxy, vtkSMProperty* property, QWidget* parent = nullptr);
  ~pqSparseVRClassPickerWidget() override;

private Q_SLOTS:
  void refresh();
  void edit();

private:
  vtkSMProperty* classDefaults() const;
  /// A docked Color Map Editor at least half the main window's height.
  static void giveRoom(QDockWidget* dock);

  QComboBox* Classes = nullptr;
  unsigned long Tag = 0;
};

#endif
