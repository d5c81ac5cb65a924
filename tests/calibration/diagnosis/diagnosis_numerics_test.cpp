// Issue 10: a diagnosis fit that stops at its iteration limit is reported, with the fixity
// it stopped at, in the report's warnings (baseline fits) and in the candidate's warnings, instead of
// passing as a converged result; with the normal limit the demo's fits all converge.
#include <gtest/gtest.h>

#include <string>

#include "calibration/diagnosis/diagnosis.h"
#include "core/session/session.h"
#include "support/expect_close.h"

namespace spud::diag {
namespace {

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

}  // namespace
}  // namespace spud::diag
