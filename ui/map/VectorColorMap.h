// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <qcustomplot.h>

namespace oceanrl::ui {

// A colour map that exports lightly. QCPColorMap draws a vector export (PDF, SVG) through a
// bitmap of three times the page's size, which for a 10000 x 10000 PDF is a 30000 x 30000
// image (3.6 GB, and as much again inside the PDF writer). This one draws its cell image
// (one pixel per grid node) straight onto the export's painter, scaled without smoothing:
// the same crisp cells at any zoom, a file and a memory use that follow the grid, not the
// page. On screen and into images it draws as QCPColorMap does.
//
// If the cell image cannot be allocated (memory exhausted), nothing would be drawn: the
// plot's property kDrawingIncomplete is set, and the exports refuse to write such a picture
// (ui/PlotExport).
class VectorColorMap : public QCPColorMap {
 public:
  using QCPColorMap::QCPColorMap;

 protected:
  void draw(QCPPainter* painter) override;
};

// The plot property set when a picture lost a part for want of memory.
inline constexpr const char* kDrawingIncomplete = "oceanrl_drawing_incomplete";

}  // namespace oceanrl::ui
