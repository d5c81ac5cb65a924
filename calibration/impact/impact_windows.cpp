#include "calibration/impact/impact_windows.h"

#include <cmath>
#include <numbers>

namespace spud::cal {

double exponentialTau(Eigen::Index n, Eigen::Index trigger, double fs, double endValue) {
  const double span = static_cast<double>(n - 1 - trigger) / fs;
  return span / -std::log(endValue);
}

Eigen::VectorXd exponentialWindow(Eigen::Index n, Eigen::Index trigger, double fs, double tau) {
  Eigen::VectorXd w(n);
  for (Eigen::Index i = 0; i < n; ++i) w[i] = i <= trigger ? 1.0 : std::exp(-static_cast<double>(i - trigger) / (tau * fs));
  return w;
}

Eigen::VectorXd forceWindow(Eigen::Index n, Eigen::Index trigger, double fs, double duration, double taper) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  const double end = trigger + duration * fs, taperSamples = std::max(taper * fs, 1.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i);
    if (t <= end) w[i] = 1.0;
    else if (t < end + taperSamples) w[i] = 0.5 * (1.0 + std::cos(std::numbers::pi * (t - end) / taperSamples));
  }
  return w;
}

double exponentialDampingCorrection(double tau, double fn) { return 1.0 / (tau * 2.0 * std::numbers::pi * fn); }

}  // namespace spud::cal
