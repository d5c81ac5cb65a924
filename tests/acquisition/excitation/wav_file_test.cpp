// WAV files as written, read back by libsndfile directly (not through readWav): rate,
// channels, frames and format exactly as requested, the stored codes equal to the
// generator's samples, byte-identical files for the same seed, no overwrite without
// force, no temporary files left, and the read-back report against the sidecar.
#include <gtest/gtest.h>

#include <sndfile.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "acquisition/excitation/excitation_set.h"
#include "acquisition/excitation/wav_file.h"
#include "acquisition/excitation/wav_report.h"
#include "core/util/atomic_file.h"
#include "test_helpers.h"

using namespace spud::acq;
using spud::acq::test::refuses;
using spud::acq::test::TempDir;

namespace {

struct SndRead {
  SF_INFO info{};
  std::vector<double> samples;
};

SndRead sndRead(const std::filesystem::path& p) {
  SndRead r;
  SNDFILE* sf = sf_open(p.c_str(), SFM_READ, &r.info);
  if (!sf) throw std::runtime_error("libsndfile cannot open " + p.string());
  r.samples.resize(static_cast<size_t>(r.info.frames * r.info.channels));
  sf_readf_double(sf, r.samples.data(), r.info.frames);
  sf_close(sf);
  return r;
}

std::string bytes(const std::filesystem::path& p) { return spud::readFile(p); }

ExcitationOptions small(SampleFormat f) {
  ExcitationOptions o;
  o.band = Band{0.0, 1000.0};
  o.samples = 2048;
  o.tailSamples = 4096;
  o.count = 2;
  o.format = f;
  return o;
}

}  // namespace

TEST(WavFile, EveryFormatReadsBackExactlyAsRequested) {
  TempDir dir("formats");
  const std::pair<SampleFormat, int> formats[] = {
      {SampleFormat::Pcm16, SF_FORMAT_PCM_16}, {SampleFormat::Pcm24, SF_FORMAT_PCM_24}, {SampleFormat::Float32, SF_FORMAT_FLOAT}};
  for (const auto& [fmt, subtype] : formats) {
    for (double rate : {2000.0, 48000.0}) {
      ExcitationOptions o = small(fmt);
      o.sampleRateHz = rate;
      o.samples = rate == 2000.0 ? 2048 : 24000;
      const auto files = writeExcitationSet(o, dir.path, sampleFormatName(fmt) + std::to_string(int(rate)) + "_");
      ASSERT_EQ(files.size(), 2u);
      for (const auto& f : files) {
        const SndRead r = sndRead(f.wav);
        EXPECT_EQ(r.info.samplerate, static_cast<int>(rate));
        EXPECT_EQ(r.info.channels, 1);
        EXPECT_EQ(r.info.frames, o.samples + 4096);
        EXPECT_EQ(r.info.format, SF_FORMAT_WAV | subtype) << sampleFormatName(fmt);
        // Stored values equal the generator's quantized samples, bit for bit.
        ASSERT_EQ(static_cast<Eigen::Index>(r.samples.size()), f.excitation.samples.size());
        for (size_t i = 0; i < r.samples.size(); ++i)
          ASSERT_EQ(r.samples[i], f.excitation.samples[static_cast<Eigen::Index>(i)]) << i;
        // The sidecar agrees with the file.
        const auto j = nlohmann::json::parse(bytes(f.sidecar));
        EXPECT_EQ(j["sample_rate_hz"].get<double>(), rate);
        EXPECT_EQ(j["samples"].get<long>(), o.samples);
        EXPECT_EQ(j["tail_samples"].get<long>(), 4096);
        EXPECT_EQ(j["sample_format"].get<std::string>(), sampleFormatName(fmt));
        EXPECT_EQ(j["seed"].get<std::uint64_t>(), f.excitation.seed);
        EXPECT_LE(j["peak_fs"].get<double>(), kPeakCeilingFs);
        EXPECT_LE(j["crest_factor"].get<double>(), 3.0);
      }
      EXPECT_EQ(files[0].excitation.seed + 1, files[1].excitation.seed);
    }
  }
  // Nothing but the .wav and .json files is left in the folder (no temporaries).
  for (const auto& e : std::filesystem::directory_iterator(dir.path)) {
    const auto ext = e.path().extension();
    EXPECT_TRUE(ext == ".wav" || ext == ".json") << e.path();
  }
}

