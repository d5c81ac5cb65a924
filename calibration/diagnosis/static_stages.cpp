#include <cmath>
#include <limits>
#include <sstream>

#include "calibration/diagnosis/diagnosis_internal.h"
#include "calibration/model/model_forward.h"
#include "calibration/model/session_calibration.h"
#include "calibration/static/spring_calibration.h"
#include "calibration/static/springs_csv.h"

namespace spud::diag::detail {


// `practical`: the largest relative model-measurement difference is above the stage's
// stated resolution (a statistically significant 0.01% frequency bias of the peak picking
// is no model error).
StageGap chiStage(const std::string& name, const std::vector<double>& r, std::vector<std::string> details, double zSig,
                  bool practical = true) {
  StageGap g;
  g.stage = name;
  g.measurements = static_cast<int>(r.size());
  g.details = std::move(details);
  g.noiseFloor = 1.0;
  if (r.empty()) return g;
  double chi2 = 0.0;
  for (double x : r) chi2 += x * x;
  const double n = static_cast<double>(r.size());
  g.gap = chi2 / n;
  g.z = (chi2 - n) / std::sqrt(2.0 * n);
  g.significant = cal::chiSquareSurvival(chi2, n) < 1e-3 && g.z > zSig && practical;
  return g;
}

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}

constexpr double kStaticResolution = 0.005;     // relative: stiffness differences below 0.5% are no gap
constexpr double kFrequencyResolution = 0.001;  // relative: frequency differences below 0.1% are no gap

StageGap staticStage(const RigSpec& rig, const StageData& d, double zSig) {
  std::vector<double> r;
  std::vector<std::string> det;
  double rel = 0.0;
  if (d.sway) {
    const double k = cal::blockedSwayStiffness(rig);
    rel = std::max(rel, std::abs(k - d.sway->stiffness) / d.sway->stiffness);
    r.push_back((k - d.sway->stiffness) / d.sway->stdError);
    det.push_back("sway stiffness (supports blocked): model " + fmt(k) + " N/m, measured " + fmt(d.sway->stiffness) + " +- " +
                  fmt(d.sway->stdError) + " N/m");
  }
  if (d.springKr) {
    double kr = 0.0;
    for (const LegSpec& l : rig.legs)
      if (l.support.name == d.springName && l.support.kr) kr = *l.support.kr;
    if (kr > 0) {
      rel = std::max(rel, std::abs(kr - d.springKr->first) / d.springKr->first);
      r.push_back((kr - d.springKr->first) / d.springKr->second);
      det.push_back("support " + d.springName + " kr: model " + fmt(kr) + " N m/rad, spring test " + fmt(d.springKr->first) +
                    " +- " + fmt(d.springKr->second) + " N m/rad");
    }
  }
  return chiStage("static", r, det, zSig, rel >= kStaticResolution);
}

StageGap impactStage(const RigSpec& rig, const StageData& d, double zSig) {
  std::vector<double> r;
  std::vector<std::string> det;
  double rel = 0.0;
  if (!d.frequencies.empty()) {
    const Eigen::VectorXd f = cal::naturalFrequenciesHz(rig);
    for (const auto& m : d.frequencies) {
      Eigen::Index best = 0;
      for (Eigen::Index k = 1; k < f.size(); ++k)
        if (std::abs(f[k] - m.frequency) < std::abs(f[best] - m.frequency)) best = k;
      if (std::abs(f[best] - m.frequency) > 0.25 * m.frequency) continue;  // no model mode near it
      const double um = best < d.frequencyModelError.size() ? d.frequencyModelError[best] * f[best] : 0.0;
      const double u = std::hypot(m.stdError, um);
      r.push_back((f[best] - m.frequency) / u);
      rel = std::max(rel, std::abs(f[best] - m.frequency) / m.frequency);
      det.push_back("mode " + std::to_string(best + 1) + ": model " + fmt(f[best]) + " Hz, measured " + fmt(m.frequency) +
                    " +- " + fmt(m.stdError) + " Hz (model discretisation +- " + fmt(um) + " Hz)");
    }
  }
  return chiStage("impact", r, det, zSig, rel >= kFrequencyResolution);
}

