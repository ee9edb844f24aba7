// SPDX-License-Identifier: GPL-3.0-or-later
#include "DataToolBar.h"

#include <QComboBox>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <cmath>

#include "FieldSession.h"

namespace oceanrl::ui {

DataToolBar::DataToolBar(QWidget* parent) : QToolBar(tr("Data"), parent) {
  setObjectName("dataToolBar");
  setMovable(false);
  addWidget(new QLabel(tr(" Depth ")));
  depth_ = new QComboBox;
  depth_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  addWidget(depth_);
  connect(depth_, qOverload<int>(&QComboBox::activated), this, [this](int) {
    const double d = depth_->currentData().toDouble();
    emit depthChosen(d < 0, d < 0 ? 0.0 : d);
  });
  addSeparator();
  addWidget(new QLabel(tr(" Time ")));
  time_ = new QSlider(Qt::Horizontal);
  time_->setMinimumWidth(260);
  time_->setToolTip(tr("Model hour shown and used as the start hour of training"));
  play_ = new QToolButton;
  play_->setCheckable(true);
  play_->setToolTip(tr("Play the model hours (stops when you pick an hour)"));
  addWidget(play_);
  addWidget(time_);
  timeLabel_ = new QLabel;
  timeLabel_->setMinimumWidth(230);
  addWidget(timeLabel_);
  connect(time_, &QSlider::valueChanged, this, &DataToolBar::timeChosen);
  playTimer_ = new QTimer(this);
  playTimer_->setInterval(500);
  connect(playTimer_, &QTimer::timeout, this, &DataToolBar::stepHour);
  connect(play_, &QToolButton::toggled, this, [this](bool on) {
    showPlayButton(on);
    if (on == playTimer_->isActive()) return;
    on ? playTimer_->start() : playTimer_->stop();
    emit playingChanged(on);
  });
  play_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  showPlayButton(false);
  // The user's touch of the hour selector stops the play control.
  connect(time_, &QSlider::sliderPressed, this, [this] { setPlaying(false); });
  connect(time_, &QSlider::actionTriggered, this, [this] { setPlaying(false); });
  replay_ = new QToolButton;
  replay_->setText(tr("Replay"));
  replay_->setToolTip(
      tr("Drive the greedy path again; in a time-varying run the hour follows the vehicle's "
         "clock"));
  replay_->setEnabled(false);
  connect(replay_, &QToolButton::clicked, this, &DataToolBar::replayRequested);
  paceBar_ = new QToolBar(tr("Training pace"), parent);
  paceBar_->setObjectName("paceToolBar");
  paceBar_->setMovable(false);
  paceBar_->addWidget(new QLabel(tr(" Pace ")));
  pace_ = new QComboBox;
  pace_->addItems({tr("Full speed"), tr("Watch")});
  pace_->setToolTip(tr("Watch: episodes drawn one by one, the vehicle moving along its path"));
  paceBar_->addWidget(pace_);
  watchRate_ = new QSpinBox;
  watchRate_->setRange(1, 30);
  watchRate_->setValue(3);
  watchRate_->setSuffix(tr(" episodes/s"));
  watchRate_->setEnabled(false);
  paceBar_->addWidget(watchRate_);
  paceBar_->addSeparator();
  paceBar_->addWidget(replay_);
  auto paceChanged = [this] {
    watchRate_->setEnabled(pace_->currentIndex() == 1);
    emit paceChosen(pace());
  };
  connect(pace_, qOverload<int>(&QComboBox::currentIndexChanged), this, paceChanged);
  connect(watchRate_, qOverload<int>(&QSpinBox::valueChanged), this, paceChanged);
}

void DataToolBar::showPlayButton(bool playing) {
  play_->setText(playing ? tr("Pause") : tr("Play"));
  play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

bool DataToolBar::isPlaying() const { return playTimer_->isActive(); }

void DataToolBar::setPlaying(bool on) { play_->setChecked(on && time_->isEnabled()); }

void DataToolBar::setPlayIntervalMs(int ms) { playTimer_->setInterval(ms); }

void DataToolBar::stepHour() {
  time_->setValue(time_->value() >= time_->maximum() ? time_->minimum() : time_->value() + 1);
}

int DataToolBar::pace() const { return pace_->currentIndex() == 1 ? watchRate_->value() : 0; }

void DataToolBar::setPace(int episodesPerSecond) {
  if (episodesPerSecond > 0) watchRate_->setValue(episodesPerSecond);
  pace_->setCurrentIndex(episodesPerSecond > 0 ? 1 : 0);
}

void DataToolBar::showHour(const FieldSession& session, int t) {
  const QSignalBlocker block(time_);
  time_->setValue(t);
  timeLabel_->setText(session.timeText(t));
}

void DataToolBar::showSession(const FieldSession& session) {
  {
    const QSignalBlocker block(depth_);
    depth_->clear();
    depth_->addItem(tr("Surface"), -1.0);
    for (double d : session.depthChoices()) depth_->addItem(tr("%1 m").arg(d, 0, 'g', 5), d);
    for (int k = 1; k < depth_->count(); ++k)
      if (!session.surface() && depth_->itemData(k).toDouble() == session.depthMetres())
        depth_->setCurrentIndex(k);
  }
  depth_->setEnabled(depth_->count() > 1);
  depth_->setToolTip(
      !session.info().depthInterpolation
          ? tr("Surface only: %1").arg(QString::fromStdString(session.info().depthNote))
      : std::isfinite(session.info().deepestMetres)
          ? tr("Depth of the slice: the file has data down to %1 m")
                .arg(session.info().deepestMetres, 0, 'f', 1)
          : tr("Depth of the slice"));
  const int nt = session.field() ? session.field()->nt() : 1;
  {
    const QSignalBlocker block(time_);
    time_->setRange(0, nt - 1);
    time_->setValue(session.timeIndex());
  }
  time_->setEnabled(nt > 1);
  play_->setEnabled(nt > 1);
  if (nt <= 1) setPlaying(false);
  showTime(session);
}

void DataToolBar::setTimeIndex(int index) {
  setPlaying(false);
  time_->setValue(index);
}

void DataToolBar::showTime(const FieldSession& session) {
  timeLabel_->setText(session.timeText(session.timeIndex()));
}

QString DataToolBar::timeLabelText() const { return timeLabel_->text(); }

}  // namespace oceanrl::ui
