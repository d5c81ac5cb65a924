#pragma once
// WAV files through libsndfile: a durable, atomic, never-silently-overwriting writer for
// mono drive signals, and a reader for any WAV (or other libsndfile format) file.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "acquisition/excitation/excitation_options.h"

namespace spud::acq {

// Writes the mono FS samples (PCM samples rounded as quantize() does) at
// `rateHz` to `path`: libsndfile writes a temporary file in the same folder, which is
// fsync'ed and then renamed (overwrite) or hard-linked (no overwrite, so an existing
// file is never replaced even by a concurrent writer) onto `path`; the folder is
// fsync'ed too. A kill at any moment leaves the old file or the new one, never half of
// one. No PEAK chunk (it carries a time stamp) is written, so the bytes depend only on
// the samples, the rate and the format.
// Throws spud::InputError(path) when the file exists and !overwrite; spud::Error on I/O
// or when a sample exceeds the -1 dBFS ceiling (kPeakCeilingFs).
void writeWav(const std::filesystem::path& path, const Eigen::Ref<const Eigen::VectorXd>& samplesFs, int rateHz,
              SampleFormat format, bool overwrite);

struct WavData {
  int rateHz = 0;
  int channels = 0;
  Eigen::Index frames = 0;
  int sndfileFormat = 0;      // libsndfile's SF_FORMAT_* (major | subtype)
  std::string container;      // "wav", "wavex", "aiff", ... or libsndfile's name
  std::string sampleFormat;   // "pcm16", "pcm24", "pcm32", "pcm8", "float", "double" or libsndfile's name
  Eigen::MatrixXd samples;    // frames x channels, FS units (libsndfile's normalisation)
  // What was accepted but should be known: a chunk whose stated size exceeds the file (a
  // truncated copy; the frames present are read).
  std::vector<std::string> warnings;
};

// The most samples (frames x channels) readWav accepts: 2^27, 1 GiB of doubles (a drive
// file at 2 kS/s holds ~10^5).
constexpr long long kMaxWavSamples = 1LL << 27;

// Reads a whole file. Throws spud::InputError naming the path when libsndfile cannot
// open it (with its reason), when it holds no samples (0 frames), when it states more
// than kMaxWavSamples samples, or when the read falls short of the stated length.
WavData readWav(const std::filesystem::path& path);

}  // namespace spud::acq
