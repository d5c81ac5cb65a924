#pragma once
// The frame shared by the 2-D plots (line plots, bar charts, heat maps): title and note,
// the plot rectangle inside the margins that tick labels and axis labels need, the grid,
// the ticks and their labels. Internal to spudlab_plot.
#include <QPainter>
#include <QRectF>
#include <QString>
#include <vector>

#include "app/plot/axis.h"

namespace spud::plot {

struct FrameText {
  QString title, note, xLabel, yLabel;
};

// The plot rectangle inside `area` leaving room for the texts and for y tick labels as
// wide as the widest of `yTickLabels`; `rightMargin` px are kept free on the right
// (colour bars).
QRectF plotRect(const QPainter& p, const QRectF& area, const FrameText& text,
                const std::vector<QString>& yTickLabels, double rightMargin = 16.0);

// Draws the background, title, note, axis labels and the box around `plot`.
void drawFrame(QPainter& p, const QRectF& area, const QRectF& plot, const FrameText& text);

// Grid lines and ticks. `xMap`/`yMap` place tick values; labels are drawn outside the box.
void drawXTicks(QPainter& p, const QRectF& plot, const AxisMap& xMap, const std::vector<Tick>& ticks, bool grid);
void drawYTicks(QPainter& p, const QRectF& plot, const AxisMap& yMap, const std::vector<Tick>& ticks, bool grid);

// Ticks for an axis spec on [lo, hi] at about one label every `pixelsPerTick` px.
std::vector<Tick> axisTicks(const AxisSpec& a, double lo, double hi, double lengthPx, double pixelsPerTick);

}  // namespace spud::plot
