#include "PlotExport.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSvgGenerator>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <qcustomplot.h>

#include "TrainingPlots.h"
#include "io/RunFolder.h"

namespace oceanrl {
namespace ui {
namespace {

int gArgc = 1;
char gArgv0[] = "oceanrl";
char* gArgv[] = {gArgv0, nullptr};

}  // namespace

OffscreenApplication::OffscreenApplication() {
  if (QCoreApplication* existing = QCoreApplication::instance()) {
    ok_ = qobject_cast<QApplication*>(existing) != nullptr;
    if (!ok_) error_ = QStringLiteral("drawing plots needs a QApplication, not a QCoreApplication");
    return;
  }
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  app_ = std::make_unique<QApplication>(gArgc, gArgv);
  ok_ = true;
}

OffscreenApplication::~OffscreenApplication() = default;

bool savePlot(QCustomPlot* plot, const QString& path, QString* error, int width, int height,
              double scale) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  const int w = width > 0 ? width : plot->width();
  const int h = height > 0 ? height : plot->height();
  bool ok = false;
  if (suffix == "png") {
    ok = plot->savePng(path, w, h, scale);
  } else if (suffix == "pdf") {
    ok = plot->savePdf(path, w, h);
  } else if (suffix == "svg") {
    QFile probe(path);
    if (probe.open(QIODevice::WriteOnly)) {
      probe.close();
      QSvgGenerator gen;
      gen.setFileName(path);
      gen.setSize(QSize(w, h));
      gen.setViewBox(QRect(0, 0, w, h));
      gen.setTitle(QStringLiteral("oceanrl"));
      QCPPainter painter;
      if (painter.begin(&gen)) {
        plot->toPainter(&painter, w, h);
        painter.end();
        ok = true;
      }
    }
  } else {
    if (error) *error = QStringLiteral("unknown image format '%1': use .png, .svg or .pdf").arg(suffix);
    return false;
  }
  if (!ok && error) *error = QStringLiteral("could not write %1").arg(path);
  return ok;
}

bool writeLearningCurveCsv(const std::vector<EpisodeStats>& episodes, const QString& path,
                           QString* error, int optimalSteps) {
  try {
    writeEpisodesCsv(std::filesystem::path(path.toStdString()), episodes, optimalSteps);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

}  // namespace ui

bool writeTrainingPlots(const std::vector<EpisodeStats>& episodes, const QString& dir,
                        QString* error) {
  ui::OffscreenApplication app;
  if (!app.ok()) {
    if (error) *error = app.error();
    return false;
  }
  if (!QDir().mkpath(dir)) {
    if (error) *error = QStringLiteral("could not create %1").arg(dir);
    return false;
  }
  ui::TrainingPlots plots;
  plots.resize(1800, 520);
  plots.stepsPlot()->resize(900, 520);
  plots.returnPlot()->resize(900, 520);
  plots.setExpectedEpisodes(static_cast<int>(episodes.size()));
  plots.append(episodes);
  for (QCustomPlot* p : {plots.stepsPlot(), plots.returnPlot()}) {  // static figure: bolder mean
    QPen pen = p->graph(1)->pen();
    pen.setWidthF(2.0);
    p->graph(1)->setPen(pen);
  }
  plots.stepsCurve().updateRanges();
  plots.returnCurve().updateRanges();
  const QDir d(dir);
  for (const char* ext : {"png", "pdf", "svg"}) {
    if (!ui::savePlot(plots.stepsPlot(), d.filePath(QStringLiteral("steps.%1").arg(ext)), error,
                      900, 520))
      return false;
    if (!ui::savePlot(plots.returnPlot(), d.filePath(QStringLiteral("return.%1").arg(ext)), error,
                      900, 520))
      return false;
  }
  return true;
}

}  // namespace oceanrl
