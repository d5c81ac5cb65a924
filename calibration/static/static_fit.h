#pragma once
// Least-squares fit of a static load-deflection test, y = k x [+ b] [+ c x^3], by Ceres,
// with standard errors from ceres::Covariance. Used for the spring supports (y = moment
// in N m, x = rotation in rad, k in N m/rad) and the legs (y = force in N, x =
// displacement in m, k in N/m); the fit itself is unit-agnostic: k has units y/x, b units
// of y, c units y/x^3.
//
// Standard errors are the usual s^2 (J^T J)^{-1} with s^2 = sum rho(r^2) / (n - p): the
// residual variance is estimated from the data, because the lab never knows its
// transducers' noise well enough to fix it a priori. Confidence half-widths use the
// Student t quantile with n - p degrees of freedom (few points: t, not 1.96).
#include <Eigen/Core>
#include <string>

namespace spud::cal {

enum class RobustLoss { None, Huber, Cauchy };
const char* toString(RobustLoss loss);
// "none" | "huber" | "cauchy"; throws spud::InputError(where, ...) otherwise.
RobustLoss robustLossFromString(const std::string& name, const std::string& where);

struct StaticFitOptions {
  bool offset = false;      // fit b (a zero shift of the readings)
  bool cubic = false;       // fit c (hardening: c > 0, softening: c < 0)
  RobustLoss loss = RobustLoss::None;
  // Loss scale in units of y; <= 0 means automatic: 1.345 (Huber) or 2.385 (Cauchy)
  // times a robust residual sigma (1.4826 MAD of the ordinary fit), the tunings with 95%
  // efficiency under Gaussian noise.
  double lossScale = 0.0;
  double confidence = 0.95;  // of the reported half-widths, 0 < confidence < 1

  int parameters() const { return 1 + (offset ? 1 : 0) + (cubic ? 1 : 0); }
  // Ceres style: false and a message naming the field when an option is out of range.
  bool IsValid(std::string* error) const;
};

struct FitParameter {
  double value = 0.0;
  double stdError = 0.0;       // one standard error
  double halfWidth = 0.0;      // t_{(1+confidence)/2, dof} * stdError
};

struct StaticFitSummary {
  FitParameter slope;          // k
  FitParameter offset;         // b (0 when not fitted)
  FitParameter cubic;          // c (0 when not fitted)
  Eigen::VectorXd fitted;      // model at each x
  Eigen::VectorXd residuals;   // y - fitted, for residual plots
  Eigen::VectorXd weights;     // robust weights rho'(r^2) in [0, 1] (1 without loss)
  int n = 0, parameters = 0, dof = 0;
  double residualSigma = 0.0;  // s, units of y
  double lossScale = 0.0;      // the scale used (0 without loss)
  std::string model;           // "y = k x + b", for reports
  std::string ceresReport;     // Ceres' brief report
};

// Fits y against x. Throws spud::InputError(where, ...) when x and y differ in length,
// hold non-finite values or too few points for the parameters to have a standard error
// (n <= p); spud::NumericalError when Ceres fails or does not converge, or the covariance
// fails (e.g. all x equal).
StaticFitSummary fitStatic(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y,
                           const StaticFitOptions& options, const std::string& where);

}  // namespace spud::cal
