#pragma once
// Least-squares fit of one mode to the magnitude of a (zero-padded) spectrum around its
// peak, by Ceres. The model is exact for a sampled free decay
//   x[n] = 2 Re(A z^n),  z = exp((-sigma + i omega_d) / fs),
// whose DFT at omega is A / (1 - z e^{-i omega/fs}) + conj(A) / (1 - conj(z) e^{-i omega/fs}),
// plus a complex constant C for the other modes' tails in the band. Fitting magnitudes
// makes the estimate blind to where the decay starts in the segment (a delay is a
// phase), so the pre-trigger and the hit's exact instant do not bias it.
// From (omega_d, sigma): omega_n = sqrt(omega_d^2 + sigma^2), zeta = sigma / omega_n.
#include <Eigen/Core>
#include <string>

namespace spud::cal {

struct SdofFitOptions {
  double sampleRate = 0.0;   // Hz
  double df = 0.0;           // Hz, line spacing of the spectrum
  Eigen::Index kLow = 0;     // fitted lines kLow..kHigh
  Eigen::Index kHigh = 0;
  double fInit = 0.0;        // Hz, initial damped frequency (e.g. quadraticPeak)
  double zetaInit = 0.02;    // initial damping ratio (e.g. halfPowerDamping)
  // Lines per independent line: the segment's zero-pad factor. Padded lines are
  // interpolated, not new data, so the least-squares covariance (which counts every line
  // as independent) is scaled by it.
  int zeroPadFactor = 1;
};

struct SdofFitSummary {
  bool converged = false;
  double dampedFrequency = 0.0;   // Hz
  double naturalFrequency = 0.0;  // Hz, sqrt(fd^2 + (sigma/2pi)^2)
  double dampingRatio = 0.0;      // of the data as fitted (window damping included)
  double decayRate = 0.0;         // sigma, 1/s
  double frequencyStdError = 0.0; // Hz, from ceres::Covariance, scaled for the padded lines
  double dampingStdError = 0.0;   // of dampingRatio, from the decay rate's variance (the same scaling)
  double amplitude = 0.0;         // |A| in spectrum units
  double rmsResidual = 0.0;       // relative to the band's peak magnitude
  std::string message;
};

// Throws spud::InputError for a band with fewer than 7 lines or invalid options.
SdofFitSummary fitSdofSpectrum(const Eigen::Ref<const Eigen::VectorXcd>& X, const SdofFitOptions& options);

}  // namespace spud::cal
