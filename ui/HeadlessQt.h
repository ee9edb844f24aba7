// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace oceanrl::ui {

// Before a QApplication is made for drawing without a window (`render`, the plots of
// `train`, `sweep` and `merge`): without a display the platform is "offscreen", and without
// XDG_RUNTIME_DIR (a headless session, a cron job, a cluster node) it is set to a private
// folder of this user (/tmp/oceanrl-runtime-UID, mode 0700), so Qt does not print
// "QStandardPaths: XDG_RUNTIME_DIR not set" on every run. A runtime folder that is given
// is left alone, so Qt's own warnings about it (wrong owner or mode) still show.
void prepareHeadlessQt();

}  // namespace oceanrl::ui
