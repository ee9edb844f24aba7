// SPDX-License-Identifier: GPL-3.0-or-later
#include "FieldLoader.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QFileInfo>
#include <QRegularExpression>
#include <QThread>
#include <exception>
#include <mutex>
#include <new>

#include "Errors.h"
#include "HandOver.h"
#include "WorkerThread.h"
#include "ocean/IsolatedRead.h"

namespace oceanrl::ui {
namespace {

std::mutex& hookMutex() {
  static std::mutex m;
  return m;
}

FieldLoadHook& hookSlot() {
  static FieldLoadHook hook;
  return hook;
}

std::atomic<int> gAbandoned{0};

QString tr(const char* text) { return QCoreApplication::translate("FieldLoader", text); }

QString cancelledText() { return tr("the load was cancelled"); }

// Reads the slice of `request` from `reader` and checks it has a grid.
std::shared_ptr<const FlowField> readSlice(const OceanReader& reader, bool surface, double depth,
                                           const QString& path) {
  SliceRequest slice;
  slice.surface = surface;
  slice.depthMetres = depth;
  auto field = std::make_shared<FlowField>(reader.read(slice));
  if (field->nx() < 2 || field->ny() < 2 || field->nt() < 1)
    throw DataError(QCoreApplication::translate("FieldLoader", "%1 has no usable grid")
                        .arg(path)
                        .toStdString());
  return field;
}

}  // namespace

void setFieldLoadHook(FieldLoadHook hook) {
  const std::lock_guard<std::mutex> lock(hookMutex());
  hookSlot() = std::move(hook);
}

bool hasLibraryText(const QString& text) {
  static const QRegularExpression library(
      QStringLiteral("NetCDF:|HDF5|HDF error|\\bH5[A-Z]\\w*|\\bnc_\\w+\\(|NcException|"
                     "\\bline:\\s*\\d+|\\.(c|cc|cpp|h|hpp)\\b.{0,4}line|NativeSlice|"
                     "basic_\\w+|std::|bad_alloc|what\\(\\)"));
  return library.match(text).hasMatch();
}

QString loadFailureText(const QString& path) {
  const QString name = QFileInfo(path).fileName();
  const QString damaged =
      tr("%1 cannot be read: the file is damaged, or it is not a NetCDF file of ocean "
         "currents (east and north velocities on a grid)")
          .arg(path);
  try {
    throw;
  } catch (const DataError& e) {
    const QString text = QString::fromStdString(e.what());
    // The file's own name may hold anything; only the rest is judged.
    QString rest = text;
    rest.remove(path).remove(name);
    return hasLibraryText(rest) ? damaged : text;
  } catch (const SettingsError& e) {
    const QString text = QString::fromStdString(e.what());
    return hasLibraryText(QString(text).remove(path).remove(name)) ? damaged : text;
  } catch (const std::bad_alloc&) {
    return tr("%1 cannot be read: it needs more memory than this machine has").arg(path);
  } catch (...) {
    return damaged;
  }
}

FieldLoadResult loadFieldNow(const FieldLoadRequest& request, const std::atomic<bool>& cancelled) {
  FieldLoadResult out;
  out.request = request;
  const QString absolute = QFileInfo(request.path).absoluteFilePath();
  // Cancel kills the reading process at once rather than leaving it to its time limit.
  const ReadCancellation stopOnCancel(cancelled);
  try {
    FieldLoadHook hook;
    {
      const std::lock_guard<std::mutex> lock(hookMutex());
      hook = hookSlot();
    }
    if (hook) hook(request, cancelled);
    if (cancelled) {
      out.error = cancelledText();
      return out;
    }
    const std::unique_ptr<OceanReader> reader = openOceanFile(request.path.toStdString());
    LoadedField f;
    f.path = absolute;
    f.info = reader->info();
    if (cancelled) {
      out.error = cancelledText();
      return out;
    }
    if (!request.surface && !f.info.depthInterpolation) {
      if (!request.newFile) {
        out.error =
            tr("%1 offers the surface only: %2")
                .arg(QFileInfo(absolute).fileName(), QString::fromStdString(f.info.depthNote));
        return out;
      }
    } else if (!request.surface) {
      f.surface = false;
      f.depthMetres = request.depthMetres;
    }
    try {
      f.field = readSlice(*reader, f.surface, f.depthMetres, absolute);
    } catch (const DataError&) {
      if (f.surface || !request.newFile) throw;
      // The saved depth of a file that changed since: its surface, and why.
      f.note = tr("%1 m could not be read (%2); showing the surface")
                   .arg(f.depthMetres)
                   .arg(loadFailureText(absolute));
      f.surface = true;
      f.depthMetres = 0.0;
      f.field = readSlice(*reader, true, 0.0, absolute);
    }
    out.loaded = std::move(f);
  } catch (...) {
    out.error = loadFailureText(absolute);
  }
  return out;
}

FieldLoadWorker::FieldLoadWorker(FieldLoadRequest request,
                                 std::shared_ptr<std::atomic<bool>> cancelled)
    : request_(std::move(request)), cancelled_(std::move(cancelled)) {
  orderHandOvers();
}

void FieldLoadWorker::run() {
  const FieldLoadResult result = loadFieldNow(request_, *cancelled_);
  handOver([&] { emit finished(result); });
}

FieldLoader::FieldLoader(QObject* parent) : QObject(parent) {
  static const int registered =
      (qRegisterMetaType<FieldLoadRequest>(), qRegisterMetaType<LoadedField>(),
       qRegisterMetaType<FieldLoadResult>());
  (void)registered;
}

FieldLoader::~FieldLoader() {
  current_.reset();
  for (const Running& r : running_) r.cancelled->store(true);
  // A load inside the netCDF library cannot be stopped; wait a little for it, then leave
  // it to end with the process (its thread holds only its own values).
  const QDeadlineTimer deadline(3000);
  for (const Running& r : running_) {
    if (!r.thread || r.thread->wait(deadline)) continue;
    r.thread->disconnect(this);
    ++gAbandoned;
  }
  settleHandOvers();
}

int FieldLoader::abandonedLoads() { return gAbandoned.load(); }

int FieldLoader::runningThreads() const {
  int n = 0;
  for (const Running& r : running_)
    if (r.thread && !r.thread->isFinished()) ++n;
  return n;
}

int FieldLoader::load(FieldLoadRequest request) {
  abandon(true);
  request.number = ++lastNumber_;
  auto flag = std::make_shared<std::atomic<bool>>(false);
  auto* worker = new FieldLoadWorker(request, flag);
  QThread* thread = moveToWorkerThread(worker, nullptr, "FieldLoader");
  connect(worker, &FieldLoadWorker::finished, this, &FieldLoader::onFinished);
  std::erase_if(running_, [](const Running& r) { return !r.thread; });
  running_.push_back({thread, flag});
  current_ = request;
  thread->start();
  return request.number;
}

bool FieldLoader::cancel() { return abandon(false); }

bool FieldLoader::abandon(bool replaced) {
  if (!current_) return false;
  const FieldLoadRequest request = *current_;
  current_.reset();
  if (!running_.empty()) running_.back().cancelled->store(true);
  emit cancelled(request, replaced);
  return true;
}

void FieldLoader::onFinished(const FieldLoadResult& result) {
  std::erase_if(running_, [](const Running& r) { return !r.thread; });
  if (!current_ || result.request.number != current_->number) return;  // cancelled or replaced
  current_.reset();
  if (result.loaded)
    emit loaded(result.request, *result.loaded);
  else
    emit failed(result.request, result.error);
}

}  // namespace oceanrl::ui
