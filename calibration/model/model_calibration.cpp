#include "calibration/model/model_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>

#include <Eigen/SVD>
#include <ceres/ceres.h>
#include <ceres/covariance.h>

#include "calibration/model/model_forward.h"

namespace spud::cal {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kJacobianStep = 1e-3;  // in ln p: truncation ~1e-6, rounding of the solves ~1e-5 relative

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

// One residual of the fit.
struct Target {
  bool sway = false;
  int mode = 0;  // 0-based model mode (frequencies)
  double measured = 0.0, u = 0.0;
  std::string quantity, unit, source;
};

// The model as a function of x = ln p.
class Forward {
 public:
  Forward(RigSpec base, std::vector<RigParameter> ps, ParameterContext c)
      : base_(std::move(base)), ps_(std::move(ps)), c_(c) {}

  int parameters() const { return static_cast<int>(ps_.size()); }
  RigSpec rigAt(const Eigen::VectorXd& x) const {
    std::vector<double> v(ps_.size());
    for (std::size_t k = 0; k < ps_.size(); ++k) v[k] = std::exp(x[static_cast<Eigen::Index>(k)]);
    return applyParameters(base_, ps_, v, c_);
  }

  // Model values of the targets.
  Eigen::VectorXd predict(const Eigen::VectorXd& x, const std::vector<Target>& t) const {
    const RigSpec r = rigAt(x);
    bool needModes = false;
    for (const Target& k : t) needModes |= !k.sway;
    Eigen::VectorXd f;
    if (needModes) f = naturalFrequenciesHz(r);
    double sway = kNaN;
    Eigen::VectorXd y(static_cast<Eigen::Index>(t.size()));
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i].sway) {
        if (std::isnan(sway)) sway = blockedSwayStiffness(r);
        y[static_cast<Eigen::Index>(i)] = sway;
      } else {
        if (t[i].mode >= f.size()) throw NumericalError("model calibration: the model has fewer modes than expected");
        y[static_cast<Eigen::Index>(i)] = f[t[i].mode];
      }
    }
    return y;
  }

  Eigen::VectorXd residuals(const Eigen::VectorXd& x, const std::vector<Target>& t) const {
    Eigen::VectorXd r = predict(x, t);
    for (std::size_t i = 0; i < t.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      r[k] = (r[k] - t[i].measured) / t[i].u;
    }
    return r;
  }

  // d r / d x by central differences; one-sided where one side cannot be evaluated (a
  // step into buckling or a singular model next to a usable point).
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& x, const std::vector<Target>& t) const {
    Eigen::MatrixXd J(static_cast<Eigen::Index>(t.size()), x.size());
    std::optional<Eigen::VectorXd> r0;
    for (Eigen::Index j = 0; j < x.size(); ++j) {
      Eigen::VectorXd xp = x, xm = x;
      xp[j] += kJacobianStep;
      xm[j] -= kJacobianStep;
      std::optional<Eigen::VectorXd> rp, rm;
      try {
        rp = residuals(xp, t);
      } catch (const Error&) {
      }
      try {
        rm = residuals(xm, t);
      } catch (const Error&) {
      }
      if (rp && rm) {
        J.col(j) = (*rp - *rm) / (2.0 * kJacobianStep);
        continue;
      }
      if (!rp && !rm) throw NumericalError("model calibration: the model cannot be evaluated next to the current parameters");
      if (!r0) r0 = residuals(x, t);
      J.col(j) = rp ? (*rp - *r0) / kJacobianStep : (*r0 - *rm) / kJacobianStep;
    }
    return J;
  }

  const std::vector<RigParameter>& parameterList() const { return ps_; }
  const RigSpec& base() const { return base_; }

 private:
  RigSpec base_;
  std::vector<RigParameter> ps_;
  ParameterContext c_;
};

class CalibrationCost : public ceres::CostFunction {
 public:
  CalibrationCost(const Forward& f, const std::vector<Target>& t) : f_(f), t_(t) {
    set_num_residuals(static_cast<int>(t.size()));
    mutable_parameter_block_sizes()->push_back(f.parameters());
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int p = f_.parameters(), n = static_cast<int>(t_.size());
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(parameters[0], p);
    try {
      Eigen::Map<Eigen::VectorXd>(residuals, n) = f_.residuals(x, t_);
      if (jacobians && jacobians[0])
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jacobians[0], n, p) =
            f_.jacobian(x, t_);
    } catch (const Error&) {
      return false;  // a step into a mechanism or beyond buckling: Ceres shrinks the step
    }
    return true;
  }

 private:
  const Forward& f_;
  const std::vector<Target>& t_;
};

