// SPDX-License-Identifier: GPL-3.0-or-later
#include "DataToolBar.h"

#include <QComboBox>
#include <QLabel>
#include <QSlider>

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
  addWidget(time_);
  timeLabel_ = new QLabel;
  timeLabel_->setMinimumWidth(230);
  addWidget(timeLabel_);
  connect(time_, &QSlider::valueChanged, this, &DataToolBar::timeChosen);
  addSeparator();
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
      session.info().depthInterpolation
          ? tr("Depth of the slice")
          : tr("Surface only: %1").arg(QString::fromStdString(session.info().depthNote)));
  const int nt = session.field() ? session.field()->nt() : 1;
  {
    const QSignalBlocker block(time_);
    time_->setRange(0, nt - 1);
    time_->setValue(session.timeIndex());
  }
  time_->setEnabled(nt > 1);
  showTime(session);
}

void DataToolBar::setTimeIndex(int index) { time_->setValue(index); }

void DataToolBar::showTime(const FieldSession& session) {
  timeLabel_->setText(session.timeText(session.timeIndex()));
}

}  // namespace oceanrl::ui
