/**
 * @class   pqSparseVRTestAbortClicker
 * @brief   Test helper: clicks the abort button, through the X server, at a filter's progress.
 *
 * With SPARSEVR_TEST_CLICK_ABORT="<progress text>:<percent>" (e.g.
 * "HierarchicalCSCFeatures:33"), the first time the progress bar shows that text at that
 * percentage or more, it reports whether the abort button is enabled and has xdotool move the
 * mouse onto the button and click: a real X event, which reaches the button only if the GUI
 * processes events while the filter runs. It prints what it did on stdout for the test.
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

private:
  QString Filter;
  int Percent = 101;
  bool Clicked = false;
};

#endif
