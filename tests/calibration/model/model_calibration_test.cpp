// Model calibration (issue 5): a synthetic 1:210 rig with a known joint stiffness
// (1e4 N m/rad per physical leg at both ends of every leg). The "measurements" are made
// here, independently of calibration/model: the sway stiffness by this file's own K
// solve with the supports blocked (as tests/core/static_sway_test.cpp) and checked
// against 12EI/L^3 / (1 + 6EI/(kj L)), the frequencies by core's modal analysis.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "calibration/model/model_calibration.h"
#include "calibration/model/model_forward.h"
#include "calibration/model/session_calibration.h"
#include "calibration/static/leg_calibration.h"
#include "core/analysis/frequency_response.h"
#include "core/analysis/modal.h"
#include "core/model/builtin_rigs.h"
#include "core/model/frame_model.h"
#include "core/session/session.h"
#include "core/util/atomic_file.h"
#include "core/util/rng.h"
#include "support/expect_close.h"

using namespace spud;
using namespace spud::cal;
namespace fs = std::filesystem;

namespace {

constexpr double kJoint = 1.0e4;  // N m/rad per physical leg, the truth

RigSpec baseRig() {
  RigSpec r = labRig1to210();
  r.maxElementLength = 0.04;  // coarser mesh: the test runs many calibrations
  return r;
}

RigSpec trueRig() {
  RigSpec r = baseRig();
  for (LegSpec& l : r.legs) l.joints = {kJoint * l.multiplicity, kJoint * l.multiplicity};
  return r;
}

// Independent "measurement" of the leg sway test: supports blocked, unit hull force.
double measuredSway(RigSpec r) {
  for (LegSpec& l : r.legs) l.support = {std::nullopt, std::nullopt, std::nullopt, "blocked"};
  const FrameModel m = buildFrameModel(r);
  const Eigen::VectorXd u = m.K().llt().solve(forcePattern(m, Location::hull()));
  return 1.0 / m.selector(Location::hull(), Component::U).dot(u);
}

double measuredFundamental(const RigSpec& r) { return modalAnalysis(buildFrameModel(r)).frequencyHz()[0]; }

ModelCalibrationOptions options(const std::string& params) {
  ModelCalibrationOptions o;
  o.parameters = parseRigParameters(params, "--parameters");
  return o;
}

fs::path tempDir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("spudlab-calmodel-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(ModelForward, BlockedSwayMatchesTheJointCompliantFormula) {
  RigSpec r = trueRig();
  r.geometricStiffness = false;
  for (LegSpec& l : r.legs) {
    l.A *= 1e4;  // inextensible legs: the rigid hull cannot rotate
    l.density /= 1e4;
  }
  const double EI = r.legs[0].E * r.legs[0].I, L = r.legs[0].length;
  const double formula = 3.0 * 12.0 * EI / (L * L * L) / (1.0 + 6.0 * EI / (kJoint * L));
  EXPECT_TRUE(test::relClose(blockedSwayStiffness(r), formula, 0.01));
  EXPECT_TRUE(test::relClose(blockedSwayStiffness(r), measuredSway(r), 1e-10));
}

// Blocking the support springs clamps the pivots' rotation but not their translation: a
// pivot on a horizontal spring kx adds its compliance in series with its leg's, so three
// equal legs give 3 / (3 / k0 + 1 / kx).
TEST(ModelForward, BlockedSwayKeepsThePivotsTranslationalSprings) {
  RigSpec r = trueRig();
  r.geometricStiffness = false;
  for (LegSpec& l : r.legs) {
    l.A *= 1e4;
    l.density /= 1e4;
  }
  const double k0 = blockedSwayStiffness(r), kx = 2e5;  // N/m per physical leg
  for (LegSpec& l : r.legs) l.support.kx = kx * l.multiplicity;
  EXPECT_TRUE(test::relClose(blockedSwayStiffness(r), 3.0 / (3.0 / k0 + 1.0 / kx), 1e-6));
}

TEST(ModelCalibration, RecoversTheJointStiffnessFromNoiseFreeStaticAndModalData) {
  const RigSpec truth = trueRig();
  CalibrationMeasurements m;
  m.sway = SwayMeasurement{measuredSway(truth), 0.01 * measuredSway(truth), "synthetic"};
  m.frequencies.push_back({measuredFundamental(truth), 0.02, 0, false, "synthetic"});
  ModelCalibrationOptions o = options("joint_kr,hull_mass");
  o.initial = {2000.0, 7.0};  // far from the truth (1e4, 8.4)
  const ModelCalibration c = calibrateModel(baseRig(), m, o);
  ASSERT_EQ(c.parameters.size(), 2u);
  EXPECT_TRUE(test::relClose(c.parameters[0].value, kJoint, 0.02));
  EXPECT_TRUE(test::relClose(c.parameters[1].value, 8.4, 0.02));
  EXPECT_LT(std::abs(c.parameters[0].value / kJoint - 1.0), 1e-4) << "noise-free data: essentially exact";
  EXPECT_GT(c.parameters[0].stdError, 0.0);
  EXPECT_TRUE(c.after.identifiable());
  EXPECT_LT(c.chi2After, 1e-6);
  EXPECT_GT(c.chi2Before, 1.0);
  // The calibrated rig carries the joint on every leg, times its multiplicity.
  EXPECT_TRUE(test::relClose(*c.calibratedRig.legs[1].joints.hullKr, 2.0 * c.parameters[0].value, 1e-12));
  EXPECT_TRUE(test::relClose(blockedSwayStiffness(c.calibratedRig), m.sway->stiffness, 1e-6));
  std::printf("noise-free: joint_kr %.6g (error %.2e), hull_mass %.6g, condition %.3g, %d iterations\n",
              c.parameters[0].value, c.parameters[0].value / kJoint - 1.0, c.parameters[1].value,
              c.after.conditionNumber, c.iterations);
}

TEST(ModelCalibration, StatedUncertaintyCoversTheTruthOverSeededNoisyTrials) {
  const RigSpec truth = trueRig(), base = baseRig();
  const double k0 = measuredSway(truth), f0 = measuredFundamental(truth);
  const double sk = 0.01 * k0, sf = 0.02;  // 1% on the sway stiffness, 0.02 Hz on the frequency
  ModelCalibrationOptions o = options("joint_kr,hull_mass");
  const int trials = 40;
  int within1 = 0, within95 = 0;
  Rng rng(20240605);
  for (int t = 0; t < trials; ++t) {
    CalibrationMeasurements m;
    m.sway = SwayMeasurement{k0 + sk * rng.normal(), sk, "noisy"};
    m.frequencies.push_back({f0 + sf * rng.normal(), sf, 1, false, "noisy"});
    const ModelCalibration c = calibrateModel(base, m, o);
    const auto& e = c.parameters[0];
    within1 += std::abs(e.value - kJoint) <= e.stdError ? 1 : 0;
    within95 += (e.lower95 <= kJoint && kJoint <= e.upper95) ? 1 : 0;
  }
  std::printf("coverage over %d trials: within 1 SE %d (%.0f%%), in the 95%% interval %d (%.0f%%)\n", trials, within1,
              100.0 * within1 / trials, within95, 100.0 * within95 / trials);
  // Binomial(40, 0.683) has sd 2.9 trials; (40, 0.95) has sd 1.4.
  EXPECT_GE(within1, 20);
  EXPECT_LE(within1, 36);
  EXPECT_GE(within95, 35);
}

TEST(ModelCalibration, RefusesHullAgainstSupportJointsFromTheStaticTestAlone) {
  const RigSpec truth = trueRig();
  CalibrationMeasurements m;
  m.sway = SwayMeasurement{measuredSway(truth), 0.01 * measuredSway(truth), "synthetic"};
  const ModelCalibrationOptions o = options("joint_hull_kr,joint_support_kr");
  try {
    calibrateModel(baseRig(), m, o);
    FAIL() << "an unidentifiable pair was calibrated";
  } catch (const UnidentifiableError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("joint_hull_kr"), std::string::npos) << w;
    EXPECT_NE(w.find("joint_support_kr"), std::string::npos) << w;
    EXPECT_NE(w.find("separate"), std::string::npos) << w;
    EXPECT_FALSE(e.report().identifiable());
    ASSERT_FALSE(e.report().weak.empty());
    // The blocked static test weights both ends alike: the weak combination is their difference.
    const auto& d = e.report().weak.front().direction;
    EXPECT_LT(d[0] * d[1], 0.0);
    ASSERT_FALSE(e.report().weak.front().suggestions.empty());
    std::printf("refusal:\n%s\n", w.c_str());
  }
}

