#include "app/plot/heat_map.h"

#include <QFontMetricsF>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "app/plot/axis.h"
#include "app/plot/plot_frame.h"
#include "app/plot/plot_style.h"

namespace spud::plot {

QColor viridis(double t) {
  static const std::array<std::array<double, 3>, 9> stops{{{68, 1, 84},
                                                           {71, 44, 122},
                                                           {59, 81, 139},
                                                           {44, 113, 142},
                                                           {33, 144, 141},
                                                           {39, 173, 129},
                                                           {92, 200, 99},
                                                           {170, 220, 50},
                                                           {253, 231, 37}}};
  if (!std::isfinite(t)) return QColor(200, 200, 200);
  t = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(t), stops.size() - 2);
  const double f = t - k;
  auto mix = [&](int c) { return static_cast<int>(std::lround(stops[k][c] * (1 - f) + stops[k + 1][c] * f)); };
  return QColor(mix(0), mix(1), mix(2));
}

std::pair<double, double> HeatMap::colourRange() const {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values)
    if (std::isfinite(v) && (!logColour || v > 0)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (min) lo = *min;
  if (max) hi = *max;
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {logColour ? 1.0 : 0.0, logColour ? 10.0 : 1.0};
  if (!(hi > lo)) {
    if (logColour) lo /= 2, hi *= 2;
    else lo -= 0.5, hi += 0.5;
  }
  return {lo, hi};
}

void HeatMap::draw(QPainter& p, const QRectF& area) const {
  p.save();
  const QFontMetricsF lf(labelFont());
  double rowLabelW = 0;
  for (const QString& s : rowLabels) rowLabelW = std::max(rowLabelW, lf.horizontalAdvance(s));
  const double barW = 18, barLabelW = 60, barTitle = lf.height() + 4;
  const FrameText text{title, {}, xLabel, yLabel};
  const QRectF plot = plotRect(p, area, text, {QString(static_cast<int>(rowLabelW / 7) + 1, QChar('M'))},
                               barW + barLabelW + barTitle + 24);
  drawFrame(p, area, plot, text);
  const auto [lo, hi] = colourRange();
  const AxisMap cmap(lo, hi, 0.0, 1.0, logColour);
  const double cw = plot.width() / std::max(1, columns), ch = plot.height() / std::max(1, rows);
  p.setFont(labelFont());
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const double v = at(r, c);
      const QRectF cell(plot.left() + c * cw, plot.top() + r * ch, cw, ch);
      const bool valid = std::isfinite(v) && (!logColour || v > 0);
      const QColor col = valid ? viridis(cmap(v)) : QColor(200, 200, 200);
      p.fillRect(cell, col);
      if (annotate && valid && cw > 30 && ch > lf.height()) {
        p.setPen(col.lightness() > 140 ? Qt::black : Qt::white);
        p.drawText(cell, Qt::AlignCenter, QString::number(v, 'g', 3));
      }
    }
  p.setPen(QPen(axisColour(), 1.0));
  p.setBrush(Qt::NoBrush);
  p.drawRect(plot);
  // Row and column labels (every label that fits).
  const int rowEvery = std::max(1, static_cast<int>(std::ceil(lf.height() / ch)));
  for (int r = 0; r < rows && r < static_cast<int>(rowLabels.size()); r += rowEvery)
    p.drawText(QRectF(plot.left() - 206, plot.top() + r * ch, 200, ch), Qt::AlignRight | Qt::AlignVCenter, rowLabels[r]);
  double colLabelW = 1;
  for (const QString& s : columnLabels) colLabelW = std::max(colLabelW, lf.horizontalAdvance(s) + 6);
  const int colEvery = std::max(1, static_cast<int>(std::ceil(colLabelW / cw)));
  for (int c = 0; c < columns && c < static_cast<int>(columnLabels.size()); c += colEvery)
    p.drawText(QRectF(plot.left() + c * cw + cw / 2 - colLabelW / 2, plot.bottom() + 4, colLabelW, lf.height()),
               Qt::AlignCenter, columnLabels[c]);
  // Colour bar.
  const QRectF bar(plot.right() + 16, plot.top() + barTitle, barW, plot.height() - barTitle);
  const int steps = std::max(2, static_cast<int>(bar.height()));
  for (int i = 0; i < steps; ++i) {
    const double t = 1.0 - (i + 0.5) / steps;
    p.fillRect(QRectF(bar.left(), bar.top() + i * bar.height() / steps, bar.width(), bar.height() / steps + 1), viridis(t));
  }
  p.setPen(QPen(axisColour(), 1.0));
  p.drawRect(bar);
  p.drawText(QRectF(bar.left() - 10, plot.top(), barW + barLabelW + 20, lf.height()), Qt::AlignLeft | Qt::AlignVCenter,
             colourLabel);
  const AxisMap barMap(lo, hi, bar.bottom(), bar.top(), logColour);
  const auto ticks = logColour ? logTicks(lo, hi, std::max(2, static_cast<int>(bar.height() / 40)))
                               : linearTicks(lo, hi, std::max(2, static_cast<int>(bar.height() / 40)));
  for (const Tick& t : ticks) {
    const double y = barMap(t.value);
    if (y < bar.top() - 0.5 || y > bar.bottom() + 0.5) continue;
    p.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + (t.major ? 5 : 3), y));
    if (!t.label.isEmpty())
      p.drawText(QRectF(bar.right() + 7, y - lf.height() / 2, barLabelW, lf.height()), Qt::AlignLeft | Qt::AlignVCenter,
                 t.label);
  }
  p.restore();
}

}  // namespace spud::plot
