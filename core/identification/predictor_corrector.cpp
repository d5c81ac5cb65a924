#include "core/identification/predictor_corrector.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <string>

#include "core/util/error.h"

namespace spud::ident {

Eigen::MatrixXd outputOnlyResponse(const Substructure& sub, const Eigen::MatrixXd& aj, const Eigen::MatrixXd& am,
                                   const OutputOnlyOptions& opt) {
  const Eigen::Index nr = sub.nr(), steps = aj.cols(), nm = static_cast<Eigen::Index>(opt.measured.size());
  if (aj.rows() != sub.nj())
    throw InputError("interface accelerations", "expected " + std::to_string(sub.nj()) + " signals, got " + std::to_string(aj.rows()));
  if (am.rows() != nm || am.cols() != steps)
    throw InputError("measured internal accelerations", "expected " + std::to_string(nm) + " x " + std::to_string(steps) + ", got " +
                                                            std::to_string(am.rows()) + " x " + std::to_string(am.cols()));
  if (static_cast<Eigen::Index>(opt.loaded.size()) != nr)
    throw InputError("predictor-corrector", "the load mask has " + std::to_string(opt.loaded.size()) + " entries for " +
                                                std::to_string(nr) + " internal DOFs");
  for (Eigen::Index d : opt.measured)
    if (d < 0 || d >= nr) throw InputError("predictor-corrector", "measured DOF " + std::to_string(d) + " is not an internal DOF");
  if (!(opt.dt > 0.0)) throw InputError("predictor-corrector", "the time step must be positive");
  Eigen::MatrixXd vj, uj;
  integrateTrapezoid(aj, opt.dt, vj, uj);
  // Load from the interface motion, eq. 2.15's right-hand side without P_r.
  const Eigen::MatrixXd Q = -(sub.Mrj * aj + sub.Crj * vj + sub.Krj * uj);
  const double dt = opt.dt, c0 = 4.0 / (dt * dt), c1 = 2.0 / dt;
  const Eigen::LLT<Eigen::MatrixXd> keff(sub.Krr + c0 * sub.Mrr + c1 * sub.Crr);
  if (keff.info() != Eigen::Success) throw NumericalError("predictor-corrector: the effective stiffness is not positive definite");
  const Eigen::LLT<Eigen::MatrixXd> mass(sub.Mrr);
  if (mass.info() != Eigen::Success) throw NumericalError("predictor-corrector: the internal mass matrix is not positive definite");

  // The loads' influence on the step: u_{k+1} gains Z P_L for loads P_L on the loaded DOFs
  // (Z = K_eff^-1 B), the measured accelerations G P_L (G = c0 Z on the measured rows).
  std::vector<Eigen::Index> loaded;
  for (Eigen::Index d = 0; d < nr; ++d)
    if (opt.loaded[static_cast<size_t>(d)]) loaded.push_back(d);
  const Eigen::Index nl = static_cast<Eigen::Index>(loaded.size());
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(nr, nl);
  for (Eigen::Index l = 0; l < nl; ++l) B(loaded[static_cast<size_t>(l)], l) = 1.0;
  const Eigen::MatrixXd Z = keff.solve(B);
  Eigen::MatrixXd G(nm, nl);
  for (Eigen::Index d = 0; d < nm; ++d) G.row(d) = c0 * Z.row(opt.measured[static_cast<size_t>(d)]);
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> lsq(G);

  Eigen::VectorXd u = Eigen::VectorXd::Zero(nr), v = Eigen::VectorXd::Zero(nr);
  Eigen::VectorXd a = mass.solve(Q.col(0));  // at rest at t = 0, as runSubstructure starts
  Eigen::MatrixXd out(nm, steps);
  for (Eigen::Index d = 0; d < nm; ++d) out(d, 0) = a[opt.measured[static_cast<size_t>(d)]];
  Eigen::VectorXd am1(nm);
  for (Eigen::Index k = 1; k < steps; ++k) {
    // Predictor: the step without internal loads.
    Eigen::VectorXd u1 = keff.solve(Q.col(k) + sub.Mrr * (c0 * u + (4.0 / dt) * v + a) + sub.Crr * (c1 * u + v));
    if (opt.correct && nl > 0) {
      // Corrector: the loads that bring the measured DOFs' accelerations to the measured
      // ones (least squares when there are more measurements than loads).
      for (Eigen::Index d = 0; d < nm; ++d) am1[d] = am(d, k) - (c0 * (u1[opt.measured[static_cast<size_t>(d)]] - u[opt.measured[static_cast<size_t>(d)]]) -
                                                                 (4.0 / dt) * v[opt.measured[static_cast<size_t>(d)]] - a[opt.measured[static_cast<size_t>(d)]]);
      u1 += Z * lsq.solve(am1);
    }
    const Eigen::VectorXd v1 = c1 * (u1 - u) - v, a1 = c0 * (u1 - u) - (4.0 / dt) * v - a;
    u = u1, v = v1, a = a1;
    for (Eigen::Index d = 0; d < nm; ++d) out(d, k) = a[opt.measured[static_cast<size_t>(d)]];
  }
  return out;
}

}  // namespace spud::ident
