#include "core/identification/identify.h"

#include <algorithm>

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/util/error.h"

namespace spud::ident {
namespace {

double& slot(SubstructureParameters& p, const std::string& name) {
  if (name == "support_kr") return p.supportKr;
  if (name == "alpha") return p.alpha;
  if (name == "beta") return p.beta;
  throw InputError("identification.unknowns", "unknown '" + name + "' is not supported (support_kr, alpha, beta)");
}

SubstructureParameters fromGenes(const double* u, const SubstructureParameters& start, const std::vector<Unknown>& unk) {
  SubstructureParameters p = start;
  for (size_t i = 0; i < unk.size(); ++i) slot(p, unk[i].name) = unk[i].min + u[i] * (unk[i].max - unk[i].min);
  return p;
}

// A domain's objective over the records fitted together: one pooled frequency-domain
// objective, or each record's time-domain objective, their residuals one after the other.
// The *AtGenes forms take the GA's genes (fromGenes over `unk`, the rest from `start`).
struct Objectives {
  std::vector<std::unique_ptr<TimeDomainObjective>> time;
  std::unique_ptr<FrequencyDomainObjective> frequency;
  double c = 0.0;  // eq. 3.5's constant
  const SubstructureParameters& start;
  const std::vector<Unknown>& unk;

  Objectives(const ReducedSubstructure& model, const std::vector<const SubstructureRecord*>& records, const IdentifyOptions& opt,
             const SubstructureParameters& start, const std::vector<Unknown>& unk)
      : c(opt.objective.c), start(start), unk(unk) {
    if (opt.domain == Domain::Frequency) {
      frequency = std::make_unique<FrequencyDomainObjective>(model, records, opt.objective);
      return;
    }
    for (const SubstructureRecord* r : records) time.push_back(std::make_unique<TimeDomainObjective>(model, *r, opt.objective));
  }
  Eigen::VectorXd residuals(const SubstructureParameters& p) const {
    if (frequency) return frequency->residuals(p);
    if (time.size() == 1) return time.front()->residuals(p);
    std::vector<Eigen::VectorXd> parts;
    Eigen::Index total = 0;
    for (const auto& t : time) total += parts.emplace_back(t->residuals(p)).size();
    Eigen::VectorXd all(total);
    Eigen::Index at = 0;
    for (const Eigen::VectorXd& r : parts) all.segment(at, r.size()) = r, at += r.size();
    return all;
  }
  double fitness(const SubstructureParameters& p) const {
    if (frequency) return frequency->fitness(p);
    if (time.size() == 1) return time.front()->fitness(p);
    return 1.0 / (c + residuals(p).squaredNorm());
  }
  Eigen::VectorXd residualsAtGenes(const Eigen::Ref<const Eigen::VectorXd>& g) const { return residuals(fromGenes(g.data(), start, unk)); }
  double fitnessAtGenes(const Eigen::VectorXd& g) const { return fitness(fromGenes(g.data(), start, unk)); }
};

// d r / d u by differences of `h` in gene units that stay inside [0, 1]: central inside,
// one-sided within h of a bound. The model refuses a negative damping, so a difference
// that steps past alpha = 0 or beta = 0 cannot be evaluated. Ceres's own numeric
// differentiation steps at least sqrt(eps) and ignores the bounds: at every optimum with
// alpha that close to 0 the refinement failed ("Residual and Jacobian evaluation failed").
template <class Residuals>
Eigen::MatrixXd boundedJacobian(const Residuals& residuals, const Eigen::VectorXd& u, Eigen::Index rows, double h) {
  Eigen::MatrixXd J(rows, u.size());
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    Eigen::VectorXd up = u, dn = u;
    up[i] = std::min(1.0, u[i] + h);
    dn[i] = std::max(0.0, u[i] - h);
    J.col(i) = (residuals(up) - residuals(dn)) / (up[i] - dn[i]);
  }
  return J;
}

// The residuals behind the fitness as a Ceres cost over the genes, with boundedJacobian.
class BoundedResidualCost : public ceres::CostFunction {
 public:
  BoundedResidualCost(const Objectives& objectives, int residualCount) : objectives_(objectives) {
    mutable_parameter_block_sizes()->push_back(static_cast<int>(objectives.unk.size()));
    set_num_residuals(residualCount);
  }
  bool Evaluate(double const* const* params, double* residuals, double** jacobians) const override {
    const Eigen::Index d = static_cast<Eigen::Index>(objectives_.unk.size()), m = num_residuals();
    const Eigen::Map<const Eigen::VectorXd> u(params[0], d);
    auto at = [&](const Eigen::VectorXd& g) { return objectives_.residualsAtGenes(g); };
    try {
      Eigen::Map<Eigen::VectorXd>(residuals, m) = objectives_.residualsAtGenes(u);
      if (jacobians && jacobians[0])
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jacobians[0], m, d) =
            boundedJacobian(at, u, m, kPolishStep);
      return true;
    } catch (const NumericalError&) {
      return false;  // Ceres steps back from a non-physical point
    }
  }

