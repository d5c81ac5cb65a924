// Integration, differentiation, zero-phase band-pass and forcing-window extraction on
// analytic signals. The error figures are printed (std::cout) for the closing note.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "core/dsp/differentiate.h"
#include "core/dsp/filters.h"
#include "core/dsp/integrate.h"
#include "core/dsp/random_signal.h"
#include "core/dsp/segment.h"
#include "core/util/error.h"

using namespace spud;
constexpr double kPi = std::numbers::pi;

namespace {
double maxAbs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }
double rms(const Eigen::VectorXd& v) { return std::sqrt(v.squaredNorm() / static_cast<double>(v.size())); }
}  // namespace

TEST(Integration, TrapezoidOnASineHasTheExpectedSecondOrderError) {
  // x = A sin(wt): a = -A w^2 sin(wt), v = A w cos(wt). fs = 1 kS/s, 5 Hz, 10 s.
  const double fs = 1000, dt = 1 / fs, A = 1e-3, w = 2 * kPi * 5.0;
  const int n = 10000;
  Eigen::VectorXd a(n), v(n), x(n);
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    a[i] = -A * w * w * std::sin(w * t);
    v[i] = A * w * std::cos(w * t);
    x[i] = A * std::sin(w * t);
  }
  const Eigen::VectorXd vi = dsp::cumulativeTrapezoid(a, dt, v[0]);
  const double ev = maxAbs(vi - v) / maxAbs(v);
  const Eigen::VectorXd xi = dsp::cumulativeTrapezoid(vi, dt, x[0]);
  const double ex = maxAbs(xi - x) / maxAbs(x);
  std::cout << "[trapezoid eq 2.22, 5 Hz at 1 kS/s] velocity max rel error " << ev << ", displacement " << ex
            << " (theory (w dt)^2/12 = " << (w * dt) * (w * dt) / 12 << ")\n";
  // The error of each step is eps (v - v0), eps = (w dt)^2/12: at most 2 eps on velocity;
  // its constant part -eps v0 integrates to a drift eps v0 T on displacement.
  const double eps = (w * dt) * (w * dt) / 12;
  EXPECT_LT(ev, 2.01 * eps);
  EXPECT_LT(ex, 1.05 * eps * w * (n * dt) + 2 * eps);
}

TEST(Integration, DriftControlRemovesOffsetAndLowFrequencyDrift) {
  // Acceleration with a sensor offset (2% of peak): raw double integration drifts away
  // quadratically; with mean removal + detrend the displacement stays close.
  const double fs = 1000, dt = 1 / fs, A = 1e-3, w = 2 * kPi * 8.0;
  const int n = 8000;  // 64 whole cycles
  Eigen::VectorXd a(n), x(n);
  for (int i = 0; i < n; ++i) {
    a[i] = -A * w * w * std::sin(w * i * dt) + 0.02 * A * w * w;
    x[i] = A * std::sin(w * i * dt);
  }
  dsp::DriftControl none;
  none.removeMean = false;
  none.detrendOrder = -1;
  const double raw = maxAbs(dsp::doubleIntegrate(a, dt, none) - x) / A;
  dsp::DriftControl dc;  // defaults: remove mean, remove a line after each step
  Eigen::VectorXd xd = dsp::doubleIntegrate(a, dt, dc);
  const Eigen::VectorXd ref = dsp::detrend(x, 1);  // the true x has no trend either
  const double ctrl = maxAbs(xd - ref) / A;
  // What detrending cannot give back is the record's own linear velocity content, which
  // becomes a quadratic in displacement; without it the shape agrees far better.
  const double shape = maxAbs(dsp::detrend(xd, 2) - dsp::detrend(x, 2)) / A;
  dc.highPassHz = 2.0;
  const double hp = (dsp::doubleIntegrate(a, dt, dc) - ref).segment(800, n - 1600).cwiseAbs().maxCoeff() / A;
  std::cout << "[double integration, 2% offset] displacement error / amplitude: raw " << raw << ", mean+detrend "
            << ctrl << " (after removing a quadratic " << shape << "), +2 Hz high-pass (interior) " << hp << "\n";
  EXPECT_GT(raw, 10.0);
  EXPECT_LT(ctrl, 0.03);
  EXPECT_LT(shape, 1e-3);
  EXPECT_LT(hp, 0.02);
}

