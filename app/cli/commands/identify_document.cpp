#include "app/cli/commands/identify_document.h"

#include <cstdlib>

#include "app/cli/cli_args.h"

namespace spud::cli {

using nlohmann::json;

json parametersJson(const ident::SubstructureParameters& p) {
  return {{"support_kr", p.supportKr}, {"alpha", p.alpha}, {"beta", p.beta}};
}

json summaryJson(const ident::ParameterSummary& s) {
  return {{"support_kr", {{"mean", s.mean}, {"std", s.std}, {"reference", s.reference}, {"mean_error_pct", s.meanErrorPct},
                          {"error_of_mean_pct", s.errorOfMeanPct}}}};
}

json damageJson(const std::string& file, const ident::SubstructureParameters& undamaged, const ident::DamageSummary& d,
                const std::vector<std::string>& labels) {
  json perRecord = json::object();
  for (size_t i = 0; i < labels.size() && i < d.perRecord.size(); ++i) perRecord[labels[i]] = d.perRecord[i];
  return {{"file", file}, {"undamaged", parametersJson(undamaged)}, {"support_kr", {{"per_record", perRecord}, {"mean", d.mean}, {"std", d.std}}}};
}

std::vector<size_t> Shard::positions(size_t total) const {
  std::vector<size_t> out;
  for (size_t i = static_cast<size_t>(index - 1); i < total; i += static_cast<size_t>(count)) out.push_back(i);
  return out;
}

std::optional<Shard> shardOption(const CliArgs& args) {
  const auto v = args.option("shard");
  if (!v) return std::nullopt;
  const std::string expected = "--shard expects K/N with 1 <= K <= N (this job's number K of N jobs), got '" + *v + "'";
  const auto slash = v->find('/');
  if (slash == std::string::npos) throw UsageError{expected};
  auto whole = [&](const std::string& text) {
    char* end = nullptr;
    const long n = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || n < 1 || n > 1000000) throw UsageError{expected};
    return static_cast<int>(n);
  };
  Shard s{whole(v->substr(0, slash)), whole(v->substr(slash + 1))};
  if (s.index > s.count) throw UsageError{expected};
  return s;
}

}  // namespace spud::cli
