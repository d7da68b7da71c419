#include "pqSparseVRTestAbortClicker.h"

#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqProgressManager.h"
#include "pqProgressWidget.h"

#include <QProcess>
#include <QStringList>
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
