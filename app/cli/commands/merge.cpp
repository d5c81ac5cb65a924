// spudlab-cli merge: joins the documents of `identify --shard K/N --json` (issue 6's batch
// step) into the one document an unsharded identify would print: the records in the
// batch's order, the summary and the damage recomputed over all of them. It refuses
// documents that do not belong together (other settings, a missing or repeated shard or
// record), naming the file, so a half-finished job array never passes for a whole batch.
#include <iostream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "app/cli/command_registry.h"
#include "app/cli/commands/identify_document.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace spud::cli {
namespace {

using nlohmann::json;

// What every shard of one batch shares: the settings of the identification.
json batchSettings(const json& doc) {
  json s;
  for (const char* key : {"domain", "optimizer", "polish", "seed", "unknowns", "noise_compensation", "pooled"})
    s[key] = doc.value(key, json());
  s["reference"] = doc["summary"]["support_kr"].value("reference", json());
  s["undamaged"] = doc.contains("damage") ? doc["damage"].value("undamaged", json()) : json();
  s["count"] = doc["shard"]["count"];
  s["of"] = doc["shard"]["of"];
  return s;
}

json readShard(const std::string& file) {
  const std::string expected = "expected the --json output of `spudlab-cli identify ... --shard K/N`";
  json doc;
  try {
    doc = json::parse(readFile(file));
  } catch (const json::exception& e) {
    throw InputError(file, std::string("not valid JSON (") + e.what() + "); " + expected);
  }
  if (!doc.is_object() || !doc.contains("records") || !doc["records"].is_array() || !doc.contains("summary"))
    throw InputError(file, "no identified records; " + expected);
  if (!doc.contains("shard") || !doc["shard"].is_object() || !doc["shard"].contains("index") || !doc["shard"].contains("of"))
    throw InputError(file, "not a shard (no \"shard\" block): it is already a whole batch; " + expected);
  for (size_t i = 0; i < doc["records"].size(); ++i) {
    const json& r = doc["records"][i];
    if (!r.is_object() || !r.contains("label") || !r["label"].is_string() || !r.contains("parameters") ||
        !r["parameters"].contains("support_kr") || !r["parameters"]["support_kr"].is_number())
      throw InputError(file + " records[" + std::to_string(i) + "]", "expected a label and parameters.support_kr; " + expected);
  }
  return doc;
}

int runMerge(const CliArgs& args, std::ostream& out, std::ostream& err) {
  if (args.positionals().empty()) throw UsageError{"give the shards' identify --json documents"};
  std::vector<json> shards;
  std::map<int, std::string> shardFile;
  std::map<std::string, json> byLabel;
  std::map<std::string, std::string> labelFile;
  for (const std::string& file : args.positionals()) {
    json doc = readShard(file);
    if (!shards.empty() && batchSettings(doc) != batchSettings(shards.front()))
      throw InputError(file, "made with other settings than " + args.positionals().front() +
                                 " (domain, optimizer, seed, unknowns, noise compensation, reference, damage start, "
                                 "shard count or batch of records): not shards of one batch");
    const int index = doc["shard"]["index"].get<int>();
    if (const auto it = shardFile.find(index); it != shardFile.end())
      throw InputError(file, "shard " + std::to_string(index) + " is given twice (also " + it->second + ")");
    shardFile[index] = file;
    for (const json& r : doc["records"]) {
      const std::string label = r["label"].get<std::string>();
      if (const auto it = labelFile.find(label); it != labelFile.end())
        throw InputError(file, "record " + label + " is also in " + it->second);
      labelFile[label] = file;
      byLabel[label] = r;
    }
    shards.push_back(std::move(doc));
  }
  const json& first = shards.front();
  const int count = first["shard"]["count"].get<int>();
  std::string missing;
  for (int k = 1; k <= count; ++k)
    if (!shardFile.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  if (!missing.empty())
    throw InputError(args.positionals().front(), "shard(s) " + missing + " of " + std::to_string(count) +
                                                     " missing: give every shard's document (a job that failed must be rerun)");

  json records = json::array(), warnings = json::array();
  std::vector<double> krs;
  std::vector<std::string> labels;
  double elapsed = 0.0;
  for (const json& label : first["shard"]["of"]) {
    const auto it = byLabel.find(label.get<std::string>());
    if (it == byLabel.end())
      throw InputError(shardFile.begin()->second, "record " + label.get<std::string>() + " of the batch is in no shard");
    records.push_back(it->second);
    krs.push_back(it->second["parameters"]["support_kr"].get<double>());
    labels.push_back(it->first);
    byLabel.erase(it);
  }
  if (!byLabel.empty()) throw InputError(labelFile[byLabel.begin()->first], "record " + byLabel.begin()->first + " is not in the batch");
  for (const json& doc : shards) {
    for (const json& w : doc.value("warnings", json::array())) warnings.push_back(w);
    elapsed += doc.value("elapsed_s", 0.0);
  }
  const ident::ParameterSummary sum = ident::summarize(krs, first["summary"]["support_kr"].value("reference", 0.0));
  json doc = first;
  doc.erase("shard");
  doc.erase("checkpoint");
  doc["records"] = records;
  doc["summary"] = summaryJson(sum);
  doc["warnings"] = warnings;
  doc["elapsed_s"] = elapsed;  // the shards' own times added: the batch's compute time, not its wall time
  doc["merged_from"] = args.positionals();
  if (first.contains("damage")) {
    const json& u = first["damage"]["undamaged"];
    const ident::SubstructureParameters undamaged{u["support_kr"].get<double>(), u["alpha"].get<double>(), u["beta"].get<double>()};
    doc["damage"] = damageJson(first["damage"].value("file", ""), undamaged, ident::damageIndex(krs, undamaged.supportKr), labels);
  }
  if (const auto file = args.option("out")) {
    writeFileAtomically(*file, doc.dump(2) + "\n");
    err << "merge: " << records.size() << " records of " << count << " shards written to " << *file << "\n";
  }
  if (args.flag("json")) {
    out << doc.dump(2) << "\n";
    return 0;
  }
  out << "Merged " << count << " shards: " << records.size() << " records (" << doc.value("domain", "") << " domain)\n"
      << "  support_kr mean " << sum.mean << ", reference " << sum.reference << ", mean error " << sum.meanErrorPct
      << "%, error of the mean " << sum.errorOfMeanPct << "%\n";
  return 0;
}

const bool registered = registerCommand(
    {"merge", "join the documents of identify --shard K/N into the whole batch's document",
     "merge SHARD1.json SHARD2.json ... [--out FILE] [--json]\n"
     "  The shards of one batch: `identify SESSION --shard K/N --json` for K = 1..N with the same\n"
     "  other options. Prints the document an unsharded identify would print.",
     {"json"},
     {"out"},
     &runMerge});

}  // namespace
}  // namespace spud::cli
