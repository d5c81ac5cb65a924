// Wave forces on the prototype jack-up in the time and frequency domains (thesis eqs.
// 2.27, 2.29): the FFT evaluation of the component sum against the sum itself, the
// Welch PSD of a nodal force against h S_eta h^H, the Welch PSD of the Newmark deck
// displacement against G S_F G^H, and the first-mode damping that the hydrodynamic
// damping adds against a one-mode estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "core/analysis/frequency_response.h"
#include "core/analysis/newmark.h"
#include "core/dsp/fft.h"
#include "core/dsp/welch.h"
#include "core/hydro/wave_kinematics.h"
#include "core/hydro/wave_loading.h"
#include "core/model/builtin_rigs.h"
#include "support/expect_close.h"

using namespace spud;
using namespace spud::hydro;

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

struct Band {
  Eigen::Index lo = 0, hi = 0;
};
// Lines holding the middle 90% of `model` (5% cut on each side), as in time_frequency_test.
Band band90(const Eigen::VectorXd& model) {
  const double total = model.sum();
  double acc = 0;
  Band b;
  for (Eigen::Index k = 0; k < model.size(); ++k) {
    acc += model[k];
    if (acc < 0.05 * total) b.lo = k + 1;
    if (acc <= 0.95 * total) b.hi = k + 1;
  }
  return b;
}

const FrameModel& franklinModel() {
  static const FrameModel m = buildFrameModel(prototypeRig(PrototypeFoundation::Franklin));
  return m;
}

}  // namespace

TEST(WaveLoading, FftEvaluationEqualsTheSumOfCosineComponents) {
  const FrameModel& model = franklinModel();
  const WaveLoading w(model, franklinSea());
  const WaveRecord r = w.simulate(0.25, 4096, 3);
  const int node = model.nodeAt(Location::onLeg(1, 84.0));  // leeward leg, x = 42 m
  const Eigen::RowVectorXd sel = model.selector(node, Component::U);
  int dof = -1;
  for (int i = 0; i < sel.size(); ++i)
    if (sel[i] == 1.0) dof = i;
  ASSERT_GE(dof, 0);
  for (Eigen::Index j : {0, 1, 777, 4095}) {
    const double t = j * r.dt;
    double eta = 0;
    std::complex<double> f = 0;
    for (Eigen::Index n = 0; n < r.omega.size(); ++n) {
      eta += r.amplitude[n] * std::cos(r.omega[n] * t + r.phase[n]);  // x = 0
      // a_n cos(w t - k x + phi) through h(w) (which carries exp(-i k x)).
      f += w.forceTransfer(r.omega[n])[dof] * std::polar(r.amplitude[n], r.omega[n] * t + r.phase[n]);
    }
    EXPECT_NEAR(r.eta[j], eta, 1e-10 * std::sqrt(w.elevationVariance())) << t;
    EXPECT_NEAR(r.P(dof, j), f.real(), 1e-10 * r.P.row(dof).norm() / 64) << t;
  }
  // Deterministic for a seed; the variance is the band's m0 (= Hs^2/16 to 1e-4).
  EXPECT_EQ(w.simulate(0.25, 4096, 3).eta, r.eta);
  EXPECT_TRUE(test::relClose(r.amplitude.squaredNorm() / 2, w.elevationVariance(), 0.02));
  EXPECT_TRUE(test::relClose(w.elevationVariance(), 7.59 * 7.59 / 16, 1e-3));
}

TEST(WaveLoading, WelchPsdOfANodalForceMatchesHSetaHH) {
  const FrameModel& model = franklinModel();
  const WaveLoading w(model, franklinSea());
  const double dt = 0.25;
  const WaveRecord r = w.simulate(dt, 1 << 16, 11);
  const int node = model.nodeAt(Location::onLeg(0, 84.0));
  const Eigen::RowVectorXd sel = model.selector(node, Component::U);
  const Eigen::VectorXd f = (sel * r.P).transpose();
  dsp::WelchOptions wo;
  wo.sampleRate = 1 / dt;
  wo.segment = 1024;
  const dsp::Psd welch = dsp::welchPsd(f, wo);
  Eigen::VectorXd model_(welch.frequency.size());
  for (Eigen::Index k = 0; k < model_.size(); ++k) {
    const double om = kTwoPi * welch.frequency[k];
    model_[k] = kTwoPi * std::real((sel.cast<std::complex<double>>() * w.forcePsd(om) * sel.transpose().cast<std::complex<double>>())(0, 0));
  }
  const Band b = band90(model_);
  const double eW = welch.psd.segment(b.lo, b.hi - b.lo + 1).sum(), eM = model_.segment(b.lo, b.hi - b.lo + 1).sum();
  std::cout << "[wave force] node h=84 m windward: 90% band " << kTwoPi * welch.frequency[b.lo] << "-"
            << kTwoPi * welch.frequency[b.hi] << " rad/s, Welch/model energy = " << eW / eM << "\n";
  EXPECT_TRUE(test::relClose(eW, eM, 0.03));
  for (Eigen::Index k = b.lo; k + 4 <= b.hi; k += 4)
    EXPECT_TRUE(test::relClose(welch.psd.segment(k, 4).sum(), model_.segment(k, 4).sum(), 0.12)) << welch.frequency[k] << " Hz";
}

