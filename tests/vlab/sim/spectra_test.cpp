// Simulated records against the frequency-domain prediction: Welch response PSD vs
// H S_F H^H in the identification band, the channel-skew phase 2 pi f tau, and the
// convergence of the internal step (halving it changes responses < 0.5% RMS).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>

#include "core/analysis/frequency_response.h"
#include "core/dsp/fft.h"
#include "core/dsp/welch.h"
#include "core/util/rng.h"
#include "tools/virtual_lab/virtual_lab.h"
#include "vlab_fixtures.h"

namespace spud::vlab {
namespace {

using cd = std::complex<double>;

// Transfer from the hull force to channel `ch`'s quantity from the truth modes:
// H(w) = (i w)^d sum_k (c phi_k)(phi_k^T b) / (w_k^2 - w^2 + i w c_k).
class Transfer {
 public:
  Transfer(const VirtualLab& lab, int ch) : t_(lab.truth()) {
    const ChannelSpec& spec = lab.config().session.channels[ch];
    const ChannelOutput o = channelOutput(t_.model, spec.quantity, t_.channelAt[ch], "test");
    const Eigen::VectorXd load = forcePattern(t_.model, Location::hull(), Component::U);
    left_ = (o.row * t_.phi).transpose();
    right_ = t_.phi.transpose() * load;
    derivative_ = static_cast<int>(o.spec.derivative);
  }
  cd operator()(double omega) const {
    cd h = 0.0;
    for (Eigen::Index k = 0; k < t_.omega.size(); ++k)
      h += left_[k] * right_[k] / cd(t_.omega[k] * t_.omega[k] - omega * omega, omega * t_.modalC[k]);
    return h * std::pow(cd(0.0, omega), derivative_);
  }

