/**
 * @class   pqSparseVRAbortBehavior
 * @brief   Makes the progress bar's abort button stop SparseVR's filters in the GUI.
 *
 * ParaView 5.11 has the button but never enables it, and nothing acts on its signal
 * (pqProgressManager::abort() has no receiver); besides, the GUI processes no events while a
 * filter runs, so a click would not even arrive. This behaviour, for SparseVR's sources and
 * filters in a built-in session (where the client holds the VTK algorithms):
 * - enables the button while one of them executes (its StartEvent to its EndEvent);
 * - while it reports progress, lets Qt deliver clicks to the abort button and to the objects
 *   pqProgressManager lists as non-blockable (and only to them: other input is swallowed,
 *   timers do not fire, so no render or second update can start in the middle of the
 *   pipeline), at most every 50 ms; the painting views are listed while the live update's 3D
 *   update runs, where pqSparseVRPaintTool holds a press and asks for the abort;
 * - on a click, sets the running algorithm's abort flag: it stops at its next checkpoint with an
 *   empty output and no error, and so do the filters downstream;
 * - keeps the flag set until the user asks for a new run, so that the rest of the aborted update
 *   (other output ports, the views' updates) stops at once too; the aborted filter is then
 *   marked modified, and Apply clears the flag and runs it again (the live update clears it for
 *   the classifiers it re-runs; a filter whose flag is cleared before control is back in the
 *   event loop, as after a stroke interrupted the 3D update, is running again and not marked).
 * Client-server sessions keep ParaView's behaviour (the algorithms live on the server).
 */

#ifndef pqSparseVRAbortBehavior_h
#define pqSparseVRAbortBehavior_h

#include <QObject>
#include <QString>

#include <memory>

class pqPipelineSource;
class pqServerManagerModelItem;
class vtkAlgorithm;
class vtkObject;

class pqSparseVRAbortBehavior : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqSparseVRAbortBehavior(QObject* parent = nullptr);
  ~pqSparseVRAbortBehavior() override;

  void startup();
  void shutdown();

  /// SparseVR's sources and filters (menu category SparseVR): they check the abort flag.
  static bool isSparseVRSource(pqPipelineSource* source);

  /// Clears a flag left by an abort (the panel calls it before re-running a classifier).
  static void clearAbort(pqPipelineSource* source);

  /// Its abort flag is set (an abort that nobody has cleared yet).
  static bool isAborted(pqPipelineSource* source);

  /// "<name> was aborted: press Apply to run it again." for `source` or the first of its
  /// upstream filters whose abort flag is still set; empty when none is.
  static QString abortedNotice(pqPipelineSource* source);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private Q_SLOTS:
  void watch(pqPipelineSource* source);
  void unwatch(pqPipelineSource* source);
  void abortRunning();
  void updateEnded();
  void modifiedStateChanged(pqServerManagerModelItem* item);

private:
  void started(vtkObject* algorithm);
  void progressed(vtkObject* algorithm);
  void ended(vtkObject* algorithm);
  /// The abort button, a non-blockable object of pqProgressManager, or inside one of them.
  bool isLetThrough(QObject* watched) const;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
