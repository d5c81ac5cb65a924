// Every safety refusal of the excitation generator: the field it names and the limit
// its message states. The checks run before any sample is generated, except those that
// need the generated signal (crest factor of periodic signals and sweeps).
#include <gtest/gtest.h>

#include "acquisition/excitation/excitation_generator.h"
#include "acquisition/excitation/excitation_options.h"
#include "test_helpers.h"

using namespace spud::acq;
using spud::acq::test::refuses;

namespace {

ExcitationOptions base() {
  ExcitationOptions o;
  o.band = Band{0.0, 1000.0};
  o.sampleRateHz = 2000.0;
  o.samples = 2048;
  return o;
}

auto generating(const ExcitationOptions& o) {
  return [o] { generateExcitation(o, 1); };
}

}  // namespace

TEST(ExcitationOptions, DefaultsAreValidAndMatchTheLab) {
  const ExcitationOptions o;
  EXPECT_NO_THROW(validate(o));
  EXPECT_EQ(o.sampleRateHz, 2000.0);
  EXPECT_EQ(o.crestLimit, 3.0);
  EXPECT_EQ(o.rampSeconds, 0.05);
  EXPECT_EQ(tailSamples(o), 2 * o.samples);  // the study's twice-the-forcing tail
  EXPECT_NEAR(20.0 * std::log10(kPeakCeilingFs), -1.0, 1e-12);
}

TEST(ExcitationRefusals, BandAboveNyquist) {
  auto o = base();
  o.band = Band{0.0, 1500.0};
  EXPECT_TRUE(refuses([&] { validate(o); }, "band", "above the Nyquist frequency 1000 Hz"));
}

TEST(ExcitationRefusals, BandOfZeroWidthOrNegative) {
  auto o = base();
  o.band = Band{300.0, 300.0};
  EXPECT_TRUE(refuses([&] { validate(o); }, "band", "zero width"));
  o.band = Band{400.0, 300.0};
  EXPECT_TRUE(refuses([&] { validate(o); }, "band", "zero width"));
  o.band = Band{-10.0, 300.0};
  EXPECT_TRUE(refuses([&] { validate(o); }, "band", ">= 0 Hz"));
}

TEST(ExcitationRefusals, DurationBelowOnePeriodOfTheLowBandEdge) {
  auto o = base();
  o.band = Band{10.0, 500.0};  // one period = 100 ms = 200 samples
  o.samples = 150;
  EXPECT_TRUE(refuses([&] { validate(o); }, "samples", "less than one period (100 ms)"));
  o.samples = 200;
  o.rampSeconds = 0.01;
  EXPECT_NO_THROW(validate(o));
  // Burst: the on-time is what must hold the period.
  o.type = SignalType::BurstRandom;
  o.samples = 300;
  o.burstOnFraction = 0.5;
  EXPECT_TRUE(refuses([&] { validate(o); }, "on_fraction", "less than one period"));
}

TEST(ExcitationRefusals, BandHoldingNoFrequencyLine) {
  auto o = base();
  o.band = Band{200.3, 200.5};  // lines every 0.977 Hz: 200.195 and 201.172
  EXPECT_TRUE(refuses([&] { validate(o); }, "samples", "holds no frequency line"));
}

TEST(ExcitationRefusals, PeakThatWouldClip) {
  auto o = base();
  o.peakFs = 0.95;
  EXPECT_TRUE(refuses([&] { validate(o); }, "peak", "would clip: the limit is -1 dBFS"));
  o.peakFs = kPeakCeilingFs;
  EXPECT_NO_THROW(validate(o));
  o.peakFs = 0.0;
  EXPECT_TRUE(refuses([&] { validate(o); }, "peak", "must be > 0"));
}

TEST(ExcitationRefusals, RmsTheCrestLimitCannotKeepBelowTheCeiling) {
  auto o = base();
  o.rmsFs = 0.35;  // 3 x 0.35 = 1.05 FS
  EXPECT_TRUE(refuses([&] { validate(o); }, "rms", "lower the RMS to at most 0.2971 FS or the crest limit to at most 2.546"));
  o.rmsFs = 0.7;  // no crest limit >= 1.5 helps
  EXPECT_TRUE(refuses([&] { validate(o); }, "rms", "at most 0.2971 FS"));
  o.rmsFs = 0.35;
  o.crestLimit = 2.5;  // 2.5 x 0.35 = 0.875 FS < 0.891
  EXPECT_NO_THROW(validate(o));
  o.rmsFs = 0.2;
  o.peakFs = 0.5;
  EXPECT_TRUE(refuses([&] { validate(o); }, "rms", "not both"));
}

TEST(ExcitationRefusals, SweepRmsCheckedOnItsActualCrestFactor) {
  auto o = base();
  o.type = SignalType::SweptSine;
  o.band = Band{10.0, 500.0};
  o.rmsFs = 0.55;  // a sweep's crest ~1.45: peaks ~0.8 FS, allowed although 3 x 0.55 > 0.891
  const Excitation ok = generateExcitation(o, 1);
  EXPECT_LE(ok.stats.peak, kPeakCeilingFs);
  o.rmsFs = 0.7;  // peaks ~1.0 FS
  EXPECT_TRUE(refuses(generating(o), "rms", "above the -1 dBFS ceiling"));
}

TEST(ExcitationRefusals, CrestLimitOutOfRange) {
  auto o = base();
  o.crestLimit = 1.2;
  EXPECT_TRUE(refuses([&] { validate(o); }, "crest_limit", "between 1.5 and 10"));
  o.crestLimit = 12.0;
  EXPECT_TRUE(refuses([&] { validate(o); }, "crest_limit", "between 1.5 and 10"));
}

