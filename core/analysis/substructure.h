#pragma once
// Substructural analysis (thesis section 2.2). The DOFs of a substructure are split into
// internal (r) and interface (j) DOFs; its equations of motion are the r rows of the
// complete structure's (eq. 2.15):
//   M_rr u_r'' + C_rr u_r' + K_rr u_r = P_r - M_rj u_j'' - C_rj u_j' - K_rj u_j,
// driven by the measured interface motion. Exact for any damping that couples only DOFs
// of a common element (Rayleigh); modal damping couples everything, and its coupling to
// DOFs outside the substructure is then neglected.
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "core/analysis/response.h"
#include "core/model/damping.h"
#include "core/model/frame_model.h"

namespace spud {

class Substructure {
 public:
  // Elements of `leg` with both ends in [bottom, top] (heights in m) form the
  // substructure. Interface DOFs are those its elements share with the rest.
  static Substructure onLeg(const FrameModel& model, const StructuralMatrices& s, int leg, double bottom, double top);

  const std::vector<int>& internalDofs() const { return r_; }
  const std::vector<int>& interfaceDofs() const { return j_; }
  Eigen::Index nr() const { return static_cast<Eigen::Index>(r_.size()); }
  Eigen::Index nj() const { return static_cast<Eigen::Index>(j_.size()); }

  Eigen::MatrixXd Mrr, Mrj, Crr, Crj, Krr, Krj;

  // Splits a global row (n_dof) into its internal and interface parts; throws if the row
  // touches DOFs outside the substructure.
  void split(const Eigen::RowVectorXd& global, Eigen::RowVectorXd& onR, Eigen::RowVectorXd& onJ) const;
  // Quasi-static influence R = -K_rr^-1 K_rj (eq. 2.17): u_r^s = R u_j.
  Eigen::MatrixXd quasiStaticInfluence() const;

 private:
  std::vector<int> r_, j_;
};

// Interface velocity and displacement from sampled accelerations by the trapezoidal rule
// (eq. 2.22): v_{k+1} = v_k + dt/2 (a_k + a_{k+1}), u_{k+1} = u_k + dt/2 (v_k + v_{k+1}).
void integrateTrapezoid(const Eigen::MatrixXd& a, double dt, Eigen::MatrixXd& v, Eigen::MatrixXd& u,
                        const Eigen::VectorXd* v0 = nullptr, const Eigen::VectorXd* u0 = nullptr);

enum class SubstructureMethod {
  Direct,       // eq. 2.15 with u_j, u_j' integrated from u_j''
  QuasiStatic,  // eqs. 2.16-2.21: u_r = R u_j + u_d, dynamic part driven by u_j'' and u_j'
};

struct SubstructureRun {
  TimeResponse internal;       // r DOFs
  TimeResponse interfaceMotion;  // j DOFs (u, v integrated, a as given)
};

// Newmark (average acceleration) on the substructure, from rest, driven by interface
// accelerations aj (n_j x steps) at step dt and optional internal loads Pr (n_r x steps).
SubstructureRun runSubstructure(const Substructure& sub, const Eigen::MatrixXd& aj, double dt,
                                SubstructureMethod method = SubstructureMethod::Direct,
                                const Eigen::MatrixXd* Pr = nullptr);

// Output histories of a substructure run (outputs must lie on the substructure).
Eigen::MatrixXd evaluateOutputs(const FrameModel& model, const Substructure& sub, const std::vector<OutputSpec>& outputs,
                                const SubstructureRun& run);

// Frequency domain (eqs. 2.30-2.32): the transfer from interface accelerations to the
// outputs at circular frequency omega, Y(omega) = T_out(omega) A_j(omega), with
// T_out = (s_r T + s_j) / (i omega)^(2 - d) and T = -Z_rr^-1 Z_rj, Z = K + i omega C - omega^2 M.
Eigen::MatrixXcd substructureTransfer(const FrameModel& model, const Substructure& sub,
                                      const std::vector<OutputSpec>& outputs, double omega);

}  // namespace spud
