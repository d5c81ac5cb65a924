#pragma once
// The raw signal shapes behind the excitation types, before crest limiting, fades,
// level and tail. Random cores are built on spud::dsp::bandLimitedNoise (flat magnitude
// on every DFT line in the band, random phases, inverse FFT) and come with the
// magnitude target the crest limiter must keep.
#include <Eigen/Core>
#include <cstdint>

#include "acquisition/excitation/excitation_options.h"
#include "acquisition/excitation/psd_profile.h"

namespace spud::acq {

struct SpectralCore {
  Eigen::VectorXd samples;  // n samples, unit RMS, zero mean
  Eigen::VectorXd target;   // n/2+1 one-sided DFT magnitudes of `samples`; 0 outside the band
};

// Band-limited random noise of n samples at fs Hz: every line with lowHz <= f <= highHz
// (DC excluded) at equal magnitude with a random phase drawn from `seed`. As one period of
// a periodic signal this is the random-phase multisine.
SpectralCore randomCore(Eigen::Index n, double fs, const Band& band, std::uint64_t seed);

// Random noise whose line magnitudes follow sqrt(profile level) inside `band` (and the
// profile's range), with the phases of randomCore for the same seed.
SpectralCore profileCore(Eigen::Index n, double fs, const Band& band, const PsdProfile& profile, std::uint64_t seed);

// Unit-amplitude swept sine of n samples at fs Hz, sin(phase) with phase(0) = 0, whose
// instantaneous frequency goes from f0 to f1 Hz over n / fs seconds: linearly, or
// exponentially (constant time per octave; f0 > 0).
Eigen::VectorXd sweptSine(Eigen::Index n, double fs, double f0, double f1, SweepLaw law);

}  // namespace spud::acq