TEST(WaveLoading, SimulatedSurfaceVelocityObeysBorgman) {
  // The sum of components is Gaussian, so E[|u|u u] / E[u^2] = sqrt(8/pi) sigma_U.
  const FrameModel& model = franklinModel();
  const WaveLoading w(model, franklinSea());
  const WaveRecord r = w.simulate(0.25, 1 << 16, 5);
  const double y = 88.0;
  Eigen::VectorXcd X = Eigen::VectorXcd::Zero((1 << 15) + 1);
  const double dw = r.omega[1] - r.omega[0];
  const Eigen::Index n0 = std::lround(r.omega[0] / dw);
  for (Eigen::Index n = 0; n < r.omega.size(); ++n)
    X[n0 + n] = 0.5 * (1 << 16) * r.omega[n] * depthAttenuation(waveNumber(r.omega[n], 92.0), y, 92.0) *
                std::polar(r.amplitude[n], r.phase[n]);
  const Eigen::VectorXd u = dsp::irfft(X, 1 << 16);
  const double m2 = u.squaredNorm() / u.size();
  const double m3 = (u.array().abs() * u.array().square()).sum() / u.size();
  EXPECT_TRUE(test::relClose(std::sqrt(m2), w.sigmaU(y), 0.02));
  EXPECT_TRUE(test::relClose(m3 / m2, borgmanCoefficient(w.sigmaU(y)), 0.03));
}

TEST(WaveLoading, TimeDomainDeckDisplacementPsdMatchesFrequencyDomain) {
  const FrameModel& model = franklinModel();
  const WaveLoading w(model, franklinSea());
  const StructuralMatrices s = w.withHydrodynamicDamping(structuralMatrices(model));
  const double dt = 0.1;
  const Eigen::Index steps = 1 << 16, skip = 3000;  // 300 s start-up transient dropped
  const WaveRecord r = w.simulate(dt, steps, 21);
  const TimeResponse tr = newmark(s, r.P, {dt});
  const std::vector<OutputSpec> outs = {outputForQuantity("displacement_x", Location::hull(), "deck")};
  const Eigen::VectorXd y = evaluateOutputs(model, outs, tr).row(0).segment(skip, steps - skip).transpose();
  dsp::WelchOptions wo;
  wo.sampleRate = 1 / dt;
  wo.segment = 2048;
  const dsp::Psd welch = dsp::welchPsd(y, wo);
  Eigen::VectorXd model_ = Eigen::VectorXd::Zero(welch.frequency.size());
  for (Eigen::Index k = 0; k < model_.size(); ++k) {
    const double om = kTwoPi * welch.frequency[k];
    if (om < w.omegaMin() || om > w.omegaMax()) continue;
    model_[k] = kTwoPi * std::norm(waveOutputTransfer(model, s, w, outs, om)[0]) * w.spectrum()(om);
  }
  const Band b = band90(model_);
  // Band energies: the model integrated finely over the band's lines (the resonance is
  // only a few lines wide), Welch summed over them.
  const double df = welch.frequency[1], fLo = welch.frequency[b.lo] - df / 2, fHi = welch.frequency[b.hi] + df / 2;
  double eM = 0;
  const int fine = 4000;
  for (int i = 0; i < fine; ++i) {
    const double f = fLo + (fHi - fLo) * (i + 0.5) / fine, om = kTwoPi * f;
    if (om >= w.omegaMin() && om <= w.omegaMax())
      eM += kTwoPi * std::norm(waveOutputTransfer(model, s, w, outs, om)[0]) * w.spectrum()(om) * (fHi - fLo) / fine;
  }
  const double eW = welch.psd.segment(b.lo, b.hi - b.lo + 1).sum() * df;
  std::cout << "[deck displacement] 90% band " << kTwoPi * welch.frequency[b.lo] << "-" << kTwoPi * welch.frequency[b.hi]
            << " rad/s: Welch/model energy = " << eW / eM << ", deck RMS time " << std::sqrt(y.squaredNorm() / y.size())
            << " m\n";
  EXPECT_TRUE(test::relClose(eW, eM, 0.05));
}

TEST(WaveLoading, HydrodynamicDampingRaisesTheFirstModeDampingAsAOneModeEstimatePredicts) {
  for (PrototypeFoundation f : {PrototypeFoundation::Franklin, PrototypeFoundation::Elgin}) {
    const FrameModel model = buildFrameModel(prototypeRig(f));
    const WaveLoading w(model, f == PrototypeFoundation::Franklin ? franklinSea() : elginSea());
    const StructuralMatrices s0 = structuralMatrices(model);
    const DampedModes without = dampedModes(s0), with = dampedModes(w.withHydrodynamicDamping(s0));
    const double zeta0 = f == PrototypeFoundation::Franklin ? 0.03 : 0.035;
    EXPECT_NEAR(without.zeta[0], zeta0, 1e-9);
    const double predicted = oneModeDampingIncrease(s0, w.hydrodynamicDamping(), 0);
    std::cout << "[hydro damping] " << model.rig().name << ": zeta1 " << without.zeta[0] << " -> " << with.zeta[0]
              << " (+" << with.zeta[0] - without.zeta[0] << "), one-mode estimate +" << predicted << "\n";
    EXPECT_TRUE(test::relClose(with.zeta[0] - without.zeta[0], predicted, 0.03));
  }
}
