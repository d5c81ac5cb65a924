// Spectra of generated random drives, measured independently (Welch PSD of core/dsp on
// the generated samples, plain DFTs): in-band flatness, out-of-band floor, the fades'
// own leakage, crest factor and peak. The numbers are printed for the record.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "acquisition/excitation/crest_limiter.h"
#include "acquisition/excitation/excitation_generator.h"
#include "acquisition/excitation/fade.h"
#include "acquisition/excitation/signal_generators.h"
#include "core/dsp/fft.h"
#include "core/dsp/welch.h"
#include "test_helpers.h"

using namespace spud::acq;
using spud::acq::test::db;

namespace {

struct SpectrumCase {
  double lo, hi, fs;
  Eigen::Index samples;
  Eigen::Index segment;  // Welch segment
};

struct SpectrumResult {
  double flatnessMinDb = 0.0, flatnessMaxDb = 0.0;  // in-band PSD relative to its mean
  double outOfBandMaxDb = -400.0;                    // beyond the guard, relative to in-band mean
  double outOfBandWorstHz = 0.0;
  double guardMaxDb = -400.0;                        // inside the guard band (fade + window leakage)
  double guardHz = 0.0;
  double maxCrest = 0.0, maxPeak = 0.0;
  int outOfBandLines = 0;
};

// Ten signals (seeds 1..10), PSD of each drive record (tail excluded) averaged.
SpectrumResult measure(const SpectrumCase& c) {
  ExcitationOptions o;
  o.band = Band{c.lo, c.hi};
  o.sampleRateHz = c.fs;
  o.samples = c.samples;
  o.format = SampleFormat::Pcm24;
  SpectrumResult r;
  Eigen::VectorXd psd;
  Eigen::VectorXd freq;
  for (int s = 1; s <= 10; ++s) {
    const Excitation ex = generateExcitation(o, static_cast<std::uint64_t>(s));
    r.maxCrest = std::max(r.maxCrest, ex.stats.crestFactor);
    r.maxPeak = std::max(r.maxPeak, ex.stats.peak);
    spud::dsp::WelchOptions w;
    w.sampleRate = c.fs;
    w.segment = c.segment;
    // The drive has zero mean by construction; subtracting each segment's own mean
    // would add a windowed constant, a measurement artefact at DC of about -32 dB.
    w.removeMean = false;
    const auto p = spud::dsp::welchPsd(ex.samples.head(ex.recordSamples), w);
    psd = psd.size() ? Eigen::VectorXd(psd + p.psd) : p.psd;
    freq = p.frequency;
  }
  psd /= 10.0;
  const double df = c.fs / static_cast<double>(c.segment);
  // In band: two Welch lines in from each edge (the Hann window's main lobe half-width).
  double mean = 0.0;
  int n = 0;
  for (Eigen::Index k = 0; k < psd.size(); ++k)
    if (freq[k] >= c.lo + 2 * df && freq[k] <= c.hi - 2 * df) {
      mean += psd[k];
      ++n;
    }
  mean /= n;
  r.flatnessMinDb = 400.0;
  r.flatnessMaxDb = -400.0;
  // Guard: 4 Welch lines, the Hann window's main lobe (2 lines) and the sidelobes that
  // still exceed -40 dB next to a band 40 dB above them (2 more). The fades' own
  // leakage is narrower (within 20 Hz of the edges, see FadeLeakage below).
  r.guardHz = 4 * df;
  for (Eigen::Index k = 0; k < psd.size(); ++k) {
    const double f = freq[k];
    const double rel = db(psd[k] / mean);
    if (f >= c.lo + 2 * df && f <= c.hi - 2 * df) {
      r.flatnessMinDb = std::min(r.flatnessMinDb, rel);
      r.flatnessMaxDb = std::max(r.flatnessMaxDb, rel);
    } else if ((c.lo > 0.0 && f < c.lo - r.guardHz) || f > c.hi + r.guardHz) {
      if (rel > r.outOfBandMaxDb) r.outOfBandWorstHz = f;
      r.outOfBandMaxDb = std::max(r.outOfBandMaxDb, rel);
      ++r.outOfBandLines;
    } else if (f < c.lo || f > c.hi) {
      r.guardMaxDb = std::max(r.guardMaxDb, rel);
    }
  }
  // Leakage by distance from the nearer band edge, in Welch lines, for the record.
  if (c.lo > 0.0) {
    std::printf("[ spectrum ] %g-%g Hz @ %g S/s: max out-of-band level by distance from the band edge:", c.lo, c.hi,
                c.fs);
    for (int m = 1; m <= 10; ++m) {
      double worst = -400.0;
      for (Eigen::Index k = 0; k < psd.size(); ++k) {
        const double f = freq[k];
        const double d = f < c.lo ? c.lo - f : (f > c.hi ? f - c.hi : -1.0);
        if (d > (m - 1) * df && d <= m * df) worst = std::max(worst, db(psd[k] / mean));
      }
      std::printf(" %.0f Hz %.1f dB;", m * df, worst);
    }
    std::printf("\n");
  }
  std::printf("[ spectrum ] %g-%g Hz @ %g S/s, %ld samples x 10, Welch %ld: flatness %+.2f/%+.2f dB, "
              "out-of-band (>%.0f Hz from the band, %d lines) max %.1f dB at %.0f Hz, guard max %.1f dB, crest max %.4f, "
              "peak max %.4f FS (%.2f dBFS)\n",
              c.lo, c.hi, c.fs, static_cast<long>(c.samples), static_cast<long>(c.segment), r.flatnessMinDb,
              r.flatnessMaxDb, r.guardHz, r.outOfBandLines, r.outOfBandMaxDb, r.outOfBandWorstHz, r.guardMaxDb, r.maxCrest, r.maxPeak,
              20.0 * std::log10(r.maxPeak));
  return r;
}

void expectDriveSpectrum(const SpectrumResult& r, bool hasOutOfBand) {
  EXPECT_GE(r.flatnessMinDb, -1.0);
  EXPECT_LE(r.flatnessMaxDb, 1.0);
  if (hasOutOfBand) {
    EXPECT_GT(r.outOfBandLines, 0);
    EXPECT_LE(r.outOfBandMaxDb, -40.0);
  }
  EXPECT_LE(r.maxCrest, 3.0);
  EXPECT_LE(r.maxPeak, kPeakCeilingFs);
}

}  // namespace

