#pragma once
// Several figures on one page: a grid of rows x columns cells filled row by row, with an
// optional page title. Used for stacked channel plots and the time + PSD previews.
#include <QString>
#include <vector>

#include "app/plot/figure.h"

namespace spud::plot {

class FigureGrid : public Figure {
 public:
  QString title;
  int columns = 1;
  std::vector<FigurePtr> cells;
  QSize cellSize{900, 320};  // preferred size of one cell

  void draw(QPainter& p, const QRectF& area) const override;
  QSize preferredSize() const override;
  int rows() const;
};

}  // namespace spud::plot