 private:
  static constexpr double kPolishStep = 1e-6;  // gene units: 1e-6 of each unknown's search range
  const Objectives& objectives_;
};

// "support_kr = 550 N m/rad, alpha = 0.5 1/s, beta = 2e-06 s": the values a message names.
std::string describe(const SubstructureParameters& p, const std::vector<Unknown>& unk) {
  std::string out;
  for (const Unknown& u : unk) {
    if (!out.empty()) out += ", ";
    char v[32];
    std::snprintf(v, sizeof v, "%.6g", parameterValue(p, u.name));
    out += u.name;
    out += " = ";
    out += v;
    out += " ";
    out += unknownUnit(u.name);
  }
  return out;
}

}  // namespace

SubstructureParameters parametersFromGenes(const Eigen::VectorXd& genes, const SubstructureParameters& start,
                                           const std::vector<Unknown>& unknowns) {
  return fromGenes(genes.data(), start, unknowns);
}

double parameterValue(const SubstructureParameters& p, const std::string& name) {
  SubstructureParameters q = p;
  return slot(q, name);
}

const char* unknownUnit(const std::string& name) {
  if (name == "support_kr") return "N m/rad";
  if (name == "alpha") return "1/s";
  if (name == "beta") return "s";
  return "";
}

void validateUnknowns(const std::vector<Unknown>& unknowns) {
  if (unknowns.empty()) throw InputError("identification.unknowns", "nothing to identify");
  SubstructureParameters probe;
  for (const Unknown& u : unknowns) {
    slot(probe, u.name);
    if (!(u.min < u.max)) throw InputError("identification.unknowns." + u.name, "min must be below max");
    if (u.min < 0.0) throw InputError("identification.unknowns." + u.name, "bounds must not be negative");
    if (u.name == "support_kr" && !(u.min > 0.0)) throw InputError("identification.unknowns.support_kr", "min must be positive");
  }
}

RecordIdentification identifyRecord(const ReducedSubstructure& model, const SubstructureRecord& rec,
                                    const SubstructureParameters& start, const std::vector<Unknown>& unk,
                                    const IdentifyOptions& opt, const ProgressFn& progress) {
  return identifyRecords(model, {&rec}, start, unk, opt, progress);
}

std::string jointLabel(const std::vector<std::string>& labels) {
  std::string out;
  for (const std::string& l : labels) {
    if (!out.empty()) out += "+";
    out += l;
  }
  return out;
}

