#include "core/model/damping.h"

#include <Eigen/Dense>

#include "core/analysis/modal.h"
#include "core/model/frame_model.h"
#include "core/util/error.h"

namespace spud {

Eigen::MatrixXd rayleighDamping(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, double alpha, double beta) {
  return alpha * M + beta * K;
}

std::pair<double, double> rayleighFromRatios(double w1, double z1, double w2, double z2) {
  if (!(w1 > 0 && w2 > 0) || w1 == w2) throw Error("Rayleigh damping needs two distinct positive frequencies");
  Eigen::Matrix2d a;
  a << 1.0 / (2.0 * w1), w1 / 2.0, 1.0 / (2.0 * w2), w2 / 2.0;
  const Eigen::Vector2d ab = a.partialPivLu().solve(Eigen::Vector2d(z1, z2));
  return {ab[0], ab[1]};
}

double rayleighRatio(double alpha, double beta, double w) { return alpha / (2.0 * w) + beta * w / 2.0; }

Eigen::MatrixXd modalDamping(const Eigen::MatrixXd& M, const ModalResult& modes, const std::vector<ModalRatio>& ratios) {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(modes.omega.size());
  for (const ModalRatio& r : ratios) {
    if (r.mode < 1 || r.mode > modes.omega.size())
      throw InputError("rig.damping.ratios", "mode " + std::to_string(r.mode) + " does not exist (the model has " +
                                                 std::to_string(modes.omega.size()) + " modes)");
    c[r.mode - 1] = 2.0 * r.zeta * modes.omega[r.mode - 1];
  }
  const Eigen::MatrixXd mphi = M * modes.phi;
  Eigen::MatrixXd C = mphi * c.asDiagonal() * mphi.transpose();
  C = 0.5 * (C + C.transpose()).eval();
  return C;
}

StructuralMatrices structuralMatrices(const FrameModel& model) {
  StructuralMatrices s{model.M(), Eigen::MatrixXd::Zero(model.dofCount(), model.dofCount()), model.K()};
  const DampingSpec& d = model.rig().damping;
  switch (d.type) {
    case DampingSpec::Type::Rayleigh:
      s.C = rayleighDamping(s.M, s.K, d.alpha, d.beta);
      break;
    case DampingSpec::Type::Modal:
      s.C = modalDamping(s.M, modalAnalysis(model), d.ratios);
      break;
    case DampingSpec::Type::None:
      break;
  }
  return s;
}

}  // namespace spud
