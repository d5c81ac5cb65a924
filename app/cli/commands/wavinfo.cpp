// spudlab-cli wavinfo: reads a .wav (any libsndfile format) back and reports its rate,
// length, format, RMS, peak, crest factor and PSD, with its sidecar .json if present.
//
//   spudlab-cli wavinfo FILE [--json] [--psd-segment N]
#include <filesystem>
#include <iomanip>
#include <ostream>

#include <nlohmann/json.hpp>

#include "acquisition/excitation/wav_report.h"
#include "app/cli/command_registry.h"
#include "core/util/atomic_file.h"

namespace {

using spud::cli::CliArgs;
using spud::cli::UsageError;
namespace acq = spud::acq;

nlohmann::json channelJson(const acq::WavChannelReport& c) {
  nlohmann::json j = {{"rms_fs", c.stats.rms},
                      {"peak_fs", c.stats.peak},
                      {"crest_factor", c.stats.crestFactor},
                      {"active_begin", c.stats.activeBegin},
                      {"active_end", c.stats.activeEnd}};
  // -inf (all-zero channel) is not JSON: null.
  j["peak_dbfs"] = c.stats.peak > 0.0 ? nlohmann::json(c.stats.peakDb()) : nlohmann::json(nullptr);
  if (c.psd.psd.size() > 0) {
    std::vector<double> f(c.psd.frequency.data(), c.psd.frequency.data() + c.psd.frequency.size());
    std::vector<double> p(c.psd.psd.data(), c.psd.psd.data() + c.psd.psd.size());
    j["psd"] = {{"segment", 2 * (c.psd.psd.size() - 1)},
                {"segments", c.psd.segments},
                {"window", "hann"},
                {"frequency_hz", f},
                {"fs2_per_hz", p}};
  } else {
    j["psd"] = nullptr;
  }
  return j;
}

int runWavinfo(const CliArgs& a, std::ostream& out, std::ostream&) {
  if (a.positionals().size() != 1) throw UsageError{"expects one FILE"};
  const std::filesystem::path path = a.positionals()[0];
  acq::WavReportOptions opt;
  opt.psdSegment = a.integer("psd-segment", 0);
  if (opt.psdSegment < 0) throw UsageError{"--psd-segment expects a positive sample count"};
  const acq::WavReport r = acq::analyzeWav(path, opt);
  const std::filesystem::path sidecarPath = std::filesystem::path(path).replace_extension(".json");

  if (a.flag("json")) {
    nlohmann::json j = {{"path", path.string()},      {"rate_hz", r.rateHz},
                        {"channels", r.channels},     {"frames", r.frames},
                        {"samples", r.frames},        {"duration_s", r.durationSeconds()},
                        {"container", r.container},   {"format", r.sampleFormat}};
    // Mono files (every drive file) carry their levels at the top level.
    if (r.channels == 1) j.update(channelJson(r.channel[0]));
    nlohmann::json chans = nlohmann::json::array();
    for (const auto& c : r.channel) chans.push_back(channelJson(c));
    if (r.channels > 1) j["channel"] = chans;
    j["warnings"] = r.warnings;
    std::error_code ec;
    if (std::filesystem::is_regular_file(sidecarPath, ec)) {
      try {
        j["sidecar"] = nlohmann::json::parse(spud::readFile(sidecarPath));
      } catch (const nlohmann::json::exception& e) {
        j["sidecar_error"] = sidecarPath.string() + ": not valid JSON (" + e.what() + ")";
      }
    }
    out << j.dump(2) << "\n";
    return 0;
  }
  out << path.string() << ": " << r.container << " " << r.sampleFormat << ", " << r.channels << " channel(s), "
      << r.rateHz << " S/s, " << r.frames << " frames (" << std::fixed << std::setprecision(3) << r.durationSeconds()
      << " s)\n";
  for (int c = 0; c < r.channels; ++c) {
    const auto& s = r.channel[static_cast<size_t>(c)].stats;
    out << "  channel " << c + 1 << ": active samples " << s.activeBegin << "-" << s.activeEnd << ", rms "
        << std::setprecision(4) << s.rms << " FS, peak " << s.peak << " FS (" << std::setprecision(2)
        << (s.peak > 0.0 ? s.peakDb() : -999.0) << " dBFS), crest factor " << std::setprecision(3) << s.crestFactor
        << "\n";
  }
  if (std::filesystem::exists(sidecarPath)) out << "  sidecar: " << sidecarPath.string() << "\n";
  for (const std::string& w : r.warnings) out << "  warning: " << w << "\n";
  return 0;
}

const bool registered = spud::cli::registerCommand(
    {"wavinfo", "read a .wav back: rate, length, RMS, peak, crest factor, PSD",
     "wavinfo FILE [--json] [--psd-segment N]\n"
     "  Levels are in full-scale units over the active span (first to last non-zero sample);\n"
     "  the PSD (FS^2/Hz, Welch, Hann, 50 % overlap) is in the JSON output.",
     {"json"}, {"psd-segment"}, &runWavinfo});

}  // namespace
