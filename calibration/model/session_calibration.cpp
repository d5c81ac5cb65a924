#include "calibration/model/session_calibration.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <sstream>

#include "acquisition/scope/scope_import.h"
#include "calibration/impact/impact_analysis.h"
#include "calibration/impact/session_peak_hints.h"
#include "calibration/static/leg_calibration.h"
#include "calibration/static/legs_csv.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace spud::cal {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(s.begin());
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

double toNumber(const std::string& t, const std::string& where, const std::string& what) {
  const std::string s = trim(t);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
    throw InputError(where, what + " '" + s + "' is not a number");
  return v;
}

ordered_json num(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

ordered_json matrixJson(const Eigen::MatrixXd& m) {
  ordered_json a = ordered_json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    ordered_json r = ordered_json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) r.push_back(num(m(i, j)));
    a.push_back(r);
  }
  return a;
}

ImpactRecord readImpactRecord(const fs::path& file, const std::vector<std::string>& channels, const std::string& field,
                              std::vector<std::string>& warnings) {
  const acq::ScopeRecord s = acq::importScopeCsv(file);
  const std::string name = file.filename().string();
  for (const auto& w : s.warnings) warnings.push_back(name + (w.line ? " line " + std::to_string(w.line) : "") + ": " + w.message);
  if (!(s.sampleInterval > 0.0)) throw InputError(name, "the record has no time base (sample interval)");
  ImpactRecord r;
  r.source = name;
  r.sampleRate = 1.0 / s.sampleInterval;
  std::vector<std::string> use = channels;
  if (use.empty())
    for (const auto& c : s.channels) use.push_back(c.name);
  if (use.empty()) throw InputError(field, "no response channel in " + name);
  r.responses.resize(static_cast<Eigen::Index>(s.samples()), static_cast<Eigen::Index>(use.size()));
  for (std::size_t c = 0; c < use.size(); ++c) {
    const auto i = s.findChannel(use[c]);
    if (!i) throw InputError(field, "no channel '" + use[c] + "' in " + name);
    const auto& v = s.channels[*i].values;
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (!std::isfinite(v[k]))
        throw InputError(name, "channel " + use[c] + " sample " + std::to_string(k) + " is empty, clipped or not finite");
      r.responses(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c)) = v[k];
    }
  }
  r.channelNames = use;
  return r;
}

std::string utcNow() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

MeasuredText parseMeasured(const std::string& text, const std::string& where, bool allowMode) {
  std::string t = text;
  MeasuredText m;
  if (const auto at = t.find('@'); at != std::string::npos) {
    if (!allowMode) throw InputError(where, "'" + text + "': a mode number (@n) belongs to a frequency only");
    const double mode = toNumber(t.substr(at + 1), where, "mode number");
    if (mode < 1 || mode != std::floor(mode)) throw InputError(where, "'" + text + "': the mode number must be 1, 2, ...");
    m.mode = static_cast<int>(mode);
    t = t.substr(0, at);
  }
  std::size_t sep = t.find("+-"), len = 2;
  if (sep == std::string::npos) sep = t.find("\xC2\xB1"), len = 2;  // UTF-8 plus-minus sign
  if (sep == std::string::npos)
    throw InputError(where, "'" + text + "' needs a value and its standard uncertainty, as VALUE+-SE (e.g. 50900+-800)");
  m.value = toNumber(t.substr(0, sep), where, "value");
  m.stdError = toNumber(t.substr(sep + len), where, "standard uncertainty");
  if (!(m.value > 0.0)) throw InputError(where, "'" + text + "': the value must be positive");
  if (!(m.stdError > 0.0)) throw InputError(where, "'" + text + "': the standard uncertainty must be positive");
  return m;
}

std::vector<FrequencyMeasurement> parseFrequencies(const std::string& list, const std::string& where) {
  std::vector<FrequencyMeasurement> out;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');) {
    if (trim(item).empty()) continue;
    const MeasuredText m = parseMeasured(item, where, true);
    out.push_back({m.value, m.stdError, m.mode, false, where + " " + trim(item)});
  }
  if (out.empty()) throw InputError(where, "no frequency given (HZ+-SE[@mode],...)");
  return out;
}

