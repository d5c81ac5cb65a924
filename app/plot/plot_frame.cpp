#include "app/plot/plot_frame.h"

#include <QFontMetricsF>
#include <algorithm>

#include "app/plot/plot_style.h"

namespace spud::plot {

QRectF plotRect(const QPainter& p, const QRectF& area, const FrameText& text,
                const std::vector<QString>& yTickLabels, double rightMargin) {
  (void)p;
  const QFontMetricsF lf(labelFont()), tf(titleFont());
  double tickW = 0;
  for (const QString& s : yTickLabels) tickW = std::max(tickW, lf.horizontalAdvance(s));
  const double top = 8 + (text.title.isEmpty() ? 4 : tf.height() + 6) + (text.note.isEmpty() ? 0 : lf.height() + 4);
  const double left = 8 + (text.yLabel.isEmpty() ? 0 : tf.height() + 6) + tickW + 8;
  const double bottom = 8 + lf.height() + 6 + (text.xLabel.isEmpty() ? 0 : tf.height() + 4);
  QRectF r(area.left() + left, area.top() + top, area.width() - left - rightMargin, area.height() - top - bottom);
  if (r.width() < 10) r.setWidth(10);
  if (r.height() < 10) r.setHeight(10);
  return r;
}

void drawFrame(QPainter& p, const QRectF& area, const QRectF& plot, const FrameText& text) {
  p.save();
  const QFontMetricsF lf(labelFont()), tf(titleFont());
  p.setPen(Qt::NoPen);
  p.setBrush(backgroundColour());
  p.drawRect(area);
  p.setPen(axisColour());
  p.setFont(titleFont());
  double y = area.top() + 8;
  if (!text.title.isEmpty()) {
    p.drawText(QRectF(plot.left(), y, area.right() - plot.left() - 4, tf.height()), Qt::AlignLeft | Qt::AlignVCenter,
               tf.elidedText(text.title, Qt::ElideRight, area.right() - plot.left() - 4));
    y += tf.height() + 6;
  }
  if (!text.note.isEmpty()) {
    p.setFont(labelFont());
    p.setPen(warningColour());
    p.drawText(QRectF(plot.left(), y, plot.width(), lf.height()), Qt::AlignLeft | Qt::AlignVCenter, text.note);
    p.setPen(axisColour());
  }
  QFont axisFont = titleFont();
  axisFont.setBold(false);
  p.setFont(axisFont);
  if (!text.xLabel.isEmpty())
    p.drawText(QRectF(plot.left(), area.bottom() - 6 - tf.height(), plot.width(), tf.height()), Qt::AlignCenter,
               text.xLabel);
  if (!text.yLabel.isEmpty()) {
    p.save();
    p.translate(area.left() + 8 + tf.height() / 2, plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-plot.height() / 2, -tf.height() / 2, plot.height(), tf.height()), Qt::AlignCenter, text.yLabel);
    p.restore();
  }
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(axisColour(), 1.0));
  p.drawRect(plot);
  p.restore();
}

void drawXTicks(QPainter& p, const QRectF& plot, const AxisMap& xMap, const std::vector<Tick>& ticks, bool grid) {
  p.save();
  p.setFont(labelFont());
  const QFontMetricsF lf(labelFont());
  for (const Tick& t : ticks) {
    const double x = xMap(t.value);
    if (x < plot.left() - 0.5 || x > plot.right() + 0.5) continue;
    if (grid) {
      p.setPen(QPen(t.major ? gridColour() : gridColour().lighter(108), 1.0));
      p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    }
    p.setPen(QPen(axisColour(), 1.0));
    p.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() - (t.major ? 6 : 3)));
    if (!t.label.isEmpty()) {
      const double w = lf.horizontalAdvance(t.label);
      p.drawText(QRectF(x - w / 2 - 2, plot.bottom() + 4, w + 4, lf.height()), Qt::AlignCenter, t.label);
    }
  }
  p.restore();
}

void drawYTicks(QPainter& p, const QRectF& plot, const AxisMap& yMap, const std::vector<Tick>& ticks, bool grid) {
  p.save();
  p.setFont(labelFont());
  const QFontMetricsF lf(labelFont());
  for (const Tick& t : ticks) {
    const double y = yMap(t.value);
    if (y < plot.top() - 0.5 || y > plot.bottom() + 0.5) continue;
    if (grid) {
      p.setPen(QPen(t.major ? gridColour() : gridColour().lighter(108), 1.0));
      p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
    }
    p.setPen(QPen(axisColour(), 1.0));
    p.drawLine(QPointF(plot.left(), y), QPointF(plot.left() + (t.major ? 6 : 3), y));
    if (!t.label.isEmpty())
      p.drawText(QRectF(plot.left() - 200 - 6, y - lf.height() / 2, 200, lf.height()), Qt::AlignRight | Qt::AlignVCenter,
                 t.label);
  }
  p.restore();
}

std::vector<Tick> axisTicks(const AxisSpec& a, double lo, double hi, double lengthPx, double pixelsPerTick) {
  const int n = std::max(2, static_cast<int>(lengthPx / pixelsPerTick));
  return a.log ? logTicks(lo, hi, n) : linearTicks(lo, hi, n);
}

}  // namespace spud::plot
