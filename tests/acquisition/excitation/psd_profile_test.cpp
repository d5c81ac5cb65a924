// PSD profile parsing, log-log interpolation and its exact integral.
#include <gtest/gtest.h>

#include <fstream>

#include "acquisition/excitation/psd_profile.h"
#include "test_helpers.h"

using namespace spud::acq;
using spud::acq::test::refuses;
using spud::acq::test::TempDir;

TEST(PsdProfile, InterpolatesStraightLinesOnLogLogAxes) {
  const PsdProfile p = PsdProfile::parse("10:0.001, 100:0.1,1000:0.1", PsdUnit::NewtonSquaredPerHz);
  ASSERT_EQ(p.points().size(), 3u);
  EXPECT_NEAR(p.level(10.0), 0.001, 1e-15);
  EXPECT_NEAR(p.level(std::sqrt(1000.0)), 0.01, 1e-12);  // +20 dB/decade: geometric midpoint
  EXPECT_NEAR(p.level(500.0), 0.1, 1e-15);
  EXPECT_EQ(p.level(5.0), 0.0);
  EXPECT_EQ(p.level(1001.0), 0.0);
  // Flat segment integral: 0.1 x 900 Hz; rising segment: 0.1*100/3 - 0.001*10/3 (L ~ f^2).
  EXPECT_NEAR(p.rms(100.0, 1000.0), std::sqrt(90.0), 1e-9);
  EXPECT_NEAR(p.rms(0.0, 100.0), std::sqrt((0.1 * 100.0 - 0.001 * 10.0) / 3.0), 1e-9);
}

TEST(PsdProfile, ReadsACsvFileWithAHeader) {
  TempDir dir("profile");
  const auto path = dir.path / "profile.csv";
  std::ofstream(path) << "frequency_hz,N^2/Hz\n# plateau\n20,0.01\n200;0.01\n800\t0.0001\n";
  const PsdProfile p = PsdProfile::parse(path.string(), PsdUnit::NewtonSquaredPerHz);
  ASSERT_EQ(p.points().size(), 3u);
  EXPECT_EQ(p.highHz(), 800.0);
  std::ofstream(path) << "frequency_hz,N^2/Hz\n20,0.01\n200,x\n";
  EXPECT_TRUE(refuses([&] { PsdProfile::parse(path.string(), PsdUnit::NewtonSquaredPerHz); },
                      path.string() + " line 3", "two numbers"));
}

TEST(PsdProfile, RefusesWhatLogLogCannotInterpolate) {
  const auto u = PsdUnit::GSquaredPerHz;
  EXPECT_TRUE(refuses([&] { PsdProfile::parse("10:0.1", u); }, "profile", "at least 2 breakpoints"));
  EXPECT_TRUE(refuses([&] { PsdProfile::parse("10:0.1,5:0.1", u); }, "profile breakpoint 2", "increase strictly"));
  EXPECT_TRUE(refuses([&] { PsdProfile::parse("0:0.1,5:0.1", u); }, "profile breakpoint 1", "must be > 0 Hz"));
  EXPECT_TRUE(refuses([&] { PsdProfile::parse("10:0,50:0.1", u); }, "profile breakpoint 1", "level must be > 0"));
  EXPECT_TRUE(refuses([&] { PsdProfile::parse("10-0.1", u); }, "profile breakpoint 1", "frequency_hz:level"));
  EXPECT_TRUE(refuses([&] { parsePsdUnit("N/Hz", "profile_unit"); }, "profile_unit", "N^2/Hz or g^2/Hz"));
  EXPECT_EQ(parsePsdUnit("g^2/Hz", "u"), PsdUnit::GSquaredPerHz);
}
