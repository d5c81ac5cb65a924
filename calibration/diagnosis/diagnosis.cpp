#include "calibration/diagnosis/diagnosis.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <cmath>
#include <memory>
#include <numeric>
#include <set>
#include <sstream>

#include <ceres/ceres.h>

#include "acquisition/substructure/substructure_records.h"
#include "calibration/model/model_forward.h"
#include "calibration/model/session_calibration.h"
#include "calibration/static/spring_calibration.h"
#include "calibration/static/springs_csv.h"
#include "core/identification/identify.h"
#include "core/session/session_model.h"
#include "core/util/error.h"
#include "core/util/rng.h"

namespace spud::diag {
namespace {

// A model hypothesis: the session's model plus some effects at given values.
struct Applied {
  const Candidate* effect;
  double value;
};

// ---------------------------------------------------------------------------------------
// Dynamic stage.

struct Dynamic {
  const Session* session = nullptr;
  acq::SubstructureSensors plan;
  std::vector<InstrumentResidual> records;
  double lo = 200.0, hi = 500.0;
  ident::Unknown kr, alpha, beta;
  // One mode lies in the band, so alpha and beta are nearly collinear there (only
  // alpha + beta w^2 is seen): the diagnosis fits one damping scale g with
  // (alpha, beta) = g (alphaRef, betaRef), g in [0, gMax] (the session's bounds).
  double alphaRef = 0.0, betaRef = 0.0, gMax = 1.0;
  double krStatic = 0.0;
  std::shared_ptr<ident::ReducedSubstructure> base;
  std::vector<Eigen::MatrixXd> floorOf;  // per record: S_rr S_ff / n_eff of the baseline, fit band
  // The session's substructure on a mesh twice as fine: what the model's own discretisation
  // changes in the predicted response is model-form uncertainty, not a gap, and joins the
  // noise floor (as the impact stage does with its frequencies).
  std::shared_ptr<ident::ReducedSubstructure> fine;

  std::shared_ptr<ident::ReducedSubstructure> substructure(const std::vector<Applied>& fx) const {
    bool rebuild = false;
    for (const Applied& a : fx) rebuild |= a.effect->changesSubstructure;
    if (!rebuild) return base;
    Session s = *session;
    for (const Applied& a : fx) {
      s.rig = applyToRig(s.rig, *a.effect, a.value, *session);
      s.channels = applyToChannels(s.channels, *a.effect, a.value);
    }
    const SubstructureSpec& ss = s.identification->substructure;
    return std::make_shared<ident::ReducedSubstructure>(buildSessionModel(s), ss.leg, ss.interfaceHeight,
                                                        acq::internalOutputs(s, plan));
  }

  DynamicPrediction prediction(const std::vector<Applied>& fx, const ident::SubstructureParameters& p,
                               std::shared_ptr<ident::ReducedSubstructure>& keep) const {
    keep = substructure(fx);
    DynamicPrediction d;
    d.model = keep.get();
    d.parameters = p;
    bool channelEffects = false;
    for (const Applied& a : fx) channelEffects |= !a.effect->channel.empty() && !a.effect->changesSubstructure;
    if (channelEffects) {
      const Session* s = session;
      const acq::SubstructureSensors* pl = &plan;
      d.gain = [fx, s, pl](int row, double w) {
        const int ch = row < 3 ? pl->interfaceChannel[row] : pl->internal[static_cast<size_t>(row - 3)];
        std::complex<double> g = 1.0;
        for (const Applied& a : fx) g *= channelGain(*a.effect, a.value, s->channels[static_cast<size_t>(ch)], w);
        return g;
      };
    }
    return d;
  }
};

// Sums of the dynamic gap over records (ratios of sums, so long records weigh more).
struct GapSums {
  double num = 0.0, den = 0.0, floor = 0.0;
  long terms = 0;
  // `floorOf`: the noise floor of each term. It is a property of the data, so every model
  // is measured against the same one (the baseline's); a model's own S_rr would give a
  // worse model a higher floor and flatter its gap.
  void add(const ResidualSpectra& r, const Eigen::MatrixXd& floorOf) {
    for (Eigen::Index j = 0; j < r.Srf.rows(); ++j)
      for (Eigen::Index i = 0; i < r.Srf.cols(); ++i) {
        num += std::norm(r.Srf(j, i));
        den += std::norm(r.Syf(j, i));
        floor += floorOf(j, i);
        ++terms;
      }
  }
  void add(const GapSums& o) {
    num += o.num, den += o.den, floor += o.floor, terms += o.terms;
    recordZ.push_back(o.z());
  }
  // The z of each record added: the stage's z is their median, so that a gap must show in
  // most held-out records, not in one record that no model of the library explains.
  std::vector<double> recordZ;
  double medianZ() const {
    if (recordZ.empty()) return z();
    std::vector<double> v = recordZ;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
  double gap() const { return den > 0 ? num / den : 0.0; }
  double noiseFloor() const { return den > 0 ? floor / den : 0.0; }
  double z() const { return floor > 0 ? (num / floor - 1.0) * std::sqrt(0.5 * static_cast<double>(terms)) : 0.0; }
};

// The fitted unknowns of one dynamic fit: session unknowns (scaled to [0, 1] between
// their bounds) and the effects' parameters (log or linear between theirs).
struct Layout {
  bool pinKr = false;
  std::vector<const Candidate*> effects;
  int size() const { return (pinKr ? 1 : 2) + static_cast<int>(effects.size()); }
};

struct FitResult {
  ident::SubstructureParameters p;
  std::vector<double> effectValues, effectSe;
  double krSe = 0.0;
  double chi2 = 0.0;
  long residuals = 0;
  bool ok = false;
  std::vector<double> x;  // the fitted unknowns on [0, 1]
};

double toUnit(double v, const ident::Unknown& u) { return (v - u.min) / (u.max - u.min); }
double fromUnit(double x, const ident::Unknown& u) { return u.min + x * (u.max - u.min); }
// Effects are fitted on [0, 1] between their bounds (on a log scale for positive physical
// quantities), so that every unknown has the same numerical-differentiation step.
double effectToX(double v, const Candidate& c) {
  return c.logScale ? std::log(v / c.min) / std::log(c.max / c.min) : (v - c.min) / (c.max - c.min);
}
double effectFromX(double x, const Candidate& c) {
  return c.logScale ? c.min * std::exp(x * std::log(c.max / c.min)) : c.min + x * (c.max - c.min);
}

class DynamicFit {
 public:
  DynamicFit(const Dynamic& d, std::vector<int> recs, Layout layout, const std::vector<Applied>& fixed)
      : d_(d), recs_(std::move(recs)), layout_(std::move(layout)), fixed_(fixed) {}

