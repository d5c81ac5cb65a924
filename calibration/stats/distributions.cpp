#include "calibration/stats/distributions.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/util/error.h"

namespace spud::cal {
namespace {

// Continued fraction of I_x(a, b) (Numerical Recipes' betacf, modified Lentz).
double betaContinuedFraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0, d = 1.0 - qab * x / qap;
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 1000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-15) return h;
  }
  throw NumericalError("incomplete beta I_x(a, b) did not converge for a = " + std::to_string(a) +
                       ", b = " + std::to_string(b) + ", x = " + std::to_string(x));
}

}  // namespace

double incompleteBeta(double a, double b, double x) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0) || !(x <= 1.0))
    throw NumericalError("incomplete beta I_x(a, b) needs a, b > 0 and 0 <= x <= 1; got a = " +
                         std::to_string(a) + ", b = " + std::to_string(b) + ", x = " + std::to_string(x));
  if (x == 0.0 || x == 1.0) return x;
  const double lnFront = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) +
                         b * std::log1p(-x);
  const double front = std::exp(lnFront);
  // The fraction converges fast for x < (a+1)/(a+b+2); use the symmetry otherwise.
  if (x < (a + 1.0) / (a + b + 2.0)) return front * betaContinuedFraction(a, b, x) / a;
  return 1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b;
}

double fSurvival(double f, double d1, double d2) {
  if (!(f > 0.0)) return 1.0;
  if (std::isinf(f)) return 0.0;
  // P(F > f) = I_{d2/(d2 + d1 f)}(d2/2, d1/2).
  return incompleteBeta(0.5 * d2, 0.5 * d1, d2 / (d2 + d1 * f));
}

double tTwoSidedP(double t, double dof) {
  if (std::isinf(t)) return 0.0;
  return incompleteBeta(0.5 * dof, 0.5, dof / (dof + t * t));
}

double tQuantileTwoSided(double alpha, double dof) {
  if (!(alpha > 0.0 && alpha < 1.0) || !(dof > 0.0))
    throw NumericalError("t quantile needs 0 < alpha < 1 and dof > 0; got alpha = " + std::to_string(alpha) +
                         ", dof = " + std::to_string(dof));
  // Bisection on the monotone two-sided p(t); bracket by doubling.
  double lo = 0.0, hi = 1.0;
  while (tTwoSidedP(hi, dof) > alpha) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (tTwoSidedP(mid, dof) > alpha ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace spud::cal
