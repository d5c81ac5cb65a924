#pragma once
// Newmark time integration, average acceleration by default (thesis Appendix A):
// unconditionally stable, second-order accurate, and it conserves the energy of an
// undamped linear system exactly. The effective stiffness is factorised once.
#include <Eigen/Core>

#include "core/analysis/response.h"
#include "core/model/damping.h"

namespace spud {

struct NewmarkOptions {
  double dt = 0.0;      // s
  double gamma = 0.5;   // average acceleration: gamma = 1/2, beta = 1/4
  double beta = 0.25;
};

struct NewmarkState {
  Eigen::VectorXd u, v;  // initial displacement and velocity (acceleration follows from equilibrium)
};

// Integrates M a + C v + K u = P(t) for P given at every step (n_dof x steps, column k
// at t = k dt). Starts from rest unless `initial` is given. A scheme that would diverge
// is refused before it runs (gamma < 1/2: spud::Error; a conditionally stable gamma, beta
// with dt above its limit at the model's highest frequency: NumericalError naming both),
// and a response that becomes non-finite throws NumericalError: a diverging run is never
// returned.
TimeResponse newmark(const StructuralMatrices& s, const Eigen::MatrixXd& P, const NewmarkOptions& opt,
                     const NewmarkState* initial = nullptr);

// Total mechanical energy (kinetic + strain) at each step of a response.
Eigen::VectorXd mechanicalEnergy(const StructuralMatrices& s, const TimeResponse& r);

}  // namespace spud
