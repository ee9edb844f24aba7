// SPDX-License-Identifier: GPL-3.0-or-later
#include "PolicyActions.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QStandardPaths>
#include <QThread>
#include <exception>

#include "FieldSession.h"
#include "HandOver.h"
#include "TrainingWorker.h"
#include "ocean/IsolatedRead.h"
#include "sim/Environment.h"

namespace oceanrl::ui {
namespace {

// Throws SettingsError unless the policy's tiles cover this field as `s` tiles it.
void requireLayoutFits(const PolicyData& policy, const FlowField& field, const RunSettings& s,
                       const QString& path) {
  requireSameLayout(policy, makeTileCoder(field, s), field.projection(), kNumActions,
                    path.toStdString());
}

}  // namespace

PolicyActions::PolicyActions(const FieldSession* session, TrainingController* training,
                             QObject* parent)
    : QObject(parent), session_(session), training_(training) {}

QString PolicyActions::defaultPath() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation))
      .filePath("policy.nc");
}

void PolicyActions::addActions(QMenu* menu, QWidget* parent) {
  menu->addAction(tr("Save &policy…"), this, [this, parent] {
    const QString p = QFileDialog::getSaveFileName(parent, tr("Save policy"), defaultPath(),
                                                   tr("Policy files (*.nc)"));
    if (!p.isEmpty()) emit saveChosen(QFileInfo(p).suffix().isEmpty() ? p + ".nc" : p);
  });
  menu->addAction(tr("&Load policy…"), this, [this, parent] {
    const QString p = QFileDialog::getOpenFileName(parent, tr("Load policy"),
                                                   QFileInfo(defaultPath()).absolutePath(),
                                                   tr("Policy files (*.nc);;All files (*)"));
    if (!p.isEmpty()) emit loadChosen(p);
  });
  continue_ = menu->addAction(tr("Start from the loaded policy"));
  continue_->setCheckable(true);
  continue_->setEnabled(false);
  continue_->setToolTip(
      tr("Start training from the loaded policy's weights instead of a fresh learner"));
  connect(continue_, &QAction::toggled, this, [this] { emit continuesChanged(continues()); });
}

bool PolicyActions::continues() const { return policy_ && continue_ && continue_->isChecked(); }

QString PolicyActions::continuesText() const {
  if (!continues()) return QString();
  return tr("Start continues from the policy %1 (%2 episodes): it fixes the tiles, tilings, tile "
            "region, heading mode and turn angle.")
      .arg(QFileInfo(path_).fileName())
      .arg(policy_->episodesTrained);
}

void PolicyActions::setContinues(bool on) {
  if (continue_) continue_->setChecked(on);
}

bool PolicyActions::save(const QString& path, QString* error) {
  return training_->savePolicy(path, error);
}

PolicyActions::~PolicyActions() { cancelLoad(); }

void PolicyActions::cancelLoad() {
  if (!reading_) return;
  readCancelled_->store(true);  // kills the reading process (ocean/IsolatedRead)
  reading_->wait();
  settleHandOvers();
  delete reading_;
  reading_ = nullptr;
}

void PolicyActions::startLoad(const QString& path, LoadDone done) {
  cancelLoad();
  if (!session_->field()) return done(std::nullopt, tr("Open a current field first"));
  orderHandOvers();
  auto cancelled = std::make_shared<std::atomic<bool>>(false);
  readCancelled_ = cancelled;
  const std::uint64_t number = ++loadNumber_;
  const std::string file = path.toStdString();
  QThread* thread = QThread::create([this, file, path, cancelled, done, number] {
    auto policy = std::make_shared<PolicyData>();
    QString error;
    try {
      const ReadCancellation stopOnCancel(*cancelled);
      *policy = readPolicyFile(file);
    } catch (const std::exception& e) {
      // The reader's messages start with the file already.
      const std::string what = e.what();
      error = what.rfind(file, 0) == 0
                  ? QString::fromStdString(what)
                  : tr("%1: %2").arg(QFileInfo(path).fileName(), QString::fromStdString(what));
    }
    // Handed over under the lock the thread checkers see (ui/HandOver.h), even when
    // cancelled: what this thread touched is ordered before the GUI thread deletes it.
    if (cancelled->load()) return handOver([] {});
    // Back on the GUI thread; dropped if this object is gone (it waits for this thread).
    handOver([&] {
      QMetaObject::invokeMethod(
          this,
          [this, number, path, policy, error, done] {
            if (!reading_ || loadNumber_ != number) return;  // cancelled since
            reading_->wait();
            delete reading_;
            reading_ = nullptr;
            QString why = error;
            auto loaded = why.isEmpty() ? finishLoad(path, policy, &why) : std::nullopt;
            done(std::move(loaded), why);
          },
          Qt::QueuedConnection);
    });
  });
  thread->setObjectName("policy-read");
  reading_ = thread;
  thread->start();
}

