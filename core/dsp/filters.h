#pragma once
// Zero-phase band-pass filter for the time-domain fitness "filter window" (the study's
// 200-500 Hz): applied in the frequency domain with a real gain, so the phase is exactly
// zero and no group delay shifts the response against the model's.
//
// The record is extended by its mirror image before the FFT (x, then x reversed), which
// makes it periodic without a jump, so the circular transform causes no wrap-around
// transient at the ends. Gain: 1 on [lowHz, highHz], a raised-cosine roll-off over
// `transitionHz` outside each edge, 0 beyond. lowHz = 0 gives a low-pass, highHz >= fs/2
// a high-pass.
#include <Eigen/Core>

namespace spud::dsp {

struct BandPassOptions {
  double lowHz = 0.0;
  double highHz = 0.0;
  double transitionHz = 5.0;  // roll-off width on each side; 0 = brick wall
};

Eigen::VectorXd bandPassZeroPhase(const Eigen::Ref<const Eigen::VectorXd>& x, double fs, const BandPassOptions& o);

// The filter's gain at frequency f (Hz), for tests and plots.
double bandPassGain(double f, const BandPassOptions& o);

}  // namespace spud::dsp
