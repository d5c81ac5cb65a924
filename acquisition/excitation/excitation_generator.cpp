#include "acquisition/excitation/excitation_generator.h"

#include <cmath>
#include <sstream>

#include "acquisition/excitation/fade.h"
#include "acquisition/excitation/signal_generators.h"
#include "core/util/error.h"

namespace spud::acq {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

double rmsOf(const Eigen::VectorXd& x) { return measureSignal(x).rms; }

// Multisine drive: `periods` copies of the core, preceded by the last `ramp` samples of
// a period and followed by the first `ramp` samples (periodic extensions), faded. The
// fades therefore never touch the periodic part, and no sample differs from the core
// except by a fade factor in [0, 1].
Eigen::VectorXd periodicDrive(const Eigen::VectorXd& core, int periods, Eigen::Index ramp) {
  const Eigen::Index p = core.size(), n = 2 * ramp + static_cast<Eigen::Index>(periods) * p;
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) y[i] = core[(((i - ramp) % p) + p) % p];
  applyFades(y, ramp);
  return y;
}

// The level in FS RMS the user asked for (or implied through the profile), or nullopt for
// a peak target.
std::optional<double> requestedRms(const ExcitationOptions& o, const std::optional<double>& profileRms) {
  if (o.peakFs) return std::nullopt;
  if (o.rmsFs) return *o.rmsFs;
  if (o.type == SignalType::Profile && o.profile.unit() == PsdUnit::NewtonSquaredPerHz && o.voltsPerFs &&
      o.newtonsPerVolt && profileRms) {
    const double rms = *profileRms / (*o.newtonsPerVolt * *o.voltsPerFs);
    if (rms * o.crestLimit > kPeakCeilingFs)
      throw InputError("profile", "the profile's " + num(*profileRms) + " N RMS is " + num(rms) +
                                      " FS RMS at " + num(*o.newtonsPerVolt) + " N/V and " + num(*o.voltsPerFs) +
                                      " V/FS; with crest limit " + num(o.crestLimit) + " its peaks would reach " +
                                      num(rms * o.crestLimit) + " FS, above the -1 dBFS ceiling (" +
                                      num(kPeakCeilingFs) + " FS); raise the generator's volts per full scale");
    return rms;
  }
  return kDefaultRmsFs;
}

}  // namespace

Excitation generateExcitation(const ExcitationOptions& o, std::uint64_t seed) {
  validate(o);
  Excitation ex;
  ex.seed = seed;
  ex.band = effectiveBand(o);
  ex.rampSamples = rampSamples(o);
  ex.recordSamples = recordSamples(o);
  ex.tailSamples = tailSamples(o);
  const double fs = o.sampleRateHz;
  const Eigen::Index n = drivenCoreSamples(o), ramp = ex.rampSamples;

  Eigen::VectorXd drive;
  if (o.type == SignalType::SweptSine) {
    drive = sweptSine(n, fs, ex.band.lowHz, ex.band.highHz, o.sweepLaw);
    applyFades(drive, ramp);
    ex.limiter.initialCrest = ex.limiter.crest = crestFactor(drive);
    if (ex.limiter.crest > o.crestLimit)
      throw InputError("crest_limit", "a swept sine with these fades has crest factor " + num(ex.limiter.crest) +
                                          ", above the limit " + num(o.crestLimit) +
                                          "; raise the limit or shorten the ramps");
  } else {
    SpectralCore core = o.type == SignalType::Profile ? profileCore(n, fs, ex.band, o.profile, seed)
                                                      : randomCore(n, fs, ex.band, seed);
    CrestLimitOptions lim;
    // A 0.1 % margin absorbs what rounding to the sample format does to the crest
    // factor, so enforceCrestLimit below rarely has a sample to touch.
    lim.limit = o.crestLimit * (1.0 - 1e-3);
    DriveRenderer render;
    if (o.type == SignalType::Multisine) {
      // A clip after repair would put energy between the lines: refuse instead.
      lim.allowFinalClip = false;
      render = [&](const Eigen::VectorXd& c) { return periodicDrive(c, o.periods, ramp); };
      ex.periodStart = ramp;
      ex.periodSamples = n;
      ex.periods = o.periods;
    } else {
      render = [&](const Eigen::VectorXd& c) {
        Eigen::VectorXd y = c;
        applyFades(y, ramp);
        return y;
      };
    }
    ex.limiter = limitCrestFactor(core.samples, core.target, render, lim, drive);
  }

  if (o.type == SignalType::Profile) {
    const Band b{std::max(ex.band.lowHz, o.profile.lowHz()), std::min(ex.band.highHz, o.profile.highHz())};
    ex.profileRms = o.profile.rms(b.lowHz, b.highHz);
  }

  // Level. The gain is capped a hair under the ceiling so that rounding to the format
  // (float32 rounds to nearest) can never lift the peak above -1 dBFS.
  const double peak = drive.cwiseAbs().maxCoeff();
  const std::optional<double> rms = requestedRms(o, ex.profileRms);
  double gain = rms ? *rms / rmsOf(drive) : *o.peakFs / peak;
  if (rms && peak * gain > kPeakCeilingFs)
    throw InputError("rms", "RMS level " + num(*rms) + " FS gives this " + signalTypeName(o.type) + " (crest factor " +
                                num(peak / rmsOf(drive)) + ") peaks of " + num(peak * gain) +
                                " FS, above the -1 dBFS ceiling (" + num(kPeakCeilingFs) + " FS); lower the RMS to at most " +
                                num(kPeakCeilingFs * rmsOf(drive) / peak) + " FS");
  gain = std::min(gain, kPeakCeilingFs * (1.0 - 1e-6) / peak);

  ex.samples = Eigen::VectorXd::Zero(ex.recordSamples + ex.tailSamples);
  Eigen::VectorXd stored = quantize(drive * gain, o.format);
  if (o.type != SignalType::SweptSine) enforceCrestLimit(stored, o.crestLimit, o.format);
  ex.samples.head(drive.size()) = stored;
  ex.stats = measureSignal(ex.samples);
  if (ex.stats.peak > kPeakCeilingFs)  // unreachable by construction; the last guard for the shaker
    throw Error("excitation: internal check failed, peak " + num(ex.stats.peak) + " FS exceeds -1 dBFS");
  return ex;
}

}  // namespace spud::acq
