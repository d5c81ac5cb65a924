#include "acquisition/excitation/wav_file.h"

#include <fcntl.h>
#include <sndfile.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

#include "acquisition/excitation/signal_stats.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace spud::acq {
namespace {

std::string sysError(const std::string& what, const std::filesystem::path& p) {
  return what + " " + p.string() + ": " + std::strerror(errno);
}

// Removes the temporary file on every exit path that did not hand it over.
struct TempFile {
  std::filesystem::path path;
  bool keep = false;
  ~TempFile() {
    if (!keep) ::unlink(path.c_str());
  }
};

int subtypeOf(SampleFormat f) {
  switch (f) {
    case SampleFormat::Pcm16: return SF_FORMAT_PCM_16;
    case SampleFormat::Pcm24: return SF_FORMAT_PCM_24;
    case SampleFormat::Float32: return SF_FORMAT_FLOAT;
  }
  return 0;
}

void writeSamples(SNDFILE* sf, const Eigen::Ref<const Eigen::VectorXd>& x, SampleFormat f,
                  const std::filesystem::path& tmp) {
  sf_count_t written = 0;
  if (f == SampleFormat::Float32) {
    std::vector<float> v(static_cast<size_t>(x.size()));
    for (Eigen::Index i = 0; i < x.size(); ++i) v[static_cast<size_t>(i)] = static_cast<float>(x[i]);
    written = sf_write_float(sf, v.data(), static_cast<sf_count_t>(v.size()));
  } else {
    // Our own rounding (pcmCode), handed to libsndfile as the top bits of a 32-bit int,
    // which it stores without further arithmetic: the file holds exactly those codes.
    const int shift = f == SampleFormat::Pcm16 ? 16 : 8;
    std::vector<int> v(static_cast<size_t>(x.size()));
    for (Eigen::Index i = 0; i < x.size(); ++i)
      v[static_cast<size_t>(i)] = static_cast<int>(static_cast<unsigned>(pcmCode(x[i], f)) << shift);
    written = sf_write_int(sf, v.data(), static_cast<sf_count_t>(v.size()));
  }
  if (written != x.size())
    throw Error("cannot write " + tmp.string() + ": " + sf_strerror(sf) + " (" + std::to_string(written) + " of " +
                std::to_string(x.size()) + " samples written)");
}

std::string subtypeName(int subtype) {
  switch (subtype) {
    case SF_FORMAT_PCM_S8:
    case SF_FORMAT_PCM_U8: return "pcm8";
    case SF_FORMAT_PCM_16: return "pcm16";
    case SF_FORMAT_PCM_24: return "pcm24";
    case SF_FORMAT_PCM_32: return "pcm32";
    case SF_FORMAT_FLOAT: return "float";
    case SF_FORMAT_DOUBLE: return "double";
    default: break;
  }
  SF_FORMAT_INFO info{};
  info.format = subtype;
  if (sf_command(nullptr, SFC_GET_FORMAT_INFO, &info, sizeof(info)) == 0 && info.name) return info.name;
  return "subtype " + std::to_string(subtype);
}

std::string containerName(int major) {
  switch (major) {
    case SF_FORMAT_WAV: return "wav";
    case SF_FORMAT_WAVEX: return "wavex";
    case SF_FORMAT_RF64: return "rf64";
    case SF_FORMAT_AIFF: return "aiff";
    case SF_FORMAT_FLAC: return "flac";
    default: break;
  }
  SF_FORMAT_INFO info{};
  info.format = major;
  if (sf_command(nullptr, SFC_GET_FORMAT_INFO, &info, sizeof(info)) == 0 && info.name) return info.name;
  return "format " + std::to_string(major);
}

}  // namespace

