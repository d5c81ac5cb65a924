// Determinism, independence between seeds, the periodic multisine, burst random, swept
// sine, profile shaping and the fades.
#include <gtest/gtest.h>

#include <cstdio>

#include "acquisition/excitation/excitation_generator.h"
#include "acquisition/excitation/fade.h"
#include "core/dsp/fft.h"
#include "core/dsp/welch.h"
#include "test_helpers.h"

using namespace spud::acq;
using spud::acq::test::db;

namespace {

double correlation(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::ArrayXd x = a.array() - a.mean(), y = b.array() - b.mean();
  return (x * y).sum() / std::sqrt((x * x).sum() * (y * y).sum());
}

ExcitationOptions randomOptions(Eigen::Index samples) {
  ExcitationOptions o;
  o.band = Band{0.0, 1000.0};
  o.samples = samples;
  return o;
}

}  // namespace

TEST(Determinism, SameSeedAndOptionsGiveIdenticalSamples) {
  for (SignalType t : {SignalType::Random, SignalType::Multisine, SignalType::BurstRandom, SignalType::SweptSine}) {
    ExcitationOptions o = randomOptions(2048);
    o.type = t;
    o.band = Band{20.0, 800.0};
    const Excitation a = generateExcitation(o, 42), b = generateExcitation(o, 42);
    EXPECT_EQ(a.samples.size(), b.samples.size());
    EXPECT_TRUE((a.samples.array() == b.samples.array()).all()) << signalTypeName(t);
  }
}

TEST(Determinism, DifferentSeedsAreUncorrelated) {
  // The correlation of two independent records has a standard deviation of about
  // 1/sqrt(N): |r| < 0.05 is a certainty for long records and a ~2-sigma event for
  // 2048 samples, so the hard bound is checked on 32768-sample records and the 2048-
  // sample set (the lab's ten files) is checked for the 1/sqrt(N) spread.
  for (Eigen::Index n : {Eigen::Index{32768}, Eigen::Index{2048}}) {
    const ExcitationOptions o = randomOptions(n);
    std::vector<Eigen::VectorXd> x;
    for (int s = 1; s <= 10; ++s) x.push_back(generateExcitation(o, static_cast<std::uint64_t>(s)).samples.head(n));
    double maxAbs = 0.0, sumSq = 0.0;
    int pairs = 0;
    for (size_t i = 0; i < x.size(); ++i)
      for (size_t j = i + 1; j < x.size(); ++j) {
        const double r = correlation(x[i], x[j]);
        maxAbs = std::max(maxAbs, std::abs(r));
        sumSq += r * r;
        ++pairs;
      }
    const double rmsR = std::sqrt(sumSq / pairs);
    std::printf("[ correlation ] %ld samples, seeds 1..10 (45 pairs): max |r| %.4f, rms r %.4f (1/sqrt(N) = %.4f)\n",
                static_cast<long>(n), maxAbs, rmsR, 1.0 / std::sqrt(static_cast<double>(n)));
    if (n >= 32768) {
      EXPECT_LT(maxAbs, 0.05);
    }
    EXPECT_LT(rmsR, 1.5 / std::sqrt(static_cast<double>(n)));
  }
}

