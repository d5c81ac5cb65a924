// The F and t distributions behind the lack-of-fit p-values and confidence intervals,
// against closed forms and tabulated quantiles.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/stats/distributions.h"
#include "core/util/error.h"

using namespace spud::cal;

TEST(Distributions, IncompleteBetaMatchesClosedForms) {
  EXPECT_NEAR(incompleteBeta(1.0, 1.0, 0.3), 0.3, 1e-14);
  EXPECT_NEAR(incompleteBeta(2.5, 1.0, 0.4), std::pow(0.4, 2.5), 1e-14);
  EXPECT_NEAR(incompleteBeta(1.0, 3.0, 0.2), 1.0 - std::pow(0.8, 3.0), 1e-14);
  EXPECT_THROW(incompleteBeta(-1.0, 1.0, 0.5), spud::NumericalError);
}

TEST(Distributions, TQuantilesMatchTables) {
  EXPECT_NEAR(tQuantileTwoSided(0.05, 1), 12.7062047, 1e-6);
  EXPECT_NEAR(tQuantileTwoSided(0.05, 5), 2.5705818, 1e-6);
  EXPECT_NEAR(tQuantileTwoSided(0.05, 10), 2.2281389, 1e-6);
  EXPECT_NEAR(tQuantileTwoSided(0.05, 1e6), 1.959966, 1e-5);
}

TEST(Distributions, FWithOneNumeratorDofIsTSquared) {
  const double t = 2.2281389;
  EXPECT_NEAR(fSurvival(t * t, 1, 10), 0.05, 1e-7);
  EXPECT_NEAR(fSurvival(t * t, 1, 10), tTwoSidedP(t, 10), 1e-12);
  EXPECT_EQ(fSurvival(0.0, 2, 3), 1.0);
}
