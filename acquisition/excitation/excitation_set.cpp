#include "acquisition/excitation/excitation_set.h"

#include <iomanip>
#include <sstream>

#include "acquisition/excitation/wav_file.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace spud::acq {

std::string excitationFileName(const std::string& prefix, int index, int count) {
  const int width = std::max<int>(2, static_cast<int>(std::to_string(count).size()));
  std::ostringstream s;
  s << prefix << std::setw(width) << std::setfill('0') << index + 1 << ".wav";
  return s.str();
}

nlohmann::json excitationSidecar(const ExcitationOptions& o, const Excitation& ex, const std::string& wavName) {
  using nlohmann::json;
  const double fs = o.sampleRateHz;
  json j;
  j["format"] = "spudlab-excitation/1";
  j["generator"] = std::string("spudlab ") + SPUDLAB_VERSION;
  j["file"] = wavName;
  j["type"] = signalTypeName(o.type);
  j["seed"] = ex.seed;
  j["band_hz"] = {ex.band.lowHz, ex.band.highHz};
  j["sample_rate_hz"] = fs;
  j["sample_format"] = sampleFormatName(o.format);
  j["channels"] = 1;
  j["samples"] = ex.recordSamples;        // the drive record, before the tail
  j["tail_samples"] = ex.tailSamples;     // zeros appended
  j["frames"] = ex.samples.size();
  j["ramp_s"] = o.rampSeconds;
  j["ramp_samples"] = ex.rampSamples;
  j["active_begin"] = ex.stats.activeBegin;
  j["active_end"] = ex.stats.activeEnd;
  j["rms_fs"] = ex.stats.rms;
  j["peak_fs"] = ex.stats.peak;
  j["peak_dbfs"] = ex.stats.peakDb();
  j["crest_factor"] = ex.stats.crestFactor;
  j["crest_limit"] = o.crestLimit;
  j["crest_limiter"] = {{"initial_crest_factor", ex.limiter.initialCrest},
                        {"iterations", ex.limiter.iterations},
                        {"final_clip", ex.limiter.finalClip}};
  switch (o.type) {
    case SignalType::Multisine:
      j["multisine"] = {{"period_samples", ex.periodSamples},
                        {"periods", ex.periods},
                        {"periodic_start_sample", ex.periodStart},
                        {"line_spacing_hz", fs / static_cast<double>(ex.periodSamples)}};
      break;
    case SignalType::BurstRandom:
      j["burst"] = {{"on_fraction", o.burstOnFraction}, {"on_samples", drivenCoreSamples(o)}};
      break;
    case SignalType::SweptSine:
      j["sweep"] = {{"law", sweepLawName(o.sweepLaw)}, {"start_hz", ex.band.lowHz}, {"end_hz", ex.band.highHz}};
      break;
    case SignalType::Profile: {
      json pts = json::array();
      for (const auto& p : o.profile.points()) pts.push_back({p.frequencyHz, p.level});
      j["profile"] = {{"unit", psdUnitName(o.profile.unit())}, {"breakpoints", pts}};
      if (ex.profileRms) j["profile"]["rms"] = *ex.profileRms;
      break;
    }
    case SignalType::Random: break;
  }
  if (o.voltsPerFs) {
    j["volts_per_fs"] = *o.voltsPerFs;
    j["rms_v"] = ex.stats.rms * *o.voltsPerFs;
    j["peak_v"] = ex.stats.peak * *o.voltsPerFs;
  }
  if (o.newtonsPerVolt) j["newtons_per_volt"] = *o.newtonsPerVolt;
  if (o.voltsPerFs && o.newtonsPerVolt) {
    j["newtons_per_fs"] = *o.voltsPerFs * *o.newtonsPerVolt;
    j["rms_n"] = ex.stats.rms * *o.voltsPerFs * *o.newtonsPerVolt;
    j["peak_n"] = ex.stats.peak * *o.voltsPerFs * *o.newtonsPerVolt;
  }
  return j;
}

std::vector<ExcitationFile> writeExcitationSet(const ExcitationOptions& o, const std::filesystem::path& folder,
                                               const std::string& prefix, bool overwrite) {
  validate(o);
  if (prefix.empty() || prefix.find('/') != std::string::npos)
    throw InputError("name", "file name prefix '" + prefix + "' must be non-empty and contain no '/'");
  std::vector<ExcitationFile> files(static_cast<size_t>(o.count));
  for (int i = 0; i < o.count; ++i) {
    auto& f = files[static_cast<size_t>(i)];
    f.wav = folder / excitationFileName(prefix, i, o.count);
    f.sidecar = std::filesystem::path(f.wav).replace_extension(".json");
    if (!overwrite)
      for (const auto& p : {f.wav, f.sidecar})
        if (std::filesystem::exists(p))
          throw InputError(p.string(), "the file already exists; use --force to overwrite it (nothing was written)");
  }
  // Generate every member first: a refusal that depends on the seed (a multisine that
  // cannot meet the crest limit) then leaves nothing half-written.
  for (int i = 0; i < o.count; ++i)
    files[static_cast<size_t>(i)].excitation = generateExcitation(o, o.seed + static_cast<std::uint64_t>(i));
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw Error("cannot create the folder " + folder.string() + ": " + ec.message());
  for (int i = 0; i < o.count; ++i) {
    auto& f = files[static_cast<size_t>(i)];
    writeWav(f.wav, f.excitation.samples, static_cast<int>(o.sampleRateHz), o.format, overwrite);
    writeFileAtomically(f.sidecar, excitationSidecar(o, f.excitation, f.wav.filename().string()).dump(2) + "\n");
  }
  return files;
}

}  // namespace spud::acq
