// Damage detection (issue 6, thesis sections 3.4 and 4.4): the damaged state identified
// starting from the undamaged identification, damage D = (K_d - K_u) / K_u (eq. 3.7).
#include <gtest/gtest.h>

#include <iostream>

#include "core/util/error.h"
#include "ident_fixture.h"

using namespace spud;
using namespace spud::ident;
using spud::test::lab;

namespace {

// Records of the same rig with its support spring at `factor` times the session's: the
// damaged state the lab would record after loosening the support, while the session (and
// so the reduced model and the search bounds) stays the undamaged one.
SubstructureRecord recordWithSupport(double factor, std::uint64_t seed) {
  const auto& c = lab();
  RigSpec rig = c.session.rig;
  rig.legs[0].support.kr = *rig.legs[0].support.kr * factor;
  const FrameModel m = buildFrameModel(rig, c.stations);
  SyntheticRecordOptions o;
  o.seed = seed;
  return synthesizeRecord(m, structuralMatrices(m), 0, 0.428, c.internal, o);
}

IdentifyOptions budget() {
  IdentifyOptions o;
  o.domain = Domain::Frequency;
  o.objective.skipSeconds = 1.0;  // the initial state's decay, as in ident_test
  o.ga.runs = 4;
  o.ga.generations = 40;
  o.ga.seed = 5;
  return o;
}

const std::vector<Unknown> kUnknowns = {{"support_kr", 275.0, 1100.0}, {"alpha", 0.0, 20.0}, {"beta", 0.0, 2e-5}};

}  // namespace

TEST(DamageDetection, TwentyPercentLossOfSupportFixityIsFoundFromTheUndamagedStart) {
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const IdentifyOptions o = budget();
  const RecordIdentification undamaged = identifyRecord(model, c.record(21), c.truth, kUnknowns, o);
  IdentifyOptions seeded = o;
  seeded.startFrom = {undamaged.parameters};
  const RecordIdentification damaged = identifyRecord(model, recordWithSupport(0.8, 22), c.truth, kUnknowns, seeded);
  const DamageSummary d = damageIndex({damaged.parameters.supportKr}, undamaged.parameters.supportKr);
  std::cout << "[damage] undamaged kr " << undamaged.parameters.supportKr << ", damaged kr " << damaged.parameters.supportKr
            << " (truth " << 0.8 * c.truth.supportKr << "), D = " << d.mean << " (truth -0.2)\n";
  // The thesis's criterion: the identified damage within 2% of the true 20%.
  EXPECT_NEAR(d.mean, -0.2, 0.02 * 0.2);
  ASSERT_EQ(d.perRecord.size(), 1u);
  EXPECT_DOUBLE_EQ(d.perRecord[0], d.mean);
}

TEST(DamageDetection, TheUndamagedResultStartsSpeciesOne) {
  // Species 1 holds the start from the first generation on, so the first report's best
  // fitness is at least the start's own; a start outside the bounds is clipped onto them.
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord rec = c.record(23);
  IdentifyOptions o = budget();
  o.ga.runs = 1;
  o.ga.generations = 2;
  o.polish = false;
  const FrequencyDomainObjective objective(model, rec, o.objective);
  SubstructureParameters start = c.truth;
  o.startFrom = {start};
  double firstBest = -1.0;
  const ProgressFn first = [&](const GenerationReport& g) {
    if (firstBest < 0.0) firstBest = g.bestFitness;
    return true;
  };
  identifyRecord(model, rec, c.truth, kUnknowns, o, first);
  EXPECT_GE(firstBest, objective.fitness(start));
  // Without the start, two generations from random individuals stay well below it.
  o.startFrom.clear();
  firstBest = -1.0;
  identifyRecord(model, rec, c.truth, kUnknowns, o, first);
  EXPECT_LT(firstBest, objective.fitness(start));
  // Clipped: beta far above its bound still starts the search, at the bound.
  start.beta = 1.0;
  o.startFrom = {start};
  EXPECT_NO_THROW(identifyRecord(model, rec, c.truth, kUnknowns, o));
}

TEST(DamageDetection, DamageIndexFollowsEq37) {
  const DamageSummary d = damageIndex({400.0, 440.0, 480.0}, 500.0);
  ASSERT_EQ(d.perRecord.size(), 3u);
  EXPECT_DOUBLE_EQ(d.perRecord[0], -0.2);
  EXPECT_DOUBLE_EQ(d.perRecord[2], -0.04);
  EXPECT_NEAR(d.mean, -0.12, 1e-15);
  EXPECT_NEAR(d.std, 0.08, 1e-15);
  EXPECT_THROW(damageIndex({400.0}, 0.0), InputError);
  EXPECT_THROW(damageIndex({400.0}, -5.0), InputError);
}
