// JONSWAP (thesis eq. 2.10) and linear wave kinematics (eq. 2.9) against independent
// references: the zeroth moment Hs^2/16 by a plain trapezoid in w (not the library's
// substitution), the peak at 2 pi / Tp, the dispersion relation's residual and its
// deep- and shallow-water limits.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "core/hydro/jonswap.h"
#include "core/hydro/wave_kinematics.h"
#include "core/util/error.h"
#include "support/expect_close.h"

using namespace spud;
using namespace spud::hydro;

namespace {

// Trapezoid of S over (0, 60 wp] on 2e6 lines: the w^-5 tail beyond holds < 1e-8 of m0.
double m0ByTrapezoid(const Jonswap& s) {
  const double wp = s.omegaPeak(), wEnd = 60.0 * wp;
  const int n = 2000000;
  const double h = wEnd / n;
  double sum = 0.5 * s(wEnd);
  for (int i = 1; i < n; ++i) sum += s(i * h);
  return sum * h;
}

}  // namespace

TEST(Jonswap, ExactNormalisationIntegratesToHsSquaredOver16) {
  for (const SeaState& sea : {franklinSea(), elginSea(), SeaState{"pm", 5.0, 9.0, 1.0}}) {
    const Jonswap s(sea);
    const double ref = sea.Hs * sea.Hs / 16.0;
    EXPECT_TRUE(test::relClose(m0ByTrapezoid(s), ref, 1e-6)) << sea.name;
  }
}

TEST(Jonswap, GodaNormalisationIsWithinOnePercent) {
  // A = 1 - 0.287 ln(gamma) (DNV-RP-C205 3.5.5.4) is a fit; its error is measured here.
  for (const SeaState& sea : {franklinSea(), elginSea(), SeaState{"g3.3", 5.0, 9.0, 3.3}}) {
    const Jonswap s(sea, JonswapNormalisation::Goda);
    const double ratio = m0ByTrapezoid(s) / (sea.Hs * sea.Hs / 16.0);
    std::cout << "[jonswap] " << sea.name << " gamma " << sea.gamma << ": Goda m0 / (Hs^2/16) = " << ratio
              << ", exact A = " << Jonswap(sea).normalisation() << " vs Goda " << s.normalisation() << "\n";
    EXPECT_NEAR(ratio, 1.0, 0.01) << sea.name;
  }
  // Without peak enhancement both are the Pierson-Moskowitz spectrum.
  EXPECT_DOUBLE_EQ(Jonswap(SeaState{"pm", 5.0, 9.0, 1.0}, JonswapNormalisation::Goda).normalisation(), 1.0);
  EXPECT_NEAR(Jonswap(SeaState{"pm", 5.0, 9.0, 1.0}).normalisation(), 1.0, 1e-12);
}

TEST(Jonswap, PeaksAtTwoPiOverTp) {
  for (const SeaState& sea : {franklinSea(), elginSea()}) {
    const Jonswap s(sea);
    const double wp = 2 * std::numbers::pi / sea.Tp;
    double best = 0, wBest = 0;
    for (int i = 1; i <= 400000; ++i) {
      const double w = 3.0 * wp * i / 400000.0;
      if (s(w) > best) best = s(w), wBest = w;
    }
    EXPECT_NEAR(wBest, wp, 1e-4 * wp) << sea.name;
    EXPECT_LT(s(wp * (1 - 1e-3)), s(wp));
    EXPECT_LT(s(wp * (1 + 1e-3)), s(wp));
  }
}

TEST(Jonswap, RefusesBadSeaStatesNamingTheField) {
  SeaState bad = franklinSea();
  bad.Hs = -1;
  try {
    Jonswap s(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "sea.Hs");
  }
  bad = franklinSea();
  bad.gamma = 0.5;
  EXPECT_THROW(Jonswap{bad}, InputError);
  EXPECT_THROW(seaStateByName("biscay"), InputError);
}

TEST(WaveKinematics, DispersionResidualIsAtRoundingLevel) {
  const double g = 9.81;
  double worst = 0;
  for (double d : {0.5, 10.0, 92.0, 5000.0})
    for (int i = 1; i <= 400; ++i) {
      const double w = 0.01 * i;
      const double k = waveNumber(w, d, g);
      worst = std::max(worst, std::abs(g * k * std::tanh(k * d) - w * w) / (w * w));
    }
  std::cout << "[dispersion] worst relative residual " << worst << "\n";
  EXPECT_LT(worst, 1e-12);
}

TEST(WaveKinematics, DeepAndShallowWaterLimits) {
  const double g = 9.81;
  // Deep water (k d > 100): k = w^2 / g.
  EXPECT_TRUE(test::relClose(waveNumber(2.0, 5000.0, g), 4.0 / g, 1e-13));
  // Shallow water: k = w / sqrt(g d) (1 + (k d)^2 / 6 + ...); here k d ~ 1e-3.
  const double w = 0.01, d = 0.1, ks = w / std::sqrt(g * d);
  EXPECT_TRUE(test::relClose(waveNumber(w, d, g), ks * (1 + ks * ks * d * d / 6), 1e-10));
  EXPECT_TRUE(test::relClose(waveNumber(w, d, g), ks, 1e-6));
  // The Magellan site: the peak wave (Tp = 11.13 s) in 92 m is nearly deep (k d ~ 3).
  const double kp = waveNumber(2 * std::numbers::pi / 11.13, 92.0, g);
  EXPECT_GT(kp * 92.0, 2.5);
  EXPECT_THROW(waveNumber(0.0, 92.0), Error);
}

TEST(WaveKinematics, AttenuationEqualsCoshOverSinh) {
  for (double k : {0.001, 0.03, 0.3})
    for (double y : {0.0, 30.0, 92.0})
      EXPECT_TRUE(test::relClose(depthAttenuation(k, y, 92.0), std::cosh(k * y) / std::sinh(k * 92.0), 1e-12));
  EXPECT_DOUBLE_EQ(depthAttenuation(1.0, 5000.0, 5000.0), 1.0);  // no overflow at k d = 5000
}
