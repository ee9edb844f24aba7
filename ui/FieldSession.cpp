// SPDX-License-Identifier: GPL-3.0-or-later
#include "FieldSession.h"

#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <exception>

#include "ocean/CfTime.h"
#include "sim/Environment.h"
#include "sim/ObstacleReport.h"

namespace oceanrl::ui {

QString lonLatText(LonLat p) {
  return QStringLiteral("%1°, %2°").arg(p.lon, 0, 'f', 4).arg(p.lat, 0, 'f', 4);
}

FieldSession::FieldSession(QObject* parent) : QObject(parent) {}

FieldSession::~FieldSession() = default;

void FieldSession::apply(const LoadedField& loaded) {
  info_ = loaded.info;
  path_ = loaded.path;
  surface_ = loaded.surface;
  depthMetres_ = loaded.surface ? 0.0 : loaded.depthMetres;
  field_ = loaded.field;
  setTimeIndex(timeIndex_);
}

void FieldSession::setTimeIndex(int t) {
  timeIndex_ = field_ ? std::clamp(t, 0, field_->nt() - 1) : std::max(0, t);
}

QString FieldSession::pointProblem(LonLat p, const EnvironmentSettings& env,
                                   const char* what) const {
  if (!field_) return tr("no current field is loaded");
  try {
    return QString::fromStdString(
        missionPointProblem(*ObstacleMap::forMission(field_, env), p, what));
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());  // an obstacle setting that cannot be used
  }
}

bool FieldSession::accepts(const MissionSettings& m, const EnvironmentSettings& env,
                           const QString& what, QString* message) const {
  for (const auto& [name, p, word] :
       {std::tuple{tr("Start"), m.start, "start"}, std::tuple{tr("Goal"), m.goal, "goal"}}) {
    if (const QString why = pointProblem(p, env, word); !why.isEmpty()) {
      *message = tr("%1 refused: %2").arg(what.isEmpty() ? name : what, why);
      return false;
    }
  }
  const QString problem = missionProblem(m, env);
  // A goal the start cannot reach is refused where it is clicked; a start moved into other
  // water is kept, so that both points can be moved there one after the other.
  if (!problem.isEmpty() && what == tr("Goal")) {
    *message = tr("%1 refused: %2").arg(what, problem);
    return false;
  }
  *message = what.isEmpty()
                 ? problem
                 : tr("%1 set").arg(what) + (problem.isEmpty() ? QString() : "; " + problem);
  return true;
}

QString FieldSession::missionProblem(const MissionSettings& m,
                                     const EnvironmentSettings& env) const {
  if (!field_) return tr("no current field is loaded");
  try {
    const auto set = ObstacleMap::forMission(field_, env);
    for (const auto& [what, p] : {std::pair{"start", m.start}, std::pair{"goal", m.goal}})
      if (std::string why = missionPointProblem(*set, p, what); !why.empty())
        return QString::fromStdString(why);
    const LocalProjection& projection = field_->projection();
    return QString::fromStdString(
        connectionProblem(*set, projection.toXY(m.start), projection.toXY(m.goal)));
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());  // an obstacle setting that cannot be used
  }
}

bool FieldSession::connected(const MissionSettings& m, const EnvironmentSettings& env) const {
  if (!field_) return true;
  try {
    const LocalProjection& projection = field_->projection();
    return ObstacleMap::forMission(field_, env)
        ->connected(projection.toXY(m.start), projection.toXY(m.goal));
  } catch (const std::exception&) {
    return true;  // the setting's own problem is said instead
  }
}

QString FieldSession::runProblem(const RunSettings& s) const {
  if (!field_) return tr("Open a current field first");
  QStringList all;
  for (const auto& p : s.validate()) all << QString::fromStdString(p);
  if (!all.isEmpty()) return all.join('\n');
  QString problem = missionProblem(s.mission, s.environment);
  try {
    if (problem.isEmpty())
      resolveMission(*ObstacleMap::forMission(field_, s.environment), s.mission);
  } catch (const std::exception& e) {
    problem = QString::fromStdString(e.what());
  }
  return problem;
}

double FieldSession::goalRadiusMetres(const MissionSettings& m) const {
  if (m.goalRadiusMetres > 0.0) return m.goalRadiusMetres;
  if (!field_) return 0.0;
  const Vec2 a = field_->projection().toXY(m.start), b = field_->projection().toXY(m.goal);
  return m.goalRadiusFraction * std::hypot(b.x - a.x, b.y - a.y);
}

