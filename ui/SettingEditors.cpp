// SPDX-License-Identifier: GPL-3.0-or-later
#include "SettingEditors.h"

#include <QAbstractScrollArea>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QScrollBar>
#include <QSpinBox>
#include <QToolButton>
#include <QValidator>
#include <QWheelEvent>
#include <climits>
#include <cmath>

namespace oceanrl::ui {
namespace {

using T = SettingType;

// Unbounded sides of a double get this limit in a spin box.
constexpr double kUnboundedDouble = 1e9;

QString text(const char* s) { return QString::fromUtf8(s); }
QString text(const std::string& s) { return QString::fromStdString(s); }

QString suffix(const SettingDescriptor& d) {
  const std::string unit = d.unit;
  if (unit.empty()) return {};
  if (unit == "degrees") return QStringLiteral("°");
  return QStringLiteral(" ") + text(unit);
}

QString tooltip(const SettingDescriptor& d) {
  QString tip = text(d.help);
  if (!tip.isEmpty()) tip[0] = tip[0].toUpper();
  const std::string range = describeRange(d);
  if (!range.empty()) tip += QStringLiteral("\nValid: %1").arg(text(range));
  if (!d.flag.empty()) tip += QStringLiteral("\nCommand line: --%1").arg(text(d.flag));
  return tip + QStringLiteral("\nconfig.json: %1").arg(text(d.path()));
}

// The wheel changes a control only while it has focus; otherwise it scrolls the scroll
// area around it, so scrolling down a long panel never edits the box under the pointer.
class WheelGuard : public QObject {
 public:
  using QObject::QObject;
  bool eventFilter(QObject* watched, QEvent* event) override {
    auto* w = qobject_cast<QWidget*>(watched);
    if (event->type() != QEvent::Wheel || !w || w->hasFocus()) return false;
    for (QWidget* p = w->parentWidget(); p; p = p->parentWidget())
      if (auto* area = qobject_cast<QAbstractScrollArea*>(p)) {
        QCoreApplication::sendEvent(area->verticalScrollBar(), event);
        break;
      }
    return true;
  }
};

QDoubleSpinBox* doubleBox(const SettingDescriptor& d, const SettingRange& r) {
  auto* b = new QDoubleSpinBox;
  const double tick = std::pow(10.0, -d.decimals);
  b->setDecimals(d.decimals);
  b->setRange(r.hasMin() ? r.min + (r.minOpen ? tick : 0.0) : -kUnboundedDouble,
              r.hasMax() ? r.max - (r.maxOpen ? tick : 0.0) : kUnboundedDouble);
  b->setSingleStep(d.step);
  b->setSuffix(suffix(d));
  b->setKeyboardTracking(false);
  b->setAlignment(Qt::AlignRight);
  return b;
}

QSpinBox* intBox(const SettingDescriptor& d) {
  auto* b = new QSpinBox;
  const SettingRange& r = d.range;
  b->setRange(r.hasMin() ? int(r.min) + (r.minOpen ? 1 : 0) : INT_MIN,
              r.hasMax() ? int(r.max) - (r.maxOpen ? 1 : 0) : INT_MAX);
  b->setSuffix(suffix(d));
  b->setKeyboardTracking(false);
  b->setGroupSeparatorShown(true);
  b->setAlignment(Qt::AlignRight);
  return b;
}

QHBoxLayout* row(QWidget* w) {
  auto* l = new QHBoxLayout(w);
  l->setContentsMargins(0, 0, 0, 0);
  return l;
}

// One spin box: QSpinBox for an int, QDoubleSpinBox for a double.
template <typename Box, typename V>
class SpinEditor : public SettingEditor {
 public:
  SpinEditor(const SettingDescriptor& d, QWidget* parent, Box* box)
      : SettingEditor(d, parent), box_(box) {
    row(this)->addWidget(box_);
    guardWheel(box_);
    connect(box_, &QAbstractSpinBox::editingFinished, this, &SettingEditor::edited);
  }
  SettingValue value() const override { return V(box_->value()); }
  void setValue(const SettingValue& v) override { box_->setValue(std::get<V>(v)); }

 private:
  Box* box_;
};

// A check box "on" and the value: off is "not set" (no annealing).
class OptionalDoubleEditor : public SettingEditor {
 public:
  OptionalDoubleEditor(const SettingDescriptor& d, QWidget* parent) : SettingEditor(d, parent) {
    on_ = new QCheckBox;
    on_->setObjectName(text(d.path() + ".set"));
    on_->setToolTip(tr("Off: not set (%1)").arg(text(d.note)));
    box_ = doubleBox(d, d.range);
    auto* l = row(this);
    l->addWidget(on_);
    l->addWidget(box_, 1);
    guardWheel(box_);
    connect(on_, &QCheckBox::toggled, box_, &QWidget::setEnabled);
    connect(on_, &QCheckBox::clicked, this, &SettingEditor::edited);
    connect(box_, &QDoubleSpinBox::editingFinished, this, &SettingEditor::edited);
  }
  SettingValue value() const override {
    return on_->isChecked() ? std::optional<double>(box_->value()) : std::nullopt;
  }
  void setValue(const SettingValue& v) override {
    const auto& o = std::get<std::optional<double>>(v);
    on_->setChecked(o.has_value());
    box_->setEnabled(o.has_value());
    if (o) box_->setValue(*o);
  }

