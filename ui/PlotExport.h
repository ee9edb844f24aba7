// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QImage>
#include <QString>
#include <memory>
#include <vector>

#include "rl/Episode.h"

class QCustomPlot;
class QApplication;

class QSvgGenerator;
class QIODevice;

namespace oceanrl {

// Writes the learning curves of a run to `dir`: steps.png and return.png (plus steps.pdf,
// steps.svg, return.pdf, return.svg), each the per-episode values with a 50-episode moving
// average, as the app draws them. Creates an offscreen QApplication for the call if the
// process has none (so `oceanrl train --plots` needs no display and no Qt setup); if a
// QCoreApplication that is not a QApplication exists, it fails with a message. Returns
// false with *error set (file not writable, ...). Call from the thread that owns the
// application (the main thread).
bool writeTrainingPlots(const std::vector<EpisodeStats>& episodes, const QString& dir,
                        QString* error);

namespace ui {

// Saves a plot as PNG, SVG or PDF, chosen by the file suffix (case-insensitive). width and
// height 0 = the widget's size. Returns false with *error set on failure.
// scale multiplies the pixel size of PNG output (2 = sharp on high-density screens).
bool savePlot(QCustomPlot* plot, const QString& path, QString* error, int width = 0, int height = 0,
              double scale = 1.0);

// The plot drawn for a PNG as savePlot draws it: width x height (0 = the widget's size)
// pixels times `scale`, tagged 96 dpi; a null image if it cannot be drawn. GUI thread.
QImage plotImage(QCustomPlot* plot, int width = 0, int height = 0, double scale = 1.0);
// Tags `image` 96 dpi, as QCustomPlot's PNG export does.
void tagScreenDpi(QImage* image);
// Sets `svg` up to write a w x h pixel picture (view box and size) to `device`.
void setUpSvg(QSvgGenerator* svg, QIODevice* device, int w, int h);
// Qt's PDF writer does not report a write that failed (a full disk): a complete PDF ends
// with its trailer. `tail` is the PDF's last bytes (64 are enough).
bool pdfEndsWithTrailer(const QByteArray& tail);
// Encodes `image` as PNG and writes it to `path` as savePlot does (whole or not at all).
// Any thread (it touches no widget). `quality` as QImage::save (-1: zlib's default level;
// 80: its fastest). Returns false with *error set on failure.
bool savePngImage(const QImage& image, const QString& path, QString* error, int quality = -1);

// The run's episodes.csv, written by the same code as `oceanrl train` (io/RunFolder.h):
// episode,steps,return,reached_goal,end_lon,end_lat,optimality_gap. The gap column is
// steps / optimalSteps for episodes that reach the goal, empty when optimalSteps <= 0.
bool writeLearningCurveCsv(const std::vector<EpisodeStats>& episodes, const QString& path,
                           QString* error, int optimalSteps = -1);

// Makes sure a QApplication exists for offscreen drawing: if none does, sets
// QT_QPA_PLATFORM=offscreen (unless the variable is already set) and creates one that lives
// as long as this object. Threading: main thread only.
class OffscreenApplication {
 public:
  OffscreenApplication();
  ~OffscreenApplication();
  bool ok() const { return ok_; }
  const QString& error() const { return error_; }

 private:
  std::unique_ptr<QApplication> app_;
  bool ok_ = false;
  QString error_;
};

}  // namespace ui
}  // namespace oceanrl
