// SPDX-License-Identifier: GPL-3.0-or-later
// The study figure drawn panel by panel: the same picture whatever order the panels come in,
// the one `writeSweepPlots` draws at once, and PNG, SVG and PDF files that other tools read
// (a PDF page of the figure's size, an SVG with its view box, a PNG of its pixels).
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <cmath>

#include "Errors.h"
#include "SweepPlots.h"

namespace oceanrl {
namespace {

SweepCurve curve(int point, const std::string& condition, const std::string& parameter,
                 const std::string& value, double level) {
  SweepCurve c;
  c.point = point;
  c.condition = condition;
  c.parameter = parameter;
  c.valueText = value;
  c.seeds = 3;
  for (int e = 0; e < 300; ++e) {
    c.meanSteps.push_back(level + 200.0 * std::exp(-e / 60.0) + 10.0 * std::sin(e / 7.0));
    c.sdSteps.push_back(15.0 + 5.0 * std::cos(e / 11.0));
    c.meanReturn.push_back(100.0 - c.meanSteps.back() / 4.0);
    c.sdReturn.push_back(4.0);
  }
  return c;
}

// Two conditions x two parameters x two values.
std::vector<SweepCurve> curves() {
  std::vector<SweepCurve> out;
  int point = 0;
  for (const std::string condition : {"surface", "5 m"})
    for (const std::string parameter : {"epsilon", "alpha"})
      for (const std::string value : {"0.1", "0.3"})
        out.push_back(curve(point, condition, parameter, value, 150.0 + 40.0 * point++));
  return out;
}

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

const QString kTitle = QStringLiteral("A study\nIts caption, long enough to be wrapped");

TEST(SweepFigure, PanelsInAnyOrderGiveTheFigureDrawnAtOnce) {
  QTemporaryDir dir;
  const std::vector<SweepCurve> all = curves();
  const StudyFigureLayout layout = figureLayoutOf(all);
  ASSERT_EQ(layout.conditions.size(), 2u);
  ASSERT_EQ(layout.parameters.size(), 2u);
  QString error;
  ASSERT_TRUE(writeSweepPlots(all, dir.filePath("atonce"), kTitle, &error)) << error.toStdString();
  {
    SweepFigure figure(layout, dir.filePath("reversed"), kTitle);
    for (int p = 3; p >= 0; --p)
      figure.addPanel(p / 2, p % 2, curvesOfPanel(all, layout, p / 2, p % 2));
    figure.write();
  }
  const QImage atOnce(dir.filePath("atonce.png")), reversed(dir.filePath("reversed.png"));
  ASSERT_FALSE(atOnce.isNull());
  EXPECT_EQ(atOnce.width(), 2 * 560);
  EXPECT_GT(atOnce.height(), 4 * 400);  // four cells and the title
  EXPECT_EQ(atOnce.convertToFormat(QImage::Format_RGB32),
            reversed.convertToFormat(QImage::Format_RGB32));
  // Every cell holds a drawing: a coloured curve somewhere in its middle band.
  for (int cell = 0; cell < 8; ++cell) {
    const int x0 = (cell % 2) * 560, y0 = atOnce.height() - 4 * 400 + (cell / 2) * 400;
    int coloured = 0;
    for (int y = y0 + 60; y < y0 + 360; y += 2)
      for (int x = x0 + 80; x < x0 + 540; x += 2) {
        const QColor c = atOnce.pixelColor(x, y);
        if (std::abs(c.red() - c.blue()) > 60 || std::abs(c.green() - c.red()) > 60) ++coloured;
      }
    EXPECT_GT(coloured, 100) << "cell " << cell;
  }
}

TEST(SweepFigure, WritesAPdfPageAndAnSvgOfTheFiguresSize) {
  QTemporaryDir dir;
  const std::vector<SweepCurve> all = curves();
  const StudyFigureLayout layout = figureLayoutOf(all);
  SweepFigure figure(layout, dir.filePath("plots/sweep"), kTitle);
  for (int p = 0; p < 4; ++p)
    figure.addPanel(p / 2, p % 2, curvesOfPanel(all, layout, p / 2, p % 2));
  EXPECT_FALSE(QFile::exists(dir.filePath("plots/sweep.png")));  // nothing before write()
  figure.write();
  const QByteArray pdf = readAll(dir.filePath("plots/sweep.pdf"));
  ASSERT_TRUE(pdf.startsWith("%PDF-"));
  EXPECT_TRUE(pdf.right(64).contains("%%EOF"));
  EXPECT_TRUE(pdf.contains(QStringLiteral("/MediaBox [0 0 %1.000000 %2.000000]")
                               .arg(figure.width())
                               .arg(figure.height())
                               .toLatin1()));
  const QByteArray svg = readAll(dir.filePath("plots/sweep.svg"));
  EXPECT_TRUE(svg.contains(
      QStringLiteral("viewBox=\"0 0 %1 %2\"").arg(figure.width()).arg(figure.height()).toLatin1()));
  EXPECT_TRUE(svg.trimmed().endsWith("</svg>"));
  EXPECT_TRUE(svg.contains("surface — steps vs "));  // a panel title, as text
  const QImage png(dir.filePath("plots/sweep.png"));
  EXPECT_EQ(png.size(), QSize(figure.width(), figure.height()));
  // No temporaries are left beside them.
  EXPECT_EQ(QDir(dir.filePath("plots")).entryList(QDir::Files | QDir::Hidden).size(), 3);
}

TEST(SweepFigure, AFolderThatCannotBeMadeIsOneMessage) {
  QTemporaryDir dir;
  QFile blocker(dir.filePath("plots"));
  ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));  // a file where the folder would go
  blocker.close();
  const std::vector<SweepCurve> all = curves();
  const StudyFigureLayout layout = figureLayoutOf(all);
  SweepFigure figure(layout, dir.filePath("plots/sweep"), kTitle);
  for (int p = 0; p < 4; ++p)
    figure.addPanel(p / 2, p % 2, curvesOfPanel(all, layout, p / 2, p % 2));
  try {
    figure.write();
    ADD_FAILURE() << "wrote into a file";
  } catch (const SettingsError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("plots: could not create ", 0), 0u) << e.what();
  }
  EXPECT_THROW(figure.addPanel(0, 0, {}), SettingsError);  // written (or failed): closed
}

TEST(SweepFigure, APanelOutsideTheGridIsRefused) {
  QTemporaryDir dir;
  const StudyFigureLayout layout = figureLayoutOf(curves());
  SweepFigure figure(layout, dir.filePath("sweep"), kTitle);
  EXPECT_THROW(figure.addPanel(2, 0, {}), SettingsError);
  EXPECT_THROW(figure.addPanel(0, -1, {}), SettingsError);
  EXPECT_THROW(SweepFigure(StudyFigureLayout{}, dir.filePath("none"), kTitle), SettingsError);
}

}  // namespace
}  // namespace oceanrl
