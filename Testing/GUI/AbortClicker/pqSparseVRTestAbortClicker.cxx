#include "pqSparseVRTestAbortClicker.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqDataRepresentation.h"
#include "pqPipelineSource.h"
#include "pqProgressManager.h"
#include "pqProgressWidget.h"
#include "pqRenderView.h"
#include "pqServerManagerModel.h"
#include "pqView.h"
#include "vtkLogger.h"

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
  QObject::connect(pqApplicationCore::instance()->getProgressManager(), &pqProgressManager::progress, this,
    &pqSparseVRTestAbortClicker::progress);
  QObject::connect(pqApplicationCore::instance()->getProgressManager(), &pqProgressManager::progress, this,
    &pqSparseVRTestAbortClicker::strokeOnProgress);
  const QString spec = QString::fromLocal8Bit(std::getenv("SPARSEVR_TEST_CLICK_ABORT"));
  const int colon = spec.lastIndexOf(':');
  if (colon <= 0)
  {
    return;
  }
  this->Filter = spec.left(colon);
  this->Percent = spec.mid(colon + 1).toInt();
}

void pqSparseVRTestAbortClicker::strokeOnProgress(const QString& message, int value)
{
  const QStringList spec = QString::fromLocal8Bit(std::getenv("SPARSEVR_TEST_STROKE_ON_PROGRESS")).split(':');
  if (this->Stroked || spec.size() != 4 || !message.contains(spec[0]) || value < spec[1].toInt())
  {
    return;
  }
  this->Stroked = true;
  const QStringList at = spec[3].split(',');
  pqPipelineSource* source = nullptr;
  for (pqPipelineSource* s : pqApplicationCore::instance()->getServerManagerModel()->findItems<pqPipelineSource*>())
  {
    source = s->getSMName() == spec[2] ? s : source;
  }
  QWidget* widget = nullptr;
  for (pqRenderView* view : pqApplicationCore::instance()->getServerManagerModel()->findItems<pqRenderView*>())
  {
    for (pqRepresentation* r : view->getRepresentations())
    {
      auto repr = qobject_cast<pqDataRepresentation*>(r);
      widget = !widget && repr && repr->isVisible() && repr->getInput() == source ? view->widget() : widget;
    }
  }
  if (!widget || at.size() != 4)
  {
    std::printf("SPARSEVR-TEST no render view shows %s to stroke in\n", qPrintable(spec[2]));
    std::fflush(stdout);
    return;
  }
  const auto point = [&](int i) {
    return widget->mapToGlobal(QPoint(static_cast<int>(at[i].toDouble() * widget->width()),
      static_cast<int>(at[i + 1].toDouble() * widget->height())));
  };
  const QPoint from = point(0), to = point(2);
  // in the log, whose time stamps the live update's lines share: the press is made from here
  vtkLogF(INFO, "SPARSEVR-TEST stroke at %s %d%% from %d %d to %d %d", qPrintable(message), value, from.x(), from.y(),
    to.x(), to.y());
  QProcess::startDetached("xdotool",
    { "mousemove", "--sync", QString::number(from.x()), QString::number(from.y()), "mousedown", "1", "mousemove",
      QString::number((from.x() + to.x()) / 2), QString::number((from.y() + to.y()) / 2), "mousemove",
      QString::number(to.x()), QString::number(to.y()), "mouseup", "1" });
}

void pqSparseVRTestAbortClicker::progress(const QString& message, int value)
{
  if (this->Clicked || this->Filter.isEmpty() || !message.contains(this->Filter) || value < this->Percent)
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
