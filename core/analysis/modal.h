#pragma once
// Modal analysis: the generalized symmetric eigenproblem K phi = omega^2 M phi.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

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
// only: selectedModes without shapes, the same numbers as modalAnalysis(model).omega at
// two fifths of the cost (BM_NaturalFrequenciesCompleteModel). The same checks and messages.
Eigen::VectorXd naturalFrequencies(const FrameModel& model);

// The natural frequencies (rad/s, ascending: naturalFrequencies's, bit for bit) and the
// shapes of the modes `pick` chooses from them (mode indices), for fits that follow a few
// modes by their shapes. Each shape comes from inverse iteration on the eigenproblem's
// tridiagonal form, O(n^2) per mode instead of O(n^3) for all of them; phi's columns are
// mass-normalised (sign arbitrary), one per entry of `selected` (ascending mode indices).
// The same checks and messages as modalAnalysis.
struct SelectedModes {
  Eigen::VectorXd omega;
  std::vector<Eigen::Index> selected;
  Eigen::MatrixXd phi;
};
SelectedModes selectedModes(const FrameModel& model, const std::function<std::vector<Eigen::Index>(const Eigen::VectorXd& omega)>& pick);

}  // namespace spud