TEST(RandomSpectrum, FullBand0To1000HzAt2kSsIsFlatWithinOneDb) {
  // 0-1000 Hz at 2 kS/s is DC to Nyquist: there is no out-of-band region to measure.
  expectDriveSpectrum(measure({0.0, 1000.0, 2000.0, 2048, 256}), false);
}

TEST(RandomSpectrum, Band200To500HzAt2kSsIsFlatAnd40DbDownOutside) {
  expectDriveSpectrum(measure({200.0, 500.0, 2000.0, 2048, 256}), true);
}

TEST(RandomSpectrum, Band200To500HzAt48kSsIsFlatAnd40DbDownOutside) {
  expectDriveSpectrum(measure({200.0, 500.0, 48000.0, 48000, 4096}), true);
}

// The fades' own leakage, without Welch: the DFT of the whole 2048-sample drive, with
// and without the 50 ms fades, on the same crest-limited core.
TEST(FadeLeakage, IsQuantifiedAgainstTheUnfadedCore) {
  const double fs = 2000.0, lo = 200.0, hi = 500.0;
  const Eigen::Index n = 2048, ramp = 100;
  SpectralCore core = randomCore(n, fs, Band{lo, hi}, 7);
  Eigen::VectorXd drive;
  CrestLimitOptions lim;
  limitCrestFactor(core.samples, core.target, [&](const Eigen::VectorXd& c) {
    Eigen::VectorXd y = c;
    applyFades(y, ramp);
    return y;
  }, lim, drive);
  const double df = fs / static_cast<double>(n);
  auto bandEnergy = [&](const Eigen::VectorXd& x, double minDist, double maxDist) {
    const Eigen::VectorXcd X = spud::dsp::rfft(x);
    double in = 0.0, out = 0.0;
    for (Eigen::Index k = 1; k < X.size(); ++k) {
      const double f = static_cast<double>(k) * df;
      const double d = f < lo ? lo - f : (f > hi ? f - hi : -1.0);
      if (d < 0.0) in += std::norm(X[k]);
      else if (d >= minDist && d < maxDist) out += std::norm(X[k]);
    }
    return out / in;
  };
  const double coreOut = bandEnergy(core.samples, 0.0, 1e9);
  const double fadedOut = bandEnergy(drive, 0.0, 1e9);
  std::printf("[ fade leakage ] 200-500 Hz @ 2 kS/s, 2048 samples, 50 ms fades: out-of-band energy / in-band: "
              "core %.1f dB, faded %.1f dB; by distance from the band edge: 0-20 Hz %.1f dB, 20-50 Hz %.1f dB, "
              "50-100 Hz %.1f dB, >100 Hz %.1f dB\n",
              db(coreOut + 1e-300), db(fadedOut), db(bandEnergy(drive, 0.0, 20.0)), db(bandEnergy(drive, 20.0, 50.0)),
              db(bandEnergy(drive, 50.0, 100.0)), db(bandEnergy(drive, 100.0, 1e9)));
  EXPECT_LT(db(coreOut + 1e-300), -200.0);  // the limited core is exactly on its band
  EXPECT_LT(db(fadedOut), -25.0);            // all leakage is the fades'
  EXPECT_LT(db(bandEnergy(drive, 50.0, 1e9)), -50.0);
}

TEST(CrestLimiter, HoldsTheSpectrumWhileLoweringTheCrestFactor) {
  SpectralCore core = randomCore(4096, 2000.0, Band{0.0, 1000.0}, 3);
  const Eigen::VectorXd target = core.target;
  Eigen::VectorXd drive;
  CrestLimitOptions lim;
  lim.limit = 2.5;
  const CrestLimitSummary s =
      limitCrestFactor(core.samples, target, [](const Eigen::VectorXd& c) { return c; }, lim, drive);
  EXPECT_GT(s.initialCrest, 3.0);
  EXPECT_LE(s.crest, 2.5);
  EXPECT_FALSE(s.finalClip);
  const Eigen::VectorXd mag = spud::dsp::rfft(drive).cwiseAbs();
  EXPECT_LT((mag - target).cwiseAbs().maxCoeff(), 1e-9 * target.maxCoeff());
  std::printf("[ crest limiter ] 4096 samples 0-1000 Hz: crest %.3f -> %.3f in %d passes\n", s.initialCrest, s.crest,
              s.iterations);
}
