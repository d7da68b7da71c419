/**
 * @class   pqSparseVRLiveUpdate
 * @brief   Re-classifies when the strokes change: the Seed Editor, the forests fed by it, the views.
 *
 * Whenever the Seed Editor's strokes or classes reach the server (a painted stroke, undo, redo,
 * a script), this updates the Seed Editor and, when Live Update is on and at least two classes
 * have seeds, in two steps:
 * 1. the prediction overlay on the painted slice (pqSparseVRSliceOverlay): rendering the views
 *    that show the seeds or the overlay trains the forest and predicts that slice only;
 * 2. once control is back in the event loop (so the overlay is on screen first), every Forest
 *    Classifier whose Seeds input it is: its views render and it predicts the whole volume (a
 *    forest not shown anywhere appears as Probabilistic Volume in the classification view).
 * The forest keeps the quantised features, so only training and prediction run. With Live
 * Update off only the seeds are redrawn (and the overlay hidden); classifyNow() classifies on
 * demand. Each step reports where its time went, in parts that add up to its total.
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

  /// The moment a stroke ended, from which the next run's latency is measured.
  void strokeEnded();

  /// Seconds of the last run, from the stroke's end: to the overlay on screen (Overlay =
  /// Waiting + Seeds + Slice), then to the 3D view (Volume = Overlay + Forest).
  struct Timing
  {
    double Overlay = 0, Waiting = 0, Seeds = 0, Slice = 0, Volume = 0, Forest = 0;
    bool Classified = false;
  };
  Timing lastTiming() const;

public Q_SLOTS:
  /// Runs the classifiers now, whether Live Update is on or not.
  void classifyNow();

Q_SIGNALS:
  /// After each step of a run: a sentence for the user (timings, or what is missing).
  void finished(const QString& summary);

private:
  void schedule();
  void run(bool classify);
  void classifyVolume();
  void runPending();
  QString summary(bool volume) const;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
