/**
 * @class   pqSparseVRPaintTool
 * @brief   Left-drag painting on the slices shown in render views.
 *
 * Watches every render view's interactor (ahead of the camera interaction) and, while a painting
 * mode is on and the mouse is pressed on a slice of the painted volume (see
 * pqSparseVRSlicePlane), collects the world points under the mouse on that slice, draws the
 * stroke and the brush outline as it goes, and at release emits strokeFinished(). It writes
 * nothing itself: the painting panel turns a finished stroke into Seed Editor properties. Other
 * buttons, and the left button outside a slice or in Navigate mode, move the camera as usual.
 * In a painting mode, as in ilastik and Slicer, the wheel over a slice and Page Up / Page Down
 * ask for the next or previous slice (Ctrl+wheel still zooms), + / - (or ] / [) for a larger or
 * smaller brush and O to show or hide the prediction overlay: the panel acts on them.
 *
 * While the live update's 3D update runs (setHoldingPresses), a left press on a view in a
 * painting mode stops that update instead of waiting for it: the tool asks ParaView to abort
 * (pqProgressManager::triggerAbort, which pqSparseVRAbortBehavior acts on), and holds the press
 * and the mouse events after it until the update has unwound, then delivers them, so the stroke
 * starts outside the pipeline's progress callback, where the events arrived.
 */

#ifndef pqSparseVRPaintTool_h
#define pqSparseVRPaintTool_h

#include "pqSparseVRSlicePlane.h"

#include <QColor>
#include <QObject>
#include <QVector>

#include <memory>

class pqView;
class vtkCommand;
class vtkObject;

class pqSparseVRPaintTool : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  enum Mode
  {
    Navigate = 0,
    Brush = 1,
    Erase = 2,
    RegionGrow = 3
  };

  explicit pqSparseVRPaintTool(QObject* parent = nullptr);
  ~pqSparseVRPaintTool() override;

  void setMode(Mode mode);
  Mode mode() const;

  /// The grid of the volume being painted; strokes are only taken on slices of it.
  void setGrid(const pqSparseVRGrid& grid);
  const pqSparseVRGrid& grid() const;

  /// How the outline of the brush is drawn (world radius; a 3D brush is drawn the same).
  void setBrush(double radius, const QColor& color);

  /**
   * On while an update that a stroke should stop runs (the 3D update): the views' widgets are
   * pqProgressManager's non-blockable objects, so that their input reaches this tool while the
   * update reports progress; a left press there in a painting mode triggers the abort and is
   * held with what follows (other input on the views is dropped, as during any update). Off:
   * the held events are delivered, in order.
   */
  void setHoldingPresses(bool on);

Q_SIGNALS:
  /// A stroke (or a wand click) began on a slice: strokeFinished() follows at the release.
  void strokeStarted();
  /// A stroke ended: its slice normal, and its points (x, y, z, x, y, z, ...) on the slice.
  void strokeFinished(int axis, const QVector<double>& points);
  /// A press that could not paint, explained.
  void message(const QString& text);
  /// The wheel or Page Up / Page Down over the slice `plane` of `view`: `delta` slices on.
  void sliceStep(pqView* view, const pqSparseVRSlicePlane& plane, int delta);
  /// + / - : a brush `delta` steps larger (or smaller).
  void brushStep(int delta);
  /// O: show or hide the prediction overlay.
  void overlayToggled();
  /// Ctrl+Z (redo false) or Ctrl+Shift+Z (redo true) over a view while a painting tool is active.
  void undoRequested(bool redo);
  /// A press held by setHoldingPresses() asked for the running update's abort.
  void updateInterrupted();

protected:
  /// Ctrl+Z and Ctrl+Shift+Z over a view in a painting mode: the strokes' undo, not Edit > Undo.
  bool eventFilter(QObject* watched, QEvent* event) override;

private Q_SLOTS:
  void watchViews();
  void unwatchView(pqView* view);

private:
  void onEvent(vtkObject* interactor, unsigned long event, vtkCommand* command);
  bool onKeyOrWheel(vtkObject* interactor, pqView* view, unsigned long event);
  /// While holding presses: whether `event` on `watched` is held or dropped (true) or goes on.
  bool holdOrDrop(QObject* watched, QEvent* event);
  void updateFeedback(bool visible);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
