// SPDX-License-Identifier: GPL-3.0-or-later
#include "SettingsStore.h"

#include <QFileInfo>
#include <QSettings>
#include <algorithm>
#include <cstdio>
#include <exception>

#include "Errors.h"
#include "TrainingPanel.h"
#include "io/ConfigJson.h"
#include "io/JsonText.h"
#include "sim/Presets.h"

namespace oceanrl::ui {
namespace {

using nlohmann::json;

constexpr const char* kRunKey = "run/settings";

// Where `shown` lost a value of `full` and `now` still holds the lost one, `full`'s value.
void restoreHidden(const json& full, const json& shown, json* now) {
  for (auto it = full.begin(); it != full.end(); ++it) {
    const auto s = shown.find(it.key());
    const auto n = now->find(it.key());
    if (s == shown.end() || n == now->end()) continue;
    if (it->is_object() && s->is_object() && n->is_object())
      restoreHidden(*it, *s, &*n);
    else if (*it != *s && *n == *s)
      *n = *it;
  }
}

}  // namespace

std::optional<RunSettings> SettingsStore::loadRun(QString* problem) {
  QSettings q;
  const QByteArray text = q.value(kRunKey).toByteArray();
  if (text.isEmpty()) return std::nullopt;
  // Through the one JSON reader (depth limit, no repeated keys): a damaged or hostile saved
  // value is dropped with a message, and the app starts as on a first start.
  const std::string name =
      "the saved settings (" + std::string(kRunKey) + " in " + q.fileName().toStdString() + ")";
  std::string why;
  try {
    return settingsFromJson(parseJsonText(std::string_view(text.constData(), text.size()), name));
  } catch (const SettingsError& e) {
    why = e.what();
    if (why.rfind(name, 0) != 0) why = name + ": " + why;
  } catch (const std::exception&) {
    why = name + " could not be read";
  }
  q.remove(kRunKey);
  const QString message = QString::fromStdString(why) + "; they were dropped";
  if (problem)
    *problem = message;
  else
    std::fprintf(stderr, "oceanrl: %s\n", message.toLocal8Bit().constData());
  return std::nullopt;
}

void SettingsStore::saveRun(const RunSettings& s) {
  QSettings().setValue(kRunKey, QByteArray::fromStdString(settingsToJson(s).dump()));
}

SettingsStore::WindowState SettingsStore::loadWindow() {
  QSettings q;
  WindowState w;
  w.geometry = q.value("window/geometry").toByteArray();
  w.dockState = q.value("window/state").toByteArray();
  w.recent = q.value("data/recent").toStringList();
  w.currents = q.value("view/currents", true).toBool();
  w.policy = q.value("view/policy", false).toBool();
  w.value = q.value("view/value", false).toBool();
  w.flow = std::clamp(q.value("view/flow", 0).toInt(), 0, 2);  // a hostile value: arrows
  return w;
}

void SettingsStore::saveWindow(const WindowState& w) {
  QSettings q;
  q.setValue("window/geometry", w.geometry);
  q.setValue("window/state", w.dockState);
  q.setValue("data/recent", w.recent);
  q.setValue("view/currents", w.currents);
  q.setValue("view/policy", w.policy);
  q.setValue("view/value", w.value);
  q.setValue("view/flow", w.flow);
}

QStringList SettingsStore::withRecent(QStringList recent, const QString& path) {
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > 8) recent.removeLast();
  return recent;
}

QString SettingsStore::fileToOpen(const std::optional<RunSettings>& saved, const QString& bundled) {
  const QString last = saved ? QString::fromStdString(saved->data.path) : QString();
  return QFileInfo(last).isFile() ? last : bundled;
}

RunSettings SettingsStore::firstStartSettings() {
  RunSettings s;
  applyPreset("best", &s);
  return s;
}

void SettingsStore::applyToPanel(TrainingPanel* panel, const RunSettings& full) {
  panel->setSettings(full);
  full_ = full;
  shown_ = panel->settings();
}

RunSettings SettingsStore::fromPanel(const TrainingPanel& panel) const {
  const RunSettings now = panel.settings();
  if (!full_) return now;
  const json full = settingsToJson(*full_), shown = settingsToJson(*shown_);
  json merged = settingsToJson(now);
  // Data and mission belong to the session, not the panel.
  for (const char* section : {"vehicle", "environment", "learner"})
    restoreHidden(full[section], shown[section], &merged[section]);
  return settingsFromJson(merged, now);
}

}  // namespace oceanrl::ui
