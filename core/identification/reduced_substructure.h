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
  void transfer(const SubstructureParameters& p, const Eigen::VectorXd& omega, std::vector<Eigen::MatrixXcd>& out) const;

  // Fixed-interface natural frequencies (Hz) for a parameter set (the in-band modes).
  Eigen::VectorXd frequenciesHz(const SubstructureParameters& p) const;

  // Interface DOF order used by transfer(): u, v, theta of the interface node.
  const std::vector<std::string>& interfaceNames() const { return interfaceNames_; }

 private:
  Eigen::MatrixXd Kcb0_, Mcb_;      // reduced matrices at kr = 0
  Eigen::VectorXd pivot_;           // V^T e: the pivot rotation in the reduced basis
  Eigen::MatrixXd KrjCb_, MrjCb_;   // V^T K_rj, V^T M_rj with the interface columns ordered u, v, theta
  Eigen::MatrixXd outR_, outJ_;     // S_r V (outputs x basis), S_j (outputs x 3)
  std::optional<double> supportJoint_;
  std::vector<std::string> interfaceNames_;
};

}  // namespace spud::ident
