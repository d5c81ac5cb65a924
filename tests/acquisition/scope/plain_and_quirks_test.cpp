// Plain CSV and the quirks real files have, each pinned by a small file in
// tests/data/scope/ (one quirk per file) or an inline text.
#include <gtest/gtest.h>

#include <cmath>

#include "acquisition/scope/scope_import.h"
#include "support/expect_close.h"

using namespace spud;

namespace {
std::string data(const std::string& f) { return test::testDataPath("scope/" + f); }
bool hasWarning(const acq::ScopeRecord& r, const std::string& text, std::size_t line = 0) {
  for (const auto& w : r.warnings)
    if (w.message.find(text) != std::string::npos && (line == 0 || w.line == line)) return true;
  return false;
}
}  // namespace

TEST(PlainCsv, BomCrlfSemicolonDecimalCommaAndTitleUnits) {
  const auto r = acq::importScopeCsv(data("bom-crlf-semicolon-decimalcomma.csv"));
  EXPECT_EQ(r.format, acq::ScopeFormat::Plain);
  ASSERT_EQ(r.channels.size(), 2u);
  EXPECT_EQ(r.channels[0].name, "CH1");
  EXPECT_EQ(r.channels[0].fileUnit, "mV");
  EXPECT_DOUBLE_EQ(r.channels[0].values[0], 1.5e-3);
  EXPECT_DOUBLE_EQ(r.channels[1].values[0], -0.225);
  EXPECT_DOUBLE_EQ(r.channels[1].values[2], 1.0);
  EXPECT_DOUBLE_EQ(r.sampleInterval, 1e-3);
}

TEST(PlainCsv, TabDelimitedNanAndMinusInfinity) {
  const auto r = acq::importScopeCsv(data("tab-nan-inf.csv"));
  ASSERT_EQ(r.samples(), 4u);
  EXPECT_EQ(r.channels[0].name, "force");
  EXPECT_TRUE(std::isnan(r.channels[0].values[2]));
  EXPECT_EQ(r.channels[0].invalidSamples, 1u);
  EXPECT_TRUE(std::isinf(r.channels[1].values[1]));
  EXPECT_EQ(r.channels[1].clippedSamples, 1u);
  EXPECT_TRUE(hasWarning(r, "clipped", 3));
}

TEST(PlainCsv, VendorOverflowMarkersAreClippedSamples) {
  const auto r = acq::importScopeCsv(data("keysight-overflow-markers.csv"));
  EXPECT_EQ(r.channels[0].clippedSamples, 0u);
  EXPECT_EQ(r.channels[1].clippedSamples, 2u);
  EXPECT_EQ(r.channels[1].values[0], HUGE_VAL);
  EXPECT_EQ(r.channels[1].values[1], -HUGE_VAL);
}

TEST(PlainCsv, RailsGivenByTheUserFlagClipping) {
  acq::ImportOptions o;
  o.railHigh = 3.0;
  o.railLow = -3.0;
  const auto r = acq::importScopeCsv(data("keysight-overflow-markers.csv"), o);
  EXPECT_EQ(r.channels[0].clippedSamples, 2u);  // 3.0 and 4.0 at/above the rail
}

TEST(PlainCsv, NonUniformTimeIsFlaggedWithItsLargestDeviationAndResampledOnlyIfAsked) {
  const auto r = acq::importScopeCsv(data("plain-nonuniform.csv"));
  EXPECT_FALSE(r.uniformTime);
  EXPECT_NEAR(r.maxTimeDeviation, 0.5e-3, 1e-15);
  EXPECT_EQ(r.maxTimeDeviationLine, 5u);
  EXPECT_EQ(r.time.size(), 6u);  // kept as read
  EXPECT_TRUE(hasWarning(r, "not uniform", 5));
  acq::ImportOptions o;
  o.resampleNonUniform = true;
  const auto s = acq::importScopeCsv(data("plain-nonuniform.csv"), o);
  EXPECT_TRUE(s.resampled);
  EXPECT_TRUE(s.time.empty());
  ASSERT_EQ(s.samples(), 6u);
  EXPECT_NEAR(s.channels[0].values[3], 2.0 + 1.0 / 1.5, 1e-12);
  EXPECT_NEAR(s.channels[0].values[5], 5.0, 1e-12);
}

TEST(PlainCsv, TrailingDelimitersAndABlankLineInsideData) {
  const auto r = acq::importScopeCsv(data("plain-trailing-delim-blank-line.csv"));
  ASSERT_EQ(r.channels.size(), 2u);
  EXPECT_EQ(r.samples(), 3u);
  EXPECT_DOUBLE_EQ(r.channels[1].values[2], 6.0);
  EXPECT_TRUE(hasWarning(r, "blank line", 4));
}

TEST(PlainCsv, UnitsRowAndTimeInMicroseconds) {
  const auto r = acq::importScopeCsvText("t,CH1,CH2\nus,mV,uV\n0,1,1\n2,2,2\n4,3,3\n", "u.csv");
  EXPECT_DOUBLE_EQ(r.sampleInterval, 2e-6);
  EXPECT_DOUBLE_EQ(r.channels[0].values[2], 3e-3);
  EXPECT_DOUBLE_EQ(r.channels[1].values[2], 3e-6);
}

TEST(PlainCsv, ProbeCorrectionRescalesByActualOverSetting) {
  acq::ImportOptions o;
  o.actualProbeAttenuation["CH2"] = 10.0;
  const auto r = acq::importScopeCsv(test::sharedPath("realdata/scope-csv/tektronix-TBS1022-3.csv"), o);
  const auto base = acq::importScopeCsv(test::sharedPath("realdata/scope-csv/tektronix-TBS1022-3.csv"));
  EXPECT_DOUBLE_EQ(r.channels[0].values[5], base.channels[0].values[5]);  // already 10x: unchanged
  o.actualProbeAttenuation["CH2"] = 1.0;
  const auto s = acq::importScopeCsv(test::sharedPath("realdata/scope-csv/tektronix-TBS1022-3.csv"), o);
  EXPECT_DOUBLE_EQ(s.channels[0].values[5], base.channels[0].values[5] / 10.0);
}
