#include "core/analysis/newmark.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "core/util/error.h"

namespace spud {

namespace {

// A scheme that would diverge is refused before it runs: a growing response may stay
// finite for all of a short record and pass as a result. gamma < 1/2 gives every mode
// negative numerical damping; 2 beta < gamma is only conditionally stable, for
// omega_max dt <= 1 / sqrt(gamma / 2 - beta) (the undamped limit; Hughes, The Finite
// Element Method, 1987, sec. 9.1), which damping does not widen at gamma = 1/2.
void checkStability(const StructuralMatrices& s, const NewmarkOptions& o) {
  char m[240];
  if (!(o.gamma >= 0.5)) {
    std::snprintf(m, sizeof m, "Newmark: gamma = %g is below 1/2: the scheme adds negative numerical damping and every mode grows", o.gamma);
    throw Error(m);
  }
  if (!(o.beta > 0.0)) throw Error("Newmark: beta must be positive (beta = 0 is the explicit central difference, not supported here)");
  if (2.0 * o.beta >= o.gamma) return;  // unconditionally stable
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(s.K, s.M, Eigen::EigenvaluesOnly | Eigen::Ax_lBx);
  if (es.info() != Eigen::Success) throw NumericalError("Newmark: the highest natural frequency cannot be computed for the stability check");
  const double omegaMax = std::sqrt(std::max(0.0, es.eigenvalues().maxCoeff()));
  const double dtCritical = 1.0 / (omegaMax * std::sqrt(o.gamma / 2.0 - o.beta));
  if (o.dt > dtCritical) {
    std::snprintf(m, sizeof m,
                  "Newmark: the step dt = %.4g s would diverge: with gamma = %g, beta = %g the scheme is stable only for dt <= %.4g s "
                  "at the model's highest natural frequency %.4g Hz",
                  o.dt, o.gamma, o.beta, dtCritical, omegaMax / (2.0 * std::numbers::pi));
    throw NumericalError(m);
  }
}

}  // namespace

TimeResponse newmark(const StructuralMatrices& s, const Eigen::MatrixXd& P, const NewmarkOptions& o,
                     const NewmarkState* initial) {
  const Eigen::Index n = s.M.rows(), steps = P.cols();
  if (P.rows() != n) throw Error("Newmark: load has " + std::to_string(P.rows()) + " rows, the model " + std::to_string(n) + " DOFs");
  if (!(o.dt > 0.0)) throw Error("Newmark: the time step must be positive");
  if (steps < 1) throw Error("Newmark: the load needs at least one step");
  checkStability(s, o);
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
