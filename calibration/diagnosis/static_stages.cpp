#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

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
// Damping from one hammer hit's single-mode fit, less what the exponential window adds:
// its statistical error understates the estimator's own bias (on the virtual lab's clean
// cases, 2-4% high on the 8.8 Hz sway mode and 0.5-1% on the 284 Hz leg mode), so 5% of
// the value joins its uncertainty, and differences below 10% are no gap.
constexpr double kDampingSystematic = 0.05;
constexpr double kDampingResolution = 0.10;

// The model's damping ratio of mode k (circular frequency w), or none where the session
// states no damping for it (no damping block, or a modal list without the mode).
std::optional<double> modelDampingRatio(const DampingSpec& d, Eigen::Index k, double w) {
  if (d.type == DampingSpec::Type::Rayleigh) return d.alpha / (2.0 * w) + 0.5 * d.beta * w;
  if (d.type == DampingSpec::Type::Modal)
    for (const ModalRatio& r : d.ratios)
      if (r.mode == k + 1) return r.zeta;
  return std::nullopt;
}

StageResiduals staticResiduals(const RigSpec& rig, const StageData& d) {
  StageResiduals out;
  if (d.sway) {
    const double k = cal::blockedSwayStiffness(rig);
    out.practical.push_back(std::abs(k - d.sway->stiffness) / d.sway->stiffness / kStaticResolution);
    out.r.push_back((k - d.sway->stiffness) / d.sway->stdError);
    out.details.push_back("sway stiffness (supports blocked): model " + fmt(k) + " N/m, measured " + fmt(d.sway->stiffness) + " +- " +
                          fmt(d.sway->stdError) + " N/m");
  }
  if (d.springKr) {
    double kr = 0.0;
    for (const LegSpec& l : rig.legs)
      if (l.support.name == d.springName && l.support.kr) kr = *l.support.kr;
    if (kr > 0) {
      out.practical.push_back(std::abs(kr - d.springKr->first) / d.springKr->first / kStaticResolution);
      out.r.push_back((kr - d.springKr->first) / d.springKr->second);
      out.details.push_back("support " + d.springName + " kr: model " + fmt(kr) + " N m/rad, spring test " + fmt(d.springKr->first) +
                            " +- " + fmt(d.springKr->second) + " N m/rad");
    }
  }
  return out;
}

StageResiduals impactResiduals(const RigSpec& rig, const StageData& d) {
  StageResiduals out;
  if (d.frequencies.empty()) return out;
  // Every measured peak against one model mode, however far: leaving out a peak that no
  // mode is near would make the stage's chi-square jump where a mode moves out of reach,
  // and a fit would push modes away from the peaks to drop them (a soft leg-hull joint was
  // once fitted 30 times too stiff that way). The mode is the one of the shape the peak was
  // paired with at the session's rig (mode_pairing.cpp), not whichever comes nearest.
  if (d.peakShapes.size() != d.frequencies.size()) throw std::logic_error("impact stage: the peaks are not paired with modes (pairPeaksWithModes)");
  std::vector<double> peaks;
  for (const auto& m : d.frequencies) peaks.push_back(m.frequency);
  const SampledModes sm = sampledModes(rig, d.shapeStations, peaks);
  const Eigen::VectorXd& f = sm.frequencyHz;
  for (size_t i = 0; i < d.frequencies.size(); ++i) {
    const auto& m = d.frequencies[i];
    const Eigen::Index best = pairedMode(sm, d.peakShapes[i], m.frequency);
    const double um = best < d.frequencyModelError.size() ? d.frequencyModelError[best] * f[best] : 0.0;
    const double u = std::hypot(m.stdError, um);
    out.r.push_back((f[best] - m.frequency) / u);
    out.practical.push_back(std::abs(f[best] - m.frequency) / m.frequency / kFrequencyResolution);
    out.details.push_back("mode " + std::to_string(best + 1) + ": model " + fmt(f[best]) + " Hz, measured " + fmt(m.frequency) + " +- " +
                          fmt(m.stdError) + " Hz (model discretisation +- " + fmt(um) + " Hz)");
    // Its damping, where both the test and the session state one: a damping law the
    // session gets wrong (modal damping, friction) shows here, not in the shaker band.
    const std::optional<double> zm = modelDampingRatio(rig.damping, best, 2.0 * std::numbers::pi * f[best]);
    if (zm && m.dampingRatio > 0.0 && m.dampingStdError > 0.0) {
      const double uz = std::hypot(m.dampingStdError, kDampingSystematic * m.dampingRatio);
      out.r.push_back((*zm - m.dampingRatio) / uz);
      out.practical.push_back(std::abs(*zm - m.dampingRatio) / m.dampingRatio / kDampingResolution);
      out.details.push_back("mode " + std::to_string(best + 1) + " damping: model " + fmt(100.0 * *zm) + "%, measured " +
                            fmt(100.0 * m.dampingRatio) + " +- " + fmt(100.0 * uz) + "% (with " + fmt(100.0 * kDampingSystematic) +
                            "% for the estimator)");
    }
  }
  return out;
}

