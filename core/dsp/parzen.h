#pragma once
// Parzen-window smoothing of spectra (thesis Appendix B): each line becomes the weighted
// mean of its neighbours within p lines, with the Parzen lag weights
//   w_j = 1 - 6 (j/p)^2 + 6 (|j|/p)^3   for |j| <= p/2,
//   w_j = 2 (1 - |j|/p)^3                for p/2 < |j| <= p.
// Near the ends the window is cut and the remaining weights renormalised, so a constant
// spectrum stays constant. Works for real (PSD) and complex (cross-spectra) lines.
#include <Eigen/Core>

namespace spud::dsp {

// The 2p+1 weights w_{-p}..w_{p} (unnormalised; w_0 = 1, w_{+-p} = 0).
Eigen::VectorXd parzenWeights(int p);

Eigen::VectorXd parzenSmooth(const Eigen::Ref<const Eigen::VectorXd>& spectrum, int p);
Eigen::VectorXcd parzenSmooth(const Eigen::Ref<const Eigen::VectorXcd>& spectrum, int p);

}  // namespace spud::dsp
