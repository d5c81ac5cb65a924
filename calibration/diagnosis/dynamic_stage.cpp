#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <ceres/ceres.h>

#include "calibration/diagnosis/diagnosis_internal.h"
#include "core/session/session_model.h"
#include "core/util/error.h"

namespace spud::diag::detail {

class DynamicFit {
 public:
  DynamicFit(const Dynamic& d, std::vector<int> recs, Layout layout, const std::vector<Applied>& fixed)
      : d_(d), recs_(std::move(recs)), layout_(std::move(layout)), fixed_(fixed) {
    for (const Candidate* c : layout_.effects) noiseWeighted_ |= c->scalesInputNoise;
  }

  void unpack(const double* x, ident::SubstructureParameters& p, std::vector<Applied>& fx) const {
    // Clamped: numerical differentiation steps just across a bound (alpha = 0).
    int k = 0;
    auto unit = [&](const ident::Unknown& u) { return fromUnit(std::clamp(x[k++], 0.0, 1.0), u); };
    p.supportKr = layout_.pinKr ? d_.krStatic : unit(d_.kr);
    const double g = d_.gMin + std::clamp(x[k++], 0.0, 1.0) * (d_.gMax - d_.gMin);
    p.alpha = g * d_.alphaRef;
    p.beta = g * d_.betaRef;
    fx = fixed_;
    for (const Candidate* c : layout_.effects) {
      const double xe = std::clamp(x[k++], 0.0, 1.0);
      fx.push_back({c, effectFromX(xe, *c)});
    }
  }

  // Whitened IV residuals: S_rf over the fit band, weighted by the noise floor at the start
  // (chi-square terms: what the stages, BIC and the standard errors use). The fit itself
  // weighs them so while `liveNoise_` is false; see run().
  bool residuals(const double* x, double* out) const {
    ident::SubstructureParameters p;
    std::vector<Applied> fx;
    unpack(x, p, fx);
    try {
      std::shared_ptr<ident::ReducedSubstructure> keep;
      DynamicPrediction pred = d_.prediction(fx, p, keep);
      pred.predictNoise = liveNoise_;
      long n = 0;
      for (size_t r = 0; r < recs_.size(); ++r) {
        const ResidualSpectra s = d_.records[static_cast<size_t>(recs_[r])].spectra(pred, d_.lo, d_.hi);
        const Eigen::MatrixXd& w = weights_[r];
        for (Eigen::Index j = 0; j < s.Srf.rows(); ++j)
          for (Eigen::Index i = 0; i < s.Srf.cols(); ++i) {
            const double wi = liveNoise_ ? 1.0 / std::sqrt(std::max(s.Snn(j, i) * s.Sff[i] / s.nEff, 1e-300)) : w(j, i);
            out[n++] = s.Srf(j, i).real() * wi;
            out[n++] = s.Srf(j, i).imag() * wi;
          }
      }
      return true;
    } catch (const std::exception&) {
      return false;  // non-physical step: Ceres retries a shorter one
    }
  }

