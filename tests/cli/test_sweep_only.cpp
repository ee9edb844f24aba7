// SPDX-License-Identifier: GPL-3.0-or-later
// `sweep --only` with ranges and lists, as job arrays give them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "CliRunner.h"

namespace oceanrl {
namespace {

using testing::dataFile;
using testing::runCli;
using testing::TempDir;
namespace fs = std::filesystem;

TEST(CliSweepOnly, RangesAndListsRunExactlyThosePoints) {
  TempDir tmp("sweep_only");
  std::ofstream(tmp / "study.json")
      << R"({"name": "only", "seeds": 1, "base": {"data": {"path": ")"
      << dataFile("caroms_scb_san_pedro_bay_surface_20220101.nc")
      << R"("}, "learner": {"episodes": 10}, "environment": {"max_steps": 100}},
          "parameters": [{"name": "lambda", "values": [0.5, 0.7, 0.9, 0.95]}]})";
  const std::string cfg = "sweep --config " + (tmp / "study.json") + " --quiet ";
  auto ran = [&](const std::string& out) {
    std::vector<int> points;
    const char* names[] = {"base_lambda_0.5", "base_lambda_0.7", "base_lambda_0.9",
                           "base_lambda_0.95"};
    for (int k = 0; k < 4; ++k)
      if (fs::exists(fs::path(tmp / out) / "runs" / (std::string(names[k]) + "_seed1") /
                     "summary.json"))
        points.push_back(k);
    return points;
  };
  ASSERT_EQ(runCli(cfg + "--only 1,3 --out " + (tmp / "a")).exitCode, 0);
  EXPECT_EQ(ran("a"), (std::vector<int>{1, 3}));
  ASSERT_EQ(runCli(cfg + "--only 0-2 --out " + (tmp / "b")).exitCode, 0);
  EXPECT_EQ(ran("b"), (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(runCli(cfg + "--only 3,0-1 --threads 2 --out " + (tmp / "c")).exitCode, 0);
  EXPECT_EQ(ran("c"), (std::vector<int>{0, 1, 3}));

  for (const char* bad : {"2-1", "0-4", "1,,2", "x"}) {
    const auto r = runCli(cfg + "--only " + bad + " --out " + (tmp / "bad"));
    EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find(std::string("--only ") + bad), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("0 to 3"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(tmp / "bad")) << bad;
  }
}

}  // namespace
}  // namespace oceanrl
