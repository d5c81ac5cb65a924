#pragma once
// Classical sub-bin peak estimators on a spectrum with uniform line spacing df (Hz),
// line k at k df. They refine a local maximum at line k (0 < k < size-1).
#include <Eigen/Core>
#include <vector>

namespace spud::cal {

// Parabola through the log power at k-1, k, k+1 (a Gaussian fit, much less biased than
// a parabola on the power itself). Returns the frequency in Hz and, through `peakPower`,
// the interpolated power.
double quadraticPeak(const Eigen::Ref<const Eigen::VectorXd>& power, Eigen::Index k, double df,
                     double* peakPower = nullptr);

// Jacobsen's estimator on a complex spectrum: delta = -Re((X[k+1] - X[k-1]) /
// (2 X[k] - X[k-1] - X[k+1])), exact for a pure tone in a rectangular window without
// zero padding and a good estimator on padded spectra. Returns Hz.
double jacobsenPeak(const Eigen::Ref<const Eigen::VectorXcd>& X, Eigen::Index k, double df);

// Half-power (-3 dB) bandwidth damping ratio zeta = (f2 - f1) / (2 f_peak) around the
// maximum at line k, with the crossings linearly interpolated in power. Returns a
// negative value when a crossing is not inside the spectrum (peak too wide or merged).
double halfPowerDamping(const Eigen::Ref<const Eigen::VectorXd>& power, Eigen::Index k, double df);

struct PeakSearch {
  Eigen::Index kMin = 1, kMax = 0;  // lines searched
  Eigen::Index separation = 1;      // a peak is the largest within +- this many lines
  double relative = 0.01;           // at least this fraction of the largest peak
  // At least this multiple of the band's median power (the noise floor: an averaged
  // noise spectrum rarely rises 3x above its median, a resonance does by orders).
  double floorRatio = 10.0;
  // At least this multiple of the higher of its two valleys (the minima between it and
  // the nearest higher line on each side): a bump on a resonance's skirt is not a mode.
  double prominence = 4.0;
  int maxPeaks = 3;
};

// Indices of the peaks that pass every criterion, by decreasing power.
std::vector<Eigen::Index> findPeaks(const Eigen::Ref<const Eigen::VectorXd>& power, const PeakSearch& search);

}  // namespace spud::cal