TEST(Multisine, IsExactlyPeriodicWithEnergyOnlyOnItsLines) {
  ExcitationOptions o;
  o.type = SignalType::Multisine;
  o.band = Band{200.0, 500.0};
  o.samples = 2048;
  o.periods = 3;
  o.format = SampleFormat::Pcm24;
  const Excitation ex = generateExcitation(o, 5);
  const Eigen::Index p = ex.periodSamples, s0 = ex.periodStart;
  ASSERT_EQ(p, 2048);
  ASSERT_EQ(ex.recordSamples, 2 * ex.rampSamples + 3 * p);
  // Exact repetition, quantization included.
  for (Eigen::Index i = 0; i < 2 * p; ++i) ASSERT_EQ(ex.samples[s0 + i], ex.samples[s0 + i + p]) << i;
  const Eigen::VectorXd period = ex.samples.segment(s0, p);
  // The last sample joined to the first is an ordinary step of the signal, not a jump.
  double maxStep = 0.0;
  for (Eigen::Index i = 0; i + 1 < p; ++i) maxStep = std::max(maxStep, std::abs(period[i + 1] - period[i]));
  const double wrapStep = std::abs(period[0] - period[p - 1]);
  EXPECT_LE(wrapStep, maxStep);
  // DFT of one period: every line outside the band is empty to quantization level.
  const Eigen::VectorXcd X = spud::dsp::rfft(period);
  double onMean = 0.0, offMax = 0.0, offSum = 0.0, onSum = 0.0;
  int on = 0;
  for (Eigen::Index k = 0; k < X.size(); ++k) {
    const double f = static_cast<double>(k) * o.sampleRateHz / static_cast<double>(p);
    if (k > 0 && f >= 200.0 && f <= 500.0) {
      onMean += std::norm(X[k]);
      ++on;
    } else {
      offMax = std::max(offMax, std::norm(X[k]));
      offSum += std::norm(X[k]);
    }
  }
  onSum = onMean;
  onMean /= on;
  std::printf("[ multisine ] %d lines, crest %.3f: largest off-line %.1f dB below a line, all off-line energy "
              "%.1f dB of the total, wrap step %.2e FS (largest step %.2e FS)\n",
              on, ex.stats.crestFactor, -db(offMax / onMean), db(offSum / onSum), wrapStep, maxStep);
  EXPECT_LT(db(offMax / onMean), -80.0);
  EXPECT_LT(db(offSum / onSum), -80.0);
  EXPECT_LE(ex.stats.crestFactor, 3.0);
  // The fades sit on periodic extensions: the file starts and ends at zero.
  EXPECT_EQ(ex.samples[0], 0.0);
  EXPECT_EQ(ex.samples[ex.recordSamples - 1], 0.0);
}

TEST(BurstRandom, DrivesForTheOnTimeThenHoldsZero) {
  ExcitationOptions o;
  o.type = SignalType::BurstRandom;
  o.band = Band{0.0, 1000.0};
  o.samples = 4000;
  o.burstOnFraction = 0.6;
  o.tailSamples = 1000;
  const Excitation ex = generateExcitation(o, 9);
  ASSERT_EQ(ex.samples.size(), 5000);
  EXPECT_LE(ex.stats.activeEnd, 2400);
  EXPECT_GT(ex.stats.activeEnd, 2390);
  EXPECT_TRUE((ex.samples.tail(5000 - 2400).array() == 0.0).all());
  EXPECT_NEAR(ex.stats.rms, kDefaultRmsFs, 1e-6);
  EXPECT_LE(ex.stats.crestFactor, 3.0);
  EXPECT_LE(ex.stats.peak, kPeakCeilingFs);
}

TEST(SweptSine, CoversItsBandWithASinesCrestFactor) {
  for (SweepLaw law : {SweepLaw::Linear, SweepLaw::Logarithmic}) {
    ExcitationOptions o;
    o.type = SignalType::SweptSine;
    o.sweepLaw = law;
    o.band = Band{50.0, 400.0};
    o.samples = 8192;
    o.peakFs = 0.5;
    const Excitation ex = generateExcitation(o, 1);
    EXPECT_NEAR(ex.stats.peak, 0.5, 1e-6);
    EXPECT_LT(ex.stats.crestFactor, 1.5);
    EXPECT_GT(ex.stats.crestFactor, 1.41);
    // 98 % of the energy between 40 and 410 Hz (a sweep's spectrum has Fresnel ripples
    // at its edges).
    const Eigen::VectorXcd X = spud::dsp::rfft(ex.samples.head(ex.recordSamples));
    double in = 0.0, all = 0.0;
    for (Eigen::Index k = 1; k < X.size(); ++k) {
      const double f = static_cast<double>(k) * 2000.0 / 8192.0;
      all += std::norm(X[k]);
      if (f >= 40.0 && f <= 410.0) in += std::norm(X[k]);
    }
    EXPECT_GT(in / all, 0.98) << sweepLawName(law);
  }
  // The log sweep spends equal time per octave: its instantaneous frequency (zero
  // crossings) at mid-record is the geometric mean of the band.
  ExcitationOptions o;
  o.type = SignalType::SweptSine;
  o.sweepLaw = SweepLaw::Logarithmic;
  o.band = Band{50.0, 800.0};
  o.sampleRateHz = 48000.0;
  o.samples = 48000;
  const Excitation ex = generateExcitation(o, 1);
  int crossings = 0;
  const Eigen::Index mid = 24000, half = 2400;  // +-50 ms
  for (Eigen::Index i = mid - half; i < mid + half; ++i)
    if ((ex.samples[i] < 0.0) != (ex.samples[i + 1] < 0.0)) ++crossings;
  EXPECT_NEAR(crossings / 2.0 / 0.1, 200.0, 10.0);
}

