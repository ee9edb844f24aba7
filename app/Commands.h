// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdio>
#include <string>

namespace oceanrl {
class Study;
struct StudyOptions;
}  // namespace oceanrl

namespace oceanrl::cli {

// Entry: `oceanrl` alone opens the desktop app; `oceanrl COMMAND ...` runs headless.
int dispatch(int argc, char** argv);
// The list of commands (`oceanrl --help`).
void printUsage(std::FILE* out);

// One function per subcommand, each in its own app/cmd_*.cpp. argv[1] is the command name;
// options start at argv[2]. Each returns the process exit code (0 ok, 1 failure of the
// data or settings, 2 usage error) after printing one clear message on failure.
int runInfo(int argc, char** argv);
int runTrain(int argc, char** argv);
int runBench(int argc, char** argv);
int runOptimal(int argc, char** argv);
int runRender(int argc, char** argv);
int runDesktop(int argc, char** argv);  // the window (ui/); argc/argv as given to main
int runSweep(int argc, char** argv);
int runEvaluate(int argc, char** argv);
int runMerge(int argc, char** argv);
int runCheck(int argc, char** argv);

// `merge` as the last step of `sweep` (app/cmd_merge.cpp): tables and plots of a study
// folder. Returns the exit code; throws SettingsError/DataError like the commands do.
int mergeSweepFolder(const std::string& dir, bool partial, bool plots, int smoothing, bool quiet);
// The command line's study options (the figure drawn by app/Pictures.h) and the end of a
// study as `merge` reports it (core/experiments/Study.h).
StudyOptions studyOptions(bool plots, int smoothing = 50);
int finishStudy(Study& study, bool partial, bool plots, bool quiet);

}  // namespace oceanrl::cli
