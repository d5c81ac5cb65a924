#include "app/plot/line_plot.h"

#include <QFontMetricsF>
#include <QImage>
#include <algorithm>
#include <cmath>
#include <limits>

#include "app/plot/decimate.h"
#include "app/plot/plot_frame.h"
#include "app/plot/plot_style.h"

namespace spud::plot {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::pair<double, double> dataRange(const std::vector<Series>& series, bool useX, bool log) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : series)
    for (double v : useX ? s.x : s.y)
      if (std::isfinite(v) && (!log || v > 0)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  return {lo, hi};
}

std::pair<double, double> range(const AxisSpec& a, const std::vector<Series>& series, bool useX) {
  auto [lo, hi] = dataRange(series, useX, a.log);
  if (a.min && a.max) return {*a.min, *a.max};
  // x data fill the axis; y data get a margin.
  auto r = plotRange(lo, hi, a.log, useX ? 0.0 : 0.05);
  if (a.min) r.first = *a.min;
  if (a.max) r.second = *a.max;
  if (!(r.second > r.first)) r.second = r.first + 1;
  return r;
}

void drawLegend(QPainter& p, const QRectF& plot, const std::vector<Series>& series) {
  std::vector<std::pair<const Series*, int>> entries;
  for (std::size_t i = 0; i < series.size(); ++i)
    if (!series[i].name.isEmpty()) entries.push_back({&series[i], static_cast<int>(i)});
  if (entries.empty()) return;
  const QFontMetricsF lf(labelFont());
  double w = 0;
  for (auto& e : entries) w = std::max(w, lf.horizontalAdvance(e.first->name));
  const double rowH = lf.height() + 2, sample = 22;
  // Long legends are cut to what fits.
  const int rows = std::min<int>(static_cast<int>(entries.size()), std::max(1, static_cast<int>((plot.height() - 12) / rowH)));
  QRectF box(plot.right() - w - sample - 22, plot.top() + 6, w + sample + 16, rows * rowH + 8);
  p.save();
  p.setPen(QPen(gridColour().darker(130), 1.0));
  p.setBrush(QColor(255, 255, 255, 225));
  p.drawRect(box);
  p.setFont(labelFont());
  for (int r = 0; r < rows; ++r) {
    const Series& s = *entries[r].first;
    const QColor c = s.colour.isValid() ? s.colour : seriesColour(entries[r].second);
    const double y = box.top() + 4 + r * rowH + rowH / 2;
    if (s.style != Series::Style::Markers) {
      p.setPen(QPen(c, std::max(2.0, s.width), s.pen));
      p.drawLine(QPointF(box.left() + 6, y), QPointF(box.left() + 6 + sample, y));
    } else {
      p.setPen(Qt::NoPen);
      p.setBrush(c);
      p.drawEllipse(QPointF(box.left() + 6 + sample / 2, y), 3, 3);
    }
    p.setPen(axisColour());
    p.drawText(QRectF(box.left() + 10 + sample, y - rowH / 2, w + 4, rowH), Qt::AlignLeft | Qt::AlignVCenter, s.name);
  }
  p.restore();
}

}  // namespace

std::pair<double, double> LinePlot::xRange() const { return range(x, series, true); }
std::pair<double, double> LinePlot::yRange() const { return range(y, series, false); }

double LinePlot::xAt(const QRectF& area, double px) const {
  // The same layout as draw(): the margins depend on the tick labels' font metrics.
  QImage scratch(1, 1, QImage::Format_ARGB32_Premultiplied);
  QPainter p(&scratch);
  const auto [x0, x1] = xRange();
  const auto [y0, y1] = yRange();
  std::vector<QString> yLabels;
  for (const Tick& t : axisTicks(y, y0, y1, area.height() * 0.75, 40)) yLabels.push_back(t.label);
  const QRectF plot = plotRect(p, area, FrameText{title, note, x.label, y.label}, yLabels);
  return AxisMap(x0, x1, plot.left(), plot.right(), x.log).inverse(px);
}

