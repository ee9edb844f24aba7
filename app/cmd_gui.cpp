// SPDX-License-Identifier: GPL-3.0-or-later
// `oceanrl` with no arguments: the desktop window on the bundled Southern California Bight
// field (or the last file opened); `oceanrl FILE…` opens a current field and/or a policy. `oceanrl
// --clean-start` (or --reset) opens it with the defaults, the saved state moved aside to a backup
// file.
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <QApplication>
#include <QIcon>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "AppStart.h"
#include "Commands.h"
#include "FieldLoader.h"
#include "MainWindow.h"
#include "StartupGuard.h"

// Resources of the static oceanrl_ui library must be registered by the program.
static void initResources() { Q_INIT_RESOURCE(resources); }

namespace oceanrl::cli {
namespace {

// The options QApplication itself understands; anything else is a usage error.
const std::set<std::string> kQtValueOptions{"platform",      "platformpluginpath",
                                            "platformtheme", "plugin",
                                            "qmljsdebugger", "qwindowgeometry",
                                            "qwindowicon",   "qwindowtitle",
                                            "session",       "display",
                                            "geometry",      "name",
                                            "title",         "visual",
                                            "style",         "stylesheet"};
const std::set<std::string> kQtSwitches{"reverse", "widgetcount", "nograb", "dograb", "sync"};

// Platforms that need no display server.
bool headlessPlatform(const std::string& platform) {
  const std::string name = platform.substr(0, platform.find(':'));
  static const std::set<std::string> k{"offscreen", "minimal", "minimalegl",  "vnc",
                                       "linuxfb",   "eglfs",   "vkkhrdisplay"};
  return k.count(name) > 0;
}

bool canConnect(const std::string& path, bool abstract) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  const size_t offset = abstract ? 1 : 0;
  if (path.size() + offset >= sizeof addr.sun_path) {
    ::close(fd);
    return false;
  }
  std::memcpy(addr.sun_path + offset, path.data(), path.size());
  const socklen_t len =
      static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + offset + path.size());
  const bool ok = ::connect(fd, reinterpret_cast<const sockaddr*>(&addr), len) == 0;
  ::close(fd);
  return ok;
}

// An X display named ":N" (or "unix:N") is reachable when its local socket accepts a
// connection; remote displays are left to Qt.
bool xDisplayReachable(const std::string& display) {
  std::string rest = display;
  if (rest.rfind("unix:", 0) == 0) rest = rest.substr(4);
  if (rest.empty() || rest[0] != ':') return true;
  const std::string number =
      rest.substr(1, rest.find('.') == std::string::npos ? std::string::npos : rest.find('.') - 1);
  if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos) return true;
  const std::string socket = "/tmp/.X11-unix/X" + number;
  return canConnect(socket, true) || canConnect(socket, false);
}

// Why the window cannot open here, or "" when it can (as far as can be told before Qt).
std::string missingDisplay(const std::string& platformOption) {
  const char* env = std::getenv("QT_QPA_PLATFORM");
  const std::string platform = !platformOption.empty() ? platformOption : (env ? env : "");
  if (!platform.empty() && headlessPlatform(platform)) return "";
  const char* x = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  const bool hasX = x && *x, hasWayland = wayland && *wayland;
  const std::string name = platform.substr(0, platform.find(':'));
  if (name == "xcb" || (name.empty() && !hasWayland)) {
    if (!hasX) return "no display to open the desktop app on (DISPLAY is not set)";
    if (!xDisplayReachable(x))
      return std::string("no display to open the desktop app on (the X display ") + x +
             " does not answer)";
    return "";
  }
  if (name.rfind("wayland", 0) == 0 && !hasWayland)
    return "no display to open the desktop app on (WAYLAND_DISPLAY is not set)";
  return "";
}

}  // namespace

int runDesktop(int argc, char** argv) {
  std::string platformOption;
  bool clean = false;
  std::vector<std::string> files;
  std::vector<char*> qtArgs{argv[0]};  // what QApplication sees: the Qt options alone
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--clean-start" || a == "--reset") {
      clean = true;
      continue;
    }
    if (a.rfind("-", 0) != 0) {  // a file to open: a current field or a policy
      std::error_code ec;
      if (!std::filesystem::is_regular_file(a, ec)) {
        std::fprintf(stderr, "oceanrl: %s: no such file (nor a command)\n\n", a.c_str());
        printUsage(stderr);
        return 2;
      }
      files.push_back(a);
      continue;
    }
    qtArgs.push_back(argv[i]);
    // Qt spells its options with one dash or two.
    const std::string name = a.rfind("--", 0) == 0  ? a.substr(2)
                             : a.rfind("-", 0) == 0 ? a.substr(1)
                                                    : "";
    if (!name.empty() && kQtSwitches.count(name)) continue;
    if (!name.empty() && kQtValueOptions.count(name)) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "oceanrl: %s needs a value\n(see `oceanrl --help`)\n", a.c_str());
        return 2;
      }
      if (name == "platform") platformOption = argv[i + 1];
      qtArgs.push_back(argv[++i]);
      continue;
    }
    std::fprintf(stderr, "oceanrl: unknown option '%s'\n\n", a.c_str());
    printUsage(stderr);
    return 2;
  }
  if (const std::string why = missingDisplay(platformOption); !why.empty()) {
    std::fprintf(stderr,
                 "oceanrl: %s.\nRun a command instead, headless (`oceanrl --help` lists them), "
                 "or open the app under a display or with QT_QPA_PLATFORM=offscreen.\n\n",
                 why.c_str());
    printUsage(stderr);
    return 2;
  }
  int qtArgc = static_cast<int>(qtArgs.size());
  qtArgs.push_back(nullptr);
  QApplication app(qtArgc, qtArgs.data());
  initResources();
  QApplication::setOrganizationName("oceanrl");
  QApplication::setApplicationName("oceanrl");
  QApplication::setApplicationDisplayName("oceanrl");
  QApplication::setApplicationVersion(OCEANRL_VERSION);
  QApplication::setWindowIcon(QIcon(":/icons/oceanrl.svg"));
  QApplication::setDesktopFileName(QStringLiteral("io.github.oceanrl.OceanRL"));
  oceanrl::ui::AppStartOptions start;
  start.clean = clean;
  for (const std::string& f : files)
    start.files << QString::fromStdString(std::filesystem::absolute(f).string());
  std::unique_ptr<oceanrl::ui::MainWindow> window = oceanrl::ui::openAppWindow(start);
  const int rc = app.exec();
  oceanrl::ui::StartupGuard::finish();  // a clean exit, even while the last file still loads
  window.reset();
  if (oceanrl::ui::FieldLoader::abandonedLoads() > 0) {
    // A file read stuck inside the netCDF library: its thread cannot be joined, and the
    // library's exit handlers must not run beside it. The settings are written already.
    std::fflush(nullptr);
    std::_Exit(rc);
  }
  return rc;
}

}  // namespace oceanrl::cli
