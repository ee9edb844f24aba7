// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMetaType>
#include <QObject>
#include <QPointer>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "ocean/FlowField.h"
#include "ocean/OceanReader.h"

class QThread;

namespace oceanrl::ui {

// What the window asks to read: a file and the slice of it (surface or a depth), and the
// model hour to show once it is read (-1: keep the hour shown). `newFile`: it replaces the
// open file (File > Open, recent files, drops, start-up), else it is another slice of the
// open file (the depth box). Plain values.
struct FieldLoadRequest {
  int number = 0;  // FieldLoader::load() numbers its requests
  QString path;    // as the user gave it
  bool newFile = true;
  bool surface = true;
  double depthMetres = 0.0;
  int timeIndex = -1;
  bool startUp = false;  // the last state reopened at start-up
};

// A file read: what the reader says about it and the slice, shared read-only.
struct LoadedField {
  QString path;  // absolute
  DatasetInfo info;
  bool surface = true;
  double depthMetres = 0.0;
  std::shared_ptr<const FlowField> field;
  // A new file asked at a depth it cannot give is shown at the surface; this says why.
  QString note;
};

// How a load ended, by value: the field, or one message in the user's words.
struct FieldLoadResult {
  FieldLoadRequest request;
  std::optional<LoadedField> loaded;
  QString error;
};

// Reads `request` now, on the calling thread (a loader's worker thread): opens the file,
// reads the slice and checks it. Never throws: a failure is one message naming the file
// (no library text). `cancelled` is checked between the steps.
FieldLoadResult loadFieldNow(const FieldLoadRequest& request, const std::atomic<bool>& cancelled);

// The message a user sees for the failure being handled (call inside a catch block):
// the reader's own message (DataError, SettingsError) unless it carries a library's text
// ("NetCDF: HDF error", "ncVar.cpp line:1650", HDF5's), else words about the file.
QString loadFailureText(const QString& path);

// Whether `text` carries a library's wording rather than the program's.
bool hasLibraryText(const QString& text);

// For tests: run at the start of every load on the worker thread, before the file is
// opened; it may throw (a file refused), block until `cancelled` (a file that hangs) or
// return (the file is then read as usual). Set it while no load runs; empty = none.
using FieldLoadHook =
    std::function<void(const FieldLoadRequest& request, const std::atomic<bool>& cancelled)>;
void setFieldLoadHook(FieldLoadHook hook);

// One load on its own thread: run() reads and sends finished() with the result.
class FieldLoadWorker : public QObject {
  Q_OBJECT

 public:
  FieldLoadWorker(FieldLoadRequest request, std::shared_ptr<std::atomic<bool>> cancelled);

 public slots:
  void run();

 signals:
  void finished(const oceanrl::ui::FieldLoadResult& result);

 private:
  FieldLoadRequest request_;
  std::shared_ptr<std::atomic<bool>> cancelled_;
};

// Reads data files off the GUI thread, the newest request winning: load() starts a worker
// at once; a result that is no longer the newest request's (a newer load, or cancel()) is
// dropped. cancel() abandons the load in progress: its result never arrives, and the field
// shown stays. A worker blocked inside the netCDF library cannot be interrupted; it ends
// when the library returns, and its result is dropped.
//
// Threading: the app's one pattern (ui/WorkerThread.h), one parentless FieldLoadWorker per
// load, on a QThread; the result comes back by queued signal as a value (the FlowField is
// immutable and shared read-only). The destructor waits for running loads (at most a few
// seconds); a load that still has not returned is left to end with the process
// (abandonedLoads()).
class FieldLoader : public QObject {
  Q_OBJECT

 public:
  explicit FieldLoader(QObject* parent = nullptr);
  ~FieldLoader() override;

  // Starts reading `request` (its number is set and returned).
  int load(FieldLoadRequest request);
  // Abandons the load in progress (cancelled(request, false) is sent); false when none runs.
  // A new load() replaces the one in progress the same way (cancelled(request, true)).
  bool cancel();
  bool busy() const { return current_.has_value(); }
  // The load in progress.
  const std::optional<FieldLoadRequest>& current() const { return current_; }
  // Threads still running, cancelled or not.
  int runningThreads() const;
  // Loads this process left running at a loader's destruction (stuck in a library).
  static int abandonedLoads();

 signals:
  void loaded(const oceanrl::ui::FieldLoadRequest& request, const oceanrl::ui::LoadedField& field);
  void failed(const oceanrl::ui::FieldLoadRequest& request, const QString& error);
  void cancelled(const oceanrl::ui::FieldLoadRequest& request, bool replaced);

 private:
  void onFinished(const FieldLoadResult& result);
  bool abandon(bool replaced);

  struct Running {
    QPointer<QThread> thread;
    std::shared_ptr<std::atomic<bool>> cancelled;
  };
  std::vector<Running> running_;
  std::optional<FieldLoadRequest> current_;
  int lastNumber_ = 0;
};

}  // namespace oceanrl::ui

Q_DECLARE_METATYPE(oceanrl::ui::FieldLoadRequest)
Q_DECLARE_METATYPE(oceanrl::ui::LoadedField)
Q_DECLARE_METATYPE(oceanrl::ui::FieldLoadResult)
