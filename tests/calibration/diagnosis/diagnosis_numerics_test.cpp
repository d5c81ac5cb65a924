// Issue 10: a diagnosis fit that stops at its iteration limit is reported, with the fixity
// it stopped at, in the report's warnings (baseline fits) and in the candidate's warnings, instead of
// passing as a converged result; with the normal limit the demo's fits all converge.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "calibration/diagnosis/diagnosis.h"
#include "calibration/diagnosis/diagnosis_internal.h"
#include "core/session/session.h"
#include "support/cli_run.h"
#include "support/expect_close.h"

namespace spud::diag {
namespace {

namespace fs = std::filesystem;

int mentions(const std::vector<std::string>& lines, const std::string& text) {
  int n = 0;
  for (const std::string& l : lines) n += l.find(text) != std::string::npos;
  return n;
}

TEST(DiagnosisNumerics, AFitStoppedAtItsIterationLimitIsReported) {
  const Session s = readSession(test::resourcePath("sessions/demo"));
  DiagnosisOptions o;
  o.records = {"F1", "F2"};
  o.folds = 2;
  o.effects = "sensor_dynamics";
  o.fitIterations = 1;  // too few for Levenberg-Marquardt from the session's start
  const DiagnosisReport cut = diagnose(s, o);
  EXPECT_GE(mentions(cut.warnings, "baseline, every record: the fit stopped after 1 iterations without converging (support_kr = "), 1);
  ASSERT_FALSE(cut.candidates.empty());
  EXPECT_GE(mentions(cut.candidates.front().warnings, "stopped after 1 iterations without converging"), 1);
  EXPECT_EQ(cut.allWarnings().size(), cut.warnings.size() + cut.candidates.front().warnings.size());

  o.fitIterations = 30;
  const DiagnosisReport full = diagnose(s, o);
  EXPECT_TRUE(full.allWarnings().empty()) << full.allWarnings().front();
  for (const CandidateResult& c : full.candidates) EXPECT_TRUE(c.warnings.empty()) << c.name() << ": " << c.warnings.front();
  o.fitIterations = 0;
  EXPECT_THROW(diagnose(s, o), InputError);
}

// The shift the location's support-pivot clause quotes is the fixity stage's own threshold:
// just above it the stage is significant, just below it is not (either sign).
TEST(DiagnosisNumerics, TheSmallestFlaggedFixityShiftIsTheFixityStagesThreshold) {
  detail::StageData d;
  d.springKr = std::make_pair(550.0, 2.0);
  const double krSe = 2.5, zSig = 3.0;
  const double shift = detail::smallestFlaggedFixityShift(krSe, d, zSig);
  // One measurement: chi-square survival 1e-3 at r^2 = 10.83 binds before z = 3 (r^2 = 5.24).
  EXPECT_NEAR(shift / detail::fixityUncertainty(krSe, d), std::sqrt(10.828), 1e-3);
  for (const double sign : {-1.0, 1.0}) {
    EXPECT_TRUE(detail::fixityStage(550.0 + sign * 1.001 * shift, krSe, d, zSig).significant);
    EXPECT_FALSE(detail::fixityStage(550.0 + sign * 0.999 * shift, krSe, d, zSig).significant);
  }
  d.springKr.reset();
  EXPECT_EQ(detail::smallestFlaggedFixityShift(krSe, d, zSig), 0.0);
}

// The verdict's rule: a hypothesis counts as closing a stage only for a stage that disagreed
// in the baseline and is no longer open; lowering the total while every such stage stays
// open, or "closing" a stage that was at its floor already, does not count.
TEST(DiagnosisNumerics, AHypothesisClosesAStageOnlyWhenADisagreeingStageIsNoLongerOpen) {
  std::vector<StageGap> stages(3);
  stages[0].stage = "static", stages[0].significant = false;
  stages[1].stage = "impact", stages[1].significant = true;
  stages[2].stage = "dynamic", stages[2].significant = true;
  CandidateResult c;
  c.openAfter = {"impact", "dynamic"};
  EXPECT_FALSE(detail::closesAStage(c, stages));
  c.openAfter = {"dynamic"};
  EXPECT_TRUE(detail::closesAStage(c, stages));
  c.openAfter = {"static", "impact", "dynamic"};  // opened the static stage, closed nothing
  EXPECT_FALSE(detail::closesAStage(c, stages));
  c.openAfter = {};
  EXPECT_TRUE(detail::closesAStage(c, stages));
  stages[1].significant = stages[2].significant = false;  // no gap: nothing to close
  EXPECT_FALSE(detail::closesAStage(c, stages));
}

// A rig effect's standard error is the width of its own chi-square well: moving the fitted
// value by one standard error raises the static and impact stages' chi-square by the
// reduced chi-square (the errors' widening), checked by evaluating the stages there, not
// from the slopes the error came from. An effect those measurements do not see has none.
TEST(DiagnosisNumerics, ARigEffectsStandardErrorIsTheWidthOfItsChiSquareWell) {
  const Session s = readSession(test::resourcePath("sessions/demo"));
  std::vector<std::string> notes;
  const detail::StageData d = detail::stageData(s, notes);
  const Library lib = candidateLibrary(s, "leg_hull_joint,sensor_mass");
  ASSERT_EQ(lib.candidates.size(), 2u);
  const Candidate& joint = lib.candidates[0];
  const std::vector<Stage> on{Stage::Static, Stage::Impact};
  auto chi2 = [&](double v, long* count = nullptr) {
    const RigSpec rig = detail::rigWith(s, {{&joint, v}});
    double sum = 0.0;
    long n = 0;
    for (Stage st : on)
      for (double r : detail::residualsOf(st, rig, d).r) sum += r * r, ++n;
    if (count) *count = n;
    return sum;
  };
  const double v = detail::fitRigEffect(s, joint, on, d);
  const double se = detail::rigEffectStdErrors(s, {&joint}, {v}, on, d, {}).at(0);
  ASSERT_TRUE(std::isfinite(se) && se > 0.0) << se;
  long n = 0;
  const double best = chi2(v, &n);
  const double birge = std::max(1.0, best / static_cast<double>(n - 1));
  for (const double sign : {-1.0, 1.0}) {
    const double rise = chi2(v + sign * se) - best;
    EXPECT_NEAR(rise / birge, 1.0, 0.2) << "joint " << v << " +- " << se << " N m/rad, chi2 " << best << " over " << n;
  }
  // The static tests alone do not see a sensor's mass.
  const Candidate& mass = lib.candidates[1];
  EXPECT_TRUE(std::isinf(detail::rigEffectStdErrors(s, {&mass}, {0.01}, {Stage::Static}, d, {}).at(0)));
}

// A soft hull joint (3000 N m/rad) with 24 g sensor blocks: both lower the leg modes, so the
// static and impact measurements leave a narrow valley between the two. The pair's rig fit
// reaches the virtual lab's truth (coordinate descent alone stopped at a joint of 220 N m/rad
// and no sensor mass, chi-square 6.7e5 against the truth's 10.6).
TEST(DiagnosisNumerics, TwoRigEffectsThatMoveTheSameModesAreFittedTogether) {
  const fs::path dir = test::processTempDir("diagnosis-rigpair-valley");
  std::ofstream(dir / "case.json") << R"({"name": "valley", "seed": 2, "noise_percent": 5.0, "scope": {"points": 4000},
    "shaker": {"records": 1, "seed": 2}, "impact": {"records": 1},
    "effects": {"leg_hull_joint": {"kr": 3000.0}, "sensor_mass": {"masses": [{"at": {"leg": 0, "height": 0.46}, "mass": 0.024},
      {"at": {"leg": 0, "height": 0.286}, "mass": 0.024}, {"at": {"leg": 0, "height": 0.143}, "mass": 0.024}]}}})";
  const test::CliRun g = test::runCli("vlab " + (dir / "case.json").string() + " --out " + (dir / "s").string() + " --truth " +
                                      (dir / "truth.json").string() + " --force");
  ASSERT_EQ(g.rc, 0) << g.out;
  const Session s = readSession(dir / "s");
  std::vector<std::string> notes;
  const detail::StageData d = detail::stageData(s, notes);
  const Library lib = candidateLibrary(s, "leg_hull_joint,sensor_mass");
  ASSERT_EQ(lib.candidates.size(), 2u);
  const Candidate &joint = lib.candidates[0], &mass = lib.candidates[1];
  const std::vector<Stage> on{Stage::Static, Stage::Impact};
  auto chi2 = [&](double kj, double m) {
    const RigSpec rig = detail::rigWith(s, {{&joint, kj}, {&mass, m}});
    double sum = 0.0;
    for (Stage st : on)
      for (double r : detail::residualsOf(st, rig, d).r) sum += r * r;
    return sum;
  };
  const std::vector<double> v = detail::fitRigEffects(s, {&joint, &mass}, on, d, std::nullopt, {});
  EXPECT_NEAR(v[0], 3000.0, 0.05 * 3000.0);
  EXPECT_NEAR(v[1], 0.024, 0.05 * 0.024);
  EXPECT_LE(chi2(v[0], v[1]), chi2(3000.0, 0.024));  // at least as good as the truth: the valley's floor
  // Leaving one measurement out starts from the full fit and stays in its well.
  const std::vector<double> loo = detail::fitRigEffects(s, {&joint, &mass}, on, d, detail::Measurement{Stage::Static, 0}, {}, &v);
  EXPECT_NEAR(loo[0], v[0], 0.05 * v[0]);
  EXPECT_NEAR(loo[1], v[1], 0.05 * v[1]);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace spud::diag