  void unpack(const double* x, ident::SubstructureParameters& p, std::vector<Applied>& fx) const {
    // Clamped: numerical differentiation steps just across a bound (alpha = 0).
    int k = 0;
    auto unit = [&](const ident::Unknown& u) { return fromUnit(std::clamp(x[k++], 0.0, 1.0), u); };
    p.supportKr = layout_.pinKr ? d_.krStatic : unit(d_.kr);
    const double g = std::clamp(x[k++], 0.0, 1.0) * d_.gMax;
    p.alpha = g * d_.alphaRef;
    p.beta = g * d_.betaRef;
    fx = fixed_;
    for (const Candidate* c : layout_.effects) {
      const double xe = std::clamp(x[k++], 0.0, 1.0);
      fx.push_back({c, effectFromX(xe, *c)});
    }
  }

  // Whitened IV residuals: S_rf over the fit band, weighted by the noise floor at the start.
  bool residuals(const double* x, double* out) const {
    ident::SubstructureParameters p;
    std::vector<Applied> fx;
    unpack(x, p, fx);
    try {
      std::shared_ptr<ident::ReducedSubstructure> keep;
      const DynamicPrediction pred = d_.prediction(fx, p, keep);
      long n = 0;
      for (size_t r = 0; r < recs_.size(); ++r) {
        const ResidualSpectra s = d_.records[static_cast<size_t>(recs_[r])].spectra(pred, d_.lo, d_.hi);
        const Eigen::MatrixXd& w = weights_[r];
        for (Eigen::Index j = 0; j < s.Srf.rows(); ++j)
          for (Eigen::Index i = 0; i < s.Srf.cols(); ++i) {
            out[n++] = s.Srf(j, i).real() * w(j, i);
            out[n++] = s.Srf(j, i).imag() * w(j, i);
          }
      }
      return true;
    } catch (const std::exception&) {
      return false;  // non-physical step: Ceres retries a shorter one
    }
  }

  // Weights 1 / sqrt(S_rr S_ff / n_eff) per channel and line, from the model at x: the
  // noise floor of each term, so that the cost is a chi-square. Fits from several starts
  // share one set (their costs compare only then).
  void setWeightsAt(const std::vector<double>& x0) {
    {
      ident::SubstructureParameters p;
      std::vector<Applied> fx;
      unpack(x0.data(), p, fx);
      std::shared_ptr<ident::ReducedSubstructure> keep;
      const DynamicPrediction pred = d_.prediction(fx, p, keep);
      weights_.clear();
      count_ = 0;
      for (int r : recs_) {
        const ResidualSpectra s = d_.records[static_cast<size_t>(r)].spectra(pred, d_.lo, d_.hi);
        Eigen::MatrixXd w(s.Srf.rows(), s.Srf.cols());
        for (Eigen::Index j = 0; j < w.rows(); ++j)
          for (Eigen::Index i = 0; i < w.cols(); ++i) w(j, i) = std::sqrt(s.nEff / std::max(s.Srr(j, i) * s.Sff[i], 1e-300));
        weights_.push_back(w);
        count_ += 2 * w.size();
      }
    }
  }

  FitResult run(std::vector<double> x0) {
    struct Cost {
      const DynamicFit* f;
      bool operator()(double const* const* x, double* r) const { return f->residuals(x[0], r); }
    };
    auto* cost = new ceres::DynamicNumericDiffCostFunction<Cost>(new Cost{this});
    cost->AddParameterBlock(layout_.size());
    cost->SetNumResiduals(static_cast<int>(count_));
    ceres::Problem problem;
    problem.AddResidualBlock(cost, nullptr, x0.data());
    int k = 0;
    auto bound = [&](double lo, double hi) {
      problem.SetParameterLowerBound(x0.data(), k, lo);
      problem.SetParameterUpperBound(x0.data(), k, hi);
      ++k;
    };
    if (!layout_.pinKr) bound(0.0, 1.0);
    bound(0.0, 1.0);
    for (size_t e = 0; e < layout_.effects.size(); ++e) bound(0.0, 1.0);
    ceres::Solver::Options opt;
    opt.max_num_iterations = 30;
    opt.function_tolerance = 1e-6;
    opt.parameter_tolerance = 1e-6;
    opt.logging_type = ceres::SILENT;
    ceres::Solver::Summary sum;
    ceres::Solve(opt, &problem, &sum);
    FitResult fr;
    std::vector<Applied> fx;
    unpack(x0.data(), fr.p, fx);
    for (size_t e = 0; e < layout_.effects.size(); ++e) fr.effectValues.push_back(fx[fixed_.size() + e].value);
    fr.chi2 = 2.0 * sum.final_cost;
    fr.residuals = count_;
    fr.ok = sum.IsSolutionUsable();
    fr.x = x0;
    standardErrors(x0, fr);
    return fr;
  }

