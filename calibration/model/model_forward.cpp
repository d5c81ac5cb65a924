#include "calibration/model/model_forward.h"

#include <Eigen/Cholesky>
#include <numbers>

#include "core/analysis/frequency_response.h"
#include "core/analysis/modal.h"
#include "core/model/frame_model.h"
#include "core/util/error.h"

namespace spud::cal {

RigSpec withBlockedSupports(const RigSpec& rig) {
  RigSpec r = rig;
  for (LegSpec& l : r.legs) l.support.kr.reset();
  return r;
}

double swayStiffness(const RigSpec& rig) {
  const FrameModel m = buildFrameModel(rig);
  const Eigen::VectorXd f = forcePattern(m, Location::hull(), Component::U);
  const Eigen::LLT<Eigen::MatrixXd> llt(m.K());
  if (llt.info() != Eigen::Success)
    throw NumericalError("static sway stiffness: the stiffness matrix is not positive definite (a mechanism, or "
                         "P-delta beyond buckling)");
  const double u = m.selector(Location::hull(), Component::U).dot(llt.solve(f));
  if (!(u > 0.0)) throw NumericalError("static sway stiffness: the hull does not move in the direction of the force");
  return 1.0 / u;
}

double blockedSwayStiffness(const RigSpec& rig) { return swayStiffness(withBlockedSupports(rig)); }

Eigen::VectorXd naturalFrequenciesHz(const RigSpec& rig) { return naturalFrequencies(buildFrameModel(rig)) / (2.0 * std::numbers::pi); }

}  // namespace spud::cal
