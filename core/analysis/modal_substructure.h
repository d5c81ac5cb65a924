#pragma once
// Fast substructure forward model for Rayleigh damping. With C = alpha M + beta K on the
// substructure rows, the undamped modes of (K_rr, M_rr) decouple eq. 2.15 exactly into
// scalar equations q_k'' + (alpha + beta w_k^2) q_k' + w_k^2 q_k = -Phi_k^T (M_rj a_j +
// C_rj v_j + K_rj u_j). Newmark commutes with this change of variables, so integrating
// every mode with the same constants gives the dense runSubstructure result to rounding
// (tested), at O(n_modes) per step instead of O(n_r^2).
#include <Eigen/Core>
#include <vector>

#include "core/analysis/response.h"
#include "core/analysis/substructure.h"

namespace spud {

class ModalSubstructure {
 public:
  // `outputs` may lie on internal or interface DOFs; alpha, beta are the Rayleigh
  // coefficients the substructure's C_rr, C_rj were built with.
  ModalSubstructure(const FrameModel& model, const Substructure& sub, const std::vector<OutputSpec>& outputs,
                    double alpha, double beta);

  // Output histories (outputs x steps) from interface accelerations aj (n_j x steps) at
  // step dt, from rest, interface velocity/displacement by the trapezoidal rule.
  Eigen::MatrixXd run(const Eigen::MatrixXd& aj, double dt) const;

  Eigen::Index modeCount() const { return omega2_.size(); }

 private:
  Eigen::ArrayXd omega2_, damping_;      // w_k^2, alpha + beta w_k^2
  Eigen::MatrixXd gM_, gC_, gK_;         // Phi^T M_rj, Phi^T C_rj, Phi^T K_rj (modes x n_j)
  Eigen::MatrixXd outModal_, outInterface_;  // S_r Phi (outputs x modes), S_j (outputs x n_j)
  std::vector<Derivative> derivative_;
};

}  // namespace spud
