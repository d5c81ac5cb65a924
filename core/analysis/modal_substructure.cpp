#include "core/analysis/modal_substructure.h"

#include "core/analysis/modal.h"
#include "core/util/error.h"

namespace spud {

ModalSubstructure::ModalSubstructure(const FrameModel& model, const Substructure& sub,
                                     const std::vector<OutputSpec>& outputs, double alpha, double beta) {
  const ModalResult m = modalAnalysis(sub.Krr, sub.Mrr, [&](int i) { return model.dofLabel(sub.internalDofs()[i]); });
  omega2_ = m.omega.array().square();
  damping_ = alpha + beta * omega2_;
  gM_ = m.phi.transpose() * sub.Mrj;
  gC_ = m.phi.transpose() * sub.Crj;
  gK_ = m.phi.transpose() * sub.Krj;
  const Eigen::MatrixXd S = outputSelectors(model, outputs);
  outModal_.resize(S.rows(), m.phi.cols());
  outInterface_.resize(S.rows(), sub.nj());
  for (Eigen::Index i = 0; i < S.rows(); ++i) {
    Eigen::RowVectorXd sr, sj;
    sub.split(S.row(i), sr, sj);
    outModal_.row(i) = sr * m.phi;
    outInterface_.row(i) = sj;
    derivative_.push_back(outputs[static_cast<size_t>(i)].derivative);
  }
}

Eigen::MatrixXd ModalSubstructure::run(const Eigen::MatrixXd& aj, double dt) const {
  if (aj.rows() != gM_.cols())
    throw InputError("interface accelerations", "expected " + std::to_string(gM_.cols()) + " signals, got " + std::to_string(aj.rows()));
  const Eigen::Index steps = aj.cols(), nm = omega2_.size();
  Eigen::MatrixXd vj, uj;
  integrateTrapezoid(aj, dt, vj, uj);
  const Eigen::MatrixXd F = -(gM_ * aj + gC_ * vj + gK_ * uj);  // modal forces, modes x steps
  // Average-acceleration Newmark constants (gamma = 1/2, beta = 1/4), as in newmark().
  const double a0 = 4.0 / (dt * dt), a1 = 2.0 / dt, a2 = 4.0 / dt, a6 = dt / 2.0, a7 = dt / 2.0;
  const Eigen::ArrayXd keff = omega2_ + a0 + a1 * damping_;
  Eigen::MatrixXd Q(nm, steps), Qd(nm, steps), Qdd(nm, steps);
  Q.col(0).setZero();
  Qd.col(0).setZero();
  Qdd.col(0) = F.col(0);  // equilibrium at rest
  // Plain loops over contiguous columns: no temporaries inside the time loop.
  for (Eigen::Index k = 0; k + 1 < steps; ++k) {
    const double *q = Q.col(k).data(), *qd = Qd.col(k).data(), *qdd = Qdd.col(k).data(), *f = F.col(k + 1).data();
    double *qn = Q.col(k + 1).data(), *qdn = Qd.col(k + 1).data(), *qddn = Qdd.col(k + 1).data();
    for (Eigen::Index m = 0; m < nm; ++m) {
      // a3 = 1, a4 = 1, a5 = 0 for average acceleration.
      const double p = f[m] + (a0 * q[m] + a2 * qd[m] + qdd[m]) + damping_[m] * (a1 * q[m] + qd[m]);
      qn[m] = p / keff[m];
      qddn[m] = a0 * (qn[m] - q[m]) - a2 * qd[m] - qdd[m];
      qdn[m] = qd[m] + a6 * qdd[m] + a7 * qddn[m];
    }
  }
  Eigen::MatrixXd y(outModal_.rows(), steps);
  for (Eigen::Index i = 0; i < y.rows(); ++i) {
    const Derivative d = derivative_[static_cast<size_t>(i)];
    const Eigen::MatrixXd& modal = d == Derivative::Acceleration ? Qdd : d == Derivative::Velocity ? Qd : Q;
    const Eigen::MatrixXd& iface = d == Derivative::Acceleration ? aj : d == Derivative::Velocity ? vj : uj;
    y.row(i) = outModal_.row(i) * modal + outInterface_.row(i) * iface;
  }
  if (!y.allFinite()) throw NumericalError("the modal substructure response became non-finite");
  return y;
}

}  // namespace spud
