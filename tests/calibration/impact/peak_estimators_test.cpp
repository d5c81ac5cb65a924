// Sub-bin peak estimators and windows against exact cases.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "calibration/impact/impact_windows.h"
#include "calibration/impact/peak_estimators.h"
#include "core/dsp/fft.h"

using namespace spud::cal;

TEST(PeakEstimators, LogParabolaIsExactOnAGaussianPeak) {
  Eigen::VectorXd p(64);
  for (int k = 0; k < 64; ++k) p[k] = std::exp(-std::pow((k - 20.3) / 3.0, 2));
  double peak = 0.0;
  EXPECT_NEAR(quadraticPeak(p, 20, 0.5, &peak), 20.3 * 0.5, 1e-12);
  EXPECT_NEAR(peak, 1.0, 1e-12);
}

TEST(PeakEstimators, JacobsenFindsAnOffBinTone) {
  const int n = 1024;
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = std::cos(2.0 * std::numbers::pi * 50.37 * i / n + 0.4);
  const Eigen::VectorXcd X = spud::dsp::rfft(x);
  EXPECT_NEAR(jacobsenPeak(X, 50, 1.0), 50.37, 0.01);
}

TEST(PeakEstimators, HalfPowerOfALorentzian) {
  // |1/(sigma + i(w - w0))|^2 sampled finely: half power at w0 +- sigma.
  const double df = 0.01, f0 = 10.0, zeta = 0.02;
  Eigen::VectorXd p(2000);
  for (int k = 0; k < 2000; ++k) {
    const double d = k * df - f0;
    p[k] = 1.0 / (zeta * zeta * f0 * f0 + d * d);
  }
  EXPECT_NEAR(halfPowerDamping(p, 1000, df), zeta, 1e-4);
}

TEST(PeakEstimators, FindPeaksKeepsTheLargestSeparatedMaxima) {
  Eigen::VectorXd p = Eigen::VectorXd::Constant(100, 1e-3);
  p[20] = 1.0, p[21] = 0.9, p[50] = 0.5, p[53] = 0.6, p[80] = 1e-4 + 1e-3;
  PeakSearch s;
  s.kMax = 98;
  s.separation = 4;
  s.maxPeaks = 5;
  s.prominence = 1.0;
  const auto k = findPeaks(p, s);
  ASSERT_EQ(k.size(), 2u);
  EXPECT_EQ(k[0], 20);
  EXPECT_EQ(k[1], 53);
  // A bump 1.5x the floor is noise, whatever its share of the largest peak.
  p[70] = 1.5e-3;
  s.relative = 1e-4;
  EXPECT_EQ(findPeaks(p, s).size(), 2u);
  // A bump on a resonance's skirt: far above the floor but not above its valley.
  Eigen::VectorXd q(100);
  for (int j = 0; j < 100; ++j) q[j] = 1.0 / (1e-2 + std::pow((j - 50) / 10.0, 2)) + 1e-4;
  q[30] *= 1.3;
  s.prominence = 4.0;
  const auto kk = findPeaks(q, s);
  ASSERT_EQ(kk.size(), 1u);
  EXPECT_EQ(kk[0], 50);
}

TEST(ImpactWindows, ExponentialReachesItsEndValueAndForceWindowTapers) {
  const double tau = exponentialTau(4096, 10, 1000.0, 0.01);
  const Eigen::VectorXd w = exponentialWindow(4096, 10, 1000.0, tau);
  EXPECT_EQ(w[5], 1.0);
  EXPECT_NEAR(w[4095], 0.01, 1e-12);
  const Eigen::VectorXd f = forceWindow(200, 10, 1000.0, 0.02, 0.005);
  EXPECT_EQ(f[30], 1.0);
  EXPECT_GT(f[32], 0.0);
  EXPECT_LT(f[32], 1.0);
  EXPECT_EQ(f[40], 0.0);
  EXPECT_NEAR(exponentialDampingCorrection(1.0, 1.0 / (2.0 * std::numbers::pi)), 1.0, 1e-15);
}
