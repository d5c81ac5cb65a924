#include "acquisition/excitation/fade.h"

#include <cmath>
#include <numbers>
#include <string>

#include "core/util/error.h"

namespace spud::acq {

Eigen::VectorXd fadeWindow(Eigen::Index n, Eigen::Index ramp) {
  if (ramp < 1 || 2 * ramp > n)
    throw Error("fade: ramps of " + std::to_string(ramp) + " samples do not fit in " + std::to_string(n) + " samples");
  Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
  for (Eigen::Index i = 0; i < ramp; ++i) {
    const double v = 0.5 * (1.0 - std::cos(std::numbers::pi * static_cast<double>(i) / static_cast<double>(ramp)));
    w[i] = v;
    w[n - 1 - i] = v;
  }
  return w;
}

void applyFades(Eigen::Ref<Eigen::VectorXd> x, Eigen::Index ramp) { x.array() *= fadeWindow(x.size(), ramp).array(); }

}  // namespace spud::acq
