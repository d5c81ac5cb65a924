// Sub-bin accuracy of the impact analysis on analytic SDOF/2DOF decays with 5% noise at
// the thesis's settings (1 kS/s, 10k points, 4096-point segments: 0.244 Hz resolution):
// the natural frequency must come out within 0.02 Hz, far better than a bin.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "calibration/impact/impact_analysis.h"
#include "core/util/error.h"
#include "synthetic_decay.h"

using namespace spud;
using namespace spud::cal;

namespace {
constexpr double fs = 1000.0;
}  // namespace

TEST(ImpactAnalysis, SdofFrequencyWithinTwoHundredthsOfAHertz) {
  double worst = 0.0, worstQ = 0.0, worstJ = 0.0, worstZ = 0.0, worstZhp = 0.0;
  int trial = 0;
  for (double fn : {8.78, 8.85, 8.90, 12.31}) {
    for (double zeta : {0.01, 0.02}) {
      Eigen::MatrixXd shapes(2, 1), phases(2, 1);
      shapes << 1.0, 0.6;
      phases << 0.2, -1.0;
      const auto r = test::decayRecord(10000, fs, {0.5, 5.3}, {{fn, zeta}}, shapes, phases, 0.05, 100 + trial++);
      const ImpactSummary s = analyseImpacts({r}, {});
      ASSERT_EQ(s.hits.size(), 2u);
      ASSERT_GE(s.modes.size(), 1u);
      EXPECT_NEAR(s.resolution, 0.244, 0.001);
      const ModeEstimate& m = s.modes.front();
      EXPECT_NEAR(m.frequency, fn, 0.02) << "fn " << fn << " zeta " << zeta;
      worst = std::max(worst, std::abs(m.frequency - fn));
      worstQ = std::max(worstQ, std::abs(m.quadraticFrequency - fn));
      worstJ = std::max(worstJ, std::abs(m.jacobsenFrequency - fn));
      worstZ = std::max(worstZ, std::abs(m.dampingRatio - zeta) / zeta);
      worstZhp = std::max(worstZhp, std::abs(m.halfPowerDampingRatio - zeta) / zeta);
      EXPECT_NEAR(m.dampingRatio, zeta, 0.15 * zeta);
      EXPECT_GT(m.uncertainty, 0.0);
      EXPECT_LT(m.uncertainty, 0.02);
    }
  }
  std::cout << "SDOF, 5% noise: worst |f - fn| fit " << worst << " Hz, log-parabola " << worstQ << " Hz, Jacobsen "
            << worstJ << " Hz; worst damping error fit " << 100 * worstZ << "%, half-power " << 100 * worstZhp << "%\n";
}

TEST(ImpactAnalysis, TwoDofBothModesWithinTwoHundredthsOfAHertz) {
  Eigen::MatrixXd shapes(3, 2), phases(3, 2);
  shapes << 1.0, 0.5, 0.8, -0.7, 0.3, 0.9;
  phases << 0.0, 0.5, 0.4, 1.2, -0.3, 0.0;
  const std::vector<test::SynthMode> modes{{8.78, 0.02}, {27.35, 0.015}};
  const auto r = test::decayRecord(10000, fs, {0.4, 5.1}, modes, shapes, phases, 0.05, 7);
  ImpactOptions o;
  const ImpactSummary s = analyseImpacts({r}, o);
  ASSERT_EQ(s.modes.size(), 2u);
  for (int m = 0; m < 2; ++m) {
    std::cout << "2DOF mode " << m + 1 << ": " << s.modes[m].frequency << " +- " << s.modes[m].uncertainty
              << " Hz (true " << modes[m].fn << "), zeta " << s.modes[m].dampingRatio << " (true " << modes[m].zeta
              << "), half-power " << s.modes[m].halfPowerDampingRatio << "\n";
    EXPECT_NEAR(s.modes[m].frequency, modes[m].fn, 0.02);
    EXPECT_NEAR(s.modes[m].dampingRatio, modes[m].zeta, 0.2 * modes[m].zeta);
  }
}

TEST(ImpactAnalysis, HitsArePooledOverRecordsAndMismatchedRatesRejected) {
  const Eigen::MatrixXd shapes = Eigen::MatrixXd::Constant(1, 1, 1.0), phases = Eigen::MatrixXd::Zero(1, 1);
  const auto a = test::decayRecord(10000, fs, {0.5, 5.2}, {{8.78, 0.02}}, shapes, phases, 0.05, 11);
  const auto b = test::decayRecord(10000, fs, {1.0}, {{8.78, 0.02}}, shapes, phases, 0.05, 12);
  const ImpactSummary s = analyseImpacts({a, b}, {});
  EXPECT_EQ(s.hits.size(), 3u);
  EXPECT_EQ(s.modes.front().perHitFrequency.size(), 3u);
  EXPECT_NEAR(s.modes.front().frequency, 8.78, 0.02);
  auto c = b;
  c.sampleRate = 2000.0;
  EXPECT_THROW(analyseImpacts({a, c}, {}), InputError);
}

// One hit: the damping's standard uncertainty comes from the single-mode fit's covariance
// (the diagnosis compares it with the model's damping). Over noise realisations it must
// cover the scatter without hiding it. Measured: the RMS of (zeta - true) / SE is 0.23 (the
// covariance of a magnitude fit on zero-padded lines overstates the decay rate's
// scatter about fourfold: a conservative figure), against 1.4 for the frequency's.
TEST(ImpactAnalysis, OneHitDampingUncertaintyCoversItsScatter) {
  const double fn = 8.78, zeta = 0.005;
  double sum2 = 0.0;
  const int trials = 24;
  for (int t = 0; t < trials; ++t) {
    Eigen::MatrixXd shapes(2, 1), phases(2, 1);
    shapes << 1.0, 0.6;
    phases << 0.2, -1.0;
    const auto r = test::decayRecord(4000, fs, {0.5}, {{fn, zeta}}, shapes, phases, 0.05, 500 + t);
    const ImpactSummary s = analyseImpacts({r}, {});
    ASSERT_EQ(s.hits.size(), 1u);
    const ModeEstimate& m = s.modes.front();
    ASSERT_GT(m.dampingUncertainty, 0.0);
    EXPECT_LT(m.dampingUncertainty, 0.2 * zeta);
    const double z = (m.dampingRatio - zeta) / m.dampingUncertainty;
    sum2 += z * z;
  }
  const double rms = std::sqrt(sum2 / trials);
  std::cout << "one hit, 5% noise: (zeta - true) / SE has RMS " << rms << " over " << trials << " records\n";
  EXPECT_GT(rms, 0.1);
  EXPECT_LT(rms, 1.5);
}