void writeWav(const std::filesystem::path& path, const Eigen::Ref<const Eigen::VectorXd>& x, int rateHz,
              SampleFormat format, bool overwrite) {
  if (!overwrite && std::filesystem::exists(path))
    throw InputError(path.string(), "the file already exists; use --force to overwrite it");
  // The shaker's safety rule holds for every file this writer makes, not only for the
  // generator's: nothing above -1 dBFS.
  const double peak = x.size() ? x.cwiseAbs().maxCoeff() : 0.0;
  if (!(peak <= kPeakCeilingFs))
    throw Error("refusing to write " + path.string() + ": its peak " + std::to_string(peak) +
                " FS is above the -1 dBFS ceiling (" + std::to_string(kPeakCeilingFs) + " FS)");
  const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
  TempFile tmp{temporaryPathFor(path)};

  SF_INFO info{};
  info.samplerate = rateHz;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | subtypeOf(format);
  SNDFILE* sf = sf_open(tmp.path.c_str(), SFM_WRITE, &info);
  if (!sf) throw Error("cannot create " + tmp.path.string() + ": " + sf_strerror(nullptr));
  sf_command(sf, SFC_SET_ADD_PEAK_CHUNK, nullptr, SF_FALSE);
  try {
    writeSamples(sf, x, format, tmp.path);
  } catch (...) {
    sf_close(sf);
    throw;
  }
  if (sf_close(sf) != 0) throw Error("cannot finish " + tmp.path.string() + ": " + sf_strerror(nullptr));
  syncFile(tmp.path);

  if (overwrite) {
    if (::rename(tmp.path.c_str(), path.c_str()) != 0) throw Error(sysError("cannot replace", path));
    tmp.keep = true;
  } else if (::link(tmp.path.c_str(), path.c_str()) != 0) {
    if (errno == EEXIST) throw InputError(path.string(), "the file already exists; use --force to overwrite it");
    // Some file systems (FAT on a USB stick) have no hard links: check, then rename.
    if (std::filesystem::exists(path))
      throw InputError(path.string(), "the file already exists; use --force to overwrite it");
    if (::rename(tmp.path.c_str(), path.c_str()) != 0) throw Error(sysError("cannot create", path));
    tmp.keep = true;
  }
  syncFolder(dir);
}

WavData readWav(const std::filesystem::path& path) {
  SF_INFO info{};
  SNDFILE* sf = sf_open(path.c_str(), SFM_READ, &info);
  if (!sf) throw InputError(path.string(), std::string("cannot read the sound file: ") + sf_strerror(nullptr));
  struct Closer {
    SNDFILE* f;
    ~Closer() { sf_close(f); }
  } closer{sf};
  WavData d;
  d.rateHz = info.samplerate;
  d.channels = info.channels;
  d.frames = static_cast<Eigen::Index>(info.frames);
  d.sndfileFormat = info.format;
  d.container = containerName(info.format & SF_FORMAT_TYPEMASK);
  d.sampleFormat = subtypeName(info.format & SF_FORMAT_SUBMASK);
  if (info.channels < 1) throw InputError(path.string(), "the sound file has no channels");
  if (info.samplerate < 1) throw InputError(path.string(), "the sound file states no sample rate");
  if (info.frames <= 0) throw InputError(path.string(), "the sound file holds no samples (0 frames)");
  if (info.frames > kMaxWavSamples / info.channels)
    throw InputError(path.string(), "the sound file states " + std::to_string(info.frames) + " frames of " +
                                        std::to_string(info.channels) + " channel(s), more than the " +
                                        std::to_string(kMaxWavSamples) + " samples SpudLab reads");
  // Read in blocks, so that memory follows the samples actually there, not the length a
  // damaged header claims. libsndfile interleaves channels frame by frame: the buffer is
  // channels x frames column-major, transposed at the end.
  std::vector<double> buf;
  constexpr sf_count_t kBlock = 65536;
  sf_count_t got = 0;
  while (got < info.frames) {
    const sf_count_t want = std::min(kBlock, info.frames - got);
    buf.resize(static_cast<std::size_t>((got + want) * info.channels));
    const sf_count_t n = sf_readf_double(sf, buf.data() + got * info.channels, want);
    got += std::max<sf_count_t>(n, 0);
    if (n < want) break;
  }
  if (got != info.frames)
    throw InputError(path.string(), "the file ends early: read " + std::to_string(got) + " of " +
                                        std::to_string(info.frames) + " frames");
  d.samples = Eigen::Map<const Eigen::MatrixXd>(buf.data(), d.channels, d.frames).transpose();
  // libsndfile clamps a chunk that claims more bytes than the file holds and notes it in
  // its log as "data : 2147483392 (should be 128)".
  std::string log(4096, '\0');
  sf_command(sf, SFC_GET_LOG_INFO, log.data(), static_cast<int>(log.size()));
  log.resize(std::strlen(log.c_str()));
  for (std::size_t a = 0; a < log.size();) {
    const std::size_t b = std::min(log.find('\n', a), log.size());
    const std::string line = log.substr(a, b - a);
    const auto colon = line.find(" : "), should = line.find(" (should be ");
    if (colon != std::string::npos && should != std::string::npos && line.back() == ')') {
      std::string chunk = line.substr(0, colon);
      chunk.erase(chunk.find_last_not_of(' ') + 1);
      d.warnings.push_back("the " + chunk + " chunk states " + line.substr(colon + 3, should - colon - 3) +
                           " bytes but the file holds " + line.substr(should + 12, line.size() - should - 13) +
                           " (a truncated copy?); the " + std::to_string(d.frames) + " frames present were read");
    }
    a = b + 1;
  }
  return d;
}

}  // namespace spud::acq
