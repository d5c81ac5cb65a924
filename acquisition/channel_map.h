#pragma once
// The session's channel map applied to an imported record: each `channels[]` entry
// picks its scope column, converts volts to SI through the sensitivity (sensor_units.h;
// g = 9.80665 m/s^2), applies `sign` and the known `delay`, and optionally removes the
// DC offset (conditioning/condition.h).
#include <string>
#include <vector>

#include "acquisition/conditioning/condition.h"
#include "acquisition/scope/scope_record.h"
#include "core/session/session.h"

namespace spud::acq {

struct PhysicalSignal {
  std::string channel;   // scope channel ("CH2")
  std::string quantity;  // session quantity ("acceleration_x")
  Location at;
  std::string unit;      // SI unit of `values` ("m/s^2", "N", "rad/s")
  std::vector<double> values;
  double sampleInterval = 0.0;  // s
  double startTime = 0.0;       // s
  double dcOffset = 0.0;        // removed offset, in `unit`
  std::size_t clippedSamples = 0;
};

// Converts every mapped channel. `where` names the channel list in errors
// ("session.json channels"): a channel the file lacks, a non-voltage column, a
// non-uniform record (resample it at import) or an unknown unit throw spud::InputError
// naming "<where>[i]".
std::vector<PhysicalSignal> applyChannelMap(const ScopeRecord& rec, const std::vector<ChannelSpec>& channels,
                                            const ConditioningOptions& o = {},
                                            const std::string& where = "session.json channels");

}  // namespace spud::acq
