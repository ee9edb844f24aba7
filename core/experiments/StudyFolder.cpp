// SPDX-License-Identifier: GPL-3.0-or-later
// A study's folder: created or reused (prepareSweepFolder), never among a user's files and
// never in a run folder.
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "experiments/Study.h"
#include "io/ConfigJson.h"
#include "io/InputFile.h"
#include "io/Leftovers.h"
#include "io/RunFolder.h"

namespace oceanrl {
namespace fs = std::filesystem;

namespace {

// The text of a study's sweep.json, "" if there is none; a FIFO or device is refused.
std::string readText(const fs::path& f) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(f, ec))) return "";
  return readSettingsFile(f.string(), "study file", kMaxJsonFileBytes);
}

// True when `dir` holds nothing but the temporaries another process starting the same study
// writes its marker and sweep.json through (parallel job-array tasks start together).
bool emptyButForStudyTemporaries(const fs::path& dir) {
  const std::string marker = std::string(".") + kFolderMarker + ".tmp-";
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) return false;
  for (const auto& e : it) {
    const std::string name = e.path().filename().string();
    if (name.rfind(marker, 0) != 0 && name.rfind(".sweep.json.tmp-", 0) != 0) return false;
  }
  return true;
}

}  // namespace

void prepareSweepFolder(const fs::path& dirGiven, const SweepPlan& plan) {
  const fs::path dir = normaliseFolderPath(dirGiven);
  std::error_code ec;
  const fs::path file = dir / "sweep.json";
  const std::string text = plan.config().dump(2) + "\n";
  auto requireSameStudy = [&] {
    if (readText(file) != text)
      throw SettingsError(dir.string() +
                          " holds another study (its sweep.json differs); "
                          "choose another output folder");
  };
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw SettingsError("output " + dir.string() + " exists and is not a folder");
    // A run folder (or a run being staged) is not a study folder: a study written into it
    // would mix with the run's files, and a later --overwrite of the run would be refused.
    if (fs::exists(fs::symlink_status(dir / kFolderMarker, ec))) {
      const auto marker = readMarker(dir);
      const std::string kind = marker ? marker->value("kind", "") : "";
      if (kind != "study")
        throw SettingsError(
            dir.string() + " is " +
            (kind == "run" ? "an oceanrl run folder" : "not an oceanrl study folder") +
            ", not a study folder; a study goes into a new folder or one of its "
            "own: choose another --out");
    }
    // A study goes only into a new or empty folder or one of its own studies: never among
    // a user's files.
    if (!emptyButForStudyTemporaries(dir) && !fs::exists(file, ec) &&
        !fs::exists(dir / kFolderMarker, ec))
      throw SettingsError(dir.string() +
                          " already holds files and is not an oceanrl study folder; choose "
                          "another output folder");
  }
  if (fs::exists(file, ec)) requireSameStudy();
  // The marker first: a folder this creates is recognised as a study even if the disk fills
  // up before sweep.json is written; if the marker itself fails, the new folder goes again.
  const bool created = fs::create_directories(dir, ec);
  if (ec) throw SettingsError("cannot create sweep folder " + dir.string() + ": " + ec.message());
  if (!fs::exists(dir / kFolderMarker, ec)) {
    try {
      writeJson(dir / kFolderMarker, {{"kind", "study"}, {"oceanrl_version", OCEANRL_VERSION}});
    } catch (...) {
      if (created) fs::remove(dir, ec);  // only if still empty
      throw;
    }
  }
  fs::create_directories(dir / "runs", ec);
  if (ec) throw SettingsError("cannot create sweep folder " + dir.string() + ": " + ec.message());
  if (fs::exists(file, ec)) return;
  // Written whole under a private name, then linked into place only if no sweep.json is
  // there yet: of processes starting together, one creates the file and the others compare
  // with it, so two different studies can never share the folder.
  static std::atomic<unsigned> counter{0};
  removeStaleTemporaries(dir, "sweep.json");
  const fs::path tmp =
      dir / (".sweep.json.tmp-" + std::to_string(::getpid()) + "-link" + std::to_string(++counter));
  writeTextFile(tmp, text);
  const int linked = ::link(tmp.c_str(), file.c_str());
  const int linkError = errno;
  fs::remove(tmp, ec);
  if (linked == 0) return;
  if (linkError == EEXIST) return requireSameStudy();
  throw SettingsError("cannot write " + file.string() + ": " + std::strerror(linkError));
}

}  // namespace oceanrl
