#include "calibration/impact/scope_impact_record.h"

#include <cmath>

#include "acquisition/scope/scope_import.h"
#include "core/util/error.h"

namespace spud::cal {

ImpactRecord importImpactRecord(const std::filesystem::path& file, const std::vector<std::string>& channels,
                                const std::string& force, std::vector<std::string>& warnings) {
  const acq::ScopeRecord s = acq::importScopeCsv(file);
  const std::string name = file.filename().string();
  for (const auto& w : s.warnings)
    warnings.push_back(name + (w.line ? " line " + std::to_string(w.line) : "") + ": " + w.message);
  if (!(s.sampleInterval > 0.0)) throw InputError(name, "the record has no time base (sample interval)");
  if (!s.uniformTime) warnings.push_back(name + ": the time column is not uniform; the nominal sample rate is used");
  ImpactRecord r;
  r.source = name;
  r.sampleRate = 1.0 / s.sampleInterval;
  auto column = [&](const std::string& ch) {
    const auto i = s.findChannel(ch);
    if (!i) throw InputError(name, "no channel '" + ch + "' in the record");
    const auto& v = s.channels[*i].values;
    Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (!std::isfinite(v[k]))
        throw InputError(name, "channel " + ch + " sample " + std::to_string(k) + " is empty, clipped or not finite");
      x[static_cast<Eigen::Index>(k)] = v[k];
    }
    return x;
  };
  std::vector<std::string> use = channels;
  if (use.empty())
    for (const auto& c : s.channels)
      if (c.name != force && c.label != force) use.push_back(c.name);
  if (use.empty()) throw InputError(name, "no response channel");
  r.responses.resize(static_cast<Eigen::Index>(s.samples()), static_cast<Eigen::Index>(use.size()));
  for (std::size_t c = 0; c < use.size(); ++c) r.responses.col(static_cast<Eigen::Index>(c)) = column(use[c]);
  r.channelNames = use;
  if (!force.empty()) r.force = column(force);
  return r;
}

}  // namespace spud::cal
