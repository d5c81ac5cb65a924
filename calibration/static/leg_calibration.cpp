#include "calibration/static/leg_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/util/error.h"

namespace spud::cal {
namespace {

std::string kN(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v / 1e3);
  return b;
}

}  // namespace

const LegEstimate& LegCalibration::estimate(const std::string& method) const {
  for (const auto& e : estimates)
    if (e.method == method) return e;
  throw Error("no leg stiffness estimate '" + method + "'");
}

LegCalibration calibrateLegs(const std::vector<LegStep>& steps, const LegCalibrationOptions& o,
                             const std::string& fileName) {
  if (!(o.gravity > 0.0)) throw InputError(fileName, "gravity must be positive");
  if (!o.choose.empty() && o.choose != "origin" && o.choose != "offset" && o.choose != "robust")
    throw InputError(fileName, "unknown estimate '" + o.choose + "' (expected origin, offset or robust)");
  LegCalibration c;
  const LegStep* firstMean = nullptr;
  const LegStep* firstRepeat = nullptr;
  for (const auto& s : steps) {
    const LegStep*& first = s.test == "mean" ? firstMean : firstRepeat;
    if (!first) first = &s;
  }
  if (firstMean && firstRepeat)
    throw InputError(fileName + " line " + std::to_string(std::max(firstMean->line, firstRepeat->line)),
                     "rows labelled 'mean' are mixed with repeat rows; use either the raw repeats or their means");
  c.repeatsAvailable = firstRepeat != nullptr;

  const int n = static_cast<int>(steps.size());
  Eigen::VectorXd F(n), d(n);
  for (int i = 0; i < n; ++i) {
    F[i] = steps[i].mass * o.gravity;
    d[i] = steps[i].displacement();
    c.force.push_back(F[i]);
    c.displacement.push_back(d[i]);
    auto it = std::find_if(c.levels.begin(), c.levels.end(), [&](const LoadLevel& l) { return l.mass == steps[i].mass; });
    if (it == c.levels.end()) it = c.levels.insert(c.levels.end(), LoadLevel{steps[i].mass, F[i], 0.0, 0});
    it->displacement += d[i];
    ++it->rows;
  }
  for (auto& l : c.levels) l.displacement /= l.rows;
  std::sort(c.levels.begin(), c.levels.end(), [](const LoadLevel& a, const LoadLevel& b) { return a.mass < b.mass; });
  for (std::size_t i = 1; i < c.levels.size(); ++i) {
    const double dd = c.levels[i].displacement - c.levels[i - 1].displacement;
    c.incremental.push_back({c.levels[i - 1].mass, c.levels[i].mass,
                             dd != 0.0 ? (c.levels[i].force - c.levels[i - 1].force) / dd : INFINITY});
  }

  // Force is the precisely known quantity (dead weights) and displacement the noisy
  // one, but the stiffness is the slope of F on d: fitting F = k d treats the readings'
  // scatter as force error, which for these low-noise transducers is the usual choice.
  struct Spec {
    const char* method;
    const char* description;
    StaticFitOptions fit;
  };
  StaticFitOptions origin, offset, robust;
  offset.offset = true;
  robust.loss = o.robustLoss;
  const Spec specs[] = {
      {"origin", "F = k d, ordinary least squares through the origin", origin},
      {"offset", "F = k d + b, ordinary least squares with a zero offset", offset},
      {"robust", "F = k d through the origin with a robust loss", robust},
  };
  for (const Spec& s : specs) {
    LegEstimate e;
    e.method = s.method;
    e.description = s.description;
    if (s.fit.loss != RobustLoss::None) e.description += std::string(" (") + toString(s.fit.loss) + ")";
    e.fit = fitStatic(d, F, s.fit, fileName);
    StaticFitOptions ols = s.fit;
    ols.loss = RobustLoss::None;
    // Lack of fit is tested with the controlled load as the regressor (d against F):
    // repeats share a load, not a displacement, so only this way round can the scatter
    // of repeats serve as pure error; a line in one direction is a line in the other.
    e.lackOfFit = lackOfFit(F, d, ols, o.lackOfFit);
    c.estimates.push_back(std::move(e));
  }
  const LegEstimate& eo = c.estimate("origin");
  const LegEstimate& ef = c.estimate("offset");
  const LegEstimate& er = c.estimate("robust");

  // The choice rule. The rig model is linear and passes through the unloaded state, so
  // the through-origin fit is preferred whenever the data are consistent with it; an
  // offset is accepted only as a zero shift of the readings when the data demand it and
  // are then linear; when neither is linear the stiffness is load dependent and the
  // through-origin fit is kept as the secant over the tested range, with a warning.
  if (!o.choose.empty()) {
    c.chosen = o.choose;
    c.reason = "chosen by the user (--choose " + o.choose + ")";
  } else if (!eo.lackOfFit.significant) {
    c.chosen = "origin";
    c.reason = "the data are consistent with a linear spring through the unloaded state (" + eo.lackOfFit.verdict + ")";
  } else if (!ef.lackOfFit.significant) {
    c.chosen = "offset";
    c.reason = "the through-origin fit shows lack of fit but a line with a zero offset does not: the offset is "
               "taken as a shift of the transducer zero and its slope as the stiffness";
  } else {
    c.chosen = "origin";
    c.reason = "no straight line fits (origin: " + eo.lackOfFit.verdict +
               "); the through-origin least-squares slope is used as the secant stiffness over the tested loads, "
               "because the linear model must pass through the unloaded state";
  }

  if (eo.lackOfFit.significant || ef.lackOfFit.significant) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& s : c.incremental) lo = std::min(lo, s.stiffness), hi = std::max(hi, s.stiffness);
    std::string w = "the legs are not linear over the test: lack-of-fit p = ";
    char b[64];
    std::snprintf(b, sizeof b, "%.3g (origin), %.3g (offset)", eo.lackOfFit.p, ef.lackOfFit.p);
    w += b;
    if (!c.incremental.empty())
      w += "; the incremental stiffness ranges from " + kN(lo) + " to " + kN(hi) + " kN/m (" +
           kN(c.incremental.front().stiffness) + " at the first step, " + kN(c.incremental.back().stiffness) +
           " at the last)";
    c.warnings.push_back(w);
  }
  if (std::abs(er.fit.slope.value - eo.fit.slope.value) > eo.fit.slope.stdError)
    c.warnings.push_back("the robust estimate (" + kN(er.fit.slope.value) + " kN/m) differs from the ordinary one (" +
                         kN(eo.fit.slope.value) + " kN/m) by more than one standard error: some points are outliers");
  if (!c.repeatsAvailable)
    c.warnings.push_back("only mean rows are available: the repeat-to-repeat scatter cannot be checked and the "
                         "lack of fit is tested against curvature instead");
  if (o.referenceStiffness) {
    const double ref = *o.referenceStiffness;
    const bool inO = std::abs(ref - eo.fit.slope.value) <= eo.fit.slope.halfWidth;
    const bool inF = std::abs(ref - ef.fit.slope.value) <= ef.fit.slope.halfWidth;
    if (!inO && !inF)
      c.warnings.push_back("the " + o.referenceLabel + " stiffness " + kN(ref) +
                           " kN/m is not reproduced by ordinary least squares: through the origin " +
                           kN(eo.fit.slope.value) + " +- " + kN(eo.fit.slope.halfWidth) + ", with offset " +
                           kN(ef.fit.slope.value) + " +- " + kN(ef.fit.slope.halfWidth) + " kN/m (95% intervals)");
  }
  return c;
}

}  // namespace spud::cal