 private:
  QCheckBox* on_;
  QDoubleSpinBox* box_;
};

class BoolEditor : public SettingEditor {
 public:
  BoolEditor(const SettingDescriptor& d, QWidget* parent) : SettingEditor(d, parent) {
    box_ = new QCheckBox(text(d.title));
    row(this)->addWidget(box_);
    connect(box_, &QCheckBox::clicked, this, &SettingEditor::edited);
  }
  SettingValue value() const override { return box_->isChecked(); }
  void setValue(const SettingValue& v) override { box_->setChecked(std::get<bool>(v)); }

 private:
  QCheckBox* box_;
};

class EnumEditor : public SettingEditor {
 public:
  EnumEditor(const SettingDescriptor& d, QWidget* parent) : SettingEditor(d, parent) {
    box_ = new QComboBox;
    for (size_t i = 0; i < d.names.size(); ++i)
      box_->addItem(text(i < d.labels.size() ? d.labels[i] : d.names[i]), int(i));
    row(this)->addWidget(box_);
    guardWheel(box_);
    connect(box_, &QComboBox::activated, this, &SettingEditor::edited);
  }
  SettingValue value() const override { return box_->currentData().toInt(); }
  void setValue(const SettingValue& v) override {
    box_->setCurrentIndex(box_->findData(std::get<int>(v)));
  }

 private:
  QComboBox* box_;
};

class LonLatEditor : public SettingEditor {
 public:
  LonLatEditor(const SettingDescriptor& d, QWidget* parent) : SettingEditor(d, parent) {
    SettingDescriptor deg = d;
    deg.decimals = 4;
    deg.step = 0.01;
    deg.unit = "degrees";
    lon_ = doubleBox(deg, kLongitudeRange);
    lat_ = doubleBox(deg, kLatitudeRange);
    lon_->setObjectName(text(d.path() + ".lon"));
    lat_->setObjectName(text(d.path() + ".lat"));
    auto* l = row(this);
    for (QDoubleSpinBox* b : {lon_, lat_}) {
      l->addWidget(b);
      guardWheel(b);
      connect(b, &QDoubleSpinBox::editingFinished, this, &SettingEditor::edited);
    }
  }
  SettingValue value() const override { return LonLat{lon_->value(), lat_->value()}; }
  void setValue(const SettingValue& v) override {
    lon_->setValue(std::get<LonLat>(v).lon);
    lat_->setValue(std::get<LonLat>(v).lat);
  }

 private:
  QDoubleSpinBox* lon_;
  QDoubleSpinBox* lat_;
};

class SeedEditor : public SettingEditor {
 public:
  SeedEditor(const SettingDescriptor& d, QWidget* parent) : SettingEditor(d, parent) {
    edit_ = new SeedEdit;
    row(this)->addWidget(edit_);
    connect(edit_, &QLineEdit::editingFinished, this, &SettingEditor::edited);
  }
  SettingValue value() const override { return edit_->value(); }
  void setValue(const SettingValue& v) override { edit_->setValue(std::get<std::uint64_t>(v)); }

 private:
  SeedEdit* edit_;
};

// Text; with the usual values in an editable list, or with a file dialog ("…") beside it.
class StringEditor : public SettingEditor {
 public:
  StringEditor(const SettingDescriptor& d, QWidget* parent) : SettingEditor(d, parent) {
    QHBoxLayout* l = row(this);
    if (!d.choices.empty()) {
      combo_ = new QComboBox;
      combo_->setEditable(true);
      combo_->setInsertPolicy(QComboBox::NoInsert);
      for (const std::string& c : d.choices) combo_->addItem(text(c));
      l->addWidget(combo_);
      guardWheel(combo_);
      connect(combo_, &QComboBox::activated, this, &SettingEditor::edited);
      edit_ = combo_->lineEdit();
    } else {
      edit_ = new QLineEdit;
      l->addWidget(edit_);
    }
    edit_->setObjectName(text(d.path()));
    connect(edit_, &QLineEdit::editingFinished, this, &SettingEditor::edited);
    if (d.files) {
      auto* pick = new QToolButton;
      pick->setText(QStringLiteral("…"));
      pick->setObjectName(text(d.path() + ".pick"));
      pick->setToolTip(d.severalFiles ? tr("Choose the files") : tr("Choose the file"));
      l->addWidget(pick);
      connect(pick, &QToolButton::clicked, this,
              [this, filter = text(d.files), several = d.severalFiles] {
                const QString dir = QFileInfo(edit_->text().section(',', 0, 0)).absolutePath();
                QString chosen;
                if (several)
                  chosen = QFileDialog::getOpenFileNames(this, QString(), dir, filter).join(',');
                else
                  chosen = QFileDialog::getOpenFileName(this, QString(), dir, filter);
                if (chosen.isEmpty()) return;  // cancelled: unchanged
                edit_->setText(chosen);
                emit edited();
              });
    }
  }
  SettingValue value() const override { return edit_->text().toStdString(); }
  void setValue(const SettingValue& v) override {
    edit_->setText(QString::fromStdString(std::get<std::string>(v)));
  }

