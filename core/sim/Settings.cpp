#include "sim/Settings.h"

#include <cmath>
#include <sstream>

namespace oceanrl {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::vector<std::string> RunSettings::validate() const {
  std::vector<std::string> p;
  auto inUnit = [&](const char* name, double v) {
    if (!(v >= 0.0 && v <= 1.0))
      p.push_back(std::string(name) + " must be in [0, 1], got " + num(v));
  };
  inUnit("epsilon", learner.epsilon);
  inUnit("lambda", learner.lambda);
  inUnit("gamma", learner.gamma);
  if (learner.epsilonFinal >= 0.0) inUnit("final epsilon", learner.epsilonFinal);
  if (learner.alphaFinal >= 0.0 && !(learner.alphaFinal > 0.0))
    p.push_back("final alpha must be > 0, got " + num(learner.alphaFinal));
  if (!(learner.alpha > 0.0) || !std::isfinite(learner.alpha))
    p.push_back("alpha must be > 0, got " + num(learner.alpha));
  if (learner.episodes <= 0) p.push_back("episodes must be > 0, got " + num(learner.episodes));
  if (learner.tilings < 1 || learner.tilings > 64)
    p.push_back("tilings must be between 1 and 64, got " + num(learner.tilings));
  if (learner.tiles < 1 || learner.tiles > 256)
    p.push_back("tiles must be between 1 and 256, got " + num(learner.tiles));
  if (learner.timeTiles < 1 || learner.timeTiles > 256)
    p.push_back("time tiles must be between 1 and 256, got " + num(learner.timeTiles));
  if (!(vehicle.vmax > 0.0) || !std::isfinite(vehicle.vmax))
    p.push_back("vmax must be > 0 m/s, got " + num(vehicle.vmax));
  if (!(vehicle.dt > 0.0) || !std::isfinite(vehicle.dt))
    p.push_back("dt must be > 0 s, got " + num(vehicle.dt));
  if (!(vehicle.turnDegrees > 0.0 && vehicle.turnDegrees <= 180.0))
    p.push_back("turn must be in (0, 180] degrees, got " + num(vehicle.turnDegrees));
  if (vehicle.rk4Substeps < 1 || vehicle.rk4Substeps > 1000)
    p.push_back("rk4 substeps must be between 1 and 1000, got " + num(vehicle.rk4Substeps));
  if (environment.maxSteps < 1)
    p.push_back("max steps must be >= 1, got " + num(environment.maxSteps));
  if (mission.goalRadiusMetres < 0.0)
    p.push_back("goal radius must be >= 0 m (0 = fraction of the distance), got " +
                num(mission.goalRadiusMetres));
  if (!(mission.goalRadiusFraction > 0.0 && mission.goalRadiusFraction < 1.0))
    p.push_back("goal radius fraction must be in (0, 1), got " + num(mission.goalRadiusFraction));
  if (!data.surface && !(data.depthMetres >= 0.0))
    p.push_back("depth must be >= 0 m (positive down), got " + num(data.depthMetres));
  if (data.timeIndex < 0) p.push_back("time index must be >= 0, got " + num(data.timeIndex));
  return p;
}

const char* toString(HeadingMode m) {
  return m == HeadingMode::GoalRelative ? "goal-relative" : "incremental";
}
const char* toString(ObstacleRule r) { return r == ObstacleRule::Stay ? "stay" : "end"; }
const char* toString(PastLastTime p) { return p == PastLastTime::Hold ? "hold" : "loop"; }

bool parseHeadingMode(const std::string& s, HeadingMode* out) {
  if (s == "goal-relative")
    *out = HeadingMode::GoalRelative;
  else if (s == "incremental")
    *out = HeadingMode::Incremental;
  else
    return false;
  return true;
}
bool parseObstacleRule(const std::string& s, ObstacleRule* out) {
  if (s == "stay")
    *out = ObstacleRule::Stay;
  else if (s == "end")
    *out = ObstacleRule::EndEpisode;
  else
    return false;
  return true;
}
bool parsePastLastTime(const std::string& s, PastLastTime* out) {
  if (s == "hold")
    *out = PastLastTime::Hold;
  else if (s == "loop")
    *out = PastLastTime::Loop;
  else
    return false;
  return true;
}

}  // namespace oceanrl
