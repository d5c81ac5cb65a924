// spudlab-cli calibrate model: JSON report (parameters with standard errors, residuals
// before and after, identifiability), the new revision beside the kept original, the
// refusal of an unidentifiable pair, and bad options.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "support/cli_run.h"
#include "support/expect_close.h"

namespace {
namespace fs = std::filesystem;

using spud::test::CliRun;
using spud::test::slurp;
CliRun cli(const std::string& args, const std::string& errFile = "/dev/null") { return spud::test::runCli(args, errFile); }

// The default session with the thesis's Table 5.4 as its leg sway test.
fs::path makeSession(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("spudlab-calmodel-cli-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d / "static");
  fs::copy_file(spud::test::resourcePath("static/thesis-table-5.4-legs-means.csv"), d / "static/legs.csv");
  auto j = nlohmann::json::parse(slurp(spud::test::resourcePath("sessions/default/session.json")));
  j["static_tests"] = {{"legs", {{"file", "static/legs.csv"}, {"gravity", 9.81}}}};
  j["rig"]["max_element_length"] = 0.04;
  std::ofstream(d / "session.json") << j.dump(2) << "\n";
  return d;
}

}  // namespace

TEST(CalibrateModelCli, JointStiffnessFromTheSessionLegTestWritesRevisionOne) {
  const fs::path d = makeSession("ok");
  const std::string original = slurp(d / "session.json");
  const CliRun r = cli("calibrate model " + d.string() + " --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["parameters"].size(), 1u);
  EXPECT_EQ(j["parameters"][0]["name"], "joint_kr");
  EXPECT_GT(j["parameters"][0]["std_error"].get<double>(), 0.0);
  ASSERT_EQ(j["residuals"].size(), 1u);
  const auto& res = j["residuals"][0];
  EXPECT_NEAR(res["measured"].get<double>(), 50.9e3, 0.1e3);  // the leg fit through the origin
  EXPECT_GT(std::abs(res["normalized_before"].get<double>()), 5.0);
  EXPECT_LT(std::abs(res["normalized_after"].get<double>()), 1e-3);
  EXPECT_TRUE(j["identifiability"]["identifiable"].get<bool>());
  EXPECT_EQ(j["written"], true);
  EXPECT_EQ(j["revision"], 1);
  EXPECT_EQ(slurp(d / "revisions/session-0.json"), original);
  const auto now = nlohmann::json::parse(slurp(d / "session.json"));
  EXPECT_EQ(now["revision"]["number"], 1);
  EXPECT_TRUE(spud::test::relClose(now["rig"]["legs"][0]["joints"]["hull_kr"].get<double>(),
                                   j["parameters"][0]["value"].get<double>(), 1e-12));
  EXPECT_EQ(now["calibration"]["parameters"][0]["name"], "joint_kr");
  fs::remove_all(d);
}

TEST(CalibrateModelCli, OptionsOverrideTheSessionAndDryRunWritesNothing) {
  const fs::path d = makeSession("dry");
  const std::string original = slurp(d / "session.json");
  const CliRun r = cli("calibrate model " + d.string() +
                       " --parameters joint_kr,hull_mass --sway 50000+-500 --frequency 7.0+-0.02@1 --dry-run --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["parameters"].size(), 2u);
  EXPECT_EQ(j["residuals"][0]["source"], "--sway");
  EXPECT_EQ(j["residuals"][1]["mode"], 1);
  EXPECT_EQ(j["written"], false);
  EXPECT_EQ(slurp(d / "session.json"), original);
  EXPECT_FALSE(fs::exists(d / "revisions"));
  fs::remove_all(d);
}

TEST(CalibrateModelCli, RefusesHullAgainstSupportJointsAndKeepsTheSession) {
  const fs::path d = makeSession("refuse");
  const std::string original = slurp(d / "session.json");
  const CliRun r = cli("calibrate model " + d.string() + " --parameters joint_hull_kr,joint_support_kr --json");
  EXPECT_EQ(r.rc, 1);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["refused"], true);
  EXPECT_NE(j["message"].get<std::string>().find("separate"), std::string::npos);
  EXPECT_FALSE(j["identifiability"]["identifiable"].get<bool>());
  EXPECT_EQ(slurp(d / "session.json"), original);
  fs::remove_all(d);
}

TEST(CalibrateModelCli, BadOptionsNameTheOption) {
  const fs::path d = makeSession("bad");
  const fs::path err = d / "err.txt";
  EXPECT_EQ(cli("calibrate model " + d.string() + " --sway 50000 --dry-run", err.string()).rc, 1);
  EXPECT_NE(slurp(err).find("--sway"), std::string::npos) << slurp(err);
  EXPECT_EQ(cli("calibrate model " + d.string() + " --parameters stiffness --dry-run", err.string()).rc, 1);
  EXPECT_NE(slurp(err).find("--parameters"), std::string::npos) << slurp(err);
  EXPECT_EQ(cli("calibrate model " + d.string() + " --frequency 60+-0.1 --parameters hull_mass --no-static --dry-run",
                err.string()).rc, 1);
  EXPECT_NE(slurp(err).find("matches no model mode"), std::string::npos) << slurp(err);
  EXPECT_EQ(cli("calibrate model " + (d / "missing").string(), err.string()).rc, 1);
  EXPECT_NE(cli("calibrate model", err.string()).rc, 0);
  fs::remove_all(d);
}

// Regression (demo campaign, leg_hull_joint 1e4 N m/rad hidden by the virtual lab): from the
// default start (6EI/L) the 254.8 Hz impact peak paired with the wrong mode and the fit
// stopped at 5772 N m/rad, 35-530 sigma off; re-pairing at the fitted values finds the joint.
TEST(CalibrateModelCli, DemoCampaignHiddenHullJointIsRecovered) {
  const CliRun r = cli("calibrate model " + spud::test::resourcePath("sessions/demo") + " --parameters joint_hull_kr --dry-run --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(spud::test::relClose(j["parameters"][0]["value"].get<double>(), 1.0e4, 0.01)) << r.out;
}
