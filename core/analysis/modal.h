#pragma once
// Modal analysis: the generalized symmetric eigenproblem K phi = omega^2 M phi.
#include <Eigen/Core>
#include <functional>
#include <string>

namespace spud {

class FrameModel;

struct ModalResult {
  Eigen::VectorXd omega;  // rad/s, ascending
  Eigen::MatrixXd phi;    // mass-normalised mode shapes as columns: phi^T M phi = I
  Eigen::VectorXd frequencyHz() const;
};

// Solves for all modes. Throws NumericalError, naming the offending DOF through
// `dofLabel` when given, if M is not positive definite (a DOF without mass), or if K is
// singular (a mechanism: a free structure, a missing support) or indefinite (P-delta
// beyond buckling).
ModalResult modalAnalysis(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M,
                          const std::function<std::string(int)>& dofLabel = {});
ModalResult modalAnalysis(const FrameModel& model);

// The natural frequencies alone (rad/s, ascending), for fits that compare frequencies
// only: the same solver's eigenvalues without its eigenvectors, the same numbers as
// modalAnalysis(model).omega at two fifths of the cost (BM_NaturalFrequenciesCompleteModel).
// The same checks and messages.
Eigen::VectorXd naturalFrequencies(const FrameModel& model);

}  // namespace spud
