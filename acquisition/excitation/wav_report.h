#pragma once
// Read-back report of a drive file: what the app shows as a preview and what the import
// step uses to pair a dynamic-test record with its drive. Levels in FS.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "acquisition/excitation/signal_stats.h"
#include "core/dsp/welch.h"

namespace spud::acq {

struct WavChannelReport {
  SignalStats stats;   // over the active span (first to last non-zero sample)
  dsp::Psd psd;        // Welch PSD of the active span, FS^2/Hz (empty if too short)
};

struct WavReport {
  std::filesystem::path path;
  int rateHz = 0;
  int channels = 0;
  Eigen::Index frames = 0;
  std::string container;     // "wav", ...
  std::string sampleFormat;  // "pcm16", "pcm24", "float", ...
  double durationSeconds() const { return rateHz > 0 ? static_cast<double>(frames) / rateHz : 0.0; }
  std::vector<WavChannelReport> channel;  // one per channel
  std::vector<std::string> warnings;      // readWav's (a truncated file, ...)
};

struct WavReportOptions {
  // Welch segment in samples; 0 picks the power of two nearest rate/4 (about 4 Hz
  // resolution), shortened to fit the active span. Hann window, 50 % overlap.
  Eigen::Index psdSegment = 0;
};

// Reads `path` with libsndfile (spud::InputError naming it when unreadable).
WavReport analyzeWav(const std::filesystem::path& path, const WavReportOptions& opt = {});

}  // namespace spud::acq
