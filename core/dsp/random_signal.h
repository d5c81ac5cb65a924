#pragma once
// Band-limited Gaussian random noise, shaped in the frequency domain: flat magnitude
// inside [fLow, fHigh], zero outside, independent uniform random phases, inverse FFT.
// The in-band spectrum is flat by construction; the amplitude distribution is Gaussian
// by the central limit theorem. Deterministic for a given seed on every machine.
#include <Eigen/Core>
#include <cstdint>

namespace spud::dsp {

// n samples at fs Hz with unit RMS (before any scaling). Throws spud::Error if the band
// is empty or above Nyquist.
Eigen::VectorXd bandLimitedNoise(Eigen::Index n, double fs, double fLow, double fHigh, std::uint64_t seed);

}  // namespace spud::dsp
