// SPDX-License-Identifier: GPL-3.0-or-later
#include "HeadlessQt.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QByteArray>
#include <QtGlobal>
#include <cerrno>
#include <cstdlib>
#include <string>

namespace oceanrl::ui {
namespace {

// A folder only this user can enter, as Qt wants a runtime folder (owner, mode 0700).
bool privateFolder(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode) && st.st_uid == ::geteuid() &&
         (st.st_mode & 0777) == 0700;
}

std::string runtimeFolder() {
  const char* tmp = std::getenv("TMPDIR");
  const std::string base = tmp && *tmp == '/' ? tmp : "/tmp";
  const std::string fixed = base + "/oceanrl-runtime-" + std::to_string(::geteuid());
  if (::mkdir(fixed.c_str(), 0700) == 0 || errno == EEXIST) {
    if (privateFolder(fixed)) return fixed;
  }
  // Taken by someone else, or of another mode: a fresh one.
  std::string pattern = base + "/oceanrl-runtime-XXXXXX";
  if (::mkdtemp(pattern.data())) return pattern;
  return "";
}

}  // namespace

void prepareHeadlessQt() {
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
      qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
    const std::string dir = runtimeFolder();
    if (!dir.empty()) qputenv("XDG_RUNTIME_DIR", QByteArray::fromStdString(dir));
  }
}

}  // namespace oceanrl::ui
