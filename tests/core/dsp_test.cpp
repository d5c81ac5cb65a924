// FFT, Welch and the band-limited noise generator against analytic results.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/dsp/fft.h"
#include "core/dsp/random_signal.h"
#include "core/dsp/welch.h"
#include "core/util/error.h"
#include "support/expect_close.h"

using namespace spud;

TEST(Fft, SineLandsOnItsBinWithHalfLengthAmplitude) {
  const int n = 1024;
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = 3.0 * std::cos(2.0 * std::numbers::pi * 37.0 * i / n + 0.3);
  const Eigen::VectorXcd X = dsp::rfft(x);
  EXPECT_NEAR(std::abs(X[37]), 3.0 * n / 2.0, 1e-9 * n);
  EXPECT_NEAR(std::arg(X[37]), 0.3, 1e-12);
  EXPECT_LT(std::abs(X[36]), 1e-9);
  EXPECT_TRUE((dsp::irfft(X, n) - x).cwiseAbs().maxCoeff() < 1e-12);
}

TEST(Fft, ParsevalHoldsForZeroPaddedTransform) {
  Eigen::VectorXd x = dsp::bandLimitedNoise(1000, 1000.0, 0.0, 500.0, 7);
  const int nfft = 4096;
  const Eigen::VectorXcd X = dsp::rfft(x, nfft);
  double e = std::norm(X[0]) + std::norm(X[nfft / 2]);
  for (int k = 1; k < nfft / 2; ++k) e += 2.0 * std::norm(X[k]);
  EXPECT_TRUE(test::relClose(e / nfft, x.squaredNorm(), 1e-12));
}

// The workspace's plans come from shipped FFTW_PATIENT wisdom at 8192 and 16384 points (the
// time-domain objective's lengths) and from FFTW_ESTIMATE elsewhere: a different algorithm
// from rfft/irfft's, the same transform to rounding.
TEST(Fft, WorkspaceTransformsEqualThePlainOnesAtEveryPlanSource) {
  for (const Eigen::Index n : {Eigen::Index(8192), Eigen::Index(16384), Eigen::Index(4096)}) {
    const Eigen::VectorXd x = dsp::bandLimitedNoise(n, 2000.0, 0.0, 1000.0, 11);
    dsp::RealFftWorkspace ws(n);
    ws.time() = x;
    ws.forward();
    const Eigen::VectorXcd X = dsp::rfft(x);
    const double scale = X.cwiseAbs().maxCoeff();
    EXPECT_LT((Eigen::VectorXcd(ws.spectrum()) - X).cwiseAbs().maxCoeff(), 1e-13 * scale) << n;
    ws.backward();
    EXPECT_LT((Eigen::VectorXd(ws.time()) / static_cast<double>(n) - x).cwiseAbs().maxCoeff(), 1e-13 * x.cwiseAbs().maxCoeff()) << n;
  }
}

TEST(Fft, NextPowerOfTwoIsTheSmallestNotBelowTheMinimum) {
  EXPECT_EQ(dsp::nextPowerOfTwo(0), 1);
  EXPECT_EQ(dsp::nextPowerOfTwo(1), 1);
  EXPECT_EQ(dsp::nextPowerOfTwo(8192), 8192);
  EXPECT_EQ(dsp::nextPowerOfTwo(8193), 16384);
}

TEST(Welch, WhiteNoiseLevelIsVarianceOverHalfTheSampleRate) {
  // Unit-RMS white noise (all lines up to Nyquist): one-sided PSD = sigma^2 / (fs/2).
  const double fs = 2000.0;
  Eigen::VectorXd x = dsp::bandLimitedNoise(1 << 16, fs, 0.0, fs / 2, 3);
  dsp::WelchOptions o;
  o.sampleRate = fs;
  o.segment = 512;
  const dsp::Psd p = dsp::welchPsd(x, o);
  double mean = 0.0;
  for (Eigen::Index k = 5; k < p.psd.size() - 5; ++k) mean += p.psd[k];
  mean /= static_cast<double>(p.psd.size() - 10);
  EXPECT_TRUE(test::relClose(mean, 1.0 / (fs / 2.0), 0.02));
}

TEST(BandLimitedNoise, IsDeterministicAndConfinedToItsBand) {
  const Eigen::VectorXd a = dsp::bandLimitedNoise(4096, 2000.0, 200.0, 500.0, 11);
  const Eigen::VectorXd b = dsp::bandLimitedNoise(4096, 2000.0, 200.0, 500.0, 11);
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_NEAR(std::sqrt(a.squaredNorm() / 4096.0), 1.0, 1e-12);
  const Eigen::VectorXcd X = dsp::rfft(a);
  for (Eigen::Index k = 0; k < X.size(); ++k) {
    const double f = k * 2000.0 / 4096.0;
    if (f < 199.0 || f > 501.0) EXPECT_LT(std::abs(X[k]), 1e-9) << "line " << k;
  }
  EXPECT_THROW(dsp::bandLimitedNoise(4096, 2000.0, 200.0, 1500.0, 1), spud::Error);
}
