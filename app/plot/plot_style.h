#pragma once
// Colours and fonts shared by all plots, so the CLI, the reports and the windows look
// alike. Colours are the Okabe-Ito palette (distinguishable with colour-vision
// deficiencies) on a white background.
#include <QColor>
#include <QFont>

namespace spud::plot {

// Colour of series `i` (cycles through 8).
QColor seriesColour(int i);
inline QColor axisColour() { return QColor(40, 40, 40); }
inline QColor gridColour() { return QColor(225, 225, 225); }
inline QColor warningColour() { return QColor(213, 0, 0); }
inline QColor backgroundColour() { return Qt::white; }

// Fonts in pixels (not points) so that a figure has the same layout on a 96 dpi image, a
// 1200 dpi PDF page and a high-DPI screen.
QFont labelFont();  // tick labels, legend
QFont titleFont();  // titles and axis labels

}  // namespace spud::plot
