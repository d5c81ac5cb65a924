#include "core/analysis/newmark.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <sstream>

#include "core/util/error.h"

namespace spud {

TimeResponse newmark(const StructuralMatrices& s, const Eigen::MatrixXd& P, const NewmarkOptions& o,
                     const NewmarkState* initial) {
  const Eigen::Index n = s.M.rows(), steps = P.cols();
  if (P.rows() != n) throw Error("Newmark: load has " + std::to_string(P.rows()) + " rows, the model " + std::to_string(n) + " DOFs");
  if (!(o.dt > 0.0)) throw Error("Newmark: the time step must be positive");
  if (steps < 1) throw Error("Newmark: the load needs at least one step");
  // Integration constants a0..a7 (thesis Appendix A).
  const double a0 = 1.0 / (o.beta * o.dt * o.dt), a1 = o.gamma / (o.beta * o.dt), a2 = 1.0 / (o.beta * o.dt),
               a3 = 1.0 / (2.0 * o.beta) - 1.0, a4 = o.gamma / o.beta - 1.0, a5 = o.dt / 2.0 * (o.gamma / o.beta - 2.0),
               a6 = o.dt * (1.0 - o.gamma), a7 = o.gamma * o.dt;
  const Eigen::MatrixXd Keff = s.K + a0 * s.M + a1 * s.C;
  Eigen::LLT<Eigen::MatrixXd> solver(Keff);
  if (solver.info() != Eigen::Success) throw NumericalError("Newmark: the effective stiffness is not positive definite");

  TimeResponse r;
  r.dt = o.dt;
  r.u.resize(n, steps);
  r.v.resize(n, steps);
  r.a.resize(n, steps);
  r.u.col(0) = initial ? initial->u : Eigen::VectorXd::Zero(n);
  r.v.col(0) = initial ? initial->v : Eigen::VectorXd::Zero(n);
  // Initial acceleration from equilibrium at t = 0.
  r.a.col(0) = s.M.llt().solve(P.col(0) - s.C * r.v.col(0) - s.K * r.u.col(0));
  for (Eigen::Index k = 0; k + 1 < steps; ++k) {
    const Eigen::VectorXd rhs = P.col(k + 1) + s.M * (a0 * r.u.col(k) + a2 * r.v.col(k) + a3 * r.a.col(k)) +
                                s.C * (a1 * r.u.col(k) + a4 * r.v.col(k) + a5 * r.a.col(k));
    r.u.col(k + 1) = solver.solve(rhs);
    r.a.col(k + 1) = a0 * (r.u.col(k + 1) - r.u.col(k)) - a2 * r.v.col(k) - a3 * r.a.col(k);
    r.v.col(k + 1) = r.v.col(k) + a6 * r.a.col(k) + a7 * r.a.col(k + 1);
    if (!r.u.col(k + 1).allFinite()) {
      std::ostringstream m;
      m << "Newmark: the response became non-finite at step " << k + 1 << " (t = " << (k + 1) * o.dt << " s)";
      throw NumericalError(m.str());
    }
  }
  return r;
}

Eigen::VectorXd mechanicalEnergy(const StructuralMatrices& s, const TimeResponse& r) {
  Eigen::VectorXd e(r.u.cols());
  for (Eigen::Index k = 0; k < e.size(); ++k)
    e[k] = 0.5 * r.v.col(k).dot(s.M * r.v.col(k)) + 0.5 * r.u.col(k).dot(s.K * r.u.col(k));
  return e;
}

}  // namespace spud