 private:
  QComboBox* combo_ = nullptr;
  QLineEdit* edit_ = nullptr;
};

// First and last model time, or "all" when off.
class IntRangeEditor : public SettingEditor {
 public:
  IntRangeEditor(const SettingDescriptor& d, QWidget* parent) : SettingEditor(d, parent) {
    on_ = new QCheckBox;
    on_->setObjectName(text(d.path() + ".set"));
    first_ = intBox(d);
    last_ = intBox(d);
    first_->setMinimum(0);
    last_->setMinimum(0);
    auto* l = row(this);
    l->addWidget(on_);
    for (QSpinBox* b : {first_, last_}) {
      l->addWidget(b, 1);
      guardWheel(b);
      connect(on_, &QCheckBox::toggled, b, &QWidget::setEnabled);
      connect(b, &QSpinBox::editingFinished, this, &SettingEditor::edited);
    }
    connect(on_, &QCheckBox::clicked, this, &SettingEditor::edited);
  }
  SettingValue value() const override {
    if (!on_->isChecked()) return std::pair<int, int>{-1, -1};
    return std::pair<int, int>{first_->value(), std::max(first_->value(), last_->value())};
  }
  void setValue(const SettingValue& v) override {
    const auto [first, last] = std::get<std::pair<int, int>>(v);
    on_->setChecked(first >= 0);
    first_->setEnabled(first >= 0);
    last_->setEnabled(first >= 0);
    if (first >= 0) first_->setValue(first), last_->setValue(last);
  }

 private:
  QCheckBox* on_;
  QSpinBox* first_;
  QSpinBox* last_;
};

// Digits only, at most 2^64 - 1.
class Uint64Validator : public QValidator {
 public:
  using QValidator::QValidator;
  State validate(QString& input, int&) const override {
    if (input.isEmpty()) return Intermediate;
    for (const QChar c : input)
      if (!c.isDigit()) return Invalid;
    bool ok = false;
    input.toULongLong(&ok);
    return ok ? Acceptable : Invalid;
  }
};

}  // namespace

SettingEditor::SettingEditor(const SettingDescriptor& d, QWidget* parent) : QWidget(parent), d_(d) {
  setObjectName(text(d.path()));
  setToolTip(tooltip(d));
}

void SettingEditor::guardWheel(QWidget* control) {
  control->setFocusPolicy(Qt::StrongFocus);
  control->installEventFilter(new WheelGuard(control));
}

SettingEditor* SettingEditor::create(const SettingDescriptor& d, QWidget* parent) {
  switch (d.type) {
    case T::Int:
      return new SpinEditor<QSpinBox, int>(d, parent, intBox(d));
    case T::UInt64:
      return new SeedEditor(d, parent);
    case T::Double:
      return new SpinEditor<QDoubleSpinBox, double>(d, parent, doubleBox(d, d.range));
    case T::OptionalDouble:
      return new OptionalDoubleEditor(d, parent);
    case T::Bool:
      return new BoolEditor(d, parent);
    case T::Enum:
      return new EnumEditor(d, parent);
    case T::LonLat:
      return new LonLatEditor(d, parent);
    case T::IntRange:
      return new IntRangeEditor(d, parent);
    case T::String:
      return new StringEditor(d, parent);
  }
  return nullptr;
}

SeedEdit::SeedEdit(QWidget* parent) : QLineEdit(parent) {
  setValidator(new Uint64Validator(this));
  setAlignment(Qt::AlignRight);
  setValue(0);
  connect(this, &QLineEdit::textChanged, this, [this](const QString& t) {
    bool ok = false;
    const qulonglong v = t.toULongLong(&ok);
    if (ok) value_ = v;
  });
  // An emptied box shows the value it still holds.
  connect(this, &QLineEdit::editingFinished, this, [this] { setValue(value_); });
}

void SeedEdit::setValue(std::uint64_t v) {
  value_ = v;
  setText(QString::number(qulonglong(v)));
}

}  // namespace oceanrl::ui
