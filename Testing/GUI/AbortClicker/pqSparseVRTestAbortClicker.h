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
  QString Filter;
  int Percent = 101;
  bool Clicked = false;
};

#endif
