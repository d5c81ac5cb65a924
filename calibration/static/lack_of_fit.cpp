#include "calibration/static/lack_of_fit.h"

#include <Eigen/QR>
#include <cmath>
#include <cstdio>
#include <vector>

#include "calibration/stats/distributions.h"

namespace spud::cal {
namespace {

// Columns x, [1], [x^3], then the extra powers.
Eigen::MatrixXd design(const Eigen::VectorXd& x, const StaticFitOptions& o, int extraPower) {
  const int p = o.parameters() + (extraPower > 0 ? 1 : 0);
  Eigen::MatrixXd A(x.size(), p);
  int j = 0;
  A.col(j++) = x;
  if (o.offset) A.col(j++).setOnes();
  if (o.cubic) A.col(j++) = x.array().cube().matrix();
  if (extraPower > 0) A.col(j++) = x.array().pow(extraPower).matrix();
  return A;
}

double rss(const Eigen::MatrixXd& A, const Eigen::VectorXd& y, Eigen::VectorXd* coef = nullptr) {
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(y);
  if (coef) *coef = c;
  return (y - A * c).squaredNorm();
}

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

LackOfFit lackOfFit(const Eigen::Ref<const Eigen::VectorXd>& xIn, const Eigen::Ref<const Eigen::VectorXd>& yIn,
                    const StaticFitOptions& model, const LackOfFitOptions& opt) {
  LackOfFit r;
  r.test = "none";
  const int n = static_cast<int>(xIn.size()), p = model.parameters();
  if (n == 0 || yIn.size() != n) {
    r.verdict = "no data to test";
    return r;
  }
  // Scale for conditioning; F and p do not depend on it.
  const double sx = xIn.cwiseAbs().maxCoeff(), sy = yIn.cwiseAbs().maxCoeff();
  const Eigen::VectorXd x = xIn / (sx > 0 ? sx : 1.0), y = yIn / (sy > 0 ? sy : 1.0);
  const double rssModel = rss(design(x, model, 0), y);

  // Groups of repeated x.
  std::vector<int> group(n, -1);
  int groups = 0;
  for (int i = 0; i < n; ++i) {
    if (group[i] >= 0) continue;
    group[i] = groups;
    for (int k = i + 1; k < n; ++k)
      if (group[k] < 0 && std::abs(x[k] - x[i]) <= opt.repeatTolerance * std::max(1.0, std::abs(x[i]))) group[k] = groups;
    ++groups;
  }
  if (groups < n && groups - p > 0) {
    std::vector<double> sum(groups, 0.0), cnt(groups, 0.0);
    for (int i = 0; i < n; ++i) sum[group[i]] += y[i], cnt[group[i]] += 1.0;
    double pure = 0.0;
    for (int i = 0; i < n; ++i) pure += std::pow(y[i] - sum[group[i]] / cnt[group[i]], 2);
    r.available = true;
    r.test = "pure-error";
    r.dfNumerator = groups - p;
    r.dfDenominator = n - groups;
    const double lack = std::max(rssModel - pure, 0.0);
    r.F = pure > 0.0 ? (lack / r.dfNumerator) / (pure / r.dfDenominator) : INFINITY;
    r.p = fSurvival(r.F, r.dfNumerator, r.dfDenominator);
  } else {
    int power = std::max(2, opt.curvaturePower);
    if (power == 3 && model.cubic) power = 2;
    if (n - p - 1 <= 0) {
      r.verdict = std::to_string(n) + " points leave no degree of freedom to test linearity (need at least " +
                  std::to_string(p + 2) + ")";
      return r;
    }
    Eigen::VectorXd coef;
    const double rssExt = rss(design(x, model, power), y, &coef);
    r.available = true;
    r.test = "curvature";
    r.curvaturePower = power;
    r.curvature = coef[coef.size() - 1] * (sy > 0 ? sy : 1.0) / std::pow(sx > 0 ? sx : 1.0, power);
    r.dfNumerator = 1;
    r.dfDenominator = n - p - 1;
    const double drop = std::max(rssModel - rssExt, 0.0);
    r.F = rssExt > 0.0 ? drop / (rssExt / r.dfDenominator) : (drop > 0.0 ? INFINITY : 0.0);
    r.p = fSurvival(r.F, r.dfNumerator, r.dfDenominator);
  }
  r.significant = r.p < opt.alpha;
  const std::string how = r.test == "pure-error" ? "against the scatter of repeated loads"
                                                 : "against an added x^" + std::to_string(r.curvaturePower) + " term";
  if (r.significant)
    r.verdict = fmt("not linear: lack-of-fit p = %.3g < %.2g ", r.p, opt.alpha) + how +
                "; the stiffness depends on the load, so one constant describes it only as a secant over the tested range";
  else
    r.verdict = fmt("no evidence against the model (lack-of-fit p = %.3g >= %.2g ", r.p, opt.alpha) + how + ")" +
                (r.dfDenominator <= 2 ? "; with this few degrees of freedom the test is weak" : "");
  return r;
}

}  // namespace spud::cal
