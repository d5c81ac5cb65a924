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

#include "core/analysis/modal.h"
#include "core/util/error.h"

namespace spud {

ModalTransfer::ModalTransfer(const FrameModel& model, const StructuralMatrices& s, const std::vector<OutputSpec>& outputs,
                             const Eigen::MatrixXd& B) {
  const ModalResult m = modalAnalysis(s.K, s.M, [&](int i) { return model.dofLabel(i); });
  const Eigen::MatrixXd cm = m.phi.transpose() * s.C * m.phi;
  const double scale = std::max(cm.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  if ((cm - Eigen::MatrixXd(cm.diagonal().asDiagonal())).cwiseAbs().maxCoeff() > 1e-8 * scale)
    throw Error("modal transfer functions need classical damping (Rayleigh or modal)");
  omega2_ = m.omega.cwiseAbs2();
  c_ = cm.diagonal();
  left_ = outputSelectors(model, outputs) * m.phi;
  right_ = m.phi.transpose() * B;
  for (const OutputSpec& o : outputs) derivative_.push_back(static_cast<int>(o.derivative));
}

Eigen::MatrixXcd ModalTransfer::at(double w) const {
  using C = std::complex<double>;
  Eigen::VectorXcd h(omega2_.size());
  for (Eigen::Index k = 0; k < h.size(); ++k) h[k] = 1.0 / C(omega2_[k] - w * w, w * c_[k]);
  Eigen::MatrixXcd H = left_.cast<C>() * h.asDiagonal() * right_.cast<C>();
  for (Eigen::Index i = 0; i < H.rows(); ++i) H.row(i) *= std::pow(C(0.0, w), derivative_[static_cast<size_t>(i)]);
  return H;
}

}  // namespace spud
