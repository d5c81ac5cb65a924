// Thesis Table 5.3 recomputed from its printed inputs (eq. 5.1), compared with the
// printed per-step K: 11 of 12 agree to the printed 0.01; support B's second step is
// printed as 587.62 but its inputs give 585.27, and the check flags it.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/static/spring_calibration.h"
#include "calibration/static/table_check.h"
#include "support/expect_close.h"

using namespace spud;
using namespace spud::cal;

namespace {
std::vector<SupportCalibration> table53(const SpringCalibrationOptions& o = {}) {
  return calibrateSprings(readSpringsCsv(test::resourcePath("static/thesis-table-5.3-springs.csv")), o, "springs.csv");
}
}  // namespace

TEST(Table53, PerStepStiffnessRecomputedFromInputs) {
  const auto c = table53();
  ASSERT_EQ(c.size(), 3u);
  // The recomputed values, to 0.01 N m/rad.
  const double expected[3][4] = {{545.36, 541.36, 551.35, 566.89},
                                 {577.22, 585.27, 580.04, 591.68},
                                 {564.27, 573.46, 541.35, 614.38}};
  for (int s = 0; s < 3; ++s)
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(c[s].steps[i].K, expected[s][i], 0.005) << c[s].name << " step " << i + 1;
}

TEST(Table53, ElevenPrintedStepsAgreeAndSupportBStepTwoIsFlagged) {
  const auto c = table53();
  const auto printed = readPrintedStepK(test::resourcePath("static/thesis-table-5.3-printed-K.csv"));
  const auto checks = checkPrintedStepK(c, printed, "thesis-table-5.3-printed-K.csv");
  ASSERT_EQ(checks.size(), 12u);
  int agree = 0;
  for (const auto& k : checks) {
    if (k.support == "B" && k.step == 2) {
      EXPECT_TRUE(k.contradicted);
      EXPECT_NEAR(k.computed, 585.27, 0.005);
      EXPECT_NE(k.message.find("prints K = 587.62"), std::string::npos) << k.message;
    } else {
      EXPECT_FALSE(k.contradicted) << k.support << k.step << ": " << k.printed << " vs " << k.computed;
      EXPECT_NEAR(k.printed, k.computed, 0.01);
      ++agree;
    }
  }
  EXPECT_EQ(agree, 11);
}

TEST(Table53, MeansAndLeastSquaresThroughOrigin) {
  const auto c = table53();
  const double mean[3] = {551.2, 583.6, 573.4}, ls[3] = {548.3, 582.7, 570.2};
  for (int s = 0; s < 3; ++s) {
    EXPECT_NEAR(c[s].meanK, mean[s], 0.05) << c[s].name;
    EXPECT_NEAR(c[s].fit.slope.value, ls[s], 0.05) << c[s].name;
    EXPECT_GT(c[s].fit.slope.stdError, 0.0);
    EXPECT_EQ(c[s].fit.residuals.size(), 4);
    EXPECT_TRUE(c[s].lackOfFit.available);
    EXPECT_EQ(c[s].lackOfFit.test, "curvature");
    EXPECT_GE(c[s].lackOfFit.p, 0.0);
    EXPECT_LE(c[s].lackOfFit.p, 1.0);
  }
  // Support C scatters most (541 .. 614): its standard error is the largest.
  EXPECT_GT(c[2].fit.slope.stdError, c[0].fit.slope.stdError);
  EXPECT_GT(c[2].fit.slope.stdError, c[1].fit.slope.stdError);
}

TEST(Table53, OffsetCubicAndRobustModelsRun) {
  SpringCalibrationOptions o;
  o.fit.offset = true;
  o.fit.loss = RobustLoss::Huber;
  for (const auto& s : table53(o)) {
    EXPECT_EQ(s.fit.parameters, 2);
    EXPECT_GT(s.fit.slope.value, 300.0);
  }
  o = {};
  o.fit.cubic = true;
  for (const auto& s : table53(o)) EXPECT_EQ(s.fit.dof, 2);
}
