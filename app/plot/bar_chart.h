#pragma once
// Bar charts: categories along x, one bar per group and category (e.g. natural
// frequencies per mode, errors per record), a value axis (linear or log) and a legend.
#include <QColor>
#include <QString>
#include <vector>

#include "app/plot/axis.h"
#include "app/plot/figure.h"

namespace spud::plot {

struct BarGroup {
  QString name;                // legend entry
  std::vector<double> values;  // one per category (NaN: no bar)
  QColor colour;               // invalid: palette colour of the group's index
};

class BarChart : public Figure {
 public:
  QString title, xLabel;
  AxisSpec y;
  std::vector<QString> categories;
  std::vector<BarGroup> groups;
  bool valueLabels = true;  // print each bar's value above it when there is room

  void draw(QPainter& p, const QRectF& area) const override;
};

}  // namespace spud::plot
