// Impact-test peak estimation: the single-mode Ceres fit of one zero-padded spectrum
// (the inner loop of analyseImpacts: hits x channels x modes), and the whole analysis of
// a 10k-sample, 4-channel record at the thesis's settings.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "calibration/impact/impact_analysis.h"
#include "calibration/impact/peak_estimators.h"
#include "calibration/impact/sdof_fit.h"
#include "core/dsp/fft.h"
#include "core/util/rng.h"

namespace {

Eigen::MatrixXd decays(Eigen::Index n, int channels, double fs) {
  const double fn = 8.78, zeta = 0.02, wn = 2 * std::numbers::pi * fn, wd = wn * std::sqrt(1 - zeta * zeta);
  spud::Rng rng(1);
  Eigen::MatrixXd x(n, channels);
  for (int c = 0; c < channels; ++c)
    for (Eigen::Index i = 0; i < n; ++i) {
      double v = 0.0;
      for (double th : {0.5, 5.2}) {
        const double t = i / fs - th;
        if (t >= 0) v += (1.0 - 0.2 * c) * std::exp(-zeta * wn * t) * std::sin(wd * t + 0.3 * c);
      }
      x(i, c) = v + 0.05 * rng.normal();
    }
  return x;
}

void BM_SdofSpectrumFit(benchmark::State& state) {
  const double fs = 1000.0;
  const Eigen::MatrixXd x = decays(4096, 1, fs);
  const Eigen::Index nfft = 16384;
  const Eigen::VectorXcd X = spud::dsp::rfft(x.col(0), nfft);
  const double df = fs / nfft;
  const auto k = static_cast<Eigen::Index>(8.78 / df);
  spud::cal::SdofFitOptions o;
  o.sampleRate = fs;
  o.df = df;
  o.kLow = k - 16;
  o.kHigh = k + 16;
  o.fInit = 8.7;
  o.zetaInit = 0.03;
  for (auto _ : state) benchmark::DoNotOptimize(spud::cal::fitSdofSpectrum(X, o).naturalFrequency);
}
BENCHMARK(BM_SdofSpectrumFit)->Unit(benchmark::kMicrosecond);

void BM_ImpactAnalysisFourChannels(benchmark::State& state) {
  spud::cal::ImpactRecord r;
  r.sampleRate = 1000.0;
  r.responses = decays(10000, 4, r.sampleRate);
  for (auto _ : state) benchmark::DoNotOptimize(spud::cal::analyseImpacts({r}, {}).modes.size());
}
BENCHMARK(BM_ImpactAnalysisFourChannels)->Unit(benchmark::kMillisecond);

}  // namespace
