#pragma once
// An oscilloscope record as imported from a vendor CSV export: the samples of each
// channel in volts (or the file's own unit where it is not a voltage), the time base in
// seconds, and what the importer noticed on the way (warnings with line numbers,
// clipped samples, a non-uniform time column).
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace spud::acq {

// The layouts the importer knows. `Auto` detects from the header.
enum class ScopeFormat { Auto, Tektronix, Rigol, Keysight, Siglent, PicoScope, LeCroy, Owon, GwInstek, RohdeSchwarz, Plain };

// Lower-case name used by the CLI and JSON ("tektronix", "plain", ...).
std::string formatName(ScopeFormat f);
// Inverse of formatName; throws spud::InputError naming `field` for an unknown name.
ScopeFormat parseFormatName(const std::string& name, const std::string& field);

// Something the importer accepted but the technician should know about.
struct ImportWarning {
  std::size_t line = 0;  // 1-based line of the file, 0 when it concerns the whole file
  std::string message;   // a complete sentence
};

struct ScopeChannel {
  std::string name;      // canonical "CH<n>" where the vendor name maps to one, else as written
  std::string label;     // the column title as the file wrote it ("1", "Channel A", "CH1_Voltage(mV)")
  std::string unit;      // unit of `values` after prefix scaling: "V" for voltages, else as written
  std::string fileUnit;  // unit as written in the file ("mV", "(mV)", "Volt", "")
  std::vector<double> values;
  double probeAttenuation = std::numeric_limits<double>::quiet_NaN();  // header setting, NaN if absent
  std::size_t clippedSamples = 0;   // samples at a vendor overflow marker, +-inf, or beyond rails
  std::size_t invalidSamples = 0;   // NaN / empty fields (stored as NaN)
  std::size_t firstClippedSample = 0;
  std::size_t firstInvalidSample = 0;
};

struct ScopeRecord {
  ScopeFormat format = ScopeFormat::Plain;
  std::string model;                 // instrument model where the file states it
  std::string source;                // file name used in messages
  // Seconds between samples. For an explicit time column: (t_last - t_first)/(n - 1) of
  // each segment (the least-biased estimate when the column jitters); NaN when the file
  // carries no time information and none was given in ImportOptions.
  double sampleInterval = std::numeric_limits<double>::quiet_NaN();
  double startTime = 0.0;            // s, time of sample 0
  // The time column as read (s), one entry per sample; empty when the time axis is
  // implicit (start + i * interval). Cleared by resampling.
  std::vector<double> time;
  std::vector<ScopeChannel> channels;
  // First sample of each acquisition segment (LeCroy sequence mode); {0} for one segment.
  std::vector<std::size_t> segmentStarts{0};
  // Largest |t_i - (t_seg0 + k * interval)| over the explicit time column, in seconds.
  double maxTimeDeviation = 0.0;
  std::size_t maxTimeDeviationLine = 0;
  bool uniformTime = true;           // false when maxTimeDeviation > tolerance * interval or time goes back
  bool resampled = false;
  std::map<std::string, std::string> metadata;  // header keys and values as written
  std::vector<ImportWarning> warnings;

  std::size_t samples() const { return channels.empty() ? 0 : channels.front().values.size(); }
  // Index of the channel named `name` (canonical or label), or nullopt.
  std::optional<std::size_t> findChannel(const std::string& name) const;
  // Time of sample i, s (explicit column when present).
  double timeAt(std::size_t i) const {
    return time.empty() ? startTime + static_cast<double>(i) * sampleInterval : time[i];
  }
};

// 2^28 values, 2 GiB of doubles: an 8-channel record of 29 million rows (a scope holds at
// most a few million points per channel).
inline constexpr std::size_t kMaxScopeSamples = std::size_t{1} << 28;

struct ImportOptions {
  ScopeFormat format = ScopeFormat::Auto;
  // Sample interval (s) for files that carry no time axis (R&S without time column);
  // also overrides a header value when set.
  std::optional<double> sampleInterval;
  // Relative tolerance on the time column: uniform when max deviation <= tol * interval.
  double uniformTolerance = 0.01;
  // Resample a non-uniform time column onto a uniform grid (linear interpolation).
  bool resampleNonUniform = false;
  // Screen rails in volts (after units): samples at or beyond are flagged as clipped.
  std::optional<double> railLow, railHigh;
  // Actual probe attenuation per channel ("CH1" -> 10) when the scope was set wrong:
  // values are multiplied by actual / header setting (header setting 1 when absent).
  std::map<std::string, double> actualProbeAttenuation;
  // The most values (rows x (channels + time column)) one import holds; a larger file is
  // refused with its line instead of exhausting memory.
  std::size_t maxSamples = kMaxScopeSamples;
};

}  // namespace spud::acq
