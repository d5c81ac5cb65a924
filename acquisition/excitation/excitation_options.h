#pragma once
// What a technician asks of the shaker drive generator, and the checks that keep the
// shaker and the signal generator safe. Every refusal is a spud::InputError whose where()
// names the field ("band", "rms", ...) and whose message states the violated limit.
//
// Units: frequencies in Hz, durations in s, sample counts in samples, levels as a
// fraction of digital full scale (FS: 1.0 = the largest sample the file can hold).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

#include "acquisition/excitation/psd_profile.h"

namespace spud::acq {

enum class SignalType {
  Random,       // band-limited Gaussian noise, one record (ramped at both ends)
  Multisine,    // periodic random-phase multisine: exactly periodic in `samples`
  BurstRandom,  // random noise for burstOnFraction of the record, then zeros
  SweptSine,    // linear or logarithmic chirp from band low to band high
  Profile,      // random noise shaped to a user PSD profile
};
enum class SweepLaw { Linear, Logarithmic };
enum class SampleFormat { Pcm16, Pcm24, Float32 };

// Parse the CLI spellings ("random", "multisine", "burst", "sweep", "profile";
// "linear", "log"; "pcm16", "pcm24", "float"); throw InputError naming `field`.
SignalType parseSignalType(const std::string& s, const std::string& field = "type");
SweepLaw parseSweepLaw(const std::string& s, const std::string& field = "sweep");
SampleFormat parseSampleFormat(const std::string& s, const std::string& field = "format");
std::string signalTypeName(SignalType t);
std::string sweepLawName(SweepLaw l);
std::string sampleFormatName(SampleFormat f);

// The -1 dBFS ceiling that no sample may exceed (headroom for the generator's DAC and
// its reconstruction filter overshoot): 10^(-1/20) = 0.8913 FS.
inline constexpr double kPeakCeilingFs = 0.89125093813374556;

struct Band {
  double lowHz = 0.0;
  double highHz = 1000.0;
};

struct ExcitationOptions {
  SignalType type = SignalType::Random;
  // Pass band. Unset: 0-1000 Hz, or the profile's breakpoint range for Profile.
  std::optional<Band> band;
  double sampleRateHz = 2000.0;  // integer; the oscilloscope's 2 kS/s by default
  // Driven length in samples: the whole record for Random/SweptSine/BurstRandom (ramps
  // included), one period for Multisine.
  Eigen::Index samples = 2048;
  // Zeros appended after the drive. Unset: twice the driven length, as the study did.
  std::optional<Eigen::Index> tailSamples;
  int periods = 1;                 // Multisine: periods in the file (lead-in/out added)
  double burstOnFraction = 0.5;    // BurstRandom: fraction of `samples` that is driven
  SweepLaw sweepLaw = SweepLaw::Linear;
  PsdProfile profile;              // Profile: the spectral shape (and level, see below)
  std::uint64_t seed = 1;          // file i (0-based) uses seed + i
  int count = 1;                   // number of files
  // Level: at most one of the two. Neither: 0.2 FS RMS, except a Profile in N^2/Hz with
  // both scalings given, whose own RMS level is converted to FS.
  std::optional<double> rmsFs;
  std::optional<double> peakFs;
  double crestLimit = 3.0;         // peak / RMS after limiting (sigma clipping at k RMS)
  double rampSeconds = 0.05;       // cosine fade-in and fade-out
  SampleFormat format = SampleFormat::Pcm24;
  std::optional<double> voltsPerFs;     // generator output at full scale, V
  std::optional<double> newtonsPerVolt; // shaker force per generator volt, N/V
};

// Limits enforced by validate().
inline constexpr double kMinSampleRateHz = 1000.0;
inline constexpr double kMaxSampleRateHz = 192000.0;
inline constexpr Eigen::Index kMaxTotalSamples = 20'000'000;  // per file
inline constexpr Eigen::Index kMaxSetSamples = 100'000'000;   // all files of a set
inline constexpr double kMinCrestLimit = 1.5;
inline constexpr double kMaxCrestLimit = 10.0;
inline constexpr double kMinRampSeconds = 0.001;
inline constexpr int kMaxCount = 999;
inline constexpr double kDefaultRmsFs = 0.2;

// The band the generator uses (defaults resolved; not validated).
Band effectiveBand(const ExcitationOptions& o);
// Samples that carry the drive before ramps and tail: the record, the burst's on-time,
// or one multisine period.
Eigen::Index drivenCoreSamples(const ExcitationOptions& o);
Eigen::Index rampSamples(const ExcitationOptions& o);
// Length of the ramped drive in the file (excluding the burst's off-time and the tail).
Eigen::Index activeSamples(const ExcitationOptions& o);
// Record length before the tail: the active part plus the burst's off-time.
Eigen::Index recordSamples(const ExcitationOptions& o);
Eigen::Index tailSamples(const ExcitationOptions& o);

// Throws spud::InputError (where() = field name) for the first violated rule: sample
// rate, band (zero width, negative, above Nyquist, no DFT line inside), a duration below
// one period of the low band edge, ramps that do not fit, a level that would exceed the
// -1 dBFS ceiling (peak) or that the crest limit cannot keep below it (RMS), counts,
// scalings and the PSD profile.
void validate(const ExcitationOptions& o);

}  // namespace spud::acq
