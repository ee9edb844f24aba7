// SPDX-License-Identifier: GPL-3.0-or-later
#include "SweepPlots.h"

#include <qcustomplot.h>

#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <map>
#include <thread>

#include "PlotExport.h"

namespace oceanrl {
namespace {

constexpr int kPanelWidth = 560;  // pixels of one panel of a study figure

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

template <typename T>
void addUnique(std::vector<T>* v, const T& x) {
  if (std::find(v->begin(), v->end(), x) == v->end()) v->push_back(x);
}

}  // namespace

bool writeSweepPlots(const std::vector<SweepCurve>& curves, const QString& basePath,
                     const QString& title, QString* error, int smoothing) {
  ui::OffscreenApplication app;
  if (!app.ok()) {
    if (error) *error = app.error();
    return false;
  }
  if (curves.empty()) {
    if (error) *error = QStringLiteral("no finished runs to plot");
    return false;
  }
  const QString dir = QFileInfo(basePath).absolutePath();
  if (!QDir().mkpath(dir)) {
    if (error) *error = QStringLiteral("could not create %1").arg(dir);
    return false;
  }
  std::vector<std::string> parameters, conditions;
  for (const SweepCurve& c : curves) {
    addUnique(&parameters, c.parameter);
    addUnique(&conditions, c.condition);
  }
  const int columns = static_cast<int>(parameters.size());
  const int rows = 2 * static_cast<int>(conditions.size());

  QCustomPlot plot;
  plot.setAutoAddPlottableToLegend(false);
  plot.plotLayout()->clear();
  const QFont base = plot.font();
  QFont titleFont(base.family(), base.pointSize() + 3, QFont::Bold);
  QFont panelFont(base.family(), base.pointSize() + 1, QFont::Bold);
  // First line of `title` in bold, the rest (a caption) below it, wrapped at word breaks.
  const QString headline = title.section(QLatin1Char('\n'), 0, 0);
  QString caption;
  int lineLength = 0;
  for (const QString& word :
       title.section(QLatin1Char('\n'), 1).split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
    const int limit = 60 * std::max(1, static_cast<int>(parameters.size()));
    if (lineLength > 0 && lineLength + word.size() > limit) {
      caption += QLatin1Char('\n');
      lineLength = 0;
    } else if (lineLength > 0) {
      caption += QLatin1Char(' ');
    }
    caption += word;
    lineLength += static_cast<int>(word.size()) + 1;
  }
  plot.plotLayout()->addElement(0, 0, new QCPTextElement(&plot, headline, titleFont));
  int row = 1;
  if (!caption.isEmpty())
    plot.plotLayout()->addElement(row++, 0, new QCPTextElement(&plot, caption, base));
  auto* grid = new QCPLayoutGrid;
  plot.plotLayout()->addElement(row, 0, grid);
  for (int r = 0; r < row; ++r) plot.plotLayout()->setRowStretchFactor(r, 0.01);

  for (int ci = 0; ci < static_cast<int>(conditions.size()); ++ci) {
    for (int metric = 0; metric < 2; ++metric) {
      const int row = 2 * ci + metric;
      for (int pi = 0; pi < columns; ++pi) {
        auto* cellLayout = new QCPLayoutGrid;
        grid->addElement(row, pi, cellLayout);
        const QString panelTitle =
            QStringLiteral("%1 — %2 vs %3")
                .arg(QString::fromStdString(conditions[ci]),
                     metric == 0 ? QStringLiteral("steps") : QStringLiteral("return"),
                     parameterLabel(parameters[pi]));
        cellLayout->addElement(0, 0, new QCPTextElement(&plot, panelTitle, panelFont));
        auto* rect = new QCPAxisRect(&plot);
        cellLayout->addElement(1, 0, rect);
        cellLayout->setRowStretchFactor(0, 0.01);
        rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("Episode"));
        rect->axis(QCPAxis::atLeft)
            ->setLabel(metric == 0 ? QStringLiteral("Steps per episode")
                                   : QStringLiteral("Return per episode"));
        for (QCPAxis* a : {rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft)})
          a->grid()->setPen(QPen(QColor(225, 225, 225)));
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
          if (c.condition != conditions[ci] || c.parameter != parameters[pi]) continue;
          const auto& mean = metric == 0 ? c.meanSteps : c.meanReturn;
          const auto& sd = metric == 0 ? c.sdSteps : c.sdReturn;
          const std::vector<double> m = movingAverage(mean, smoothing);
          const std::vector<double> s = movingAverage(sd, smoothing);
          // One point per pixel of the panel's width is drawn (and the last episode): the
          // curves are moving averages over `smoothing` episodes, so more points add nothing
          // to see but cost drawing time and file size (30000 episodes in a vector file).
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
          QCPAxis* xa = rect->axis(QCPAxis::atBottom);
          QCPAxis* ya = rect->axis(QCPAxis::atLeft);
          QCPGraph* lower = plot.addGraph(xa, ya);
          lower->setData(x, yLo, true);
          lower->setPen(Qt::NoPen);
          QCPGraph* upper = plot.addGraph(xa, ya);
          upper->setData(x, yHi, true);
          upper->setPen(Qt::NoPen);
          upper->setBrush(band);
          upper->setChannelFillGraph(lower);
          QCPGraph* line = plot.addGraph(xa, ya);
          line->setData(x, y, true);
          line->setPen(QPen(color, 1.8));
          line->setName(QStringLiteral("%1 = %2 (%3 seeds)")
                            .arg(parameterLabel(c.parameter), QString::fromStdString(c.valueText))
                            .arg(c.seeds));
          legend->addItem(new QCPPlottableLegendItem(legend, line));
        }
        rect->axis(QCPAxis::atBottom)->setRange(0, maxEpisode);
        if (any) {
          const double pad = 0.04 * std::max(hi - lo, 1e-9);
          // Steps: the early episodes of a bad setting reach the step limit; clipping the
          // axis at zero keeps the band from wandering below where no episode can be.
          rect->axis(QCPAxis::atLeft)
              ->setRange(metric == 0 ? std::max(0.0, lo - pad) : lo - pad, hi + pad);
        }
      }
    }
  }
  const int width = kPanelWidth * columns, height = 400 * rows + 110;
  plot.resize(width, height);
  // No replot: each export lays the plot out and draws it itself.
  // The PNG is drawn here, then compressed and written on another thread while this one
  // draws the SVG and the PDF (drawing needs the plot, which lives on this thread).
  const QImage image = ui::plotImage(&plot, width, height);
  QString pngError;
  bool pngWritten = false;
  std::thread png([&] {
    pngWritten = ui::savePngImage(image, QStringLiteral("%1.png").arg(basePath), &pngError);
  });
  bool ok = true;
  for (const char* ext : {"svg", "pdf"})
    if (ok && !ui::savePlot(&plot, QStringLiteral("%1.%2").arg(basePath, QString::fromLatin1(ext)),
                            error, width, height))
      ok = false;
  png.join();
  if (!pngWritten) {
    if (error) *error = pngError;
    return false;
  }
  return ok;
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
  plot->yAxis->setLabel(finished.empty() ? QObject::tr("Mean steps, last 100 episodes")
                                         : QObject::tr("Mean steps per episode (smoothed)"));
  plot->xAxis->setRange(0, xMax * 1.01);
  if (yMax >= yMin) {
    const double pad = std::max(1.0, 0.05 * (yMax - yMin));
    plot->yAxis->setRange(std::max(0.0, yMin - pad), yMax + pad);
  }
  plot->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace oceanrl
