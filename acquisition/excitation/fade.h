#pragma once
// Cosine fade-in and fade-out, so the shaker never sees a step: the drive starts and
// ends at exactly zero and reaches full level after `ramp` samples.
//
// The fades multiply the signal, so they convolve its spectrum with their own: a little
// energy leaks just outside the band (within about 1/ramp Hz of the band edges). The
// excitation tests quantify that leakage.
#include <Eigen/Core>

namespace spud::acq {

// Window of n samples: w[i] = (1 - cos(pi i / ramp)) / 2 for i < ramp, mirrored at the
// end, 1 in between. Requires 2 * ramp <= n (ramp >= 1); w[0] = w[n-1] = 0.
Eigen::VectorXd fadeWindow(Eigen::Index n, Eigen::Index ramp);

// x .* fadeWindow(x.size(), ramp), in place.
void applyFades(Eigen::Ref<Eigen::VectorXd> x, Eigen::Index ramp);

}  // namespace spud::acq