TEST(WavFile, SameSeedGivesTheSameBytesWithoutATimeStamp) {
  TempDir dir("bytes");
  for (SampleFormat fmt : {SampleFormat::Pcm16, SampleFormat::Pcm24, SampleFormat::Float32}) {
    ExcitationOptions o = small(fmt);
    o.count = 1;
    const auto a = writeExcitationSet(o, dir.path / "a", "force");
    const auto b = writeExcitationSet(o, dir.path / "b", "force");
    const std::string ba = bytes(a[0].wav);
    EXPECT_EQ(ba, bytes(b[0].wav));
    // libsndfile's PEAK chunk (added to float files by default) holds the write time.
    EXPECT_EQ(ba.find("PEAK"), std::string::npos);
    EXPECT_EQ(ba.substr(0, 4), "RIFF");
    std::filesystem::remove_all(dir.path / "a");
    std::filesystem::remove_all(dir.path / "b");
  }
}

TEST(WavFile, NeverOverwritesUnlessForced) {
  TempDir dir("force");
  ExcitationOptions o = small(SampleFormat::Pcm24);
  writeExcitationSet(o, dir.path, "force");
  const std::string before = bytes(dir.path / "force02.wav");
  o.seed = 100;
  // Refused before anything is written: force01 keeps its old content too.
  const std::string first = bytes(dir.path / "force01.wav");
  EXPECT_TRUE(refuses([&] { writeExcitationSet(o, dir.path, "force"); }, (dir.path / "force01.wav").string(),
                      "use --force"));
  EXPECT_EQ(bytes(dir.path / "force01.wav"), first);
  // A sidecar alone also blocks.
  std::filesystem::remove(dir.path / "force01.wav");
  std::filesystem::remove(dir.path / "force02.wav");
  EXPECT_TRUE(refuses([&] { writeExcitationSet(o, dir.path, "force"); }, (dir.path / "force01.json").string(),
                      "already exists"));
  // The low-level writer refuses on its own as well.
  std::ofstream(dir.path / "x.wav") << "keep";
  EXPECT_TRUE(refuses([&] { writeWav(dir.path / "x.wav", Eigen::VectorXd::Zero(10), 2000, SampleFormat::Pcm16, false); },
                      (dir.path / "x.wav").string(), "already exists"));
  EXPECT_EQ(bytes(dir.path / "x.wav"), "keep");
  // With force, replaced.
  const auto files = writeExcitationSet(o, dir.path, "force", true);
  EXPECT_NE(bytes(dir.path / "force02.wav"), before);
  EXPECT_EQ(files[1].excitation.seed, 101u);
}

TEST(WavFile, ARefusedSetWritesNothing) {
  TempDir dir("refusedset");
  ExcitationOptions o = small(SampleFormat::Pcm24);
  o.type = SignalType::Multisine;
  o.samples = 2000;
  o.band = Band{199.5, 201.5};  // two tones: crest factor 2 at best
  o.crestLimit = 1.6;
  EXPECT_THROW(writeExcitationSet(o, dir.path / "set", "force"), spud::InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.path / "set"));
}

TEST(WavFile, WriterRefusesSamplesAboveTheCeiling) {
  TempDir dir("ceiling");
  Eigen::VectorXd x = Eigen::VectorXd::Zero(100);
  x[10] = 0.95;
  EXPECT_THROW(writeWav(dir.path / "hot.wav", x, 2000, SampleFormat::Float32, false), spud::Error);
  EXPECT_FALSE(std::filesystem::exists(dir.path / "hot.wav"));
}

