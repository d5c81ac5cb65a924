#pragma once
// Min/max decimation: a curve of N points drawn on W pixel columns (N >> W) becomes at
// most four points per column (first, min, max, last in the order they occur), so the
// envelope, every spike and the connection between columns look exactly as the full
// polyline would, at O(N) cost and O(W) points to stroke. A 100k-point record on a
// 900 px plot becomes < 3600 points.
#include <QPolygonF>
#include <cstddef>
#include <functional>

namespace spud::plot {

// `px(i)`, `py(i)` give the pixel coordinates of point i (0 <= i < n). Points whose
// coordinates are not finite break the curve: the result is a list of polylines.
// When the x pixels are ascending and n > 2 x the column span, each column is reduced
// to its first/min/max/last points; otherwise the points are kept as they are.
std::vector<QPolygonF> decimateMinMax(std::size_t n, const std::function<double(std::size_t)>& px,
                                      const std::function<double(std::size_t)>& py);

}  // namespace spud::plot
