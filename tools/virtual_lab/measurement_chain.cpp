#include "tools/virtual_lab/measurement_chain.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace spud::vlab {

void firstOrderFilter(Eigen::VectorXd& x, double h, double fcHz, bool highpass) {
  if (!(fcHz > 0.0) || x.size() == 0) return;
  // H(s) = wc/(s+wc) or s/(s+wc); s = K (1 - z^-1)/(1 + z^-1), K = wc / tan(wc h / 2).
  const double wc = 2.0 * std::numbers::pi * fcHz;
  const double K = wc / std::tan(wc * h / 2.0);
  const double a1 = (wc - K) / (K + wc);
  const double b0 = highpass ? K / (K + wc) : wc / (K + wc);
  const double b1 = highpass ? -b0 : b0;
  double xPrev = 0.0, yPrev = 0.0;  // at rest before the record
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double xi = x[i];
    const double yi = b0 * xi + b1 * xPrev - a1 * yPrev;
    xPrev = xi;
    yPrev = yi;
    x[i] = yi;
  }
}

Eigen::VectorXd decimate(const Eigen::VectorXd& x, double h, double t0, double T, int points, double delay) {
  const double fc = 0.42 / T;
  const double halfWidth = 24.0 * T;
  const Eigen::Index n = x.size();
  auto kernel = [&](double t, Eigen::Index& j0, std::vector<double>& w) {
    j0 = static_cast<Eigen::Index>(std::ceil((t - halfWidth) / h));
    const auto j1 = static_cast<Eigen::Index>(std::floor((t + halfWidth) / h));
    w.assign(static_cast<std::size_t>(std::max<Eigen::Index>(j1 - j0 + 1, 0)), 0.0);
    double wsum = 0.0;
    for (Eigen::Index j = j0; j <= j1; ++j) {
      const double tau = t - j * h;
      const double u = tau / halfWidth;  // -1..1
      const double win = 0.42 + 0.5 * std::cos(std::numbers::pi * u) + 0.08 * std::cos(2.0 * std::numbers::pi * u);
      const double arg = 2.0 * fc * tau;
      const double sinc = std::abs(arg) < 1e-12 ? 1.0 : std::sin(std::numbers::pi * arg) / (std::numbers::pi * arg);
      w[static_cast<std::size_t>(j - j0)] = win * sinc;
      wsum += win * sinc;
    }
    for (double& v : w) v /= wsum;
  };
  auto apply = [&](Eigen::Index j0, const std::vector<double>& w) {
    double acc = 0.0;
    for (std::size_t m = 0; m < w.size(); ++m) {
      const Eigen::Index j = j0 + static_cast<Eigen::Index>(m);
      acc += w[m] * (j < 0 ? 0.0 : x[std::min(j, n - 1)]);
    }
    return acc;
  };
  Eigen::VectorXd y(points);
  std::vector<double> w;
  Eigen::Index j0 = 0;
  const double ratio = T / h;
  const auto os = static_cast<Eigen::Index>(std::llround(ratio));
  if (std::abs(ratio - static_cast<double>(os)) < 1e-9 * ratio) {
    // Integer oversampling: the same kernel, shifted by os fine samples per output.
    kernel(t0 - delay, j0, w);
    for (int k = 0; k < points; ++k) y[k] = apply(j0 + k * os, w);
    return y;
  }
  for (int k = 0; k < points; ++k) {
    kernel(t0 + k * T - delay, j0, w);
    y[k] = apply(j0, w);
  }
  return y;
}

nlohmann::json ScreenSettings::toJson() const {
  return {{"volts_per_div", voltsPerDiv}, {"position_v", position}, {"lsb_v", lsb}, {"dc_offset_v", dcOffset},
          {"noise_rms_v", noiseRms},      {"clean_rms_v", cleanRms}, {"clipped_samples", clipped}};
}

namespace {

// Rounds up to 2 significant digits (a scope's fine vertical scale), so that the codes
// times the LSB are short decimals.
double roundUp2(double v) {
  if (!(v > 0)) return 1e-3;
  const double e = std::pow(10.0, std::floor(std::log10(v)) - 1);
  return std::ceil(v / e - 1e-9) * e;
}

}  // namespace

Eigen::VectorXd measureVolts(const Eigen::VectorXd& clean, double noisePercent, const ScopeSettings& scope, Rng& rng,
                             ScreenSettings& s) {
  const Eigen::Index n = clean.size();
  const double mean = clean.mean();
  s.cleanRms = std::sqrt((clean.array() - mean).square().mean());
  s.noiseRms = noisePercent / 100.0 * s.cleanRms;
  s.dcOffset = rng.uniform(-1.0, 1.0) * scope.dcOffsetRms * s.cleanRms;
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = clean[i] + s.dcOffset + s.noiseRms * rng.normal();
  const double lo = v.minCoeff(), hi = v.maxCoeff();
  // Rounding the scale up to 2 digits lowers the fill by up to 10%: aim above the minimum.
  const double fill = rng.uniform(std::min(scope.fillMin * 1.1, scope.fillMax), scope.fillMax);
  const double span = std::max(hi - lo, 1e-6);
  s.voltsPerDiv = roundUp2(span / fill / 8.0);
  s.lsb = s.voltsPerDiv / 25.0;
  // The technician centres the trace; the position knob moves in LSB steps.
  s.position = std::round(0.5 * (lo + hi) / s.lsb) * s.lsb;
  s.clipped = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    double code = std::round((v[i] - s.position) / s.lsb);
    if (code < -128 || code > 127) ++s.clipped;
    code = std::clamp(code, -128.0, 127.0);
    v[i] = s.position + code * s.lsb;
  }
  return v;
}

}  // namespace spud::vlab
