// SPDX-License-Identifier: GPL-3.0-or-later
#include "HandOver.h"

#include <QCoreApplication>
#include <QEvent>
#include <QObject>

namespace oceanrl::ui {

std::recursive_mutex& handOverMutex() {
  static std::recursive_mutex mutex;
  return mutex;
}

void settleHandOvers() { std::lock_guard<std::recursive_mutex> lock(handOverMutex()); }

namespace {

class HandOverFilter : public QObject {
 public:
  using QObject::QObject;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    // A queued call's arguments were copied by the emitter under the lock: wait for it to
    // let go before the slot reads them.
    if (event->type() == QEvent::MetaCall) settleHandOvers();
    return QObject::eventFilter(watched, event);
  }
};

}  // namespace

void orderHandOvers() {
  static QCoreApplication* installedOn = nullptr;
  QCoreApplication* app = QCoreApplication::instance();
  if (!app || app == installedOn) return;
  app->installEventFilter(new HandOverFilter(app));
  installedOn = app;
}

}  // namespace oceanrl::ui