std::optional<PolicyActions::Loaded> PolicyActions::finishLoad(const QString& path,
                                                               std::shared_ptr<PolicyData> policy,
                                                               QString* error) {
  const auto& field = session_->field();
  if (!field) {
    *error = tr("Open a current field first");
    return std::nullopt;
  }
  // Everything that can fail happens before any state changes.
  Loaded out;
  try {
    // The policy's own mission, vehicle and learner on the session's field, slice and hour.
    out.settings = policy->settings;
    const RunSettings data = session_->withData(out.settings);
    out.settings.data = data.data;
    for (const auto& [what, p] : {std::pair{"start", out.settings.mission.start},
                                  std::pair{"goal", out.settings.mission.goal}}) {
      const QString why = session_->pointProblem(p, out.settings.environment, what);
      if (!why.isEmpty())
        throw SettingsError(
            tr("the policy's %1 does not fit this field: %2").arg(what, why).toStdString());
    }
    out.replay = greedyRolloutOfPolicy(*policy, field, out.settings);
    out.overlay =
        TrainingWorker::sampleOverlay(greedyPolicyOf(*policy, out.settings, field->projection()),
                                      Environment(field, out.settings), policy->episodesTrained);
  } catch (const std::exception& e) {
    *error = tr("%1: %2").arg(QFileInfo(path).fileName(), QString::fromStdString(e.what()));
    return std::nullopt;
  }
  try {
    requireLayoutFits(*policy, *field, out.settings, path);
    out.layoutFits = true;
  } catch (const std::exception&) {
    out.layoutFits = false;
  }
  out.status = tr("Loaded %1 (%2 episodes on %3): greedy path %4 in %5 steps%6")
                   .arg(QFileInfo(path).fileName())
                   .arg(policy->episodesTrained)
                   .arg(QString::fromStdString(policy->sourceFile))
                   .arg(out.replay.reachedGoal ? tr("reaches the goal") : tr("misses the goal"))
                   .arg(out.replay.steps)
                   .arg(out.layoutFits ? tr("; Start continues training from it")
                                       : tr("; its tiles do not fit this field, so training "
                                            "starts fresh"));
  policy_ = policy;
  settings_ = policy->settings;
  path_ = QFileInfo(path).absoluteFilePath();
  if (continue_) {
    continue_->setEnabled(out.layoutFits);
    continue_->setChecked(out.layoutFits);
  }
  emit continuesChanged(continues());
  return out;
}

void PolicyActions::forget() {
  policy_.reset();
  settings_.reset();
  path_.clear();
  if (continue_) continue_->setEnabled(false);
  emit continuesChanged(false);
}

std::optional<TrainingRequest> PolicyActions::continueRequest(const RunSettings& shown,
                                                              QString* error) const {
  if (!policy_ || !session_->field()) return std::nullopt;
  try {
    requireLayoutFits(*policy_, *session_->field(), shown, path_);
  } catch (const std::exception& e) {
    *error = tr("%1\nChange the tile settings back, or untick File > Start from the loaded "
                "policy.")
                 .arg(QString::fromStdString(e.what()));
    return std::nullopt;
  }
  TrainingRequest r;
  r.field = session_->field();
  r.settings = shown;
  r.initialWeights = policy_->weights;
  r.episodeOffset = policy_->episodesTrained;
  return r;
}

}  // namespace oceanrl::ui
