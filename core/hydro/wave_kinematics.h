#pragma once
// Linear (Airy) wave kinematics, thesis eq. 2.9, with the sea bed at y = 0 and the still
// water level at y = d. A wave component eta = a cos(w t - k x + phi) has the horizontal
// particle velocity and acceleration
//   u(x, y, t)  =  w   c(y) a cos(w t - k x + phi),
//   u'(x, y, t) = -w^2 c(y) a sin(w t - k x + phi),   c(y) = cosh(k y) / sinh(k d),
// with k from the dispersion relation w^2 = g k tanh(k d). In complex notation
// (eta = Re(A e^{i w t})) the transfers from the elevation at x to u and u' are w c(y)
// and i w^2 c(y).
namespace spud::hydro {

// Wave number k (rad/m) of circular frequency w (rad/s) in water of depth d (m):
// Newton on g k tanh(k d) - w^2 from Eckart's approximation, safeguarded by bisection;
// the relative residual is at rounding level (~1e-15). Throws spud::Error for w <= 0,
// d <= 0 or g <= 0.
double waveNumber(double omega, double depth, double g = 9.81);

// c(y) = cosh(k y) / sinh(k d), evaluated without overflow for large k d (y in [0, d]).
double depthAttenuation(double k, double y, double depth);

}  // namespace spud::hydro
