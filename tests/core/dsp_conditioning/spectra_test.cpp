// Zero-padded FFT, Welch PSD / cross-PSD and Parzen smoothing against analytic results
// and an independent (naive DFT) computation.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>

#include "core/dsp/parzen.h"
#include "core/dsp/random_signal.h"
#include "core/dsp/spectrum.h"
#include "core/dsp/welch.h"
#include "core/dsp/windows.h"
#include "core/util/error.h"
#include "support/expect_close.h"

using namespace spud;
constexpr double kPi = std::numbers::pi;

TEST(ZeroPaddedSpectrum, ImpactResolutionAndSineAmplitude) {
  // 4096 points at 1 kS/s: 0.244 Hz lines.
  Eigen::VectorXd x(4096);
  for (int i = 0; i < 4096; ++i) x[i] = 2.5 * std::sin(2 * kPi * 400 * i / 4096.0);
  const dsp::Spectrum s = dsp::zeroPaddedSpectrum(x, 1000.0, 4096);
  EXPECT_DOUBLE_EQ(s.frequency[1], 1000.0 / 4096.0);
  EXPECT_TRUE(test::relClose(s.amplitude()[400], 2.5, 1e-9));
  EXPECT_TRUE(test::relClose(s.frequency[400], 400 * 1000.0 / 4096.0, 1e-12));
}

TEST(ZeroPaddedSpectrum, TrailingZerosRefineTheGridAndKeepTheAmplitude) {
  // 2048 samples at 2 kS/s + 14336 zeros = 16384 points: 0.122 Hz lines; a sine with 150 cycles in
  // 2048 samples lands on line 8 * 150 with its full amplitude.
  Eigen::VectorXd x(2048);
  for (int i = 0; i < 2048; ++i) x[i] = 1.7 * std::cos(2 * kPi * 150 * i / 2048.0 + 0.4);
  const dsp::Spectrum s = dsp::zeroPaddedSpectrum(x, 2000.0, 2048 + 14336);
  EXPECT_EQ(s.X.size(), 8193);
  EXPECT_TRUE(test::relClose(s.frequency[1], 2000.0 / 16384.0, 1e-12));
  EXPECT_TRUE(test::relClose(s.amplitude()[1200], 1.7, 1e-9));
  EXPECT_NEAR(std::arg(s.X[1200]), 0.4, 1e-9);
  // Parseval with padding: energy of the padded transform equals the signal's.
  double e = std::norm(s.X[0]) + std::norm(s.X[8192]);
  for (int k = 1; k < 8192; ++k) e += 2 * std::norm(s.X[k]);
  EXPECT_TRUE(test::relClose(e / 16384.0, x.squaredNorm(), 1e-12));
}

TEST(WelchPsd, SinePowerIntegratesToHalfTheSquaredAmplitude) {
  const double fs = 1000.0, A = 3.0;
  Eigen::VectorXd x(8192);
  for (int i = 0; i < x.size(); ++i) x[i] = A * std::sin(2 * kPi * 64 * i / 512.0);  // on line 64 of 512
  dsp::WelchOptions o;
  o.sampleRate = fs;
  o.segment = 512;
  const dsp::Psd p = dsp::welchPsd(x, o);
  const double df = fs / 512.0;
  EXPECT_TRUE(test::relClose(p.psd.sum() * df, A * A / 2.0, 1e-9));
  Eigen::Index peak;
  p.psd.maxCoeff(&peak);
  EXPECT_TRUE(test::relClose(p.frequency[peak], 125.0, 1e-12));
}

TEST(WelchCsd, MatchesANaiveDftComputation) {
  const int seg = 64, n = 64 * 12;
  const double fs = 500.0;
  const Eigen::VectorXd a = dsp::bandLimitedNoise(n, fs, 0.0, fs / 2, 21);
  const Eigen::VectorXd b = dsp::bandLimitedNoise(n, fs, 0.0, fs / 2, 22);
  Eigen::MatrixXd x(n, 2);
  x.col(0) = a;
  x.col(1) = 0.5 * a + b;
  dsp::WelchOptions o;
  o.sampleRate = fs;
  o.segment = seg;
  o.overlap = 32;
  const dsp::CrossSpectrum S = dsp::welchCsd(x, o);
  // Independent: periodic Hann, O(N^2) DFT, same scaling 2/(fs sum w^2), DC/Nyquist single.
  Eigen::VectorXd w(seg);
  for (int i = 0; i < seg; ++i) w[i] = 0.5 - 0.5 * std::cos(2 * kPi * i / seg);
  const double norm = 2.0 / (fs * w.squaredNorm());
  int segments = 0;
  std::vector<std::complex<double>> s01(seg / 2 + 1), s00(seg / 2 + 1);
  for (int start = 0; start + seg <= n; start += seg - 32, ++segments) {
    Eigen::VectorXd u = x.col(0).segment(start, seg), v = x.col(1).segment(start, seg);
    u.array() -= u.mean();
    v.array() -= v.mean();
    for (int k = 0; k <= seg / 2; ++k) {
      std::complex<double> U = 0, V = 0;
      for (int i = 0; i < seg; ++i) {
        const std::complex<double> e = std::polar(1.0, -2 * kPi * k * i / seg);
        U += w[i] * u[i] * e;
        V += w[i] * v[i] * e;
      }
      const double f = (k == 0 || k == seg / 2) ? 0.5 : 1.0;
      s01[k] += f * norm * U * std::conj(V);
      s00[k] += f * norm * std::norm(U);
    }
  }
  ASSERT_EQ(S.segments, segments);
  double worst = 0;
  for (int k = 1; k < seg / 2; ++k) {
    const std::complex<double> ref = s01[k] / static_cast<double>(segments);
    worst = std::max(worst, std::abs(S.S[k](0, 1) - ref) / std::abs(ref));
    EXPECT_TRUE(test::relClose(S.S[k](0, 0).real(), s00[k].real() / segments, 1e-9)) << k;
  }
  std::cout << "[welchCsd vs naive DFT] worst relative difference " << worst << "\n";
  EXPECT_LT(worst, 1e-9);
}

