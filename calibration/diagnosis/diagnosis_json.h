#pragma once
// The diagnosis report as the JSON document of `spudlab-cli diagnose --json` (issue 8).
#include <nlohmann/json.hpp>

#include "calibration/diagnosis/diagnosis.h"

namespace spud::diag {

nlohmann::ordered_json diagnosisJson(const DiagnosisReport& r);

}  // namespace spud::diag
