#pragma once
// Welch-averaged one-sided power and cross-power spectral densities.
#include <Eigen/Core>
#include <vector>

namespace spud::dsp {

enum class Window { Rectangular, Hann };

// Window of n points; Hann is the periodic form (for spectral averaging).
Eigen::VectorXd makeWindow(Window w, Eigen::Index n);

struct WelchOptions {
  double sampleRate = 1.0;          // Hz
  Eigen::Index segment = 1024;      // samples per segment
  Eigen::Index overlap = -1;        // samples; -1 means segment/2
  Window window = Window::Hann;
  bool removeMean = true;           // subtract each segment's mean
};

// Cross-spectral density matrices of the columns of `x` (samples x channels):
// S[k](i, j) = 2/(fs sum w^2) * mean_segments X_i(f_k) conj(X_j(f_k)) (DC and Nyquist
// not doubled), so S = E[U U^H] like the model's G S_p G^H. Units: unit^2/Hz.
struct CrossSpectrum {
  Eigen::VectorXd frequency;            // Hz, segment/2+1 lines
  std::vector<Eigen::MatrixXcd> S;      // one channels x channels matrix per line
  int segments = 0;
};
CrossSpectrum welchCsd(const Eigen::Ref<const Eigen::MatrixXd>& x, const WelchOptions& opt);

// Auto-PSD of one signal (unit^2/Hz) on the same lines.
struct Psd {
  Eigen::VectorXd frequency;
  Eigen::VectorXd psd;
  int segments = 0;
};
Psd welchPsd(const Eigen::Ref<const Eigen::VectorXd>& x, const WelchOptions& opt);

}  // namespace spud::dsp