TEST(ExcitationRefusals, CrestLimitAPeriodicSignalCannotMeet) {
  // Two equal tones have a crest factor of 2 whatever their phases.
  auto o = base();
  o.type = SignalType::Multisine;
  o.samples = 2000;  // 1 Hz lines
  o.band = Band{199.5, 201.5};
  o.crestLimit = 1.6;
  EXPECT_TRUE(refuses(generating(o), "crest_limit", "cannot be met by this periodic signal"));
}

TEST(ExcitationRefusals, CrestLimitRandomNoiseCouldOnlyMeetByDistortingTheSpectrum) {
  auto o = base();
  o.samples = 2000;
  o.band = Band{199.5, 201.5};
  o.crestLimit = 1.6;
  EXPECT_TRUE(refuses(generating(o), "crest_limit", "without distorting the spectrum"));
}

TEST(ExcitationRefusals, SweepWhoseFadesRaiseTheCrestFactorAboveTheLimit) {
  auto o = base();
  o.type = SignalType::SweptSine;
  o.band = Band{20.0, 500.0};
  o.samples = 200;  // the 50 ms fades cover the whole 100 ms sweep: crest ~2.3
  o.crestLimit = 2.0;
  EXPECT_TRUE(refuses(generating(o), "crest_limit", "swept sine"));
}

TEST(ExcitationRefusals, LogSweepFromZeroHz) {
  auto o = base();
  o.type = SignalType::SweptSine;
  o.sweepLaw = SweepLaw::Logarithmic;
  o.band = Band{0.0, 500.0};
  EXPECT_TRUE(refuses([&] { validate(o); }, "band", "logarithmic sweep cannot start at 0 Hz"));
}

TEST(ExcitationRefusals, RampsThatGiveAStepOrDoNotFit) {
  auto o = base();
  o.rampSeconds = 0.0;
  EXPECT_TRUE(refuses([&] { validate(o); }, "ramp", "never sees a step"));
  o.rampSeconds = 0.6;  // 2 x 0.6 s > 1.024 s
  EXPECT_TRUE(refuses([&] { validate(o); }, "ramp", "longer than the driven part"));
  // A multisine's fades sit outside its periods, so they need not fit inside one.
  o.type = SignalType::Multisine;
  EXPECT_NO_THROW(validate(o));
}

TEST(ExcitationRefusals, SampleRate) {
  auto o = base();
  o.sampleRateHz = 2000.5;
  EXPECT_TRUE(refuses([&] { validate(o); }, "rate", "whole number"));
  o.sampleRateHz = 500.0;
  EXPECT_TRUE(refuses([&] { validate(o); }, "rate", "between 1000 and 192000"));
}

TEST(ExcitationRefusals, CountsLengthsAndScalings) {
  auto o = base();
  o.count = 0;
  EXPECT_TRUE(refuses([&] { validate(o); }, "count", "between 1 and 999"));
  o = base();
  o.count = 999;
  o.samples = 40000;  // 999 x 120000 samples
  EXPECT_TRUE(refuses([&] { validate(o); }, "count", "samples one set may hold"));
  o = base();
  o.tailSamples = -1;
  EXPECT_TRUE(refuses([&] { validate(o); }, "tail", ">= 0"));
  o = base();
  o.samples = 8;
  EXPECT_TRUE(refuses([&] { validate(o); }, "samples", "minimum 16"));
  o = base();
  o.samples = 10'000'000;  // plus the default 2x tail
  EXPECT_TRUE(refuses([&] { validate(o); }, "samples", "more than the 20000000 allowed"));
  o = base();
  o.voltsPerFs = -1.0;
  EXPECT_TRUE(refuses([&] { validate(o); }, "volts_per_fs", "must be > 0"));
  o = base();
  o.newtonsPerVolt = 0.0;
  EXPECT_TRUE(refuses([&] { validate(o); }, "newtons_per_volt", "must be > 0"));
}

TEST(ExcitationRefusals, BurstOnFraction) {
  auto o = base();
  o.type = SignalType::BurstRandom;
  o.burstOnFraction = 0.0;
  EXPECT_TRUE(refuses([&] { validate(o); }, "on_fraction", "(0, 1]"));
  o.burstOnFraction = 1.5;
  EXPECT_TRUE(refuses([&] { validate(o); }, "on_fraction", "(0, 1]"));
}

TEST(ExcitationRefusals, ProfileMissingOrTooStrongForTheScaling) {
  auto o = base();
  o.type = SignalType::Profile;
  o.band.reset();
  EXPECT_TRUE(refuses([&] { validate(o); }, "profile", "needs PSD breakpoints"));
  // 1 N^2/Hz over 10-900 Hz is 29.8 N RMS; at 10 N/V and 1 V/FS that is 2.98 FS RMS.
  o.profile = PsdProfile({{10.0, 1.0}, {900.0, 1.0}}, PsdUnit::NewtonSquaredPerHz);
  o.newtonsPerVolt = 10.0;
  o.voltsPerFs = 1.0;
  EXPECT_TRUE(refuses(generating(o), "profile", "above the -1 dBFS ceiling"));
  o.voltsPerFs = 100.0;  // 0.0298 FS RMS
  EXPECT_NEAR(generateExcitation(o, 1).stats.rms, 29.833 / 1000.0, 1e-4);
  o.band = Band{0.0, 5.0};
  EXPECT_TRUE(refuses([&] { validate(o); }, "band", "does not overlap the profile"));
}
