#include "calibration/diagnosis/diagnosis_json.h"

namespace spud::diag {

using nlohmann::ordered_json;

namespace {

ordered_json cellJson(const MapCell& c) {
  return {{"stage", c.stage}, {"channel", c.channel}, {"band_hz", {c.loHz, c.hiHz}}, {"gap", c.gap},
          {"noise_floor", c.noiseFloor}, {"significant", c.significant}, {"residual_energy", c.residualEnergy},
          {"psd_log_ratio", c.psdLogRatio}, {"residual_coherence", c.coherence}};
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
                      {"band_hz", {r.location.loHz, r.location.hiHz}}, {"region", r.location.region}};
  base["support_kr_static"] = r.supportKrStatic;
  base["support_kr"] = r.supportKrBefore;
  base["records_support_kr"] = r.recordKr;
  base["records_support_kr_std_error"] = r.recordKrSe;
  base["support_kr_scatter"] = {{"chi2", r.krScatterChi2}, {"dof", r.krScatterDof}};
  ordered_json cands = ordered_json::array();
  for (const CandidateResult& c : r.candidates) {
    ordered_json j;
    j["effect"] = c.effect;
    if (!c.channel.empty()) j["channel"] = c.channel;
    const bool fitted = !c.fittedOn.empty();
    j["parameters"] = {{c.parameter, fitted ? ordered_json(c.value) : ordered_json(nullptr)}};
    j["std_errors"] = {{c.parameter, fitted ? ordered_json(c.stdError) : ordered_json(nullptr)}};
    j["unit"] = c.unit;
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
    j["bic"] = c.bic;
    j["bic_baseline"] = c.bicBaseline;
    j["support_kr_after"] = c.supportKrAfter;
    j["at_bound"] = c.atBound;
    j["warnings"] = c.warnings;
    cands.push_back(j);
  }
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
  return {{"baseline", base}, {"candidates", cands}, {"not_tested", nt}, {"verdict", verdict}, {"notes", r.notes}, {"warnings", r.allWarnings()}};
}

}  // namespace spud::diag
