/**
 * @class   pqSparseVRLiveUpdate
 * @brief   Re-classifies when the strokes change: the Seed Editor, the forests fed by it, the views.
 *
 * Whenever the Seed Editor's strokes or classes reach the server (a painted stroke, undo, redo,
 * a script), this updates the Seed Editor and, when Live Update is on and at least two classes
 * have seeds, in two steps:
 * 1. the prediction overlay on the painted slice and on each Orthographic Slice View pane
 *    (pqSparseVRSliceOverlay): rendering the views that show the seeds or an overlay trains the
 *    forest and predicts those slices only;
 * 2. once painting pauses (PauseMs after the last edit's overlay, with no stroke begun since),
 *    every Forest Classifier whose Seeds input it is: its views render and it predicts the whole
 *    volume (a forest not shown anywhere appears as Probabilistic Volume in the classification
 *    view). The whole volume's prediction and render (1.2-1.8 s on ct-tooth) ran right after
 *    each stroke's overlay and held the next stroke back; now a stroke, undo or wand begun
 *    before it runs postpones it, and the edits of a burst share one 3D update. Until then the
 *    status line says that the 3D view shows an older classification. A stroke begun while it
 *    runs stops it (pqSparseVRPaintTool holds the press and asks for the abort between
 *    volumeUpdateStarted() and volumeUpdateEnded()): the forest's output is left empty, the status
 *    line says the 3D view is out of date, and the update runs again, with every stroke, once
 *    painting pauses; it never shows a forest of older strokes over part of the volume. A forest
 *    with a coarse preview (vtkForestClassifier's output port 1, on volumes above its
 *    PreviewVoxels) is shown first as that preview, from the same forest, in place of its full
 *    resolution (the status line says so), then as the full resolution.
 * The forest keeps the quantised features, so only training and prediction run. With Live
 * Update off only the seeds are redrawn (and the overlay hidden); classifyNow() classifies on
 * demand, the 3D view at once. Each step reports where its time went, in parts that add up to
 * its total.
 */

#ifndef pqSparseVRLiveUpdate_h
#define pqSparseVRLiveUpdate_h

#include <QObject>
#include <QString>

#include <memory>

class pqPipelineSource;
class pqRenderView;
class pqSparseVRSliceOverlay;

class pqSparseVRLiveUpdate : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  explicit pqSparseVRLiveUpdate(QObject* parent = nullptr);
  ~pqSparseVRLiveUpdate() override;

  void setEditor(pqPipelineSource* editor);
  pqPipelineSource* editor() const;

  /// Where a forest that no view shows yet appears.
  void setClassificationView(pqRenderView* view);

  /// The prediction overlay updated first (may be nullptr).
  void setOverlay(pqSparseVRSliceOverlay* overlay);

  void setEnabled(bool enabled);
  bool isEnabled() const;

  /**
   * How long painting must pause before the 3D view follows: well above the gap between the
   * strokes of a recorded burst (QtTesting plays its events about 55 ms apart: a stroke of six
   * events every 0.33 s, overlay included), and short next to the whole-volume prediction and
   * render it waits for (0.2-0.6 s on ct-tooth on the idle machine, 1.2-1.8 s under load).
   */
  static constexpr int PauseMs = 400;

  /// A stroke (brush, eraser or wand) begins: the 3D update waits until painting pauses again.
  void strokeStarted();

  /// The moment a stroke ended, from which the next run's latency is measured; the pause before
  /// the 3D update counts from here (or from the overlay of the edit it made).
  void strokeEnded();

  /// Seconds of the last run, from the stroke's end: to the overlays on screen (Overlay =
  /// Waiting + Seeds + Slice + Panes: the painted slice's view, then the PaneViews Orthographic
  /// Slice Views, each pane's overlay on screen at Overlay); from the last edit's stroke end to
  /// the 3D view (Volume = Paused + Forest, Paused: that edit's overlay and the pause), with the
  /// number of edits that 3D update took in (Edits).
  struct Timing
  {
    double Overlay = 0, Waiting = 0, Seeds = 0, Slice = 0, Panes = 0, Volume = 0, Paused = 0, Forest = 0;
    int PaneViews = 0, Edits = 0;
    /// The 3D update's coarse preview: its stride (0: none needed, -1: none available, the
    /// streamed codes not complete) and when it was on screen, from the last edit's stroke end.
    int PreviewStride = 0;
    double Preview = 0;
    /// 3D updates stopped by a stroke before the one that completed (Volume counts from the
    /// last edit's stroke end all the same).
    int Interrupted = 0;
    bool Classified = false;
  };
  Timing lastTiming() const;

public Q_SLOTS:
  /// Runs the classifiers now, whether Live Update is on or not.
  void classifyNow();

  /// A stroke began during the 3D update and asked for its abort: once it has unwound, the
  /// classifiers' abort is cleared (not left for Apply) and the update waits for the next pause.
  void volumeUpdateInterrupted();

Q_SIGNALS:
  /// After each step of a run: a sentence for the user (timings, or what is missing).
  void finished(const QString& summary);
  /// The 3D update begins rendering the views: a stroke from now on interrupts it.
  void volumeUpdateStarted();
  /// The 3D update has unwound (completed or aborted): the state is settled, a held stroke may begin.
  void volumeUpdateEnded();

private:
  void schedule();
  void run(bool classify);
  /// Starts (or restarts) the pause after which classifyVolume() runs.
  void waitForPause();
  void classifyVolume();
  void runPending();
  QString summary(bool volume) const;
  /// Step 1 of the 3D update: the forests' coarse previews rendered in place of their full
  /// resolution, which is made visible again for the caller's render.
  void showPreviews(const QList<pqPipelineSource*>& forests);
  /// The status line while the full resolution computes after the preview.
  QString previewSummary() const;
  /// The status line after a 3D update a stroke stopped.
  QString interruptedSummary() const;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
