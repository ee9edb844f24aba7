// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {
namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

Result run(const std::string& arguments) {
  const std::string cmd = std::string(OCEANRL_EXE) + " " + arguments + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  Result r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path tempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("oceanrl_cli_exp_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// `arguments` exit 1 with `message` in the output and create no `out`.
void expectRefusedWithoutOutput(const std::string& arguments, const std::string& message,
                                const fs::path& out) {
  const Result r = run(arguments);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

const char* kQuick = " --episodes 40 --max-steps 300 --quiet";

TEST(ExperimentsCli, TrainWritesPolicyAndEvaluateReplaysTheSamePath) {
  const fs::path d = tempDir("evaluate");
  ASSERT_EQ(run("train --out " + (d / "run").string() + kQuick + " --waypoint-spacing 500").code,
            0);
  for (const char* f : {"policy.nc", "greedy_path.kml", "waypoints.csv", "greedy_path.geojson"})
    EXPECT_TRUE(fs::exists(d / "run" / f)) << f;
  const Result e = run("evaluate --policy " + (d / "run" / "policy.nc").string() + " --out " +
                       (d / "eval").string() + " --waypoint-spacing 500 --quiet");
  ASSERT_EQ(e.code, 0) << e.output;
  auto text = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  EXPECT_EQ(text(d / "run" / "greedy_path.csv"), text(d / "eval" / "greedy_path.csv"));
  EXPECT_EQ(text(d / "run" / "waypoints.csv"), text(d / "eval" / "waypoints.csv"));
  // Another hour of the same file.
  EXPECT_EQ(run("evaluate --policy " + (d / "run" / "policy.nc").string() +
                " --time-index 5 --out " + (d / "eval5").string() + " --quiet")
                .code,
            0);
  // Continue training from it.
  const Result more = run("train --init-policy " + (d / "run" / "policy.nc").string() + " --out " +
                          (d / "more").string() + kQuick);
  EXPECT_EQ(more.code, 0) << more.output;
  // The continued policy counts the episodes of both runs.
  const Result counted = run("evaluate --policy " + (d / "more" / "policy.nc").string() +
                             " --out " + (d / "more_eval").string() + " --json --quiet");
  EXPECT_NE(counted.output.find("\"episodes_trained\": 80"), std::string::npos) << counted.output;
  expectRefusedWithoutOutput("train --init-policy " + (d / "run" / "policy.nc").string() +
                                 " --tiles 10 --out " + (d / "bad").string() + kQuick,
                             "does not match this run's", d / "bad");
  fs::remove_all(d);
}

TEST(ExperimentsCli, DamagedPolicyIsRefusedWithoutOutput) {
  const fs::path d = tempDir("damaged");
  std::ofstream(d / "broken.nc") << "garbage";
  expectRefusedWithoutOutput(
      "evaluate --policy " + (d / "broken.nc").string() + " --out " + (d / "out").string(),
      "broken.nc: not a NetCDF file", d / "out");
  fs::remove_all(d);
}

TEST(ExperimentsCli, PointByPointThenMergeEqualsOneSweep) {
  const fs::path d = tempDir("sweep");
  const std::string data =
      std::string(OCEANRL_SOURCE_DIR) + "/data/caroms_scb_san_pedro_bay_surface_20220101.nc";
  std::ofstream(d / "study.json")
      << R"({"name": "cli", "seeds": 2, "base": {"data": {"path": ")" << data
      << R"("}, "learner": {"episodes": 20}, "environment": {"max_steps": 150}},
          "parameters": [{"name": "lambda", "values": [0.5, 0.9]}]})";
  const std::string cfg = " --config " + (d / "study.json").string();
  const Result list = run("sweep" + cfg + " --list");
  ASSERT_EQ(list.code, 0);
  EXPECT_NE(list.output.find("1  base_lambda_0.9"), std::string::npos) << list.output;
  ASSERT_EQ(run("sweep" + cfg + " --out " + (d / "whole").string() + " --no-plots --quiet").code,
            0);
  for (int k : {0, 1})
    ASSERT_EQ(run("sweep" + cfg + " --only " + std::to_string(k) + " --threads 1 --out " +
                  (d / "split").string() + " --quiet")
                  .code,
              0);
  const Result early = run("merge " + (d / "missing").string());
  EXPECT_EQ(early.code, 1);
  ASSERT_EQ(run("merge " + (d / "split").string() + " --no-plots --quiet").code, 0);
  auto text = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  EXPECT_FALSE(text(d / "whole" / "summary.csv").empty());
  EXPECT_EQ(text(d / "whole" / "summary.csv"), text(d / "split" / "summary.csv"));
  EXPECT_EQ(text(d / "whole" / "curves.csv"), text(d / "split" / "curves.csv"));
  const Result bad = run("sweep" + cfg + " --only 7 --out " + (d / "x").string());
  EXPECT_EQ(bad.code, 2);
  fs::remove_all(d);
}

}  // namespace