TEST(ModelCalibration, RefusesASupportSpringTheBlockedStaticTestCannotSee) {
  CalibrationMeasurements m;
  m.sway = SwayMeasurement{50.0e3, 500.0, "--sway"};
  try {
    calibrateModel(baseRig(), m, options("support_kr"));
    FAIL() << "support_kr was calibrated from a test with the supports blocked";
  } catch (const UnidentifiableError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("no measurement is sensitive to support_kr"), std::string::npos) << w;
    EXPECT_NE(w.find("natural frequency of mode 1"), std::string::npos) << w;
  }
  // With the fundamental frequency it is seen.
  m.frequencies.push_back({measuredFundamental(baseRig()), 0.02, 1, false, "f"});
  const Identifiability id = analyseIdentifiability(baseRig(), m, options("support_kr"));
  EXPECT_TRUE(id.identifiable());
}

TEST(ModelCalibration, BadInputGivesClearErrors) {
  auto throwsWith = [](auto f, const std::string& part) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what()).find(part) != std::string::npos ? ::testing::AssertionSuccess()
                                                                  : ::testing::AssertionFailure() << e.what();
    }
    return ::testing::AssertionFailure() << "no InputError";
  };
  EXPECT_TRUE(throwsWith([] { parseRigParameters("joint_kr,EI", "--parameters"); }, "unknown parameter 'EI'"));
  EXPECT_TRUE(throwsWith([] { parseRigParameters("hull_mass,hull_mass", "--parameters"); }, "listed twice"));
  EXPECT_TRUE(throwsWith([] { parseRigParameters("joint_kr,joint_hull_kr", "--parameters"); }, "same springs"));
  EXPECT_TRUE(throwsWith([] { parseRigParameters("", "--parameters"); }, "--parameters"));
  EXPECT_TRUE(throwsWith([] { parseMeasured("50900", "--sway", false); }, "VALUE+-SE"));
  EXPECT_TRUE(throwsWith([] { parseMeasured("5x+-3", "--sway", false); }, "not a number"));
  EXPECT_TRUE(throwsWith([] { parseMeasured("50900+-0", "--sway", false); }, "uncertainty must be positive"));
  EXPECT_TRUE(throwsWith([] { parseMeasured("-5+-1", "--sway", false); }, "must be positive"));
  EXPECT_TRUE(throwsWith([] { parseMeasured("50+-1@2", "--sway", false); }, "frequency only"));
  EXPECT_TRUE(throwsWith([] { parseFrequencies("8.7+-0.1@0", "--frequency"); }, "mode number"));
  const MeasuredText ok = parseMeasured(" 8.78 +- 0.03 @1", "--frequency", true);
  EXPECT_EQ(ok.value, 8.78);
  EXPECT_EQ(ok.stdError, 0.03);
  EXPECT_EQ(ok.mode, 1);

  CalibrationMeasurements none;
  EXPECT_TRUE(throwsWith([&] { calibrateModel(baseRig(), none, options("joint_kr")); }, "no measurement"));
  CalibrationMeasurements far;
  far.frequencies.push_back({60.0, 0.1, 0, false, "--frequency 60+-0.1"});
  EXPECT_TRUE(throwsWith([&] { calibrateModel(baseRig(), far, options("hull_mass")); }, "matches no model mode"));
  CalibrationMeasurements zeroSe;
  zeroSe.sway = SwayMeasurement{50e3, 0.0, "--sway"};
  EXPECT_TRUE(throwsWith([&] { calibrateModel(baseRig(), zeroSe, options("joint_kr")); }, "standard uncertainty"));
  CalibrationMeasurements sway;
  sway.sway = SwayMeasurement{50e3, 500.0, "--sway"};
  RigSpec rigid = baseRig();
  rigid.legs[0].support.kr.reset();
  EXPECT_TRUE(throwsWith([&] { calibrateModel(rigid, sway, options("support_kr")); }, "rig.legs[0].support.kr"));
}

