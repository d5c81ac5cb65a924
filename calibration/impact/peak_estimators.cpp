#include "calibration/impact/peak_estimators.h"

#include <algorithm>
#include <cmath>

namespace spud::cal {

double quadraticPeak(const Eigen::Ref<const Eigen::VectorXd>& p, Eigen::Index k, double df, double* peakPower) {
  const double a = std::log(std::max(p[k - 1], 1e-300)), b = std::log(std::max(p[k], 1e-300)),
               c = std::log(std::max(p[k + 1], 1e-300));
  const double den = a - 2.0 * b + c;
  const double delta = den < 0.0 ? std::clamp(0.5 * (a - c) / den, -0.5, 0.5) : 0.0;
  if (peakPower) *peakPower = std::exp(b - 0.25 * (a - c) * delta);
  return (static_cast<double>(k) + delta) * df;
}

double jacobsenPeak(const Eigen::Ref<const Eigen::VectorXcd>& X, Eigen::Index k, double df) {
  const std::complex<double> den = 2.0 * X[k] - X[k - 1] - X[k + 1];
  const double delta = std::abs(den) > 0.0 ? std::clamp(-((X[k + 1] - X[k - 1]) / den).real(), -0.5, 0.5) : 0.0;
  return (static_cast<double>(k) + delta) * df;
}

double halfPowerDamping(const Eigen::Ref<const Eigen::VectorXd>& p, Eigen::Index k, double df) {
  double peak = 0.0;
  const double fPeak = quadraticPeak(p, k, df, &peak);
  const double half = 0.5 * peak;
  Eigen::Index i = k;
  while (i > 0 && p[i] > half) --i;
  if (p[i] > half) return -1.0;
  const double f1 = (i + (half - p[i]) / (p[i + 1] - p[i])) * df;
  Eigen::Index j = k;
  while (j < p.size() - 1 && p[j] > half) ++j;
  if (p[j] > half) return -1.0;
  const double f2 = (j - 1 + (p[j - 1] - half) / (p[j - 1] - p[j])) * df;
  return (f2 - f1) / (2.0 * fPeak);
}

std::vector<Eigen::Index> findPeaks(const Eigen::Ref<const Eigen::VectorXd>& p, const PeakSearch& s) {
  const Eigen::Index kMin = std::max<Eigen::Index>(s.kMin, 1), kMax = std::min<Eigen::Index>(s.kMax, p.size() - 2);
  std::vector<Eigen::Index> peaks;
  if (kMax < kMin) return peaks;
  std::vector<double> band(p.data() + kMin, p.data() + kMax + 1);
  std::nth_element(band.begin(), band.begin() + band.size() / 2, band.end());
  const double floor = band[band.size() / 2];
  auto valley = [&](Eigen::Index k, int dir) {
    double v = p[k];
    for (Eigen::Index j = k + dir; j >= kMin && j <= kMax && p[j] <= p[k]; j += dir) v = std::min(v, p[j]);
    return v;
  };
  for (Eigen::Index k = kMin; k <= kMax; ++k) {
    const Eigen::Index lo = std::max<Eigen::Index>(0, k - s.separation),
                       hi = std::min<Eigen::Index>(p.size() - 1, k + s.separation);
    if (!(p[k] > 0.0) || p[k] < p.segment(lo, hi - lo + 1).maxCoeff() || !(p[k] > p[k - 1])) continue;
    if (p[k] < s.floorRatio * floor) continue;
    if (p[k] < s.prominence * std::max(valley(k, -1), valley(k, +1))) continue;
    peaks.push_back(k);
  }
  std::sort(peaks.begin(), peaks.end(), [&](Eigen::Index a, Eigen::Index b) { return p[a] > p[b]; });
  if (!peaks.empty()) {
    const double top = p[peaks.front()];
    peaks.erase(std::remove_if(peaks.begin(), peaks.end(), [&](Eigen::Index k) { return p[k] < s.relative * top; }),
                peaks.end());
  }
  if (static_cast<int>(peaks.size()) > s.maxPeaks) peaks.resize(s.maxPeaks);
  return peaks;
}

}  // namespace spud::cal
