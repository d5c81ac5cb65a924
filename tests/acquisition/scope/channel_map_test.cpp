// The session channel map: volts -> SI through the sensitivities, sign, delay, DC
// removal, missing-channel errors; and the Table 5.5 sensor library with range checks.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "acquisition/channel_map.h"
#include "acquisition/conditioning/sensor_library.h"
#include "acquisition/scope/scope_import.h"
#include "core/util/error.h"
#include "support/expect_close.h"

using namespace spud;

namespace {
ChannelSpec spec(const std::string& ch, const std::string& q, double s, const std::string& unit, double sign = 1,
                 double delay = 0) {
  ChannelSpec c;
  c.channel = ch;
  c.quantity = q;
  c.sensitivity = s;
  c.unit = unit;
  c.sign = sign;
  c.delay = delay;
  return c;
}
// Keysight-style file with channels 1, 2, 4 (as in the real export #10).
const char* kFile =
    "x-axis,1,2,4\nsecond,Volt,Volt,Volt\n"
    "-2.0E-03,+1.124E+00,+524.8E-03,+1.3429E+00\n"
    "-1.0E-03,+1.124E+00,+524.8E-03,+1.3429E+00\n"
    "+0.0E+00,+2.248E+00,+1.0496E+00,+0.0E+00\n"
    "+1.0E-03,+3.372E+00,-524.8E-03,-1.3429E+00\n";
}  // namespace

TEST(ChannelMap, VoltsBecomeSiThroughTheSensitivities) {
  const auto rec = acq::importScopeCsvText(kFile, "hit01.csv");
  const std::vector<ChannelSpec> chans = {spec("CH1", "force", 11.24, "mV/N"),
                                          spec("CH2", "acceleration_x", 524.8, "mV/g", -1),
                                          spec("CH4", "angular_velocity", 1342.9, "mV/(rad/s)")};
  const auto s = acq::applyChannelMap(rec, chans);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].unit, "N");
  EXPECT_TRUE(test::relClose(s[0].values[0], 100.0, 1e-12));
  EXPECT_TRUE(test::relClose(s[0].values[3], 300.0, 1e-12));
  EXPECT_EQ(s[1].unit, "m/s^2");
  EXPECT_TRUE(test::relClose(s[1].values[0], -9.80665, 1e-12));  // sign -1, 1 g
  EXPECT_TRUE(test::relClose(s[1].values[2], -2 * 9.80665, 1e-12));
  EXPECT_EQ(s[2].unit, "rad/s");
  EXPECT_TRUE(test::relClose(s[2].values[3], -1.0, 1e-12));
  EXPECT_DOUBLE_EQ(s[0].sampleInterval, 1e-3);
}

TEST(ChannelMap, DcRemovalWholeRecordOrPreTrigger) {
  const auto rec = acq::importScopeCsvText(kFile, "hit01.csv");
  acq::ConditioningOptions o;
  o.dc = acq::DcRemoval::PreTrigger;  // samples before t = 0: the first two
  const auto s = acq::applyChannelMap(rec, {spec("CH1", "force", 11.24, "mV/N")}, o);
  EXPECT_TRUE(test::relClose(s[0].dcOffset, 100.0, 1e-12));
  EXPECT_NEAR(s[0].values[0], 0.0, 1e-12);
  EXPECT_TRUE(test::relClose(s[0].values[3], 200.0, 1e-12));
  o.dc = acq::DcRemoval::WholeRecord;
  const auto w = acq::applyChannelMap(rec, {spec("CH1", "force", 11.24, "mV/N")}, o);
  EXPECT_TRUE(test::relClose(w[0].dcOffset, 175.0, 1e-12));
  o.preTriggerEnd = -5.0;
  o.dc = acq::DcRemoval::PreTrigger;
  EXPECT_THROW(acq::applyChannelMap(rec, {spec("CH1", "force", 11.24, "mV/N")}, o), InputError);
}

TEST(ChannelMap, KnownDelayShiftsTheChannelBack) {
  const auto rec = acq::importScopeCsvText(kFile, "hit01.csv");
  // CH1 lags by half a sample: y(t) = x(t + 0.5 ms).
  const auto s = acq::applyChannelMap(rec, {spec("CH1", "force", 11.24, "mV/N", 1, 0.5e-3)});
  EXPECT_TRUE(test::relClose(s[0].values[1], 150.0, 1e-12));
  EXPECT_TRUE(test::relClose(s[0].values[2], 250.0, 1e-12));
  EXPECT_TRUE(test::relClose(s[0].values[3], 300.0, 1e-12));  // end holds
}

TEST(ChannelMap, ChannelTheFileLacksNamesTheSessionFieldAndTheFile) {
  const auto rec = acq::importScopeCsvText(kFile, "hit01.csv");
  try {
    acq::applyChannelMap(rec, {spec("CH1", "force", 11.24, "mV/N"), spec("CH3", "acceleration_y", 529.3, "mV/g")});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "session.json channels[1]: channel CH3 is not in hit01.csv (it has CH1, CH2, CH4)");
  }
  EXPECT_THROW(acq::applyChannelMap(rec, {spec("CH1", "force", 11.24, "furlongs")}), InputError);
  const auto raw = acq::importScopeCsv(test::sharedPath("realdata/scope-csv/gwinstek-GDS-rawadc-1.csv"));
  EXPECT_THROW(acq::applyChannelMap(raw, {spec("CH1", "force", 11.24, "mV/N")}), InputError);
}

TEST(SensorLibrary, Table55LoadsAndChecksRangeAndBand) {
  const auto lib = acq::loadSensorLibrary(test::resourcePath("sensors/table-5-5.json"));
  ASSERT_GE(lib.size(), 8u);
  EXPECT_EQ(lib[0].model, "Dytran 3293A");
  EXPECT_DOUBLE_EQ(*lib[0].sensitivity, 524.8);
  EXPECT_DOUBLE_EQ(*lib[1].sensitivity, 529.3);
  EXPECT_DOUBLE_EQ(*lib[2].sensitivity, 1342.9);
  EXPECT_DOUBLE_EQ(*lib[3].sensitivity, 494.0);
  EXPECT_DOUBLE_EQ(*lib[4].sensitivity, 505.5);
  EXPECT_DOUBLE_EQ(*lib[0].rangeSi, 7 * 9.80665);
  EXPECT_DOUBLE_EQ(*lib[2].bandHighHz, 500.0);
  // Gyro: 1.2 rad/s exceeds 1.117 rad/s; a 0.2 Hz drift tone is below its 1 Hz band.
  const double fs = 1000;
  std::vector<double> x(4000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 1.2 * std::sin(2 * std::numbers::pi * 0.25 * i / fs);
  const auto w = acq::checkAgainstSensor(x, fs, lib[2], "CH4");
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("exceeds the SD-740 range"), std::string::npos);
  EXPECT_NE(w[1].find("outside the SD-740 band 1-500 Hz"), std::string::npos);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 0.5 * std::sin(2 * std::numbers::pi * 50 * i / fs);
  EXPECT_TRUE(acq::checkAgainstSensor(x, fs, lib[2], "CH4").empty());
}
