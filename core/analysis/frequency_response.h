#pragma once
// Frequency-domain analysis of the complete structure (thesis eqs. 2.23-2.27).
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "core/analysis/response.h"
#include "core/model/damping.h"

namespace spud {

// Receptance G(i omega) = (-omega^2 M + i omega C + K)^-1 applied to the load patterns
// B (n_dof x n_in): returns G B (n_dof x n_in).
Eigen::MatrixXcd receptanceTimes(const StructuralMatrices& s, double omega, const Eigen::MatrixXd& B);

// Transfer from the loads B to the outputs at omega: H = (i omega)^d S G B.
Eigen::MatrixXcd outputTransfer(const FrameModel& model, const StructuralMatrices& s,
                                const std::vector<OutputSpec>& outputs, const Eigen::MatrixXd& B, double omega);

// Response cross-PSD S_y = H S_in H^H (eq. 2.27).
Eigen::MatrixXcd propagatePsd(const Eigen::MatrixXcd& H, const Eigen::MatrixXcd& Sin);

// Load pattern of a horizontal force at a location (1 N on that node's u component).
Eigen::VectorXd forcePattern(const FrameModel& model, const Location& at, Component c = Component::U);

}  // namespace spud

namespace spud {

// Transfer functions by modal superposition for classically damped models (Rayleigh or
// modal damping: Phi^T C Phi diagonal), H(omega) = (i omega)^d S Phi diag(1/(omega_k^2 -
// omega^2 + i omega c_k)) Phi^T B. Cheap enough for fine frequency grids; equal to
// outputTransfer to rounding (tested). Throws Error if C is not classical.
class ModalTransfer {
 public:
  ModalTransfer(const FrameModel& model, const StructuralMatrices& s, const std::vector<OutputSpec>& outputs,
                const Eigen::MatrixXd& B);
  Eigen::MatrixXcd at(double omega) const;

 private:
  Eigen::VectorXd omega2_, c_;
  Eigen::MatrixXd left_, right_;  // S Phi (outputs x modes), Phi^T B (modes x inputs)
  std::vector<int> derivative_;
};

}  // namespace spud