std::vector<std::string> names(const std::vector<RigParameter>& ps) {
  std::vector<std::string> v;
  for (RigParameter p : ps) v.push_back(toString(p));
  return v;
}

std::string describeDirection(const Eigen::VectorXd& v, const std::vector<std::string>& n) {
  std::string s;
  for (Eigen::Index j = 0; j < v.size(); ++j) {
    if (std::abs(v[j]) < 0.05) continue;
    s += fmt(s.empty() ? "%.2f" : (v[j] < 0 ? " - %.2f" : " + %.2f"), s.empty() ? v[j] : std::abs(v[j]));
    s += " ln " + n[static_cast<std::size_t>(j)];
  }
  return s;
}

// Measurements the technician could add, and their sensitivity to a weak combination.
struct Candidate {
  std::string label;
  bool sway = false, blocked = true;
  int mode = -1;
};

std::vector<SuggestedMeasurement> suggest(const Forward& f, const Eigen::VectorXd& x, const Eigen::VectorXd& dir,
                                          const std::vector<Target>& measured) {
  std::vector<Candidate> cands;
  bool haveBlocked = false;
  std::vector<int> modes;
  for (const Target& t : measured) {
    if (t.sway) haveBlocked = true;
    else modes.push_back(t.mode);
  }
  const RigSpec r0 = f.rigAt(x);
  if (!haveBlocked) cands.push_back({"static sway stiffness with the supports blocked (leg sway test)", true, true, -1});
  bool springs = false;
  for (const LegSpec& l : r0.legs) springs |= (l.support.kr && *l.support.kr > 0) || (l.support.kx && *l.support.kx > 0);
  if (springs) cands.push_back({"static sway stiffness with the supports free (springs acting, not blocked)", true, false, -1});
  Eigen::VectorXd f0;
  try {
    f0 = naturalFrequenciesHz(r0);
  } catch (const Error&) {
  }
  for (int k = 0; k < std::min<int>(6, static_cast<int>(f0.size())); ++k)
    if (std::find(modes.begin(), modes.end(), k) == modes.end())
      cands.push_back({"natural frequency of mode " + std::to_string(k + 1) + fmt(" (%.4g Hz in the model)", f0[k]), false,
                       true, k});

  auto value = [&](const RigSpec& r, const Candidate& c) {
    if (c.sway) return c.blocked ? blockedSwayStiffness(r) : swayStiffness(r);
    return naturalFrequenciesHz(r)[c.mode];
  };
  std::vector<SuggestedMeasurement> out;
  const double h = kJacobianStep;
  const RigSpec rp = f.rigAt(x + h * dir), rm = f.rigAt(x - h * dir);
  for (const Candidate& c : cands) {
    try {
      const double g = (std::log(value(rp, c)) - std::log(value(rm, c))) / (2.0 * h);
      if (std::isfinite(g)) out.push_back({c.label, std::abs(g)});
    } catch (const Error&) {
    }
  }
  std::sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.sensitivity > b.sensitivity; });
  const double best = out.empty() ? 0.0 : out.front().sensitivity;
  std::erase_if(out, [&](const SuggestedMeasurement& s) { return s.sensitivity < std::max(1e-4, 0.1 * best); });
  if (out.size() > 3) out.resize(3);
  return out;
}

