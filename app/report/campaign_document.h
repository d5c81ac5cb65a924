#pragma once
// Reading a campaign document (`spudlab-cli campaign`'s campaign.json): its steps by name.
#include <string>

#include <nlohmann/json.hpp>

namespace spud::report {

// The step record named `name`, or nullptr.
inline const nlohmann::ordered_json* findStep(const nlohmann::ordered_json& campaign, const std::string& name) {
  if (!campaign.contains("steps")) return nullptr;
  for (const auto& s : campaign["steps"])
    if (s.value("name", "") == name) return &s;
  return nullptr;
}

// The result of the step named `name` when it ran and succeeded, or nullptr.
inline const nlohmann::ordered_json* stepResult(const nlohmann::ordered_json& campaign, const std::string& name) {
  const nlohmann::ordered_json* s = findStep(campaign, name);
  return s && s->value("status", "") == "ok" && s->contains("result") ? &(*s)["result"] : nullptr;
}

}  // namespace spud::report