  // Weights 1 / sqrt(residualNoise) per channel and line, from the model at x: the noise
  // floor of each term, so that the cost is a chi-square. Fits from several starts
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
          for (Eigen::Index i = 0; i < w.cols(); ++i)
            // The noise of the term, not the start model's whole S_rr: a start far off (a
            // baseline on its bound) would otherwise de-weight the lines where it is wrong.
            w(j, i) = 1.0 / std::sqrt(std::max(residualNoise(s, j, i), 1e-300));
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
    opt.max_num_iterations = d_.fitIterations;
    opt.function_tolerance = 1e-6;
    opt.parameter_tolerance = 1e-6;
    opt.max_num_line_search_step_size_iterations = 0;
    opt.logging_type = ceres::SILENT;
    ceres::Solver::Summary sum;
    // E|S_rf|^2 = |E S_rf|^2 + Var(S_rf): with fixed weights the second part still depends
    // on the model through the noise it passes from the inputs, and minimising it draws the
    // fit to models that pass less. An effect that divides an input by its gain (a gyro's
    // low-pass) makes that part move with its own value: fixed weights left the low-pass
    // 12-14% low and the fixity 7-16% high at 5% noise (docs/studies/
    // sensor-dynamics-bias-session15.md). Such fits weigh each term by its noise predicted
    // at the current model (ResidualSpectra::Snn), so that every term's noise part is one
    // whatever the model: the sample maximum-likelihood weighting of errors-in-variables
    // frequency-domain identification. Not for the others: with the model wrong (the
    // baseline without the effect) that weighting can trade fit for passed noise, which
    // moved the baseline's fixity by up to 30% and broke a null case.
    liveNoise_ = noiseWeighted_;
    ceres::Solve(opt, &problem, &sum);
    liveNoise_ = false;
    FitResult fr;
    std::vector<Applied> fx;
    unpack(x0.data(), fr.p, fx);
    for (size_t e = 0; e < layout_.effects.size(); ++e) fr.effectValues.push_back(fx[fixed_.size() + e].value);
    if (noiseWeighted_) {  // the chi-square of the start's weights, as for every other fit
      Eigen::VectorXd r(count_);
      fr.chi2 = residuals(x0.data(), r.data()) ? r.squaredNorm() : 2.0 * sum.final_cost;
    } else {
      fr.chi2 = 2.0 * sum.final_cost;
    }
    fr.residuals = count_;
    fr.ok = sum.IsSolutionUsable();
    fr.converged = fr.ok && sum.termination_type == ceres::CONVERGENCE;
    fr.iterations = static_cast<int>(sum.iterations.size()) - 1;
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
  bool noiseWeighted_ = false;      // a fitted effect scales an input's noise (Candidate::scalesInputNoise)
  mutable bool liveNoise_ = false;  // residuals() weighs by the predicted noise (during the solve)
};

std::vector<double> startVector(const Dynamic& d, const Layout& l, const ident::SubstructureParameters& p,
                                const std::vector<double>& effectStarts) {
  std::vector<double> x;
  if (!l.pinKr) x.push_back(std::clamp(toUnit(p.supportKr, d.kr), 0.0, 1.0));
  x.push_back(std::clamp((dampingScale(d, p) - d.gMin) / (d.gMax - d.gMin), 0.0, 1.0));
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
  if (!best.ok) throw NumericalError("no fit to the shaker records succeeded from any start (the model is non-physical at every one)");
  // Not reweighted at the solution: a wrong model's own floor de-weights the lines where it
  // is wrong, and the fits then wander to other minima (seen on a gyro low-pass case).
  return best;
}

double dampingScale(const Dynamic& d, const ident::SubstructureParameters& p) {
  return d.alphaRef > 0 ? p.alpha / d.alphaRef : p.beta / d.betaRef;
}

double dampingFloor(const Dynamic& d, const ident::SubstructureParameters& p) {
  double wrap = std::numeric_limits<double>::infinity();
  for (const InstrumentResidual& r : d.records) wrap = std::min(wrap, r.wrapSeconds());
  double g = 0.0;
  for (const double f : d.base->frequenciesHz(p)) {
    if (f < d.lo || f > d.hi) continue;
    const double w = 2.0 * std::numbers::pi * f, zetaRef = d.alphaRef / (2.0 * w) + 0.5 * d.betaRef * w;
    if (zetaRef > 0.0) g = std::max(g, kWrapDecays / (w * wrap) / zetaRef);
  }
  if (g >= d.gMax)
    throw InputError("session.json identification.unknowns",
                     "the damping bounds allow no damping at which the shaker records' substructure response decays within " + fmt(wrap) + " s (raise alpha.max or beta.max)");
  return g;
}

std::string convergenceNote(const FitResult& fit, const std::string& what) {
  if (fit.converged) return {};
  char b[200];
  std::snprintf(b, sizeof b, "%s: the fit stopped after %d iterations without converging (support_kr = %.6g N m/rad there)",
                what.c_str(), fit.iterations, fit.p.supportKr);
  return b;
}

GapSums dynamicGap(const Dynamic& d, const std::vector<int>& recs, const std::vector<Applied>& fx, const ident::SubstructureParameters& p) {
  std::shared_ptr<ident::ReducedSubstructure> keep;
  DynamicPrediction pred = d.prediction(fx, p, keep);
  pred.crossSpectra = true;
  GapSums g;
  for (int r : recs) {
    GapSums one;
    one.add(d.records[static_cast<size_t>(r)].spectra(pred, d.lo, d.hi), d.modelFormOf[static_cast<size_t>(r)]);
    g.add(one);
  }
  return g;
}

// The gap map (diagnosis_internal.h).
std::vector<MapCell> gapMap(const Dynamic& d, const std::vector<Applied>& fx, const ident::SubstructureParameters& p,
                            double bandWidth, double zSig, double minExcess, const std::vector<MapCell>* floors) {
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
      double num = 0, den = 0, fl = 0, form = 0, rr = 0, yy = 0, ss = 0, coh = 0;
      // The significance: each term over its own noise, against the J = 1 Hotelling
      // moments (the unweighted ratio is carried by the cell's resonance lines, as the
      // stage's was: GapSums).
      double t = 0, tMean = 0, tVar = 0;
      const double formShare = floors && cells.size() < floors->size() ? (*floors)[cells.size()].modelFormFloor : 0.0;
      long m = 0;
      for (size_t rec = 0; rec < all.size(); ++rec) {
        const ResidualSpectra& s = all[rec];
        const LineMoments lm = hotellingMoments(1, s.nEff);
        for (Eigen::Index i = 0; i < s.freqHz.size(); ++i) {
          if (s.freqHz[i] < lo || s.freqHz[i] >= hi) continue;
          num += std::norm(s.Srf(j, i));
          den += std::norm(s.Syf(j, i));
          const double noise = residualNoise(s, j, i);
          fl += noise;
          // This term's discretisation floor: its own, or a hypothesis's share of the
          // baseline cell's in proportion to the transfer energy.
          const double f = !fineAll.empty() ? std::norm(s.Srf(j, i) - fineAll[rec].Srf(j, i)) : formShare * std::norm(s.Syf(j, i));
          form += f;
          t += std::norm(s.Srf(j, i)) / std::max(noise + f, 1e-300);
          tMean += lm.mean, tVar += lm.variance;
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
      c.residualEnergy = yy > 0 ? rr / yy : 0.0;
      c.psdLogRatio = ss > 0 && yy > 0 ? std::log10(yy / ss) : 0.0;
      c.coherence = coh / static_cast<double>(m);
      // A hypothesis's map keeps the baseline's discretisation part of the floor.
      c.modelFormFloor = den > 0 ? form / den : 0.0;
      fl += form;
      c.noiseFloor = den > 0 ? fl / den : 0.0;
      c.significant = tVar > 0 && (t - tMean) / std::sqrt(tVar) > zSig && c.gap - c.noiseFloor >= minExcess;
      cells.push_back(c);
    }
  return cells;
}


}  // namespace spud::diag::detail