// The shaker records' support fixity against the spring test (never used in their fit):
// a fixity far from the static value is a gap signal of its own.
StageGap fixityStage(double krDynamic, double krSe, const StageData& d, double zSig) {
  if (!d.springKr) return chiStage("fixity", {}, {}, zSig);
  const double u = std::hypot(d.springKr->second, krSe);
  return chiStage("fixity", {(krDynamic - d.springKr->first) / u},
                  {"support " + d.springName + " kr from the shaker records " + fmt(krDynamic) + " +- " + fmt(krSe) +
                   " N m/rad, spring test " + fmt(d.springKr->first) + " +- " + fmt(d.springKr->second) + " N m/rad"},
                  zSig);
}

StageGap stageOf(Stage st, const RigSpec& rig, const StageData& d, double zSig) {
  return st == Stage::Static ? staticStage(rig, d, zSig) : impactStage(rig, d, zSig);
}

RigSpec rigWith(const Session& s, const std::vector<Applied>& fx) {
  RigSpec r = s.rig;
  for (const Applied& a : fx) r = applyToRig(r, *a.effect, a.value, s);
  return r;
}

// 1-D fit of a rig effect to the static/impact stages in `on` (golden section on its scale).
double fitRigEffect(const Session& s, const Candidate& c, const std::vector<Stage>& on, const StageData& d, double zSig) {
  auto cost = [&](double x) {
    const RigSpec rig = rigWith(s, {{&c, effectFromX(x, c)}});
    double chi2 = 0.0;
    try {
      for (Stage st : on) {
        const StageGap g = stageOf(st, rig, d, zSig);
        chi2 += g.gap * g.measurements;
      }
    } catch (const std::exception&) {
      return std::numeric_limits<double>::infinity();
    }
    return chi2;
  };
  double a = effectToX(c.min, c), b = effectToX(c.max, c);
  // A coarse scan first: the cost can have a plateau where the effect is nearly rigid.
  const int n = 24;
  double bestX = a, bestC = cost(a);
  for (int i = 1; i <= n; ++i) {
    const double x = a + (b - a) * i / n;
    const double v = cost(x);
    if (v < bestC) bestC = v, bestX = x;
  }
  double lo = std::max(a, bestX - (b - a) / n), hi = std::min(b, bestX + (b - a) / n);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), c1 = cost(x1), c2 = cost(x2);
  for (int it = 0; it < 60; ++it) {
    if (c1 < c2) hi = x2, x2 = x1, c2 = c1, x1 = hi - g * (hi - lo), c1 = cost(x1);
    else lo = x1, x1 = x2, c1 = c2, x2 = lo + g * (hi - lo), c2 = cost(x2);
  }
  return effectFromX(0.5 * (lo + hi), c);
}

bool hasData(Stage st, const StageData& d) {
  return st == Stage::Static ? (d.sway.has_value() || d.springKr.has_value()) : !d.frequencies.empty();
}

StageData stageData(const Session& s, std::vector<std::string>& notes) {
  StageData d;
  cal::SessionMeasurements m = cal::measurementsFromSession(s);
  d.sway = m.measurements.sway;
  d.frequencies = m.measurements.frequencies;
  for (const auto& n : m.notes) notes.push_back(n);
  for (const auto& w : m.warnings) notes.push_back("warning: " + w);
  if (s.staticTests.springsFile && s.identification) {
    const auto file = s.resolve(*s.staticTests.springsFile, "static_tests.springs.file");
    cal::SpringCalibrationOptions so;
    so.halfLength = s.staticTests.halfPlateLength;
    const auto cal = cal::calibrateSprings(cal::readSpringsCsv(file), so, file.filename().string());
    d.springName = s.rig.legs.at(static_cast<size_t>(s.identification->substructure.leg)).support.name;
    for (const auto& c : cal)
      if (c.name == d.springName && c.meanKStdError > 0) d.springKr = std::make_pair(c.meanK, c.meanKStdError);
  }
  if (!d.frequencies.empty()) {
    RigSpec fine = s.rig;
    fine.maxElementLength *= 0.5;
    const Eigen::VectorXd a = cal::naturalFrequenciesHz(s.rig), b = cal::naturalFrequenciesHz(fine);
    const Eigen::Index n = std::min(a.size(), b.size());
    d.frequencyModelError = ((a.head(n) - b.head(n)).array().abs() / a.head(n).array()).matrix();
  }
  return d;
}


}  // namespace spud::diag::detail
