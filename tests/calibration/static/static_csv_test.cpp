// The static-test readers: SI conversion, and errors that name file, line and column.
#include <gtest/gtest.h>

#include "calibration/static/legs_csv.h"
#include "calibration/static/spring_calibration.h"
#include "calibration/static/springs_csv.h"
#include "core/util/error.h"
#include "support/expect_close.h"

using namespace spud;
using namespace spud::cal;

namespace {

std::string errorOf(const std::string& text) {
  try {
    const auto tests = readSpringsCsv(CsvTable::parse(text, "springs.csv"));
    SpringCalibrationOptions o;
    o.fit.offset = true;
    calibrateSprings(tests, o, "springs.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(SpringsCsv, ReadsSupportsInFileOrderInSiUnits) {
  const auto t = readSpringsCsv(test::resourcePath("static/thesis-table-5.3-springs.csv"));
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].name, "A");
  EXPECT_EQ(t[2].name, "C");
  ASSERT_EQ(t[1].steps.size(), 4u);
  EXPECT_DOUBLE_EQ(t[1].steps[1].force, 996.0);
  EXPECT_DOUBLE_EQ(t[1].steps[1].d1, 7.234e-3);
  EXPECT_EQ(t[1].lines[1], 8);  // comment + header + 5 rows above
  EXPECT_DOUBLE_EQ(t[1].rounding[1].force, 0.05);   // "0.9960" kN -> 0.00005 kN
  EXPECT_NEAR(t[1].rounding[1].d1, 0.5e-6, 1e-18);  // "7.234" mm
}

TEST(SpringsCsv, MissingColumnNamesTheHeaderLine) {
  EXPECT_EQ(errorOf("support,force_kN,d1_mm\nA,1,2\n"),
            "springs.csv line 1: missing column 'd2_mm' (the header is: support,force_kN,d1_mm)");
}

TEST(SpringsCsv, NonNumericCellNamesLineAndColumn) {
  EXPECT_EQ(errorOf("support,force_kN,d1_mm,d2_mm\nA,1,2,3\nA,1,2,3\nA,1.2,abc,3\n"),
            "springs.csv line 4 column 3 (d1_mm): 'abc' is not a number");
  EXPECT_EQ(errorOf("support,force_kN,d1_mm,d2_mm\nA,1,2\n"), "springs.csv line 2 column 4 (d2_mm): the line has only 3 cells");
  EXPECT_EQ(errorOf("support,force_kN,d1_mm,d2_mm\nA,,2,3\n"), "springs.csv line 2 column 2 (force_kN): the cell is empty");
}

TEST(SpringsCsv, NegativeForceIsRejected) {
  EXPECT_EQ(errorOf("support,force_kN,d1_mm,d2_mm\n# comment\nA,-1.0,2,3\n"),
            "springs.csv line 3 column 2 (force_kN): the force must be positive, got -1.0 kN");
}

TEST(SpringsCsv, FewerPointsThanParametersNamesTheSupport) {
  // Through the origin + offset = 2 parameters; support B has 2 steps.
  EXPECT_EQ(errorOf("support,force_kN,d1_mm,d2_mm\nA,1,2,3\nA,2,4,6\nA,3,6,9\nB,1,2,3\nB,2,4,6\n"),
            "springs.csv support B: 2 points cannot fit 2 parameters with a standard error: need at least 3");
}

TEST(LegsCsv, ReadsRowsAndRejectsBadMass) {
  const auto s = readLegsCsv(CsvTable::parse("test,mass_kg,d1_mm,d2_mm\n1,5,0.969,1.017\n2,5,1.046,1.102\n", "legs.csv"));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].displacement(), 0.993e-3, 1e-15);
  EXPECT_EQ(s[1].test, "2");
  try {
    readLegsCsv(CsvTable::parse("test,mass_kg,d1_mm,d2_mm\n1,0,0.969,1.017\n", "legs.csv"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "legs.csv line 2 column 2 (mass_kg)");
  }
  EXPECT_THROW(readLegsCsv(CsvTable::parse("test,mass,d1_mm,d2_mm\n", "legs.csv")), InputError);
}
