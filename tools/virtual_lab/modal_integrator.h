#pragma once
// Time integration of the truth model in modal coordinates, q_k'' + c_k q_k' + w_k^2 q_k =
// phi_k^T B F(t), with the exact discretisation of each mode for a first-order-hold
// (piecewise-linear) input: x_{n+1} = Phi x_n + G1 f_n + G2 (f_{n+1} - f_n), Phi, G1, G2
// from the exponential of the augmented matrix [[A h, b h, 0], [0, 0, 1], [0, 0, 0]],
// taken in the balanced state (omega q, q') so that the stiff overdamped modes of a fine
// mesh stay accurate; a mode whose discrete map would not decay is refused.
// No truncation (every mode is kept) and no step-size error for a piecewise-linear force
// sampled on the step grid; overdamped high modes are handled like the others.
//
// Coulomb friction at a pivot (support_friction) is a moment M(t) in -Mc Sign(theta'),
// integrated step by step: with the pivot velocity affine in the end-of-step moment,
// v_{n+1} = v0 + g (M_{n+1} - M_n), the set-valued law is solved exactly each step
// (stick when |M_n - v0/g| <= Mc, else slip at +-Mc).
#include <Eigen/Core>
#include <vector>

#include "core/analysis/response.h"
#include "tools/virtual_lab/truth_model.h"

namespace spud::vlab {

struct FrictionPivot {
  Eigen::RowVectorXd row;  // selector of the pivot rotation over the model DOFs
  double moment = 0.0;     // Coulomb moment, N m
};

struct OutputRow {
  Eigen::RowVectorXd row;  // over the model DOFs
  Derivative derivative = Derivative::Acceleration;
};

class ModalIntegrator {
 public:
  // `h` is the internal step (s); `load` the load pattern of the scalar force (model DOFs).
  ModalIntegrator(const TruthModel& t, double h, const Eigen::VectorXd& load, std::vector<FrictionPivot> friction = {});

  // Responds from rest to the force samples f (at t = n h, n = 0..N-1); returns the
  // outputs (rows x N). Also the friction moments (pivots x N) when asked.
  Eigen::MatrixXd run(const Eigen::VectorXd& f, const std::vector<OutputRow>& outputs,
                      Eigen::MatrixXd* frictionMoments = nullptr) const;

  double step() const { return h_; }

 private:
  double h_;
  Eigen::ArrayXd w2_, c_;
  Eigen::ArrayXd p11_, p12_, p21_, p22_;  // Phi per mode
  Eigen::ArrayXd g1u_, g1v_, g2u_, g2v_;  // G1, G2 per mode (unit scalar input)
  Eigen::ArrayXd load_;                   // phi^T B
  Eigen::MatrixXd phi_;
  std::vector<FrictionPivot> friction_;
  std::vector<Eigen::ArrayXd> frictionModal_;  // phi^T s^T per pivot
  std::vector<double> frictionGain_;           // g per pivot
};

}  // namespace spud::vlab