StageResiduals residualsOf(Stage st, const RigSpec& rig, const StageData& d) {
  return st == Stage::Static ? staticResiduals(rig, d) : impactResiduals(rig, d);
}

StageGap stageFrom(Stage st, const StageResiduals& res, double zSig) {
  double worst = 0.0;
  for (double x : res.practical) worst = std::max(worst, x);
  return chiStage(toString(st), res.r, res.details, zSig, worst >= 1.0);
}

StageGap staticStage(const RigSpec& rig, const StageData& d, double zSig) { return stageFrom(Stage::Static, staticResiduals(rig, d), zSig); }
StageGap impactStage(const RigSpec& rig, const StageData& d, double zSig) { return stageFrom(Stage::Impact, impactResiduals(rig, d), zSig); }

// The shaker records' support fixity against the spring test (never used in their fit):
// a fixity far from the static value is a gap signal of its own.
double fixityUncertainty(double krSe, const StageData& d) { return d.springKr ? std::hypot(d.springKr->second, krSe) : 0.0; }

double smallestFlaggedFixityShift(double krSe, const StageData& d, double zSig) {
  // chiStage's test for one measurement r^2: survival < 1e-3 and (r^2 - 1) / sqrt(2) > zSig.
  double lo = 0.0, hi = 1e3;
  for (int i = 0; i < 200; ++i) {
    const double r2 = 0.5 * (lo + hi);
    (cal::chiSquareSurvival(r2, 1.0) < 1e-3 ? hi : lo) = r2;
  }
  return std::sqrt(std::max(hi, 1.0 + zSig * std::sqrt(2.0))) * fixityUncertainty(krSe, d);
}

bool closesAStage(const CandidateResult& c, const std::vector<StageGap>& baseline) {
  return std::any_of(baseline.begin(), baseline.end(), [&](const StageGap& g) {
    return g.significant && std::find(c.openAfter.begin(), c.openAfter.end(), g.stage) == c.openAfter.end();
  });
}

StageGap fixityStage(double krDynamic, double krSe, const StageData& d, double zSig) {
  if (!d.springKr) return chiStage("fixity", {}, {}, zSig);
  const double u = fixityUncertainty(krSe, d);
  return chiStage("fixity", {(krDynamic - d.springKr->first) / u},
                  {"support " + d.springName + " kr from the shaker records " + fmt(krDynamic) + " +- " + fmt(krSe) +
                   " N m/rad, spring test " + fmt(d.springKr->first) + " +- " + fmt(d.springKr->second) + " N m/rad"},
                  zSig);
}

StageGap stageOf(Stage st, const RigSpec& rig, const StageData& d, double zSig) { return stageFrom(st, residualsOf(st, rig, d), zSig); }

RigSpec rigWith(const Session& s, const std::vector<Applied>& fx) {
  RigSpec r = s.rig;
  for (const Applied& a : fx) r = applyToRig(r, *a.effect, a.value, s);
  return r;
}

