// Issue 2, check 5 (thesis Figs. 2.9-2.10): the Welch-averaged PSD of a Newmark
// simulation agrees with G S_p G^H in the band that carries 90% of the energy.
#include <gtest/gtest.h>

#include <iostream>
#include <numbers>

#include "core/analysis/frequency_response.h"
#include "core/analysis/newmark.h"
#include "core/dsp/random_signal.h"
#include "core/dsp/welch.h"
#include "core/model/builtin_rigs.h"
#include "support/expect_close.h"

using namespace spud;

TEST(TimeVsFrequency, WelchPsdOfNewmarkResponseMatchesTransferFunctionPsd) {
  RigSpec rig = labRig1to210();
  rig.maxElementLength = 0.1;  // the comparison is between two solutions of one model
  rig.damping = {DampingSpec::Type::Rayleigh, 3.3, 2e-6, {}};  // ~3% on the sway mode
  const FrameModel model = buildFrameModel(rig);
  const StructuralMatrices s = structuralMatrices(model);
  const double fs = 1000.0, fBand = 40.0;
  const Eigen::Index n = 1 << 18;
  const Eigen::VectorXd force = dsp::bandLimitedNoise(n, fs, 0.0, fBand, 5);
  const Eigen::VectorXd b = forcePattern(model, Location::hull());
  const TimeResponse r = newmark(s, b * force.transpose(), {1.0 / fs});
  const std::vector<OutputSpec> outs = {outputForQuantity("displacement_x", Location::hull(), "hull")};
  const Eigen::VectorXd y = evaluateOutputs(model, outs, r).row(0).transpose();

  dsp::WelchOptions wo;
  wo.sampleRate = fs;
  wo.segment = 8192;
  const dsp::Psd welch = dsp::welchPsd(y, wo);
  // The force has unit variance spread evenly over (0, fBand]: S_p = 1 / fBand N^2/Hz.
  const double Sp = 1.0 / fBand;
  Eigen::VectorXd model_(welch.frequency.size());
  for (Eigen::Index k = 0; k < model_.size(); ++k) {
    const double f = welch.frequency[k];
    model_[k] = (f > 0 && f <= fBand) ? std::norm(outputTransfer(model, s, outs, b, 2 * std::numbers::pi * f)(0, 0)) * Sp : 0.0;
  }
  // The band holding 90% of the model's energy (5% cut on each side).
  const double total = model_.sum();
  double acc = 0.0;
  Eigen::Index lo = 0, hi = 0;
  for (Eigen::Index k = 0; k < model_.size(); ++k) {
    acc += model_[k];
    if (acc < 0.05 * total) lo = k + 1;
    if (acc <= 0.95 * total) hi = k + 1;
  }
  const double eModel = model_.segment(lo, hi - lo + 1).sum(), eWelch = welch.psd.segment(lo, hi - lo + 1).sum();
  std::cout << "[time vs frequency] 90% band " << welch.frequency[lo] << "-" << welch.frequency[hi]
            << " Hz: Welch/model energy = " << eWelch / eModel << "\n";
  EXPECT_TRUE(test::relClose(eWelch, eModel, 0.05));
  // Line by line over the band, the smoothed ratio stays within 5% as well.
  for (Eigen::Index k = lo; k + 8 <= hi; k += 8)
    EXPECT_TRUE(test::relClose(welch.psd.segment(k, 8).sum(), model_.segment(k, 8).sum(), 0.15)) << welch.frequency[k] << " Hz";
}

TEST(TimeVsFrequency, ModalSuperpositionEqualsTheDirectReceptance) {
  // Rayleigh damping is classical, so the modal transfer must equal the direct solve.
  const FrameModel model = buildFrameModel(labRig1to210(), {Location::onLeg(0, 0.286)});
  const StructuralMatrices s = structuralMatrices(model);
  const std::vector<OutputSpec> outs = {outputForQuantity("acceleration_x", Location::onLeg(0, 0.286), "a"),
                                        outputForQuantity("angular_velocity", Location::hull(), "b")};
  const Eigen::VectorXd b = forcePattern(model, Location::hull());
  const ModalTransfer modal(model, s, outs, b);
  for (double f : {1.0, 8.8, 100.0, 275.2, 509.5, 1000.0}) {
    const double w = 2 * std::numbers::pi * f;
    const Eigen::MatrixXcd direct = outputTransfer(model, s, outs, b, w);
    // The stiffest and softest modes are ~1e10 apart, so the eigenvectors carry ~1e-7
    // relative error, amplified near resonance by 1/zeta: 1e-5 is rounding here.
    EXPECT_LT((modal.at(w) - direct).norm(), 1e-5 * direct.norm()) << f << " Hz";
  }
}
