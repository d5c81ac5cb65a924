// spudlab-cli excite: writes a set of shaker drive files (.wav + sidecar .json).
//
//   spudlab-cli excite --type random --band 0,1000 --rate 2000 --samples 2048 --tail 4096
//                      --count 10 --seed 1 --format pcm24 --out DIR [--json]
#include <cerrno>
#include <cstdlib>
#include <iomanip>
#include <map>
#include <ostream>

#include <nlohmann/json.hpp>

#include "acquisition/excitation/excitation_set.h"
#include "app/cli/command_registry.h"
#include "core/util/error.h"

namespace {

using spud::cli::CliArgs;
using spud::cli::UsageError;
namespace acq = spud::acq;

std::uint64_t parseSeed(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || end == text.c_str() || *end != '\0' || errno == ERANGE)
    throw UsageError{"--seed expects a non-negative integer, got '" + text + "'"};
  return v;
}

acq::ExcitationOptions optionsFrom(const CliArgs& a) {
  acq::ExcitationOptions o;
  if (auto t = a.option("type")) o.type = acq::parseSignalType(*t);
  if (const auto b = a.numberPair("band", "LOW,HIGH in Hz (e.g. 0,1000)")) o.band = {b->first, b->second};
  o.sampleRateHz = a.number("rate", o.sampleRateHz);
  if (a.option("samples") && a.option("duration")) throw UsageError{"give --samples or --duration, not both"};
  if (a.option("samples")) o.samples = a.integer("samples", o.samples);
  if (a.option("duration")) o.samples = static_cast<Eigen::Index>(std::llround(a.number("duration", 0.0) * o.sampleRateHz));
  if (a.option("tail")) o.tailSamples = a.integer("tail", 0);
  o.periods = static_cast<int>(a.integer("periods", o.periods));
  o.burstOnFraction = a.number("on", o.burstOnFraction);
  if (auto s = a.option("sweep")) o.sweepLaw = acq::parseSweepLaw(*s);
  if (auto p = a.option("profile"))
    o.profile = acq::PsdProfile::parse(*p, acq::parsePsdUnit(a.option("profile-unit", "N^2/Hz"), "profile-unit"));
  if (auto s = a.option("seed")) o.seed = parseSeed(*s);
  o.count = static_cast<int>(a.integer("count", o.count));
  if (a.option("rms")) o.rmsFs = a.number("rms", 0.0);
  if (a.option("peak")) o.peakFs = a.number("peak", 0.0);
  o.crestLimit = a.number("crest", o.crestLimit);
  o.rampSeconds = a.number("ramp", o.rampSeconds);
  if (auto f = a.option("format")) o.format = acq::parseSampleFormat(*f);
  if (a.option("volts-per-fs")) o.voltsPerFs = a.number("volts-per-fs", 0.0);
  if (a.option("newtons-per-volt")) o.newtonsPerVolt = a.number("newtons-per-volt", 0.0);
  return o;
}

// The library names the option field ("crest_limit"); the technician typed "--crest".
[[noreturn]] void rethrowWithOptionName(const spud::InputError& e, bool durationGiven) {
  static const std::map<std::string, std::string> names = {
      {"type", "--type"},       {"band", "--band"},       {"rate", "--rate"},
      {"samples", "--samples"}, {"tail", "--tail"},       {"periods", "--periods"},
      {"on_fraction", "--on"},  {"sweep", "--sweep"},     {"profile", "--profile"},
      {"seed", "--seed"},       {"count", "--count"},     {"rms", "--rms"},
      {"peak", "--peak"},       {"crest_limit", "--crest"}, {"ramp", "--ramp"},
      {"format", "--format"},   {"volts_per_fs", "--volts-per-fs"}, {"newtons_per_volt", "--newtons-per-volt"},
      {"name", "--name"}};
  const auto it = names.find(e.where());
  if (it == names.end()) throw e;
  const std::string option = (e.where() == "samples" && durationGiven) ? "--duration" : it->second;
  const std::string what = e.what();
  throw spud::InputError(option, what.substr(std::min(what.size(), e.where().size() + 2)));
}

