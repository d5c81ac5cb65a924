#pragma once
// Model calibration against a session: the measurements from the session's static and
// impact files (through calibration/static and calibration/impact) or from the command
// line, the JSON report, and writing the calibrated rig back as a new revision.
//
// Revisions. A session manifest carries "revision": {"number": n, ...} (absent: 0).
// Writing a calibration first keeps the current manifest byte for byte as
// revisions/session-<n>.json (refusing to overwrite a different file of that name),
// then writes session.json atomically with the calibrated rig, "revision": {"number":
// n + 1, "previous": "revisions/session-<n>.json", ...} and a "calibration" block (the
// report). Both writes are atomic and durable (core/util/atomic_file.h), so an
// interruption leaves the old manifest in place.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibration/model/model_calibration.h"
#include "core/session/session.h"

namespace spud::cal {

// "50900+-800", "50900 +- 800", "50900±800" -> {value, SE}. For a frequency an optional
// "@mode" names the model mode ("8.78+-0.03@1"). Throws spud::InputError(where, ...) for
// anything else, a non-positive value or uncertainty.
struct MeasuredText {
  double value = 0.0, stdError = 0.0;
  int mode = 0;
};
MeasuredText parseMeasured(const std::string& text, const std::string& where, bool allowMode);
// Comma-separated list of those.
std::vector<FrequencyMeasurement> parseFrequencies(const std::string& list, const std::string& where);

struct SessionMeasurementOptions {
  bool useLegs = true;    // static_tests.legs -> sway stiffness (the chosen estimate)
  bool useImpact = true;  // impact_tests -> natural frequencies (optional: unmatched ones are left out)
};

struct SessionMeasurements {
  CalibrationMeasurements measurements;
  std::vector<std::string> notes;     // where each value came from
  std::vector<std::string> warnings;  // of the static and impact analyses
};

// Reads what the session has. Throws the static/impact readers' InputErrors (naming the
// file) for a bad file; a session with neither file gives empty measurements.
SessionMeasurements measurementsFromSession(const Session& s, const SessionMeasurementOptions& o = {});

// The options of `spudlab-cli calibrate model SESSION` when none are given: joint_kr
// fitted, the identification's substructure leg as the support leg (leg 0 without an
// identification block). The desktop application's dry run starts from the same.
ModelCalibrationOptions sessionCalibrationDefaults(const Session& s);

nlohmann::ordered_json identifiabilityJson(const Identifiability& id);
// The report: parameters (value, std_error, initial, 95% interval), residuals before and
// after, chi-square, identifiability before and after, correlations, warnings.
nlohmann::ordered_json calibrationJson(const ModelCalibration& c);

struct RevisionWritten {
  std::filesystem::path manifest;  // session.json (the calibrated rig)
  std::filesystem::path previous;  // revisions/session-<n>.json (the manifest as it was)
  int revision = 0;                // the new revision number
};

// Writes the calibrated rig of `c` into the session (see above); `report` becomes the
// "calibration" block. Throws spud::InputError naming the file when the session has no
// folder, its manifest is unreadable, or a different revisions/session-<n>.json exists.
RevisionWritten writeCalibratedRevision(const Session& s, const ModelCalibration& c,
                                        const nlohmann::ordered_json& report);

}  // namespace spud::cal
