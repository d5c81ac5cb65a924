// Issue 6, trap 3, time domain: the simulation from noisy interface inputs carries the
// noise's response, whose expected energy in eq. 3.5's sum grows with |T| and pulls a
// plain fit towards more damping. The objective takes that expectation off. Checked by
// Monte Carlo through the objective's own chain (spectrum, cut, band filter, fitted
// samples), and on identifications from noisy inputs against the noise-free truth.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "core/identification/identify.h"
#include "core/util/rng.h"
#include "ident_fixture.h"

using namespace spud;
using namespace spud::ident;
using spud::test::lab;

namespace {

double rms(const Eigen::RowVectorXd& x) { return std::sqrt(x.squaredNorm() / static_cast<double>(x.size())); }

// The clean record with white noise of `pct` % of each interface channel's RMS added, and
// that noise declared as the record's floor: a quantisation step q gives the white PSD
// q^2 / (6 fs), i.e. a variance q^2 / 12 = sigma^2.
SubstructureRecord withInputNoise(const SubstructureRecord& clean, double pct, std::uint64_t seed) {
  SubstructureRecord r = clean;
  Rng rng(seed);
  r.quantisationStep = Eigen::VectorXd::Zero(3 + r.internal.rows());
  for (int c = 0; c < 3; ++c) {
    const double sigma = pct / 100.0 * rms(clean.interface.row(c));
    for (Eigen::Index j = 0; j < r.interface.cols(); ++j) r.interface(c, j) += sigma * rng.normal();
    r.quantisationStep[c] = std::sqrt(12.0) * sigma;
  }
  return r;
}

}  // namespace

TEST(TimeNoiseCompensation, ExpectedNoiseEnergyEqualsTheMonteCarloMeanOfTheSum) {
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord clean = c.record(3);
  ObjectiveOptions o;
  o.skipSeconds = 0.6;
  o.compensateTimeDomainNoise = true;
  const double plain = TimeDomainObjective(model, clean, o).residuals(c.truth).squaredNorm();
  const int draws = 40;
  double sum = 0.0, predicted = 0.0;
  for (int d = 0; d < draws; ++d) {
    const TimeDomainObjective t(model, withInputNoise(clean, 5.0, 100 + d), o);
    ASSERT_TRUE(t.compensatesNoise());
    sum += t.residuals(c.truth).squaredNorm();
    predicted = t.expectedNoiseEnergy(c.truth);  // the same for every draw: the floor is declared, not measured
  }
  const double mean = sum / draws - plain;
  std::cout << "[time noise] sum of squares at the truth: noise-free " << plain << ", noisy inputs (mean of " << draws << ") "
            << sum / draws << "; the noise's share " << mean << ", expected " << predicted << "\n";
  EXPECT_LT(plain, 0.02 * mean);
  EXPECT_NEAR(mean / predicted, 1.0, 0.05);
  // The expectation grows as the resonance enters the band (this fixture's mode lies at
  // 516 Hz, just above it; a softer support lowers it): what a plain fit avoids.
  SubstructureParameters softer = c.truth;
  softer.supportKr *= 0.7;
  const TimeDomainObjective t(model, withInputNoise(clean, 5.0, 7), o);
  std::cout << "[time noise] expected noise energy at 0.7 kr: " << t.expectedNoiseEnergy(softer) << "\n";
  EXPECT_GT(t.expectedNoiseEnergy(softer), 1.2 * t.expectedNoiseEnergy(c.truth));
  ObjectiveOptions off = o;
  off.compensateTimeDomainNoise = false;
  EXPECT_FALSE(TimeDomainObjective(model, withInputNoise(clean, 5.0, 7), off).compensatesNoise());
}
