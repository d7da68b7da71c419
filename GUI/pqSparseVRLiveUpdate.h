/**
 * @class   pqSparseVRLiveUpdate
 * @brief   Re-classifies when the strokes change: the Seed Editor, the forests fed by it, the views.
 *
 * Whenever the Seed Editor's strokes or classes reach the server (a painted stroke, undo, redo,
 * a script), this updates the Seed Editor and, when Live Update is on and at least two classes
 * have seeds, every Forest Classifier whose Seeds input it is (the forest keeps the quantised
 * features, so only training and prediction run; the features are not recomputed), shows a
 * forest not shown anywhere as Probabilistic Volume in the classification view, and renders
 * the views that show the seeds or a forest. With Live Update off only the seeds are redrawn;
 * classifyNow() runs the classifiers on demand. Each run reports where its time went.
 */

#ifndef pqSparseVRLiveUpdate_h
#define pqSparseVRLiveUpdate_h

#include <QObject>
#include <QString>

#include <memory>

class pqPipelineSource;
class pqRenderView;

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

  void setEnabled(bool enabled);
  bool isEnabled() const;

  /// The moment a stroke ended, from which the next run's latency is measured.
  void strokeEnded();

  /// Seconds of the last run: total from the stroke's end, and its parts.
  struct Timing
  {
    double Total = 0, Seeds = 0, Forest = 0, Train = 0, Predict = 0, Render = 0;
    bool Classified = false;
  };
  Timing lastTiming() const;

public Q_SLOTS:
  /// Runs the classifiers now, whether Live Update is on or not.
  void classifyNow();

Q_SIGNALS:
  /// After each run: a sentence for the user (seeds per class, timings, or what is missing).
  void finished(const QString& summary);

private:
  void schedule();
  void run(bool classify);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
