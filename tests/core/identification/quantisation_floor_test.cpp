// Issue 6, trap 3: the frequency domain takes each channel's noise off in expectation, here
// the quantisation floor of an 8-bit scope. Checked against the same record before
// quantisation: the compensated spectra of a coarsely quantised record (the measured
// outputs, and the model's T S_aa T^H driven by the quantised interface) must come close to
// the unquantised ones, where the uncompensated ones visibly do not.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>

#include "core/dsp/differentiate.h"
#include "core/dsp/fft.h"
#include "ident_fixture.h"

using namespace spud;
using namespace spud::ident;
using spud::test::lab;

namespace {

Eigen::VectorXd quantised(const Eigen::VectorXd& x, double step) {
  return (x / step).array().round().matrix() * step;
}

double rms(const Eigen::VectorXd& x) { return std::sqrt(x.squaredNorm() / static_cast<double>(x.size())); }

// The angular velocity whose spectral derivative is x (the record's angular acceleration):
// x / (i omega) on a zero-padded spectrum, DC removed.
Eigen::VectorXd integrated(const Eigen::VectorXd& x, double fs) {
  const Eigen::Index n = x.size(), nfft = 4 * n;
  Eigen::VectorXcd X = dsp::rfft(x, nfft);
  X[0] = 0.0;
  for (Eigen::Index k = 1; k < X.size(); ++k)
    X[k] /= std::complex<double>(0.0, 2 * std::numbers::pi * fs * static_cast<double>(k) / static_cast<double>(nfft));
  return dsp::irfft(X, nfft).head(n);
}

// A recording of `clean` by a scope whose steps are 1/`codesPerRms` of each channel's RMS;
// the gyro (interface channel 2) records angular velocity and is differentiated afterwards.
SubstructureRecord recordedBy8BitScope(const SubstructureRecord& clean, double codesPerRms) {
  SubstructureRecord r = clean;
  r.quantisationStep.resize(3 + clean.internal.rows());
  for (Eigen::Index c = 0; c < 3; ++c) {
    const Eigen::VectorXd recorded = c == 2 ? integrated(clean.interface.row(2).transpose(), clean.sampleRate)
                                            : Eigen::VectorXd(clean.interface.row(c).transpose());
    const double step = rms(recorded) / codesPerRms;
    const Eigen::VectorXd q = quantised(recorded, step);
    r.interface.row(c) = (c == 2 ? dsp::spectralDerivative(q, clean.sampleRate) : q).transpose();
    r.quantisationStep[c] = step;
  }
  r.gyroDifferentiated = true;
  for (Eigen::Index i = 0; i < clean.internal.rows(); ++i) {
    const double step = rms(clean.internal.row(i).transpose()) / codesPerRms;
    r.internal.row(i) = quantised(clean.internal.row(i).transpose(), step).transpose();
    r.quantisationStep[3 + i] = step;
  }
  return r;
}

// In-band mean of a/b - 1 over all rows.
double meanExcess(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a.array() / b.array()).mean() - 1.0; }

}  // namespace

TEST(QuantisationFloor, CompensatedSpectraComeCloseToTheUnquantisedRecords) {
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord clean = c.record(4);
  // 8 codes per RMS: the trace spans some +-30 codes, an 8-bit scope's coarse setting.
  const SubstructureRecord scope = recordedBy8BitScope(clean, 8.0);
  ObjectiveOptions o;
  const FrequencyDomainObjective reference(model, clean, o), compensated(model, scope, o);
  o.compensateNoise = false;
  const FrequencyDomainObjective plain(model, scope, o);

  // In-band mean excess over the unquantised record. Near the substructure mode the
  // interface moves little and |T| is large, so the interface's floor dominates there.
  const double outPlain = meanExcess(plain.measuredPsd(), reference.measuredPsd()),
               outComp = meanExcess(compensated.measuredPsd(), reference.measuredPsd());
  const double inPlain = meanExcess(plain.simulatedPsd(c.truth), reference.simulatedPsd(c.truth)),
               inComp = meanExcess(compensated.simulatedPsd(c.truth), reference.simulatedPsd(c.truth));
  std::cout << "[quantisation] in-band excess of the outputs' PSD " << outPlain << " -> " << outComp
            << ", of the interface-driven PSD " << inPlain << " -> " << inComp << "\n";
  EXPECT_GT(outPlain, 0.05);  // the floor is visible without compensation
  EXPECT_GT(inPlain, 1.0);
  EXPECT_LT(std::abs(outComp), 0.15 * outPlain);
  EXPECT_LT(std::abs(inComp), 0.5 * inPlain);
  // A record without steps (the synthetic one) has nothing taken off.
  ObjectiveOptions off;
  off.compensateNoise = false;
  EXPECT_EQ(FrequencyDomainObjective(model, clean, off).fitness(c.truth), reference.fitness(c.truth));
}