namespace {

// The normalised residuals of every measurement of `on` with the effects `cs` at unit
// coordinates x (the measurement `last`, when given, moved to the end), and their slopes
// in x (central differences where the range allows, one-sided at a bound). Both throw when
// the model refuses a value.
class RigResiduals {
 public:
  RigResiduals(const Session& s, const std::vector<const Candidate*>& cs, const std::vector<Stage>& on, const StageData& d,
               const std::optional<Measurement>& last, const std::vector<Applied>& fixed)
      : s_(s), cs_(cs), on_(on), d_(d), last_(last), fixed_(fixed) {}

  Eigen::VectorXd at(const std::vector<double>& x) const {
    std::vector<Applied> fx = fixed_;
    for (size_t i = 0; i < cs_.size(); ++i) fx.push_back({cs_[i], effectFromX(x[i], *cs_[i])});
    const RigSpec rig = rigWith(s_, fx);
    std::vector<double> out;
    double held = 0.0;
    for (Stage st : on_) {
      const StageResiduals res = residualsOf(st, rig, d_);
      for (size_t i = 0; i < res.r.size(); ++i)
        (last_ && st == last_->stage && i == last_->index ? held : out.emplace_back()) = res.r[i];
    }
    if (last_) out.push_back(held);
    return Eigen::Map<const Eigen::VectorXd>(out.data(), static_cast<Eigen::Index>(out.size())).eval();
  }

  Eigen::MatrixXd slopes(const std::vector<double>& x) const {
    Eigen::MatrixXd J;
    for (size_t i = 0; i < cs_.size(); ++i) {
      constexpr double h = 1e-4;
      std::vector<double> lo = x, hi = x;
      lo[i] = std::max(0.0, x[i] - h), hi[i] = std::min(1.0, x[i] + h);
      const Eigen::VectorXd col = (at(hi) - at(lo)) / (hi[i] - lo[i]);
      if (J.size() == 0) J.resize(col.size(), static_cast<Eigen::Index>(cs_.size()));
      J.col(static_cast<Eigen::Index>(i)) = col;
    }
    return J;
  }