SessionMeasurements measurementsFromSession(const Session& s, const SessionMeasurementOptions& o) {
  SessionMeasurements r;
  if (o.useLegs && s.staticTests.legsFile) {
    const fs::path file = s.resolve(*s.staticTests.legsFile, "static_tests.legs.file");
    LegCalibrationOptions lo;
    lo.gravity = s.staticTests.gravity;
    const LegCalibration c = calibrateLegs(readLegsCsv(file), lo, file.filename().string());
    const LegEstimate& e = c.estimate(c.chosen);
    r.measurements.sway = SwayMeasurement{e.fit.slope.value, e.fit.slope.stdError,
                                          *s.staticTests.legsFile + " (" + c.chosen + " estimate)"};
    r.notes.push_back("sway stiffness from " + *s.staticTests.legsFile + ": the '" + c.chosen + "' estimate (" + c.reason + ")");
    for (const auto& w : c.warnings) r.warnings.push_back(*s.staticTests.legsFile + ": " + w);
  }
  if (o.useImpact && !s.impactTests.empty()) {
    std::vector<ImpactRecord> records;
    for (std::size_t i = 0; i < s.impactTests.size(); ++i) {
      const std::string field = "impact_tests[" + std::to_string(i) + "].record";
      records.push_back(readImpactRecord(s.resolve(s.impactTests[i].record, field), s.impactTests[i].channels, field,
                                         r.warnings));
    }
    ImpactOptions io;
    io.peakHintsHz = sessionPeakHints(s);  // the technician's picks, when the session has them
    const ImpactSummary sum = analyseImpacts(records, io);
    for (const auto& w : sum.warnings) r.warnings.push_back("impact: " + w);
    for (std::size_t k = 0; k < sum.modes.size(); ++k) {
      const ModeEstimate& m = sum.modes[k];
      r.measurements.frequencies.push_back(
          {m.frequency, m.uncertainty, 0, true, "impact_tests peak " + std::to_string(k + 1), m.dampingRatio, m.dampingUncertainty});
    }
    r.notes.push_back("natural frequencies from " + std::to_string(s.impactTests.size()) + " impact record(s), " +
                      std::to_string(sum.hits.size()) + " hits (uncertainty: standard error over hits)");
  }
  return r;
}

ModelCalibrationOptions sessionCalibrationDefaults(const Session& s) {
  ModelCalibrationOptions o;
  o.parameters = parseRigParameters("joint_kr", "--parameters");
  o.context.supportLeg = s.identification ? s.identification->substructure.leg : 0;
  return o;
}

ordered_json identifiabilityJson(const Identifiability& id) {
  ordered_json j;
  j["identifiable"] = id.identifiable();
  j["parameters"] = id.parameters;
  j["measurements"] = id.measurements;
  j["rank"] = id.rank;
  ordered_json sv = ordered_json::array();
  for (Eigen::Index k = 0; k < id.singularValues.size(); ++k) sv.push_back(id.singularValues[k]);
  j["singular_values"] = sv;
  j["condition_number"] = num(id.conditionNumber);
  ordered_json rse = ordered_json::array(), det = ordered_json::array();
  for (Eigen::Index k = 0; k < id.relativeStdError.size(); ++k) {
    rse.push_back(num(id.relativeStdError[k]));
    det.push_back(static_cast<bool>(id.determined[static_cast<std::size_t>(k)]));
  }
  j["relative_std_error"] = rse;
  j["determined"] = det;
  j["correlation"] = matrixJson(id.correlation);
  j["sensitivity_per_ln_parameter"] = matrixJson(id.sensitivity);
  ordered_json weak = ordered_json::array();
  for (const auto& w : id.weak) {
    ordered_json s = ordered_json::array();
    for (const auto& g : w.suggestions) s.push_back({{"measurement", g.measurement}, {"sensitivity", g.sensitivity}});
    weak.push_back({{"combination", w.description}, {"singular_value", w.singularValue}, {"direction", w.direction},
                    {"would_separate", s}});
  }
  j["weak_combinations"] = weak;
  j["messages"] = id.messages;
  return j;
}

