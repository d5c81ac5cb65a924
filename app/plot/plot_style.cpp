#include "app/plot/plot_style.h"

#include <array>

namespace spud::plot {

QColor seriesColour(int i) {
  static const std::array<QColor, 8> palette{QColor(0, 114, 178),  QColor(213, 94, 0),  QColor(0, 158, 115),
                                             QColor(204, 121, 167), QColor(230, 159, 0), QColor(86, 180, 233),
                                             QColor(120, 120, 120), QColor(0, 0, 0)};
  return palette[static_cast<std::size_t>(((i % 8) + 8) % 8)];
}

QFont labelFont() {
  QFont f("DejaVu Sans");
  f.setPixelSize(12);
  return f;
}

QFont titleFont() {
  QFont f("DejaVu Sans");
  f.setPixelSize(14);
  f.setBold(true);
  return f;
}

}  // namespace spud::plot