 private:
  const Session& s_;
  const std::vector<const Candidate*>& cs_;
  const std::vector<Stage>& on_;
  const StageData& d_;
  std::optional<Measurement> last_;
  const std::vector<Applied>& fixed_;
};

std::vector<double> unitCoordinates(const std::vector<const Candidate*>& cs, const std::vector<double>& values) {
  std::vector<double> x(cs.size());
  for (size_t i = 0; i < cs.size(); ++i) x[i] = effectToX(values[i], *cs[i]);
  return x;
}

std::vector<double> valuesFromUnit(const std::vector<const Candidate*>& cs, const std::vector<double>& x) {
  std::vector<double> v(cs.size());
  for (size_t i = 0; i < cs.size(); ++i) v[i] = effectFromX(x[i], *cs[i]);
  return v;
}

// Whether an eigenvalue of J^T J is a direction the measurements see, not round-off.
bool seenDirection(double lambda, double largest) { return lambda > 1e-12 * std::max(largest, 1e-300); }

// Levenberg-Marquardt on the effects' unit coordinates, kept within [0, 1], from `x`: the
// chi-square of every measurement of `on` but `leaveOut`. Returns the best point reached
// and its chi-square (infinity where the model refuses the start).
std::pair<std::vector<double>, double> polishRigEffects(const Session& s, const std::vector<const Candidate*>& cs,
                                                        std::vector<double> x, const std::vector<Stage>& on, const StageData& d,
                                                        const std::optional<Measurement>& leaveOut, const std::vector<Applied>& fixed) {
  const RigResiduals rr(s, cs, on, d, leaveOut, fixed);
  // The left-out measurement sits in the last row: dropped.
  auto fitted = [&](const Eigen::VectorXd& r) { return leaveOut ? r.head(r.size() - 1).eval() : r; };
  double chi2 = std::numeric_limits<double>::infinity();
  Eigen::VectorXd r;
  try {
    r = fitted(rr.at(x));
    chi2 = r.squaredNorm();
  } catch (const std::exception&) {
    return {x, chi2};
  }
  const Eigen::Index n = static_cast<Eigen::Index>(cs.size());
  double lambda = 1e-3;
  for (int it = 0; it < 100 && lambda < 1e12; ++it) {
    Eigen::MatrixXd J;
    try {
      const Eigen::MatrixXd all = rr.slopes(x);
      J = leaveOut ? all.topRows(all.rows() - 1).eval() : all;
    } catch (const std::exception&) {
      break;
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool accepted = false;
    while (!accepted && lambda < 1e12) {
      Eigen::MatrixXd A = JtJ;
      for (Eigen::Index i = 0; i < n; ++i) A(i, i) += lambda * std::max(JtJ(i, i), 1e-12);
      const Eigen::VectorXd step = -A.ldlt().solve(g);
      std::vector<double> trial = x;
      for (Eigen::Index i = 0; i < n; ++i) trial[static_cast<size_t>(i)] = std::clamp(x[static_cast<size_t>(i)] + step[i], 0.0, 1.0);
      Eigen::VectorXd rt;
      double c = std::numeric_limits<double>::infinity();
      try {
        rt = fitted(rr.at(trial));
        c = rt.squaredNorm();
      } catch (const std::exception&) {
      }
      if (c < chi2) {
        const double gain = chi2 - c;
        x = trial, r = std::move(rt), chi2 = c, lambda = std::max(lambda / 4.0, 1e-9), accepted = true;
        if (gain <= 1e-6 * std::max(chi2, 1.0)) return {x, chi2};  // far below a unit of chi-square
      } else {
        lambda *= 4.0;
      }
    }
  }
  return {x, chi2};
}

}  // namespace

double fitRigEffect(const Session& s, const Candidate& c, const std::vector<Stage>& on, const StageData& d,
                    std::optional<Measurement> leaveOut, const std::vector<Applied>& fixed) {
  auto cost = [&](double x) {
    std::vector<Applied> fx = fixed;
    fx.push_back({&c, effectFromX(x, c)});
    const RigSpec rig = rigWith(s, fx);
    double chi2 = 0.0;
    try {
      for (Stage st : on) {
        const StageResiduals res = residualsOf(st, rig, d);
        for (size_t i = 0; i < res.r.size(); ++i)
          if (!leaveOut || leaveOut->stage != st || leaveOut->index != i) chi2 += res.r[i] * res.r[i];
      }
    } catch (const std::exception&) {
      return std::numeric_limits<double>::infinity();
    }
    return chi2;
  };
  const double a = effectToX(c.min, c), b = effectToX(c.max, c);
  // A coarse scan first: the cost can have a plateau where the effect is nearly rigid.
  const int n = 24;
  std::vector<double> xs(n + 1), costs(n + 1);
  for (int i = 0; i <= n; ++i) xs[static_cast<size_t>(i)] = a + (b - a) * i / n, costs[static_cast<size_t>(i)] = cost(xs[static_cast<size_t>(i)]);
  // Then the scan's three lowest local minima are each refined, not only its lowest point:
  // the impact peaks are known to 1e-5, so the well around the right value can be narrower
  // than the scan's step, and the scan can miss its bottom by more than it misses that of a
  // broad wrong minimum (a translational support spring was fitted at 6.4 kN/m against a
  // truth of 200 kN/m that way).
  std::vector<int> minima;
  for (int i = 0; i <= n; ++i) {
    const double v = costs[static_cast<size_t>(i)];
    if (std::isfinite(v) && (i == 0 || v < costs[static_cast<size_t>(i - 1)]) && (i == n || v <= costs[static_cast<size_t>(i + 1)])) minima.push_back(i);
  }
  std::stable_sort(minima.begin(), minima.end(), [&](int p, int q) { return costs[static_cast<size_t>(p)] < costs[static_cast<size_t>(q)]; });
  if (minima.size() > 3) minima.resize(3);
  if (minima.empty()) minima.push_back(0);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double bestX = a, bestC = std::numeric_limits<double>::infinity();
  for (int i : minima) {
    double lo = xs[static_cast<size_t>(std::max(0, i - 1))], hi = xs[static_cast<size_t>(std::min(n, i + 1))];
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), c1 = cost(x1), c2 = cost(x2);
    for (int it = 0; it < 60; ++it) {
      if (c1 < c2) hi = x2, x2 = x1, c2 = c1, x1 = hi - g * (hi - lo), c1 = cost(x1);
      else lo = x1, x1 = x2, c1 = c2, x2 = lo + g * (hi - lo), c2 = cost(x2);
    }
    const double x = 0.5 * (lo + hi), v = std::min(c1, c2);
    if (v < bestC || !std::isfinite(bestC)) bestC = v, bestX = x;
  }
  return effectFromX(bestX, c);
}

