// spudlab-cli diagnose: the sim-to-real gap diagnosis of a session (issue 8): where the
// model and the measurements disagree, which candidate effect explains it on held-out
// data, and how far the gap shrinks with it.
#include <chrono>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/command_registry.h"
#include "calibration/diagnosis/diagnosis.h"
#include "calibration/diagnosis/diagnosis_json.h"
#include "core/util/error.h"

namespace spud::cli {
namespace {

int runDiagnose(const CliArgs& args, std::ostream& out, std::ostream& /*err*/) {
  const auto t0 = std::chrono::steady_clock::now();
  if (args.positionals().size() != 1) throw UsageError{"give one session folder"};
  const Session s = readSession(args.positionals()[0]);
  diag::DiagnosisOptions o;
  o.effects = args.option("effects", "all");
  o.folds = static_cast<int>(args.integer("folds", 5));
  o.seed = static_cast<std::uint64_t>(args.integer("seed", 1));
  if (const auto list = args.option("records")) {
    std::stringstream in(*list);
    for (std::string item; std::getline(in, item, ',');) o.records.push_back(item);
  }
  o.jobs = static_cast<int>(args.integer("jobs", 1));
  o.minDynamicExcess = args.number("min-dynamic-excess", o.minDynamicExcess);
  if (!(o.minDynamicExcess >= 0.0 && o.minDynamicExcess < 1.0))
    throw UsageError{"--min-dynamic-excess is a fraction of the force-to-response transfer energy, from 0 up to (not including) 1"};
  const diag::DiagnosisReport r = diag::diagnose(s, o);
  auto doc = diag::diagnosisJson(r);
  doc["options"] = {{"effects", o.effects}, {"folds", o.folds}, {"seed", o.seed}, {"band_width_hz", o.bandWidthHz},
                    {"significance_z", o.significanceZ}, {"min_dynamic_excess", o.minDynamicExcess},
                    {"min_shrink_pct", o.minShrinkPct}};
  doc["elapsed_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (args.flag("json")) {
    out << doc.dump(2) << "\n";
    return 0;
  }
  out << "Stages:\n";
  for (const auto& g : r.stages) {
    if (g.measurements == 0) {
      out << "  " << g.stage << ": no data\n";
      continue;
    }
    out << "  " << g.stage << ": " << (g.significant ? "GAP" : "at the noise floor") << " (z = " << g.z << ")\n";
    for (const auto& d : g.details) out << "    " << d << "\n";
  }
  if (!r.location.region.empty()) out << "Gap located: " << r.location.region << "\n";
  if (!r.location.explainedAt.empty()) out << "Explained at: " << r.location.explainedAt << "\n";
  out << "Candidates (best first):\n";
  for (const auto& c : r.candidates) {
    out << "  " << c.name() << ": ";
    if (c.fittedOn.empty()) {
      out << "not fitted (" << (c.checkedOn.empty() ? "no data" : c.checkedOn.front()) << ")\n";
      continue;
    }
    out << c.parameter << " = " << c.value << " " << c.unit << ", held-out shrink " << c.heldoutShrinkPct << "%"
        << (c.significant ? " (significant)" : "") << (c.atBound.empty() ? "" : " (at a search bound)") << "\n";
  }
  for (const auto& n : r.notTested) out << "  " << n.effect << ": not tested: " << n.reason << "\n";
  if (!r.pairs.empty()) out << "Pairs (the best candidate left a stage's gap open; best first):\n";
  for (const auto& p : r.pairs) {
    out << "  " << p.name() << ": ";
    for (const diag::EffectFit& e : std::vector<diag::EffectFit>{p.first(), p.also.front()})
      out << e.name() << " " << e.parameter << " = " << e.value << " " << e.unit << ", ";
    out << "held-out shrink " << p.heldoutShrinkPct << "%" << (p.beatsSingle ? " (explains more than " + p.first().name() + " alone)" : "")
        << (p.atBound.empty() ? "" : " (at a search bound)") << "\n";
  }
  out << "Verdict: " << r.verdict.sentence << "\n";
  return 0;
}

const bool registered = registerCommand(
    {"diagnose", "sim-to-real gap diagnosis: where the model disagrees, which effect explains it, held-out shrink",
     "diagnose SESSION [--effects all|name,...] [--folds K] [--seed S] [--records F1,F2,...] [--jobs J] [--min-dynamic-excess F] [--json]",
     {"json"}, {"effects", "folds", "seed", "jobs", "records", "min-dynamic-excess"}, &runDiagnose});

}  // namespace
}  // namespace spud::cli
