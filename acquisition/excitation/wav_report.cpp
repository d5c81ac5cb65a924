#include "acquisition/excitation/wav_report.h"

#include <algorithm>
#include <cmath>

#include "acquisition/excitation/wav_file.h"

namespace spud::acq {
namespace {

Eigen::Index defaultSegment(int rateHz) {
  const double target = std::max(16.0, rateHz / 4.0);
  return static_cast<Eigen::Index>(std::llround(std::exp2(std::round(std::log2(target)))));
}

}  // namespace

WavReport analyzeWav(const std::filesystem::path& path, const WavReportOptions& opt) {
  const WavData d = readWav(path);
  WavReport r;
  r.path = path;
  r.rateHz = d.rateHz;
  r.channels = d.channels;
  r.frames = d.frames;
  r.container = d.container;
  r.sampleFormat = d.sampleFormat;
  r.warnings = d.warnings;
  for (int c = 0; c < d.channels; ++c) {
    WavChannelReport ch;
    const Eigen::VectorXd x = d.samples.col(c);
    ch.stats = measureSignal(x);
    const Eigen::Index active = ch.stats.activeEnd - ch.stats.activeBegin;
    Eigen::Index seg = opt.psdSegment > 0 ? opt.psdSegment : defaultSegment(d.rateHz);
    while (seg > active && seg > 16) seg /= 2;
    if (active >= seg && seg >= 16) {
      dsp::WelchOptions w;
      w.sampleRate = d.rateHz;
      w.segment = seg;
      ch.psd = dsp::welchPsd(x.segment(ch.stats.activeBegin, active), w);
    }
    r.channel.push_back(std::move(ch));
  }
  return r;
}

}  // namespace spud::acq
