#pragma once
// Numerical differentiation, e.g. the gyro's angular velocity (rad/s) to angular
// acceleration (rad/s^2). Two methods, with their error on analytic signals reported
// by tests/core/dsp_conditioning:
//  * spectral: multiply by i*omega in the frequency domain. The line through the first
//    and last samples is removed first and its slope added back, and the rest is
//    extended oddly, so the periodic extension has no jump in value or slope; this keeps
//    the end effects small for a record that is not periodic.
//  * smoothing (Savitzky-Golay, local least-squares polynomial): the derivative of a
//    quadratic fitted over 2m+1 samples; m = 1 is the central difference the study's
//    interpolation-based differentiation amounts to. Larger m suppresses noise (gain
//    falls off above about fs / (2m+1)).
#include <Eigen/Core>

namespace spud::dsp {

// Derivative per second of x sampled at fs (Hz). maxHz > 0 zeroes lines above it
// (differentiation amplifies high-frequency noise by omega).
Eigen::VectorXd spectralDerivative(const Eigen::Ref<const Eigen::VectorXd>& x, double fs, double maxHz = 0.0);

// Savitzky-Golay derivative with half-width m >= 1; at the ends the window shrinks and
// the first/last sample use a second-order one-sided difference.
Eigen::VectorXd smoothingDerivative(const Eigen::Ref<const Eigen::VectorXd>& x, double fs, int m = 1);

}  // namespace spud::dsp
