#include "calibration/diagnosis/diagnosis_json.h"

namespace spud::diag {

using nlohmann::ordered_json;

namespace {

ordered_json cellJson(const MapCell& c) {
  return {{"stage", c.stage}, {"channel", c.channel}, {"band_hz", {c.loHz, c.hiHz}}, {"gap", c.gap},
          {"noise_floor", c.noiseFloor}, {"model_form_floor", c.modelFormFloor}, {"significant", c.significant}, {"residual_energy", c.residualEnergy},
          {"psd_log_ratio", c.psdLogRatio}, {"residual_coherence", c.coherence}};
}

// A single effect's parameters are keyed by the parameter's name ("kr"); a pair's by
// effect and parameter ("leg_hull_joint.kr"), as both may have the same one.
ordered_json candidateJson(const CandidateResult& c) {
  ordered_json j;
  const bool fitted = !c.fittedOn.empty();
  std::vector<EffectFit> parts{c.first()};
  parts.insert(parts.end(), c.also.begin(), c.also.end());
  j["effect"] = c.also.empty() ? c.effect : c.name();
  if (!c.channel.empty() && c.also.empty()) j["channel"] = c.channel;
  ordered_json params = ordered_json::object(), errors = ordered_json::object(), effects = ordered_json::array();
  for (const EffectFit& e : parts) {
    const std::string key = c.also.empty() ? e.parameter : e.name() + "." + e.parameter;
    params[key] = fitted ? ordered_json(e.value) : ordered_json(nullptr);
    errors[key] = fitted ? ordered_json(e.stdError) : ordered_json(nullptr);
    ordered_json one{{"effect", e.effect}, {"parameter", e.parameter}, {"unit", e.unit}};
    if (!e.channel.empty()) one["channel"] = e.channel;
    one["value"] = params[key];
    one["std_error"] = errors[key];
    effects.push_back(one);
  }
  j["parameters"] = params;
  j["std_errors"] = errors;
  j["unit"] = c.unit;
  if (!c.also.empty()) j["effects"] = effects;
  j["fitted_on"] = c.fittedOn;
  j["checked_on"] = c.checkedOn;
  j["train_gap"] = c.trainGap;
  j["heldout_gap"] = c.heldoutGap;
  j["heldout_gap_before"] = c.heldoutBefore;
  j["heldout_shrink_pct"] = c.heldoutShrinkPct;
  j["significant"] = c.significant;
  j["validated"] = c.validated;
  j["stage_z_before"] = c.stageZBefore;
  j["stage_z_after"] = c.stageZAfter;
  j["open_after"] = c.openAfter;
  if (!c.also.empty()) j["beats_single"] = c.beatsSingle;
  j["bic"] = c.bic;
  j["bic_baseline"] = c.bicBaseline;
  j["support_kr_after"] = c.supportKrAfter;
  j["at_bound"] = c.atBound;
  j["warnings"] = c.warnings;
  return j;
}

}  // namespace

ordered_json diagnosisJson(const DiagnosisReport& r) {
  ordered_json stages = ordered_json::object();
  for (const StageGap& g : r.stages)
    stages[g.stage] = {{"measurements", g.measurements}, {"gap", g.gap}, {"noise_floor", g.noiseFloor}, {"z", g.z},
                       {"significant", g.significant}, {"details", g.details}};
  ordered_json map = ordered_json::array();
  for (const MapCell& c : r.map) map.push_back(cellJson(c));
  ordered_json base;
  base["gap"] = r.dynamicGap;
  base["noise_floor"] = r.dynamicFloor;
  base["stages"] = stages;
  base["map"] = map;
  base["location"] = {{"stage", r.location.stage}, {"channels", r.location.channels},
                      {"band_hz", {r.location.loHz, r.location.hiHz}}, {"region", r.location.region},
                      {"explained_at", r.location.explainedAt}};
  base["support_kr_static"] = r.supportKrStatic;
  base["support_kr"] = r.supportKrBefore;
  base["support_kr_std_error"] = r.supportKrBeforeStdError;
  base["alpha"] = r.alphaBefore;
  base["beta"] = r.betaBefore;
  base["damping_scale_floor"] = r.dampingScaleFloor;
  base["records_support_kr"] = r.recordKr;
  base["records_support_kr_std_error"] = r.recordKrSe;
  base["support_kr_scatter"] = {{"chi2", r.krScatterChi2}, {"dof", r.krScatterDof}};
  ordered_json cands = ordered_json::array(), pairs = ordered_json::array();
  for (const CandidateResult& c : r.candidates) cands.push_back(candidateJson(c));
  for (const CandidateResult& c : r.pairs) pairs.push_back(candidateJson(c));
  ordered_json nt = ordered_json::array();
  for (const NotTested& n : r.notTested) nt.push_back({{"effect", n.effect}, {"reason", n.reason}});
  const auto& v = r.verdict;
  ordered_json verdict{{"effect", v.effect},
                       {"sentence", v.sentence},
                       {"revealing_stage", v.revealingStage},
                       {"heldout_shrink_pct", v.heldoutShrinkPct},
                       {"support_kr_before", v.supportKrBefore},
                       {"support_kr_after", v.supportKrAfter},
                       {"equally_likely", v.equallyLikely}};
  verdict["discriminating_measurement"] = v.discriminatingMeasurement ? ordered_json(*v.discriminatingMeasurement) : ordered_json(nullptr);
  return {{"baseline", base}, {"candidates", cands}, {"pairs", pairs}, {"not_tested", nt}, {"verdict", verdict}, {"notes", r.notes}, {"warnings", r.allWarnings()}};
}

}  // namespace spud::diag
