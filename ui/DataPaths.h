// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QStringList>

namespace oceanrl::ui {

// The core's one resolver of bundled files (ocean/DataFiles.h) in Qt types, for the widgets.
// Threading: any thread.
QStringList dataDirectories();    // .../data
QStringList presetDirectories();  // .../resources/sweeps and share/oceanrl/sweeps

// The first data directory holding a file named `fileName`; empty if none does.
QString findDataFile(const QString& fileName);

// A data path of a config or study by the one rule of oceanrl::resolveDataFile: as given
// when it exists, else relative to `baseDir` (the study file's folder), else, for a bare
// file name or "data/NAME" only, the bundled file of that name; as given otherwise (the
// reader then reports the missing file by the name the user wrote).
QString resolveDataFile(const QString& path, const QString& baseDir);

// The bundled sweep studies (*.json in presetDirectories(), first of each name wins).
QStringList bundledPresets();

}  // namespace oceanrl::ui
