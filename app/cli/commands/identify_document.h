#pragma once
// Pieces of the `identify --json` document that `identify` and `merge` both build: the
// parameters, the summary over records (the study's two error measures) and the damage
// block (eq. 3.7), and the --shard K/N option that splits a batch of records.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/cli_args.h"
#include "core/identification/identify.h"

namespace spud::cli {

nlohmann::json parametersJson(const ident::SubstructureParameters& p);
// {"support_kr": {"mean", "std", "reference", "mean_error_pct", "error_of_mean_pct"}}
nlohmann::json summaryJson(const ident::ParameterSummary& s);
// {"file", "undamaged", "support_kr": {"per_record": {label: D}, "mean", "std"}}
nlohmann::json damageJson(const std::string& file, const ident::SubstructureParameters& undamaged, const ident::DamageSummary& d,
                          const std::vector<std::string>& labels);

// --shard K/N: this job identifies the records at positions K-1, K-1+N, ... of the chosen
// ones (K from 1), so that N jobs of a scheduler's array cover a batch once each.
struct Shard {
  int index = 1, count = 1;
  // Positions 0..total-1 that belong to this shard.
  std::vector<size_t> positions(size_t total) const;
};
std::optional<Shard> shardOption(const CliArgs& args);

}  // namespace spud::cli
