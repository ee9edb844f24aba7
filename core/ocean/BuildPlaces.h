// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace oceanrl {

// Where the build found the sources (a build tree runs with the bundled data of its
// checkout) and where an install keeps its data and presets (CMAKE_INSTALL_FULL_DATADIR/oceanrl).
const char* buildSourceDir();
const char* buildInstallDataDir();

}  // namespace oceanrl
