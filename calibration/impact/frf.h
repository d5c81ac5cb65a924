#pragma once
// Frequency response functions of an instrumented-hammer test, averaged over hits:
//   H1 = G_fx / G_ff   (unbiased by noise on the response),
//   H2 = G_xx / G_xf   (unbiased by noise on the force),
//   coherence = |G_fx|^2 / (G_ff G_xx) in [0, 1],
// with G_ab = sum_hits conj(A) B over the hits' windowed spectra. With one hit the
// coherence is 1 by construction and says nothing; the summary counts the averages.
// Units: response unit per force unit (e.g. (m/s^2)/N).
#include <Eigen/Core>
#include <vector>

namespace spud::cal {

struct FrfEstimate {
  Eigen::VectorXd frequency;   // Hz, lines
  Eigen::MatrixXcd H1, H2;     // lines x response channels
  Eigen::MatrixXd coherence;   // lines x response channels
  int averages = 0;            // hits
};

// `force[h]` is the spectrum of hit h's force (lines), `responses[h]` its responses'
// spectra (lines x channels). Throws spud::InputError when sizes disagree or no hit.
FrfEstimate estimateFrf(const std::vector<Eigen::VectorXcd>& force, const std::vector<Eigen::MatrixXcd>& responses,
                        const Eigen::VectorXd& frequency);

}  // namespace spud::cal
