// One hypothesis of the diagnosis: the session's model plus one candidate effect, or two
// (a greedy pair), fitted where the effects are visible and checked on what no fit saw:
// held-out shaker records (k-fold), static and impact measurements each predicted from a
// fit to the others, and the stages the fitted effects change but were never fitted to.
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "calibration/diagnosis/diagnosis_internal.h"

namespace spud::diag::detail {

std::vector<int> complement(int n, const std::vector<int>& held) {
  std::vector<int> out;
  for (int i = 0; i < n; ++i)
    if (std::find(held.begin(), held.end(), i) == held.end()) out.push_back(i);
  return out;
}

const StageGap& Baseline::stage(Stage st) const {
  for (const StageGap& g : stages)
    if (g.stage == toString(st)) return g;
  throw std::logic_error(std::string("diagnosis baseline without the ") + toString(st) + " stage");
}

namespace {

// A hypothesis's total after: every stage counts, at its held-out value where the
// hypothesis changes it, at the baseline where it does not. The shrink is the mean over
// the stages whose baseline gap is significant of 1 - z_after / z_before: each such stage
// weighs the same, so that closing the impact stage's gap (its peaks are known to 1e-5,
// its z runs to 1e8) cannot hide one the hypothesis leaves open. A stage at its floor
// that the hypothesis's prediction takes above the significance level joins the mean with
// z_after / zSig: held-out data it breaks count against it.
void totals(const Baseline& b, CandidateResult& cr) {
  const double zSig = b.options->significanceZ;
  double before = 0.0, after = 0.0, ratios = 0.0;
  int significant = 0;
  for (const StageGap& g : b.stages) {
    const auto it = cr.stageZAfter.find(g.stage);
    const double za = std::max(0.0, it == cr.stageZAfter.end() ? g.z : it->second);
    before += std::max(0.0, g.z);
    after += za;
    if (g.significant) ratios += za / g.z, ++significant;
    else if (za > zSig && za > g.z + zSig) ratios += za / zSig, ++significant;
  }
  cr.heldoutBefore = before;
  cr.heldoutGap = after;
  cr.heldoutShrinkPct = significant ? 100.0 * (1.0 - ratios / significant) : before > 0.0 ? 100.0 * (1.0 - after / before) : 0.0;
}

// The static and impact stages with data that any of the effects changes.
std::vector<Stage> rigStagesOf(const std::vector<const Candidate*>& cs, const StageData& sd) {
  std::vector<Stage> out;
  for (Stage st : {Stage::Static, Stage::Impact})
    if (hasData(st, sd) && std::any_of(cs.begin(), cs.end(), [st](const Candidate* c) { return c->affects(st); })) out.push_back(st);
  return out;
}

// Every combination of one start value per effect, the first effect's varying slowest.
std::vector<std::vector<double>> combinations(const std::vector<std::vector<double>>& perEffect) {
  std::vector<std::vector<double>> out{{}};
  for (const std::vector<double>& values : perEffect) {
    std::vector<std::vector<double>> next;
    for (const std::vector<double>& head : out)
      for (double v : values) {
        next.push_back(head);
        next.back().push_back(v);
      }
    out = std::move(next);
  }
  return out;
}

std::vector<Applied> appliedOf(const std::vector<const Candidate*>& cs, const std::vector<double>& values) {
  std::vector<Applied> out;
  for (size_t i = 0; i < cs.size(); ++i) out.push_back({cs[i], values[i]});
  return out;
}

CandidateResult named(const std::vector<const Candidate*>& cs) {
  CandidateResult cr;
  cr.effect = cs[0]->effect, cr.channel = cs[0]->channel, cr.parameter = cs[0]->parameter, cr.unit = cs[0]->unit;
  for (size_t i = 1; i < cs.size(); ++i) cr.also.push_back({cs[i]->effect, cs[i]->channel, cs[i]->parameter, cs[i]->unit});
  return cr;
}

CandidateResult evaluate(const Baseline& b, const std::vector<const Candidate*>& cs, const AnchorStart* anchor, bool rigStagesFirst) {
  const Session& s = *b.session;
  const DiagnosisOptions& o = *b.options;
  const StageData& sd = *b.stageData;
  const Dynamic& dyn = *b.dynamic;
  const int K = static_cast<int>(b.folds.size()), nrec = b.haveDynamic ? b.records() : 0;
  const bool pair = cs.size() > 1;
  CandidateResult cr = named(cs);
  auto store = [&](const Candidate* c, double v, double se) {
    const size_t i = static_cast<size_t>(std::find(cs.begin(), cs.end(), c) - cs.begin());
    if (i == 0) cr.value = v, cr.stdError = se;
    else cr.also[i - 1].value = v, cr.also[i - 1].stdError = se;
  };
  // Every effect at its fitted value, in cs's order.
  auto fitted = [&] {
    std::vector<Applied> out{{cs[0], cr.value}};
    for (size_t i = 1; i < cs.size(); ++i) out.push_back({cs[i], cr.also[i - 1].value});
    return out;
  };
  // How a parameter is named in atBound: a pair has two, possibly of the same name.
  auto label = [&](const Candidate& c) { return pair ? c.name() + "." + c.parameter : c.parameter; };
  auto markIfAtBound = [&](const Candidate& c, double v) {
    const double xe = effectToX(v, c);
    if (xe < 0.005 || xe > 0.995) cr.atBound.push_back(label(c));
  };
  std::map<std::string, bool> openAt;  // stages the hypothesis was checked on: still significant after it

  const std::vector<Stage> rigStages = rigStagesOf(cs, sd);
  const bool channelEffect = std::any_of(cs.begin(), cs.end(), [](const Candidate* c) { return !c->channel.empty(); });
  if (!b.haveDynamic && channelEffect) {
    cr.validated = false;
    cr.checkedOn.push_back("none: the session has no shaker records");
    return cr;
  }
  // The effects the shaker records see are fitted to them; the others to the static and
  // impact tests, with the first ones held at their fitted values. `rigStagesFirst` turns
  // this round for the rig changes those tests can fit (canFitRigStagesFirst): they are
  // fitted to the static and impact tests, and the shaker records then fit the session's
  // unknowns, and any effect only they see (a channel's), with them held there, so that
  // they check the rig change instead of trading it against support_kr.
  std::vector<const Candidate*> dynFx, rigFx;
  for (const Candidate* c : cs)
    (c->affects(Stage::Dynamic) && b.haveDynamic && !(rigStagesFirst && canFitRigStagesFirst(b, *c)) ? dynFx : rigFx).push_back(c);
  const bool shakerStage = b.haveDynamic && std::any_of(cs.begin(), cs.end(), [](const Candidate* c) { return c->affects(Stage::Dynamic); });
  // The stages the rig-side effects are fitted to.
  const std::vector<Stage> rigFitStages = rigFx.empty() ? std::vector<Stage>{} : rigStagesOf(rigFx, sd);
  cr.supportKrAfter = b.all.p.supportKr;
  if (!rigFx.empty() && rigFitStages.empty()) {
    cr.validated = false;
    cr.checkedOn.push_back("none: no data of the stages it changes");
    return cr;
  }
  std::vector<double> rigValues;
  std::vector<Applied> heldInShakerFit;  // effects the shaker fits hold at their static/impact fit
  if (rigStagesFirst) {
    rigValues = fitRigEffects(s, rigFx, rigFitStages, sd, std::nullopt, {});
    heldInShakerFit = appliedOf(rigFx, rigValues);
  }
  auto withHeld = [&](const std::vector<Applied>& fitted) {
    std::vector<Applied> all = heldInShakerFit;
    all.insert(all.end(), fitted.begin(), fitted.end());
    return all;
  };
  std::vector<Applied> dynApplied;

  if (shakerStage) {
    const bool pin = std::any_of(dynFx.begin(), dynFx.end(), [](const Candidate* c) { return c->pinsSupportKr; });
    const Layout l{pin, dynFx};
    // Per effect, its starts: a pair's first effect from its own single fit; otherwise the
    // library's start (no effect), the middle of its range and, for a rig change the static
    // or impact tests see, its fit to them: a wrong model's cost has more than one minimum,
    // and those tests often pin the effect where the shaker band trades it against
    // support_kr. The start does not hold it there: the stages stay held out.
    bool rigStart = false;
    std::vector<std::vector<double>> perEffect;
    for (const Candidate* c : dynFx) {
      if (anchor && anchor->effect == c) {
        perEffect.push_back({anchor->value});
        continue;
      }
      perEffect.push_back({c->start, effectFromX(0.5, *c)});
      const std::vector<Stage> own = rigStagesOf({c}, sd);
      if (c->channel.empty() && !own.empty() && !informativeMeasurements(s, *c, own, sd).empty()) {
        perEffect.back().push_back(fitRigEffect(s, *c, own, sd));
        rigStart = true;
      }
    }
    const std::vector<std::vector<double>> effectStarts = combinations(perEffect);
    const bool anchorIsDynamic = anchor && std::find(dynFx.begin(), dynFx.end(), anchor->effect) != dynFx.end();
    // That rig start comes with support_kr at the spring test's value and the session's
    // damping: the hypothesis the static and impact tests point to, where the baseline's kr
    // and damping absorbed the effect. Held at its static/impact fit, the effect starts
    // there first: the fits' weights come from the first start, and the baseline's (kr or
    // damping on a bound, say) is far from that hypothesis. A pair also starts from its
    // first effect's fixity.
    auto startsFrom = [&](const ident::SubstructureParameters& p) {
      std::vector<ident::SubstructureParameters> out{p};
      if ((rigStart || rigStagesFirst) && !pin && dyn.krStatic > dyn.kr.min && dyn.krStatic < dyn.kr.max) {
        out.push_back(p);
        out.back().supportKr = dyn.krStatic;
        out.back().alpha = dyn.alphaRef, out.back().beta = dyn.betaRef;
        if (rigStagesFirst) std::swap(out.front(), out.back());
      }
      if (anchorIsDynamic && !pin) {
        out.push_back(p);
        out.back().supportKr = anchor->supportKr;
      }
      return out;
    };
    std::vector<int> allRecs(static_cast<size_t>(nrec));
    for (int r = 0; r < nrec; ++r) allRecs[static_cast<size_t>(r)] = r;
    GapSums held;
    double train = 0.0;
    for (int f = 0; f < K; ++f) {
      const auto trainRecs = complement(nrec, b.folds[static_cast<size_t>(f)]);
      const FitResult fr = fitDynamic(dyn, trainRecs, l, heldInShakerFit, startsFrom(b.fold[static_cast<size_t>(f)].p), effectStarts);
      if (const std::string n = convergenceNote(fr, cr.name() + ", fold " + std::to_string(f + 1)); !n.empty()) cr.warnings.push_back(n);
      train += fr.chi2 / static_cast<double>(fr.residuals);
      held.add(dynamicGap(dyn, b.folds[static_cast<size_t>(f)], withHeld(appliedOf(dynFx, fr.effectValues)), fr.p));
      b.stepDone(cr.name() + ": fold " + std::to_string(f + 1) + " of " + std::to_string(K));
    }
    const FitResult all = fitDynamic(dyn, allRecs, l, heldInShakerFit, startsFrom(b.all.p), effectStarts);
    if (const std::string n = convergenceNote(all, cr.name() + ", every record"); !n.empty()) cr.warnings.push_back(n);
    for (size_t e = 0; e < dynFx.size(); ++e) store(dynFx[e], all.effectValues[e], e < all.effectSe.size() ? all.effectSe[e] : 0.0);
    dynApplied = appliedOf(dynFx, all.effectValues);
    cr.supportKrAfter = all.p.supportKr;
    auto near = [](double v, double lo, double hi) { return std::abs(v - lo) <= 0.005 * (hi - lo) || std::abs(v - hi) <= 0.005 * (hi - lo); };
    // support_kr on a bound ranks the hypothesis down when the records determine it there
    // (pushed outside the plausible range); one they leave undetermined (a standard error
    // beyond a quarter of the range: a soft pivot hides the rotational spring) is a warning.
    if (!pin && near(all.p.supportKr, dyn.kr.min, dyn.kr.max)) {
      if (all.krSe > 0.0 && all.krSe < 0.25 * (dyn.kr.max - dyn.kr.min))
        cr.atBound.push_back("support_kr");
      else
        cr.warnings.push_back(cr.name() + ": support_kr ends on its search bound (" + fmt(all.p.supportKr) + " N m/rad) with a standard error of " +
                              fmt(all.krSe) + " N m/rad: with this effect the shaker records do not determine it");
    }
    for (size_t e = 0; e < dynFx.size(); ++e) markIfAtBound(*dynFx[e], all.effectValues[e]);
    cr.trainGap = train / K;
    const double n = static_cast<double>(all.residuals);
    cr.bic = n * std::log(all.chi2 / n) + l.size() * std::log(n);
    cr.bicBaseline = n * std::log(b.all.chi2 / n) + Layout{}.size() * std::log(n);
    std::string shakerFitted;
    for (const Candidate* c : dynFx) shakerFitted += ", " + c->name();
    cr.fittedOn.push_back(rigStagesFirst ? "dynamic (support_kr and damping" + shakerFitted + ")" : "dynamic");
    cr.checkedOn.push_back("dynamic (" + std::to_string(K) + "-fold held-out records" +
                           (rigStagesFirst ? ", " + rigFx.front()->name() + " held at its static/impact fit)" : ")"));
    cr.stageZBefore["dynamic"] = b.stage(Stage::Dynamic).z;
    cr.stageZAfter["dynamic"] = held.medianZ();
    openAt["dynamic"] = held.medianZ() > o.significanceZ && held.gap() - held.noiseFloor() >= o.minDynamicExcess;
    if (sd.springKr) {
      cr.stageZBefore["fixity"] = fixityStage(b.all.p.supportKr, b.all.krSe, sd, o.significanceZ).z;
      // A hypothesis that holds support_kr at the spring test's value agrees with it by
      // construction: its check is whether the shaker records then fit (the dynamic stage).
      if (!pin) {
        const StageGap fx = fixityStage(all.p.supportKr, all.krSe, sd, o.significanceZ);
        cr.stageZAfter["fixity"] = fx.z;
        openAt["fixity"] = fx.significant;
      } else {
        cr.stageZAfter["fixity"] = cr.stageZBefore["fixity"];
      }
    }
    cr.mapAfter = gapMap(dyn, withHeld(dynApplied), all.p, o.bandWidthHz, o.significanceZ, o.minDynamicExcess, &b.map);
  }

  if (!rigFx.empty()) {
    const std::vector<double> v = rigStagesFirst ? rigValues : fitRigEffects(s, rigFx, rigFitStages, sd, std::nullopt, dynApplied);
    const std::vector<double> se = rigEffectStdErrors(s, rigFx, v, rigFitStages, sd, dynApplied);
    for (size_t i = 0; i < rigFx.size(); ++i) store(rigFx[i], v[i], se[i]), markIfAtBound(*rigFx[i], v[i]);
    for (Stage st : rigFitStages) cr.fittedOn.push_back(toString(st));
    // Leave one measurement out: each measurement the effects change is predicted by a fit
    // to the others (a static sway from the impact frequencies, one mode from the other
    // modes and the sway), so that an effect is checked within a stage too.
    std::vector<Measurement> informative;
    for (const Candidate* c : rigFx)
      for (const Measurement& m : informativeMeasurements(s, *c, rigFitStages, sd))
        if (std::none_of(informative.begin(), informative.end(), [&](const Measurement& k) { return k.stage == m.stage && k.index == m.index; }))
          informative.push_back(m);
    if (informative.size() >= 2) {
      const RigSpec withDynamic = rigWith(s, dynApplied);
      std::map<Stage, StageResiduals> held;
      for (Stage st : rigFitStages) held[st] = residualsOf(st, withDynamic, sd);
      for (const Measurement& m : informative) {
        std::vector<Applied> fx = dynApplied;
        const std::vector<double> loo = fitRigEffects(s, rigFx, rigFitStages, sd, m, dynApplied, &v);
        for (const Applied& a : appliedOf(rigFx, loo)) fx.push_back(a);
        const StageResiduals pred = residualsOf(m.stage, rigWith(s, fx), sd);
        // Studentised: the prediction carries the others' uncertainty about the effects
        // (a mode that alone pins a sensor mass is no check of it when the rest barely move).
        const double wider = predictionInflation(s, rigFx, loo, rigFitStages, sd, m, dynApplied);
        StageResiduals& h = held[m.stage];
        h.r[m.index] = pred.r[m.index] / wider, h.practical[m.index] = pred.practical[m.index] / wider;
        h.details[m.index] = pred.details[m.index] + (std::isfinite(wider) ? " [held out: predicted from the others to +-" + fmt(wider) + " times its own error]"
                                                                            : " [held out: the others do not determine the effect]");
      }
      for (Stage st : rigFitStages) {
        const StageGap g = stageFrom(st, held[st], o.significanceZ);
        cr.stageZBefore[toString(st)] = b.stage(st).z;
        cr.stageZAfter[toString(st)] = g.z;
        openAt[toString(st)] = g.significant;
        cr.checkedOn.push_back(std::string(toString(st)) + " (each measurement predicted from a fit to the others)");
      }
    } else {
      cr.validated = shakerStage;
      cr.checkedOn.push_back(informative.empty() ? std::string("none: no measurement changes with it")
                                                 : "none: only one measurement changes with it (" +
                                                       measurementName(informative[0], s.rig, sd) + ")");
    }
    if (!shakerStage) {
      const RigSpec rig = rigWith(s, fitted());
      double chi2 = 0.0, chi2b = 0.0;
      int n = 0;
      for (Stage st : rigFitStages) {
        const StageGap g = stageOf(st, rig, sd, o.significanceZ);
        chi2 += g.gap * g.measurements, n += g.measurements;
        chi2b += b.stage(st).gap * g.measurements;
      }
      cr.trainGap = n ? chi2 / n : 0.0;
      cr.bic = chi2 + static_cast<double>(rigFx.size()) * std::log(std::max(n, 1));
      cr.bicBaseline = chi2b;
    }
  }
  // Stages the fits never saw, predicted with the fitted values.
  const RigSpec predicted = rigWith(s, fitted());
  for (Stage st : rigStages) {
    if (std::find(rigFitStages.begin(), rigFitStages.end(), st) != rigFitStages.end()) continue;
    const StageGap g = stageOf(st, predicted, sd, o.significanceZ);
    cr.stageZBefore[toString(st)] = b.stage(st).z;
    cr.stageZAfter[toString(st)] = g.z;
    openAt[toString(st)] = g.significant;
    cr.checkedOn.push_back(std::string(toString(st)) + " (never fitted)");
  }
  totals(b, cr);
  for (const StageGap& g : b.stages) {
    const auto it = openAt.find(g.stage);
    if (it == openAt.end() ? g.significant : it->second) cr.openAfter.push_back(g.stage);
  }
  if (cr.heldoutBefore > o.significanceZ && !cr.stageZAfter.empty()) {
    // An effect whose parameter ends on a search bound is never claimed: at one end the
    // effect has vanished (a rigid pivot: what shrinks is then only support_kr's standard
    // error, widened by the extra unknown), at the other it pushes past what is plausible.
    const bool parameterAtBound = std::any_of(cs.begin(), cs.end(), [&](const Candidate* c) {
      return std::find(cr.atBound.begin(), cr.atBound.end(), label(*c)) != cr.atBound.end();
    });
    // Nor one whose parameter the shaker records do not tell from no effect: a delay or a
    // sensor offset (zero when absent) within two standard errors of zero. (A sensor offset
    // of 0.65 +- 0.65 mm once "explained" a fixity the damping law had biased by 2%.)
    cr.significant = cr.validated && !parameterAtBound && cr.heldoutBefore - cr.heldoutGap > o.significanceZ &&
                     cr.heldoutShrinkPct >= o.minShrinkPct;
    for (size_t i = 0; i < cs.size() && cr.significant; ++i) {
      const EffectFit e = i == 0 ? cr.first() : cr.also[i - 1];
      if (!cs[i]->logScale && cs[i]->start == 0.0 && e.stdError > 0.0 && std::abs(e.value) < 2.0 * e.stdError) {
        cr.significant = false;
        cr.warnings.push_back(cr.name() + ": not claimed, " + e.parameter + " = " + fmt(e.value) + " +- " + fmt(e.stdError) + " " + e.unit +
                              " is within two standard errors of no effect");
      }
    }
  } else {
    cr.heldoutShrinkPct = 0.0;
    cr.validated = false;
    cr.checkedOn.push_back("(no significant gap, or no held-out data it can change)");
  }
  return cr;
}

}  // namespace

bool canFitRigStagesFirst(const Baseline& b, const Candidate& c) {
  if (!b.haveDynamic || !c.channel.empty() || !c.affects(Stage::Dynamic)) return false;
  const std::vector<Stage> own = rigStagesOf({&c}, *b.stageData);
  return !own.empty() && informativeMeasurements(*b.session, c, own, *b.stageData).size() >= 2;
}

CandidateResult evaluateHypothesis(const Baseline& b, const std::vector<const Candidate*>& cs, const AnchorStart* anchor,
                                   bool rigStagesFirst) {
  try {
    return evaluate(b, cs, anchor, rigStagesFirst);
  } catch (const NumericalError& e) {
    // A hypothesis the model cannot be fitted with (every start non-physical: a soft pivot
    // with no support spring left) is reported as such; the others still stand.
    CandidateResult cr = named(cs);
    cr.validated = false;
    cr.supportKrAfter = b.all.p.supportKr;
    cr.checkedOn.push_back(std::string("none: ") + e.what());
    cr.warnings.push_back(cr.name() + ": not evaluated, " + e.what());
    return cr;
  }
}

}  // namespace spud::diag::detail
