#pragma once
// The model predictions a calibration compares with measurements: the static sway
// stiffness of the hull (horizontal force at the hull's centre over the hull's
// horizontal displacement, from K u = f) and the undamped natural frequencies.
#include <Eigen/Core>

#include "core/model/rig.h"

namespace spud::cal {

// The rig as in the leg sway test (thesis 5.2.2): every support's rotational spring
// blocked (kr rigid). The pivots' translational stiffness (kx, ky), joints, legs, hull and
// P-delta stay as in `rig`: blocking a spring does not stiffen the pin it turns on.
RigSpec withBlockedSupports(const RigSpec& rig);

// Hull sway stiffness of `rig` as it is, N/m. Throws spud::NumericalError when K is not
// positive definite (a mechanism, or P-delta beyond buckling).
double swayStiffness(const RigSpec& rig);

// swayStiffness(withBlockedSupports(rig)): what the leg sway test measures.
double blockedSwayStiffness(const RigSpec& rig);

// Undamped natural frequencies, Hz, ascending (all modes of the model).
Eigen::VectorXd naturalFrequenciesHz(const RigSpec& rig);

}  // namespace spud::cal
