#include "core/hydro/wave_kinematics.h"

#include <cmath>

#include "core/util/error.h"

namespace spud::hydro {

double waveNumber(double w, double d, double g) {
  if (!(w > 0.0) || !std::isfinite(w)) throw Error("wave number: the circular frequency must be positive");
  if (!(d > 0.0) || !std::isfinite(d)) throw Error("wave number: the water depth must be positive");
  if (!(g > 0.0)) throw Error("wave number: gravity must be positive");
  const double k0 = w * w / g;  // deep water
  auto f = [&](double k) { return g * k * std::tanh(k * d) - w * w; };
  // Bracket: both the deep-water k0 = w^2/g (tanh <= 1) and the shallow-water
  // w / sqrt(g d) (tanh x <= x) are lower bounds of the root; f is increasing in k.
  double lo = std::max(k0, w / std::sqrt(g * d)), hi = 2.0 * lo;
  while (f(hi) < 0.0) hi *= 2.0;
  double k = k0 / std::sqrt(std::tanh(k0 * d));  // Eckart (1952)
  if (!(k >= lo && k <= hi)) k = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(k * d);
    const double fk = g * k * t - w * w;
    if (fk < 0.0) lo = k; else hi = k;
    if (std::abs(fk) <= 4e-16 * w * w) break;
    const double dfk = g * t + g * k * d * (1.0 - t * t);
    double next = k - fk / dfk;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == k) break;
    k = next;
  }
  return k;
}

double depthAttenuation(double k, double y, double d) {
  // cosh(k y) / sinh(k d) = (e^{k(y-d)} + e^{-k(y+d)}) / (1 - e^{-2 k d}).
  return (std::exp(k * (y - d)) + std::exp(-k * (y + d))) / -std::expm1(-2.0 * k * d);
}

}  // namespace spud::hydro