ordered_json calibrationJson(const ModelCalibration& c) {
  ordered_json j;
  ordered_json ps = ordered_json::array();
  for (const auto& p : c.parameters)
    ps.push_back({{"name", p.name},
                  {"unit", p.unit},
                  {"initial", p.initial},
                  {"value", p.value},
                  {"std_error", p.stdError},
                  {"relative_std_error", p.relativeStdError},
                  {"interval95", {p.lower95, p.upper95}}});
  j["parameters"] = ps;
  j["correlation"] = matrixJson(c.correlation);
  ordered_json rs = ordered_json::array();
  for (const auto& r : c.residuals) {
    ordered_json x{{"quantity", r.quantity}, {"unit", r.unit}, {"source", r.source}};
    if (r.mode > 0) x["mode"] = r.mode;
    x["measured"] = r.measured;
    x["uncertainty"] = r.uncertainty;
    x["model_before"] = r.before;
    x["model_after"] = r.after;
    x["residual_before"] = r.before - r.measured;
    x["residual_after"] = r.after - r.measured;
    x["normalized_before"] = r.normalizedBefore();
    x["normalized_after"] = r.normalizedAfter();
    rs.push_back(x);
  }
  j["residuals"] = rs;
  j["chi2_before"] = c.chi2Before;
  j["chi2_after"] = c.chi2After;
  j["dof"] = c.dof;
  j["p_value"] = c.pValue >= 0 ? ordered_json(c.pValue) : ordered_json(nullptr);
  j["identifiability"] = identifiabilityJson(c.after);
  j["identifiability_at_start"] = identifiabilityJson(c.before);
  j["iterations"] = c.iterations;
  j["solver"] = c.ceresReport;
  j["warnings"] = c.warnings;
  return j;
}

RevisionWritten writeCalibratedRevision(const Session& s, const ModelCalibration& c, const ordered_json& report) {
  if (s.folder.empty()) throw InputError("session", "a built-in rig has no session folder to write a revision into");
  const fs::path manifest = s.folder / "session.json";
  const std::string current = readFile(manifest);
  int n = 0;
  if (s.raw.is_object() && s.raw.contains("revision") && s.raw["revision"].is_object() &&
      s.raw["revision"].contains("number")) {
    const auto& v = s.raw["revision"]["number"];
    if (!v.is_number_integer() || v.get<int>() < 0)
      throw InputError(manifest.string() + ": revision.number", "expected a revision number 0, 1, ...");
    n = v.get<int>();
  }
  RevisionWritten w;
  const std::string rel = "revisions/session-" + std::to_string(n) + ".json";
  w.previous = s.folder / rel;
  w.manifest = manifest;
  w.revision = n + 1;
  std::error_code ec;
  if (fs::exists(w.previous, ec)) {
    if (readFile(w.previous) != current)
      throw InputError(w.previous.string(), "exists and differs from session.json (revision " + std::to_string(n) +
                                                "); refusing to overwrite a kept revision");
  } else {
    fs::create_directories(w.previous.parent_path(), ec);
    if (ec) throw InputError(w.previous.parent_path().string(), "cannot create the folder: " + ec.message());
    writeFileAtomically(w.previous, current);
  }
  Session next = s;
  next.rig = c.calibratedRig;
  nlohmann::json raw = s.raw.is_object() ? s.raw : nlohmann::json::object();
  raw["revision"] = {{"number", w.revision}, {"previous", rel}, {"created", utcNow()}, {"by", "spudlab calibrate model"}};
  raw["calibration"] = nlohmann::json::parse(report.dump());
  next.raw = raw;
  writeSession(next, s.folder);
  return w;
}

}  // namespace spud::cal
