// spudlab-cli identify: substructural identification of the instrumented leg's support
// fixity (and Rayleigh damping) from the session's shaker records, record by record, in
// the time or the frequency domain (issue 6).
#include <chrono>
#include <filesystem>
#include <map>
#include <cmath>
#include <limits>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "acquisition/substructure/substructure_records.h"
#include "app/cli/command_registry.h"
#include "app/cli/commands/session_source.h"
#include "core/dsp/quantisation.h"
#include "core/identification/identify.h"
#include "core/session/session_model.h"
#include "core/util/atomic_file.h"
#include "core/util/content_hash.h"
#include "core/util/error.h"

namespace spud::cli {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json paramsJson(const ident::SubstructureParameters& p) {
  return {{"support_kr", p.supportKr}, {"alpha", p.alpha}, {"beta", p.beta}};
}

// Each channel's PSD around the substructure's in-band modes against its own quantisation
// floor (thesis trap 3, errors in variables): where the interface inputs are only a few dB
// above it, their noise passes through the resonance of the simulated transfer and the fit
// answers with more damping. Warns below 20 dB on an interface channel.
json quantisationCheck(const ident::SubstructureRecord& rec, const std::vector<acq::RecordedChannel>& recorded,
                       const std::vector<double>& modes, const IdentificationSpec& id, json& warnings, std::ostream& err) {
  json out = json::object();
  const Eigen::Index first = static_cast<Eigen::Index>(std::llround(id.skipSeconds * rec.sampleRate));
  const Eigen::Index n = std::min<Eigen::Index>(id.samples, rec.interface.cols()) - first;
  if (modes.empty() || n < 1024) return out;
  for (size_t c = 0; c < recorded.size(); ++c) {
    const Eigen::VectorXd x = recorded[c].values.segment(first, n);
    const double step = dsp::quantisationStep(recorded[c].values);
    if (!(step > 0.0)) continue;  // not on a grid: nothing to say
    double worst = std::numeric_limits<double>::infinity();
    for (double fm : modes) worst = std::min(worst, dsp::snrAboveQuantisationDb(x, rec.sampleRate, step, 0.98 * fm, 1.02 * fm));
    if (!std::isfinite(worst)) continue;
    out[recorded[c].channel] = worst;
    if (c < 3 && worst < 20.0) {
      std::ostringstream m;
      m << rec.label << ": around the substructure mode at " << std::llround(modes.front()) << " Hz the interface channel "
        << recorded[c].channel << " is only " << std::llround(worst)
        << " dB above its quantisation floor; the noise on the interface inputs biases the identified damping upward (and "
           "support_kr in the time domain). Use a finer vertical range or band-pass the channel before the scope.";
      warnings.push_back(m.str());
      err << "warning: " << m.str() << "\n";
    }
  }
  return out;
}

int runIdentify(const CliArgs& args, std::ostream& out, std::ostream& err) {
  const auto t0 = std::chrono::steady_clock::now();
  if (args.positionals().size() != 1) throw UsageError{"give one session folder"};
  const Session s = readSession(args.positionals()[0]);
  if (!s.identification) throw InputError("session.json", "the session has no identification block");
  const IdentificationSpec& id = *s.identification;
  const SubstructureSpec& ss = id.substructure;
  const std::string domain = args.option("domain", "time");
  if (domain != "time" && domain != "frequency") throw UsageError{"--domain must be time or frequency"};
  const std::string optimizer = args.option("optimizer", "ssrm");
  if (optimizer != "ssrm") throw UsageError{"--optimizer: only ssrm (SSRM over iGAMAS) is available"};

  // Everything is checked before any computation.
  std::vector<ident::Unknown> unknowns;
  for (const UnknownBounds& b : id.unknowns) unknowns.push_back({b.name, b.min, b.max});
  ident::validateUnknowns(unknowns);
  const acq::SubstructureSensors plan = acq::planSubstructureSensors(s);
  const FrameModel model = buildSessionModel(s);
  const ident::ReducedSubstructure reduced(model, ss.leg, ss.interfaceHeight, acq::internalOutputs(s, plan));

  std::set<std::string> wanted;
  if (const auto list = args.option("records")) {
    std::stringstream in(*list);
    for (std::string item; std::getline(in, item, ',');) wanted.insert(item);
  }
  std::vector<size_t> chosen;
  std::string labels;
  for (size_t i = 0; i < s.dynamicTests.size(); ++i) {
    labels += (labels.empty() ? "" : ", ") + s.dynamicTests[i].label;
    if (wanted.empty() || wanted.count(s.dynamicTests[i].label)) chosen.push_back(i);
  }
  for (const std::string& w : wanted) {
    bool found = false;
    for (const DynamicTestSpec& t : s.dynamicTests) found |= t.label == w;
    if (!found) throw InputError("--records", "no shaker record labelled '" + w + "' (the session has " + (labels.empty() ? "none" : labels) + ")");
  }
  if (chosen.empty()) throw InputError("session.json dynamic_tests", "the session has no shaker record to identify");

  ident::SubstructureParameters start;
  start.supportKr = s.rig.legs[ss.leg].support.kr.value_or(0.0);
  if (s.rig.damping.type == DampingSpec::Type::Rayleigh) start.alpha = s.rig.damping.alpha, start.beta = s.rig.damping.beta;
  ident::IdentifyOptions opt;
  opt.domain = domain == "time" ? ident::Domain::Time : ident::Domain::Frequency;
  opt.objective.bandLowHz = id.bandLowHz;
  opt.objective.bandHighHz = id.bandHighHz;
  opt.objective.samples = id.samples;
  opt.objective.skipSeconds = id.skipSeconds;
  if (const auto iv = args.option("instrument")) {
    if (*iv != "force") throw UsageError{"--instrument: only 'force' (the hull force channel) is available"};
    if (plan.force < 0) throw InputError("session.json channels", "--instrument force needs a force channel");
    if (domain != "frequency") throw UsageError{"--instrument force applies to the frequency domain"};
    opt.objective.instrumentalVariable = true;
  }
  opt.ga.seed = static_cast<std::uint64_t>(args.integer("seed", 1));
  opt.ga.runs = static_cast<int>(args.integer("runs", opt.ga.runs));
  opt.ga.generations = static_cast<int>(args.integer("generations", opt.ga.generations));
  opt.ga.threads = std::max<int>(1, std::min<int>(static_cast<int>(args.integer("jobs", 1)),
                                                  static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))));
  json warnings = json::array();
  // The excluded start must cover ~5 decay time constants of the slowest in-band mode.
  const Eigen::VectorXd f = reduced.frequenciesHz(start);
  std::vector<double> inBandModes;
  for (Eigen::Index k = 0; k < f.size(); ++k)
    if (f[k] >= id.bandLowHz && f[k] <= id.bandHighHz) inBandModes.push_back(f[k]);
  for (Eigen::Index k = 0; k < f.size(); ++k) {
    const double w = 2 * M_PI * f[k];
    if (f[k] < id.bandLowHz * 0.8 || f[k] > id.bandHighHz * 1.5) continue;
    const double tau = 2.0 / (start.alpha + start.beta * w * w);
    if (id.skipSeconds < 5 * tau) {
      std::ostringstream m;
      m << "skip_seconds " << id.skipSeconds << " s is shorter than 5 decay time constants (" << 5 * tau
        << " s) of the substructure mode at " << f[k] << " Hz with the rig's damping";
      warnings.push_back(m.str());
      err << "warning: " << m.str() << "\n";
    }
  }
  const bool progress = args.flag("progress");
  json unk = json::array();
  for (const auto& u : unknowns) unk.push_back({{"name", u.name}, {"min", u.min}, {"max", u.max}});

  // Checkpoint (--checkpoint FILE): every finished record is written at once (atomically),
  // so a cancel, kill or power cut keeps the finished records, and the same command run
  // again resumes with the next one. The file is only reused when it was made from the
  // same session.json bytes with the same settings: anything else is refused, never mixed.
  const std::optional<std::string> checkpoint = args.option("checkpoint");
  const json settings{{"session_hash", contentHashHex(readFile(s.folder / "session.json"))},
                      {"domain", domain},
                      {"optimizer", optimizer},
                      {"seed", opt.ga.seed},
                      {"runs", opt.ga.runs},
                      {"generations", opt.ga.generations},
                      {"instrumental_variable", opt.objective.instrumentalVariable},
                      {"unknowns", unk}};
  std::map<std::string, json> done;
  if (checkpoint && fs::exists(*checkpoint)) {
    json c;
    try {
      c = json::parse(readFile(*checkpoint));
    } catch (const json::exception& e) {
      throw InputError(*checkpoint, std::string("the checkpoint is not valid JSON (") + e.what() + "); delete it to start afresh");
    }
    if (!c.contains("settings") || c["settings"] != settings || !c.contains("records") || !c["records"].is_array())
      throw InputError(*checkpoint, "the checkpoint was made from another session.json or with other settings (domain, seed, "
                                    "GA budget, unknowns); delete it or give another --checkpoint file");
    for (const json& r : c["records"]) done[r.value("label", "")] = r;
  }
  json records = json::array();
  std::vector<double> krs;
  json resumed = json::array();
  auto saveCheckpoint = [&] {
    if (checkpoint) writeFileAtomically(*checkpoint, json{{"settings", settings}, {"records", records}}.dump(1) + "\n");
  };
  for (size_t i : chosen) {
    if (const auto it = done.find(s.dynamicTests[i].label); it != done.end()) {
      records.push_back(it->second);
      krs.push_back(it->second["parameters"]["support_kr"].get<double>());
      resumed.push_back(it->first);
      err << "identify: " << it->first << " taken from the checkpoint " << *checkpoint << "\n";
      continue;
    }
    std::vector<acq::RecordedChannel> recorded;
    const ident::SubstructureRecord rec = acq::loadSubstructureRecord(s, i, plan, &recorded);
    const json resolution = quantisationCheck(rec, recorded, inBandModes, id, warnings, err);
    const ident::ProgressFn pf = [&](const ident::GenerationReport& g) {
      if (progress) {
        json line{{"record", rec.label}, {"run", g.run}, {"generation", g.generation}, {"best_fitness", g.bestFitness},
                  {"mean_fitness", g.meanFitness}, {"evaluations", g.evaluations}};
        json best, lim;
        for (size_t k = 0; k < unknowns.size(); ++k) {
          const auto& u = unknowns[k];
          const double span = u.max - u.min;
          best[u.name] = u.min + g.best[static_cast<Eigen::Index>(k)] * span;
          lim[u.name] = {u.min + g.limits.lo[static_cast<Eigen::Index>(k)] * span, u.min + g.limits.hi[static_cast<Eigen::Index>(k)] * span};
        }
        line["best"] = best;
        line["limits"] = lim;
        err << line.dump() << "\n";
      }
      return true;
    };
    const ident::RecordIdentification r = ident::identifyRecord(reduced, rec, start, unknowns, opt, pf);
    krs.push_back(r.parameters.supportKr);
    records.push_back({{"label", r.label}, {"record", s.dynamicTests[i].record}, {"parameters", paramsJson(r.parameters)},
                       {"std_errors", r.stdErrors}, {"correlations", r.correlations}, {"at_bound", r.atBound},
                       {"unidentifiable", r.unidentifiable}, {"fitness", r.fitness}, {"evaluations", r.evaluations},
                       {"polished", r.polished}, {"quantisation_snr_db", resolution}});
    saveCheckpoint();
  }
  const ident::ParameterSummary sum = ident::summarize(krs, start.supportKr);
  json doc{{"domain", domain}, {"optimizer", optimizer}, {"seed", opt.ga.seed}, {"unknowns", unk}, {"records", records},
           {"summary", {{"support_kr", {{"mean", sum.mean}, {"std", sum.std}, {"reference", sum.reference},
                                          {"mean_error_pct", sum.meanErrorPct}, {"error_of_mean_pct", sum.errorOfMeanPct}}}}},
           {"warnings", warnings}};
  if (checkpoint) doc["checkpoint"] = {{"file", *checkpoint}, {"resumed", resumed}};
  doc["elapsed_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (args.flag("json")) {
    out << doc.dump(2) << "\n";
    return 0;
  }
  out << "Identified support_kr (" << domain << " domain):\n";
  for (const json& r : records)
    out << "  " << r["label"].get<std::string>() << ": " << r["parameters"]["support_kr"].get<double>() << " N m/rad (SE "
        << r["std_errors"].value("support_kr", 0.0) << ")\n";
  out << "  mean " << sum.mean << ", static reference " << sum.reference << ", mean error " << sum.meanErrorPct
      << "%, error of the mean " << sum.errorOfMeanPct << "%\n";
  return 0;
}

const bool registered = registerCommand(
    {"identify", "identify the support fixity from shaker records (time or frequency domain)",
     "identify SESSION [--domain time|frequency] [--optimizer ssrm] [--seed S] [--jobs J] [--records F1,F2] "
     "[--runs N] [--generations N] [--instrument force] [--checkpoint FILE] [--progress] [--json]",
     {"json", "progress"}, {"domain", "optimizer", "seed", "jobs", "records", "runs", "generations", "instrument", "checkpoint"},
     &runIdentify});

}  // namespace
}  // namespace spud::cli
