#include "core/hydro/morison.h"

#include <cmath>
#include <numbers>

namespace spud::hydro {

double borgmanCoefficient(double sigma) { return std::sqrt(8.0 / std::numbers::pi) * sigma; }

const std::array<double, 5>& GaussLegendre5::points() {
  static const std::array<double, 5> p = [] {
    const double a = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
    const double b = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
    return std::array<double, 5>{-b, -a, 0.0, a, b};
  }();
  return p;
}

const std::array<double, 5>& GaussLegendre5::weights() {
  static const std::array<double, 5> w = [] {
    const double wa = (322.0 + 13.0 * std::sqrt(70.0)) / 900.0;
    const double wb = (322.0 - 13.0 * std::sqrt(70.0)) / 900.0;
    return std::array<double, 5>{wb, wa, 128.0 / 225.0, wa, wb};
  }();
  return w;
}

Eigen::Vector4d hermiteShape(double s, double L) {
  const double x = s / L, x2 = x * x, x3 = x2 * x;
  return {1.0 - 3.0 * x2 + 2.0 * x3, L * (x - 2.0 * x2 + x3), 3.0 * x2 - 2.0 * x3, L * (x3 - x2)};
}

ElementQuadrature elementQuadrature(double L, double s0, double s1) {
  ElementQuadrature e;
  const double half = 0.5 * (s1 - s0), mid = 0.5 * (s1 + s0);
  for (int p = 0; p < 5; ++p) {
    e.s[p] = mid + half * GaussLegendre5::points()[p];
    e.N.col(p) = hermiteShape(e.s[p], L);
    e.W.col(p) = e.N.col(p) * (GaussLegendre5::weights()[p] * half);
  }
  return e;
}

}  // namespace spud::hydro
