// SPDX-License-Identifier: GPL-3.0-or-later
// The training panel made from the settings schema: an editor for every setting but the
// data ones, values both ways, the schema's ranges, the wheel rule, presets.
#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QTest>
#include <QWheelEvent>
#include <limits>

#include "SettingEditors.h"
#include "TrainingPanel.h"
#include "io/ConfigJson.h"
#include "sim/Presets.h"
#include "sim/SettingsSchema.h"

namespace oceanrl {
// Test output names the setting, not its bytes.
void PrintTo(const SettingDescriptor& d, std::ostream* os) { *os << d.path(); }
}  // namespace oceanrl

namespace oceanrl::ui {
namespace {

std::vector<SettingDescriptor> panelSettings() {
  std::vector<SettingDescriptor> v;
  for (const SettingDescriptor& d : settingsSchema())
    if (d.group != SettingGroup::Data) v.push_back(d);
  return v;
}

template <typename W>
W* child(SettingEditor* e, const std::string& name = {}) {
  W* w = name.empty() ? e->findChild<W*>() : e->findChild<W*>(QString::fromStdString(name));
  EXPECT_NE(w, nullptr) << e->descriptor().path() << " has no " << name;
  return w;
}

// Changes the editor's widgets as a user would, to a value other than the one shown, and
// returns that value.
SettingValue editWidgets(SettingEditor* e) {
  const SettingDescriptor& d = e->descriptor();
  switch (d.type) {
    case SettingType::Int: {
      auto* b = child<QSpinBox>(e);
      b->setValue(b->value() < b->maximum() ? b->value() + 1 : b->value() - 1);
      return b->value();
    }
    case SettingType::Double: {
      auto* b = child<QDoubleSpinBox>(e);
      const double up = b->value() + b->singleStep();
      b->setValue(up <= b->maximum() ? up : b->value() - b->singleStep());
      return b->value();
    }
    case SettingType::OptionalDouble: {
      auto* on = child<QCheckBox>(e, d.path() + ".set");
      auto* b = child<QDoubleSpinBox>(e);
      on->setChecked(!on->isChecked());
      b->setValue(b->minimum() + b->singleStep());
      return on->isChecked() ? std::optional<double>(b->value()) : std::nullopt;
    }
    case SettingType::Bool: {
      auto* b = child<QCheckBox>(e);
      b->setChecked(!b->isChecked());
      return b->isChecked();
    }
    case SettingType::Enum: {
      auto* b = child<QComboBox>(e);
      b->setCurrentIndex((b->currentIndex() + 1) % b->count());
      return b->currentData().toInt();
    }
    case SettingType::LonLat: {
      auto* lon = child<QDoubleSpinBox>(e, d.path() + ".lon");
      auto* lat = child<QDoubleSpinBox>(e, d.path() + ".lat");
      lon->setValue(lon->value() + 0.5);
      lat->setValue(lat->value() - 0.25);
      return LonLat{lon->value(), lat->value()};
    }
    case SettingType::UInt64: {
      auto* s = child<SeedEdit>(e);
      s->setText(QStringLiteral("18446744073709551557"));
      return std::uint64_t{18446744073709551557ull};
    }
    case SettingType::String: {
      auto* t = child<QLineEdit>(e);
      t->setText(t->text() == QStringLiteral("none") ? QStringLiteral("gshhg:l")
                                                     : QStringLiteral("none"));
      return t->text().toStdString();
    }
    default:
      ADD_FAILURE() << "no test for the editor of " << d.path();
      return {};
  }
}

// What the editor's widgets show, read from the widgets.
SettingValue readWidgets(SettingEditor* e) {
  const SettingDescriptor& d = e->descriptor();
  switch (d.type) {
    case SettingType::Int:
      return child<QSpinBox>(e)->value();
    case SettingType::Double:
      return child<QDoubleSpinBox>(e)->value();
    case SettingType::OptionalDouble:
      return child<QCheckBox>(e, d.path() + ".set")->isChecked()
                 ? std::optional<double>(child<QDoubleSpinBox>(e)->value())
                 : std::nullopt;
    case SettingType::Bool:
      return child<QCheckBox>(e)->isChecked();
    case SettingType::Enum:
      return child<QComboBox>(e)->currentData().toInt();
    case SettingType::LonLat:
      return LonLat{child<QDoubleSpinBox>(e, d.path() + ".lon")->value(),
                    child<QDoubleSpinBox>(e, d.path() + ".lat")->value()};
    case SettingType::UInt64:
      return std::uint64_t(child<SeedEdit>(e)->text().toULongLong());
    case SettingType::String:
      return child<QLineEdit>(e)->text().toStdString();
    default:
      ADD_FAILURE() << "no test for the editor of " << d.path();
      return {};
  }
}

std::string shown(const SettingDescriptor& d, const SettingValue& v) {
  return formatSettingValue(d, v);
}

class PanelEditor : public ::testing::TestWithParam<SettingDescriptor> {};

TEST_P(PanelEditor, ValueTypedInTheWidgetIsInSettings) {
  const SettingDescriptor& d = GetParam();
  TrainingPanel panel;
  SettingEditor* e = panel.editor(d.path());
  ASSERT_NE(e, nullptr) << "no editor for " << d.path();
  const SettingValue typed = editWidgets(e);
  const RunSettings s = panel.settings();
  EXPECT_EQ(shown(d, d.get(s)), shown(d, typed));
  EXPECT_NE(shown(d, d.get(s)), shown(d, d.defaultValue())) << "the test typed the default";
  // Nothing else moved.
  RunSettings expected;
  d.set(expected, typed);
  for (const SettingDescriptor& other : settingsSchema())
    EXPECT_EQ(shown(other, other.get(s)), shown(other, other.get(expected))) << other.path();
}

TEST_P(PanelEditor, SetSettingsShowsTheValueInTheWidget) {
  const SettingDescriptor& d = GetParam();
  TrainingPanel typing;
  const SettingValue value = editWidgets(typing.editor(d.path()));
  RunSettings s;
  d.set(s, value);
  TrainingPanel panel;
  panel.setSettings(s);
  EXPECT_EQ(shown(d, readWidgets(panel.editor(d.path()))), shown(d, value));
  panel.setSettings(RunSettings{});
  EXPECT_EQ(shown(d, readWidgets(panel.editor(d.path()))), shown(d, d.defaultValue()));
}

INSTANTIATE_TEST_SUITE_P(EverySetting, PanelEditor, ::testing::ValuesIn(panelSettings()),
                         [](const ::testing::TestParamInfo<SettingDescriptor>& info) {
                           return std::string(info.param.section) + "_" + info.param.key;
                         });

// The time left follows the last seconds' rate, not the run's average: early episodes are
// long, so the average says minutes when seconds remain. Before a rate is measured, and
// once the run has ended, the panel says nothing rather than "0 episodes/s · – left".
TEST(Panel, TheTimeLeftFollowsTheRecentRateAndIdleSaysNothing) {
  TrainingPanel panel;
  panel.setProgress(0, 30000, 0.0, 0.0, 0);
  EXPECT_TRUE(panel.rateText().isEmpty()) << panel.rateText().toStdString();
  // 10,000 episodes in 100 s (100/s on average), then 2,000 per second for 3 s.
  panel.setProgress(10000, 30000, 100.0, 2e6, 100000);
  EXPECT_TRUE(panel.rateText().contains("100 episodes/s"));
  EXPECT_TRUE(panel.rateText().contains("3 min 20 s left")) << panel.rateText().toStdString();
  for (int k = 1; k <= 3; ++k)
    panel.setProgress(10000 + 2000 * k, 30000, (10000 + 2000 * k) / (100.0 + k), 2e6,
                      100000 + 1000 * k);
  // 14,000 left at 2,000/s: 7 s (the average of ~155/s would say 1 min 30 s).
  EXPECT_TRUE(panel.rateText().contains("2000 episodes/s")) << panel.rateText().toStdString();
  EXPECT_TRUE(panel.rateText().contains(" 7 s left")) << panel.rateText().toStdString();
  EXPECT_TRUE(panel.rateText().contains("2.00 M steps/s")) << panel.rateText().toStdString();
  panel.setRunState(TrainingPanel::RunState::Idle);
  EXPECT_TRUE(panel.rateText().isEmpty());
}

TEST(Panel, HasAnEditorForEverySettingButTheWindowsDataSettings) {
  TrainingPanel panel;
  for (const SettingDescriptor& d : settingsSchema()) {
    SettingEditor* e = panel.editor(d.path());
    if (d.group == SettingGroup::Data) {
      EXPECT_EQ(e, nullptr) << d.path() << " is the window's";
      continue;
    }
    ASSERT_NE(e, nullptr) << d.path();
    EXPECT_TRUE(e->toolTip().contains(QString::fromUtf8(d.help).mid(1))) << d.path();
  }
}

TEST(Panel, SpinBoxesHaveTheSchemasRanges) {
  TrainingPanel panel;
  EXPECT_EQ(panel.episodesBox()->minimum(), 1);
  EXPECT_EQ(panel.episodesBox()->maximum(), SettingsLimits::kMaxEpisodes);
  EXPECT_EQ(panel.maxStepsBox()->maximum(), SettingsLimits::kMaxSteps);
  auto* tiles = panel.editor("learner.tiles")->findChild<QSpinBox*>();
  EXPECT_EQ(tiles->maximum(), SettingsLimits::kMaxTiles);
  auto* fraction = panel.editor("mission.goal_radius_fraction")->findChild<QDoubleSpinBox*>();
  EXPECT_GT(fraction->minimum(), 0.0);  // (0, 1): both ends open
  EXPECT_LT(fraction->maximum(), 1.0);
  auto* turn = panel.editor("vehicle.turn_deg")->findChild<QDoubleSpinBox*>();
  EXPECT_EQ(turn->maximum(), 180.0);
  EXPECT_EQ(turn->suffix(), QStringLiteral("°"));
}

TEST(Panel, SeedKeepsAll64Bits) {
  TrainingPanel panel;
  panel.seedBox()->setValue(std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(panel.settings().learner.seed, std::numeric_limits<std::uint64_t>::max());
  RunSettings s;
  s.learner.seed = (std::uint64_t{1} << 63) + 5;
  panel.setSettings(s);
  EXPECT_EQ(panel.seedBox()->text(), QStringLiteral("9223372036854775813"));
  // Text that is no seed is refused by the box.
  panel.seedBox()->clear();
  QTest::keyClicks(panel.seedBox(), QStringLiteral("12x"));
  EXPECT_EQ(panel.seedBox()->text(), QStringLiteral("12"));
  QTest::keyClicks(panel.seedBox(), QStringLiteral("999999999999999999999"));
  EXPECT_LE(panel.seedBox()->text().size(), 20);
}

TEST(Panel, WheelOverAnUnfocusedBoxScrollsThePanelInstead) {
  TrainingPanel panel;
  panel.resize(420, 360);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  QScrollBar* bar = panel.findChild<QScrollArea*>()->verticalScrollBar();
  ASSERT_GT(bar->maximum(), 0) << "the settings do not scroll at this size";
  ASSERT_EQ(bar->value(), 0);
  QSpinBox* episodes = panel.episodesBox();
  auto* obstacle = panel.editor("environment.obstacle_rule")->findChild<QComboBox*>();
  const int before = episodes->value();
  const int rule = obstacle->currentIndex();
  for (QWidget* w : {static_cast<QWidget*>(episodes), static_cast<QWidget*>(obstacle)}) {
    ASSERT_FALSE(w->hasFocus());
    QWheelEvent wheel(QPointF(5, 5), w->mapToGlobal(QPointF(5, 5)), QPoint(), QPoint(0, -120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &wheel);
  }
  EXPECT_EQ(episodes->value(), before);
  EXPECT_EQ(obstacle->currentIndex(), rule);
  EXPECT_GT(bar->value(), 0) << "the wheel did not scroll the panel";
}

TEST(Panel, PresetSelectorAppliesBest) {
  TrainingPanel panel;
  MissionSettings m;
  m.start = {-118.5, 33.45};
  panel.setMission(m);
  QComboBox* box = panel.presetBox();
  ASSERT_GE(box->findText(QStringLiteral("Paper")), 0);
  const int best = box->findText(QStringLiteral("Best"));
  ASSERT_GE(best, 0);
  box->setCurrentIndex(best);
  emit box->activated(best);  // what a click on the item sends
  const RunSettings s = panel.settings();
  // Best's own values are checked in tests/core (Presets.*); here: the panel gives them all.
  RunSettings expected;
  ASSERT_TRUE(oceanrl::applyPreset("best", &expected));
  EXPECT_EQ(settingsToJson(s)["learner"], settingsToJson(expected)["learner"]);
  EXPECT_EQ(s.learner.tiles, 70);
  EXPECT_DOUBLE_EQ(s.mission.start.lat, 33.45);  // a preset keeps the mission
  EXPECT_TRUE(panel.editor("learner.alpha_final")
                  ->findChild<QCheckBox*>(QStringLiteral("learner.alpha_final.set"))
                  ->isChecked());
  panel.applyPreset(QStringLiteral("paper"));
  EXPECT_EQ(panel.settings().learner.episodes, 2000);
  EXPECT_FALSE(panel.settings().learner.alphaFinal.has_value());
}

TEST(Panel, PresetSelectorNamesThePresetTheSettingsAre) {
  QDir(TrainingPanel::presetFolder()).removeRecursively();
  TrainingPanel panel;
  QComboBox* box = panel.presetBox();
  EXPECT_EQ(box->currentData().toString(), QStringLiteral("paper"));  // the defaults
  RunSettings best;
  ASSERT_TRUE(oceanrl::applyPreset("best", &best));
  best.vehicle.vmax = 1.5;  // presets name learner settings only
  panel.setSettings(best);
  EXPECT_EQ(box->currentData().toString(), QStringLiteral("best"));
  // A learner value of no preset, typed into its box: "Custom".
  SettingEditor* alpha = panel.editor("learner.alpha");
  auto* alphaBox = alpha->findChild<QDoubleSpinBox*>();
  ASSERT_TRUE(alphaBox);
  alphaBox->setValue(0.33);
  emit alpha->edited();
  EXPECT_EQ(box->currentIndex(), -1);
  EXPECT_EQ(box->placeholderText(), QStringLiteral("Custom"));
  alphaBox->setValue(best.learner.alpha);
  emit alpha->edited();
  EXPECT_EQ(box->currentData().toString(), QStringLiteral("best"));
}

TEST(Panel, SavedPresetIsListedAndAppliesBack) {
  QDir(TrainingPanel::presetFolder()).removeRecursively();
  TrainingPanel panel;
  RunSettings s = panel.settings();
  s.learner.tiles = 17;
  s.learner.alphaFinal = 0.03;
  s.vehicle.vmax = 2.25;
  panel.setSettings(s);
  QString error;
  ASSERT_TRUE(panel.savePreset(QStringLiteral("coarse tiles"), &error)) << error.toStdString();
  EXPECT_TRUE(QFile::exists(QDir(TrainingPanel::presetFolder()).filePath("coarse tiles.json")));
  EXPECT_FALSE(panel.savePreset(QStringLiteral("Best"), &error));
  EXPECT_FALSE(panel.savePreset(QStringLiteral("../x"), &error));

  panel.applyPreset(QStringLiteral("paper"));
  MissionSettings m;
  m.goal = {-118.3, 33.3};
  panel.setMission(m);
  TrainingPanel fresh;  // lists the presets of the folder
  ASSERT_GE(fresh.presetBox()->findText(QStringLiteral("coarse tiles")), 0);
  for (TrainingPanel* p : {&panel, &fresh}) {
    p->setMission(m);
    p->applyPreset(QStringLiteral("coarse tiles"));
    const RunSettings r = p->settings();
    EXPECT_EQ(r.learner.tiles, 17);
    EXPECT_EQ(r.learner.alphaFinal, std::optional<double>(0.03));
    EXPECT_DOUBLE_EQ(r.vehicle.vmax, 2.25);
    EXPECT_DOUBLE_EQ(r.mission.goal.lon, -118.3);  // a preset holds no mission
  }
  QString failed;
  QObject::connect(&panel, &TrainingPanel::presetFailed, [&](const QString& t) { failed = t; });
  panel.applyPreset(QStringLiteral("no such preset"));
  EXPECT_TRUE(failed.contains(QStringLiteral("no such preset")));
  EXPECT_EQ(panel.settings().learner.tiles, 17);  // unchanged
  QDir(TrainingPanel::presetFolder()).removeRecursively();
}

TEST(Panel, SettingsAreDisabledWhileARunGoes) {
  TrainingPanel panel;
  panel.setRunState(TrainingPanel::RunState::Running);
  EXPECT_FALSE(panel.episodesBox()->isEnabled());
  EXPECT_FALSE(panel.presetBox()->isEnabled());
  EXPECT_FALSE(panel.editor("mission.start")->isEnabled());
  panel.setRunState(TrainingPanel::RunState::Idle);
  EXPECT_TRUE(panel.episodesBox()->isEnabled());
}

}  // namespace
}  // namespace oceanrl::ui