Identifiability analyse(const Forward& f, const Eigen::VectorXd& x, const std::vector<Target>& t,
                        const Eigen::MatrixXd& A, const ModelCalibrationOptions& o) {
  Identifiability id;
  const int p = static_cast<int>(A.cols()), n = static_cast<int>(A.rows());
  id.parameters = names(f.parameterList());
  id.measurements = n;
  id.sensitivity = A;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  Eigen::VectorXd s = Eigen::VectorXd::Zero(p);
  s.head(svd.singularValues().size()) = svd.singularValues();
  const Eigen::MatrixXd& V = svd.matrixV();
  id.singularValues = s;
  const double smax = s.size() ? s[0] : 0.0;
  const double cut = o.rcond * smax;
  id.rank = 0;
  for (Eigen::Index k = 0; k < p; ++k) id.rank += (s[k] > cut && s[k] > 0.0) ? 1 : 0;
  id.conditionNumber = id.rank == p ? smax / s[p - 1] : kInf;

  // Covariance of ln p: V diag(1/s^2) V^T, infinite along null directions.
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(p, p);
  id.relativeStdError = Eigen::VectorXd::Zero(p);
  std::vector<bool> infinite(static_cast<std::size_t>(p), false);
  for (Eigen::Index k = 0; k < p; ++k) {
    if (s[k] > cut && s[k] > 0.0) {
      C += V.col(k) * V.col(k).transpose() / (s[k] * s[k]);
    } else {
      for (Eigen::Index j = 0; j < p; ++j)
        if (std::abs(V(j, k)) > 1e-6) infinite[static_cast<std::size_t>(j)] = true;
    }
  }
  id.correlation = Eigen::MatrixXd::Constant(p, p, kNaN);
  for (Eigen::Index j = 0; j < p; ++j)
    id.relativeStdError[j] = infinite[static_cast<std::size_t>(j)] ? kInf : std::sqrt(C(j, j));
  for (Eigen::Index a = 0; a < p; ++a)
    for (Eigen::Index b = 0; b < p; ++b)
      if (!infinite[static_cast<std::size_t>(a)] && !infinite[static_cast<std::size_t>(b)] && C(a, a) > 0 && C(b, b) > 0)
        id.correlation(a, b) = C(a, b) / std::sqrt(C(a, a) * C(b, b));
  id.determined.resize(static_cast<std::size_t>(p));
  for (Eigen::Index j = 0; j < p; ++j)
    id.determined[static_cast<std::size_t>(j)] = id.relativeStdError[j] <= o.maxRelativeStdError;

  // Messages.
  if (n < p)
    id.messages.push_back(std::to_string(p) + " parameters cannot be determined from " + std::to_string(n) +
                          " measurement" + (n == 1 ? "" : "s") + ": at least one combination of them is invisible");
  const double colMax = A.colwise().norm().maxCoeff();
  for (Eigen::Index j = 0; j < p; ++j) {
    const std::string& nm = id.parameters[static_cast<std::size_t>(j)];
    if (A.col(j).norm() <= std::max(o.rcond * colMax, 1e-300)) {
      id.messages.push_back("no measurement is sensitive to " + nm + " (its column of the sensitivity matrix is zero)");
    } else if (!id.determined[static_cast<std::size_t>(j)]) {
      std::string m = nm + (std::isinf(id.relativeStdError[j])
                                ? std::string(" is not determined: it trades off exactly against other parameters")
                                : fmt(" is determined only to +-%.0f%% (relative standard error; the limit is %.0f%%)",
                                      100.0 * id.relativeStdError[j], 100.0 * o.maxRelativeStdError));
      for (Eigen::Index b = 0; b < p; ++b)
        if (b != j && std::abs(id.correlation(j, b)) > 0.9)
          m += "; correlation with " + id.parameters[static_cast<std::size_t>(b)] + fmt(" %.3f", id.correlation(j, b));
      id.messages.push_back(m);
    }
  }
  // Weak directions and what would separate them.
  if (!id.identifiable()) {
    for (Eigen::Index k = p - 1; k >= 0; --k) {
      const bool null = !(s[k] > cut && s[k] > 0.0);
      if (!null && 1.0 / s[k] <= o.maxRelativeStdError) break;
      WeakDirection w;
      w.singularValue = s[k];
      const Eigen::VectorXd v = V.col(k);
      w.direction.assign(v.data(), v.data() + v.size());
      w.description = describeDirection(v, id.parameters);
      w.suggestions = suggest(f, x, v, t);
      std::string m = null ? "the data do not see the combination " + w.description + " (zero singular value)"
                           : "the data barely see the combination " + w.description +
                                 fmt(" (singular value %.3g: +-%.0f%% along it)", s[k], 100.0 / s[k]);
      if (w.suggestions.empty()) {
        m += "; no further static or modal measurement of this rig is sensitive to it: fix one of these parameters at "
             "its nominal value";
      } else {
        m += "; a measurement that would separate them: ";
        for (std::size_t i = 0; i < w.suggestions.size(); ++i) {
          const auto& g = w.suggestions[i];
          m += (i ? "; or " : "") + g.measurement +
               fmt(" (d ln y = %.3g per unit of the combination: measured to %.2g%% it gives +-", g.sensitivity,
                   100.0 * g.sensitivity * o.maxRelativeStdError) +
               fmt("%.0f%%)", 100.0 * o.maxRelativeStdError);
        }
      }
      id.messages.push_back(m);
      id.weak.push_back(std::move(w));
    }
  }
  return id;
}

