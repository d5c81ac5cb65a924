// Issue 6, "average over records": one parameter set fitted to several records together,
// their spectra pooled in the frequency domain, their eq. 3.5 terms summed in the time
// domain (identifyRecords).
#include <gtest/gtest.h>

#include "core/util/error.h"
#include "ident_fixture.h"
#include "support/expect_close.h"

using namespace spud;
using namespace spud::ident;
using spud::test::lab;

TEST(PooledObjective, TwoCopiesOfARecordHaveThatRecordsSpectraAndWeights) {
  // Pooling averages over segments and samples: a record pooled with itself must give its
  // own objective (a sum instead of an average would double every term).
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord rec = c.record(2, 5.0);
  const ObjectiveOptions o;
  const FrequencyDomainObjective single(model, rec, o), twice(model, {&rec, &rec}, o);
  for (const SubstructureParameters& p : {c.truth, SubstructureParameters{800.0, 10.0, 1e-5}})
    EXPECT_TRUE(test::relClose(twice.fitness(p), single.fitness(p), 1e-12)) << p.supportKr;
  EXPECT_TRUE(test::relClose(twice.measuredPsd().sum(), single.measuredPsd().sum(), 1e-12));
}

TEST(PooledObjective, PoolingAveragesTheRecordsSpectra) {
  // Two different records: the pooled measured PSD is the mean of theirs (each record has
  // the same number of segments).
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord a = c.record(2), b = c.record(3);
  const ObjectiveOptions o;
  const FrequencyDomainObjective fa(model, a, o), fb(model, b, o), pooled(model, {&a, &b}, o);
  const Eigen::MatrixXd mean = 0.5 * (fa.measuredPsd() + fb.measuredPsd());
  EXPECT_LT((pooled.measuredPsd() - mean).norm(), 1e-12 * mean.norm());
}

TEST(PooledObjective, RecordsOfDifferentSampleRatesAreRefusedNamingBoth) {
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord a = c.record(2);
  SubstructureRecord b = c.record(3);
  b.label = "slow";
  b.sampleRate = 1000.0;
  try {
    const FrequencyDomainObjective pooled(model, {&a, &b}, ObjectiveOptions{});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("slow"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("one sample rate"), std::string::npos) << e.what();
  }
}

TEST(PooledIdentification, RecoversSupportKrFromTwoNoiseFreeRecordsInBothDomains) {
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord a = c.record(7), b = c.record(8);
  const std::vector<Unknown> unk = {{"support_kr", 275.0, 1100.0}, {"alpha", 0.0, 20.0}, {"beta", 0.0, 2e-5}};
  IdentifyOptions o;
  o.objective.skipSeconds = 1.0;  // as NoiseFreeRecordRecoversSupportKrInBothDomains
  o.ga.runs = 3;
  o.ga.generations = 20;
  o.ga.seed = 11;
  for (Domain d : {Domain::Time, Domain::Frequency}) {
    o.domain = d;
    const RecordIdentification r = identifyRecords(model, {&a, &b}, c.truth, unk, o);
    EXPECT_EQ(r.label, a.label + "+" + b.label);
    EXPECT_NEAR(r.parameters.supportKr, c.truth.supportKr, 0.005 * c.truth.supportKr) << (d == Domain::Time ? "time" : "frequency");
  }
}