void LinePlot::draw(QPainter& p, const QRectF& area) const {
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  const auto [x0, x1] = xRange();
  const auto [y0, y1] = yRange();
  const FrameText text{title, note, x.label, y.label};
  // Tick labels decide the left margin; estimate them on the area's height first.
  std::vector<QString> yLabels;
  for (const Tick& t : axisTicks(y, y0, y1, area.height() * 0.75, 40)) yLabels.push_back(t.label);
  const QRectF plot = plotRect(p, area, text, yLabels);
  drawFrame(p, area, plot, text);
  const AxisMap xm(x0, x1, plot.left(), plot.right(), x.log);
  const AxisMap ym(y0, y1, plot.bottom(), plot.top(), y.log);
  drawXTicks(p, plot, xm, axisTicks(x, x0, x1, plot.width(), 90), true);
  drawYTicks(p, plot, ym, axisTicks(y, y0, y1, plot.height(), 40), true);

  p.save();
  p.setClipRect(plot.adjusted(-1, -1, 1, 1));
  for (const XSpan& s : spans) {
    const double a = std::clamp(xm(s.from), plot.left(), plot.right());
    const double b = std::clamp(xm(s.to), plot.left(), plot.right());
    p.fillRect(QRectF(a, plot.top(), b - a, plot.height()), s.colour);
    if (!s.label.isEmpty()) {
      QColor text = s.colour.darker(250);
      text.setAlpha(255);
      p.setPen(text);
      p.setFont(labelFont());
      p.drawText(QRectF(a + 3, plot.bottom() - 20, std::max(40.0, b - a), 18), Qt::AlignLeft | Qt::AlignVCenter, s.label);
    }
  }
  for (std::size_t si = 0; si < series.size(); ++si) {
    const Series& s = series[si];
    const QColor c = s.colour.isValid() ? s.colour : seriesColour(static_cast<int>(si));
    const std::size_t n = std::min(s.x.size(), s.y.size());
    auto px = [&](std::size_t i) { return (x.log && !(s.x[i] > 0)) ? kNaN : xm(s.x[i]); };
    auto py = [&](std::size_t i) { return (y.log && !(s.y[i] > 0)) ? kNaN : ym(s.y[i]); };
    if (s.style != Series::Style::Markers) {
      // Bevel joins: a round join is an arc at every vertex, which made a 1000-point curve
      // cost milliseconds to stroke (atan2 per vertex); at 1-2 px the two look alike.
      QPen pen(c, s.width, s.pen, Qt::RoundCap, Qt::BevelJoin);
      // Hairlines (<= 1 px) take Qt's cosmetic stroker: ~10x faster on dense oscillating
      // records (a 200-point 400 Hz trace cost 12 ms to stroke as a 1.5 px path).
      pen.setCosmetic(s.width <= 1.0);
      p.setPen(pen);
      p.setBrush(Qt::NoBrush);
      for (const QPolygonF& run : decimateMinMax(n, px, py)) {
        if (run.size() == 1) p.drawPoint(run.front());
        else p.drawPolyline(run);
      }
    }
    if (s.style != Series::Style::Line) {
      p.setPen(Qt::NoPen);
      p.setBrush(c);
      for (std::size_t i = 0; i < n; ++i) {
        const double a = px(i), b = py(i);
        if (std::isfinite(a) && std::isfinite(b)) p.drawEllipse(QPointF(a, b), 3.0, 3.0);
      }
    }
    if (!s.highlight.empty()) {
      p.setPen(QPen(warningColour(), 1.5));
      p.setBrush(QColor(213, 0, 0, 90));
      for (std::size_t i : s.highlight) {
        if (i >= n) continue;
        const double a = px(i);
        double b = s.y[i] == HUGE_VAL ? plot.top() + 4 : s.y[i] == -HUGE_VAL ? plot.bottom() - 4 : py(i);
        if (std::isfinite(a) && std::isfinite(b)) p.drawEllipse(QPointF(a, b), 4.0, 4.0);
      }
    }
  }
  p.restore();
  if (legend) drawLegend(p, plot, series);
  p.restore();
}

}  // namespace spud::plot
