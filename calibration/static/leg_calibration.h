#pragma once
// Horizontal (sway) stiffness of the legs from the dead-weight static test (thesis
// 5.2.2): force F = m g against the hull's mean displacement. Every estimate is
// reported (through the origin, with an offset, robust), each with its standard error
// and a lack-of-fit test, plus the incremental stiffness between successive loads as
// curvature evidence. Which estimate the model should use is chosen by a stated rule
// (never by closeness to a reference value); a reference value is only compared.
// Units: stiffness N/m, force N, displacement m.
#include <optional>
#include <string>
#include <vector>

#include "calibration/static/lack_of_fit.h"
#include "calibration/static/legs_csv.h"
#include "calibration/static/static_fit.h"

namespace spud::cal {

struct LegCalibrationOptions {
  double gravity = 9.81;                      // m/s^2
  RobustLoss robustLoss = RobustLoss::Huber;  // of the "robust" estimate
  LackOfFitOptions lackOfFit;                 // on d against F; adds F^2 when there are no repeats
  // "origin", "offset" or "robust" forces the choice; empty applies the rule in
  // LegCalibration::reason.
  std::string choose;
  // A stiffness stated elsewhere (the thesis's 49.05 kN/m), compared with the ordinary
  // least-squares estimates; a warning says when neither reproduces it.
  std::optional<double> referenceStiffness;   // N/m
  std::string referenceLabel = "reference";
};

struct LegEstimate {
  std::string method;       // "origin", "offset", "robust"
  std::string description;  // one line: model and loss
  StaticFitSummary fit;     // fit.slope is the stiffness
  LackOfFit lackOfFit;      // of the same line as d against F, ordinary least squares
};

struct LoadLevel {
  double mass = 0.0;          // kg
  double force = 0.0;         // N
  double displacement = 0.0;  // m, mean over the rows at this mass
  int rows = 0;
};

struct IncrementalStiffness {
  double massFrom = 0.0, massTo = 0.0;  // kg
  double stiffness = 0.0;               // N/m, dF / dd between the two levels
};

struct LegCalibration {
  std::vector<double> force, displacement;  // the fitted points (one per row)
  bool repeatsAvailable = false;            // raw repeat rows (not only "mean" rows)
  std::vector<LoadLevel> levels;            // sorted by mass
  std::vector<LegEstimate> estimates;       // origin, offset, robust
  std::vector<IncrementalStiffness> incremental;
  std::string chosen;                       // method of the estimate the model uses
  std::string reason;                       // why
  std::vector<std::string> warnings;
  const LegEstimate& estimate(const std::string& method) const;  // throws spud::Error if absent
};

// Throws spud::InputError naming `fileName` for too few points, or rows labelled "mean"
// mixed with repeat rows (they would count the same readings twice).
LegCalibration calibrateLegs(const std::vector<LegStep>& steps, const LegCalibrationOptions& options,
                             const std::string& fileName);

}  // namespace spud::cal
