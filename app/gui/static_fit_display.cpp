#include "app/gui/static_fit_display.h"

#include <cmath>

namespace spud::gui::detail {

EstimateCell numberCell(double value, int digits) {
  if (!std::isfinite(value)) return {QStringLiteral("–"), value};
  return {QString::number(value, 'g', digits), value};
}

plot::Series makeSeries(const QString& name, std::vector<double> x, std::vector<double> y, const QColor& colour,
                        plot::Series::Style style) {
  plot::Series s;
  s.name = name;
  s.x = std::move(x);
  s.y = std::move(y);
  s.colour = colour;
  s.style = style;
  return s;
}

void originAxes(plot::LinePlot& fig, double xMax, double yMax) {
  fig.x.min = 0.0;
  fig.y.min = 0.0;
  if (xMax > 0.0) fig.x.max = 1.05 * xMax;
  if (yMax > 0.0) fig.y.max = 1.35 * yMax;
}

QString lackOfFitText(bool available, double p, const std::string& verdict) {
  const QString v = QString::fromStdString(verdict);
  if (!available) return v;
  QString text = QStringLiteral("p = ");
  text += QString::number(p, 'g', 3);
  text += QStringLiteral(": ");
  text += v;
  return text;
}

}  // namespace spud::gui::detail
