#include "app/plot/bar_chart.h"

#include <QFontMetricsF>
#include <algorithm>
#include <cmath>
#include <limits>

#include "app/plot/plot_frame.h"
#include "app/plot/plot_style.h"

namespace spud::plot {

void BarChart::draw(QPainter& p, const QRectF& area) const {
  p.save();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const BarGroup& g : groups)
    for (double v : g.values)
      if (std::isfinite(v) && (!y.log || v > 0)) lo = std::min(lo, v), hi = std::max(hi, v);
  std::pair<double, double> r;
  if (y.log) {
    r = plotRange(lo, hi, true);
  } else {
    if (!std::isfinite(lo)) lo = 0, hi = 1;
    r = {std::min(0.0, lo), std::max(0.0, hi)};
    r = plotRange(r.first, r.second, false, 0.0);
    r.second += 0.08 * (r.second - r.first);  // room for value labels
    if (lo < 0) r.first -= 0.08 * (r.second - r.first);
  }
  if (y.min) r.first = *y.min;
  if (y.max) r.second = *y.max;
  const FrameText text{title, {}, xLabel, y.label};
  std::vector<QString> yl;
  for (const Tick& t : axisTicks(y, r.first, r.second, area.height() * 0.75, 40)) yl.push_back(t.label);
  const QRectF plot = plotRect(p, area, text, yl);
  drawFrame(p, area, plot, text);
  const AxisMap ym(r.first, r.second, plot.bottom(), plot.top(), y.log);
  drawYTicks(p, plot, ym, axisTicks(y, r.first, r.second, plot.height(), 40), true);
  const int nc = std::max<int>(1, static_cast<int>(categories.size()));
  const int ng = std::max<int>(1, static_cast<int>(groups.size()));
  const double cw = plot.width() / nc, bw = cw * 0.8 / ng;
  const double base = y.log ? plot.bottom() : std::clamp(ym(0.0), plot.top(), plot.bottom());
  const QFontMetricsF lf(labelFont());
  p.setFont(labelFont());
  p.setClipRect(plot.adjusted(0, -lf.height(), 0, lf.height() + 20));
  for (int c = 0; c < nc; ++c) {
    for (int g = 0; g < static_cast<int>(groups.size()); ++g) {
      const BarGroup& grp = groups[g];
      if (c >= static_cast<int>(grp.values.size())) continue;
      const double v = grp.values[c];
      if (!std::isfinite(v) || (y.log && v <= 0)) continue;
      const double top = std::clamp(ym(v), plot.top(), plot.bottom());
      const QRectF bar(plot.left() + c * cw + cw * 0.1 + g * bw, std::min(top, base), bw * 0.92, std::abs(base - top));
      const QColor col = grp.colour.isValid() ? grp.colour : seriesColour(g);
      p.fillRect(bar, col);
      if (valueLabels) {
        const QString s = QString::number(v, 'g', 4);
        if (lf.horizontalAdvance(s) < bw * 1.6) {
          p.setPen(axisColour());
          p.drawText(QRectF(bar.center().x() - bw, bar.top() - lf.height() - 1, 2 * bw, lf.height()), Qt::AlignCenter, s);
        }
      }
    }
    if (c < static_cast<int>(categories.size())) {
      p.setPen(axisColour());
      p.drawText(QRectF(plot.left() + c * cw, plot.bottom() + 4, cw, lf.height()), Qt::AlignCenter, categories[c]);
    }
  }
  p.setClipping(false);
  if (groups.size() > 1) {
    double w = 0;
    for (const BarGroup& g : groups) w = std::max(w, lf.horizontalAdvance(g.name));
    const double rowH = lf.height() + 2;
    QRectF box(plot.right() - w - 40, plot.top() + 6, w + 34, groups.size() * rowH + 8);
    p.setPen(QPen(gridColour().darker(130), 1.0));
    p.setBrush(QColor(255, 255, 255, 225));
    p.drawRect(box);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const double yy = box.top() + 4 + g * rowH;
      p.fillRect(QRectF(box.left() + 6, yy + 3, 14, rowH - 6),
                 groups[g].colour.isValid() ? groups[g].colour : seriesColour(static_cast<int>(g)));
      p.setPen(axisColour());
      p.drawText(QRectF(box.left() + 26, yy, w + 4, rowH), Qt::AlignLeft | Qt::AlignVCenter, groups[g].name);
    }
  }
  p.restore();
}

}  // namespace spud::plot
