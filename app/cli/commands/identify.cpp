// spudlab-cli identify: substructural identification of the instrumented leg's support
// fixity (and Rayleigh damping) from the session's shaker records, record by record, in
// the time or the frequency domain (issue 6).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include <nlohmann/json.hpp>

#include "acquisition/substructure/session_identification.h"
#include "app/cli/command_registry.h"
#include "app/cli/commands/identify_document.h"
#include "app/cli/commands/session_source.h"
#include "core/identification/identify.h"
#include "core/util/atomic_file.h"
#include "core/util/content_hash.h"
#include "core/util/error.h"
#include "core/util/parallel_indices.h"

namespace spud::cli {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// The mean identified parameters of an earlier `identify --json` document, `text`, read
// from `file`.
ident::SubstructureParameters undamagedMean(const std::string& file, const std::string& text) {
  const std::string expected = "expected the --json output of an earlier `spudlab-cli identify` of the undamaged state";
  json u;
  try {
    u = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(file, std::string("not valid JSON (") + e.what() + "); " + expected);
  }
  if (!u.is_object() || !u.contains("records") || !u["records"].is_array() || u["records"].empty())
    throw InputError(file, "no identified records; " + expected);
  std::vector<ident::SubstructureParameters> sets;
  for (size_t i = 0; i < u["records"].size(); ++i) {
    const json& r = u["records"][i];
    auto number = [&](const char* name) {
      if (!r.is_object() || !r.contains("parameters") || !r["parameters"].is_object() || !r["parameters"].contains(name) ||
          !r["parameters"][name].is_number())
        throw InputError(file + " records[" + std::to_string(i) + "].parameters." + name, "expected a number; " + expected);
      return r["parameters"][name].get<double>();
    };
    sets.push_back({number("support_kr"), number("alpha"), number("beta")});
  }
  const ident::SubstructureParameters p = ident::meanParameters(sets);
  if (!(p.supportKr > 0.0)) throw InputError(file, "the undamaged support_kr must be positive, got " + std::to_string(p.supportKr));
  return p;
}

int runIdentify(const CliArgs& args, std::ostream& out, std::ostream& err) {
  const auto t0 = std::chrono::steady_clock::now();
  if (args.positionals().size() != 1) throw UsageError{"give one session folder"};
  const Session s = readSession(args.positionals()[0]);
  const std::string domain = args.option("domain", "time");
  if (domain != "time" && domain != "frequency") throw UsageError{"--domain must be time or frequency"};
  const std::string optimizer = args.option("optimizer", "ssrm");
  ident::Optimizer search = ident::Optimizer::Ssrm;
  try {
    search = ident::optimizerFromName(optimizer);
  } catch (const InputError& e) {
    throw UsageError{std::string("--") + e.what()};
  }
  const std::string polish = args.option("polish", "on");
  if (polish != "on" && polish != "off") throw UsageError{"--polish must be on or off"};

  // Everything is checked before any computation.
  const acq::SessionIdentification setup(s);
  const std::vector<ident::Unknown>& unknowns = setup.unknowns();
  std::set<std::string> wanted;
  if (const auto list = args.option("records")) {
    std::stringstream in(*list);
    for (std::string item; std::getline(in, item, ',');) wanted.insert(item);
  }
  std::vector<size_t> chosen = setup.recordIndices(wanted);
  // --shard K/N: this job's share of the chosen records; `merge` joins the N documents.
  const std::optional<Shard> shard = shardOption(args);
  json batch = json::array();  // the labels of the whole batch, in order, for `merge`
  if (shard) {
    if (args.flag("pool")) throw UsageError{"--shard splits a batch of records; a --pool fit is one identification"};
    for (size_t i : chosen) batch.push_back(s.dynamicTests[i].label);
    const std::vector<size_t> mine = shard->positions(chosen.size());
    if (mine.empty())
      throw UsageError{"--shard " + std::to_string(shard->index) + "/" + std::to_string(shard->count) + ": only " +
                       std::to_string(chosen.size()) + " records are chosen, so this shard has none; use at most " +
                       std::to_string(chosen.size()) + " shards"};
    std::vector<size_t> part;
    for (size_t p : mine) part.push_back(chosen[p]);
    chosen = part;
  }

  const ident::SubstructureParameters start = setup.start();
  ident::IdentifyOptions opt = setup.options(domain == "time" ? ident::Domain::Time : ident::Domain::Frequency);
  if (const auto iv = args.option("instrument")) {
    if (*iv != "force") throw UsageError{"--instrument: only 'force' (the hull force channel) is available"};
    if (setup.sensors().force < 0) throw InputError("session.json channels", "--instrument force needs a force channel");
    if (domain != "frequency") throw UsageError{"--instrument force applies to the frequency domain"};
    opt.objective.instrumentalVariable = true;
  }
  // Noise compensation of either domain (ObjectiveOptions::compensateNoise): on unless
  // --noise-compensation off; --noise-window BEGIN,END sets or overrides the session's
  // identification.noise_window_s.
  const std::string compensation = args.option("noise-compensation", "on");
  if (compensation != "on" && compensation != "off") throw UsageError{"--noise-compensation must be on or off"};
  opt.objective.compensateNoise = compensation == "on";
  if (const auto nw = args.numberPair("noise-window", "BEGIN,END in seconds from the record's first sample")) {
    if (!(nw->first >= 0.0 && nw->second > nw->first)) throw UsageError{"--noise-window: expected 0 <= BEGIN < END"};
    std::tie(opt.objective.noiseBeginSeconds, opt.objective.noiseEndSeconds) = *nw;
  }
  opt.optimizer = search;
  // --polish off: the global search's best as it is (the optimiser comparison's measure).
  opt.polish = polish == "on";
  opt.ga.seed = static_cast<std::uint64_t>(args.integer("seed", 1));
  opt.ga.runs = static_cast<int>(args.integer("runs", opt.ga.runs));
  opt.ga.generations = static_cast<int>(args.integer("generations", opt.ga.generations));
  opt.ga.threads = std::max<int>(1, std::min<int>(static_cast<int>(args.integer("jobs", 1)),
                                                  static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))));
  json warnings = json::array();
  for (const std::string& w : setup.setupWarnings()) {
    warnings.push_back(w);
    err << "warning: " << w << "\n";
  }
  const bool progress = args.flag("progress");
  json unk = json::array();
  for (const auto& u : unknowns) unk.push_back({{"name", u.name}, {"min", u.min}, {"max", u.max}});

  // Checkpoint (--checkpoint FILE): every finished record is written at once (atomically),
  // so a cancel, kill or power cut keeps the finished records, and the same command run
  // again resumes with the next one. The file is only reused when it was made from the
  // same session.json bytes with the same settings: anything else is refused, never mixed.
  const std::optional<std::string> checkpoint = args.option("checkpoint");
  // Damage detection (--undamaged FILE, the --json output of an identification of the
  // undamaged state): the search starts from its mean parameters (thesis sections 3.4,
  // 4.4), and each record's support_kr is compared with its mean by eq. 3.7.
  const std::optional<std::string> undamagedFile = args.option("undamaged");
  ident::SubstructureParameters undamaged;
  json undamagedHash;  // in the checkpoint settings
  if (undamagedFile) {
    const std::string text = readFile(*undamagedFile);
    undamaged = undamagedMean(*undamagedFile, text);
    undamagedHash = contentHashHex(text);
    opt.startFrom = {undamaged};
  }
  json settings{{"session_hash", contentHashHex(readFile(s.folder / "session.json"))},
                {"undamaged", undamagedHash},
                {"domain", domain},
                {"optimizer", optimizer},
                {"seed", opt.ga.seed},
                {"runs", opt.ga.runs},
                {"generations", opt.ga.generations},
                {"instrumental_variable", opt.objective.instrumentalVariable},
                {"pool", args.flag("pool")},
                {"noise_compensation", opt.objective.compensateNoise},
                {"noise_window_s", opt.objective.hasNoiseWindow()
                                       ? json{opt.objective.noiseBeginSeconds, opt.objective.noiseEndSeconds}
                                       : json()},
                {"unknowns", unk}};
  // Keys that older checkpoints lack are added only when not at their default, so a
  // checkpoint written before they existed still resumes.
  if (!opt.polish) settings["polish"] = false;
  if (shard) settings["shard"] = {shard->index, shard->count};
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
  // --pool: one identification of all chosen records together (identifyRecords), their
  // spectra pooled in the frequency domain; it is one "record" of the output.
  const bool pool = args.flag("pool");
  std::vector<std::string> chosenLabels;
  for (size_t i : chosen) chosenLabels.push_back(s.dynamicTests[i].label);
  const std::string pooledLabel = ident::jointLabel(chosenLabels);  // as identifyRecords labels the pooled result
  // One identification per slot: a record, or all chosen records when pooled. Slots come
  // from the checkpoint or are identified; records are independent, so with --jobs J they
  // run J at a time, each with one GA thread (no barrier per generation; each record's
  // result does not depend on its thread count, so the output is the same either way).
  struct Slot {
    std::vector<size_t> indices;  // session records
    std::string label;
    std::optional<json> result;
    json warnings = json::array();  // the document's, in slot order whatever the finishing order
  };
  std::vector<Slot> slots;
  if (pool) slots.push_back({chosen, pooledLabel, std::nullopt});
  else
    for (size_t i : chosen) slots.push_back({{i}, s.dynamicTests[i].label, std::nullopt});
  for (Slot& sl : slots)
    if (const auto it = done.find(sl.label); it != done.end()) {
      sl.result = it->second;
      resumed.push_back(it->first);
      sl.warnings = it->second.value("warnings", json::array());
      err << "identify: " << it->first << " taken from the checkpoint " << *checkpoint << "\n";
    }
  std::vector<size_t> pending;
  for (size_t k = 0; k < slots.size(); ++k)
    if (!slots[k].result) pending.push_back(k);
  const int jobs = opt.ga.threads;
  const int workers = std::max(1, std::min<int>(jobs, static_cast<int>(pending.size())));
  ident::IdentifyOptions recordOpt = opt;
  recordOpt.ga.threads = std::max(1, jobs / workers);
  std::mutex mutex;  // err, warnings, slots and the checkpoint
  auto finished = [&] {
    records = json::array();
    for (const Slot& sl : slots)
      if (sl.result) records.push_back(*sl.result);
    saveCheckpoint();
  };
  auto identifySlot = [&](Slot& sl) {
    std::vector<acq::LoadedRecord> loaded;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      for (size_t i : sl.indices) {
        loaded.push_back(setup.load(i));
        for (const std::string& w : loaded.back().warnings) {
          sl.warnings.push_back(w);
          err << "warning: " << w << "\n";
        }
      }
    }
    std::vector<const ident::SubstructureRecord*> recs;
    json files = json::array(), resolution = json::object();
    for (const acq::LoadedRecord& l : loaded) {
      recs.push_back(&l.record);
      for (const auto& [channel, db] : l.quantisationSnrDb)
        resolution[channel] = resolution.contains(channel) ? std::min(resolution[channel].get<double>(), db) : db;
    }
    for (size_t k : sl.indices) files.push_back(s.dynamicTests[k].record);
    const ident::ProgressFn pf = [&](const ident::GenerationReport& g) {
      if (progress) {
        json line{{"record", sl.label}, {"run", g.run}, {"generation", g.generation}, {"best_fitness", g.bestFitness},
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
        const std::lock_guard<std::mutex> lock(mutex);
        err << line.dump() << "\n";
      }
      return true;
    };
    const ident::RecordIdentification r = ident::identifyRecords(setup.model(), recs, start, unknowns, recordOpt, pf);
    const std::lock_guard<std::mutex> lock(mutex);
    for (const std::string& w : r.warnings) {
      sl.warnings.push_back(w);
      err << "warning: " << w << "\n";
    }
    sl.result = json{{"label", r.label}, {"record", pool ? files : files[0]}, {"parameters", parametersJson(r.parameters)},
                     {"std_errors", r.stdErrors}, {"correlations", r.correlations}, {"at_bound", r.atBound},
                     {"unidentifiable", r.unidentifiable}, {"fitness", r.fitness}, {"evaluations", r.evaluations},
                     {"polished", r.polished}, {"polish_message", r.polishMessage}, {"warnings", r.warnings},
                     {"quantisation_snr_db", resolution}};
    finished();
  };
  // Workers take the next pending slot in order; the first failure stops the others from
  // starting one (what finished is already in the checkpoint) and is rethrown.
  forEachIndexInParallel(pending.size(), workers, [&](size_t k) { identifySlot(slots[pending[k]]); });
  records = json::array();
  for (const Slot& sl : slots) {
    records.push_back(*sl.result);
    krs.push_back((*sl.result)["parameters"]["support_kr"].get<double>());
    for (const json& w : sl.warnings) warnings.push_back(w);
  }
  const ident::ParameterSummary sum = ident::summarize(krs, start.supportKr);
  json doc{{"domain", domain}, {"optimizer", optimizer}, {"polish", opt.polish}, {"seed", opt.ga.seed}, {"unknowns", unk}, {"records", records},
           {"summary", summaryJson(sum)}, {"warnings", warnings}};
  // How the noise was treated: the frequency domain takes it off the spectra, the time
  // domain weights the residual by it (the instrument's cross-spectra need neither).
  const bool compensated = opt.objective.compensateNoise && !opt.objective.instrumentalVariable;
  doc["noise_compensation"] = {{"on", compensated},
                               {"method", !compensated ? "none" : domain == "time" ? "residual weighted by its noise" : "noise taken off the spectra"},
                               {"window_s", settings["noise_window_s"]}};
  doc["pooled"] = pool;
  if (checkpoint) doc["checkpoint"] = {{"file", *checkpoint}, {"resumed", resumed}};
  if (shard) doc["shard"] = {{"index", shard->index}, {"count", shard->count}, {"of", batch}};
  std::optional<ident::DamageSummary> damage;
  if (undamagedFile) {
    damage = ident::damageIndex(krs, undamaged.supportKr);
    std::vector<std::string> labels;
    for (const json& r : records) labels.push_back(r["label"].get<std::string>());
    doc["damage"] = damageJson(*undamagedFile, undamaged, *damage, labels);
  }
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
  if (damage)
    out << "  damage (eq. 3.7) against the undamaged " << undamaged.supportKr << " N m/rad: mean " << 100 * damage->mean
        << "%, std " << 100 * damage->std << "% over the records\n";
  return 0;
}

const bool registered = registerCommand(
    {"identify", "identify the support fixity from shaker records (time or frequency domain)",
     "identify SESSION [--domain time|frequency] [--optimizer ssrm|cmaes|de] [--seed S] [--jobs J] [--records F1,F2] "
     "[--runs N] [--generations N] [--polish on|off] [--instrument force] [--pool] [--noise-compensation on|off] [--noise-window BEGIN,END] [--checkpoint FILE] [--undamaged IDENTIFY.json] [--shard K/N] [--progress] [--json]",
     {"json", "progress", "pool"},
     {"domain", "optimizer", "seed", "jobs", "records", "runs", "generations", "polish", "instrument", "noise-compensation", "noise-window", "checkpoint", "undamaged", "shard"},
     &runIdentify});

}  // namespace
}  // namespace spud::cli
