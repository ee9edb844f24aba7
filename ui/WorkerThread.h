// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>
#include <QThread>

namespace oceanrl::ui {

// The app's one worker pattern (docs/ARCHITECTURE.md): `worker`, a parentless QObject with a
// run() slot and a finished signal, moves to a new QThread owned by `owner`. The thread's
// start runs the worker, the worker's finished quits the thread (a direct connection: quit()
// is thread-safe, and the GUI thread may be blocked in wait() while closing), and the
// thread's end deletes both. Connect the worker's reports, then start() the thread.
template <class Worker>
QThread* moveToWorkerThread(Worker* worker, QObject* owner, const QString& name) {
  auto* thread = new QThread(owner);
  thread->setObjectName(name);
  worker->moveToThread(thread);
  QObject::connect(thread, &QThread::started, worker, &Worker::run);
  QObject::connect(worker, &Worker::finished, thread, &QThread::quit, Qt::DirectConnection);
  QObject::connect(thread, &QThread::finished, worker, &QObject::deleteLater);
  QObject::connect(thread, &QThread::finished, thread, &QObject::deleteLater);
  return thread;
}

}  // namespace oceanrl::ui
