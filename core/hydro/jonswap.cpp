#include "core/hydro/jonswap.h"

#include <cmath>
#include <numbers>

#include "core/util/error.h"

namespace spud::hydro {

double SeaState::omegaPeak() const { return 2.0 * std::numbers::pi / Tp; }

SeaState franklinSea() { return {"franklin", 7.59, 11.13, 4.7}; }
SeaState elginSea() { return {"elgin", 7.44, 11.13, 6.24}; }

SeaState seaStateByName(const std::string& name, const std::string& field) {
  if (name == "franklin") return franklinSea();
  if (name == "elgin") return elginSea();
  throw InputError(field, "unknown sea state '" + name + "' (known: franklin, elgin)");
}

void validateSeaState(const SeaState& s) {
  if (!(s.Hs > 0.0) || !std::isfinite(s.Hs)) throw InputError("sea.Hs", "the significant wave height must be positive");
  if (!(s.Tp > 0.0) || !std::isfinite(s.Tp)) throw InputError("sea.Tp", "the peak period must be positive");
  if (!(s.gamma >= 1.0) || !std::isfinite(s.gamma)) throw InputError("sea.gamma", "the peak enhancement factor must be at least 1");
  if (!(s.sigmaLow > 0.0)) throw InputError("sea.sigma_low", "the spectral width must be positive");
  if (!(s.sigmaHigh > 0.0)) throw InputError("sea.sigma_high", "the spectral width must be positive");
}

namespace {

double peakExponent(const SeaState& s, double w, double wp) {
  const double sigma = w <= wp ? s.sigmaLow : s.sigmaHigh;
  const double d = (w - wp) / (sigma * wp);
  return std::exp(-0.5 * d * d);
}

// m0 of the A = 1 spectrum over Hs^2/16. With x = (wp/w)^4 the Pierson-Moskowitz part
// becomes (Hs^2/16) 5/4 exp(-5/4 x) dx, so the ratio is int_0^inf 5/4 exp(-5/4 x)
// gamma^r(w(x)) dx: a smooth integrand, composite Simpson on [0, 40] (exp(-50) beyond).
double peakEnhancementIntegral(const SeaState& s, double wp) {
  const int n = 40000;  // even
  const double xMax = 40.0, h = xMax / n;
  const double lg = std::log(s.gamma);
  auto f = [&](double x) {
    if (x <= 0.0) return 1.25;  // w -> inf: r -> 0, gamma^0 = 1
    const double w = wp * std::pow(x, -0.25);
    return 1.25 * std::exp(-1.25 * x + lg * peakExponent(s, w, wp));
  };
  double sum = f(0.0) + f(xMax);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(i * h);
  return sum * h / 3.0;
}

}  // namespace

Jonswap::Jonswap(const SeaState& sea, JonswapNormalisation norm) : sea_(sea) {
  validateSeaState(sea);
  wp_ = sea.omegaPeak();
  enhancement_ = peakEnhancementIntegral(sea, wp_);
  A_ = norm == JonswapNormalisation::Exact ? 1.0 / enhancement_ : 1.0 - 0.287 * std::log(sea.gamma);
}

double Jonswap::operator()(double w) const {
  if (!(w > 0.0)) return 0.0;
  const double q = wp_ / w, q4 = q * q * q * q;
  const double pm = 5.0 / 16.0 * sea_.Hs * sea_.Hs * q4 / w * std::exp(-1.25 * q4);
  return A_ * pm * std::pow(sea_.gamma, peakExponent(sea_, w, wp_));
}

}  // namespace spud::hydro