std::string joinMessages(const std::string& head, const Identifiability& id) {
  std::string m = head;
  for (const auto& s : id.messages) m += "\n  - " + s;
  return m;
}

// Regularized upper incomplete gamma Q(a, x) (series / continued fraction).
double gammaQ(double a, double x) {
  if (x <= 0.0) return 1.0;
  const double lg = std::lgamma(a);
  if (x < a + 1.0) {
    double ap = a, sum = 1.0 / a, del = sum;
    for (int n = 0; n < 1000; ++n) {
      ap += 1.0;
      del *= x / ap;
      sum += del;
      if (std::abs(del) < std::abs(sum) * 1e-15) break;
    }
    return 1.0 - sum * std::exp(-x + a * std::log(x) - lg);
  }
  const double fpmin = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / fpmin, d = 1.0 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < fpmin) d = fpmin;
    c = b + an / c;
    if (std::abs(c) < fpmin) c = fpmin;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-15) break;
  }
  return std::exp(-x + a * std::log(x) - lg) * h;
}

struct Prepared {
  Eigen::VectorXd x0;
  std::vector<Target> targets;
  std::vector<std::string> warnings;
};

Prepared prepare(const RigSpec& rig, const CalibrationMeasurements& m, const ModelCalibrationOptions& o,
                 const Forward& f) {
  std::string err;
  if (!o.IsValid(&err)) throw InputError("options", err);
  validateRig(rig);
  Prepared pr;
  const int p = static_cast<int>(o.parameters.size());
  pr.x0.resize(p);
  for (int k = 0; k < p; ++k) {
    const double v = o.initial.empty() ? parameterValue(rig, o.parameters[static_cast<std::size_t>(k)], o.context)
                                       : o.initial[static_cast<std::size_t>(k)];
    if (!(v > 0.0) || !std::isfinite(v))
      throw InputError(std::string("initial ") + toString(o.parameters[static_cast<std::size_t>(k)]),
                       "the starting value must be a positive number");
    pr.x0[k] = std::log(v);
  }
  if (m.count() == 0) throw InputError("measurements", "no measurement to calibrate against (give a sway stiffness or a frequency)");
  auto total = [&](double value, double se) { return std::hypot(se, o.modelRelativeError * value); };
  if (m.sway) {
    const auto& s = *m.sway;
    const std::string where = s.source.empty() ? "sway" : s.source;
    if (!(s.stiffness > 0.0) || !std::isfinite(s.stiffness)) throw InputError(where, "the sway stiffness must be a positive number (N/m)");
    if (!(s.stdError > 0.0) || !std::isfinite(s.stdError))
      throw InputError(where, "the sway stiffness needs a positive standard uncertainty (N/m) to weigh it");
    pr.targets.push_back({true, 0, s.stiffness, total(s.stiffness, s.stdError),
                          "static sway stiffness (supports blocked)", "N/m", s.source});
  }
  Eigen::VectorXd f0;
  if (!m.frequencies.empty()) f0 = naturalFrequenciesHz(f.rigAt(pr.x0));
  std::vector<int> used;
  for (std::size_t i = 0; i < m.frequencies.size(); ++i) {
    const auto& q = m.frequencies[i];
    const std::string where = q.source.empty() ? "frequency " + std::to_string(i + 1) : q.source;
    if (!(q.frequency > 0.0) || !std::isfinite(q.frequency)) throw InputError(where, "a natural frequency must be a positive number (Hz)");
    if (!(q.stdError > 0.0) || !std::isfinite(q.stdError))
      throw InputError(where, "the frequency needs a positive standard uncertainty (Hz) to weigh it");
    int mode = q.mode - 1;
    if (q.mode > 0) {
      if (mode >= f0.size()) throw InputError(where, "mode " + std::to_string(q.mode) + " is beyond the model's " + std::to_string(f0.size()) + " modes");
    } else if (q.mode < 0) {
      throw InputError(where, "the mode number must be 1 or more");
    } else {
      Eigen::Index best = 0;
      (f0.array() - q.frequency).abs().minCoeff(&best);
      mode = static_cast<int>(best);
    }
    const double mismatch = std::abs(f0[mode] - q.frequency) / q.frequency;
    std::string problem;
    if (q.mode == 0 && mismatch > o.matchTolerance)
      problem = fmt("%.4g Hz matches no model mode within ", q.frequency) + fmt("%.0f%% (nearest: ", 100 * o.matchTolerance) +
                "mode " + std::to_string(mode + 1) + fmt(" at %.4g Hz)", f0[mode]);
    else if (std::find(used.begin(), used.end(), mode) != used.end())
      problem = "mode " + std::to_string(mode + 1) + " is matched by two measured frequencies";
    if (!problem.empty()) {
      if (!q.optional) throw InputError(where, problem + "; give its mode number");
      pr.warnings.push_back(where + ": left out: " + problem);
      continue;
    }
    if (mismatch > o.matchTolerance)
      pr.warnings.push_back(where + fmt(": the model's mode differs from the measured frequency by %.0f%% at the start", 100 * mismatch));
    used.push_back(mode);
    pr.targets.push_back({false, mode, q.frequency, total(q.frequency, q.stdError),
                          "natural frequency of mode " + std::to_string(mode + 1), "Hz", q.source});
  }
  if (pr.targets.empty()) throw InputError("measurements", "no measurement is left to calibrate against");
  return pr;
}

}  // namespace