bool FieldSession::placeMission(const MissionSettings& wanted, const EnvironmentSettings& env) {
  mission_ = wanted;
  if (!field_ || missionProblem(wanted, env).isEmpty()) return false;
  const MissionSettings defaults;
  if (missionProblem(defaults, env).isEmpty()) {
    mission_.start = defaults.start;
    mission_.goal = defaults.goal;
    return false;
  }
  const FlowField& f = *field_;
  auto third = [&](double fx) {
    return f.projection().toLonLat(
        {f.xMin() + fx * (f.xMax() - f.xMin()), f.yMin() + 0.5 * (f.yMax() - f.yMin())});
  };
  const auto start = f.nearestWater(third(0.25));
  if (!start) return false;  // a field without water: nothing can be placed
  mission_.start = *start;
  mission_.goal = f.nearestWater(third(0.75), *start).value_or(*start);
  return true;
}

RunSettings FieldSession::withData(RunSettings s) const {
  s.mission = mission_;
  s.data.path = path_.toStdString();
  s.data.surface = surface_;
  s.data.depthMetres = depthMetres_;
  s.data.timeIndex = timeIndex_;
  return s;
}

std::vector<double> FieldSession::depthChoices() const {
  std::vector<double> depths;
  if (!info_.depthInterpolation) return depths;
  // Round depths a user thinks in, down to the deepest the file serves anywhere: its deepest
  // z-level, or its deepest s-level over the deepest water (a file of the top two s-levels
  // serves a few metres). Where no round depth is that shallow, the deepest itself.
  const double deepest = std::isfinite(info_.deepestMetres) ? info_.deepestMetres : 1e9;
  for (double d : {1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 50.0, 75.0, 100.0, 150.0, 200.0, 300.0, 500.0,
                   1000.0, 2000.0, 3000.0})
    if (d <= deepest && (d >= 5.0 || deepest < 10.0)) depths.push_back(d);
  if (depths.empty() && deepest > 0.1) depths.push_back(std::floor(deepest * 10.0) / 10.0);
  if (!surface_ && std::find(depths.begin(), depths.end(), depthMetres_) == depths.end()) {
    depths.push_back(depthMetres_);
    std::sort(depths.begin(), depths.end());
  }
  return depths;
}

QString FieldSession::sliceText() const {
  if (!field_) return QString();
  return tr("%1 · %2 · %3×%4 nodes · %5 h")
      .arg(QString::fromStdString(info_.family),
           surface_ ? tr("surface") : tr("%1 m").arg(depthMetres_))
      .arg(field_->nx())
      .arg(field_->ny())
      .arg(field_->nt());
}

QString FieldSession::timeText(int t) const {
  if (!field_ || field_->times().empty()) return QString();
  t = std::clamp(t, 0, static_cast<int>(field_->times().size()) - 1);
  const double hours = (field_->times()[t] - field_->times().front()) / 3600.0;
  // Hours numbered as everywhere else (--time-index, config.json, the caption, the result
  // text): the file's time index, from 0.
  const int first = field_->firstTimeIndex();
  return tr(" %1  (+%2 h, hour %3 of %4–%5)")
      .arg(QString::fromStdString(isoUtc(field_->times()[t])))
      .arg(hours, 0, 'f', 1)
      .arg(first + t)
      .arg(first)
      .arg(first + field_->nt() - 1);
}

int FieldSession::hourAt(int startHour, double elapsed, bool loop) const {
  if (!field_ || field_->times().empty()) return 0;
  const std::vector<double>& times = field_->times();
  const int last = static_cast<int>(times.size()) - 1;
  double t = times[std::clamp(startHour, 0, last)] + elapsed;
  const double span = times.back() - times.front();
  if (loop && span > 0.0) t = times.front() + std::fmod(t - times.front(), span);
  const auto after = std::lower_bound(times.begin(), times.end(), t);
  if (after == times.begin()) return 0;
  if (after == times.end()) return last;
  const int k = static_cast<int>(after - times.begin());
  return t - times[k - 1] < times[k] - t ? k - 1 : k;
}

}  // namespace oceanrl::ui