std::vector<double> fitRigEffects(const Session& s, const std::vector<const Candidate*>& cs, const std::vector<Stage>& on,
                                  const StageData& d, std::optional<Measurement> leaveOut, const std::vector<Applied>& fixed,
                                  const std::vector<double>* near) {
  if (near && cs.size() >= 2) {  // a small change of a solved fit: the solution's own well
    return valuesFromUnit(cs, polishRigEffects(s, cs, unitCoordinates(cs, *near), on, d, leaveOut, fixed).first);
  }
  std::vector<double> v;
  // Round one adds the effects one by one, each fitted with those before it (a global 1-D
  // scan each); round two refits each with the others held. Levenberg-Marquardt then
  // finishes what this coordinate descent starts.
  for (int round = 0; round < 2; ++round) {
    bool moved = false;
    for (size_t i = 0; i < cs.size(); ++i) {
      std::vector<Applied> others = fixed;
      for (size_t j = 0; j < v.size(); ++j)
        if (j != i) others.push_back({cs[j], v[j]});
      const double x = fitRigEffect(s, *cs[i], on, d, leaveOut, others);
      if (i >= v.size()) v.push_back(x), moved = true;
      else moved |= std::abs(effectToX(x, *cs[i]) - effectToX(v[i], *cs[i])) > 1e-4, v[i] = x;
    }
    if (cs.size() < 2 || !moved) break;
  }
  if (cs.size() < 2) return v;
  // Two effects that move the same measurements (a hull joint and a sensor's mass both
  // lower the leg modes) leave a narrow valley that coordinate descent crawls along: on the
  // virtual lab's soft hull joint with heavy sensors it stopped at a joint of 220 N m/rad and
  // no sensor mass, chi-square 6.7e5 against 10.6 at the truth. Levenberg-Marquardt from
  // where it stopped, and from the corners of the middle of the unit box, follows the
  // valley; the lowest chi-square wins.
  std::vector<std::vector<double>> starts{unitCoordinates(cs, v)};
  for (unsigned corner = 0; corner < (1u << cs.size()); ++corner) {
    std::vector<double> x0(cs.size());
    for (size_t i = 0; i < cs.size(); ++i) x0[i] = (corner >> i) & 1u ? 0.75 : 0.25;
    starts.push_back(x0);
  }
  std::vector<double> bestX;
  double best = std::numeric_limits<double>::infinity();
  for (const std::vector<double>& x0 : starts) {
    const auto [x, chi2] = polishRigEffects(s, cs, x0, on, d, leaveOut, fixed);
    if (chi2 < best) best = chi2, bestX = x;
  }
  return bestX.empty() ? v : valuesFromUnit(cs, bestX);
}

