#include "core/analysis/frequency_response.h"

#include <Eigen/LU>

namespace spud {

Eigen::MatrixXcd receptanceTimes(const StructuralMatrices& s, double w, const Eigen::MatrixXd& B) {
  using C = std::complex<double>;
  const Eigen::MatrixXcd Z = s.K.cast<C>() + C(0.0, w) * s.C.cast<C>() - (w * w) * s.M.cast<C>();
  return Z.partialPivLu().solve(B.cast<C>());
}

Eigen::MatrixXcd outputTransfer(const FrameModel& model, const StructuralMatrices& s,
                                const std::vector<OutputSpec>& outputs, const Eigen::MatrixXd& B, double w) {
  using C = std::complex<double>;
  const Eigen::MatrixXcd GB = receptanceTimes(s, w, B);
  const Eigen::MatrixXd S = outputSelectors(model, outputs);
  Eigen::MatrixXcd H = S.cast<C>() * GB;
  for (Eigen::Index i = 0; i < H.rows(); ++i)
    H.row(i) *= std::pow(C(0.0, w), static_cast<int>(outputs[static_cast<size_t>(i)].derivative));
  return H;
}

Eigen::MatrixXcd propagatePsd(const Eigen::MatrixXcd& H, const Eigen::MatrixXcd& Sin) { return H * Sin * H.adjoint(); }

Eigen::VectorXd forcePattern(const FrameModel& model, const Location& at, Component c) {
  return model.selector(at, c).transpose();
}

}  // namespace spud