int runExcite(const CliArgs& a, std::ostream& out, std::ostream&) {
  if (!a.positionals().empty()) throw UsageError{"unexpected argument '" + a.positionals().front() + "'"};
  const auto dir = a.option("out");
  if (!dir) throw UsageError{"--out DIR is required (the folder for the .wav and .json files)"};
  std::vector<acq::ExcitationFile> files;
  acq::ExcitationOptions o;
  try {
    o = optionsFrom(a);
    files = acq::writeExcitationSet(o, *dir, a.option("name", "force"), a.flag("force"));
  } catch (const spud::InputError& e) {
    rethrowWithOptionName(e, a.option("duration").has_value());
  }

  if (a.flag("json")) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& f : files) {
      const auto& ex = f.excitation;
      list.push_back({{"path", f.wav.string()},
                      {"sidecar", f.sidecar.string()},
                      {"seed", ex.seed},
                      {"type", acq::signalTypeName(o.type)},
                      {"samples", ex.recordSamples},
                      {"tail_samples", ex.tailSamples},
                      {"frames", ex.samples.size()},
                      {"rate_hz", o.sampleRateHz},
                      {"format", acq::sampleFormatName(o.format)},
                      {"rms_fs", ex.stats.rms},
                      {"peak_fs", ex.stats.peak},
                      {"peak_dbfs", ex.stats.peakDb()},
                      {"crest_factor", ex.stats.crestFactor}});
    }
    out << nlohmann::json{{"files", list}}.dump(2) << "\n";
    return 0;
  }
  out << "wrote " << files.size() << " " << acq::signalTypeName(o.type) << " drive file(s), " << o.sampleRateHz
      << " S/s, " << acq::sampleFormatName(o.format) << ":\n";
  out << std::fixed;
  for (const auto& f : files) {
    const auto& s = f.excitation.stats;
    out << "  " << f.wav.string() << "  seed " << f.excitation.seed << "  " << f.excitation.recordSamples << "+"
        << f.excitation.tailSamples << " samples  rms " << std::setprecision(4) << s.rms << " FS  peak " << s.peak
        << " FS (" << std::setprecision(2) << s.peakDb() << " dBFS)  crest " << std::setprecision(3) << s.crestFactor
        << "\n";
  }
  return 0;
}

const bool registered = spud::cli::registerCommand(
    {"excite", "write shaker drive signals (.wav + .json sidecar)",
     "excite --out DIR [--type random|multisine|burst|sweep|profile] [--band LOW,HIGH] [--rate HZ]\n"
     "       [--samples N | --duration S] [--tail N] [--count N] [--seed N] [--format pcm16|pcm24|float]\n"
     "       [--rms FS | --peak FS] [--crest K] [--ramp S] [--periods N] [--on FRACTION] [--sweep linear|log]\n"
     "       [--profile F:L,...|FILE.csv] [--profile-unit N^2/Hz|g^2/Hz] [--volts-per-fs V] [--newtons-per-volt N]\n"
     "       [--name PREFIX] [--force] [--json]\n"
     "  Defaults: random, 0-1000 Hz, 2000 S/s, 2048 samples, tail 2x the record, 1 file, seed 1, pcm24,\n"
     "  0.2 FS RMS, crest limit 3, 50 ms cosine ramps. Files are PREFIX01.wav... (PREFIX 'force').\n"
     "  Refuses a band above Nyquist or of zero width, a record shorter than one period of the low\n"
     "  band edge, peaks above -1 dBFS, and existing files unless --force.",
     {"json", "force"},
     {"type", "band", "rate", "samples", "duration", "tail", "periods", "on", "sweep", "profile", "profile-unit", "seed",
      "count", "rms", "peak", "crest", "ramp", "format", "volts-per-fs", "newtons-per-volt", "out", "name"},
     &runExcite});

}  // namespace
