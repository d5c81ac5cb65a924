#include "calibration/static/spring_calibration.h"

#include <cmath>
#include <cstdio>

#include "core/util/error.h"

namespace spud::cal {

bool SpringCalibrationOptions::IsValid(std::string* error) const {
  if (!(halfLength > 0.0 && std::isfinite(halfLength))) {
    if (error) *error = "SpringCalibrationOptions::halfLength = " + std::to_string(halfLength) + " m must be positive";
    return false;
  }
  return fit.IsValid(error);
}

std::vector<SupportCalibration> calibrateSprings(const std::vector<SupportTest>& tests,
                                                 const SpringCalibrationOptions& o, const std::string& fileName) {
  std::string why;
  if (!o.IsValid(&why)) throw InputError(fileName, why);
  std::vector<SupportCalibration> out;
  for (const SupportTest& t : tests) {
    const std::string where = fileName + " support " + t.name;
    SupportCalibration c;
    c.name = t.name;
    const int n = static_cast<int>(t.steps.size());
    Eigen::VectorXd theta(n), moment(n);
    for (int i = 0; i < n; ++i) {
      const SpringStep& s = t.steps[i];
      SpringStepResult r;
      r.line = i < static_cast<int>(t.lines.size()) ? t.lines[i] : 0;
      r.force = s.force;
      r.moment = plateMoment(s, o.halfLength);
      r.rotation = plateRotation(s, o.halfLength);
      r.K = stepStiffness(s, o.halfLength);
      if (i < static_cast<int>(t.rounding.size())) {
        const SpringStep& e = t.rounding[i];
        r.roundingBound = std::abs(r.K) * (e.force / s.force + 0.5 * (e.d1 + e.d2) / (0.5 * (s.d1 + s.d2)));
      }
      theta[i] = r.rotation;
      moment[i] = r.moment;
      c.steps.push_back(r);
      c.meanK += r.K / n;
    }
    if (n > 1) {
      double ss = 0.0;
      for (const auto& r : c.steps) ss += (r.K - c.meanK) * (r.K - c.meanK);
      c.meanKStdError = std::sqrt(ss / (n - 1) / n);
    }
    c.fit = fitStatic(theta, moment, o.fit, where);
    c.lackOfFit = lackOfFit(theta, moment, o.fit, o.lackOfFit);
    if (c.lackOfFit.significant) c.warnings.push_back("support " + t.name + " is " + c.lackOfFit.verdict);
    else if (!c.lackOfFit.available) c.warnings.push_back("support " + t.name + ": " + c.lackOfFit.verdict);
    // Robust weights well below 1 mark the steps the robust loss distrusted.
    for (int i = 0; i < n; ++i)
      if (c.fit.weights[i] < 0.5) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "support %s line %d: step down-weighted to %.2f by the %s loss (outlier?)",
                      t.name.c_str(), c.steps[i].line, c.fit.weights[i], toString(o.fit.loss));
        c.warnings.push_back(buf);
      }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace spud::cal
