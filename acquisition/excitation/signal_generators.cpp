#include "acquisition/excitation/signal_generators.h"

#include <cmath>
#include <numbers>

#include "core/dsp/fft.h"
#include "core/dsp/random_signal.h"
#include "core/util/error.h"

namespace spud::acq {
namespace {

// The lines bandLimitedNoise fills: lowHz <= f <= highHz, DC excluded.
bool inBand(Eigen::Index k, double df, const Band& b) {
  const double f = static_cast<double>(k) * df;
  return k > 0 && f >= b.lowHz && f <= b.highHz;
}

}  // namespace

SpectralCore randomCore(Eigen::Index n, double fs, const Band& band, std::uint64_t seed) {
  SpectralCore c;
  c.samples = dsp::bandLimitedNoise(n, fs, band.lowHz, band.highHz, seed);
  const Eigen::VectorXcd X = dsp::rfft(c.samples, c.samples.size(), /*portable=*/true);
  const double df = fs / static_cast<double>(n);
  c.target = Eigen::VectorXd::Zero(X.size());
  // The magnitudes come from the transform (same scale as repair sees); the mask is the
  // generator's own rule, so round-off outside the band never becomes a target.
  for (Eigen::Index k = 0; k < X.size(); ++k)
    if (inBand(k, df, band)) c.target[k] = std::abs(X[k]);
  return c;
}

SpectralCore profileCore(Eigen::Index n, double fs, const Band& band, const PsdProfile& profile, std::uint64_t seed) {
  const Band b{std::max(band.lowHz, profile.lowHz()), std::min(band.highHz, profile.highHz())};
  const Eigen::VectorXd noise = dsp::bandLimitedNoise(n, fs, b.lowHz, b.highHz, seed);
  Eigen::VectorXcd X = dsp::rfft(noise, noise.size(), /*portable=*/true);
  const double df = fs / static_cast<double>(n);
  for (Eigen::Index k = 0; k < X.size(); ++k) {
    if (!inBand(k, df, b)) {
      X[k] = 0.0;
      continue;
    }
    const double a = std::abs(X[k]);
    const double m = std::sqrt(profile.level(static_cast<double>(k) * df));
    X[k] = a > 0.0 ? X[k] * (m / a) : std::complex<double>(m, 0.0);
  }
  SpectralCore c;
  c.samples = dsp::irfft(X, n, /*portable=*/true);
  const double rms = std::sqrt(c.samples.squaredNorm() / static_cast<double>(n));
  if (!(rms > 0.0)) throw Error("profile signal: the profile is zero on every line of the band");
  c.samples /= rms;
  c.target = X.cwiseAbs() / rms;
  return c;
}

Eigen::VectorXd sweptSine(Eigen::Index n, double fs, double f0, double f1, SweepLaw law) {
  const double T = static_cast<double>(n) / fs;
  const bool log = law == SweepLaw::Logarithmic;
  if (log && !(f0 > 0.0 && f1 > 0.0)) throw Error("swept sine: a logarithmic sweep needs frequencies above 0 Hz");
  const double rate = log ? std::log(f1 / f0) / T : 0.0;  // 1/s
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fs;
    // Phase in cycles, the integral of the instantaneous frequency.
    double cycles = 0.0;
    if (!log)
      cycles = f0 * t + (f1 - f0) * t * t / (2.0 * T);
    else if (std::abs(rate) < 1e-12)
      cycles = f0 * t;
    else
      cycles = f0 * std::expm1(rate * t) / rate;
    // Reduce before multiplying by 2 pi so long sweeps keep their phase accuracy.
    x[i] = std::sin(2.0 * std::numbers::pi * (cycles - std::floor(cycles)));
  }
  return x;
}

}  // namespace spud::acq
