// `oceanrl` with no arguments: the desktop window on the bundled Southern California Bight
// field (or the last file opened).
#include <QApplication>
#include <QIcon>

#include "Commands.h"
#include "MainWindow.h"

// Resources of the static oceanrl_ui library must be registered by the program.
static void initResources() { Q_INIT_RESOURCE(resources); }

namespace oceanrl::cli {

int runDesktop(int argc, char** argv) {
  QApplication app(argc, argv);
  initResources();
  QApplication::setOrganizationName("oceanrl");
  QApplication::setApplicationName("oceanrl");
  QApplication::setApplicationDisplayName("oceanrl");
  QApplication::setApplicationVersion(OCEANRL_VERSION);
  QApplication::setWindowIcon(QIcon(":/icons/oceanrl.svg"));
  oceanrl::ui::MainWindow window;
  window.loadSettings();
  window.show();
  return app.exec();
}

}  // namespace oceanrl::cli
