// SPDX-License-Identifier: GPL-3.0-or-later
// The widgets and layout of the Experiments panel: the study controls and the table of runs.
#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <thread>

#include "DataPaths.h"
#include "ExperimentsPanel.h"
#include "SettingEditors.h"

namespace oceanrl::ui {
namespace {

constexpr int kStatusLines = 3;  // the status line's fixed height, so nothing below moves

}  // namespace

void ExperimentsPanel::buildTable() {
  table_ = new QTableWidget(0, 8);
  table_->setHorizontalHeaderLabels({tr("Point"), tr("Value"), tr("Seed"), tr("Status"),
                                     tr("Episodes"), tr("Final mean steps"), tr("Greedy steps"),
                                     tr("Gap")});
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  // Fixed widths, set by sizeColumns when the table is filled: ResizeToContents measured
  // every cell of the table on each progress update, seconds of GUI time during a study.
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  // The point name takes the width that is left (elided, whole in its tooltip): every other
  // column is shown whole, even in a narrow window.
  table_->horizontalHeader()->setSectionResizeMode(kPoint, QHeaderView::Stretch);
  table_->horizontalHeader()->setStretchLastSection(false);
  table_->setTextElideMode(Qt::ElideMiddle);
  table_->horizontalHeaderItem(kFinalSteps)->setText(tr("Final steps"));
  table_->horizontalHeaderItem(kFinalSteps)
      ->setToolTip(tr("Final mean steps: the mean over the last 100 episodes"));
  table_->horizontalHeaderItem(kGreedySteps)->setText(tr("Greedy"));
  table_->horizontalHeaderItem(kGreedySteps)->setToolTip(tr("Steps of the greedy path"));
  table_->horizontalHeaderItem(kGap)->setToolTip(
      tr("Optimality gap: greedy steps / time-optimal steps (n/a when the greedy path misses the "
         "goal)"));
}

void ExperimentsPanel::sizeColumns() {
  const QFontMetrics fm(table_->font());
  QHeaderView* header = table_->horizontalHeader();
  auto width = [&](int column, const QStringList& widest) {
    int w = header->sectionSizeHint(column);
    for (const QString& t : widest)
      w = std::max(w, fm.horizontalAdvance(t) + 3 * fm.averageCharWidth());
    header->resizeSection(column, w);
  };
  // Value and seed are set once per plan: their texts; the others: their formats' widest.
  QStringList values, seeds;
  for (int r = 0; r < table_->rowCount(); ++r) {
    values << table_->item(r, kValue)->text();
    seeds << table_->item(r, kSeed)->text();
  }
  int episodes = 1;
  for (const RunView& v : runs_) episodes = std::max(episodes, v.episodesTotal);
  const QString nines = QString(QString::number(episodes).size(), QChar('9'));
  width(kValue, values);
  width(kSeed, seeds);
  width(kStatus, {tr("waiting"), tr("training"), tr("done"), tr("cancelled")});
  width(kEpisodes, {nines + " / " + nines});
  width(kFinalSteps, {"99999.9"});
  width(kGreedySteps, {"99999"});
  width(kGap, {"999.999", tr("n/a")});
}

QWidget* ExperimentsPanel::buildControls() {
  preset_ = new QComboBox;
  preset_->setToolTip(tr("A study bundled with oceanrl"));
  for (const QString& p : bundledPresets()) preset_->addItem(QFileInfo(p).completeBaseName(), p);
  open_ = new QPushButton(tr("Open study…"));
  open_->setToolTip(tr("A study JSON file (format: docs/EXPERIMENTS.md)"));
  studyLabel_ = new QLabel;
  studyLabel_->setWordWrap(true);
  folder_ = new QLineEdit;
  folder_->setToolTip(tr("The study folder: sweep.json, runs/, summary.csv, curves.csv, plots/"));
  browse_ = new QPushButton(tr("Browse…"));
  episodes_ = new QSpinBox;
  episodes_->setRange(0, 10000000);
  episodes_->setSpecialValueText(tr("as the study"));
  episodes_->setToolTip(tr("Episodes per run for every point (0 = as the study says)"));
  seeds_ = new QSpinBox;
  seeds_->setRange(0, 1000);
  seeds_->setSpecialValueText(tr("as the study"));
  seeds_->setToolTip(tr("Seeds 1..N for every point (0 = as the study says)"));
  threads_ = new QSpinBox;
  threads_->setRange(1, 256);
  threads_->setValue(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  threads_->setToolTip(tr("Runs trained at the same time"));
  // As in the training panel: the wheel changes a box only once it has focus.
  for (QWidget* w : {static_cast<QWidget*>(episodes_), static_cast<QWidget*>(seeds_),
                     static_cast<QWidget*>(threads_), static_cast<QWidget*>(preset_)})
    SettingEditor::guardWheel(w);
  overwrite_ = new QCheckBox(tr("Train finished runs again"));
  overwrite_->setToolTip(
      tr("Otherwise runs whose folders already hold results are kept and only the missing runs "
         "are trained"));
  run_ = new QPushButton(tr("Run study"));
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setEnabled(false);
  for (QPushButton* b : {run_, cancel_}) b->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1);
  progress_->setValue(0);
  status_ = new QLabel;
  status_->setWordWrap(true);
  status_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // A fixed height: a message that wraps never pushes the controls around.
  status_->setFixedHeight(kStatusLines * status_->fontMetrics().lineSpacing() + 4);
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);

  auto* form = new QFormLayout;
  auto* studyRow = new QHBoxLayout;
  studyRow->addWidget(preset_, 1);
  studyRow->addWidget(open_);
  form->addRow(tr("Study"), studyRow);
  form->addRow(QString(), studyLabel_);
  auto* folderRow = new QHBoxLayout;
  folderRow->addWidget(folder_, 1);
  folderRow->addWidget(browse_);
  form->addRow(tr("Output folder"), folderRow);
  // A row for each override, so a narrow panel does not clip the boxes.
  auto* overrides = new QGridLayout;
  overrides->addWidget(new QLabel(tr("Episodes")), 0, 0);
  overrides->addWidget(episodes_, 0, 1, 1, 3);
  overrides->addWidget(new QLabel(tr("Seeds")), 1, 0);
  overrides->addWidget(seeds_, 1, 1, 1, 3);
  overrides->addWidget(new QLabel(tr("Threads")), 2, 0);
  overrides->addWidget(threads_, 2, 1);
  overrides->setColumnStretch(1, 1);
  overrides->setColumnStretch(3, 2);
  // "as the study" whole in the seeds box.
  seeds_->setMinimumWidth(seeds_->sizeHint().width());
  form->addRow(tr("Overrides"), overrides);
  form->addRow(QString(), overwrite_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  buttons->addWidget(progress_, 1);
  form->addRow(buttons);
  form->addRow(status_);
  auto* left = new QWidget;
  auto* column = new QVBoxLayout(left);
  column->setContentsMargins(0, 0, 0, 0);
  column->addLayout(form);
  column->addStretch(1);  // the controls stay at the top
  left->setMinimumWidth(330);
  left->setMaximumWidth(380);
  return left;
}

}  // namespace oceanrl::ui
