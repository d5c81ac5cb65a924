// The prototype's numerical study (thesis chapter 3): records of substructure 2 (the
// windward leg from the spudcan to its 60 m node) under JONSWAP waves, made by the complete
// model's exact transfer functions (synthesizeWaveRecord), and the identification's view of
// them. The study itself is bench/prototype_study.cpp; both use prototype_substructure.h.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "core/identification/prototype_substructure.h"

using namespace spud;
using namespace spud::ident;

namespace {

const PrototypeSubstructure2& proto() {
  static const PrototypeSubstructure2 p;
  return p;
}

SubstructureRecord waveRecord(double noisePct) {
  WaveRecordOptions o;
  o.noisePercent = noisePct;
  o.seed = 3;
  return proto().record(o);
}

}  // namespace

TEST(WaveRecord, TheSubstructureModelFitsTheCompleteJackUpAtTheTrueFixity) {
  // The loads the waves put inside the substructure are the model's only error: noise-free,
  // the in-band residual at the truth is small, and a 5% change of kr shows, if weakly
  // (measured: the eq. 3.5 sum grows by 1.50 and 1.45 times; why 5% input noise matters).
  const PrototypeSubstructure2& p = proto();
  const ReducedSubstructure reduced = p.reduced();
  const SubstructureRecord rec = waveRecord(0.0);
  ASSERT_EQ(rec.internal.rows(), static_cast<Eigen::Index>(p.internal.size()));
  const TimeDomainObjective t(reduced, rec, prototypeObjectiveOptions());
  EXPECT_FALSE(t.weighted());  // no noise, no floor
  const Eigen::VectorXd r = t.residuals(p.truth);
  const double relRms = std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
  SubstructureParameters stiffer = p.truth, softer = p.truth;
  stiffer.supportKr *= 1.05;
  softer.supportKr /= 1.05;
  const double atTruth = 1.0 / t.fitness(p.truth), up = 1.0 / t.fitness(stiffer), down = 1.0 / t.fitness(softer);
  std::cout << "[wave record] relative residual RMS at the truth " << relRms << "; eq. 3.5 sum " << atTruth << ", at kr x 1.05 " << up
            << ", / 1.05 " << down << "\n";
  EXPECT_LT(relRms, 0.01);
  EXPECT_GT(up, 1.3 * atTruth);
  EXPECT_GT(down, 1.3 * atTruth);
}

TEST(WaveRecord, TheAddedNoiseIsCarriedAndSwitchesTheNoiseWeightOn) {
  const PrototypeSubstructure2& p = proto();
  const ReducedSubstructure reduced = p.reduced();
  const SubstructureRecord clean = waveRecord(0.0), noisy = waveRecord(5.0);
  ASSERT_EQ(noisy.whiteNoiseRms.size(), 3 + noisy.internal.rows());
  for (Eigen::Index c = 0; c < noisy.whiteNoiseRms.size(); ++c) {
    const Eigen::RowVectorXd x = c < 3 ? clean.interface.row(c) : clean.internal.row(c - 3);
    const Eigen::RowVectorXd n = (c < 3 ? noisy.interface.row(c) : noisy.internal.row(c - 3)) - x;
    const double rms = std::sqrt(x.squaredNorm() / static_cast<double>(x.size())),
                 noise = std::sqrt(n.squaredNorm() / static_cast<double>(n.size()));
    EXPECT_NEAR(noisy.whiteNoiseRms[c], 0.05 * rms, 1e-12 * rms) << "channel " << c;
    EXPECT_NEAR(noise, noisy.whiteNoiseRms[c], 0.05 * noisy.whiteNoiseRms[c]) << "channel " << c;  // 4096 samples: ~1% sampling error
  }
  EXPECT_TRUE(TimeDomainObjective(reduced, noisy, prototypeObjectiveOptions()).weighted());
  EXPECT_TRUE(FrequencyDomainObjective(reduced, noisy, prototypeObjectiveOptions()).weighted());
}
