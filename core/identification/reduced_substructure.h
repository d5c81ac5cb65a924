#pragma once
// A reduced, parameterised model of the identification substructure: the lower leg below
// the interface, whose support rotational stiffness kr and Rayleigh alpha, beta are the
// unknowns. Only one DOF depends on kr (the pivot rotation: K_rr = K0 + kr e e^T), so a
// Ritz basis V that does not depend on kr gives exact reduced matrices for every kr:
// K_red(kr) = V^T K0 V + kr (V^T e)(V^T e)^T. The basis holds the static shapes that make
// the quasi-static response exact for every kr plus the lowest pivot-fixed modes;
// truncating the modes well above the band keeps the in-band transfer accurate (tested
// against the full substructure). Rayleigh damping is classical in any basis, so each
// evaluation is a small eigenproblem plus a modal sum per frequency line.
#include <Eigen/Core>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/response.h"
#include "core/analysis/substructure.h"
#include "core/model/frame_model.h"

namespace spud::ident {

struct SubstructureParameters {
  double supportKr = 0.0;  // N m/rad, the support spring (in series with a support joint if the rig has one)
  double alpha = 0.0;      // 1/s
  double beta = 0.0;       // s
};

// The transfer in pole-residue form for one parameter set, exact in the reduced basis:
//   T(w) = D + (w^2 - i w alpha) sum_q R_q / (lambda_q - w^2 + i w c_q),  c_q = alpha + beta lambda_q.
// With the static shapes Psi = -K_rr^-1 K_rj, u_r = Psi u_j + eta, and Rayleigh damping
// (C = alpha M + beta K on every block), the interface load on eta reduces to
// (w^2 - i w alpha)(M_rr Psi + M_rj) u_j: one real residue per mode and line instead of a
// stiffness and a mass term, D = S_j + S_r Psi real and w-independent, and R_q =
// (S_r phi_q)(phi_q^T (M_rr Psi + M_rj)) real and rank one. Evaluating T on many lines is
// then one complex reciprocal per mode and line and one real matrix product (transferOnLines).
struct PoleResidueTransfer {
  Eigen::VectorXd direct;     // D, entry output * 3 + input (interface u, v, theta)
  Eigen::VectorXd lambda;     // lambda_q = omega_q^2 of the fixed-interface modes
  Eigen::VectorXd damping;    // c_q = alpha + beta lambda_q (transferOnLines' series relies on this form)
  Eigen::MatrixXd residues;   // (outputs * 3) x modes, row output * 3 + input
  double alpha = 0.0, beta = 0.0;  // c_q = alpha + beta lambda_q
};

// T on the lines `omega` (rad/s) as real and imaginary parts, lines x (outputs * 3): column
// output * 3 + input holds that entry on every line (contiguous, for vectorised loops). Allocation-free after the first call per
// thread and size; compared with ReducedSubstructure::transfer in ident_test.
void transferOnLines(const PoleResidueTransfer& t, const Eigen::VectorXd& omega, Eigen::MatrixXd& re, Eigen::MatrixXd& im);

// How transferOnLines evaluates lines up to maxOmega: the lowest `exactModes` modes with one
// complex division per line each, the modes far above maxOmega summed as one power series
// of `seriesTerms` terms (relative error per mode < 1e-13; 0 terms: every mode exact).
struct TransferSplit {
  Eigen::Index exactModes = 0;
  int seriesTerms = 0;
};
TransferSplit transferSplit(const PoleResidueTransfer& t, double maxOmega);

// Interface inputs the records carry, in the order of the interface DOFs' meaning.
enum class InterfaceSignal { AccelerationX, AccelerationY, AngularAcceleration };

class ReducedSubstructure {
 public:
  // `outputs` are the internal sensors (acceleration outputs on the substructure).
  // `keptModes`: fixed-interface modes kept (-1: all, exact). The interface must be one
  // leg node (3 DOFs: u, v, theta) and the pivot must carry a rotational spring DOF.
  ReducedSubstructure(const FrameModel& model, int leg, double interfaceHeight, const std::vector<OutputSpec>& outputs,
                      int keptModes = 12);

  Eigen::Index outputCount() const { return outR_.rows(); }
  Eigen::Index basisSize() const { return Kcb0_.rows(); }
  // The effective pivot spring for a support kr (series with the leg-support joint).
  double effectivePivotStiffness(double supportKr) const;

  // Transfer from interface accelerations (ax, ay, theta'' of the interface node) to the
  // output accelerations at circular frequencies `omega`: result[k] is outputs x 3.
  // Throws NumericalError for non-physical parameters.
  // The straightforward modal sum (stiffness and mass interface loads per mode and line):
  // the reference for poleResidue + transferOnLines, which the objectives use.
  void transfer(const SubstructureParameters& p, const Eigen::VectorXd& omega, std::vector<Eigen::MatrixXcd>& out) const;
  PoleResidueTransfer poleResidue(const SubstructureParameters& p) const;

  // Fixed-interface natural frequencies (Hz) for a parameter set (the in-band modes).
  Eigen::VectorXd frequenciesHz(const SubstructureParameters& p) const;

  // Mass-normalised modes of the reduced substructure for an effective pivot stiffness:
  // modes() by the rank-one secular equation (what the objectives use), modesByDenseSolver()
  // by Eigen's generalised eigensolver (the reference it is tested against).
  struct ModalSet {
    Eigen::VectorXd lambda;  // omega^2, ascending
    Eigen::MatrixXd phi;     // basis x modes
  };
  ModalSet modes(double effectivePivotStiffness) const;
  ModalSet modesByDenseSolver(double effectivePivotStiffness) const;

  // Interface DOF order used by transfer(): u, v, theta of the interface node.
  const std::vector<std::string>& interfaceNames() const { return interfaceNames_; }

 private:
  Eigen::MatrixXd Kcb0_, Mcb_;      // reduced matrices at kr = 0
  Eigen::VectorXd pivot_;           // V^T e: the pivot rotation in the reduced basis
  Eigen::MatrixXd KrjCb_, MrjCb_;   // V^T K_rj, V^T M_rj with the interface columns ordered u, v, theta
  Eigen::MatrixXd outR_, outJ_;     // S_r V (outputs x basis), S_j (outputs x 3)
  Eigen::VectorXd mu0_, z0_;        // modes at kr = 0: eigenvalues, and the pivot in their coordinates
  Eigen::MatrixXd Q0_;              // their M-orthonormal shapes
  bool secular_ = true;             // modes() by the secular equation (distinct mu0_)
  std::optional<double> supportJoint_;
  std::vector<std::string> interfaceNames_;
};

}  // namespace spud::ident
