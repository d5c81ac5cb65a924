#include "acquisition/excitation/excitation_options.h"

#include <cmath>
#include <sstream>

#include "core/util/error.h"

namespace spud::acq {
namespace {

// Numbers as a technician reads them: 4 significant digits ("0.2971"), but whole
// numbers of Hz or samples never in exponent form ("48000", "2000.5").
std::string num(double v) {
  std::ostringstream s;
  if (std::abs(v) >= 1000.0 && std::abs(v) < 1e9) {
    s.setf(std::ios::fixed);
    s.precision(v == std::round(v) ? 0 : 1);
  } else {
    s.precision(4);
  }
  s << v;
  return s.str();
}

[[noreturn]] void refuse(const std::string& field, const std::string& problem) { throw InputError(field, problem); }

bool usesCrestLimiter(SignalType t) { return t != SignalType::SweptSine; }

}  // namespace

SignalType parseSignalType(const std::string& s, const std::string& field) {
  if (s == "random") return SignalType::Random;
  if (s == "multisine" || s == "periodic") return SignalType::Multisine;
  if (s == "burst") return SignalType::BurstRandom;
  if (s == "sweep" || s == "chirp") return SignalType::SweptSine;
  if (s == "profile") return SignalType::Profile;
  refuse(field, "unknown signal type '" + s + "'; use random, multisine, burst, sweep or profile");
}

SweepLaw parseSweepLaw(const std::string& s, const std::string& field) {
  if (s == "linear" || s == "lin") return SweepLaw::Linear;
  if (s == "log" || s == "logarithmic" || s == "exponential") return SweepLaw::Logarithmic;
  refuse(field, "unknown sweep law '" + s + "'; use linear or log");
}

SampleFormat parseSampleFormat(const std::string& s, const std::string& field) {
  if (s == "pcm16") return SampleFormat::Pcm16;
  if (s == "pcm24") return SampleFormat::Pcm24;
  if (s == "float" || s == "float32") return SampleFormat::Float32;
  refuse(field, "unknown sample format '" + s + "'; use pcm16, pcm24 or float");
}

std::string signalTypeName(SignalType t) {
  switch (t) {
    case SignalType::Random: return "random";
    case SignalType::Multisine: return "multisine";
    case SignalType::BurstRandom: return "burst";
    case SignalType::SweptSine: return "sweep";
    case SignalType::Profile: return "profile";
  }
  return "?";
}

std::string sweepLawName(SweepLaw l) { return l == SweepLaw::Linear ? "linear" : "log"; }

std::string sampleFormatName(SampleFormat f) {
  switch (f) {
    case SampleFormat::Pcm16: return "pcm16";
    case SampleFormat::Pcm24: return "pcm24";
    case SampleFormat::Float32: return "float";
  }
  return "?";
}

Band effectiveBand(const ExcitationOptions& o) {
  if (o.band) return *o.band;
  if (o.type == SignalType::Profile && !o.profile.empty()) return {o.profile.lowHz(), o.profile.highHz()};
  return {};
}

Eigen::Index drivenCoreSamples(const ExcitationOptions& o) {
  if (o.type == SignalType::BurstRandom)
    return static_cast<Eigen::Index>(std::llround(o.burstOnFraction * static_cast<double>(o.samples)));
  return o.samples;
}

Eigen::Index rampSamples(const ExcitationOptions& o) {
  return static_cast<Eigen::Index>(std::llround(o.rampSeconds * o.sampleRateHz));
}

Eigen::Index activeSamples(const ExcitationOptions& o) {
  if (o.type == SignalType::Multisine) return 2 * rampSamples(o) + static_cast<Eigen::Index>(o.periods) * o.samples;
  return drivenCoreSamples(o);
}

Eigen::Index recordSamples(const ExcitationOptions& o) {
  return o.type == SignalType::Multisine ? activeSamples(o) : o.samples;
}

Eigen::Index tailSamples(const ExcitationOptions& o) { return o.tailSamples.value_or(2 * recordSamples(o)); }

void validate(const ExcitationOptions& o) {
  const double fs = o.sampleRateHz;
  if (!std::isfinite(fs) || fs != std::round(fs) || fs < kMinSampleRateHz || fs > kMaxSampleRateHz)
    refuse("rate", "sample rate " + num(fs) + " Hz must be a whole number of Hz between " + num(kMinSampleRateHz) +
                       " and " + num(kMaxSampleRateHz) + " (2000 for the oscilloscope, 44100/48000/96000 for audio)");
  if (o.type == SignalType::Profile && o.profile.empty())
    refuse("profile", "a profile signal needs PSD breakpoints (frequency_hz:level,...)");

  // Band: the checks that protect the drive from aliasing and from an empty spectrum.
  const Band b = effectiveBand(o);
  const double nyquist = fs / 2.0;
  if (!std::isfinite(b.lowHz) || !std::isfinite(b.highHz) || b.lowHz < 0.0)
    refuse("band", "band " + num(b.lowHz) + "-" + num(b.highHz) + " Hz: the low edge must be >= 0 Hz");
  if (!(b.highHz > b.lowHz))
    refuse("band", "band " + num(b.lowHz) + "-" + num(b.highHz) +
                       " Hz has zero width; the high edge must be above the low edge");
  if (b.highHz > nyquist * (1.0 + 1e-12))
    refuse("band", "band high edge " + num(b.highHz) + " Hz is above the Nyquist frequency " + num(nyquist) +
                       " Hz (half the " + num(fs) + " Hz sample rate); lower the band or raise the rate");
  if (o.type == SignalType::SweptSine && o.sweepLaw == SweepLaw::Logarithmic && !(b.lowHz > 0.0))
    refuse("band", "a logarithmic sweep cannot start at 0 Hz; give a low band edge above 0");
  if (o.type == SignalType::Profile && (b.lowHz >= o.profile.highHz() || b.highHz <= o.profile.lowHz()))
    refuse("band", "band " + num(b.lowHz) + "-" + num(b.highHz) + " Hz does not overlap the profile (" +
                       num(o.profile.lowHz()) + "-" + num(o.profile.highHz()) + " Hz)");

  if (o.type == SignalType::BurstRandom && !(o.burstOnFraction > 0.0 && o.burstOnFraction <= 1.0))
    refuse("on_fraction", "burst on-time fraction " + num(o.burstOnFraction) + " must be in (0, 1]");
  if (o.type == SignalType::Multisine && (o.periods < 1 || o.periods > 10000))
    refuse("periods", "periods " + std::to_string(o.periods) + " must be between 1 and 10000");

  // Length: at least one period of the low band edge must fit in the driven part, and
  // the band must hold at least one DFT line of it.
  const Eigen::Index core = drivenCoreSamples(o);
  const std::string lengthField = o.type == SignalType::BurstRandom ? "on_fraction" : "samples";
  if (o.samples < 16) refuse("samples", std::to_string(o.samples) + " samples is too short (minimum 16)");
  const double coreSeconds = static_cast<double>(core) / fs;
  if (b.lowHz > 0.0 && coreSeconds < 1.0 / b.lowHz * (1.0 - 1e-9))
    refuse(lengthField, "the driven part lasts " + num(coreSeconds * 1e3) + " ms, less than one period (" +
                            num(1e3 / b.lowHz) + " ms) of the band's low edge " + num(b.lowHz) +
                            " Hz; use at least " + std::to_string(static_cast<long long>(std::ceil(fs / b.lowHz))) +
                            " samples");
  if (o.type != SignalType::SweptSine) {
    const double df = fs / static_cast<double>(core);
    const double firstLine = std::max(1.0, std::ceil(b.lowHz / df - 1e-9)) * df;
    if (firstLine > b.highHz * (1.0 + 1e-12))
      refuse(lengthField, "the band " + num(b.lowHz) + "-" + num(b.highHz) + " Hz holds no frequency line of a " +
                              std::to_string(core) + "-sample record (line spacing " + num(df) +
                              " Hz); lengthen the record or widen the band");
  }

  // Ramps: the shaker must never see a step, and the ramps must fit in the drive.
  if (!std::isfinite(o.rampSeconds) || o.rampSeconds < kMinRampSeconds)
    refuse("ramp", "ramp " + num(o.rampSeconds) + " s must be at least " + num(kMinRampSeconds) +
                       " s so that the shaker never sees a step");
  if (rampSamples(o) < 2)
    refuse("ramp", "ramp " + num(o.rampSeconds) + " s is shorter than 2 samples at " + num(fs) + " Hz");
  if (o.type != SignalType::Multisine && 2 * rampSamples(o) > core)
    refuse("ramp", "fade-in plus fade-out (2 x " + num(o.rampSeconds) + " s) is longer than the driven part (" +
                       num(coreSeconds) + " s)");

  if (o.tailSamples && *o.tailSamples < 0)
    refuse("tail", "tail of " + std::to_string(*o.tailSamples) + " samples must be >= 0");
  if (recordSamples(o) + tailSamples(o) > kMaxTotalSamples)
    refuse("samples", "the file would hold " + std::to_string(recordSamples(o) + tailSamples(o)) +
                          " samples, more than the " + std::to_string(kMaxTotalSamples) + " allowed");
  if (o.count < 1 || o.count > kMaxCount)
    refuse("count", "count " + std::to_string(o.count) + " must be between 1 and " + std::to_string(kMaxCount));
  // A set is generated in memory before the first file is written (so that a refusal
  // never leaves half a set on disk).
  if (static_cast<Eigen::Index>(o.count) * (recordSamples(o) + tailSamples(o)) > kMaxSetSamples)
    refuse("count", std::to_string(o.count) + " files of " + std::to_string(recordSamples(o) + tailSamples(o)) +
                        " samples exceed the " + std::to_string(kMaxSetSamples) + " samples one set may hold");

  // Level and crest factor: the -1 dBFS ceiling.
  if (!std::isfinite(o.crestLimit) || o.crestLimit < kMinCrestLimit || o.crestLimit > kMaxCrestLimit)
    refuse("crest_limit", "crest-factor limit " + num(o.crestLimit) + " must be between " + num(kMinCrestLimit) +
                              " and " + num(kMaxCrestLimit));
  if (o.rmsFs && o.peakFs) refuse("rms", "give either an RMS or a peak level, not both");
  if (o.peakFs && (!std::isfinite(*o.peakFs) || !(*o.peakFs > 0.0)))
    refuse("peak", "peak level " + num(*o.peakFs) + " FS must be > 0");
  if (o.peakFs && *o.peakFs > kPeakCeilingFs)
    refuse("peak", "peak level " + num(*o.peakFs) + " FS (" + num(20.0 * std::log10(*o.peakFs)) +
                       " dBFS) would clip: the limit is -1 dBFS (" + num(kPeakCeilingFs) + " FS)");
  if (o.rmsFs && (!std::isfinite(*o.rmsFs) || !(*o.rmsFs > 0.0)))
    refuse("rms", "RMS level " + num(*o.rmsFs) + " FS must be > 0");
  // A random drive's peaks reach crestLimit x RMS; a sweep's crest factor is fixed near
  // sqrt(2) and is checked once it is generated.
  if (o.rmsFs && usesCrestLimiter(o.type) && *o.rmsFs * o.crestLimit > kPeakCeilingFs)
    refuse("rms", "RMS level " + num(*o.rmsFs) + " FS with crest-factor limit " + num(o.crestLimit) +
                      " allows peaks of " + num(*o.rmsFs * o.crestLimit) + " FS, above the -1 dBFS ceiling (" +
                      num(kPeakCeilingFs) + " FS); lower the RMS to at most " + num(kPeakCeilingFs / o.crestLimit) +
                      " FS" +
                      (kPeakCeilingFs / *o.rmsFs >= kMinCrestLimit
                           ? " or the crest limit to at most " + num(kPeakCeilingFs / *o.rmsFs)
                           : std::string()));
  for (const auto& [field, v] : {std::pair{"volts_per_fs", o.voltsPerFs}, std::pair{"newtons_per_volt", o.newtonsPerVolt}})
    if (v && (!std::isfinite(*v) || !(*v > 0.0))) refuse(field, std::string(field) + " " + num(*v) + " must be > 0");
}

}  // namespace spud::acq