bool ModelCalibrationOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (parameters.empty()) return fail("parameters: no parameter to calibrate");
  if (!initial.empty() && initial.size() != parameters.size())
    return fail("initial: one starting value per parameter (" + std::to_string(parameters.size()) + ")");
  if (!(modelRelativeError >= 0.0 && modelRelativeError < 1.0)) return fail("model_relative_error: must be in [0, 1)");
  if (!(maxRelativeStdError > 0.0)) return fail("max_relative_std_error: must be positive");
  if (!(rcond > 0.0 && rcond < 1.0)) return fail("rcond: must be in (0, 1)");
  if (!(matchTolerance > 0.0)) return fail("match_tolerance: must be positive");
  if (maxIterations < 1) return fail("max_iterations: must be at least 1");
  return true;
}

bool Identifiability::identifiable() const {
  if (measurements < static_cast<int>(parameters.size())) return false;
  if (rank < static_cast<int>(parameters.size())) return false;
  return std::all_of(determined.begin(), determined.end(), [](bool b) { return b; });
}

double chiSquareSurvival(double x, double k) {
  if (!(k > 0.0)) throw NumericalError("chi-square survival: the degrees of freedom must be positive");
  return gammaQ(0.5 * k, 0.5 * x);
}

Identifiability analyseIdentifiability(const RigSpec& rig, const CalibrationMeasurements& m,
                                       const ModelCalibrationOptions& o) {
  const Forward f(rig, o.parameters, o.context);
  const Prepared pr = prepare(rig, m, o, f);
  return analyse(f, pr.x0, pr.targets, f.jacobian(pr.x0, pr.targets), o);
}

