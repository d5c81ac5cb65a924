#pragma once
// Viscous damping matrices (thesis eq. 2.5, 2.5a).
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "core/model/rig.h"

namespace spud {

struct ModalResult;

// C = alpha M + beta K.
Eigen::MatrixXd rayleighDamping(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, double alpha, double beta);

// (alpha, beta) giving damping ratio zeta1 at omega1 and zeta2 at omega2 (rad/s):
// zeta_r = alpha / (2 omega_r) + beta omega_r / 2.
std::pair<double, double> rayleighFromRatios(double omega1, double zeta1, double omega2, double zeta2);

// Damping ratio of Rayleigh damping at omega (rad/s).
double rayleighRatio(double alpha, double beta, double omega);

// C = M Phi diag(2 zeta_r omega_r) Phi^T M with mass-normalised modes; modes not listed
// in `ratios` are undamped.
Eigen::MatrixXd modalDamping(const Eigen::MatrixXd& M, const ModalResult& modes, const std::vector<ModalRatio>& ratios);

// The structural matrices of a model with the rig's damping.
struct StructuralMatrices {
  Eigen::MatrixXd M, C, K;
};

class FrameModel;
StructuralMatrices structuralMatrices(const FrameModel& model);

}  // namespace spud
