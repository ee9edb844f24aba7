// SPDX-License-Identifier: GPL-3.0-or-later
#include "Commands.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "Interrupts.h"

namespace oceanrl::cli {
namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

const Command kCommands[] = {
    {"info", runInfo, "describe a NetCDF current file, or the current at a point"},
    {"train", runTrain, "train a SARSA(lambda) agent headless and write a run folder"},
    {"bench", runBench, "measure training speed in environment steps per second"},
    {"render", runRender, "draw the map of a current field (and a run's paths) as an image"},
    {"optimal", runOptimal, "time-optimal path and travel time for a mission (the baseline)"},
    {"check", runCheck, "check a path from any tool against the obstacles and the currents"},
    {"evaluate", runEvaluate, "replay a saved policy (policy.nc) greedily and write its path"},
    {"sweep", runSweep, "parameter study over seeds on all cores (the paper's Fig. 7)"},
    {"merge", runMerge, "combine a study's run folders into summary, curves and plots"},
};

}  // namespace

void printUsage(std::FILE* out) {
  std::fprintf(out, "oceanrl " OCEANRL_VERSION
                    ": learn to navigate an AUV on real ocean currents\n\n"
                    "usage: oceanrl                 open the desktop app\n"
                    "       oceanrl FILE...         open it on a current field and/or load a\n"
                    "                               policy (policy.nc) on it\n"
                    "       oceanrl --clean-start   open it with the defaults (also --reset);\n"
                    "                               the saved state is kept in a backup file\n"
                    "       oceanrl COMMAND [OPTIONS]\n\ncommands:\n");
  for (const Command& c : kCommands) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(out, "\n`oceanrl COMMAND --help` lists a command's options.\n");
}

int dispatch(int argc, char** argv) {
  if (argc < 2) return runDesktop(argc, argv);
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    printUsage(stdout);
    return 0;
  }
  if (name == "--version") {
    std::printf("oceanrl %s\n", OCEANRL_VERSION);
    return 0;
  }
  for (const Command& c : kCommands)
    if (name == c.name) {
      const InterruptHandling interrupts(c.name);  // Ctrl-C and SIGTERM end it cleanly
      return c.run(argc, argv);
    }
  if (name.rfind("-", 0) == 0) return runDesktop(argc, argv);  // Qt options such as -platform
  std::error_code ec;
  if (std::filesystem::is_regular_file(name, ec))
    return runDesktop(argc, argv);  // `oceanrl FILE…`: the app on a field or a policy
  std::fprintf(stderr, "oceanrl: '%s' is neither a command nor a file\n\n", name.c_str());
  printUsage(stderr);
  return 2;
}

}  // namespace oceanrl::cli
