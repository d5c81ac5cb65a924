#pragma once
// Line plots: any number of curves (100k points and more: min/max decimation per pixel
// column), linear or log axes with ticks and labels, a legend, shaded x spans (bands) and
// highlighted samples (clipping, picked peaks).
#include <QColor>
#include <QString>
#include <vector>

#include "app/plot/axis.h"
#include "app/plot/figure.h"

namespace spud::plot {

struct Series {
  enum class Style { Line, Markers, LineAndMarkers };
  QString name;              // legend entry; empty: not in the legend
  std::vector<double> x, y;  // same length; non-finite points break the line
  QColor colour;             // invalid: the palette colour of the series' index
  double width = 1.5;        // px
  Style style = Style::Line;
  Qt::PenStyle pen = Qt::SolidLine;
  // Indices of points drawn as warning markers (e.g. clipped samples). Points whose y
  // is infinite are drawn at the plot's top (+inf) or bottom (-inf) edge.
  std::vector<std::size_t> highlight;
};

struct XSpan {
  double from = 0.0, to = 0.0;
  QString label;
  QColor colour = QColor(0, 114, 178, 28);
};

class LinePlot : public Figure {
 public:
  QString title;
  AxisSpec x, y;
  std::vector<Series> series;
  std::vector<XSpan> spans;
  bool legend = true;
  QString note;  // one line under the title (e.g. a warning), drawn in the warning colour

  void draw(QPainter& p, const QRectF& area) const override;

  // The ranges the plot uses for its data (after padding); exposed for tests and cursors.
  std::pair<double, double> xRange() const;
  // The x value under pixel column `px` when the plot is drawn into `area` (for clicks).
  double xAt(const QRectF& area, double px) const;
  std::pair<double, double> yRange() const;
};

}  // namespace spud::plot