TEST(WavReport, ReadsBackWhatTheSidecarRecords) {
  TempDir dir("report");
  ExcitationOptions o = small(SampleFormat::Pcm16);
  o.count = 1;
  o.voltsPerFs = 5.0;
  o.newtonsPerVolt = 2.0;
  const auto files = writeExcitationSet(o, dir.path, "force");
  const WavReport r = analyzeWav(files[0].wav);
  const auto j = nlohmann::json::parse(bytes(files[0].sidecar));
  EXPECT_EQ(r.rateHz, 2000);
  EXPECT_EQ(r.channels, 1);
  EXPECT_EQ(r.frames, 6144);
  EXPECT_EQ(r.container, "wav");
  EXPECT_EQ(r.sampleFormat, "pcm16");
  ASSERT_EQ(r.channel.size(), 1u);
  const auto& s = r.channel[0].stats;
  EXPECT_EQ(s.rms, j["rms_fs"].get<double>());
  EXPECT_EQ(s.peak, j["peak_fs"].get<double>());
  EXPECT_EQ(s.crestFactor, j["crest_factor"].get<double>());
  EXPECT_NEAR(j["rms_n"].get<double>(), s.rms * 10.0, 1e-12);
  EXPECT_EQ(j["active_end"].get<long>(), s.activeEnd);
  EXPECT_LE(s.activeEnd, 2048);
  // The PSD integrates to the mean square of the active span (Parseval, Welch-averaged).
  const auto& p = r.channel[0].psd;
  ASSERT_GT(p.psd.size(), 0);
  const double df = p.frequency[1] - p.frequency[0];
  EXPECT_NEAR(std::sqrt(p.psd.sum() * df), s.rms, 0.1 * s.rms);
}

TEST(WavReport, ReportsEachChannelOfAnyWav) {
  // A stereo 16-bit file written by libsndfile itself: channel 1 a half-scale sine,
  // channel 2 silent except one quarter-scale sample.
  TempDir dir("stereo");
  const auto path = dir.path / "stereo.wav";
  SF_INFO info{};
  info.samplerate = 48000;
  info.channels = 2;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* sf = sf_open(path.c_str(), SFM_WRITE, &info);
  ASSERT_NE(sf, nullptr);
  std::vector<short> frames(2 * 4800, 0);
  for (int i = 0; i < 4800; ++i) frames[2 * i] = static_cast<short>(std::lround(16384.0 * std::sin(2.0 * M_PI * 1000.0 * i / 48000.0)));
  frames[2 * 100 + 1] = 8192;
  sf_writef_short(sf, frames.data(), 4800);
  sf_close(sf);
  const WavReport r = analyzeWav(path);
  EXPECT_EQ(r.channels, 2);
  EXPECT_EQ(r.frames, 4800);
  EXPECT_EQ(r.sampleFormat, "pcm16");
  EXPECT_NEAR(r.durationSeconds(), 0.1, 1e-12);
  ASSERT_EQ(r.channel.size(), 2u);
  EXPECT_NEAR(r.channel[0].stats.peak, 0.5, 1e-4);
  EXPECT_NEAR(r.channel[0].stats.crestFactor, std::sqrt(2.0), 1e-3);
  EXPECT_EQ(r.channel[1].stats.peak, 0.25);
  EXPECT_EQ(r.channel[1].stats.activeBegin, 100);
  EXPECT_EQ(r.channel[1].stats.activeEnd, 101);
  // The PSD peaks at 1 kHz.
  const auto& p = r.channel[0].psd;
  Eigen::Index k = 0;
  p.psd.maxCoeff(&k);
  EXPECT_NEAR(p.frequency[k], 1000.0, p.frequency[1]);
}

TEST(WavReport, RefusesWhatIsNotASoundFile) {
  TempDir dir("notwav");
  std::ofstream(dir.path / "a.wav") << "this is not audio";
  EXPECT_THROW(analyzeWav(dir.path / "a.wav"), spud::InputError);
  EXPECT_THROW(analyzeWav(dir.path / "missing.wav"), spud::InputError);
}
