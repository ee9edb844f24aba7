// SPDX-License-Identifier: GPL-3.0-or-later
#include "SweepPlots.h"

#include <qcustomplot.h>

#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <algorithm>
#include <exception>
#include <filesystem>
#include <map>
#include <string_view>
#include <system_error>
#include <thread>

#include "Errors.h"
#include "PlotExport.h"
#include "io/AtomicFile.h"

namespace oceanrl {
namespace {

constexpr int kPanelWidth = 560;  // pixels of one panel of a study figure
constexpr int kCellHeight = 400;  // and of each of its two cells

QString parameterLabel(const std::string& name) {
  if (name == "epsilon") return QStringLiteral("ε");
  if (name == "alpha") return QStringLiteral("α");
  if (name == "lambda") return QStringLiteral("λ");
  if (name == "gamma") return QStringLiteral("γ");
  return QString::fromStdString(name);
}

// Distinct, colour-blind-friendly colours (Okabe-Ito), cycled.
QColor valueColor(int k) {
  static const QColor kColors[] = {QColor(0, 114, 178),   QColor(213, 94, 0),  QColor(0, 158, 115),
                                   QColor(204, 121, 167), QColor(230, 159, 0), QColor(86, 180, 233),
                                   QColor(0, 0, 0),       QColor(240, 228, 66)};
  return kColors[k % 8];
}

// The title row: the first line of `title` in bold, the rest (a caption) below it, wrapped at
// word breaks to the figure's width.
class FigureHeader {
 public:
  FigureHeader(const QString& title, int columns) {
    plot_.setAutoAddPlottableToLegend(false);
    plot_.plotLayout()->clear();
    const QFont base = plot_.font();
    const QFont titleFont(base.family(), base.pointSize() + 3, QFont::Bold);
    QString caption;
    int lineLength = 0;
    const int limit = 60 * std::max(1, columns);
    for (const QString& word :
         title.section(QLatin1Char('\n'), 1).split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
      if (lineLength > 0 && lineLength + word.size() > limit) {
        caption += QLatin1Char('\n');
        lineLength = 0;
      } else if (lineLength > 0) {
        caption += QLatin1Char(' ');
      }
      caption += word;
      lineLength += static_cast<int>(word.size()) + 1;
    }
    auto* headline = new QCPTextElement(&plot_, title.section(QLatin1Char('\n'), 0, 0), titleFont);
    plot_.plotLayout()->addElement(0, 0, headline);
    height_ = static_cast<const QCPLayoutElement*>(headline)->minimumOuterSizeHint().height();
    if (!caption.isEmpty()) {
      auto* text = new QCPTextElement(&plot_, caption, base);
      plot_.plotLayout()->addElement(1, 0, text);
      height_ += static_cast<const QCPLayoutElement*>(text)->minimumOuterSizeHint().height();
    }
  }
  int height() const { return height_; }
  QCustomPlot* plot() { return &plot_; }

 private:
  QCustomPlot plot_;
  int height_ = 0;
};

// One cell of the figure: a panel's steps (metric 0) or return (1) per episode, one curve per
// point, the mean over seeds with a band of +-1 sd, smoothed.
void buildCell(QCustomPlot* plot, const QString& condition, const std::string& parameter,
               int metric, const std::vector<SweepCurve>& curves, int smoothing) {
  plot->setAutoAddPlottableToLegend(false);
  plot->plotLayout()->clear();
  const QFont base = plot->font();
  const QFont panelFont(base.family(), base.pointSize() + 1, QFont::Bold);
  const QString panelTitle =
      QStringLiteral("%1 — %2 vs %3")
          .arg(condition, metric == 0 ? QStringLiteral("steps") : QStringLiteral("return"),
               parameterLabel(parameter));
  plot->plotLayout()->addElement(0, 0, new QCPTextElement(plot, panelTitle, panelFont));
  auto* rect = new QCPAxisRect(plot);
  plot->plotLayout()->addElement(1, 0, rect);
  plot->plotLayout()->setRowStretchFactor(0, 0.01);
  QCPAxis* xa = rect->axis(QCPAxis::atBottom);
  QCPAxis* ya = rect->axis(QCPAxis::atLeft);
  xa->setLabel(QStringLiteral("Episode"));
  ya->setLabel(metric == 0 ? QStringLiteral("Steps per episode")
                           : QStringLiteral("Return per episode"));
  for (QCPAxis* a : {xa, ya}) a->grid()->setPen(QPen(QColor(225, 225, 225)));
  auto* legend = new QCPLegend;
  rect->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignRight);
  legend->setLayer(QStringLiteral("legend"));
  legend->setBrush(QColor(255, 255, 255, 210));
  legend->setBorderPen(QPen(QColor(180, 180, 180)));
  QFont legendFont = base;
  legendFont.setPointSize(std::max(6, base.pointSize() - 1));
  legend->setFont(legendFont);