ModelCalibration calibrateModel(const RigSpec& rig, const CalibrationMeasurements& m, const ModelCalibrationOptions& o) {
  const Forward f(rig, o.parameters, o.context);
  Prepared pr = prepare(rig, m, o, f);
  const int p = static_cast<int>(o.parameters.size()), n = static_cast<int>(pr.targets.size());

  ModelCalibration c;
  c.initialRig = rig;
  c.warnings = pr.warnings;
  c.before = analyse(f, pr.x0, pr.targets, f.jacobian(pr.x0, pr.targets), o);
  if (!c.before.identifiable())
    throw UnidentifiableError(joinMessages("the measurements do not determine the parameters asked for; nothing was "
                                           "calibrated:",
                                           c.before),
                              c.before);

  std::vector<double> x(pr.x0.data(), pr.x0.data() + p);
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  // ln p stays within a factor 1e4 of the start: a joint 1e4 times its 6 EI / L start is
  // rigid for every purpose, and the matrices stay well conditioned.
  const double span = std::log(1e4);
  auto addTo = [&](ceres::Problem& pb) {
    pb.AddResidualBlock(new CalibrationCost(f, pr.targets), nullptr, x.data());
    for (int k = 0; k < p; ++k) {
      pb.SetParameterLowerBound(x.data(), k, pr.x0[k] - span);
      pb.SetParameterUpperBound(x.data(), k, pr.x0[k] + span);
    }
  };
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.maxIterations;
  // Residuals are in units of their uncertainties: a change of 1e-10 in the cost or 1e-8
  // in ln p is far below anything the data resolve.
  so.function_tolerance = 1e-10;
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-8;
  so.logging_type = ceres::SILENT;
  // Measured peaks are paired with model modes at the start, and a start far from the
  // truth can pair a peak with the wrong mode and still fit it (seen on the demo campaign:
  // a leg-hull joint started at 6EI/L paired 254.8 Hz with mode 3 and settled at half the
  // true stiffness, 35-530 sigma off). So the fit runs from the start and from one and two
  // decades either side when the first fit does not match the data; each run pairs at its
  // own start, fits, pairs again at the fitted values and refits until the pairing holds;
  // the run that keeps the most measurements with the lowest cost wins.
  auto run = [&](const Eigen::VectorXd& start, std::vector<double>& xv, std::vector<Target>& targets) {
    double cost = kInf;
    ModelCalibrationOptions at = o;
    at.initial.assign(start.data(), start.data() + p);
    for (double& v : at.initial) v = std::exp(v);
    try {
      targets = prepare(rig, m, at, f).targets;
    } catch (const InputError&) {
      return cost;
    }
    xv.assign(start.data(), start.data() + p);
    for (int pass = 0; pass < 5; ++pass) {
      ceres::Problem trial(po);
      trial.AddResidualBlock(new CalibrationCost(f, targets), nullptr, xv.data());
      for (int k = 0; k < p; ++k) {
        trial.SetParameterLowerBound(xv.data(), k, pr.x0[k] - span);
        trial.SetParameterUpperBound(xv.data(), k, pr.x0[k] + span);
      }
      ceres::Solver::Summary ts;
      ceres::Solve(so, &trial, &ts);
      if (!ts.IsSolutionUsable()) return kInf;
      cost = ts.final_cost;
      for (int k = 0; k < p; ++k) at.initial[static_cast<std::size_t>(k)] = std::exp(xv[static_cast<std::size_t>(k)]);
      std::vector<Target> again;
      try {
        again = prepare(rig, m, at, f).targets;
      } catch (const InputError&) {
        break;
      }
      bool same = again.size() == targets.size();
      for (std::size_t i = 0; same && i < again.size(); ++i) same = again[i].sway == targets[i].sway && again[i].mode == targets[i].mode;
      if (same) break;
      targets = std::move(again);
    }
    return cost;
  };
  {
    std::vector<Eigen::VectorXd> starts{pr.x0};
    for (double dec : {-1.0, 1.0, -2.0, 2.0}) starts.push_back(pr.x0 + Eigen::VectorXd::Constant(p, dec * std::log(10.0)));
    double bestCost = kInf;
    std::size_t bestCount = 0;
    for (const Eigen::VectorXd& st : starts) {
      // The other starts are only needed when the fit from the given start does not
      // match the data (chi-square p below 1e-3).
      // (With as many measurements as parameters every pairing fits exactly: nothing to judge.)
      const int dof = static_cast<int>(bestCount) - p;
      if (&st != &starts.front() && std::isfinite(bestCost) &&
          (dof <= 0 || chiSquareSurvival(2.0 * bestCost, static_cast<double>(dof)) >= 1e-3))
        break;
      std::vector<double> xv;
      std::vector<Target> tg;
      const double cost = run(st, xv, tg);
      if (!std::isfinite(cost)) continue;
      if (tg.size() > bestCount || (tg.size() == bestCount && cost < bestCost)) {
        bestCost = cost;
        bestCount = tg.size();
        x = xv;
        if (!(tg.size() == pr.targets.size() && std::equal(tg.begin(), tg.end(), pr.targets.begin(), [](const Target& a, const Target& b) {
              return a.sway == b.sway && a.mode == b.mode;
            })))
          c.warnings.push_back("the measured frequencies were paired with the model's modes anew at the fitted values "
                               "(the start's pairing did not hold)");
        pr.targets = std::move(tg);
      }
    }
  }
  ceres::Problem problem(po);
  addTo(problem);
  ceres::Solver::Summary ss;
  ceres::Solve(so, &problem, &ss);
  if (!ss.IsSolutionUsable()) throw NumericalError("model calibration: the fit failed: " + ss.message);
  c.ceresReport = ss.BriefReport();
  c.iterations = static_cast<int>(ss.iterations.size());
  if (ss.termination_type == ceres::NO_CONVERGENCE)
    c.warnings.push_back("the fit stopped after " + std::to_string(o.maxIterations) + " iterations without converging");

  const Eigen::VectorXd xs = Eigen::Map<const Eigen::VectorXd>(x.data(), p);
  for (int k = 0; k < p; ++k)
    if (std::abs(xs[k] - pr.x0[k]) > 0.999 * span)
      c.warnings.push_back(std::string(toString(o.parameters[static_cast<std::size_t>(k)])) +
                           " ran to its bound (a factor 1e4 from the start): the data push it to a limit");
  c.after = analyse(f, xs, pr.targets, f.jacobian(xs, pr.targets), o);
  if (!c.after.identifiable())
    throw UnidentifiableError(joinMessages("at the fitted values the measurements do not determine the parameters "
                                           "(e.g. a joint driven to rigid); nothing was calibrated:",
                                           c.after),
                              c.after);

  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> blocks{{x.data(), x.data()}};
  if (!cov.Compute(blocks, &problem))
    throw NumericalError("model calibration: the parameter covariance cannot be computed (rank deficient)");
  c.covariance.resize(p, p);
  cov.GetCovarianceBlock(x.data(), x.data(), c.covariance.data());  // row-major p x p, symmetric
  c.correlation.resize(p, p);
  for (int a = 0; a < p; ++a)
    for (int b = 0; b < p; ++b)
      c.correlation(a, b) = c.covariance(a, b) / std::sqrt(c.covariance(a, a) * c.covariance(b, b));

  std::vector<double> values(static_cast<std::size_t>(p));
  for (int k = 0; k < p; ++k) {
    ParameterEstimate e;
    e.name = toString(o.parameters[static_cast<std::size_t>(k)]);
    e.unit = unitOf(o.parameters[static_cast<std::size_t>(k)]);
    e.initial = std::exp(pr.x0[k]);
    e.value = std::exp(xs[k]);
    e.relativeStdError = std::sqrt(c.covariance(k, k));
    e.stdError = e.value * e.relativeStdError;
    e.lower95 = std::exp(xs[k] - 1.959964 * e.relativeStdError);
    e.upper95 = std::exp(xs[k] + 1.959964 * e.relativeStdError);
    values[static_cast<std::size_t>(k)] = e.value;
    c.parameters.push_back(e);
  }
  c.calibratedRig = applyParameters(rig, o.parameters, values, o.context);

  const Eigen::VectorXd y0 = f.predict(pr.x0, pr.targets), y1 = f.predict(xs, pr.targets);
  for (int i = 0; i < n; ++i) {
    const Target& t = pr.targets[static_cast<std::size_t>(i)];
    ResidualRow r{t.quantity, t.unit, t.source, t.sway ? 0 : t.mode + 1, t.measured, t.u, y0[i], y1[i]};
    c.chi2Before += r.normalizedBefore() * r.normalizedBefore();
    c.chi2After += r.normalizedAfter() * r.normalizedAfter();
    c.residuals.push_back(r);
  }
  c.dof = n - p;
  if (c.dof > 0) {
    c.pValue = chiSquareSurvival(c.chi2After, c.dof);
    if (c.pValue < 0.01)
      c.warnings.push_back(fmt("the calibrated model does not match the measurements within their uncertainties "
                               "(chi-square %.3g on ",
                               c.chi2After) +
                           std::to_string(c.dof) + fmt(" degrees of freedom, p = %.2g): the standard errors assume it does; "
                                                       "look for a model error or understated uncertainties",
                                                       c.pValue));
  }
  return c;
}

}  // namespace spud::cal
