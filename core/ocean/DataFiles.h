// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

namespace oceanrl {

// The one rule for finding a data file the user named (command line, config, study, policy):
//  1. the path as given, when that file exists;
//  2. else, for a relative path and a non-empty `baseDir` (the folder of the study, config
//     or policy that names it), the path relative to `baseDir`;
//  3. else, only for a bare file name ("NAME.nc") or the bundled spelling "data/NAME.nc"
//     (the defaults and the bundled studies write it so), the bundled file of that name: the
//     first of `bundledDirs` holding it, and `bundled` is set so the caller says so;
//  4. else the path as given, so the reader reports the missing file by the user's name.
// Any other folder never falls back to a bundled file of the same name: a typo in a folder
// must not quietly train on other data.
struct DataFileChoice {
  std::string path;
  bool bundled = false;  // rule 3 chose it
};

DataFileChoice resolveDataFile(const std::string& path, const std::vector<std::string>& bundledDirs,
                               const std::string& baseDir = {});

// True for "name.nc", false for "dir/name.nc", "./name.nc" and "/abs/name.nc".
bool isBareFileName(const std::string& path);

// True for a bare file name and for "data/NAME": the names rule 3 may look up as bundled.
bool mayBeBundled(const std::string& path);

// The folders oceanrl ships its files in, in search order, for an executable in
// `executableDir` (empty if unknown): beside it, the install's share/oceanrl, up to four
// folders above it (a build tree), then `installDir` (the configured install folder) and
// `sourceDir` (the source tree), each left out when empty, and the current directory.
std::vector<std::string> installDirectories(const std::string& executableDir,
                                            const std::string& sourceDir,
                                            const std::string& installDir = {});
// The same folders with "/data" appended: where the bundled data files are.
std::vector<std::string> bundledDataDirectories(const std::string& executableDir,
                                                const std::string& sourceDir,
                                                const std::string& installDir = {});

// The one resolver of bundled files for this program (the command line and the app): the
// folders above for the running executable (/proc/self/exe), the install folder and the
// source tree this library was built with.
std::vector<std::string> bundledDataDirectories();
// Where bundled studies are: each install directory's resources/sweeps and sweeps.
std::vector<std::string> presetDirectories();
// The first bundled data file named `fileName` (canonical path), "" if there is none.
std::string findBundledDataFile(const std::string& fileName);
// resolveDataFile over bundledDataDirectories().
DataFileChoice resolveDataFile(const std::string& path, const std::string& baseDir);
// The bundled study files (*.json in presetDirectories(), by name; the first of each name).
std::vector<std::string> bundledPresets();
// The bundled study NAME.json or paper_NAME.json, "" if there is none.
std::string findPreset(const std::string& name);

// "'NAME.nc' is not in the current folder; using the bundled data file /.../NAME.nc".
// Threading: all functions here are safe from any thread.
std::string bundledFileNote(const std::string& asGiven, const std::string& chosen);

}  // namespace oceanrl
