#include "calibration/impact/session_peak_hints.h"

#include <algorithm>
#include <cmath>

#include "core/util/error.h"

namespace spud::cal {

std::vector<double> sessionPeakHints(const Session& s) {
  std::vector<double> out;
  if (!s.raw.is_object() || !s.raw.contains("impact_analysis")) return out;
  const nlohmann::json& a = s.raw["impact_analysis"];
  if (!a.is_object() || !a.contains("peak_hints_hz")) return out;
  const nlohmann::json& h = a["peak_hints_hz"];
  const char* field = "session.json: impact_analysis.peak_hints_hz";
  if (!h.is_array()) throw InputError(field, "expected an array of frequencies in Hz");
  for (const nlohmann::json& v : h) {
    if (!v.is_number() || !(v.get<double>() > 0.0) || !std::isfinite(v.get<double>()))
      throw InputError(field, "expected positive frequencies in Hz, got " + v.dump());
    out.push_back(v.get<double>());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void setSessionPeakHints(Session& s, const std::vector<double>& hintsHz) {
  if (!s.raw.is_object()) s.raw = nlohmann::json::object();
  if (hintsHz.empty()) {
    if (s.raw.contains("impact_analysis") && s.raw["impact_analysis"].is_object()) {
      s.raw["impact_analysis"].erase("peak_hints_hz");
      if (s.raw["impact_analysis"].empty()) s.raw.erase("impact_analysis");
    }
    return;
  }
  std::vector<double> sorted = hintsHz;
  std::sort(sorted.begin(), sorted.end());
  if (!s.raw.contains("impact_analysis") || !s.raw["impact_analysis"].is_object()) s.raw["impact_analysis"] = nlohmann::json::object();
  s.raw["impact_analysis"]["peak_hints_hz"] = sorted;
}

}  // namespace spud::cal
