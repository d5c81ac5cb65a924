#pragma once
// A figure: anything that draws itself with a QPainter into a rectangle. The same object
// paints a QImage (PNG, tests), a QPdfWriter page (reports) and a widget (the GUI), so
// every picture of the application has one code path.
//
// Drawing needs a QGuiApplication (fonts); it does not need a display: run with
// QT_QPA_PLATFORM=offscreen. Figures are immutable once built and may be drawn from any
// thread that owns its QPainter (QImage painting is thread-safe for distinct images).
#include <QPainter>
#include <QRectF>
#include <QSize>
#include <memory>

namespace spud::plot {

class Figure {
 public:
  virtual ~Figure() = default;
  // Draws into `area` (device-independent pixels) of an active painter.
  virtual void draw(QPainter& p, const QRectF& area) const = 0;
  // Size (px) the figure looks right at when the caller has no opinion.
  virtual QSize preferredSize() const { return {900, 560}; }
};

using FigurePtr = std::shared_ptr<const Figure>;

}  // namespace spud::plot
