// SPDX-License-Identifier: GPL-3.0-or-later
#include "LoadIndicator.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>

namespace oceanrl::ui {

LoadIndicator::LoadIndicator(QWidget* parent) : QWidget(parent) {
  setObjectName("loadIndicator");
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  label_ = new QLabel;
  bar_ = new QProgressBar;
  bar_->setRange(0, 0);  // busy: a file's read has no measurable progress
  bar_->setMaximumWidth(120);
  bar_->setMaximumHeight(16);
  bar_->setTextVisible(false);
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("cancelLoad");
  cancel_->setToolTip(tr("Stop loading this file and keep the field shown"));
  cancel_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
  label_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  setSizePolicy(QSizePolicy::Maximum, QSizePolicy::Fixed);
  row->addWidget(label_);
  row->addWidget(bar_);
  row->addWidget(cancel_);
  connect(cancel_, &QPushButton::clicked, this, &LoadIndicator::cancelRequested);
  timer_.setInterval(1000);
  connect(&timer_, &QTimer::timeout, this, &LoadIndicator::tick);
  hide();
}

void LoadIndicator::start(const QString& what, const QString& path) {
  what_ = tr("%1 %2…").arg(what, QFileInfo(path).fileName());
  label_->setToolTip(path);
  since_.start();
  timer_.start();
  tick();
  show();
}

void LoadIndicator::stop() {
  timer_.stop();
  hide();
}

QString LoadIndicator::text() const { return label_->text(); }

void LoadIndicator::tick() {
  const qint64 s = since_.isValid() ? since_.elapsed() / 1000 : 0;
  label_->setText(s < 1 ? what_ : tr("%1 %2 s").arg(what_).arg(s));
}

}  // namespace oceanrl::ui