RecordIdentification identifyRecords(const ReducedSubstructure& model, const std::vector<const SubstructureRecord*>& records,
                                     const SubstructureParameters& start, const std::vector<Unknown>& unk,
                                     const IdentifyOptions& opt, const ProgressFn& progress) {
  validateUnknowns(unk);
  if (records.empty()) throw InputError("identification", "no record to identify");
  std::vector<std::string> labels;
  for (const SubstructureRecord* r : records) labels.push_back(r->label);
  const std::string label = jointLabel(labels);
  const Objectives objectives(model, records, opt, start, unk);
  const Eigen::Index d = static_cast<Eigen::Index>(unk.size());
  const FitnessFn fitness = [&](const Eigen::VectorXd& u) { return objectives.fitnessAtGenes(u); };
  Limits unit{Eigen::VectorXd::Zero(d), Eigen::VectorXd::Ones(d)};
  // Earlier results as genes; the GA clips them into each run's limits.
  std::vector<Eigen::VectorXd> seeds;
  for (const SubstructureParameters& p : opt.startFrom) {
    Eigen::VectorXd g(d);
    for (Eigen::Index i = 0; i < d; ++i) {
      const Unknown& k = unk[static_cast<size_t>(i)];
      g[i] = (parameterValue(p, k.name) - k.min) / (k.max - k.min);
    }
    seeds.push_back(g);
  }
  const GaResult ga = globalSearch(opt.optimizer, fitness, unit, opt.ga, progress, seeds);
  RecordIdentification out;
  out.label = label;
  out.evaluations = ga.evaluations;
  out.cancelled = ga.cancelled;
  Eigen::VectorXd u = ga.best;
  out.fitness = ga.bestFitness;
  // The search scores a parameter set the model cannot evaluate as unfit (fitness 0) and
  // goes on; if nothing could be evaluated, the "best" is meaningless. Say why instead.
  if (!ga.cancelled && !(ga.bestFitness > 0.0)) {
    const SubstructureParameters p = fromGenes(u.data(), start, unk);
    std::string reason = "its fitness is " + std::to_string(ga.bestFitness);
    try {
      fitness(u);
    } catch (const NumericalError& e) {
      reason = e.what();
    }
    throw NumericalError(label + ": no parameter set inside the search limits could be evaluated after " +
                         std::to_string(ga.evaluations) + " tries; at the last best, " + describe(p, unk) + ": " + reason);
  }

  // Local refinement and standard errors.
  if (opt.polish && !ga.cancelled) {
    const Eigen::Index m = objectives.residualsAtGenes(u).size();
    auto* cost = new BoundedResidualCost(objectives, static_cast<int>(m));
    ceres::Problem problem;
    problem.AddResidualBlock(cost, nullptr, u.data());
    for (int i = 0; i < d; ++i) {
      problem.SetParameterLowerBound(u.data(), i, 0.0);
      problem.SetParameterUpperBound(u.data(), i, 1.0);
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = opt.polishIterations;
    so.logging_type = ceres::SILENT;
    ceres::Solver::Summary sum;
    ceres::Solve(so, &problem, &sum);
    out.polished = sum.IsSolutionUsable() && sum.termination_type == ceres::CONVERGENCE;
    out.polishMessage = sum.message;
    double f1 = 0.0;
    try {
      f1 = fitness(u);
    } catch (const NumericalError&) {
      f1 = 0.0;
    }
    if (!out.polished)
      out.warnings.push_back(label + ": the local refinement did not converge (" + sum.message + ", " +
                             std::to_string(sum.iterations.size()) + " iterations); the global search's best is kept, " +
                             describe(fromGenes(ga.best.data(), start, unk), unk));
    if (!out.polished || !(f1 >= out.fitness)) {
      u = ga.best;  // keep the GA's best if the polish did not improve the fitness
    } else {
      out.fitness = f1;
    }
  }
  out.parameters = fromGenes(u.data(), start, unk);

  // Standard errors from the Jacobian at the optimum: cov = s^2 (J^T J)^-1. The residuals
  // are band-limited, hence correlated; with m of them and n_eff independent (time domain:
  // samples x band / Nyquist), noise of variance sigma^2 per residual has the PSD sigma^2
  // m / n_eff on the band, so cov = sigma^2 (m / n_eff) (J^T J)^-1 for J in the band, and
  // E[RSS] = sigma^2 (m - d m / n_eff): s^2 = RSS / (n_eff - d).
  // Frequency domain: the residuals are eq. 4.1's |.| terms of smoothed spectral estimates,
  // not a band-limited noise, and that count does not describe them. It keeps an extra
  // m / n_eff: on the demo's ten records the standard errors' RMS is then 14.3 N m/rad
  // against a scatter of 8.9 (without it they would be 4 times smaller, below the scatter).
  // (The time domain had the factor too until 2026-12-22: its standard errors then read 1.8
  // times the scatter of the rig's records, docs/studies/prototype-numerical-study.md.)
  const Eigen::VectorXd r0 = objectives.residuals(out.parameters);
  if (!r0.allFinite())
    throw NumericalError(label + ": the residuals at the identified parameters are not finite (" + describe(out.parameters, unk) + ")");
  const Eigen::MatrixXd J =
      boundedJacobian([&](const Eigen::VectorXd& g) { return objectives.residualsAtGenes(g); }, u, r0.size(), 1e-4);
  const double band = opt.objective.bandHighHz - opt.objective.bandLowHz;
  const double independent = objectives.frequency ? static_cast<double>(r0.size()) / std::max(1, 2 * opt.objective.parzenLines)
                                                  : static_cast<double>(r0.size()) * band / (records.front()->sampleRate / 2.0);
  const double s2 = r0.squaredNorm() / std::max(1.0, independent - static_cast<double>(d)) *
                    (objectives.frequency ? static_cast<double>(r0.size()) / std::max(1.0, independent) : 1.0);
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  Eigen::MatrixXd cov = Eigen::MatrixXd::Constant(d, d, std::numeric_limits<double>::infinity());
  Eigen::FullPivLU<Eigen::MatrixXd> lu(JtJ);
  if (J.allFinite() && lu.isInvertible()) cov = s2 * lu.inverse();
  else
    out.warnings.push_back(label + ": no standard errors: the residuals' sensitivity to the unknowns is singular at " +
                           describe(out.parameters, unk) + " (rank " + std::to_string(J.allFinite() ? lu.rank() : 0) + " of " +
                           std::to_string(d) + ")");
  for (Eigen::Index i = 0; i < d; ++i) {
    const Unknown& k = unk[static_cast<size_t>(i)];
    const double span = k.max - k.min, se = std::sqrt(std::max(0.0, cov(i, i))) * span;
    out.stdErrors[k.name] = se;
    const double value = parameterValue(out.parameters, k.name);
    if (u[i] < 0.005 || u[i] > 0.995) {
      out.atBound.push_back(k.name);
      char b[200];
      // No unknown may go below zero (validateUnknowns; only the damping terms may reach it):
      // a lower bound at zero is physics, not a search limit to widen (with one mode in the
      // band the other Rayleigh term carries the damping).
      if (u[i] < 0.5 && k.min == 0.0)
        std::snprintf(b, sizeof b, ": %s = %.6g ended at zero, its physical lower limit (search %.6g to %.6g): read it as a limit, not an estimate",
                      k.name.c_str(), value, k.min, k.max);
      else
        std::snprintf(b, sizeof b, ": %s = %.6g ended at its %s search bound (%.6g to %.6g); the optimum may lie outside", k.name.c_str(),
                      value, u[i] < 0.5 ? "lower" : "upper", k.min, k.max);
      out.warnings.push_back(label + b);
    }
    bool weak = !std::isfinite(se) || se > 0.5 * std::abs(value);
    for (Eigen::Index j = 0; j < d; ++j) {
      const double c = cov(i, j) / std::sqrt(cov(i, i) * cov(j, j));
      out.correlations[k.name][unk[static_cast<size_t>(j)].name] = c;
      if (j != i && std::abs(c) > 0.99) weak = true;
    }
    if (weak) out.unidentifiable.push_back(k.name);
  }
  return out;
}

SubstructureParameters meanParameters(const std::vector<SubstructureParameters>& sets) {
  if (sets.empty()) throw InputError("identification", "no identified parameters to average");
  SubstructureParameters m;
  for (const SubstructureParameters& p : sets) m.supportKr += p.supportKr, m.alpha += p.alpha, m.beta += p.beta;
  const double n = static_cast<double>(sets.size());
  return {m.supportKr / n, m.alpha / n, m.beta / n};
}

ParameterSummary summarize(const std::vector<double>& v, double ref) {
  ParameterSummary s;
  s.reference = ref;
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.std += (x - s.mean) * (x - s.mean);
  s.std = v.size() > 1 ? std::sqrt(s.std / static_cast<double>(v.size() - 1)) : 0.0;
  if (ref != 0.0) {
    for (double x : v) s.meanErrorPct += std::abs(x - ref) / std::abs(ref) * 100.0;
    s.meanErrorPct /= static_cast<double>(v.size());
    s.errorOfMeanPct = std::abs(s.mean - ref) / std::abs(ref) * 100.0;
  }
  return s;
}

DamageSummary damageIndex(const std::vector<double>& damaged, double undamaged) {
  if (!(undamaged > 0.0) || !std::isfinite(undamaged))
    throw InputError("damage", "the undamaged value must be positive, got " + std::to_string(undamaged));
  DamageSummary d;
  d.undamaged = undamaged;
  for (double k : damaged) d.perRecord.push_back((k - undamaged) / undamaged);
  const ParameterSummary s = summarize(d.perRecord, 0.0);
  d.mean = s.mean;
  d.std = s.std;
  return d;
}

}  // namespace spud::ident