 private:
  // Delta method on the numerical Jacobian, scaled by the reduced chi-square.
  void standardErrors(const std::vector<double>& x, FitResult& fr) const {
    const int np = layout_.size();
    Eigen::MatrixXd J(count_, np);
    Eigen::VectorXd r0(count_), r1(count_), r2(count_);
    if (!residuals(x.data(), r0.data())) return;
    for (int i = 0; i < np; ++i) {
      std::vector<double> a = x, b = x;
      const double h = 1e-4 * std::max(1.0, std::abs(x[static_cast<size_t>(i)]));
      a[static_cast<size_t>(i)] += h;
      b[static_cast<size_t>(i)] -= h;
      if (!residuals(a.data(), r1.data()) || !residuals(b.data(), r2.data())) return;
      J.col(i) = (r1 - r2) / (2 * h);
    }
    const double s2 = r0.squaredNorm() / std::max<double>(1.0, static_cast<double>(count_ - np));
    const Eigen::MatrixXd cov = s2 * (J.transpose() * J).completeOrthogonalDecomposition().pseudoInverse();
    int k = 0;
    if (!layout_.pinKr) fr.krSe = std::sqrt(std::max(0.0, cov(k, k))) * (d_.kr.max - d_.kr.min), ++k;
    k += 1;
    for (size_t e = 0; e < layout_.effects.size(); ++e, ++k) {
      const double sx = std::sqrt(std::max(0.0, cov(k, k)));
      const Candidate& c = *layout_.effects[e];
      fr.effectSe.push_back(c.logScale ? fr.effectValues[e] * sx * std::log(c.max / c.min) : sx * (c.max - c.min));
    }
  }

