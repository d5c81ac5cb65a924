// spudlab-cli impact FILE... [--session SESSION] [--json]: natural frequencies and
// damping from hammer tests (thesis 5.2.3). Each FILE is an oscilloscope CSV export (any
// layout acquisition/scope imports, including plain `time,CH1,...`); with --session the
// records and channels listed in the session's impact_tests are used instead.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/command_registry.h"
#include "calibration/impact/impact_analysis.h"
#include "calibration/impact/scope_impact_record.h"
#include "calibration/impact/session_peak_hints.h"
#include "core/session/session.h"
#include "core/util/error.h"

namespace {
namespace fs = std::filesystem;
using nlohmann::ordered_json;
using namespace spud;
using namespace spud::cal;

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

int runImpact(const cli::CliArgs& a, std::ostream& out, std::ostream&) {
  std::vector<std::pair<fs::path, std::vector<std::string>>> inputs;
  const std::vector<std::string> channels = splitList(a.option("channels", ""));
  std::vector<double> hints;  // the session's picked peaks, if any
  if (const auto session = a.option("session")) {
    const Session s = readSession(*session);
    hints = cal::sessionPeakHints(s);
    for (std::size_t i = 0; i < s.impactTests.size(); ++i)
      inputs.emplace_back(s.resolve(s.impactTests[i].record, "impact_tests[" + std::to_string(i) + "].record"),
                          channels.empty() ? s.impactTests[i].channels : channels);
    if (inputs.empty()) throw InputError(*session, "the session lists no impact_tests");
  }
  for (const auto& p : a.positionals()) inputs.emplace_back(p, channels);
  if (inputs.empty()) throw cli::UsageError{"impact needs at least one FILE (or --session)"};

  ImpactOptions o;
  o.segmentSamples = a.integer("segment", 4096);
  o.zeroPadFactor = static_cast<int>(a.integer("pad", 4));
  o.hits.threshold = a.number("threshold", 0.0);
  o.hits.preTrigger = a.number("pretrigger", 0.01);
  o.exponentialEnd = a.number("exp-end", 0.01);
  o.minFrequency = a.number("fmin", 1.0);
  o.maxFrequency = a.number("fmax", 0.0);
  o.maxModes = static_cast<int>(a.integer("modes", 3));
  o.peakHintsHz = hints;
  const std::string force = a.option("force", "");

  std::vector<std::string> warnings;
  std::vector<ImpactRecord> records;
  for (const auto& [file, ch] : inputs) records.push_back(importImpactRecord(file, ch, force, warnings));
  const ImpactSummary s = analyseImpacts(records, o);
  for (const auto& w : s.warnings) warnings.push_back(w);

  ordered_json modes = ordered_json::array();
  for (const auto& m : s.modes) {
    ordered_json j{{"frequency_hz", m.frequency},
                   {"uncertainty_hz", m.uncertainty},
                   {"damping_ratio", m.dampingRatio},
                   {"damping_uncertainty", m.dampingUncertainty},
                   {"spread_hz", m.spread},
                   {"half_power_damping_ratio", m.halfPowerDampingRatio > 0 ? ordered_json(m.halfPowerDampingRatio) : ordered_json(nullptr)},
                   {"quadratic_hz", m.quadraticFrequency},
                   {"jacobsen_hz", m.jacobsenFrequency},
                   {"per_hit_hz", m.perHitFrequency}};
    if (s.frf) {
      // H1 and coherence at the line nearest the mode, per response channel.
      const auto k = static_cast<Eigen::Index>(std::lround(m.frequency / s.lineSpacing));
      ordered_json h = ordered_json::array();
      for (Eigen::Index c = 0; c < s.frf->H1.cols(); ++c)
        h.push_back({{"channel", records.front().channelNames[static_cast<std::size_t>(c)]},
                     {"H1_abs", std::abs(s.frf->H1(k, c))},
                     {"H2_abs", std::abs(s.frf->H2(k, c))},
                     {"coherence", s.frf->coherence(k, c)}});
      j["frf_at_mode"] = h;
    }
    modes.push_back(j);
  }
  ordered_json hits = ordered_json::array();
  for (const auto& [r, h] : s.hits)
    hits.push_back({{"record", records[static_cast<std::size_t>(r)].source}, {"time_s", h.trigger / s.sampleRate}, {"peak", h.peak}});
  ordered_json j{{"modes", modes},
                 {"hits", s.hits.size()},
                 {"hit_list", hits},
                 {"sample_rate_hz", s.sampleRate},
                 {"resolution_hz", s.resolution},
                 {"line_spacing_hz", s.lineSpacing},
                 {"exponential_tau_s", s.exponentialTau},
                 {"channels", records.front().channelNames},
                 {"force_channel", force.empty() ? ordered_json(nullptr) : ordered_json(force)},
                 {"warnings", warnings}};
  if (a.flag("json")) {
    out << j.dump(2) << "\n";
    return 0;
  }
  char buf[200];
  out << s.hits.size() << " hits, resolution " << s.resolution << " Hz (zero-padded to " << s.lineSpacing << " Hz)\n";
  for (const auto& m : s.modes) {
    std::snprintf(buf, sizeof buf, "  %.4f +- %.4f Hz, zeta %.4f +- %.4f (half-power %.4f)\n", m.frequency,
                  m.uncertainty, m.dampingRatio, m.dampingUncertainty, m.halfPowerDampingRatio);
    out << buf;
  }
  for (const auto& w : warnings) out << "warning: " << w << "\n";
  return 0;
}

const bool registered = spud::cli::registerCommand(
    {"impact", "natural frequencies and damping from hammer tests",
     "impact FILE... [--session SESSION] [--channels CH2,CH7] [--force CH1] [--segment 4096] [--pad 4] "
     "[--threshold X] [--pretrigger 0.01] [--exp-end 0.01] [--fmin 1] [--fmax HZ] [--modes 3] [--json]",
     {"json"},
     {"session", "channels", "force", "segment", "pad", "threshold", "pretrigger", "exp-end", "fmin", "fmax", "modes"},
     &runImpact});

}  // namespace
