#include "core/dsp/random_signal.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/dsp/fft.h"
#include "core/util/error.h"
#include "core/util/rng.h"

namespace spud::dsp {

Eigen::VectorXd bandLimitedNoise(Eigen::Index n, double fs, double fLow, double fHigh, std::uint64_t seed) {
  if (n < 2) throw Error("random signal: need at least 2 samples");
  if (!(fs > 0.0)) throw Error("random signal: sample rate must be positive");
  if (!(fHigh > fLow) || fLow < 0.0 || fHigh > fs / 2.0 * (1.0 + 1e-12)) {
    std::ostringstream m;
    m << "random signal: band [" << fLow << ", " << fHigh << "] Hz must satisfy 0 <= low < high <= Nyquist ("
      << fs / 2.0 << " Hz)";
    throw Error(m.str());
  }
  Rng rng(seed);
  const Eigen::Index lines = n / 2 + 1;
  Eigen::VectorXcd X = Eigen::VectorXcd::Zero(lines);
  const double df = fs / static_cast<double>(n);
  Eigen::Index used = 0;
  for (Eigen::Index k = 0; k < lines; ++k) {
    const double f = static_cast<double>(k) * df;
    const double phase = 2.0 * std::numbers::pi * rng.uniform();  // drawn for every line: stable streams
    if (f < fLow || f > fHigh || k == 0) continue;                 // no DC: a drive signal has zero mean
    const bool nyquist = (n % 2 == 0 && k == lines - 1);
    X[k] = nyquist ? std::complex<double>(std::cos(phase), 0.0) : std::polar(1.0, phase);
    ++used;
  }
  if (used == 0) throw Error("random signal: the band holds no frequency line; lengthen the record");
  Eigen::VectorXd x = irfft(X, n, /*portable=*/true);
  const double rms = std::sqrt(x.squaredNorm() / static_cast<double>(n));
  return x / rms;
}

}  // namespace spud::dsp