  double lo = 0, hi = 0, maxEpisode = 1;
  bool any = false;
  int k = 0;
  for (const SweepCurve& c : curves) {
    const auto& mean = metric == 0 ? c.meanSteps : c.meanReturn;
    const auto& sd = metric == 0 ? c.sdSteps : c.sdReturn;
    const std::vector<double> m = movingAverage(mean, smoothing);
    const std::vector<double> s = movingAverage(sd, smoothing);
    // One point per pixel of the panel's width is drawn (and the last episode): the curves
    // are moving averages over `smoothing` episodes, so more points add nothing to see but
    // cost drawing time and file size (30000 episodes in a vector file).
    const size_t every = std::max<size_t>(1, (m.size() + kPanelWidth - 1) / kPanelWidth);
    QVector<double> x, y, yLo, yHi;
    for (size_t e = 0; e < m.size(); ++e) {
      lo = any ? std::min(lo, m[e] - s[e]) : m[e] - s[e];
      hi = any ? std::max(hi, m[e] + s[e]) : m[e] + s[e];
      any = true;
      if (e % every != 0 && e + 1 != m.size()) continue;
      x.push_back(static_cast<double>(e + 1));
      y.push_back(m[e]);
      yLo.push_back(m[e] - s[e]);
      yHi.push_back(m[e] + s[e]);
    }
    maxEpisode = std::max(maxEpisode, static_cast<double>(m.size()));
    const QColor color = valueColor(k++);
    QColor band = color;
    band.setAlpha(45);
    QCPGraph* lower = plot->addGraph(xa, ya);
    lower->setData(x, yLo, true);
    lower->setPen(Qt::NoPen);
    QCPGraph* upper = plot->addGraph(xa, ya);
    upper->setData(x, yHi, true);
    upper->setPen(Qt::NoPen);
    upper->setBrush(band);
    upper->setChannelFillGraph(lower);
    QCPGraph* line = plot->addGraph(xa, ya);
    line->setData(x, y, true);
    line->setPen(QPen(color, 1.8));
    line->setName(QStringLiteral("%1 = %2 (%3 seeds)")
                      .arg(parameterLabel(c.parameter), QString::fromStdString(c.valueText))
                      .arg(c.seeds));
    legend->addItem(new QCPPlottableLegendItem(legend, line));
  }
  xa->setRange(0, maxEpisode);
  if (any) {
    const double pad = 0.04 * std::max(hi - lo, 1e-9);
    // Steps: the early episodes of a bad setting reach the step limit; clipping the axis at
    // zero keeps the band from wandering below where no episode can be.
    ya->setRange(metric == 0 ? std::max(0.0, lo - pad) : lo - pad, hi + pad);
  }
}

[[noreturn]] void fail(const QString& reason) {
  throw SettingsError("plots: " + reason.toStdString());
}

}  // namespace

struct SweepFigure::Canvas {
  QImage image;
  QByteArray svgBytes, pdfBytes;
  QBuffer svgBuffer{&svgBytes}, pdfBuffer{&pdfBytes};
  QSvgGenerator svg;
  std::unique_ptr<QPdfWriter> pdf;
  QCPPainter imagePainter, svgPainter, pdfPainter;
};