TEST(ProfileSignal, FollowsTheBreakpointsOnLogLogAxes) {
  ExcitationOptions o;
  o.type = SignalType::Profile;
  o.profile = PsdProfile({{20.0, 0.01}, {100.0, 0.1}, {400.0, 0.1}, {800.0, 0.001}}, PsdUnit::GSquaredPerHz);
  o.samples = 8192;
  o.tailSamples = 0;
  Eigen::VectorXd psd, freq;
  for (int s = 1; s <= 10; ++s) {
    const Excitation ex = generateExcitation(o, static_cast<std::uint64_t>(s));
    EXPECT_LE(ex.stats.crestFactor, 3.0);
    spud::dsp::WelchOptions w;
    w.sampleRate = 2000.0;
    w.segment = 512;
    const auto p = spud::dsp::welchPsd(ex.samples, w);
    psd = psd.size() ? Eigen::VectorXd(psd + p.psd) : p.psd;
    freq = p.frequency;
  }
  // Normalise on the 100-400 Hz plateau, then compare with the profile's shape.
  double plateau = 0.0;
  int n = 0;
  for (Eigen::Index k = 0; k < freq.size(); ++k)
    if (freq[k] >= 120.0 && freq[k] <= 380.0) {
      plateau += psd[k];
      ++n;
    }
  plateau /= n;
  double worst = 0.0;
  for (Eigen::Index k = 0; k < freq.size(); ++k) {
    if (freq[k] < 40.0 || freq[k] > 760.0) continue;
    const double rel = db(psd[k] / plateau) - db(o.profile.level(freq[k]) / 0.1);
    worst = std::max(worst, std::abs(rel));
  }
  std::printf("[ profile ] 40-760 Hz: worst deviation from the profile shape %.2f dB\n", worst);
  EXPECT_LT(worst, 1.5);
  // Beyond the profile, nothing (the fades' leakage aside).
  for (Eigen::Index k = 0; k < freq.size(); ++k)
    if (freq[k] > 900.0) {
      EXPECT_LT(db(psd[k] / plateau), -40.0) << freq[k];
    }
}

TEST(Fades, StartAndEndAtZeroWithoutAStep) {
  const Eigen::VectorXd w = fadeWindow(1000, 100);
  EXPECT_EQ(w[0], 0.0);
  EXPECT_EQ(w[999], 0.0);
  EXPECT_EQ(w[500], 1.0);
  EXPECT_NEAR(w[50], 0.5, 1e-12);
  for (Eigen::Index i = 0; i < 100; ++i) {
    EXPECT_LE(w[i], w[i + 1]);
    EXPECT_EQ(w[i], w[999 - i]);
  }
  // The generated drive: zero at both ends, first samples tiny.
  ExcitationOptions o;
  const Excitation ex = generateExcitation(o, 1);
  EXPECT_EQ(ex.samples[0], 0.0);
  EXPECT_EQ(ex.samples[o.samples - 1], 0.0);
  EXPECT_LT(std::abs(ex.samples[1]), 0.01);
  EXPECT_TRUE((ex.samples.tail(2 * o.samples).array() == 0.0).all());  // default tail
}
