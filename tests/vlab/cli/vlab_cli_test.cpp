// spudlab-cli vlab as a technician runs it (issue 7, CLI): `vlab CASE.json --out SESSION
// --truth TRUTH.json` writes a session that the CLI's session reader takes (modes, scope
// through the channel map) and a truth outside it that alone names the effects;
// `vlab --list-effects --json` is one JSON document listing every effect; a broken case
// file and a non-empty target folder are refused with a message, leaving things as they
// were. Cases are small (500 points, one shaker and one impact record: ~0.2 s a run).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/cli_run.h"

namespace spud {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::vector<std::string> kEffects = {"leg_support_joint", "leg_hull_joint",      "sensor_mass",      "sensor_dynamics",
                                           "channel_skew",      "support_translation", "support_friction", "modal_damping",
                                           "hull_mass",         "sensor_position"};

// Two effects with parameters that no nominal value shares.
constexpr const char* kCase = R"({"name": "cli test", "seed": 2, "noise_percent": 5, "scope": {"points": 500},
  "shaker": {"records": 1}, "impact": {"records": 1},
  "effects": {"leg_hull_joint": {"kr": 12345.0}, "channel_skew": {"channel": "CH5", "delay": 1.7e-4}}})";

fs::path writeFile(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// Every file below `dir` with its contents (what "untouched" compares).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    m[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? test::slurp(e.path()) : "<dir>";
  return m;
}

// Entries of `dir` whose name starts with `prefix` (the writer's temporary siblings).
int countStartingWith(const fs::path& dir, const std::string& prefix) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().rfind(prefix, 0) == 0;
  return n;
}

class VlabCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::processTempDir(std::string("vlab-cli-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    case_ = writeFile(dir_ / "case.json", kCase);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_, case_;
};

TEST_F(VlabCli, WritesASessionTheReaderTakesAndTheTruthOutsideIt) {
  const fs::path session = dir_ / "s", truthPath = dir_ / "truth.json";
  const test::CliRun r =
      test::runCli("vlab " + q(case_) + " --out " + q(session) + " --truth " + q(truthPath) + " --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  const json summary = json::parse(r.out);
  EXPECT_EQ(summary["records"], 2);  // one shaker, one impact record

  // The truth: outside the session, names the effects with their parameters.
  ASSERT_TRUE(fs::is_regular_file(truthPath));
  const json truth = json::parse(test::slurp(truthPath));
  EXPECT_EQ(truth["format"], "spudlab-vlab-truth/1");
  EXPECT_DOUBLE_EQ(truth["effects"]["leg_hull_joint"]["kr"].get<double>(), 12345.0);
  EXPECT_EQ(truth["effects"]["channel_skew"]["channel"], "CH5");
  EXPECT_DOUBLE_EQ(truth["effects"]["channel_skew"]["delay"].get<double>(), 1.7e-4);

  // The session: no file of it mentions an effect (names or parameter values), the
  // manifest's legs have no joints and CH5 no delay.
  ASSERT_TRUE(fs::is_regular_file(session / "session.json"));
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(session)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    files.push_back(fs::relative(e.path(), session).string());
    EXPECT_EQ(name.find("truth"), std::string::npos) << name;
    if (e.path().extension() == ".wav") continue;
    const std::string text = test::slurp(e.path());
    for (const std::string& eff : kEffects) EXPECT_EQ(text.find(eff), std::string::npos) << eff << " in " << name;
    if (e.path().extension() == ".json")  // (a CSV's samples may spell any number)
      for (const char* v : {"12345", "24690", "1.7e-4", "0.00017"}) EXPECT_EQ(text.find(v), std::string::npos) << v << " in " << name;
  }
  const json manifest = json::parse(test::slurp(session / "session.json"));
  EXPECT_FALSE(manifest.contains("effects"));
  for (const json& leg : manifest["rig"]["legs"])
    if (leg.contains("joints")) {
      EXPECT_TRUE(leg["joints"]["hull_kr"].is_null()) << leg.dump();
      EXPECT_TRUE(leg["joints"]["support_kr"].is_null()) << leg.dump();
    }
  for (const json& ch : manifest["channels"]) EXPECT_FALSE(ch.contains("delay")) << ch.dump();

  // The CLI's session reader: `modes` sees the manifest's rig (the hull joint lowers the
  // truth's first mode, which the session must not show).
  const test::CliRun m = test::runCli("modes " + q(session) + " --json --no-shapes");
  ASSERT_EQ(m.rc, 0) << m.out;
  const double f1 = json::parse(m.out)["complete"][0]["frequency_hz"].get<double>();
  EXPECT_NEAR(f1, truth["modes"]["nominal_complete_hz"][0].get<double>(), 1e-6 * f1);
  EXPECT_LT(truth["modes"]["complete_hz"][0].get<double>(), 0.97 * f1);
  // Every record the manifest lists imports through the session's channel map: the
  // shaker record maps every channel, the impact record the channels its test lists.
  std::vector<std::pair<std::string, std::vector<std::string>>> records;
  std::vector<std::string> all;
  for (const json& ch : manifest["channels"]) all.push_back(ch["channel"]);
  for (const json& t : manifest["dynamic_tests"]) records.emplace_back(t["record"], all);
  for (const json& t : manifest["impact_tests"]) records.emplace_back(t["record"], t["channels"].get<std::vector<std::string>>());
  ASSERT_EQ(records.size(), 2u);
  for (const auto& [rec, expected] : records) {
    EXPECT_NE(std::find(files.begin(), files.end(), rec), files.end()) << rec;
    const test::CliRun s = test::runCli("scope " + q(session / rec) + " --session " + q(session) + " --json");
    ASSERT_EQ(s.rc, 0) << rec << ": " << s.out;
    const json sj = json::parse(s.out);
    EXPECT_EQ(sj["samples"], 500) << rec;
    EXPECT_TRUE(sj["warnings"].empty()) << rec << ": " << sj["warnings"].dump();
    std::vector<std::string> mapped;
    for (const json& p : sj["physical"]) {
      mapped.push_back(p["channel"]);
      EXPECT_GT(p["rms"].get<double>(), 0.0) << rec << " " << p["channel"];
      EXPECT_EQ(p["clipped_samples"], 0) << rec << " " << p["channel"];
    }
    EXPECT_EQ(mapped, expected) << rec;
  }
}

TEST_F(VlabCli, ListEffectsJsonIsOneDocumentNamingEveryEffect) {
  const test::CliRun r = test::runCli("vlab --list-effects --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  json d;
  ASSERT_NO_THROW(d = json::parse(r.out)) << r.out;  // a second document or any text would not parse
  ASSERT_TRUE(d["effects"].is_array());
  std::vector<std::string> names;
  for (const json& e : d["effects"]) {
    names.push_back(e["name"]);
    EXPECT_FALSE(e["description"].get<std::string>().empty()) << e.dump();
    EXPECT_TRUE(e.contains("parameters")) << e.dump();
  }
  std::vector<std::string> expected = kEffects;
  std::sort(names.begin(), names.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(names, expected);
}

TEST_F(VlabCli, ABrokenCaseFileIsRefusedWithAMessageNamingIt) {
  const std::map<std::string, std::string> cases = {
      {"truncated.json", R"({"name": "broken", "scope": {"points": 500)"},
      {"noise.json", R"({"noise_percent": 200})"},
      {"unknown_effect.json", R"({"effects": {"hull_joint": {"kr": 1e4}}})"},
      {"points.json", R"({"scope": {"points": "many"}})"}};
  for (const auto& [name, text] : cases) {
    const fs::path file = writeFile(dir_ / name, text);
    const test::CliRun r =
        test::runCli("vlab " + q(file) + " --out " + q(dir_ / "out") + " --truth " + q(dir_ / "t.json"), "&1");
    EXPECT_NE(r.rc, 0) << name;
    EXPECT_NE(r.out.find(file.string()), std::string::npos) << name << ": " << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << name;
    EXPECT_FALSE(fs::exists(dir_ / "t.json")) << name;
  }
  const test::CliRun r = test::runCli("vlab " + q(dir_ / "absent.json") + " --out " + q(dir_ / "out") + " --truth " +
                                      q(dir_ / "t.json"), "&1");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.out.find((dir_ / "absent.json").string()), std::string::npos) << r.out;
}

TEST_F(VlabCli, ANonEmptyFolderIsRefusedWithoutForceAndLeftUntouched) {
  const fs::path target = dir_ / "full";
  fs::create_directories(target / "notes");
  writeFile(target / "notes" / "day1.txt", "shaker at 20 N/V\n");
  writeFile(target / "session.json", "{\"format\": \"spudlab-session/1\", \"name\": \"yesterday\"}\n");
  const auto before = snapshot(target);
  const std::string args = "vlab " + q(case_) + " --out " + q(target) + " --truth " + q(dir_ / "truth.json");
  const test::CliRun r = test::runCli(args, "&1");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.out.find("not empty"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--force"), std::string::npos) << r.out;
  EXPECT_EQ(snapshot(target), before);
  EXPECT_FALSE(fs::exists(dir_ / "truth.json"));
  EXPECT_EQ(countStartingWith(dir_, ".full"), 0);  // no temporary folder left beside it

  // The truth may not go inside the session either.
  const test::CliRun in = test::runCli("vlab " + q(case_) + " --out " + q(dir_ / "s") + " --truth " +
                                       q(dir_ / "s" / "truth.json") + " --force", "&1");
  EXPECT_NE(in.rc, 0);
  EXPECT_NE(in.out.find("outside the session"), std::string::npos) << in.out;
  EXPECT_FALSE(fs::exists(dir_ / "s"));

  // With --force the folder is replaced by the session.
  const test::CliRun f = test::runCli(args + " --force", "&1");
  ASSERT_EQ(f.rc, 0) << f.out;
  EXPECT_FALSE(fs::exists(target / "notes"));
  EXPECT_NE(test::slurp(target / "session.json").find("dynamic_tests"), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(dir_ / "truth.json"));
  EXPECT_EQ(countStartingWith(dir_, ".full"), 0);
}

}  // namespace
}  // namespace spud
