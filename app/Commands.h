#pragma once

namespace oceanrl::cli {

// Entry: `oceanrl` alone opens the desktop app; `oceanrl COMMAND ...` runs headless.
int dispatch(int argc, char** argv);

// One function per subcommand, each in its own app/cmd_*.cpp. argv[1] is the command name;
// options start at argv[2]. Each returns the process exit code (0 ok, 1 failure of the
// data or settings, 2 usage error) after printing one clear message on failure.
int runInfo(int argc, char** argv);
int runTrain(int argc, char** argv);
int runBench(int argc, char** argv);
int runOptimal(int argc, char** argv);
int runRender(int argc, char** argv);
int runDesktop(int argc, char** argv);  // the window (ui/); argc/argv as given to main

}  // namespace oceanrl::cli
