#pragma once
// The truth the virtual lab simulates: the manifest's rig with the case's unmodelled
// effects applied (joints, extra masses, hull mass, support translation, damping), meshed
// finer than the manifest's max_element_length, its modes with per-mode damping, and
// where each channel's sensor really sits.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/analysis/response.h"
#include "core/model/frame_model.h"
#include "tools/virtual_lab/vlab_case.h"

namespace spud::vlab {

struct TruthModel {
  RigSpec rig;                      // the truth rig (effects applied, fine mesh)
  FrameModel model;
  Eigen::VectorXd omega;            // rad/s, ascending, all modes
  Eigen::VectorXd modalC;           // c_k in q'' + c_k q' + omega_k^2 q = f (1/s)
  Eigen::MatrixXd phi;              // mass-normalised modes (columns)
  std::vector<Location> channelAt;  // the true location of each session channel
  Eigen::VectorXd frequencyHz() const;
  Eigen::VectorXd dampingRatio() const;  // c_k / (2 omega_k)
};

// The truth rig: manifest rig + effects, max_element_length divided by meshRefinement.
RigSpec truthRig(const VlabCase& c);
// The true sensor location of each session channel (sensor_position moves one).
std::vector<Location> truthChannelLocations(const VlabCase& c);

// Builds the truth model and solves all its modes (generalised symmetric eigenproblem
// through Cholesky, which stays accurate on the fine mesh where the core's modal analysis
// would call the stiff rotational DOFs' spread a mechanism). Damping per mode: the
// manifest's Rayleigh pair (c_k = alpha + beta omega_k^2, exact for C = alpha M + beta K),
// its modal ratios, or the modal_damping effect. Throws NumericalError for a mechanism.
TruthModel buildTruthModel(const VlabCase& c);

// Modes of an arbitrary model's matrices (ascending), mass-normalised. Throws
// NumericalError when M is not positive definite or K has a non-positive eigenvalue.
void solveModes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M, Eigen::VectorXd& omega, Eigen::MatrixXd& phi);

// Natural frequencies (Hz) of the substructure leg `leg` from the pivot to `interface`
// (clamped there, as the identification's substructure is driven by measured interface
// motion), for a rig.
Eigen::VectorXd substructureFrequencies(const RigSpec& rig, int leg, double interface, int count = 4);

// Static hull sway of the rig with its supports blocked (legs test): hull displacement
// per newton of horizontal load at the hull, m/N. P-delta included when the rig has it.
double staticSwayCompliance(const RigSpec& rig);

// The selector row (over the model DOFs) and derivative of a channel's quantity at `at`.
struct ChannelOutput {
  bool isForce = false;
  OutputSpec spec;
  Eigen::RowVectorXd row;
};
ChannelOutput channelOutput(const FrameModel& m, const std::string& quantity, const Location& at,
                            const std::string& field);

}  // namespace spud::vlab
