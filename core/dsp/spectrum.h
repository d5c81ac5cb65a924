#pragma once
// Zero-padded spectra for impact records: 4096 samples at 1 kS/s give 0.244 Hz lines;
// 2048 samples + 14336 trailing zeros = 16384 points give 0.122 Hz.
#include <Eigen/Core>

namespace spud::dsp {

struct Spectrum {
  Eigen::VectorXd frequency;  // Hz, nfft/2+1 lines, spacing fs/nfft
  Eigen::VectorXcd X;         // DFT of the zero-padded signal (rfft, unscaled)
  Eigen::Index signalLength = 0;
  Eigen::Index nfft = 0;
  // Single-sided amplitude of a sine in the signal: 2|X|/signalLength (DC and Nyquist
  // not doubled); with zero padding the peak line still reads the sine's amplitude when
  // the frequency falls on a line.
  Eigen::VectorXd amplitude() const;
};

// x (optionally windowed by the caller) zero-padded to nfft >= x.size().
Spectrum zeroPaddedSpectrum(const Eigen::Ref<const Eigen::VectorXd>& x, double fs, Eigen::Index nfft);

}  // namespace spud::dsp
