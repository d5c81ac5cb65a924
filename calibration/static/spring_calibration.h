#pragma once
// Rotational stiffness of the spring supports from their static tests (thesis 5.2.1,
// eq. 5.1): per-step secant K = M / theta, their mean, and a Ceres fit of
// M = K theta [+ b] [+ c theta^3] with standard errors, residuals and a lack-of-fit test.
// Units: K in N m/rad, M in N m, theta in rad.
#include <string>
#include <vector>

#include "calibration/static/lack_of_fit.h"
#include "calibration/static/springs_csv.h"
#include "calibration/static/static_fit.h"

namespace spud::cal {

struct SpringCalibrationOptions {
  double halfLength = 0.065;  // m, half the plate length (lever arm of F and of d)
  StaticFitOptions fit;       // default: through the origin, no robust loss
  // Hardening/softening is the departure the lab worries about, so the curvature test
  // adds theta^3 (the term of the hardening model) unless the model has it already.
  LackOfFitOptions lackOfFit{3, 0.05, 1e-9};
  bool IsValid(std::string* error) const;
};

struct SpringStepResult {
  int line = 0;
  double force = 0.0;     // N
  double moment = 0.0;    // N m
  double rotation = 0.0;  // rad
  double K = 0.0;         // N m/rad, eq. 5.1
  // Bound on |K| change from rounding of the written inputs (half a unit of each
  // reading's last digit, worst case): a printed K further than this (plus its own
  // rounding) from K contradicts its inputs.
  double roundingBound = 0.0;
};

struct SupportCalibration {
  std::string name;
  std::vector<SpringStepResult> steps;
  double meanK = 0.0;          // mean of the per-step K
  double meanKStdError = 0.0;  // their standard deviation / sqrt(n) (0 for one step)
  StaticFitSummary fit;        // M against theta; fit.slope is K
  LackOfFit lackOfFit;
  std::vector<std::string> warnings;
};

// One result per support, in file order. Throws spud::InputError naming
// "<file> support <name>" when a support has fewer steps than the model needs.
std::vector<SupportCalibration> calibrateSprings(const std::vector<SupportTest>& tests,
                                                 const SpringCalibrationOptions& options, const std::string& fileName);

}  // namespace spud::cal
