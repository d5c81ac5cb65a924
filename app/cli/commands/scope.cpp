// spudlab-cli scope FILE [--format ...] [--session SESSION] [--json]: imports an
// oscilloscope CSV export and prints its layout, time base, per-channel statistics and
// warnings; with --session also the calibrated physical signals of the channel map.
#include <cmath>
#include <filesystem>
#include <limits>
#include <ostream>

#include <nlohmann/json.hpp>

#include "acquisition/channel_map.h"
#include "acquisition/scope/scope_import.h"
#include "app/cli/command_registry.h"
#include "core/session/session.h"
#include "core/util/error.h"

namespace {
namespace fs = std::filesystem;
using nlohmann::ordered_json;

struct Stats {
  double min = 0, max = 0, mean = 0, rms = 0;
};

// Over finite samples only (clipped +-inf and empty NaN cells are counted separately).
Stats stats(const std::vector<double>& v) {
  Stats s;
  double sum = 0, sq = 0;
  std::size_t n = 0;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -s.min;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
    sum += x;
    sq += x * x;
    ++n;
  }
  if (n == 0) return Stats{NAN, NAN, NAN, NAN};
  s.mean = sum / static_cast<double>(n);
  s.rms = std::sqrt(sq / static_cast<double>(n));
  return s;
}

ordered_json num(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

// The session's channels for FILE: those its impact_tests entry lists when FILE is one of
// the session's records, else all of them.
std::vector<spud::ChannelSpec> channelsFor(const spud::Session& s, const fs::path& file) {
  std::error_code ec;
  for (const auto& t : s.impactTests) {
    const fs::path rec = s.resolve(t.record, "impact_tests.record");
    if (!t.channels.empty() && fs::equivalent(rec, file, ec)) {
      std::vector<spud::ChannelSpec> out;
      for (const auto& name : t.channels)
        for (const auto& c : s.channels)
          if (c.channel == name) out.push_back(c);
      return out;
    }
  }
  return s.channels;
}

int runScope(const spud::cli::CliArgs& a, std::ostream& out, std::ostream& err) {
  if (a.positionals().size() != 1) throw spud::cli::UsageError{"expects exactly one FILE"};
  const fs::path file = a.positionals()[0];
  spud::acq::ImportOptions o;
  o.format = spud::acq::parseFormatName(a.option("format", "auto"), "--format");
  if (a.option("sample-interval")) o.sampleInterval = a.number("sample-interval", 0.0);
  o.resampleNonUniform = a.flag("resample");
  const spud::acq::ScopeRecord rec = spud::acq::importScopeCsv(file, o);

  ordered_json j;
  j["format"] = spud::acq::formatName(rec.format);
  j["model"] = rec.model;
  j["sample_interval_s"] = num(rec.sampleInterval);
  j["start_time_s"] = num(rec.startTime);
  j["samples"] = rec.samples();
  j["segments"] = rec.segmentStarts.size();
  j["uniform_time"] = rec.uniformTime;
  j["max_time_deviation_s"] = rec.maxTimeDeviation;
  j["channels"] = ordered_json::array();
  for (const auto& c : rec.channels) {
    const Stats s = stats(c.values);
    j["channels"].push_back({{"name", c.name}, {"label", c.label}, {"unit", c.unit}, {"min", num(s.min)},
                             {"max", num(s.max)}, {"mean", num(s.mean)}, {"rms", num(s.rms)},
                             {"clipped_samples", c.clippedSamples}, {"invalid_samples", c.invalidSamples},
                             {"probe_attenuation", num(c.probeAttenuation)}});
  }
  j["warnings"] = ordered_json::array();
  for (const auto& w : rec.warnings)
    j["warnings"].push_back(w.line ? rec.source + " line " + std::to_string(w.line) + ": " + w.message : rec.source + ": " + w.message);

  if (const auto sess = a.option("session")) {
    const spud::Session s = spud::readSession(*sess);
    spud::acq::ConditioningOptions co;
    const std::string dc = a.option("dc", "none");
    if (dc == "whole") co.dc = spud::acq::DcRemoval::WholeRecord;
    else if (dc == "pretrigger") co.dc = spud::acq::DcRemoval::PreTrigger;
    else if (dc != "none") throw spud::cli::UsageError{"--dc expects none|whole|pretrigger, got '" + dc + "'"};
    const auto sig = spud::acq::applyChannelMap(rec, channelsFor(s, fs::absolute(file)), co);
    j["physical"] = ordered_json::array();
    for (const auto& p : sig) {
      const Stats st = stats(p.values);
      ordered_json at = p.at.isHull() ? ordered_json("hull") : ordered_json{{"leg", p.at.leg}, {"height", p.at.height}};
      j["physical"].push_back({{"channel", p.channel}, {"quantity", p.quantity}, {"at", at}, {"unit", p.unit},
                               {"min", num(st.min)}, {"max", num(st.max)}, {"mean", num(st.mean)},
                               {"rms", num(st.rms)}, {"dc_offset", p.dcOffset}, {"clipped_samples", p.clippedSamples}});
    }
  }

  if (a.flag("json")) {
    out << j.dump(2) << "\n";
  } else {
    out << file.filename().string() << ": " << j["format"].get<std::string>() << (rec.model.empty() ? "" : " " + rec.model)
        << ", " << rec.samples() << " samples every " << rec.sampleInterval << " s\n";
    for (const auto& c : j["channels"])
      out << "  " << c["name"].get<std::string>() << " [" << c["unit"].get<std::string>() << "] min " << c["min"]
          << " max " << c["max"] << " rms " << c["rms"] << " clipped " << c["clipped_samples"] << "\n";
    if (j.contains("physical"))
      for (const auto& p : j["physical"])
        out << "  -> " << p["channel"].get<std::string>() << " " << p["quantity"].get<std::string>() << " ["
            << p["unit"].get<std::string>() << "] min " << p["min"] << " max " << p["max"] << "\n";
  }
  for (const auto& w : rec.warnings) err << "warning: " << (w.line ? "line " + std::to_string(w.line) + ": " : "") << w.message << "\n";
  return 0;
}

const bool registered = spud::cli::registerCommand(
    {"scope", "import an oscilloscope CSV export and summarise it",
     "scope FILE [--format auto|tektronix|rigol|keysight|siglent|picoscope|lecroy|owon|gwinstek|rohdeschwarz|plain] "
     "[--sample-interval S] [--resample] [--session SESSION [--dc none|whole|pretrigger]] [--json]",
     {"json", "resample"},
     {"format", "session", "sample-interval", "dc"},
     &runScope});

}  // namespace
