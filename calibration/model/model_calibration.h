#pragma once
// Model calibration (issue 5, "Model calibration"): update chosen rig parameters so that
// the model matches the measured static sway stiffness (supports blocked, as in the leg
// test) and the measured natural frequencies. Weighted least squares by Ceres over the
// residuals (model - measured) / u, where u is each measurement's standard uncertainty
// (with an optional relative model-form uncertainty added in quadrature); parameters are
// fitted as logarithms, and their covariance comes from ceres::Covariance.
//
// Identifiability. Before fitting (at the starting rig) and again at the solution the
// weighted sensitivity matrix A_ij = d r_i / d ln p_j is analysed: its singular values
// and condition number, the parameter covariance (A^T A)^-1, correlations and relative
// standard errors. A parameter the data cannot see (fewer measurements than parameters,
// a zero column, a rank-deficient A, or a relative standard error above
// maxRelativeStdError) is refused with an UnidentifiableError that says which
// combination the data do not determine and which further measurement (static sway with
// the supports free, a natural frequency of another mode) would separate it, judged from
// that measurement's computed sensitivity to the weak combination.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calibration/model/rig_parameters.h"
#include "core/model/rig.h"
#include "core/util/error.h"

namespace spud::cal {

struct SwayMeasurement {
  double stiffness = 0.0;  // N/m, hull force over hull displacement, supports blocked
  double stdError = 0.0;   // N/m, one standard uncertainty
  std::string source;      // "--sway", "static/legs.csv (origin)"
};

struct FrequencyMeasurement {
  double frequency = 0.0;  // Hz, undamped natural frequency
  double stdError = 0.0;   // Hz
  int mode = 0;            // 1-based model mode it belongs to; 0: the nearest model mode
  // A measurement that matches no model mode within matchTolerance is an error, unless
  // optional (an impact-test peak: then it is left out with a warning).
  bool optional = false;
  std::string source;
  // The mode's damping ratio and its standard uncertainty, where the impact test gave one
  // (0: none). The model calibration fits frequencies only; the diagnosis compares these.
  double dampingRatio = 0.0, dampingStdError = 0.0;
};

struct CalibrationMeasurements {
  std::optional<SwayMeasurement> sway;
  std::vector<FrequencyMeasurement> frequencies;
  int count() const { return (sway ? 1 : 0) + static_cast<int>(frequencies.size()); }
};

struct ModelCalibrationOptions {
  std::vector<RigParameter> parameters;
  ParameterContext context;
  // Starting values by parameter (same order as `parameters`); empty: from the rig.
  std::vector<double> initial;
  double modelRelativeError = 0.0;    // added in quadrature to each measurement's u, relative
  double maxRelativeStdError = 0.5;   // a parameter known worse than this is not determined
  double rcond = 1e-8;                // singular values below rcond * largest count as zero
  double matchTolerance = 0.25;       // relative distance to the nearest model mode
  int maxIterations = 100;
  // Ceres style: false and a message naming the field when an option is out of range.
  bool IsValid(std::string* error) const;
};

struct ParameterEstimate {
  std::string name, unit;
  double initial = 0.0;
  double value = 0.0;
  double stdError = 0.0;          // delta method: value * SE(ln value)
  double relativeStdError = 0.0;  // SE(ln value)
  double lower95 = 0.0, upper95 = 0.0;  // exp(ln value -+ 1.96 SE(ln value))
};

struct ResidualRow {
  std::string quantity;  // "static sway stiffness (supports blocked)", "frequency of mode 1"
  std::string unit;      // "N/m", "Hz"
  std::string source;
  int mode = 0;          // model mode (frequencies)
  double measured = 0.0, uncertainty = 0.0;  // uncertainty: u used as weight (model error included)
  double before = 0.0, after = 0.0;          // model values
  double normalizedBefore() const { return (before - measured) / uncertainty; }
  double normalizedAfter() const { return (after - measured) / uncertainty; }
};

struct SuggestedMeasurement {
  std::string measurement;  // "static sway, supports free", "natural frequency of mode 2 (312.4 Hz)"
  double sensitivity = 0.0; // |d ln y| per unit step along the weak combination (in ln p)
};

struct WeakDirection {
  double singularValue = 0.0;
  std::vector<double> direction;  // unit vector over the parameters (ln p)
  std::string description;        // "0.71 ln joint_hull_kr - 0.71 ln joint_support_kr"
  std::vector<SuggestedMeasurement> suggestions;  // best first
};

struct Identifiability {
  std::vector<std::string> parameters;
  int measurements = 0;
  Eigen::MatrixXd sensitivity;     // A (measurements x parameters): d r_i / d ln p_j
  Eigen::VectorXd singularValues;  // descending
  double conditionNumber = 0.0;    // largest / smallest singular value (inf when rank deficient)
  int rank = 0;
  Eigen::VectorXd relativeStdError;  // sqrt(diag (A^T A)^-1) (inf for an undetermined one)
  Eigen::MatrixXd correlation;       // NaN where undefined
  std::vector<bool> determined;
  std::vector<WeakDirection> weak;   // directions the data do not determine
  std::vector<std::string> messages; // one sentence per problem, for the technician
  bool identifiable() const;
};

struct ModelCalibration {
  RigSpec initialRig, calibratedRig;
  std::vector<ParameterEstimate> parameters;
  Eigen::MatrixXd covariance;   // of ln p (ceres::Covariance)
  Eigen::MatrixXd correlation;
  std::vector<ResidualRow> residuals;
  double chi2Before = 0.0, chi2After = 0.0;  // sum of squared normalised residuals
  int dof = 0;                               // measurements - parameters
  double pValue = -1.0;                      // P(chi2_dof > chi2After); < 0 when dof = 0
  Identifiability before, after;
  int iterations = 0;
  std::string ceresReport;
  std::vector<std::string> warnings;
};

// Thrown when the data do not determine the parameters asked for; `report` holds the
// analysis (where: "parameters").
class UnidentifiableError : public InputError {
 public:
  UnidentifiableError(const std::string& message, Identifiability report)
      : InputError("parameters", message), report_(std::move(report)) {}
  const Identifiability& report() const { return report_; }

 private:
  Identifiability report_;
};

// The identifiability analysis at the starting values, without fitting. Throws
// spud::InputError for bad measurements (non-positive values or uncertainties, a mode
// number off the model, a frequency no model mode matches).
Identifiability analyseIdentifiability(const RigSpec& rig, const CalibrationMeasurements& m,
                                       const ModelCalibrationOptions& o);

// Fits and returns the calibrated rig. Throws UnidentifiableError (before fitting or at
// the solution), spud::InputError for bad measurements or options, spud::NumericalError
// when Ceres or the covariance fails.
ModelCalibration calibrateModel(const RigSpec& rig, const CalibrationMeasurements& m, const ModelCalibrationOptions& o);

// P(X > x) for a chi-square variable with k degrees of freedom.
double chiSquareSurvival(double x, double k);

}  // namespace spud::cal