namespace {

// The in-band damping ratio of the substructure mode near 450 Hz.
double zetaNear450Hz(const SubstructureParameters& p) {
  const double w = 2 * std::numbers::pi * 450.0;
  return p.alpha / (2 * w) + p.beta * w / 2;
}

// Identification of one synthetic record recorded by a coarse 8-bit scope, with or without
// the noise compensation (ObjectiveOptions::compensateNoise), at a reduced GA budget. (The
// frequency domain shows no bias on it: the drive lasts the whole record, so no Welch
// segment falls where the interface is quiet. Its test is on the virtual lab's records,
// IdentifyNoiseOptions.* in tests/campaign/cli.)
SubstructureParameters fitCoarseScopeRecord(Domain domain, bool compensate) {
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  constexpr double kCodesPerRms = 8.0;  // rounding noise 1 / (8 sqrt 12) = 3.6% of each channel's RMS
  SyntheticRecordOptions so;
  so.seed = 21;
  so.samples = 8192;
  const SubstructureRecord scope = recordedBy8BitScope(synthesizeRecord(c.model, c.s, 0, 0.428, c.internal, so), kCodesPerRms);
  const std::vector<Unknown> unk = {{"support_kr", 275.0, 1100.0}, {"alpha", 0.0, 20.0}, {"beta", 0.0, 2e-5}};
  IdentifyOptions o;
  o.domain = domain;
  o.objective.samples = 8192;
  o.objective.skipSeconds = 1.0;  // the unknown initial state has decayed to 2e-5
  o.objective.compensateNoise = compensate;
  o.ga.runs = 6;  // a reduced budget for the test (the study: 15 x 100 generations)
  o.ga.generations = 40;
  o.ga.seed = 11;
  const SubstructureParameters p = identifyRecord(model, scope, c.truth, unk, o).parameters;
  std::cout << "[errors in variables] " << (domain == Domain::Time ? "time" : "frequency") << (compensate ? ", compensated" : ", plain")
            << ": support_kr " << p.supportKr << " (truth " << c.truth.supportKr << ", " << 100 * (p.supportKr / c.truth.supportKr - 1)
            << "%), zeta " << 100 * zetaNear450Hz(p) << "% (truth " << 100 * zetaNear450Hz(c.truth) << "%)\n";
  return p;
}

}  // namespace

TEST(ErrorsInVariables, NoiseWeightedTimeDomainFitIsUnbiasedWherePlainEq35IsNot) {
  // Issue 6, trap 3, in the time domain: simulated from a coarsely quantised interface, eq.
  // 3.5 counts the resonance's amplification of the input noise as misfit, and its fit
  // answers with damping on the upper bound and a shifted support_kr. Weighted by the
  // residual's own noise the fit lands near the truth.
  const SubstructureParameters truth = lab().truth, plain = fitCoarseScopeRecord(Domain::Time, false),
                               weighted = fitCoarseScopeRecord(Domain::Time, true);
  const double errPlain = std::abs(plain.supportKr / truth.supportKr - 1), errWeighted = std::abs(weighted.supportKr / truth.supportKr - 1);
  // The plain fit's damping bias; one record pins the weighted fit's damping only loosely
  // (over the virtual lab's ten records at 5% noise it spans 0.7 to 1.8 times the truth).
  EXPECT_GT(zetaNear450Hz(plain), 4 * zetaNear450Hz(truth));
  EXPECT_LT(std::abs(std::log(zetaNear450Hz(weighted) / zetaNear450Hz(truth))), std::log(4.0));
  EXPECT_LT(errWeighted, 0.5 * errPlain);
  EXPECT_LT(errWeighted, 0.01);
}

TEST(ErrorsInVariables, WhitenedResidualsOfTheOutputsAreUncorrelatedAtTheTruth) {
  // Both internal accelerometers are simulated from the same noisy interface signals, so the
  // input noise reaches their residuals through T together: near the 448 Hz mode the two
  // residuals move as the mode shape does. Whitened by the residual's full covariance
  // diag(N_y) + T diag(N_a) T^H, the outputs' residuals at the true parameters are
  // uncorrelated and equally loud, which a weight per output (the diagonal alone) leaves
  // correlated.
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  SyntheticRecordOptions so;
  so.seed = 31;
  so.samples = 8192;
  std::mt19937_64 rng(5);
  const SubstructureRecord rec = test::withDeclaredNoise(synthesizeRecord(c.model, c.s, 0, 0.428, c.internal, so), 5.0, 1.0, rng);
  ObjectiveOptions o;
  o.samples = 8192;
  o.skipSeconds = 1.0;
  const TimeDomainObjective whitened(model, rec, o);
  ASSERT_TRUE(whitened.weighted());
  o.compensateNoise = false;
  const TimeDomainObjective plain(model, rec, o);
  auto byOutput = [](const Eigen::VectorXd& r) { return Eigen::Map<const Eigen::MatrixXd>(r.data(), 2, r.size() / 2); };
  auto correlation = [](const Eigen::MatrixXd& r) { return r.row(0).dot(r.row(1)) / (r.row(0).norm() * r.row(1).norm()); };
  const Eigen::MatrixXd rw = byOutput(whitened.residuals(c.truth)), rp = byOutput(plain.residuals(c.truth));
  std::cout << "[whitened residuals] correlation of the two outputs' residuals at the truth: plain " << correlation(rp) << ", whitened "
            << correlation(rw) << "; whitened mean squares " << rw.row(0).squaredNorm() << ", " << rw.row(1).squaredNorm() << "\n";
  EXPECT_GT(std::abs(correlation(rp)), 0.5);
  EXPECT_LT(std::abs(correlation(rw)), 0.05);
  EXPECT_NEAR(rw.row(0).squaredNorm() / rw.row(1).squaredNorm(), 1.0, 0.1);
}
