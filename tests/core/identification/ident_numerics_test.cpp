// Issue 10, numerics of the identification: a search in which nothing can be evaluated, a
// result at a search bound and a local refinement that does not converge are each
// reported with the parameter values involved instead of passing as a plain result.
#include <gtest/gtest.h>

#include "core/util/error.h"
#include "ident_fixture.h"

using namespace spud;
using namespace spud::ident;
using spud::test::lab;

namespace {

IdentifyOptions quick() {
  IdentifyOptions o;
  o.domain = Domain::Frequency;
  o.objective.skipSeconds = 1.0;
  o.ga.runs = 1;
  o.ga.generations = 5;
  o.ga.seed = 3;
  return o;
}

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
  for (const std::string& w : warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& warnings) {
  std::string s;
  for (const std::string& w : warnings) s += w + "\n";
  return s;
}

TEST(IdentificationNumerics, ASearchInWhichNothingCanBeEvaluatedSaysWhyInsteadOfReturningAResult) {
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord rec = c.record(1);
  SubstructureParameters start = c.truth;
  start.beta = -2e-6;  // a hand-edited damping the model refuses at every support_kr
  try {
    identifyRecord(model, rec, start, {{"support_kr", 275.0, 1100.0}}, quick());
    FAIL() << "a search with no evaluable point must not return a result";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(rec.label + ": no parameter set inside the search limits could be evaluated"), std::string::npos) << m;
    EXPECT_NE(m.find("support_kr = "), std::string::npos) << m;
    EXPECT_NE(m.find("Rayleigh alpha and beta must be >= 0"), std::string::npos) << m;
  }
}

TEST(IdentificationNumerics, AResultAtASearchBoundIsFlaggedWithItsValueAndTheBounds) {
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  // The truth (550 N m/rad) lies above the bounds: the search ends at the upper one.
  const RecordIdentification r = identifyRecord(model, c.record(2), c.truth, {{"support_kr", 275.0, 400.0}}, quick());
  ASSERT_EQ(r.atBound, std::vector<std::string>{"support_kr"});
  EXPECT_NEAR(r.parameters.supportKr, 400.0, 2.0);
  EXPECT_TRUE(mentions(r.warnings, "support_kr = 4")) << joined(r.warnings);
  EXPECT_TRUE(mentions(r.warnings, "ended at its upper search bound (275 to 400)")) << joined(r.warnings);
}

TEST(IdentificationNumerics, ADampingTermAtZeroIsReportedAsThePhysicalLimitNotASearchLimit) {
  // beta held at twice the truth damps the 448 Hz mode more than the record shows, so the
  // fit wants a negative alpha and stops at zero. That bound is physics: the warning must
  // not suggest the optimum lies beyond it.
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  SubstructureParameters start = c.truth;
  start.beta = 2 * c.truth.beta;
  const RecordIdentification r =
      identifyRecord(model, c.record(4), start, {{"support_kr", 275.0, 1100.0}, {"alpha", 0.0, 20.0}}, quick());
  ASSERT_EQ(r.atBound, std::vector<std::string>{"alpha"}) << joined(r.warnings);
  EXPECT_TRUE(mentions(r.warnings, "ended at zero, its physical lower limit (search 0 to 20)")) << joined(r.warnings);
  EXPECT_FALSE(mentions(r.warnings, "the optimum may lie outside")) << joined(r.warnings);
}

TEST(IdentificationNumerics, ALocalRefinementThatDoesNotConvergeIsReportedAndTheSearchBestKept) {
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  IdentifyOptions o = quick();
  o.polishIterations = 1;  // Levenberg-Marquardt cannot converge in one step from a 5-generation search
  const std::vector<Unknown> unk = {{"support_kr", 275.0, 1100.0}, {"alpha", 0.0, 20.0}, {"beta", 0.0, 2e-5}};
  const RecordIdentification r = identifyRecord(model, c.record(3), c.truth, unk, o);
  EXPECT_FALSE(r.polished) << r.polishMessage;
  EXPECT_TRUE(mentions(r.warnings, "the local refinement did not converge")) << joined(r.warnings);
  EXPECT_TRUE(mentions(r.warnings, "the global search's best is kept, support_kr = ")) << joined(r.warnings);
  // With its normal budget the same refinement converges and says nothing.
  o.polishIterations = 50;
  const RecordIdentification full = identifyRecord(model, c.record(3), c.truth, unk, o);
  EXPECT_TRUE(full.polished) << full.polishMessage;
  EXPECT_FALSE(mentions(full.warnings, "did not converge")) << joined(full.warnings);
}

TEST(IdentificationNumerics, TheRefinementConvergesWhenDampingEndsOnItsZeroBound) {
  // A record of an undamped-by-alpha rig: the optimum's alpha lies on its bound 0, where a
  // difference stepping outside would ask the model for a negative damping, which it
  // refuses. The local refinement must still converge, and must not move alpha below 0.
  const auto& c = lab();
  RigSpec rig = c.session.rig;
  rig.damping.alpha = 0.0;
  const FrameModel m = buildFrameModel(rig, c.stations);
  SyntheticRecordOptions so;
  so.seed = 5;
  const SubstructureRecord rec = synthesizeRecord(m, structuralMatrices(m), 0, 0.428, c.internal, so);
  const ReducedSubstructure model(m, 0, 0.428, c.internal);
  const std::vector<Unknown> unk = {{"support_kr", 275.0, 1100.0}, {"alpha", 0.0, 20.0}, {"beta", 0.0, 2e-5}};
  IdentifyOptions o = quick();
  o.domain = Domain::Time;
  o.ga.generations = 1;
  // The search starts from the truth, so the refinement starts on the bound itself (on the
  // virtual lab's quantised records converged searches ended 1e-10 to 3e-7 1/s from it).
  const SubstructureParameters truth{c.truth.supportKr, 0.0, rig.damping.beta};
  o.startFrom = {truth};
  const RecordIdentification r = identifyRecord(model, rec, truth, unk, o);
  EXPECT_TRUE(r.polished) << r.polishMessage << "\n" << joined(r.warnings);
  EXPECT_GE(r.parameters.alpha, 0.0);
  EXPECT_LT(r.parameters.alpha, 0.01);
  EXPECT_NEAR(r.parameters.supportKr, truth.supportKr, 0.005 * truth.supportKr);
}

}  // namespace
