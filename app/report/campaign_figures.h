#pragma once
// Figures of a campaign drawn from its JSON document (the steps' results), so that the
// report, the GUI and `spudlab-cli campaign` show the same pictures of the same numbers.
#include <nlohmann/json.hpp>

#include "app/plot/figure.h"

namespace spud::report {

// Identified support_kr per shaker record in each domain that ran, beside the spring
// test's static value (a bar per record and domain, the static value as its own group).
// nullptr when no identification step produced records.
plot::FigurePtr makeFixityFigure(const nlohmann::ordered_json& campaign);

// The diagnosis gap map: shaker channels x frequency bands, coloured by gap / noise floor
// (log colour; 1 is the floor). nullptr when the diagnosis has no shaker map.
plot::FigurePtr makeGapMapFigure(const nlohmann::ordered_json& campaign);
// The same from the diagnosis document itself (`spudlab-cli diagnose --json`, i.e.
// diag::diagnosisJson), as the desktop application's diagnosis page has it.
plot::FigurePtr makeDiagnosisGapMapFigure(const nlohmann::ordered_json& diagnosis);

}  // namespace spud::report
