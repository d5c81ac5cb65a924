#pragma once
// Windows for impact-test records (beyond the Rectangular/Hann of welch.h): the force
// window that keeps the hammer pulse and zeroes the noise after it, and the exponential
// window that forces a lightly damped response to decay inside the record.
#include <Eigen/Core>

namespace spud::dsp {

// Force window of n samples: 1 on [0, width), a half-cosine taper to 0 over `taper`
// samples after it, 0 beyond. Requires 0 < width <= n, taper >= 0.
Eigen::VectorXd forceWindow(Eigen::Index n, Eigen::Index width, Eigen::Index taper = 0);

// Exponential window w[i] = exp(-i / (tau * fs)) of n samples, with tau chosen so that
// the last sample is `endValue` (0 < endValue <= 1): tau = (n-1) / (fs * -ln(endValue)).
struct ExponentialWindow {
  Eigen::VectorXd w;
  double tau = 0.0;  // s
  // The window adds damping: a mode at omega (rad/s) measured with it shows
  // zeta_measured = zeta_true + 1 / (tau * omega). Subtract this to correct.
  double addedDampingRatio(double omegaRadPerS) const { return 1.0 / (tau * omegaRadPerS); }
};
ExponentialWindow exponentialWindow(Eigen::Index n, double fs, double endValue);

// Element-wise product; throws spud::Error when the sizes differ.
Eigen::VectorXd applyWindow(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& w);

}  // namespace spud::dsp
