// spudlab-cli calibrate springs|legs FILE [...] [--json]: the static-test calibrations of
// thesis 5.2.1 (spring supports, eq. 5.1) and 5.2.2 (leg sway stiffness), with standard
// errors, residuals, lack-of-fit tests and warnings. `calibrate model SESSION` updates
// chosen rig parameters to the measured sway stiffness and natural frequencies
// (calibration/model) and writes the calibrated rig back as a new session revision.
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/command_registry.h"
#include "calibration/model/model_calibration.h"
#include "calibration/model/session_calibration.h"
#include "calibration/static/leg_calibration.h"
#include "calibration/static/spring_calibration.h"
#include "calibration/static/table_check.h"
#include "core/session/session.h"
#include "core/util/error.h"

namespace {
namespace fs = std::filesystem;
using nlohmann::ordered_json;
using namespace spud;
using namespace spud::cal;

// NaN/inf are not JSON: report them as null.
ordered_json num(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

ordered_json lofJson(const LackOfFit& l) {
  return {{"available", l.available}, {"test", l.test},          {"F", num(l.F)},
          {"df", {l.dfNumerator, l.dfDenominator}}, {"p", num(l.p)}, {"significant", l.significant},
          {"verdict", l.verdict}};
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

int runSprings(const cli::CliArgs& a, std::ostream& out) {
  if (a.positionals().size() != 2) throw cli::UsageError{"calibrate springs needs exactly one FILE"};
  const fs::path file = a.positionals()[1];
  SpringCalibrationOptions o;
  o.halfLength = a.number("half-length", 0.065);
  o.fit.offset = a.flag("offset");
  o.fit.cubic = a.flag("cubic");
  o.fit.loss = robustLossFromString(a.option("loss", "none"), "--loss");
  o.fit.lossScale = a.number("loss-scale", 0.0);
  const auto tests = readSpringsCsv(file);
  const auto cal = calibrateSprings(tests, o, file.filename().string());
  std::vector<TableCheck> checks;
  if (const auto printed = a.option("printed"))
    checks = checkPrintedStepK(cal, readPrintedStepK(*printed), fs::path(*printed).filename().string());

  ordered_json j;
  j["file"] = file.string();
  j["half_length_m"] = o.halfLength;
  j["model"] = "M = K theta" + std::string(o.fit.offset ? " + b" : "") + (o.fit.cubic ? " + c theta^3" : "");
  j["loss"] = toString(o.fit.loss);
  ordered_json sup = ordered_json::array(), warnings = ordered_json::array();
  for (const auto& c : cal) {
    ordered_json s;
    s["name"] = c.name;
    s["K_Nm_per_rad"] = c.fit.slope.value;
    s["std_error"] = c.fit.slope.stdError;
    s["ci95_half_width"] = c.fit.slope.halfWidth;
    if (o.fit.offset) s["offset_Nm"] = {{"value", c.fit.offset.value}, {"std_error", c.fit.offset.stdError}};
    if (o.fit.cubic) s["cubic_Nm_per_rad3"] = {{"value", c.fit.cubic.value}, {"std_error", c.fit.cubic.stdError}};
    ordered_json per = ordered_json::array(), steps = ordered_json::array();
    for (std::size_t i = 0; i < c.steps.size(); ++i) {
      const auto& st = c.steps[i];
      per.push_back(st.K);
      steps.push_back({{"line", st.line}, {"force_N", st.force}, {"moment_Nm", st.moment}, {"theta_rad", st.rotation},
                       {"K_Nm_per_rad", st.K}, {"fitted_Nm", c.fit.fitted[i]}, {"residual_Nm", c.fit.residuals[i]},
                       {"weight", c.fit.weights[i]}});
    }
    s["per_step"] = per;
    s["mean_K_Nm_per_rad"] = c.meanK;
    s["mean_std_error"] = c.meanKStdError;
    s["lack_of_fit_p"] = num(c.lackOfFit.available ? c.lackOfFit.p : NAN);
    s["lack_of_fit"] = lofJson(c.lackOfFit);
    s["residual_sigma_Nm"] = c.fit.residualSigma;
    s["steps"] = steps;
    s["warnings"] = c.warnings;
    for (const auto& w : c.warnings) warnings.push_back(w);
    sup.push_back(s);
  }
  j["supports"] = sup;
  if (!checks.empty()) {
    ordered_json tc = ordered_json::array();
    for (const auto& k : checks) {
      tc.push_back({{"support", k.support}, {"step", k.step}, {"printed", k.printed}, {"computed", k.computed},
                    {"tolerance", k.tolerance}, {"contradicted", k.contradicted}});
      if (k.contradicted) warnings.push_back(k.message);
    }
    j["table_check"] = tc;
  }
  j["warnings"] = warnings;

  if (a.flag("json")) {
    out << j.dump(2) << "\n";
    return 0;
  }
  out << "Spring supports (" << j["model"].get<std::string>() << ", L/2 = " << o.halfLength << " m, loss "
      << toString(o.fit.loss) << ")\n";
  for (const auto& c : cal) {
    out << "  " << c.name << ": K = " << fmt("%.1f +- %.1f (95%%: +- %.1f) N m/rad", c.fit.slope.value, c.fit.slope.stdError, c.fit.slope.halfWidth)
        << "; mean of steps " << fmt("%.1f +- %.1f", c.meanK, c.meanKStdError) << "; per step";
    for (const auto& s : c.steps) out << fmt(" %.2f", s.K);
    out << "\n     " << c.lackOfFit.verdict << "\n";
  }
  for (const auto& w : warnings) out << "warning: " << w.get<std::string>() << "\n";
  return 0;
}

int runLegs(const cli::CliArgs& a, std::ostream& out) {
  if (a.positionals().size() != 2) throw cli::UsageError{"calibrate legs needs exactly one FILE"};
  const fs::path file = a.positionals()[1];
  LegCalibrationOptions o;
  o.gravity = a.number("gravity", 9.81);
  o.choose = a.option("choose", "");
  o.robustLoss = robustLossFromString(a.option("loss", "huber"), "--loss");
  if (a.option("reference")) {
    o.referenceStiffness = a.number("reference", 0.0);
    o.referenceLabel = "reference";
  }
  const LegCalibration c = calibrateLegs(readLegsCsv(file), o, file.filename().string());

  ordered_json j;
  j["file"] = file.string();
  j["gravity_m_per_s2"] = o.gravity;
  ordered_json est = ordered_json::array();
  for (const auto& e : c.estimates) {
    ordered_json x{{"method", e.method},
                   {"stiffness_N_per_m", e.fit.slope.value},
                   {"std_error", e.fit.slope.stdError},
                   {"ci95_half_width", e.fit.slope.halfWidth},
                   {"description", e.description}};
    if (e.method == "offset") x["offset_N"] = {{"value", e.fit.offset.value}, {"std_error", e.fit.offset.stdError}};
    x["lack_of_fit_p"] = num(e.lackOfFit.available ? e.lackOfFit.p : NAN);
    x["lack_of_fit"] = lofJson(e.lackOfFit);
    ordered_json res = ordered_json::array();
    for (Eigen::Index i = 0; i < e.fit.residuals.size(); ++i) res.push_back(e.fit.residuals[i]);
    x["residuals_N"] = res;
    est.push_back(x);
  }
  j["estimates"] = est;
  j["chosen"] = c.chosen;
  j["chosen_stiffness_N_per_m"] = c.estimate(c.chosen).fit.slope.value;
  j["chosen_std_error"] = c.estimate(c.chosen).fit.slope.stdError;
  j["reason"] = c.reason;
  ordered_json inc = ordered_json::array(), pts = ordered_json::array();
  for (const auto& s : c.incremental)
    inc.push_back({{"mass_from_kg", s.massFrom}, {"mass_to_kg", s.massTo}, {"stiffness_N_per_m", num(s.stiffness)}});
  for (std::size_t i = 0; i < c.force.size(); ++i) pts.push_back({{"force_N", c.force[i]}, {"displacement_m", c.displacement[i]}});
  j["incremental"] = inc;
  j["points"] = pts;
  j["repeats_available"] = c.repeatsAvailable;
  j["warnings"] = c.warnings;

  if (a.flag("json")) {
    out << j.dump(2) << "\n";
    return 0;
  }
  out << "Leg sway stiffness (g = " << o.gravity << " m/s^2)\n";
  for (const auto& e : c.estimates)
    out << "  " << e.method << ": " << fmt("%.2f +- %.2f kN/m (95%%: +- %.2f)", e.fit.slope.value / 1e3, e.fit.slope.stdError / 1e3, e.fit.slope.halfWidth / 1e3)
        << "  [" << e.description << "]\n";
  out << "  incremental:";
  for (const auto& s : c.incremental) out << fmt(" %.1f", s.stiffness / 1e3);
  out << " kN/m\n  chosen: " << c.chosen << " - " << c.reason << "\n";
  for (const auto& w : c.warnings) out << "warning: " << w << "\n";
  return 0;
}

// calibrate model SESSION: measured values from the options, else from the session's
// static/legs.csv (the chosen sway estimate) and impact records; --dry-run writes nothing.
int runModel(const cli::CliArgs& a, std::ostream& out, std::ostream& err) {
  if (a.positionals().size() != 2) throw cli::UsageError{"calibrate model needs exactly one SESSION (folder or session.json)"};
  const Session s = readSession(a.positionals()[1]);
  ModelCalibrationOptions o = sessionCalibrationDefaults(s);
  if (const auto list = a.option("parameters")) o.parameters = parseRigParameters(*list, "--parameters");
  o.context.supportLeg = static_cast<int>(a.integer("support-leg", o.context.supportLeg));
  o.modelRelativeError = a.number("model-error", o.modelRelativeError);
  o.maxRelativeStdError = a.number("max-rel-se", o.maxRelativeStdError);
  if (const auto init = a.option("initial")) {
    // name=value,... for some of the parameters; the others start from the rig.
    for (RigParameter p : o.parameters) o.initial.push_back(parameterValue(s.rig, p, o.context));
    std::stringstream ss(*init);
    for (std::string item; std::getline(ss, item, ',');) {
      const auto eq = item.find('=');
      if (eq == std::string::npos) throw InputError("--initial", "'" + item + "' is not NAME=VALUE");
      const auto ps = parseRigParameters(item.substr(0, eq), "--initial");
      const auto it = std::find(o.parameters.begin(), o.parameters.end(), ps.front());
      if (it == o.parameters.end()) throw InputError("--initial", "'" + item.substr(0, eq) + "' is not in --parameters");
      char* end = nullptr;
      const double v = std::strtod(item.c_str() + eq + 1, &end);
      if (end == item.c_str() + eq + 1 || *end != '\0') throw InputError("--initial", "'" + item + "': the value is not a number");
      o.initial[static_cast<std::size_t>(it - o.parameters.begin())] = v;
    }
  }

  SessionMeasurementOptions so;
  so.useLegs = !a.option("sway") && !a.flag("no-static");
  so.useImpact = !a.option("frequency") && !a.flag("no-impact");
  SessionMeasurements sm = measurementsFromSession(s, so);
  CalibrationMeasurements& m = sm.measurements;
  if (const auto sway = a.option("sway")) {
    const MeasuredText t = parseMeasured(*sway, "--sway", false);
    m.sway = SwayMeasurement{t.value, t.stdError, "--sway"};
  }
  if (const auto f = a.option("frequency")) m.frequencies = parseFrequencies(*f, "--frequency");
  if (m.count() == 0)
    throw InputError(s.folder.string(), "no measurement: the session has no static_tests.legs or impact_tests; give "
                                        "--sway N_PER_M+-SE and/or --frequency HZ+-SE[@mode],...");

  ModelCalibration c;
  try {
    c = calibrateModel(s.rig, m, o);
  } catch (const UnidentifiableError& e) {
    if (!a.flag("json")) throw;
    ordered_json j{{"session", s.folder.string()}, {"refused", true}, {"message", e.what()},
                   {"identifiability", identifiabilityJson(e.report())}, {"written", false}};
    out << j.dump(2) << "\n";
    err << e.what() << "\n";
    return 1;
  }
  ordered_json report = calibrationJson(c);
  report["measurement_notes"] = sm.notes;
  for (const auto& w : sm.warnings) report["warnings"].push_back(w);
  ordered_json j;
  j["session"] = s.folder.string();
  j["refused"] = false;
  for (auto it = report.begin(); it != report.end(); ++it) j[it.key()] = it.value();
  if (a.flag("dry-run")) {
    j["written"] = false;
  } else {
    const RevisionWritten w = writeCalibratedRevision(s, c, report);
    j["written"] = true;
    j["revision"] = w.revision;
    j["manifest"] = w.manifest.string();
    j["previous_revision"] = w.previous.string();
  }

  if (a.flag("json")) {
    out << j.dump(2) << "\n";
    return 0;
  }
  out << "Model calibration of " << s.folder.string() << "\n";
  for (const auto& p : c.parameters)
    out << "  " << p.name << " = " << fmt("%.6g +- %.3g", p.value, p.stdError) << " " << p.unit
        << fmt(" (start %.6g; 95%%: %.6g", p.initial, p.lower95) << fmt(" .. %.6g)", p.upper95) << "\n";
  for (const auto& r : c.residuals)
    out << "  " << r.quantity << ": measured " << fmt("%.6g +- %.3g", r.measured, r.uncertainty) << " " << r.unit
        << fmt(", model %.6g -> %.6g", r.before, r.after) << fmt(" (%.2f -> %.2f u)", r.normalizedBefore(), r.normalizedAfter())
        << "\n";
  out << "  condition number " << fmt("%.3g", c.after.conditionNumber) << ", chi2 " << fmt("%.3g -> %.3g", c.chi2Before, c.chi2After)
      << " on " << c.dof << " dof\n";
  if (j["written"].get<bool>())
    out << "  written: revision " << j["revision"].get<int>() << " (the previous manifest is kept as "
        << j["previous_revision"].get<std::string>() << ")\n";
  for (const auto& w : j["warnings"]) out << "warning: " << w.get<std::string>() << "\n";
  return 0;
}

int runCalibrate(const cli::CliArgs& a, std::ostream& out, std::ostream& err) {
  if (a.positionals().empty()) throw cli::UsageError{"calibrate needs a subcommand: springs, legs or model"};
  const std::string& sub = a.positionals()[0];
  if (sub == "springs") return runSprings(a, out);
  if (sub == "legs") return runLegs(a, out);
  if (sub == "model") return runModel(a, out, err);
  throw cli::UsageError{"unknown calibrate subcommand '" + sub + "' (expected springs, legs or model)"};
}

const bool registered = spud::cli::registerCommand(
    {"calibrate", "static-test calibration of spring supports and legs",
     "calibrate springs FILE [--half-length 0.065] [--offset] [--cubic] [--loss none|huber|cauchy] "
     "[--loss-scale Nm] [--printed PRINTED_K.csv] [--json]\n"
     "       spudlab-cli calibrate legs FILE [--gravity 9.81] [--loss huber|cauchy] [--choose origin|offset|robust] "
     "[--reference N_PER_M] [--json]\n"
     "       spudlab-cli calibrate model SESSION [--parameters joint_kr|leg_EI_scale,joint_kr,joint_hull_kr,"
     "joint_support_kr,hull_mass,support_kr,support_kr_scale] [--sway N_PER_M+-SE] [--frequency HZ+-SE[@mode],...] "
     "[--initial NAME=VALUE,...] [--support-leg N] [--model-error REL] [--max-rel-se 0.5] [--no-static] [--no-impact] "
     "[--dry-run] [--json]",
     {"json", "offset", "cubic", "dry-run", "no-static", "no-impact"},
     {"half-length", "loss", "loss-scale", "printed", "gravity", "choose", "reference", "parameters", "sway",
      "frequency", "initial", "support-leg", "model-error", "max-rel-se"},
     &runCalibrate});

}  // namespace
