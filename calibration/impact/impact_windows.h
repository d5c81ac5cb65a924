#pragma once
// Windows of impact testing, on one analysis segment of n samples at sample rate fs
// whose hit crosses the trigger `trigger` samples after the segment start.
//
// Exponential: 1 up to the trigger, then exp(-(i - trigger) / (tau fs)). It forces the
// response to die out inside the segment (no leakage) at the price of added damping:
// the windowed decay rate is sigma + 1/tau, so a damping estimate from windowed data is
// corrected by exponentialDampingCorrection.
// Force: 1 from the segment start to `duration` after the trigger, a half-cosine taper
// of `taper` seconds, 0 after: keeps the hammer pulse and removes the channel's noise
// over the rest of the segment.
#include <Eigen/Core>

namespace spud::cal {

// tau (s) for which the exponential window falls to `endValue` (0 < endValue < 1) at
// the end of a segment of `n` samples with the trigger at `trigger`.
double exponentialTau(Eigen::Index n, Eigen::Index trigger, double fs, double endValue);

Eigen::VectorXd exponentialWindow(Eigen::Index n, Eigen::Index trigger, double fs, double tau);
Eigen::VectorXd forceWindow(Eigen::Index n, Eigen::Index trigger, double fs, double duration, double taper);

// The damping ratio an exponential window of time constant tau adds to a mode of
// natural frequency fn (Hz): 1 / (tau 2 pi fn). Subtract it from windowed estimates.
double exponentialDampingCorrection(double tau, double fn);

}  // namespace spud::cal
