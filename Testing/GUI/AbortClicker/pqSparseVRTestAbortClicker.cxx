#include "pqSparseVRTestAbortClicker.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqProgressManager.h"
#include "pqProgressWidget.h"
#include "pqView.h"

#include <QApplication>
#include <QProcess>
#include <QStringList>
#include <QTimer>
#include <QToolButton>
#include <QWidget>

#include <cstdio>
#include <cstdlib>

pqSparseVRTestAbortClicker::pqSparseVRTestAbortClicker(QObject* parent)
  : QObject(parent)
{
}

void pqSparseVRTestAbortClicker::startup()
{
  auto poll = new QTimer(this);
  QObject::connect(poll, &QTimer::timeout, this, &pqSparseVRTestAbortClicker::typeInView);
  poll->start(100);
  const QString spec = QString::fromLocal8Bit(std::getenv("SPARSEVR_TEST_CLICK_ABORT"));
  const int colon = spec.lastIndexOf(':');
  if (colon <= 0)
  {
    return;
  }
  this->Filter = spec.left(colon);
  this->Percent = spec.mid(colon + 1).toInt();
  QObject::connect(pqApplicationCore::instance()->getProgressManager(), &pqProgressManager::progress, this,
    &pqSparseVRTestAbortClicker::progress);
}

void pqSparseVRTestAbortClicker::progress(const QString& message, int value)
{
  if (this->Clicked || !message.contains(this->Filter) || value < this->Percent)
  {
    return;
  }
  this->Clicked = true;
  QWidget* main = pqCoreUtilities::mainWidget();
  pqProgressWidget* widget = main ? main->findChild<pqProgressWidget*>() : nullptr;
  QToolButton* button = widget ? widget->abortButton() : nullptr;
  if (!button)
  {
    std::printf("SPARSEVR-TEST no abort button found\n");
    std::fflush(stdout);
    return;
  }
  const QPoint centre = button->mapToGlobal(button->rect().center());
  std::printf("SPARSEVR-TEST clicking abort at %s %d%% (button %s) at %d %d\n", qPrintable(message), value,
    button->isEnabled() ? "enabled" : "disabled", centre.x(), centre.y());
  std::fflush(stdout);
  QProcess::startDetached("xdotool",
    { "mousemove", "--sync", QString::number(centre.x()), QString::number(centre.y()), "click", "1" });
}

void pqSparseVRTestAbortClicker::typeInView()
{
  const QString keys = QString::fromLocal8Bit(std::getenv("SPARSEVR_TEST_KEYS_IN_VIEW"));
  if (keys.isEmpty())
  {
    return;
  }
  unsetenv("SPARSEVR_TEST_KEYS_IN_VIEW");
  pqView* view = pqActiveObjects::instance().activeView();
  QWidget* widget = view ? view->widget() : nullptr;
  if (!widget)
  {
    std::printf("SPARSEVR-TEST no active view to type %s in\n", qPrintable(keys));
    std::fflush(stdout);
    return;
  }
  // As a user's click would: the main window active (without a window manager nothing activates
  // it, and Qt looks for shortcuts, Edit > Undo's Ctrl+Z among them, only in the active window)
  // and the view's widget the keyboard focus. Then the keys, from the X server.
  widget->window()->activateWindow();
  widget->setFocus(Qt::MouseFocusReason);
  QProcess::startDetached("xdotool", { "sleep", "0.5", "key", "--clearmodifiers", keys });
  QTimer::singleShot(300, this, [keys]() {
    QWidget* active = QApplication::activeWindow();
    QWidget* focus = QApplication::focusWidget();
    std::printf("SPARSEVR-TEST typing %s: active window %s, focus %s\n", qPrintable(keys),
      active ? qPrintable(active->objectName()) : "none", focus ? focus->metaObject()->className() : "none");
    std::fflush(stdout);
  });
}
