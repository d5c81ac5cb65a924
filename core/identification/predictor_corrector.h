#pragma once
// Output-only time-domain forward model of a substructure whose internal nodes carry
// unknown loads (thesis section 3.1.1): the prototype's submerged lower leg under waves.
// The waves' loads P_r are not measured; each Newmark step (average acceleration, from
// rest) estimates them from the measured internal accelerations:
//   predictor  solve the step with the last estimate of P_r;
//   corrector  replace the predicted accelerations at the measured DOFs by the measured
//              ones (velocities and displacements by the Newmark relations), estimate
//              P_r = M_rr a_r + C_rr v_r + K_rr u_r + M_rj a_j + C_rj v_j + K_rj u_j
//              (eq. 3.2, the r rows of the equations of motion), and zero it where no load
//              acts (the DOFs not `loaded`);
//   then solve the step again with that P_r.
// Only the zeroed rows constrain the response: where the loads are free, the estimate
// follows the measurement. The support's rotation, unloaded, carries the information on
// its fixity.
#include <Eigen/Core>
#include <vector>

#include "core/analysis/substructure.h"

namespace spud::ident {

struct OutputOnlyOptions {
  double dt = 0.0;
  std::vector<Eigen::Index> measured;  // internal DOFs whose accelerations are measured (rows of `measuredAccelerations`)
  std::vector<bool> loaded;            // per internal DOF: may carry an unknown load
  bool correct = true;                 // false: P_r = 0 throughout (the plain forward model of eq. 2.15)
};

// The accelerations at the measured internal DOFs (measured.size() x steps), simulated
// from the interface accelerations `aj` (n_j x steps; velocities and displacements by the
// trapezoidal rule, eq. 2.22) with the loads the predictor-corrector estimates from
// `measuredAccelerations` (measured.size() x steps). Throws InputError on mismatched sizes.
Eigen::MatrixXd outputOnlyResponse(const Substructure& sub, const Eigen::MatrixXd& aj, const Eigen::MatrixXd& measuredAccelerations,
                                   const OutputOnlyOptions& opt);

}  // namespace spud::ident
