#pragma once
// Heat maps: a rows x columns matrix of values as coloured cells (e.g. the gap map,
// channel x band) with row and column labels and a colour bar with ticks.
#include <QColor>
#include <QString>
#include <optional>
#include <vector>

#include "app/plot/figure.h"

namespace spud::plot {

// Colour of t in [0, 1] on a perceptually ordered map (viridis, 9 stops interpolated).
QColor viridis(double t);

class HeatMap : public Figure {
 public:
  QString title;
  QString xLabel, yLabel;        // axis titles (with units)
  QString colourLabel;           // colour bar title (with unit)
  std::vector<QString> rowLabels, columnLabels;  // rows drawn top to bottom
  int rows = 0, columns = 0;
  std::vector<double> values;    // row-major, rows x columns; NaN cells drawn grey
  bool logColour = false;        // colour by log10 of positive values
  std::optional<double> min, max;  // colour range; unset: from the data
  bool annotate = false;         // print each cell's value

  double at(int r, int c) const { return values[static_cast<std::size_t>(r) * columns + c]; }
  void draw(QPainter& p, const QRectF& area) const override;
  std::pair<double, double> colourRange() const;
};

}  // namespace spud::plot
