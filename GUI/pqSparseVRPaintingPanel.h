/**
 * @class   pqSparseVRPaintingPanel
 * @brief   The "SparseVR Painting" dock: classes, brush, eraser, magic wand, live results.
 *
 * Edits the current Seed Editor (the active source when it is one, or the one Classify made)
 * and nothing else, through its properties, each edit one step of ParaView's undo stack and of
 * the panel's own (Undo / Redo: strokes and class edits only, whatever else was changed since):
 * - Classify: the default pipeline for the active volume (pqSparseVRPipelineBuilder);
 * - the class list: add, rename (double-click), recolour (ClassNames, ClassColors); the colours
 *   also go to the seeds overlay and the classes' Probability_<name> lookup tables;
 * - tools: Navigate, Brush, Erase, Magic Wand (region grow), with the radius, 3D (ball brush,
 *   3D grow), the wand's tolerance and reach; a left-drag on a slice paints (pqSparseVRPaintTool)
 *   and appends one stroke to Strokes;
 * - Undo / Redo of strokes and class edits (the panel's stack);
 * - Live Update (pqSparseVRLiveUpdate) and Update, with a status line saying where the time went.
 */

#ifndef pqSparseVRPaintingPanel_h
#define pqSparseVRPaintingPanel_h

#include <QDockWidget>

#include <memory>

class pqPipelineSource;
class pqSparseVRSlicePlane;
class pqView;
class QListWidgetItem;

class pqSparseVRPaintingPanel : public QDockWidget
{
  Q_OBJECT
  typedef QDockWidget Superclass;

public:
  pqSparseVRPaintingPanel(const QString& title, QWidget* parent = nullptr, Qt::WindowFlags flags = Qt::WindowFlags());
  pqSparseVRPaintingPanel(QWidget* parent = nullptr, Qt::WindowFlags flags = Qt::WindowFlags());
  ~pqSparseVRPaintingPanel() override;

  /// The Seed Editor being painted (nullptr if none).
  pqPipelineSource* editor() const;

public Q_SLOTS:
  void setEditor(pqPipelineSource* editor);
  void classify();
  void addClass();
  void recolorSelectedClass();
  void undo();
  void redo();

private Q_SLOTS:
  void activeSourceChanged(pqPipelineSource* source);
  void activePortChanged();
  void classRenamed(QListWidgetItem* item);
  void selectedClassChanged();
  void toolChanged();
  void brushChanged();
  void strokeFinished(int axis, const QVector<double>& points);
  void stepSlice(pqView* view, const pqSparseVRSlicePlane& plane, int delta);
  void stepBrush(int delta);
  void refreshClasses();
  void refreshUndo();
  void showStatus(const QString& text);
  void editorRemoved(pqPipelineSource* source);

private:
  void constructor();
  void setClasses(const QStringList& names, const QList<QColor>& colors, const QString& undoLabel);
  void updateOverlays();
  /// The class list's check boxes and class opacities to the overlay and Probabilistic Volume.
  void applyClassVisibility();
  void classOpacityChanged(double opacity);
  void updateGrid();
  void remember(const QString& label);
  void step(bool back);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
