#include "core/dsp/integrate.h"

#include <Eigen/QR>
#include <string>

#include "core/dsp/filters.h"
#include "core/util/error.h"

namespace spud::dsp {

Eigen::VectorXd cumulativeTrapezoid(const Eigen::Ref<const Eigen::VectorXd>& x, double dt, double initial) {
  if (!(dt > 0)) throw Error("integration needs a positive sample interval, got " + std::to_string(dt));
  Eigen::VectorXd y(x.size());
  if (x.size() == 0) return y;
  y[0] = initial;
  for (Eigen::Index i = 1; i < x.size(); ++i) y[i] = y[i - 1] + 0.5 * dt * (x[i - 1] + x[i]);
  return y;
}

Eigen::VectorXd detrend(const Eigen::Ref<const Eigen::VectorXd>& x, int order) {
  if (order < 0 || x.size() == 0) return x;
  if (order > 3) throw Error("detrend order " + std::to_string(order) + " > 3");
  const Eigen::Index n = x.size();
  // Basis in a centred, scaled index keeps the least-squares problem well conditioned.
  Eigen::MatrixXd A(n, order + 1);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double s = n > 1 ? 2.0 * i / static_cast<double>(n - 1) - 1.0 : 0.0;
    double p = 1.0;
    for (int k = 0; k <= order; ++k, p *= s) A(i, k) = p;
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(x);
  return x - A * c;
}

Eigen::VectorXd integrateWithDriftControl(const Eigen::Ref<const Eigen::VectorXd>& x, double dt, const DriftControl& d) {
  Eigen::VectorXd in = x;
  if (d.removeMean && in.size() > 0) in.array() -= in.mean();
  Eigen::VectorXd y = detrend(cumulativeTrapezoid(in, dt), d.detrendOrder);
  if (d.highPassHz > 0) {
    BandPassOptions o;
    o.lowHz = d.highPassHz;
    o.highHz = 0.5 / dt;
    o.transitionHz = d.highPassHz;
    y = bandPassZeroPhase(y, 1.0 / dt, o);
  }
  return y;
}

Eigen::VectorXd doubleIntegrate(const Eigen::Ref<const Eigen::VectorXd>& a, double dt, const DriftControl& d) {
  return integrateWithDriftControl(integrateWithDriftControl(a, dt, d), dt, d);
}

}  // namespace spud::dsp
