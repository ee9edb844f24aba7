// SPDX-License-Identifier: GPL-3.0-or-later
#include "PlotExport.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFontMetrics>
#include <QImage>
#include <QSvgGenerator>
#include <algorithm>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "Errors.h"
#include "HeadlessQt.h"
#include "MapView.h"
#include "TrainingPlots.h"
#include "io/AtomicFile.h"
#include "io/RunFolder.h"
#include "map/VectorColorMap.h"

namespace oceanrl {
namespace ui {
namespace {

// pdfEndsWithTrailer of a PDF file.
bool completePdf(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  const std::streamoff size = in.tellg();
  if (!in || size < 16) return false;
  const std::streamoff n = std::min<std::streamoff>(size, 64);
  QByteArray tail(static_cast<qsizetype>(n), '\0');
  in.seekg(size - n);
  in.read(tail.data(), n);
  return in && pdfEndsWithTrailer(tail);
}

// `text`'s parts (joined by " · ") on as many lines as it takes for each to fit in `width`
// pixels of `font`: a text element's row is one line high unless the text says otherwise,
// so a long caption, wrapped by Qt, lost its first and last lines to the row's clip.
QString wrapCaption(const QString& text, const QFont& font, int width) {
  const QString separator = QStringLiteral("  ·  ");
  const QFontMetrics fm(font);
  QStringList lines;
  for (const QString& part : text.split(separator)) {
    if (!lines.isEmpty() && fm.horizontalAdvance(lines.back() + separator + part) <= width)
      lines.back() += separator + part;
    else
      lines << part;
  }
  return lines.join('\n');
}

// A map is exported with its caption (file, hour, depth, mission, gap) in a row under it,
// for the time of the export only, wrapped to the row's width in an export `width` wide.
class ExportCaption {
 public:
  ExportCaption(QCustomPlot* plot, int width) : plot_(plot) {
    const auto* map = qobject_cast<const MapView*>(plot);
    const QString text = map ? map->caption() : QString();
    if (text.isEmpty()) return;
    const QFont font(plot->font().family(), plot->font().pointSize());
    row_ = plot->plotLayout()->rowCount();
    plot->plotLayout()->insertRow(row_);
    caption_ = new QCPTextElement(plot, QString(), font);
    caption_->setMargins(QMargins(6, 2, 6, 4));
    plot->plotLayout()->addElement(row_, 0, caption_);
    // The row's width at the export's width, laid out with the caption empty: the text is
    // wrapped to it.
    const QRect viewport = plot->viewport();
    plot->setViewport(QRect(0, 0, width, std::max(1, plot->height())));
    for (auto phase :
         {QCPLayoutElement::upPreparation, QCPLayoutElement::upMargins, QCPLayoutElement::upLayout})
      plot->plotLayout()->update(phase);
    const int available = caption_->rect().width() - 2;
    plot->setViewport(viewport);
    caption_->setText(wrapCaption(text, font, available));
    caption_->setTextColor(QColor(40, 40, 40));
  }
  ~ExportCaption() {
    if (!caption_) return;
    plot_->plotLayout()->remove(caption_);
    plot_->plotLayout()->simplify();
    plot_->QCustomPlot::replot(QCustomPlot::rpQueuedReplot);
  }
  ExportCaption(const ExportCaption&) = delete;
  ExportCaption& operator=(const ExportCaption&) = delete;

 private:
  QCustomPlot* plot_;
  QCPTextElement* caption_ = nullptr;
  int row_ = 0;
};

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
  prepareHeadlessQt();  // a private XDG_RUNTIME_DIR when none is set
  app_ = std::make_unique<QApplication>(gArgc, gArgv);
  ok_ = true;
}

OffscreenApplication::~OffscreenApplication() = default;

bool savePlot(QCustomPlot* plot, const QString& path, QString* error, int width, int height,
              double scale) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix != "png" && suffix != "pdf" && suffix != "svg") {
    if (error)
      *error = QStringLiteral("unknown image format '%1': use .png, .svg or .pdf").arg(suffix);
    return false;
  }
  const int w = width > 0 ? width : plot->width();
  const int h = height > 0 ? height : plot->height();
  // Written to a temporary file beside `path` and renamed over it (io/AtomicFile.h): a
  // failed export never leaves half an image or destroys the previous one. PNG and SVG are
  // encoded in memory first, so a full disk is reported with its reason (and libpng does
  // not print its own error).
  plot->setProperty(kDrawingIncomplete, false);
  if (suffix == "png") {
    const QImage image = plotImage(plot, w, h, scale);
    if (plot->property(kDrawingIncomplete).toBool()) {
      if (error)
        *error =
            QStringLiteral("could not draw %1: not enough memory for the map's image").arg(path);
      return false;
    }
    return savePngImage(image, path, error);
  }
  const std::filesystem::path file(path.toStdString());
  const ExportCaption caption(plot, w);
  // A part that could not be drawn for want of memory (map/VectorColorMap.h) fails the
  // export: never a picture without its map.
  auto requireWhole = [&] {
    if (plot->property(kDrawingIncomplete).toBool())
      throw SettingsError("could not draw " + path.toStdString() +
                          ": not enough memory for the map's image");
  };
  try {
    if (suffix == "pdf") {
      writeFileAtomically(file, [&](const std::filesystem::path& tmp) {
        const bool ok =
            plot->savePdf(QString::fromStdString(tmp.string()), w, h) && completePdf(tmp);
        requireWhole();
        return ok;
      });
      return true;
    }
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    bool drawn = false;
    QSvgGenerator gen;
    setUpSvg(&gen, &buffer, w, h);
    QCPPainter painter;
    if (painter.begin(&gen)) {
      plot->toPainter(&painter, w, h);
      drawn = painter.end();
    }
    if (!drawn) {
      if (error) *error = QStringLiteral("could not draw %1").arg(path);
      return false;
    }
    requireWhole();
    writeBytesAtomically(file, std::string_view(bytes.constData(), bytes.size()));
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

QImage plotImage(QCustomPlot* plot, int width, int height, double scale) {
  const int w = width > 0 ? width : plot->width();
  const ExportCaption caption(plot, w);
  // As QCustomPlot::savePng: the pixmap at `scale`, tagged 96 dpi.
  QImage image = plot->toPixmap(w, height > 0 ? height : plot->height(), scale).toImage();
  tagScreenDpi(&image);
  return image;
}

void tagScreenDpi(QImage* image) {
  const int dotsPerMeter = static_cast<int>(96 / 0.0254);
  image->setDotsPerMeterX(dotsPerMeter);
  image->setDotsPerMeterY(dotsPerMeter);
}

void setUpSvg(QSvgGenerator* svg, QIODevice* device, int w, int h) {
  svg->setOutputDevice(device);
  svg->setSize(QSize(w, h));
  svg->setViewBox(QRect(0, 0, w, h));
  svg->setTitle(QStringLiteral("oceanrl"));
}

bool pdfEndsWithTrailer(const QByteArray& tail) { return tail.right(64).contains("%%EOF"); }

bool savePngImage(const QImage& image, const QString& path, QString* error, int quality) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (image.isNull() || !image.save(&buffer, "PNG", quality)) {
    if (error) *error = QStringLiteral("could not draw %1").arg(path);
    return false;
  }
  try {
    writeBytesAtomically(std::filesystem::path(path.toStdString()),
                         std::string_view(bytes.constData(), bytes.size()));
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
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
