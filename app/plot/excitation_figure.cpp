#include "app/plot/excitation_figure.h"

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "acquisition/excitation/signal_stats.h"
#include "acquisition/excitation/wav_file.h"
#include "acquisition/excitation/wav_report.h"
#include "app/plot/line_plot.h"

namespace spud::plot {

std::shared_ptr<FigureGrid> makeExcitationFigure(const ExcitationPreview& e) {
  auto grid = std::make_shared<FigureGrid>();
  grid->title = e.title;
  grid->columns = 1;
  grid->cellSize = QSize(900, 300);
  auto time = std::make_shared<LinePlot>();
  time->title = "drive signal";
  time->x = {"time (s)", false, {}, {}};
  time->y = {"drive (FS)", false, {}, {}};
  Series s;
  s.width = 1.0;
  s.x.resize(static_cast<std::size_t>(e.samples.size()));
  s.y.resize(s.x.size());
  for (Eigen::Index i = 0; i < e.samples.size(); ++i) {
    s.x[i] = e.rateHz > 0 ? i / e.rateHz : double(i);
    s.y[i] = e.samples[i];
  }
  if (!s.x.empty()) time->x.max = s.x.back();
  time->series.push_back(std::move(s));
  time->legend = false;
  grid->cells.push_back(time);
  if (e.psd.frequency.size() > 1) {
    auto psd = std::make_shared<LinePlot>();
    psd->title = QString("Welch PSD (%1 segments)").arg(e.psd.segments);
    psd->x = {"frequency (Hz)", false, 0.0, e.psd.frequency[e.psd.frequency.size() - 1]};
    psd->y = {"PSD (FS²/Hz)", true, {}, {}};
    Series p;
    double top = 0;
    for (Eigen::Index i = 0; i < e.psd.frequency.size(); ++i) {
      p.x.push_back(e.psd.frequency[i]);
      p.y.push_back(e.psd.psd[i]);
      top = std::max(top, e.psd.psd[i]);
    }
    if (top > 0) psd->y.min = top * 1e-6;  // six decades: out-of-band floor without quantization noise
    psd->series.push_back(std::move(p));
    psd->legend = false;
    if (e.bandHz) psd->spans.push_back({e.bandHz->first, e.bandHz->second, "band"});
    grid->cells.push_back(psd);
  }
  return grid;
}

dsp::Psd previewPsd(const Eigen::VectorXd& x, double rateHz) {
  const acq::SignalStats st = acq::measureSignal(x);
  const Eigen::Index n = st.activeEnd - st.activeBegin;
  if (n < 16 || rateHz <= 0) return {};
  Eigen::Index seg = 1;
  while (seg * 2 <= rateHz / 4 * 1.5) seg *= 2;
  while (seg > n) seg /= 2;
  dsp::WelchOptions o;
  o.sampleRate = rateHz;
  o.segment = seg;
  return dsp::welchPsd(x.segment(st.activeBegin, n), o);
}

std::shared_ptr<FigureGrid> makeExcitationFigure(const std::filesystem::path& wav) {
  const acq::WavReport rep = acq::analyzeWav(wav);
  const acq::WavData data = acq::readWav(wav);
  ExcitationPreview e;
  e.rateHz = rep.rateHz;
  e.samples = data.samples.col(0);
  if (!rep.channel.empty()) {
    e.psd = rep.channel[0].psd;
    const acq::SignalStats& st = rep.channel[0].stats;
    e.title = QString("%1: %2 Hz, %3, %4 s, RMS %5 FS, peak %6 FS, crest %7")
                  .arg(QString::fromStdString(wav.filename().string()))
                  .arg(rep.rateHz)
                  .arg(QString::fromStdString(rep.sampleFormat))
                  .arg(rep.durationSeconds(), 0, 'g', 4)
                  .arg(st.rms, 0, 'g', 3)
                  .arg(st.peak, 0, 'g', 3)
                  .arg(st.crestFactor, 0, 'g', 3);
  }
  std::filesystem::path side = wav;
  side.replace_extension(".json");
  std::ifstream f(side);
  if (f) {
    try {
      const nlohmann::json j = nlohmann::json::parse(f);
      if (j.contains("band_hz") && j["band_hz"].is_array() && j["band_hz"].size() == 2)
        e.bandHz = std::make_pair(j["band_hz"][0].get<double>(), j["band_hz"][1].get<double>());
    } catch (const std::exception&) {
      // A sidecar that does not parse only loses the band shading.
    }
  }
  return makeExcitationFigure(e);
}

}  // namespace spud::plot
