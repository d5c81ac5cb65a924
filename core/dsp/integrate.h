#pragma once
// Trapezoidal integration of acceleration to velocity and displacement (thesis eq. 2.22:
// v[i] = v[i-1] + dt/2 (a[i-1] + a[i])) with drift control. Measured acceleration has a
// small offset and low-frequency noise; integrated once it grows linearly, twice
// quadratically, so a raw double integral of a real record is dominated by drift.
#include <Eigen/Core>

namespace spud::dsp {

struct DriftControl {
  bool removeMean = true;     // subtract the input's mean before integrating
  int detrendOrder = 1;       // after integrating, remove a least-squares polynomial of
                              // this order (0 = mean, 1 = line, -1 = nothing)
  double highPassHz = 0.0;    // > 0: zero-phase high-pass of the result (filters.h)
};

// Cumulative trapezoid with y[0] = initial; x sampled every dt seconds. No drift control.
Eigen::VectorXd cumulativeTrapezoid(const Eigen::Ref<const Eigen::VectorXd>& x, double dt, double initial = 0.0);

// One integration with drift control (e.g. acceleration m/s^2 -> velocity m/s).
Eigen::VectorXd integrateWithDriftControl(const Eigen::Ref<const Eigen::VectorXd>& x, double dt, const DriftControl& d);

// Acceleration -> displacement: two integrations, drift control after each.
Eigen::VectorXd doubleIntegrate(const Eigen::Ref<const Eigen::VectorXd>& a, double dt, const DriftControl& d);

// Removes the least-squares polynomial of `order` (0..3) in the sample index.
Eigen::VectorXd detrend(const Eigen::Ref<const Eigen::VectorXd>& x, int order);

}  // namespace spud::dsp
