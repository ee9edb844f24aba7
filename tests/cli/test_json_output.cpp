// SPDX-License-Identifier: GPL-3.0-or-later
// --json: the summary as one JSON document on stdout, for scripts; progress and messages
// stay on stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "CliRunner.h"

namespace oceanrl {
namespace {

using namespace testing;  // CliRunner.h
namespace fs = std::filesystem;

struct Split {
  int exitCode = -1;
  std::string out, err;
};

// Runs oceanrl with stdout and stderr apart.
Split runSplit(const std::string& args, const TempDir& tmp) {
  const std::string errFile = tmp / "stderr.txt";
  const auto r = testing::runShell(testing::oceanrlCommand(args) + " 2>\"" + errFile + "\"");
  return {r.exitCode, r.output, readFile(errFile)};
}

nlohmann::json parsed(const Split& r) {
  try {
    return nlohmann::json::parse(r.out);
  } catch (const nlohmann::json::exception& e) {
    ADD_FAILURE() << "stdout is not one JSON document (" << e.what() << "):\n" << r.out;
    return {};
  }
}

TEST(CliJson, InfoPrintsTheDatasetReport) {
  TempDir tmp("json_info");
  const Split r = runSplit("info --json " + dataFile(kScb), tmp);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = parsed(r);
  EXPECT_EQ(j.at("path"), dataFile(kScb));
  EXPECT_EQ(j.at("u_variable"), "water_u");
  EXPECT_EQ(j.at("times").at("count"), 25);
  EXPECT_EQ(j["times"].at("first"), "2022-01-01T19:00:00Z");
  EXPECT_EQ(j["times"].at("values").size(), 25u);
  EXPECT_DOUBLE_EQ(j["times"].at("step_s").get<double>(), 3600.0);
  EXPECT_EQ(j.at("field_grid").size(), 2u);
  EXPECT_GT(j.at("land_fraction").get<double>(), 0.0);
  EXPECT_LT(j["lon_range"][0].get<double>(), j["lon_range"][1].get<double>());
  ASSERT_TRUE(j.at("speed_mps").is_array());
  EXPECT_LE(j["speed_mps"][0].get<double>(), j["speed_mps"][1].get<double>());
  EXPECT_TRUE(j.at("notes").is_array());

  const Split at = runSplit("info --json " + dataFile(kScb) + " --at -118.5,33.5", tmp);
  ASSERT_EQ(at.exitCode, 0) << at.err;
  const auto p = parsed(at);
  EXPECT_EQ(p.at("status"), "water");
  EXPECT_TRUE(p.at("u_mps").is_number());
  EXPECT_EQ(parsed(runSplit("info --json " + dataFile(kScb) + " --at -130,33", tmp))["status"],
            "outside");
}

TEST(CliJson, TrainEvaluateAndOptimalPrintTheirSummaries) {
  TempDir tmp("json_runs");
  // Without --quiet: the progress lines go to stderr and stdout stays one JSON document.
  const Split train = runSplit("train --json --data " + dataFile(kScb) +
                                   " --episodes 30 --max-steps 400 --out " + (tmp / "run"),
                               tmp);
  ASSERT_EQ(train.exitCode, 0) << train.err;
  EXPECT_NE(train.err.find("greedy policy:"), std::string::npos) << train.err;
  const auto t = parsed(train);
  EXPECT_EQ(t.at("episodes"), 30);
  EXPECT_EQ(t.at("optimal_steps"), 175);  // round the real coast
  EXPECT_TRUE(t.at("greedy").at("steps").is_number_integer());
  EXPECT_TRUE(t.contains("optimality_gap"));
  EXPECT_EQ(t, nlohmann::json::parse(readFile(tmp / "run/summary.json")));

  const Split eval = runSplit(
      "evaluate --json --policy " + (tmp / "run/policy.nc") + " --out " + (tmp / "eval"), tmp);
  ASSERT_EQ(eval.exitCode, 0) << eval.err;
  const auto e = parsed(eval);
  EXPECT_EQ(e.at("greedy"), t.at("greedy"));  // the same path, replayed
  EXPECT_EQ(e.at("same_data_file"), true);
  EXPECT_EQ(e.at("policy").at("episodes_trained"), 30);
  EXPECT_EQ(e.at("start_time"), "2022-01-01T19:00:00Z");
  EXPECT_EQ(e, nlohmann::json::parse(readFile(tmp / "eval/summary.json")));
  for (const char* f : {"greedy_path.gpx", "mission.plan"})
    EXPECT_TRUE(fs::exists(fs::path(tmp / "eval") / f)) << f;

  const Split hours = runSplit("evaluate --json --all-hours --policy " + (tmp / "run/policy.nc") +
                                   " --out " + (tmp / "hours"),
                               tmp);
  ASSERT_EQ(hours.exitCode, 0) << hours.err;
  const auto h = parsed(hours);
  ASSERT_TRUE(h.is_array());
  ASSERT_EQ(h.size(), 25u);
  EXPECT_EQ(h[0].at("time"), "2022-01-01T19:00:00Z");
  EXPECT_EQ(h[24].at("time_index"), 24);
  EXPECT_EQ(h[0].at("steps"), t["greedy"]["steps"]);

  const Split opt =
      runSplit("optimal --json --data " + dataFile(kScb) + " --out " + (tmp / "opt"), tmp);
  ASSERT_EQ(opt.exitCode, 0) << opt.err;
  const auto o = parsed(opt);
  EXPECT_EQ(o.at("optimal_steps"), 175);
  EXPECT_EQ(o.at("heading_convention"), "heading_deg: compass degrees clockwise from north");
  EXPECT_EQ(o, nlohmann::json::parse(readFile(tmp / "opt/summary.json")));
}

std::vector<std::vector<double>> numericCsv(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::stringstream in(text);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(std::stod(c));
    rows.push_back(cells);
  }
  return rows;
}

// Compass bearing of the ground track from (lon0, lat0) to (lon1, lat1), degrees.
double trackBearing(double lon0, double lat0, double lon1, double lat1) {
  const double east = (lon1 - lon0) * std::cos(0.5 * (lat0 + lat1) * M_PI / 180.0);
  const double north = lat1 - lat0;
  double b = std::atan2(east, north) * 180.0 / M_PI;
  return b < 0 ? b + 360.0 : b;
}

double angleBetween(double a, double b) {
  const double d = std::fabs(std::fmod(a - b + 540.0, 360.0) - 180.0);
  return d;
}

// heading_deg of the written paths is the compass bearing the vehicle steers: on the
// default mission (currents well below the vehicle's 1 m/s) it stays within 35 degrees of
// the bearing of the ground track, which a counter-clockwise-from-east angle would not.
TEST(CliHeading, PathHeadingsAreCompassBearingsOfTheirTracks) {
  TempDir tmp("json_heading");
  ASSERT_EQ(runSplit("optimal --quiet --data " + dataFile(kScb) + " --out " + (tmp / "opt"), tmp)
                .exitCode,
            0);
  // index,time_s,lon,lat,x_m,y_m,heading_deg: the heading steered on the leg from the point.
  const auto opt = numericCsv(readFile(tmp / "opt/optimal_path.csv"));
  ASSERT_GT(opt.size(), 2u);
  for (size_t k = 0; k + 1 < opt.size(); ++k) {
    const double track = trackBearing(opt[k][2], opt[k][3], opt[k + 1][2], opt[k + 1][3]);
    EXPECT_LT(angleBetween(opt[k][6], track), 35.0) << "leg " << k << " heading " << opt[k][6];
  }
  ASSERT_EQ(runSplit("train --quiet --preset best --episodes 3000 --data " + dataFile(kScb) +
                         " --out " + (tmp / "run"),
                     tmp)
                .exitCode,
            0);
  // step,time_s,lon,lat,x_m,y_m,heading_deg,speed_mps,action: the heading steered into the
  // point, at full or half speed.
  const auto path = numericCsv(readFile(tmp / "run/greedy_path.csv"));
  ASSERT_GT(path.size(), 2u);
  int checked = 0;
  for (size_t k = 1; k < path.size(); ++k) {
    if (path[k][7] < 0.9) continue;  // half speed or drifting: the current matters more
    // A step blocked by the coast or the clearance stays where it was: it has no track.
    if (std::hypot((path[k][4] - path[k - 1][4]), (path[k][5] - path[k - 1][5])) < 100.0) continue;
    const double track = trackBearing(path[k - 1][2], path[k - 1][3], path[k][2], path[k][3]);
    EXPECT_LT(angleBetween(path[k][6], track), 35.0) << "step " << k << " heading " << path[k][6];
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(CliJson, FailuresPrintNothingOnStdout) {
  TempDir tmp("json_fail");
  const Split r = runSplit("train --json --data /nonexistent.nc --out " + (tmp / "x"), tmp);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("/nonexistent.nc"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace oceanrl
