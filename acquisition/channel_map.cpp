#include "acquisition/channel_map.h"

#include <cmath>

#include "acquisition/sensor_units.h"
#include "core/util/error.h"

namespace spud::acq {

std::vector<PhysicalSignal> applyChannelMap(const ScopeRecord& rec, const std::vector<ChannelSpec>& channels,
                                            const ConditioningOptions& o, const std::string& where) {
  std::vector<PhysicalSignal> out;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const ChannelSpec& spec = channels[i];
    const std::string field = where + "[" + std::to_string(i) + "]";
    const auto idx = rec.findChannel(spec.channel);
    if (!idx) {
      std::string have;
      for (const auto& c : rec.channels) have += (have.empty() ? "" : ", ") + c.name;
      throw InputError(field, "channel " + spec.channel + " is not in " + rec.source + " (it has " + have + ")");
    }
    const ScopeChannel& c = rec.channels[*idx];
    if (c.unit != "V")
      throw InputError(field, "channel " + spec.channel + " of " + rec.source + " is in '" + c.unit +
                                  "', not volts; its sensitivity cannot be applied");
    if (!(rec.sampleInterval > 0))
      throw InputError(field, rec.source + " has no sample interval; give it at import");
    if (!rec.time.empty() && rec.segmentStarts.size() == 1)
      throw InputError(field, rec.source + " has a non-uniform time column; import it with resampling");
    if (!(spec.sensitivity > 0) || !std::isfinite(spec.sensitivity))
      throw InputError(field + ".sensitivity", "must be a positive number, got " + std::to_string(spec.sensitivity));
    const SensitivityUnit su = parseSensitivityUnit(spec.unit, field + ".unit");
    const double perVolt = spec.sign / (spec.sensitivity * su.voltsPerSi);  // SI per volt
    PhysicalSignal s;
    s.channel = spec.channel;
    s.quantity = spec.quantity;
    s.at = spec.at;
    s.unit = su.siUnit;
    s.sampleInterval = rec.sampleInterval;
    s.startTime = rec.startTime;
    s.clippedSamples = c.clippedSamples;
    s.values.resize(c.values.size());
    for (std::size_t k = 0; k < c.values.size(); ++k) s.values[k] = c.values[k] * perVolt;
    if (o.applyDelay && spec.delay != 0.0) s.values = advanceByDelay(s.values, s.sampleInterval, spec.delay);
    s.dcOffset = dcOffset(s.values, s.startTime, s.sampleInterval, o, field);
    if (s.dcOffset != 0.0)
      for (double& v : s.values) v -= s.dcOffset;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace spud::acq
