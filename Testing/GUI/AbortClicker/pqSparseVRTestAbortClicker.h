/**
 * @class   pqSparseVRTestAbortClicker
 * @brief   Test helper: clicks the abort button, through the X server, at a filter's progress.
 *
 * With SPARSEVR_TEST_CLICK_ABORT="<progress text>:<percent>" (e.g.
 * "HierarchicalCSCFeatures:33"), the first time the progress bar shows that text at that
 * percentage or more, it reports whether the abort button is enabled and has xdotool move the
 * mouse onto the button and click: a real X event, which reaches the button only if the GUI
 * processes events while the filter runs. It prints what it did on stdout for the test.
 *
 * Keys typed into a view (paraview.UndoKeyboardGUI): once the environment variable
 * SPARSEVR_TEST_KEYS_IN_VIEW is set (to xdotool key names, e.g. "ctrl+z"; a Python harness sets
 * it with os.environ, it is looked for every 100 ms), it clears it, activates the main window and
 * gives the active view the keyboard focus, as a click would, and has xdotool type those keys:
 * real X events, which go through Qt's shortcut map as a user's keys do. QtTesting's recorded
 * events are sent straight to a widget: they neither give the focus (Qt gives it for spontaneous
 * presses only) nor pass the shortcut map.
 *
 * A stroke while a filter runs (paraview.InterruptedVolumeUpdateGUI): once
 * SPARSEVR_TEST_STROKE_ON_PROGRESS is set to "<progress text>:<percent>:<source>:<x0>,<y0>,<x1>,<y1>"
 * (looked for at every progress, so that a harness sets it when the run it aims at is next), the
 * first time the progress bar shows that text at that percentage or more, it has xdotool press
 * the left button at (x0, y0) in the render view that shows <source>, move to (x1, y1) and
 * release: fractions of the view's width and height from its top left corner, as QtTesting's
 * recorded mouse events. Recorded events cannot do this: their playback waits for the filter.
 */

#ifndef pqSparseVRTestAbortClicker_h
#define pqSparseVRTestAbortClicker_h

#include <QObject>
#include <QString>

class pqSparseVRTestAbortClicker : public QObject
{
  Q_OBJECT

public:
  pqSparseVRTestAbortClicker(QObject* parent = nullptr);
  ~pqSparseVRTestAbortClicker() override = default;
  void startup();
  void shutdown() {}

private Q_SLOTS:
  void progress(const QString& message, int value);
  void typeInView();

private:
  /// The stroke of SPARSEVR_TEST_STROKE_ON_PROGRESS, when it is due.
  void strokeOnProgress(const QString& message, int value);

  QString Filter;
  bool Stroked = false;
  int Percent = 101;
  bool Clicked = false;
};

#endif