TEST(ModelCalibration, WritesANewRevisionAndKeepsTheOriginal) {
  const fs::path dir = tempDir("rev");
  fs::copy_file(test::resourcePath("sessions/default/session.json"), dir / "session.json");
  Session s = readSession(dir);
  s.rig.maxElementLength = 0.04;
  writeSession(s, dir);
  ASSERT_FALSE(s.channels.empty());
  const std::string original = readFile(dir / "session.json");

  const RigSpec truth = [&] {
    RigSpec r = s.rig;
    for (LegSpec& l : r.legs) l.joints = {kJoint * l.multiplicity, kJoint * l.multiplicity};
    return r;
  }();
  CalibrationMeasurements m;
  m.sway = SwayMeasurement{measuredSway(truth), 0.01 * measuredSway(truth), "synthetic"};
  const Session read = readSession(dir);
  const ModelCalibration c = calibrateModel(read.rig, m, options("joint_kr"));
  const RevisionWritten w = writeCalibratedRevision(read, c, calibrationJson(c));
  EXPECT_EQ(w.revision, 1);
  ASSERT_TRUE(fs::exists(dir / "revisions/session-0.json"));
  EXPECT_EQ(readFile(dir / "revisions/session-0.json"), original);
  const Session next = readSession(dir);
  EXPECT_EQ(next.raw["revision"]["number"], 1);
  EXPECT_EQ(next.raw["revision"]["previous"], "revisions/session-0.json");
  EXPECT_TRUE(next.raw["calibration"]["parameters"][0]["name"] == "joint_kr");
  ASSERT_TRUE(next.rig.legs[0].joints.hullKr.has_value());
  EXPECT_TRUE(test::relClose(*next.rig.legs[0].joints.hullKr, kJoint, 0.02));
  EXPECT_EQ(next.channels.size(), s.channels.size());  // the rest of the session is kept
  // The old manifest still reads as the uncalibrated rig.
  const Session old = parseSession(nlohmann::json::parse(readFile(dir / "revisions/session-0.json")), "session-0.json");
  EXPECT_FALSE(old.rig.legs[0].joints.hullKr.has_value());

  // A second calibration keeps revision 1; a foreign file where revision 1 would go is refused.
  const std::string rev1 = readFile(dir / "session.json");
  writeFileAtomically(dir / "revisions/session-1.json", "{}\n");
  EXPECT_THROW(writeCalibratedRevision(next, c, calibrationJson(c)), InputError);
  EXPECT_EQ(readFile(dir / "session.json"), rev1);
  fs::remove(dir / "revisions/session-1.json");
  EXPECT_EQ(writeCalibratedRevision(next, c, calibrationJson(c)).revision, 2);
  EXPECT_EQ(readFile(dir / "revisions/session-1.json"), rev1);
  fs::remove_all(dir);
}