TEST(Differentiation, SpectralAndSmoothingErrorsOnANonPeriodicSignal) {
  // Gyro-like angular velocity: two non-commensurate tones, not periodic in the record.
  const double fs = 1000;
  const int n = 2048;
  Eigen::VectorXd x(n), d(n);
  for (int i = 0; i < n; ++i) {
    const double t = i / fs, w1 = 2 * kPi * 7.3, w2 = 2 * kPi * 23.0;
    x[i] = 0.2 * std::sin(w1 * t + 0.3) + 0.05 * std::cos(w2 * t);
    d[i] = 0.2 * w1 * std::cos(w1 * t + 0.3) - 0.05 * w2 * std::sin(w2 * t);
  }
  const double scale = maxAbs(d);
  const Eigen::VectorXd sp = dsp::spectralDerivative(x, fs);
  const Eigen::VectorXd c1 = dsp::smoothingDerivative(x, fs, 1);
  const Eigen::VectorXd sg = dsp::smoothingDerivative(x, fs, 5);
  const auto in = [&](const Eigen::VectorXd& e) { return maxAbs(e.segment(50, n - 100)) / scale; };
  std::cout << "[differentiation, clean] max rel error (whole / interior): spectral " << maxAbs(sp - d) / scale << " / "
            << in(sp - d) << ", central " << maxAbs(c1 - d) / scale << " / " << in(c1 - d) << ", SG m=5 "
            << maxAbs(sg - d) / scale << " / " << in(sg - d) << "\n";
  EXPECT_LT(in(sp - d), 1e-3);
  // Central difference: bias (w dt)^2/6 (3.5e-3 at 23 Hz); SG m: about m(m+1)/6 (w dt)^2.
  EXPECT_LT(in(c1 - d), 3e-3);
  EXPECT_LT(in(sg - d), 0.04);
  // With measurement noise (1% of the signal RMS, white), smoothing pays off.
  const Eigen::VectorXd noisy = x + 0.01 * rms(x) * dsp::bandLimitedNoise(n, fs, 0, fs / 2, 9);
  const double eC = rms(dsp::smoothingDerivative(noisy, fs, 1) - d) / rms(d);
  const double eS = rms(dsp::smoothingDerivative(noisy, fs, 3) - d) / rms(d);
  const double eF = rms(dsp::spectralDerivative(noisy, fs, 60.0) - d) / rms(d);
  std::cout << "[differentiation, 1% noise] rms rel error: central " << eC << ", SG m=3 " << eS
            << ", spectral band-limited 60 Hz " << eF << "\n";
  EXPECT_LT(eS, eC);
  EXPECT_LT(eF, eC);
}

TEST(Differentiation, SpectralOnAPeriodicRecordStaysWithinOnePerMille) {
  const double fs = 1000;
  const int n = 1000;
  Eigen::VectorXd x(n), d(n);
  for (int i = 0; i < n; ++i) {
    x[i] = std::sin(2 * kPi * 10 * i / fs);
    d[i] = 2 * kPi * 10 * std::cos(2 * kPi * 10 * i / fs);
  }
  const double e = maxAbs(dsp::spectralDerivative(x, fs) - d) / maxAbs(d);
  std::cout << "[spectral derivative, periodic 10 Hz] max rel error " << e << "\n";
  EXPECT_LT(e, 1e-3);
}

TEST(BandPass, ZeroPhaseKeepsTheBandAndRemovesTheRest) {
  // The study's 200-500 Hz filter window at 2 kS/s.
  const double fs = 2000;
  const int n = 4096;
  Eigen::VectorXd x(n), keep(n);
  for (int i = 0; i < n; ++i) {
    const double t = i / fs;
    keep[i] = std::sin(2 * kPi * 312.7 * t + 0.4);
    x[i] = keep[i] + 2.0 * std::sin(2 * kPi * 50.0 * t) + 0.7 * std::cos(2 * kPi * 800.3 * t) + 0.3;
  }
  dsp::BandPassOptions o;
  o.lowHz = 200;
  o.highHz = 500;
  o.transitionHz = 20;
  const Eigen::VectorXd y = dsp::bandPassZeroPhase(x, fs, o);
  const double whole = maxAbs(y - keep), interior = maxAbs((y - keep).segment(200, n - 400));
  std::cout << "[band-pass 200-500 Hz] max error on a unit in-band sine: whole " << whole << ", interior " << interior << "\n";
  EXPECT_LT(interior, 2e-2);
  // Zero phase: the in-band tone's phase at the record centre is unchanged.
  EXPECT_DOUBLE_EQ(dsp::bandPassGain(300, o), 1.0);
  EXPECT_DOUBLE_EQ(dsp::bandPassGain(100, o), 0.0);
  EXPECT_NEAR(dsp::bandPassGain(190, o), 0.5, 1e-12);
  EXPECT_THROW(dsp::bandPassZeroPhase(x, fs, {500, 200, 5}), spud::Error);
}

TEST(ForcingWindow, FindsTheOnsetAndNeverShortens) {
  const int n = 10000;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd drive = dsp::bandLimitedNoise(5000, 2000, 200, 500, 3);
  f.segment(2500, 5000) = 12.0 * drive;
  f.array() += 0.01;  // small offset: stays below the threshold
  dsp::ForcingWindowOptions o;
  o.preTrigger = 10;
  const dsp::ForcingWindow w = dsp::findForcingWindow(f, o);
  EXPECT_GE(w.onset, 2500);
  EXPECT_LT(w.onset, 2510);
  EXPECT_EQ(w.start, w.onset - 10);
  EXPECT_EQ(dsp::extract(f, w).size(), 4096);
  Eigen::VectorXd late = Eigen::VectorXd::Zero(n);
  late.tail(1000).setConstant(5.0);
  try {
    dsp::findForcingWindow(late, o, "F01.csv CH1");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "F01.csv CH1: the forcing window starting at sample 8990 needs 4096 samples but the record has only 1010 from there");
  }
  EXPECT_THROW(dsp::findForcingWindow(Eigen::VectorXd::Zero(100), o), InputError);
}
