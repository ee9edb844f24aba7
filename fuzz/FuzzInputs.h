// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

// One input of each fuzz target, fed to the program's own entry points. A function returns
// normally or throws the program's DataError / SettingsError / UsageError (a clean refusal of
// bad input); anything else (another exception, a crash, a sanitizer report) is a bug. The
// fuzz targets and the regression test (tests/fuzz-regressions/) call the same functions.
namespace oceanrl::fuzz {

// A NetCDF current file held in memory: opened and described as `oceanrl info` does, then
// read at the surface for the first time, for every time (up to 4 times), and at 5 m when
// the file has depths.
// With OCEANRL_FUZZ_NETCDF_MODE=header in the environment it stops after the header and the
// reader's checks of variables, axes and times (openOceanFile and info()), before any field is
// read or regridded, so it tries several times more inputs a second.
void netcdfInput(const std::uint8_t* data, std::size_t size);
bool netcdfHeaderOnly();

// A policy.nc held in memory: read as `oceanrl evaluate --policy` does, then its tile coder
// and weights looked up at the middle of the coded region.
void policyInput(const std::uint8_t* data, std::size_t size);

// A config.json: read as `oceanrl train --config` does (file, JSON, settings, validation).
void configInput(const std::uint8_t* data, std::size_t size);

// A study file: read as `oceanrl sweep --config` does (file, JSON, plan of points and runs).
void studyInput(const std::uint8_t* data, std::size_t size);

// A command line of `oceanrl train`, one argument per line (the subcommand itself not
// included): parsed into settings exactly as the command does, without running anything
// or reading any file.
void commandLineInput(const std::uint8_t* data, std::size_t size);

// The names of the targets and their functions, for drivers that feed files to them.
using InputFunction = void (*)(const std::uint8_t*, std::size_t);
struct Target {
  const char* name;
  InputFunction run;
};
const std::vector<Target>& targets();

// True when the exception in flight is one of the program's own refusals of bad input.
bool isCleanRefusal();

}  // namespace oceanrl::fuzz