TEST(ModelCalibration, SessionLegsFileGivesTheChosenSwayEstimate) {
  const fs::path dir = tempDir("legs");
  Session s = builtinSession("lab-1to210");
  fs::create_directories(dir / "static");
  fs::copy_file(test::resourcePath("static/thesis-table-5.4-legs-means.csv"), dir / "static/legs.csv");
  nlohmann::json raw = nlohmann::json::object();
  raw["static_tests"] = {{"legs", {{"file", "static/legs.csv"}, {"gravity", 9.81}}}};
  s.raw = raw;
  writeSession(s, dir);
  const SessionMeasurements sm = measurementsFromSession(readSession(dir));
  ASSERT_TRUE(sm.measurements.sway.has_value());
  const LegCalibration lc =
      calibrateLegs(readLegsCsv(dir / "static/legs.csv"), LegCalibrationOptions{}, "legs.csv");
  EXPECT_DOUBLE_EQ(sm.measurements.sway->stiffness, lc.estimate(lc.chosen).fit.slope.value);
  EXPECT_DOUBLE_EQ(sm.measurements.sway->stdError, lc.estimate(lc.chosen).fit.slope.stdError);
  EXPECT_TRUE(sm.measurements.frequencies.empty());
  fs::remove_all(dir);
}

TEST(ModelCalibration, ChiSquareSurvivalMatchesKnownValues) {
  EXPECT_NEAR(chiSquareSurvival(3.841459, 1), 0.05, 1e-6);
  EXPECT_NEAR(chiSquareSurvival(18.307038, 10), 0.05, 1e-6);
  EXPECT_NEAR(chiSquareSurvival(2.0, 2), std::exp(-1.0), 1e-12);
}
