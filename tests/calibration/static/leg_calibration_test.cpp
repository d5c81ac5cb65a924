// The leg sway test (thesis Table 5.4 means): every estimate with its standard error,
// the curvature evidence, the choice rule, and the flag that the thesis's 49.05 kN/m
// is not reproduced by ordinary least squares.
#include <gtest/gtest.h>

#include <iostream>

#include "calibration/static/leg_calibration.h"
#include "core/util/error.h"
#include "support/expect_close.h"

using namespace spud;
using namespace spud::cal;

namespace {
LegCalibration table54(LegCalibrationOptions o = {}) {
  return calibrateLegs(readLegsCsv(test::resourcePath("static/thesis-table-5.4-legs-means.csv")), o, "legs.csv");
}
bool hasWarning(const LegCalibration& c, const std::string& text) {
  for (const auto& w : c.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST(Table54, OrdinaryAndRobustEstimatesWithStandardErrors) {
  const LegCalibration c = table54();
  ASSERT_EQ(c.estimates.size(), 3u);
  const auto& o = c.estimate("origin").fit;
  const auto& f = c.estimate("offset").fit;
  const auto& r = c.estimate("robust").fit;
  std::cout << "legs: origin " << o.slope.value << " +- " << o.slope.stdError << " N/m, offset " << f.slope.value
            << " +- " << f.slope.stdError << " (b = " << f.offset.value << " +- " << f.offset.stdError << " N), robust "
            << r.slope.value << " +- " << r.slope.stdError << "\n";
  EXPECT_NEAR(o.slope.value, 50.9e3, 0.1e3);
  EXPECT_NEAR(f.slope.value, 53.6e3, 0.1e3);
  EXPECT_GT(o.slope.stdError, 0.0);
  EXPECT_GT(f.slope.stdError, 0.0);
  EXPECT_GT(r.slope.stdError, 0.0);
  EXPECT_FALSE(c.repeatsAvailable);
}

TEST(Table54, IncrementalStiffnessRisesAndCurvatureIsReported) {
  const LegCalibration c = table54();
  ASSERT_EQ(c.incremental.size(), 7u);
  EXPECT_NEAR(c.incremental.front().stiffness, 47.1e3, 0.1e3);
  EXPECT_NEAR(c.incremental.back().stiffness, 70.2e3, 0.1e3);
  const auto& lof = c.estimate("origin").lackOfFit;
  std::cout << "legs lack of fit (origin): " << lof.verdict << "\n"
            << "legs lack of fit (offset): " << c.estimate("offset").lackOfFit.verdict << "\n"
            << "chosen: " << c.chosen << " because " << c.reason << "\n";
  EXPECT_EQ(lof.test, "curvature");
  EXPECT_TRUE(lof.significant);
  EXPECT_LT(lof.curvature, 0.0);  // stiffening: d = a F + c F^2 with c < 0
  EXPECT_TRUE(hasWarning(c, "not linear"));
  EXPECT_TRUE(hasWarning(c, "only mean rows"));
  EXPECT_FALSE(c.chosen.empty());
  EXPECT_FALSE(c.reason.empty());
}

TEST(Table54, ThesisFigureIsFlaggedAsNotReproduced) {
  LegCalibrationOptions o;
  o.referenceStiffness = 49.05e3;
  o.referenceLabel = "thesis";
  const LegCalibration c = table54(o);
  EXPECT_TRUE(hasWarning(c, "thesis stiffness 49.05 kN/m is not reproduced by ordinary least squares"));
  // The reference never changes the estimates or the choice.
  const LegCalibration plain = table54();
  EXPECT_EQ(c.chosen, plain.chosen);
  EXPECT_EQ(c.estimate("origin").fit.slope.value, plain.estimate("origin").fit.slope.value);
}

TEST(LegCalibration, RawRepeatsUsePureErrorAndMeansCannotBeMixedIn) {
  const std::string raw =
      "test,mass_kg,d1_mm,d2_mm\n1,5,0.969,1.017\n2,5,1.046,1.102\n1,10,2.00,2.05\n2,10,2.10,2.15\n"
      "1,15,3.05,3.10\n2,15,3.13,3.18\n";
  const LegCalibration c = calibrateLegs(readLegsCsv(CsvTable::parse(raw, "legs.csv")), {}, "legs.csv");
  EXPECT_TRUE(c.repeatsAvailable);
  EXPECT_EQ(c.estimate("origin").lackOfFit.test, "pure-error");
  EXPECT_EQ(c.levels.size(), 3u);
  EXPECT_NEAR(c.levels[0].displacement, 1.0335e-3, 1e-12);
  try {
    calibrateLegs(readLegsCsv(CsvTable::parse(raw + "mean,20,4.0,4.0\n", "legs.csv")), {}, "legs.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "legs.csv line 8");
  }
  EXPECT_THROW(calibrateLegs(readLegsCsv(CsvTable::parse("test,mass_kg,d1_mm,d2_mm\n1,5,1,1\n", "legs.csv")), {},
                             "legs.csv"),
               InputError);  // one point, two-parameter offset fit
}
