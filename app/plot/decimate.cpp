#include "app/plot/decimate.h"

#include <cmath>

namespace spud::plot {

namespace {

// Reduces one finite, x-ascending run [b, e) column by column.
void reduceRun(std::size_t b, std::size_t e, const std::function<double(std::size_t)>& px,
               const std::function<double(std::size_t)>& py, QPolygonF& out) {
  std::size_t i = b;
  while (i < e) {
    const double col = std::floor(px(i));
    const std::size_t first = i;
    std::size_t imin = i, imax = i, last = i;
    double ymin = py(i), ymax = ymin;
    for (++i; i < e && std::floor(px(i)) == col; ++i) {
      const double y = py(i);
      if (y < ymin) ymin = y, imin = i;
      if (y > ymax) ymax = y, imax = i;
      last = i;
    }
    std::size_t idx[4] = {first, std::min(imin, imax), std::max(imin, imax), last};
    std::size_t prev = static_cast<std::size_t>(-1);
    for (std::size_t k : idx) {
      if (k == prev) continue;
      out << QPointF(px(k), py(k));
      prev = k;
    }
  }
}

}  // namespace

std::vector<QPolygonF> decimateMinMax(std::size_t n, const std::function<double(std::size_t)>& px,
                                      const std::function<double(std::size_t)>& py) {
  std::vector<QPolygonF> runs;
  std::size_t i = 0;
  while (i < n) {
    while (i < n && !(std::isfinite(px(i)) && std::isfinite(py(i)))) ++i;
    const std::size_t b = i;
    bool ascending = true;
    for (; i < n && std::isfinite(px(i)) && std::isfinite(py(i)); ++i)
      if (i > b && px(i) < px(i - 1)) ascending = false;
    const std::size_t e = i;
    if (e <= b) continue;
    QPolygonF poly;
    const double span = std::abs(px(e - 1) - px(b)) + 1;
    if (ascending && static_cast<double>(e - b) > 2 * span) {
      reduceRun(b, e, px, py, poly);
    } else {
      poly.reserve(static_cast<qsizetype>(e - b));
      for (std::size_t k = b; k < e; ++k) poly << QPointF(px(k), py(k));
    }
    runs.push_back(std::move(poly));
  }
  return runs;
}

}  // namespace spud::plot