TEST(Parzen, WeightsFollowAppendixB) {
  const int p = 8;
  const Eigen::VectorXd w = dsp::parzenWeights(p);
  for (int j = -p; j <= p; ++j) {
    const double r = std::abs(j) / 8.0;
    const double ref = std::abs(j) <= 4 ? 1 - 6 * r * r + 6 * r * r * r : 2 * std::pow(1 - r, 3);
    EXPECT_NEAR(w[j + p], ref, 1e-15) << j;
  }
  EXPECT_DOUBLE_EQ(w[p], 1.0);
  EXPECT_DOUBLE_EQ(w[0], 0.0);
  EXPECT_DOUBLE_EQ(w[p + 4], 0.25);  // both branches meet at p/2
}

TEST(Parzen, SmoothingKeepsConstantsAndLinesAndLowersVariance) {
  Eigen::VectorXd c = Eigen::VectorXd::Constant(100, 2.5);
  EXPECT_LT((dsp::parzenSmooth(c, 6) - c).cwiseAbs().maxCoeff(), 1e-14);
  Eigen::VectorXd lin = Eigen::VectorXd::LinSpaced(100, 0.0, 99.0);
  const Eigen::VectorXd s = dsp::parzenSmooth(lin, 6);
  EXPECT_LT((s.segment(6, 88) - lin.segment(6, 88)).cwiseAbs().maxCoeff(), 1e-12);
  const double fs = 1000;
  dsp::WelchOptions o;
  o.sampleRate = fs;
  o.segment = 1024;
  const dsp::Psd raw = dsp::welchPsd(dsp::bandLimitedNoise(4096, fs, 0, fs / 2, 5), o);
  const Eigen::VectorXd sm = dsp::parzenSmooth(raw.psd, 8);
  auto var = [](const Eigen::VectorXd& v) { return (v.array() - v.mean()).square().mean(); };
  std::cout << "[Parzen p=8] PSD variance ratio smoothed/raw " << var(sm.segment(20, 400)) / var(raw.psd.segment(20, 400)) << "\n";
  EXPECT_LT(var(sm.segment(20, 400)), 0.5 * var(raw.psd.segment(20, 400)));
  Eigen::VectorXcd z = Eigen::VectorXcd::Constant(30, std::complex<double>(1, -2));
  EXPECT_LT((dsp::parzenSmooth(z, 3) - z).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(ImpactWindows, ForceAndExponentialShapes) {
  const Eigen::VectorXd f = dsp::forceWindow(100, 10, 4);
  EXPECT_EQ(f.head(10).sum(), 10.0);
  EXPECT_GT(f[10], 0.0);
  EXPECT_LT(f[13], f[10]);
  EXPECT_EQ(f.tail(86).sum(), 0.0);
  const dsp::ExponentialWindow e = dsp::exponentialWindow(4096, 1000.0, 0.01);
  EXPECT_NEAR(e.w[4095], 0.01, 1e-12);
  EXPECT_DOUBLE_EQ(e.w[0], 1.0);
  // A mode exp(-zeta w t) cos(wd t) times the window decays as zeta' = zeta + 1/(tau w).
  const double w = 2 * kPi * 20.0;
  EXPECT_NEAR(e.addedDampingRatio(w), 1.0 / (e.tau * w), 1e-15);
  EXPECT_NEAR(std::log(e.w[1000] / e.w[2000]), 1.0 / e.tau, 1e-9);
  EXPECT_THROW(dsp::forceWindow(10, 0), spud::Error);
  EXPECT_THROW(dsp::exponentialWindow(10, 1000, 0.0), spud::Error);
}
