#pragma once
// The technician's peak picks for a session's impact analysis, kept in the session as an
// addition to v1: "impact_analysis": {"peak_hints_hz": [8.15, 254.8]}. Every consumer of
// the session's impact tests (`impact --session`, the model calibration, the campaign,
// the desktop application) analyses with them, so a corrected pick changes all of them.
#include <vector>

#include "core/session/session.h"

namespace spud::cal {

// The picks (Hz, ascending), empty when the session has none. Throws InputError naming
// "impact_analysis.peak_hints_hz" for anything but an array of positive numbers.
std::vector<double> sessionPeakHints(const Session& s);
// Sets the picks in the session's manifest (written by writeSession); empty removes them.
void setSessionPeakHints(Session& s, const std::vector<double>& hintsHz);

}  // namespace spud::cal
