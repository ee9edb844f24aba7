// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QLineEdit>
#include <QWidget>
#include <cstdint>

#include "sim/SettingsSchema.h"

namespace oceanrl::ui {

// The editor of one setting, made from its descriptor: a spin box with the schema's range,
// unit and precision, a check box, a combo box of the names, two spin boxes for a point, a
// check box and a spin box for an optional number, a SeedEdit for a 64-bit seed. Its object
// name is the setting's path ("learner.alpha"); the tooltip is the help line, the valid
// range, the option and the config key. A spin box or combo box inside takes the wheel only
// once it has focus; without, the wheel scrolls the enclosing scroll area.
// Threading: GUI thread only.
class SettingEditor : public QWidget {
  Q_OBJECT

 public:
  static SettingEditor* create(const SettingDescriptor& d, QWidget* parent = nullptr);

  // The focus and wheel rule of the editors' controls, for another spin or combo box.
  static void guardWheel(QWidget* control);

  const SettingDescriptor& descriptor() const { return d_; }
  virtual SettingValue value() const = 0;
  virtual void setValue(const SettingValue& v) = 0;

 signals:
  void edited();  // the user finished changing the value (never for setValue)

 protected:
  SettingEditor(const SettingDescriptor& d, QWidget* parent);

 private:
  const SettingDescriptor& d_;
};

// A whole number from 0 to 2^64 - 1 (a seed), typed as text: no spin box holds 64 bits.
class SeedEdit : public QLineEdit {
  Q_OBJECT

 public:
  explicit SeedEdit(QWidget* parent = nullptr);
  std::uint64_t value() const { return value_; }
  void setValue(std::uint64_t v);

 private:
  std::uint64_t value_ = 0;
};

}  // namespace oceanrl::ui
