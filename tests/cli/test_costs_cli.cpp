// SPDX-License-Identifier: GPL-3.0-or-later
// What the largest pictures and the longest evaluations cost, as a user meets them: a
// 10000 x 10000 PDF draws in little memory, with its map; under memory pressure a picture
// is drawn whole or refused with one message, never written without its map; a PNG beyond
// the memory budget is refused with its size; `evaluate --all-hours` shows its progress.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "CliRunner.h"

namespace oceanrl {
namespace {

using namespace testing;  // CliRunner.h
namespace fs = std::filesystem;

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The PDF holds an image (the map's cells): Qt writes its object dictionaries as text.
bool pdfHoldsAnImage(const std::string& pdf) {
  return pdf.find("/Subtype /Image") != std::string::npos;
}

bool startsUnderLimit(int megabytes) {
  return runShell("ulimit -v " + std::to_string(megabytes * 1000) + " && " +
                  oceanrlCommand("--version") + " >/dev/null 2>&1")
             .exitCode == 0;
}

TEST(CliRenderCosts, TheLargestPdfIsDrawnWithItsMapInLittleMemory) {
  if (!startsUnderLimit(3000)) GTEST_SKIP() << "the executable does not start under ulimit -v";
  TempDir tmp("render_big");
  // 3 GB of address space: the former export needed 7.9 GB (a 30000 x 30000 bitmap).
  const auto r = runShell(
      "ulimit -v 3000000 && " +
      oceanrlCommand("render --out " + tmp / "m.pdf" + " --width 10000 --height 10000") + " 2>&1");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string pdf = readFile(tmp / "m.pdf");
  EXPECT_TRUE(pdfHoldsAnImage(pdf));
}

TEST(CliRenderCosts, UnderMemoryPressureAPictureIsWholeOrRefusedNeverWithoutItsMap) {
  if (!startsUnderLimit(700)) GTEST_SKIP() << "the executable does not start under ulimit -v";
  TempDir tmp("render_pressure");
  int written = 0;
  for (const int megabytes : {250, 300, 350, 400, 700}) {
    for (const char* format : {"pdf", "png"}) {
      SCOPED_TRACE(std::to_string(megabytes) + " MB, " + format);
      const std::string out = tmp / (std::string("m.") + format);
      fs::remove(out);
      const auto r =
          runShell("ulimit -v " + std::to_string(megabytes * 1000) + " && " +
                   oceanrlCommand("render --out " + out + " --width 2500 --height 2500") + " 2>&1");
      if (r.exitCode == 0) {
        ++written;
        EXPECT_NE(r.output.find("wrote"), std::string::npos) << r.output;
        if (std::string(format) == "pdf") {
          EXPECT_TRUE(pdfHoldsAnImage(readFile(out))) << "a PDF without its map";
        }
      } else {
        EXPECT_EQ(r.exitCode, 1) << r.output;
        EXPECT_EQ(count(r.output, "\n"), 1u) << r.output;
        EXPECT_FALSE(fs::exists(out));
      }
    }
  }
  EXPECT_GT(written, 0);
}

TEST(CliRenderCosts, APngBeyondTheMemoryBudgetIsRefusedWithItsSize) {
  if (!startsUnderLimit(1000)) GTEST_SKIP() << "the executable does not start under ulimit -v";
  TempDir tmp("render_budget");
  const auto r = runShell(
      "ulimit -v 1000000 && " +
      oceanrlCommand("render --out " + tmp / "m.png" + " --width 10000 --height 10000") + " 2>&1");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("a 10000x10000 PNG needs about"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(".pdf or .svg"), std::string::npos) << r.output;
  EXPECT_EQ(count(r.output, "\n"), 1u) << r.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "m.png"));
}

TEST(CliEvaluateProgress, AllHoursShowsProgressOnATerminalWhenTheTableIsNotShown) {
  TempDir tmp("eval_progress");
  ASSERT_EQ(runCli(quick("--out " + tmp / "run")).exitCode, 0);
  const std::string evaluate = "evaluate --policy " + tmp / "run/policy.nc" + " --data " +
                               dataFile(kScb) + " --all-hours --json --out " + tmp / "eval";
  // `script` gives the command a terminal.
  const auto r = runShell("script -qec '" + oceanrlCommand(evaluate) + "' /dev/null");
  if (r.exitCode == 127) GTEST_SKIP() << "no script(1)";
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("hour 1/"), std::string::npos) << r.output;
  // Without a terminal and quickly done: the JSON alone.
  const auto quiet = runShell(oceanrlCommand(evaluate + " --overwrite") + " 2>&1 >/dev/null");
  EXPECT_EQ(quiet.output.find("hour "), std::string::npos) << quiet.output;
}

}  // namespace
}  // namespace oceanrl
