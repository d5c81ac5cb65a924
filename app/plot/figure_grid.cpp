#include "app/plot/figure_grid.h"

#include <QFontMetricsF>
#include <algorithm>

#include "app/plot/plot_style.h"

namespace spud::plot {

int FigureGrid::rows() const {
  const int c = std::max(1, columns);
  return (static_cast<int>(cells.size()) + c - 1) / c;
}

QSize FigureGrid::preferredSize() const {
  const QFontMetricsF tf(titleFont());
  const int head = title.isEmpty() ? 0 : static_cast<int>(tf.height()) + 12;
  return {cellSize.width() * std::max(1, columns), cellSize.height() * std::max(1, rows()) + head};
}

void FigureGrid::draw(QPainter& p, const QRectF& area) const {
  p.save();
  p.fillRect(area, backgroundColour());
  QRectF body = area;
  if (!title.isEmpty()) {
    QFont f = titleFont();
    f.setPixelSize(f.pixelSize() + 2);
    const QFontMetricsF tf(f);
    p.setFont(f);
    p.setPen(axisColour());
    p.drawText(QRectF(area.left() + 10, area.top() + 6, area.width() - 20, tf.height()), Qt::AlignLeft | Qt::AlignVCenter,
               title);
    body.setTop(area.top() + tf.height() + 12);
  }
  const int c = std::max(1, columns), r = std::max(1, rows());
  const double w = body.width() / c, h = body.height() / r;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (!cells[i]) continue;
    const QRectF cell(body.left() + (i % c) * w, body.top() + (i / c) * h, w, h);
    p.save();
    p.setClipRect(cell);
    cells[i]->draw(p, cell);
    p.restore();
  }
  p.restore();
}

}  // namespace spud::plot