 private:
  const TruthModel& t_;
  Eigen::VectorXd left_, right_;
  int derivative_ = 0;
};

Eigen::VectorXd whiteForce(Eigen::Index n, double sigma, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::VectorXd f(n);
  for (Eigen::Index i = 0; i < n; ++i) f[i] = sigma * rng.normal();
  return f;
}

// The response's Welch PSD against H S_F H^H for this record's own force: the force
// channel's spectrum times H (truth modes) line by line on a zero-padded FFT (the
// padding, 24 s, outlasts every mode's memory), back to time, through the same Welch
// estimator. The comparison is realisation by realisation, so the estimator's scatter
// cancels and what is left is the simulator's error (integrator, decimation) and the
// first-order hold: the truth is driven by the force interpolated linearly between the
// fine steps, whose spectrum is the samples' times sinc^2(f h), 0.2% less power in band
// (the hull accelerometer, whose feedthrough is evaluated at the steps, has none).
//
// The ensemble form, Welch's expectation (K * |H|^2) S_F with K the Hann kernel, is not
// a 3% test of one record: the band power of CH2, CH4, CH5 is that of three modes
// (284, 292, 321 Hz) with zeta ~ 0.2%, i.e. a 1.1-1.3 Hz wide narrow-band process whose
// power, averaged over T = 7.7 s, scatters by about 1/sqrt(T zeta omega) per mode. Over
// 40 force seeds that ratio was 1.014 +- 0.022 (mean, standard error), scatter 14% per
// record; seed 7 drew 1.27. The broadband hull accelerometer: 0.9994, scatter 0.6%.
TEST(VlabSpectra, ResponsePsdMatchesHSfHInBand) {
  const VirtualLab lab(defaultCase());
  const double rate = 2000.0, h = 1.0 / (rate * 8);
  const int points = 16384;
  Eigen::VectorXd f = whiteForce(static_cast<Eigen::Index>((points + 100) * 8), 5.0, 7);
  // At rest until a kernel half-width after the first sample: the force channel (the
  // anti-alias kernel spans +-24 samples) then holds all of the force that acted.
  f.head(static_cast<Eigen::Index>(std::ceil(2 * VirtualLab::preroll(rate) / h))).setZero();
  const std::vector<int> chans = {0, 1, 3, 4, 6};  // force, interface accel, gyro, CH5, hull accel
  const Eigen::MatrixXd y = lab.simulateSampled(f, h, rate, points, chans);
  const Eigen::Index nfft = dsp::fastFftLength(4 * points);
  const Eigen::VectorXd freq = dsp::rfftFrequencies(nfft, rate);
  const Eigen::VectorXcd F = dsp::rfft(y.row(0).transpose(), nfft);
  Eigen::MatrixXd x(points, 2);  // simulated, predicted
  dsp::WelchOptions wo;
  wo.sampleRate = rate;
  wo.segment = 1024;
  for (std::size_t c = 1; c < chans.size(); ++c) {
    const Transfer H(lab, chans[c]);
    Eigen::VectorXcd Y(F.size());
    for (Eigen::Index k = 0; k < F.size(); ++k) Y[k] = H(2 * std::numbers::pi * freq[k]) * F[k];
    x.col(0) = y.row(static_cast<Eigen::Index>(c)).transpose();
    x.col(1) = dsp::irfft(Y, nfft).head(points);
    const dsp::CrossSpectrum S = dsp::welchCsd(x, wo);
    double measured = 0.0, predicted = 0.0, worstLine = 0.0;
    cd cross = 0.0;
    for (Eigen::Index k = 0; k < S.frequency.size(); ++k) {
      if (S.frequency[k] < 200.0 || S.frequency[k] > 500.0) continue;
      cross += S.S[k](0, 1);
      measured += S.S[k](0, 0).real();
      predicted += S.S[k](1, 1).real();
      worstLine = std::max(worstLine, std::abs(S.S[k](0, 0).real() / S.S[k](1, 1).real() - 1.0));
    }
    const std::string name = lab.config().session.channels[chans[c]].channel;
    EXPECT_NEAR(measured / predicted, 1.0, 0.03) << "channel " << name;
    EXPECT_LT(worstLine, 0.03) << "channel " << name;
    // Timing, which a PSD cannot see: the in-band cross-spectrum's phase. 1e-3 rad is
    // 0.45 us at 350 Hz (a 7 us lag would give 0.015 rad); measured below 3e-5 rad.
    EXPECT_LT(std::abs(std::arg(cross)), 1e-3) << "channel " << name;
    std::cout << "PSD vs H S_F H^H, 200-500 Hz: channel " << name << " band power ratio " << measured / predicted
              << ", worst line " << 100 * worstLine << " %, cross/predicted " << std::abs(cross) / predicted << " phase "
              << std::arg(cross) << " rad\n";
  }
}

TEST(VlabSpectra, ChannelSkewShiftsCrossSpectrumPhaseBy2PiFTau) {
  VlabCase skewed = defaultCase();
  const double tau = 1.3e-4;  // 0.26 samples at 2 kS/s
  skewed.effects.channelSkew = ChannelSkewEffect{"CH2", tau};
  const VirtualLab clean(defaultCase()), lab(skewed);
  const double rate = 2000.0, h = 1.0 / (rate * 8);
  const int points = 8192;
  const Eigen::VectorXd f = whiteForce(static_cast<Eigen::Index>((points + 100) * 8), 5.0, 3);
  const Eigen::MatrixXd a = clean.simulateSampled(f, h, rate, points, {1});
  const Eigen::MatrixXd b = lab.simulateSampled(f, h, rate, points, {1});
  Eigen::MatrixXd x(points, 2);
  x.col(0) = b.row(0).transpose();
  x.col(1) = a.row(0).transpose();
  dsp::WelchOptions wo;
  wo.sampleRate = rate;
  wo.segment = 512;
  const dsp::CrossSpectrum S = dsp::welchCsd(x, wo);
  double sxy = 0.0, sxx = 0.0, worst = 0.0;
  for (Eigen::Index k = 0; k < S.frequency.size(); ++k) {
    const double fk = S.frequency[k];
    if (fk < 20.0 || fk > 700.0) continue;
    const double phase = std::arg(S.S[k](0, 1));
    const double expected = -2 * std::numbers::pi * fk * tau;
    worst = std::max(worst, std::abs(phase - expected));
    sxy += phase * fk;
    sxx += fk * fk;
  }
  const double tauEstimate = -sxy / sxx / (2 * std::numbers::pi);
  EXPECT_NEAR(tauEstimate / tau, 1.0, 0.01);
  EXPECT_LT(worst, 0.02);  // rad
}

double relRmsDiff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::Index row) {
  return std::sqrt((a.row(row) - b.row(row)).squaredNorm() / b.row(row).squaredNorm());
}

TEST(VlabSpectra, HalvingTheInternalStepChangesResponsesBelowHalfAPercent) {
  const VirtualLab lab(defaultCase());
  const std::vector<int> chans = {0, 1, 2, 3, 4, 5, 6};
  // Impact: 2 ms half-sine on the hull at 1 kS/s.
  const double rate = 1000.0, t0 = VirtualLab::preroll(rate) + 0.2;
  auto hammer = [&](double s) {
    const double u = (s - t0) / 0.002;
    return (u >= 0 && u <= 1) ? 40.0 * std::sin(std::numbers::pi * u) : 0.0;
  };
  const Eigen::MatrixXd y8 = lab.simulate(hammer, rate, 2000, chans, 8);
  const Eigen::MatrixXd y16 = lab.simulate(hammer, rate, 2000, chans, 16);
  for (std::size_t c = 0; c < chans.size(); ++c) {
    const double d = relRmsDiff(y8, y16, static_cast<Eigen::Index>(c));
    EXPECT_LT(d, 0.005) << "impact channel " << c;
    std::cout << "impact, step halved: channel " << lab.config().session.channels[chans[c]].channel
              << " RMS change " << 100 * d << " %\n";
  }
  // Shaker: a drive at 2 kS/s reconstructed linearly between its samples.
  const Eigen::VectorXd w = whiteForce(3000, 5.0, 11);
  const double start = VirtualLab::preroll(2000.0);
  auto drive = [&](double s) {
    const double x = (s - start) * 2000.0;
    const auto k = static_cast<Eigen::Index>(std::floor(x));
    if (k < 0 || k + 1 >= w.size()) return 0.0;
    return (1 - (x - k)) * w[k] + (x - k) * w[k + 1];
  };
  const Eigen::MatrixXd s8 = lab.simulate(drive, 2000.0, 2000, chans, 8);
  const Eigen::MatrixXd s16 = lab.simulate(drive, 2000.0, 2000, chans, 16);
  for (std::size_t c = 0; c < chans.size(); ++c) {
    const double d = relRmsDiff(s8, s16, static_cast<Eigen::Index>(c));
    EXPECT_LT(d, 0.005) << "shaker channel " << c;
    std::cout << "shaker, step halved: channel " << lab.config().session.channels[chans[c]].channel
              << " RMS change " << 100 * d << " %\n";
  }
}

}  // namespace
}  // namespace spud::vlab