double predictionInflation(const Session& s, const std::vector<const Candidate*>& cs, const std::vector<double>& values,
                           const std::vector<Stage>& on, const StageData& d, const Measurement& heldOut,
                           const std::vector<Applied>& fixed) {
  Eigen::MatrixXd slopes;
  try {
    slopes = RigResiduals(s, cs, on, d, heldOut, fixed).slopes(unitCoordinates(cs, values));
  } catch (const std::exception&) {
    return 1.0;  // a step the model refuses: leave the residual as it is
  }
  const Eigen::Index others = slopes.rows() - 1;
  const Eigen::MatrixXd J = slopes.topRows(others);
  const Eigen::VectorXd g = slopes.row(others).transpose();
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  // Directions the other measurements do not see (a pivot far below a tiny singular value)
  // leave the prediction free along them.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(JtJ);
  double v = 0.0;
  const double top = es.eigenvalues().maxCoeff();
  for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) {
    const double gk = g.dot(es.eigenvectors().col(k));
    if (gk == 0.0) continue;
    if (!seenDirection(es.eigenvalues()[k], top)) return std::numeric_limits<double>::infinity();
    v += gk * gk / es.eigenvalues()[k];
  }
  return std::sqrt(1.0 + v);
}

std::vector<double> rigEffectStdErrors(const Session& s, const std::vector<const Candidate*>& cs, const std::vector<double>& values,
                                       const std::vector<Stage>& on, const StageData& d, const std::vector<Applied>& fixed) {
  const size_t n = cs.size();
  const double undetermined = std::numeric_limits<double>::infinity();
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  try {
    const RigResiduals rr(s, cs, on, d, std::nullopt, fixed);
    const std::vector<double> x = unitCoordinates(cs, values);
    r = rr.at(x);
    J = rr.slopes(x);
  } catch (const std::exception&) {
    return std::vector<double>(n, undetermined);
  }
  const Eigen::Index m = r.size(), p = static_cast<Eigen::Index>(n);
  // The residuals are already divided by their measurements' errors: Cov = (J^T J)^-1,
  // widened by the reduced chi-square where the fit is worse than those errors (a misfit
  // the model cannot close also spreads the parameter).
  const double birge = m > p ? std::max(1.0, r.squaredNorm() / static_cast<double>(m - p)) : 1.0;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(J.transpose() * J);
  const double top = es.eigenvalues().maxCoeff();
  Eigen::VectorXd var = Eigen::VectorXd::Zero(p);
  for (Eigen::Index k = 0; k < p; ++k) {
    const double lambda = es.eigenvalues()[k];
    const bool seen = seenDirection(lambda, top) && m >= p;
    for (Eigen::Index i = 0; i < p; ++i) {
      const double vik = es.eigenvectors()(i, k);
      if (vik == 0.0) continue;
      var[i] = seen && std::isfinite(var[i]) ? var[i] + vik * vik / lambda : undetermined;
    }
  }
  std::vector<double> se(n);
  for (size_t i = 0; i < n; ++i) {
    const Candidate& c = *cs[i];
    // dv/dx of the unit coordinate: the log scale's v ln(max/min), the linear one's span.
    const double dvdx = c.logScale ? values[i] * std::log(c.max / c.min) : c.max - c.min;
    se[i] = std::sqrt(var[static_cast<Eigen::Index>(i)] * birge) * std::abs(dvdx);
  }
  return se;
}

std::vector<Measurement> informativeMeasurements(const Session& s, const Candidate& c, const std::vector<Stage>& on, const StageData& d) {
  std::vector<Measurement> out;
  for (Stage st : on) {
    StageResiduals a, b;
    try {
      a = residualsOf(st, rigWith(s, {{&c, effectFromX(0.3, c)}}), d);
      b = residualsOf(st, rigWith(s, {{&c, effectFromX(0.7, c)}}), d);
    } catch (const std::exception&) {
      // A value the model refuses (a mechanism): count every measurement of the stage.
      for (size_t i = 0; i < residualsOf(st, s.rig, d).r.size(); ++i) out.push_back({st, i});
      continue;
    }
    for (size_t i = 0; i < a.r.size(); ++i)
      if (std::abs(a.r[i] - b.r[i]) > 1e-9 * std::max(1.0, std::abs(a.r[i]))) out.push_back({st, i});
  }
  return out;
}

std::string measurementName(const Measurement& m, const RigSpec& rig, const StageData& d) {
  const std::string detail = residualsOf(m.stage, rig, d).details.at(m.index);
  return detail.substr(0, detail.find(':'));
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
    pairPeaksWithModes(d, s.rig);
  }
  return d;
}


}  // namespace spud::diag::detail