SweepFigure::SweepFigure(const StudyFigureLayout& layout, const QString& basePath,
                         const QString& title, int smoothing)
    : layout_(layout), basePath_(basePath), smoothing_(smoothing) {
  if (!app_.ok()) fail(app_.error());
  if (layout_.conditions.empty() || layout_.parameters.empty())
    fail(QStringLiteral("no finished runs to plot"));
  const int columns = static_cast<int>(layout_.parameters.size());
  const int rows = 2 * static_cast<int>(layout_.conditions.size());
  FigureHeader header(title, columns);
  headerHeight_ = header.height();
  width_ = kPanelWidth * columns;
  height_ = headerHeight_ + kCellHeight * rows;
  canvas_ = std::make_unique<Canvas>();
  Canvas& c = *canvas_;
  // As QCustomPlot::savePng: white, tagged 96 dpi.
  c.image = QImage(width_, height_, QImage::Format_RGB32);
  if (c.image.isNull())
    fail(QStringLiteral("no memory for a %1 x %2 image").arg(width_).arg(height_));
  c.image.fill(Qt::white);
  ui::tagScreenDpi(&c.image);
  c.svgBuffer.open(QIODevice::WriteOnly);
  ui::setUpSvg(&c.svg, &c.svgBuffer, width_, height_);
  // As QCustomPlot::savePdf: a page of width x height points, drawn in pixels (96 dpi).
  c.pdfBuffer.open(QIODevice::WriteOnly);
  c.pdf = std::make_unique<QPdfWriter>(&c.pdfBuffer);
  c.pdf->setResolution(96);
  c.pdf->setCreator(QString());
  c.pdf->setPageLayout(QPageLayout(
      QPageSize(QSizeF(width_, height_), QPageSize::Point, QString(), QPageSize::ExactMatch),
      QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
  if (!c.imagePainter.begin(&c.image) || !c.svgPainter.begin(&c.svg) ||
      !c.pdfPainter.begin(c.pdf.get()))
    fail(QStringLiteral("could not draw %1").arg(basePath_));
  for (QCPPainter* p : {&c.imagePainter, &c.svgPainter, &c.pdfPainter})
    p->setMode(QCPPainter::pmNoCaching);
  c.pdfPainter.setMode(QCPPainter::pmVectorized);
  c.pdfPainter.setWindow(QRect(0, 0, width_, height_));
  paint(header.plot(), 0, 0, width_, headerHeight_);
}

SweepFigure::~SweepFigure() = default;

void SweepFigure::paint(QCustomPlot* plot, int x, int y, int w, int h) {
  Canvas& c = *canvas_;
  for (QCPPainter* p : {&c.imagePainter, &c.svgPainter, &c.pdfPainter}) {
    p->save();
    p->translate(x, y);
    plot->toPainter(p, w, h);
    p->restore();
  }
}

void SweepFigure::addPanel(int condition, int parameter, const std::vector<SweepCurve>& curves) {
  if (!canvas_) fail(QStringLiteral("the figure %1 is already written").arg(basePath_));
  const int columns = static_cast<int>(layout_.parameters.size());
  if (condition < 0 || condition >= static_cast<int>(layout_.conditions.size()) || parameter < 0 ||
      parameter >= columns)
    fail(QStringLiteral("no panel %1, %2 in the figure").arg(condition).arg(parameter));
  for (int metric = 0; metric < 2; ++metric) {
    QCustomPlot cell;
    buildCell(&cell, QString::fromStdString(layout_.conditions[condition]),
              layout_.parameters[parameter], metric, curves, smoothing_);
    paint(&cell, kPanelWidth * parameter, headerHeight_ + kCellHeight * (2 * condition + metric),
          kPanelWidth, kCellHeight);
  }
}

void SweepFigure::write() {
  if (!canvas_) fail(QStringLiteral("the figure %1 is already written").arg(basePath_));
  const std::unique_ptr<Canvas> c = std::move(canvas_);
  const QString dir = QFileInfo(basePath_).absolutePath();
  if (!QDir().mkpath(dir)) fail(QStringLiteral("could not create %1").arg(dir));
  // The PNG is compressed and written on another thread while this one finishes the SVG and
  // the PDF (which compresses its page) and writes them; each file is written whole beside
  // and renamed into place (io/AtomicFile.h). The PNG is compressed at zlib's fastest level
  // (quality 80): 0.09 s against 0.16 s for fig7's, a file 12% larger.
  QString pngError;
  bool pngWritten = false;
  std::thread png;
  auto writePng = [&] {
    pngWritten = ui::savePngImage(c->image, QStringLiteral("%1.png").arg(basePath_), &pngError, 80);
  };
  if (c->imagePainter.end()) {
    try {
      png = std::thread(writePng);
    } catch (const std::system_error&) {
      writePng();  // no thread to spare (a memory or thread limit): written first
    }
  } else {
    pngError = QStringLiteral("could not draw %1.png").arg(basePath_);
  }
  const bool drawn = c->svgPainter.end() & c->pdfPainter.end();
  c->pdf.reset();  // flushes the PDF's last objects and trailer
  std::exception_ptr error;
  try {
    if (!drawn || !ui::pdfEndsWithTrailer(c->pdfBytes))
      fail(QStringLiteral("could not draw %1").arg(basePath_));
    for (const auto& [ext, bytes] :
         {std::pair{"svg", &c->svgBytes}, std::pair{"pdf", &c->pdfBytes}})
      writeBytesAtomically(
          std::filesystem::path(
              QStringLiteral("%1.%2").arg(basePath_, QString::fromLatin1(ext)).toStdString()),
          std::string_view(bytes->constData(), bytes->size()));
  } catch (...) {
    error = std::current_exception();
  }
  if (png.joinable()) png.join();
  if (error) std::rethrow_exception(error);
  if (!pngWritten) fail(pngError);
}

bool writeSweepPlots(const std::vector<SweepCurve>& curves, const QString& basePath,
                     const QString& title, QString* error, int smoothing) {
  try {
    if (curves.empty()) fail(QStringLiteral("no finished runs to plot"));
    const StudyFigureLayout layout = figureLayoutOf(curves);
    SweepFigure figure(layout, basePath, title, smoothing);
    for (int c = 0; c < static_cast<int>(layout.conditions.size()); ++c)
      for (int k = 0; k < static_cast<int>(layout.parameters.size()); ++k)
        figure.addPanel(c, k, curvesOfPanel(curves, layout, c, k));
    figure.write();
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

QString studyPanelLabel(const SweepPoint& p) {
  const QString condition = QString::fromStdString(p.condition);
  if (p.parameter.empty()) return condition;
  return QStringLiteral("%1: %2").arg(condition, QString::fromStdString(p.parameter));
}

void drawStudyPanel(QCustomPlot* plot, const SweepPlan& plan, const QString& panel,
                    const std::vector<SweepCurve>& finished,
                    const std::vector<std::vector<LiveSample>>& live) {
  plot->clearGraphs();
  int colour = 0;
  double xMax = 1.0, yMin = 1e300, yMax = -1e300;
  for (const SweepPoint& p : plan.points()) {
    if (studyPanelLabel(p) != panel) continue;
    QVector<double> x, y;
    const auto curve = std::find_if(finished.begin(), finished.end(),
                                    [&](const SweepCurve& c) { return c.point == p.index; });
    if (curve != finished.end()) {
      // Finished: the mean over seeds per episode, smoothed as the study figure.
      const int window =
          std::max(1, std::min<int>(50, static_cast<int>(curve->meanSteps.size()) / 4));
      const std::vector<double> smooth = movingAverage(curve->meanSteps, window);
      for (size_t k = 0; k < smooth.size(); ++k) {
        x.push_back(static_cast<double>(k + 1));
        y.push_back(smooth[k]);
      }
    } else {
      // Live: mean over the seeds reported so far of the mean steps of their last 100.
      std::map<int, std::pair<double, int>> byEpisode;
      for (const int run : plan.runsOfPoint(p.index))
        for (const LiveSample& s : live[run]) {
          auto& [sum, n] = byEpisode[s.episode];
          sum += s.meanSteps;
          ++n;
        }
      for (const auto& [episode, acc] : byEpisode) {
        x.push_back(episode);
        y.push_back(acc.first / acc.second);
      }
    }
    QCPGraph* g = plot->addGraph();
    g->setName(p.parameter.empty() ? QString::fromStdString(p.condition)
                                   : QStringLiteral("%1 = %2").arg(
                                         QString::fromStdString(p.parameter),
                                         QString::fromStdString(sweepValueText(p.value))));
    g->setPen(QPen(valueColor(colour++), 1.5));
    g->setData(x, y, true);
    for (double v : y) yMin = std::min(yMin, v), yMax = std::max(yMax, v);
    xMax = std::max<double>(xMax, p.settings.learner.episodes);
  }
  plot->yAxis->setLabel(finished.empty() ? QObject::tr("Mean steps (last 100)")
                                         : QObject::tr("Mean steps (smoothed)"));
  plot->xAxis->setRange(0, xMax * 1.01);
  if (yMax >= yMin) {
    const double pad = std::max(1.0, 0.05 * (yMax - yMin));
    plot->yAxis->setRange(std::max(0.0, yMin - pad), yMax + pad);
  }
  plot->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace oceanrl
