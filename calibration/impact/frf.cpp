#include "calibration/impact/frf.h"

#include "core/util/error.h"

namespace spud::cal {

FrfEstimate estimateFrf(const std::vector<Eigen::VectorXcd>& force, const std::vector<Eigen::MatrixXcd>& responses,
                        const Eigen::VectorXd& frequency) {
  if (force.empty() || force.size() != responses.size()) throw InputError("FRF", "needs one force spectrum per hit");
  const Eigen::Index L = frequency.size(), C = responses.front().cols();
  Eigen::VectorXd gff = Eigen::VectorXd::Zero(L);
  Eigen::MatrixXd gxx = Eigen::MatrixXd::Zero(L, C);
  Eigen::MatrixXcd gfx = Eigen::MatrixXcd::Zero(L, C);
  for (std::size_t h = 0; h < force.size(); ++h) {
    if (force[h].size() != L || responses[h].rows() != L || responses[h].cols() != C)
      throw InputError("FRF", "hit " + std::to_string(h + 1) + " has spectra of a different size");
    gff += force[h].cwiseAbs2();
    gxx += responses[h].cwiseAbs2();
    gfx += (responses[h].array().colwise() * force[h].conjugate().array()).matrix();
  }
  FrfEstimate e;
  e.frequency = frequency;
  e.averages = static_cast<int>(force.size());
  e.H1.resize(L, C);
  e.H2.resize(L, C);
  e.coherence.resize(L, C);
  for (Eigen::Index c = 0; c < C; ++c)
    for (Eigen::Index k = 0; k < L; ++k) {
      const std::complex<double> g = gfx(k, c);
      e.H1(k, c) = gff[k] > 0.0 ? g / gff[k] : 0.0;
      e.H2(k, c) = std::abs(g) > 0.0 ? gxx(k, c) / std::conj(g) : 0.0;
      const double den = gff[k] * gxx(k, c);
      e.coherence(k, c) = den > 0.0 ? std::norm(g) / den : 0.0;
    }
  return e;
}

}  // namespace spud::cal