  const Dynamic& d_;
  std::vector<int> recs_;
  Layout layout_;
  std::vector<Applied> fixed_;
  std::vector<Eigen::MatrixXd> weights_;
  long count_ = 0;
};

std::vector<double> startVector(const Dynamic& d, const Layout& l, const ident::SubstructureParameters& p,
                                const std::vector<double>& effectStarts) {
  std::vector<double> x;
  if (!l.pinKr) x.push_back(std::clamp(toUnit(p.supportKr, d.kr), 0.0, 1.0));
  const double g = d.alphaRef > 0 ? p.alpha / d.alphaRef : p.beta / d.betaRef;
  x.push_back(std::clamp(g / d.gMax, 0.0, 1.0));
  for (size_t e = 0; e < l.effects.size(); ++e) x.push_back(effectToX(effectStarts[e], *l.effects[e]));
  return x;
}

// Best of the fits from a few starts (support_kr across its bounds; the effects' starts).
// `effectStarts`: one or more start values for each effect parameter (every combination
// with every start of the session unknowns is tried).
FitResult fitDynamic(const Dynamic& d, const std::vector<int>& recs, const Layout& l, const std::vector<Applied>& fixed,
                     const std::vector<ident::SubstructureParameters>& starts, const std::vector<std::vector<double>>& effectStarts) {
  FitResult best;
  best.chi2 = std::numeric_limits<double>::infinity();
  DynamicFit f(d, recs, l, fixed);
  const std::vector<double> none;
  f.setWeightsAt(startVector(d, l, starts.front(), effectStarts.empty() ? none : effectStarts.front()));
  for (const auto& p : starts)
    for (size_t e = 0; e < std::max<size_t>(1, effectStarts.size()); ++e) {
      FitResult r = f.run(startVector(d, l, p, effectStarts.empty() ? none : effectStarts[e]));
      if (r.ok && r.chi2 < best.chi2) best = r;
    }
  if (!best.ok) throw NumericalError("diagnosis: no dynamic fit converged");
  // Not reweighted at the solution: a wrong model's own floor de-weights the lines where it
  // is wrong, and the fits then wander to other minima (seen on a gyro low-pass case).
  return best;
}

GapSums dynamicGap(const Dynamic& d, const std::vector<int>& recs, const std::vector<Applied>& fx, const ident::SubstructureParameters& p) {
  std::shared_ptr<ident::ReducedSubstructure> keep;
  const DynamicPrediction pred = d.prediction(fx, p, keep);
  GapSums g;
  for (int r : recs) {
    GapSums one;
    one.add(d.records[static_cast<size_t>(r)].spectra(pred, d.lo, d.hi), d.floorOf[static_cast<size_t>(r)]);
    g.add(one);
  }
  return g;
}

// The gap map over every record, channel and band, 0 to Nyquist.
// `floors`: cells whose noise floors to use (the baseline's), null: the model's own.
std::vector<MapCell> gapMap(const Dynamic& d, const std::vector<Applied>& fx, const ident::SubstructureParameters& p,
                            double bandWidth, double zSig, double minExcess, const std::vector<MapCell>* floors = nullptr) {
  std::shared_ptr<ident::ReducedSubstructure> keep;
  const DynamicPrediction pred = d.prediction(fx, p, keep);
  DynamicPrediction finer = pred;
  finer.model = d.fine.get();
  std::vector<ResidualSpectra> all, fineAll;
  for (const auto& r : d.records) {
    all.push_back(r.spectra(pred, 0.0, r.sampleRate() / 2.0));
    if (!floors && fx.empty()) fineAll.push_back(r.spectra(finer, 0.0, r.sampleRate() / 2.0));
  }
  const double nyq = d.records.front().sampleRate() / 2.0;
  const Eigen::Index J = d.records.front().outputs();
  std::vector<MapCell> cells;
  for (Eigen::Index j = 0; j < J; ++j)
    for (double lo = 0.0; lo < nyq - 1e-9; lo += bandWidth) {
      const double hi = std::min(lo + bandWidth, nyq);
      double num = 0, den = 0, fl = 0, rr = 0, yy = 0, ss = 0, coh = 0;
      long m = 0;
      for (size_t rec = 0; rec < all.size(); ++rec) {
        const ResidualSpectra& s = all[rec];
        for (Eigen::Index i = 0; i < s.freqHz.size(); ++i) {
          if (s.freqHz[i] < lo || s.freqHz[i] >= hi) continue;
          num += std::norm(s.Srf(j, i));
          den += std::norm(s.Syf(j, i));
          fl += s.Srr(j, i) * s.Sff[i] / s.nEff;
          if (!fineAll.empty()) fl += std::norm(s.Srf(j, i) - fineAll[rec].Srf(j, i));
          rr += s.Srr(j, i), yy += s.Syy(j, i), ss += s.Sss(j, i);
          coh += std::norm(s.Srf(j, i)) / std::max(s.Srr(j, i) * s.Sff[i], 1e-300);
          ++m;
        }
      }
      if (m == 0) continue;
      MapCell c;
      c.stage = "dynamic";
      c.channel = d.session->channels[static_cast<size_t>(d.plan.internal[static_cast<size_t>(j)])].channel;
      c.loHz = lo, c.hiHz = hi;
      c.gap = den > 0 ? num / den : 0.0;
      c.noiseFloor = den > 0 ? fl / den : 0.0;
      c.residualEnergy = yy > 0 ? rr / yy : 0.0;
      c.psdLogRatio = ss > 0 && yy > 0 ? std::log10(yy / ss) : 0.0;
      c.coherence = coh / static_cast<double>(m);
      if (floors && cells.size() < floors->size()) {
        const MapCell& b = (*floors)[cells.size()];
        c.noiseFloor = b.noiseFloor;
        fl = b.noiseFloor * den;
      }
      c.significant = fl > 0 && (num / fl - 1.0) * std::sqrt(0.5 * static_cast<double>(m)) > zSig && c.gap - c.noiseFloor >= minExcess;
      cells.push_back(c);
    }
  return cells;
}

// ---------------------------------------------------------------------------------------
// Static and impact stages.

struct StageData {
  std::optional<cal::SwayMeasurement> sway;
  std::vector<cal::FrequencyMeasurement> frequencies;
  std::optional<std::pair<double, double>> springKr;  // instrumented support: value, SE
  std::string springName;
  // Relative discretisation uncertainty of each model frequency: the change when the
  // session's mesh is halved. Added in quadrature to the impact uncertainty, so that a
  // model right to its mesh is at the noise floor (the impact peaks are known to 1e-4).
  Eigen::VectorXd frequencyModelError;
};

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
      for (Stage st : on) chi2 += stageOf(st, rig, d, zSig).gap * stageOf(st, rig, d, zSig).measurements;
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

// ---------------------------------------------------------------------------------------

std::vector<std::vector<int>> makeFolds(int n, int k, std::uint64_t seed) {
  std::vector<int> idx(static_cast<size_t>(n));
  std::iota(idx.begin(), idx.end(), 0);
  Rng rng(seed);
  for (int i = n - 1; i > 0; --i) std::swap(idx[static_cast<size_t>(i)], idx[static_cast<size_t>(rng.next() % static_cast<std::uint64_t>(i + 1))]);
  std::vector<std::vector<int>> folds(static_cast<size_t>(k));
  for (int i = 0; i < n; ++i) folds[static_cast<size_t>(i % k)].push_back(idx[static_cast<size_t>(i)]);
  return folds;
}

std::vector<int> complement(int n, const std::vector<int>& held) {
  std::vector<int> out;
  for (int i = 0; i < n; ++i)
    if (std::find(held.begin(), held.end(), i) == held.end()) out.push_back(i);
  return out;
}

GapLocation locate(const Session& s, const std::vector<MapCell>& map, const std::vector<StageGap>& stages) {
  GapLocation loc;
  std::map<std::string, double> byChannel;
  double total = 0.0;
  const MapCell* top = nullptr;
  for (const MapCell& c : map) {
    if (!c.significant) continue;
    const double ex = c.gap - c.noiseFloor;
    byChannel[c.channel] += ex;
    total += ex;
    if (!top || ex > top->gap - top->noiseFloor) top = &c;
  }
  const StageGap* strongest = nullptr;
  for (const StageGap& g : stages)
    if (g.significant && (!strongest || g.z > strongest->z)) strongest = &g;
  if (!top || (strongest && strongest->stage != "dynamic")) {
    if (strongest) loc.stage = strongest->stage;
    const bool dynamicGap = std::any_of(stages.begin(), stages.end(), [](const StageGap& g) { return g.stage == "dynamic" && g.significant; });
    const bool dynamicData = std::any_of(stages.begin(), stages.end(), [](const StageGap& g) { return g.stage == "dynamic" && g.measurements > 0; });
    if (!loc.stage.empty() && !dynamicData)
      loc.region = "the " + loc.stage + " stage disagrees; without shaker records the instrumented substructure cannot be told from the rest of the rig";
    else if (!loc.stage.empty())
      loc.region = dynamicGap ? "the " + loc.stage + " stage disagrees most; the shaker records' substructure response disagrees too (see the map)"
                              : "outside the instrumented substructure: the " + loc.stage +
                                    " stage disagrees while the shaker records' substructure response is at the noise floor (legs above the "
                                    "interface, leg joints, hull or supports of the other legs)";
    return loc;
  }
  loc.stage = "dynamic";
  double lo = top->loHz, hi = top->hiHz, hMin = 1e9, hMax = -1e9;
  for (const auto& [ch, ex] : byChannel)
    if (ex >= 0.3 * total) {
      loc.channels.push_back(ch);
      for (const ChannelSpec& c : s.channels)
        if (c.channel == ch) hMin = std::min(hMin, c.at.height), hMax = std::max(hMax, c.at.height);
    }
  for (const MapCell& c : map)  // the contiguous significant bands around the largest cell
    if (c.significant && c.channel == top->channel && c.hiHz >= lo - 1e-9 && c.loHz <= hi + 1e-9) lo = std::min(lo, c.loHz), hi = std::max(hi, c.hiHz);
  for (int pass = 0; pass < 100; ++pass) {
    bool grew = false;
    for (const MapCell& c : map)
      if (c.significant && c.channel == top->channel && ((std::abs(c.hiHz - lo) < 1e-9) || (std::abs(c.loHz - hi) < 1e-9))) {
        lo = std::min(lo, c.loHz), hi = std::max(hi, c.hiHz), grew = true;
      }
    if (!grew) break;
  }
  loc.loHz = lo, loc.hiHz = hi;
  const int leg = s.identification->substructure.leg;
  std::ostringstream r;
  r << "leg " << s.rig.legs[static_cast<size_t>(leg)].id << " below the interface, ";
  if (hMin == hMax) r << "at " << hMin << " m (";
  else r << hMin << "-" << hMax << " m (";
  for (size_t i = 0; i < loc.channels.size(); ++i) r << (i ? ", " : "") << loc.channels[i];
  r << "), " << lo << "-" << hi << " Hz";
  loc.region = r.str();
  return loc;
}

}  // namespace

DiagnosisReport diagnose(const Session& s, const DiagnosisOptions& o) {
  if (!s.identification) throw InputError("session.json", "the session has no identification block");
  if (o.folds < 2) throw InputError("--folds", "needs at least 2 folds (got " + std::to_string(o.folds) + ")");
  const IdentificationSpec& id = *s.identification;
  DiagnosisReport rep;
  const Library lib = candidateLibrary(s, o.effects);
  rep.notTested = lib.notTested;

  // --- Data of every stage.
  const StageData sd = stageData(s, rep.notes);
  Dynamic dyn;
  dyn.session = &s;
  dyn.lo = id.bandLowHz, dyn.hi = id.bandHighHz;
  for (const UnknownBounds& b : id.unknowns) {
    if (b.name == "support_kr") dyn.kr = {b.name, b.min, b.max};
    if (b.name == "alpha") dyn.alpha = {b.name, b.min, b.max};
    if (b.name == "beta") dyn.beta = {b.name, b.min, b.max};
  }
  for (const ident::Unknown* u : {&dyn.kr, &dyn.alpha, &dyn.beta})
    if (u->name.empty()) throw InputError("session.json identification.unknowns", "the diagnosis needs bounds for support_kr, alpha and beta");
  const SubstructureSpec& ss = id.substructure;
  const std::optional<double> sessionKr = s.rig.legs.at(static_cast<size_t>(ss.leg)).support.kr;
  dyn.krStatic = sd.springKr ? sd.springKr->first : sessionKr.value_or(0.0);
  rep.supportKrStatic = dyn.krStatic;
  // A session without shaker records (static and impact tests only) has no dynamic stage.
  const bool haveDynamic = !s.dynamicTests.empty();
  if (haveDynamic) {
    dyn.plan = acq::planSubstructureSensors(s);
    if (dyn.plan.force < 0)
      throw InputError("session.json channels", "the diagnosis needs the hull force channel (quantity \"force\") as its instrument");
    ResidualOptions ro = o.residual;
    ro.skipSeconds = id.skipSeconds;
    for (size_t i = 0; i < s.dynamicTests.size(); ++i) {
      if (!o.records.empty() && std::find(o.records.begin(), o.records.end(), s.dynamicTests[i].label) == o.records.end()) continue;
      dyn.records.emplace_back(acq::loadSubstructureRecord(s, i, dyn.plan), ro);
    }
    if (dyn.records.size() < 2)
      throw InputError("session.json dynamic_tests", "the diagnosis needs at least 2 shaker records to hold some out (found " +
                                                         std::to_string(dyn.records.size()) + ")");
    dyn.base = std::make_shared<ident::ReducedSubstructure>(buildSessionModel(s), ss.leg, ss.interfaceHeight, acq::internalOutputs(s, dyn.plan));
    Session refined = s;
    refined.rig.maxElementLength *= 0.5;
    dyn.fine = std::make_shared<ident::ReducedSubstructure>(buildSessionModel(refined), ss.leg, ss.interfaceHeight, acq::internalOutputs(s, dyn.plan));
  } else {
    rep.notes.push_back("the session has no shaker records: the dynamic stage is not diagnosed");
  }
  const int nrec = static_cast<int>(dyn.records.size());
  const int K = std::max(1, std::min(o.folds, nrec));
  const auto folds = makeFolds(nrec, K, o.seed);

  ident::SubstructureParameters start;
  start.supportKr = sessionKr.value_or(0.5 * (dyn.kr.min + dyn.kr.max));
  if (s.rig.damping.type == DampingSpec::Type::Rayleigh) start.alpha = s.rig.damping.alpha, start.beta = s.rig.damping.beta;
  if (start.alpha <= 0.0 && start.beta <= 0.0) start.alpha = 0.5 * (dyn.alpha.min + dyn.alpha.max), start.beta = 0.5 * (dyn.beta.min + dyn.beta.max);
  dyn.alphaRef = start.alpha, dyn.betaRef = start.beta;
  dyn.gMax = std::numeric_limits<double>::infinity();
  if (dyn.alphaRef > 0) dyn.gMax = std::min(dyn.gMax, dyn.alpha.max / dyn.alphaRef);
  if (dyn.betaRef > 0) dyn.gMax = std::min(dyn.gMax, dyn.beta.max / dyn.betaRef);
  std::vector<ident::SubstructureParameters> starts{start};
  for (double f : {0.1, 0.9}) {
    ident::SubstructureParameters p = start;
    p.supportKr = fromUnit(f, dyn.kr);
    starts.push_back(p);
  }

  // --- Baseline: the session's model identified on all records (from a few starts), then
  // on the training records of each fold (from that solution).
  const Layout baseLayout{};
  std::vector<int> allRecs(static_cast<size_t>(nrec));
  std::iota(allRecs.begin(), allRecs.end(), 0);
  FitResult baseAll;
  baseAll.p = start;
  std::vector<FitResult> baseFold;
  GapSums baseHeld;
  StageGap dynStage;
  dynStage.stage = "dynamic";
  if (haveDynamic) {
  baseAll = fitDynamic(dyn, allRecs, baseLayout, {}, starts, {});
  {
    std::shared_ptr<ident::ReducedSubstructure> keep;
    const DynamicPrediction pred = dyn.prediction({}, baseAll.p, keep);
    DynamicPrediction finer = pred;
    finer.model = dyn.fine.get();
    for (const auto& r : dyn.records) {
      const ResidualSpectra sp = r.spectra(pred, dyn.lo, dyn.hi), sf = r.spectra(finer, dyn.lo, dyn.hi);
      Eigen::MatrixXd f(sp.Srr.rows(), sp.Srr.cols());
      for (Eigen::Index j = 0; j < f.rows(); ++j)
        for (Eigen::Index i = 0; i < f.cols(); ++i) f(j, i) = sp.Srr(j, i) * sp.Sff[i] / sp.nEff + std::norm(sp.Srf(j, i) - sf.Srf(j, i));
      dyn.floorOf.push_back(f);
    }
  }
  for (int f = 0; f < K; ++f) {
    const auto train = complement(nrec, folds[static_cast<size_t>(f)]);
    baseFold.push_back(fitDynamic(dyn, train, baseLayout, {}, {baseAll.p}, {}));
    baseHeld.add(dynamicGap(dyn, folds[static_cast<size_t>(f)], {}, baseFold.back().p));
  }
  rep.supportKrBefore = baseAll.p.supportKr;
  // Per record: consistency of the fixity across the force signals.
  for (int r = 0; r < nrec; ++r) {
    const FitResult one = fitDynamic(dyn, {r}, baseLayout, {}, {baseAll.p}, {});
    rep.recordKr.push_back(one.p.supportKr);
    rep.recordKrSe.push_back(one.krSe);
  }
  {
    double sw = 0, swx = 0;
    for (int r = 0; r < nrec; ++r)
      if (rep.recordKrSe[static_cast<size_t>(r)] > 0) {
        const double w = 1.0 / std::pow(rep.recordKrSe[static_cast<size_t>(r)], 2);
        sw += w, swx += w * rep.recordKr[static_cast<size_t>(r)];
      }
    const double mean = sw > 0 ? swx / sw : 0.0;
    for (int r = 0; r < nrec; ++r)
      if (rep.recordKrSe[static_cast<size_t>(r)] > 0)
        rep.krScatterChi2 += std::pow((rep.recordKr[static_cast<size_t>(r)] - mean) / rep.recordKrSe[static_cast<size_t>(r)], 2), ++rep.krScatterDof;
    rep.krScatterDof = std::max(0, rep.krScatterDof - 1);
  }

  dynStage.measurements = static_cast<int>(baseHeld.terms);
  dynStage.gap = baseHeld.gap();
  dynStage.noiseFloor = baseHeld.noiseFloor();
  dynStage.z = baseHeld.medianZ();
  dynStage.significant = dynStage.z > o.significanceZ && dynStage.gap - dynStage.noiseFloor >= o.minDynamicExcess;
  dynStage.details.push_back("held-out records (" + std::to_string(K) + "-fold): relative force-transfer residual " + fmt(dynStage.gap) +
                             ", noise floor " + fmt(dynStage.noiseFloor) + "; z is the median over the records");
  rep.dynamicGap = dynStage.gap;
  rep.dynamicFloor = dynStage.noiseFloor;
  rep.map = gapMap(dyn, {}, baseAll.p, o.bandWidthHz, o.significanceZ, o.minDynamicExcess);
  } else {
    rep.supportKrBefore = start.supportKr;
    dynStage.details.push_back("no shaker records");
  }
  const StageGap baseStatic = staticStage(s.rig, sd, o.significanceZ), baseImpact = impactStage(s.rig, sd, o.significanceZ);
  rep.stages = {baseStatic, baseImpact, dynStage};
  if (haveDynamic && sd.springKr) rep.stages.push_back(fixityStage(baseAll.p.supportKr, baseAll.krSe, sd, o.significanceZ));
  rep.location = locate(s, rep.map, rep.stages);
  auto baseZ = [&](Stage st) {
    return st == Stage::Static ? baseStatic.z : st == Stage::Impact ? baseImpact.z : dynStage.z;
  };

  // A candidate's total after: every stage counts, at its held-out value where the
  // candidate changes it, at the baseline where it does not.
  auto totals = [&](CandidateResult& cr) {
    double before = 0.0, after = 0.0;
    for (const StageGap& g : rep.stages) {
      before += std::max(0.0, g.z);
      const auto it = cr.stageZAfter.find(g.stage);
      after += std::max(0.0, it == cr.stageZAfter.end() ? g.z : it->second);
    }
    cr.heldoutBefore = before;
    cr.heldoutGap = after;
  };
  // --- Candidates: independent of each other, so they run on `jobs` threads (the model,
  // the records and FFTW's execute are read-only and thread-safe; each fit owns its data).
  auto evaluate = [&](const Candidate& c) {
    CandidateResult cr;
    cr.effect = c.effect, cr.channel = c.channel, cr.parameter = c.parameter, cr.unit = c.unit;
    std::vector<Stage> heldStages;
    const bool rigEffect = c.channel.empty();
    if (!haveDynamic && !rigEffect) {
      cr.validated = false;
      cr.checkedOn.push_back("none: the session has no shaker records");
      return cr;
    }
    if (c.affects(Stage::Dynamic) && haveDynamic) {
      const Layout l{c.pinsSupportKr, {&c}};
      // The library's start (no effect) and the middle of its range: a wrong model's cost
      // has more than one minimum.
      const std::vector<std::vector<double>> effectStarts{{c.start}, {effectFromX(0.5, c)}};
      GapSums held;
      double train = 0.0;
      for (int f = 0; f < K; ++f) {
        const auto trainRecs = complement(nrec, folds[static_cast<size_t>(f)]);
        const FitResult fr = fitDynamic(dyn, trainRecs, l, {}, {baseFold[static_cast<size_t>(f)].p}, effectStarts);
        train += fr.chi2 / static_cast<double>(fr.residuals);
        held.add(dynamicGap(dyn, folds[static_cast<size_t>(f)], {{&c, fr.effectValues[0]}}, fr.p));
      }
      const FitResult all = fitDynamic(dyn, allRecs, l, {}, {baseAll.p}, effectStarts);
      cr.value = all.effectValues[0];
      cr.stdError = all.effectSe.empty() ? 0.0 : all.effectSe[0];
      cr.supportKrAfter = all.p.supportKr;
      auto near = [](double v, double lo, double hi) { return std::abs(v - lo) <= 0.005 * (hi - lo) || std::abs(v - hi) <= 0.005 * (hi - lo); };
      if (!c.pinsSupportKr && near(all.p.supportKr, dyn.kr.min, dyn.kr.max)) cr.atBound.push_back("support_kr");
      const double xe = effectToX(cr.value, c);
      if (xe < 0.005 || xe > 0.995) cr.atBound.push_back(c.parameter);
      cr.trainGap = train / K;
      const double n = static_cast<double>(all.residuals);
      cr.bic = n * std::log(all.chi2 / n) + l.size() * std::log(n);
      cr.bicBaseline = n * std::log(baseAll.chi2 / n) + baseLayout.size() * std::log(n);
      cr.fittedOn.push_back("dynamic");
      cr.checkedOn.push_back("dynamic (" + std::to_string(K) + "-fold held-out records)");
      cr.stageZBefore["dynamic"] = dynStage.z;
      cr.stageZAfter["dynamic"] = held.medianZ();
      if (sd.springKr) {
        cr.stageZBefore["fixity"] = fixityStage(baseAll.p.supportKr, baseAll.krSe, sd, o.significanceZ).z;
        // A candidate that holds support_kr at the spring test's value agrees with it by
        // construction: its check is whether the shaker records then fit (the dynamic stage).
        cr.stageZAfter["fixity"] = c.pinsSupportKr ? cr.stageZBefore["fixity"]
                                                   : fixityStage(all.p.supportKr, all.krSe, sd, o.significanceZ).z;
      }
      for (Stage st : {Stage::Static, Stage::Impact})
        if (c.affects(st) && hasData(st, sd)) heldStages.push_back(st);
      cr.mapAfter = gapMap(dyn, {{&c, cr.value}}, all.p, o.bandWidthHz, o.significanceZ, o.minDynamicExcess, &rep.map);
    } else {
      std::vector<Stage> on;
      for (Stage st : {Stage::Static, Stage::Impact})
        if (c.affects(st) && hasData(st, sd)) on.push_back(st);
      cr.supportKrAfter = baseAll.p.supportKr;
      if (on.empty()) {
        cr.validated = false;
        cr.checkedOn.push_back("none: no data of the stages it changes");
        return cr;
      }
      cr.value = fitRigEffect(s, c, on, sd, o.significanceZ);
      const double xe = effectToX(cr.value, c);
      if (xe < 0.005 || xe > 0.995) cr.atBound.push_back(c.parameter);
      for (Stage st : on) cr.fittedOn.push_back(toString(st));
      // Leave one stage out: fitted on one, checked on the other.
      if (on.size() == 2) {
        for (int k = 0; k < 2; ++k) {
          const Stage fitOn = on[static_cast<size_t>(k)], check = on[static_cast<size_t>(1 - k)];
          const double v = fitRigEffect(s, c, {fitOn}, sd, o.significanceZ);
          const StageGap g = stageOf(check, rigWith(s, {{&c, v}}), sd, o.significanceZ);
          cr.stageZBefore[toString(check)] = baseZ(check);
          cr.stageZAfter[toString(check)] = g.z;
          cr.checkedOn.push_back(std::string(toString(check)) + " (fitted on " + toString(fitOn) + ")");
        }
      } else {
        cr.validated = false;
        cr.checkedOn.push_back("none: only the " + std::string(toString(on[0])) + " stage has data it changes");
      }
      double chi2 = 0.0, chi2b = 0.0;
      int n = 0;
      for (Stage st : on) {
        const StageGap g = stageOf(st, rigWith(s, {{&c, cr.value}}), sd, o.significanceZ);
        chi2 += g.gap * g.measurements, n += g.measurements;
        chi2b += (st == Stage::Static ? baseStatic : baseImpact).gap * g.measurements;
      }
      cr.trainGap = n ? chi2 / n : 0.0;
      cr.bic = chi2 + std::log(std::max(n, 1));
      cr.bicBaseline = chi2b;
    }
    // Stages the fit never saw, predicted with the fitted value.
    for (Stage st : heldStages) {
      const StageGap g = stageOf(st, rigWith(s, {{&c, cr.value}}), sd, o.significanceZ);
      cr.stageZBefore[toString(st)] = baseZ(st);
      cr.stageZAfter[toString(st)] = g.z;
      cr.checkedOn.push_back(std::string(toString(st)) + " (never fitted)");
    }
    totals(cr);
    if (cr.heldoutBefore > o.significanceZ && !cr.stageZAfter.empty()) {
      cr.heldoutShrinkPct = 100.0 * (1.0 - cr.heldoutGap / cr.heldoutBefore);
      cr.significant = cr.validated && cr.heldoutBefore - cr.heldoutGap > o.significanceZ && cr.heldoutShrinkPct >= o.minShrinkPct;
    } else {
      cr.validated = false;
      cr.checkedOn.push_back("(no significant gap, or no held-out data it can change)");
    }
    return cr;
  };
  rep.candidates.resize(lib.candidates.size());
  std::atomic<size_t> next{0};
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto worker = [&] {
    for (size_t i = next++; i < lib.candidates.size(); i = next++) {
      try {
        rep.candidates[i] = evaluate(lib.candidates[i]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  const int jobs = std::clamp(o.jobs, 1, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  std::vector<std::thread> pool;
  for (int t = 1; t < jobs; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  std::stable_sort(rep.candidates.begin(), rep.candidates.end(), [](const CandidateResult& a, const CandidateResult& b) {
    if (a.significant != b.significant) return a.significant;
    // A fit that ended on a search bound is pushing outside the plausible range: it ranks
    // after those that did not.
    if (a.atBound.empty() != b.atBound.empty()) return a.atBound.empty();
    if (a.heldoutShrinkPct != b.heldoutShrinkPct) return a.heldoutShrinkPct > b.heldoutShrinkPct;
    return a.bic - a.bicBaseline < b.bic - b.bicBaseline;
  });

  // --- Verdict.
  auto& v = rep.verdict;
  v.supportKrBefore = rep.supportKrBefore;
  v.supportKrAfter = rep.supportKrBefore;
  bool anyGap = false;
  for (const StageGap& g : rep.stages)
    if (g.significant) anyGap = true, v.revealingStage = v.revealingStage.empty() ? g.stage : v.revealingStage;
  if (!anyGap) {
    v.effect = "none";
    v.sentence = "No gap: every stage agrees with the model within its noise floor.";
    return rep;
  }
  const CandidateResult* top = rep.candidates.empty() || !rep.candidates.front().significant ? nullptr : &rep.candidates.front();
  if (!top) {
    v.effect = "unexplained";
    v.sentence = "The " + v.revealingStage + " stage disagrees with the model, but no candidate effect shrinks the gap on held-out data significantly.";
    // Candidates that fit the data they were given but had nothing held out to check them
    // on (a static test alone): name them and the test that would.
    std::vector<const Candidate*> fitting;
    for (const CandidateResult& c : rep.candidates)
      if (!c.validated && !c.fittedOn.empty() && c.atBound.empty() && c.trainGap <= 1.0 + o.significanceZ * std::sqrt(2.0))
        for (const Candidate& lc : lib.candidates)
          if (lc.name() == c.name()) fitting.push_back(&lc), v.equallyLikely.push_back(c.name());
    if (!fitting.empty()) {
      std::string tests;
      for (Stage st : {Stage::Impact, Stage::Dynamic}) {
        const bool data = st == Stage::Dynamic ? haveDynamic : hasData(st, sd);
        if (data) continue;
        std::vector<std::string> changes, keeps;
        for (const Candidate* c : fitting) (c->affects(st) ? changes : keeps).push_back(c->name());
        if (changes.empty()) continue;
        tests += std::string(tests.empty() ? "" : "; ") + (st == Stage::Impact ? "an impact test (natural frequencies)" : "shaker records below the interface");
        if (!keeps.empty()) {
          tests += ", which ";
          for (size_t i = 0; i < changes.size(); ++i) tests += (i ? ", " : "") + changes[i];
          tests += " would change and ";
          for (size_t i = 0; i < keeps.size(); ++i) tests += (i ? ", " : "") + keeps[i];
          tests += " would not";
        }
      }
      if (!tests.empty()) v.discriminatingMeasurement = tests;
      std::string names;
      for (size_t i = 0; i < v.equallyLikely.size(); ++i) names += (i ? ", " : "") + v.equallyLikely[i];
      v.sentence += " " + names + " each reproduce it, with no held-out data to check them" +
                    (tests.empty() ? "." : "; the measurement that would: " + tests + ".");
    }
    return rep;
  }
  v.effect = top->name();
  v.heldoutShrinkPct = top->heldoutShrinkPct;
  v.supportKrAfter = top->supportKrAfter;
  const Candidate* topC = nullptr;
  for (const Candidate& c : lib.candidates)
    if (c.name() == top->name()) topC = &c;
  for (const CandidateResult& c : rep.candidates) {
    if (&c == top || !c.significant) continue;
    const double tol = 100.0 * o.significanceZ / std::max(top->heldoutBefore, 1e-9);
    if (std::abs(c.heldoutShrinkPct - top->heldoutShrinkPct) <= tol) v.equallyLikely.push_back(c.name());
  }
  for (const std::string& name : v.equallyLikely) {
    if (!topC || topC->channel.empty() || v.discriminatingMeasurement) continue;
    if (name.rfind(topC->effect + "(", 0) == 0)
      v.discriminatingMeasurement = "a shaker record repeated with the sensors of " + name + " and " + topC->name() +
                                    " swapped between their scope inputs: a channel's own effect follows the scope channel";
    else if (name.size() > topC->channel.size() + 2 && name.substr(name.size() - topC->channel.size() - 2) == "(" + topC->channel + ")")
      v.discriminatingMeasurement = "the frequency response of " + topC->channel + " on its own (against a reference sensor, or a shaker "
                                    "record with more energy outside the band): a delay's phase grows in proportion to frequency, a "
                                    "low-pass filter's phase levels off and its gain drops";
  }
  if (!v.equallyLikely.empty() && topC) {
    // A stage one of them changes and the other does not tells them apart.
    for (const Candidate& c : lib.candidates) {
      if (std::find(v.equallyLikely.begin(), v.equallyLikely.end(), c.name()) == v.equallyLikely.end()) continue;
      for (Stage st : {Stage::Dynamic, Stage::Impact, Stage::Static})
        if (c.affects(st) != topC->affects(st) && !v.discriminatingMeasurement) {
          const bool data = st == Stage::Dynamic ? nrec > 0 : hasData(st, sd);
          v.discriminatingMeasurement = std::string(data ? "the " : "a new ") + toString(st) + " test" +
                                        (st == Stage::Dynamic ? " (shaker records below the interface)" : "") + ": " +
                                        (c.affects(st) ? c.name() : topC->name()) + " changes it, " +
                                        (c.affects(st) ? topC->name() : c.name()) + " does not";
        }
    }
    if (!v.discriminatingMeasurement) v.discriminatingMeasurement = "none of the stages tells them apart: a sensor at the location where their mode-shape changes differ";
  }
  std::ostringstream sent;
  sent << "The gap (" << v.revealingStage << " stage) is explained by " << top->name() << " with " << top->parameter << " = " << fmt(top->value)
       << (top->unit.empty() ? "" : " " + top->unit) << ": the held-out gap shrinks by " << fmt(top->heldoutShrinkPct) << "%";
  if (top->supportKrAfter > 0) sent << " and the support fixity becomes " << fmt(top->supportKrAfter) << " N m/rad";
  sent << ".";
  if (!v.equallyLikely.empty()) {
    sent << " Equally consistent with the data: ";
    for (size_t i = 0; i < v.equallyLikely.size(); ++i) sent << (i ? ", " : "") << v.equallyLikely[i];
    sent << "; to tell them apart: " << *v.discriminatingMeasurement << ".";
  }
  v.sentence = sent.str();
  return rep;
}

}  // namespace spud::diag
