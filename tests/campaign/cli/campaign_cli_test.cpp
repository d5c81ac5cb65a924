// The campaign runner: the whole chain on the demo session (small budgets), a static-only
// session (dynamic steps skipped with the reason), and refused requests. The input
// session is never written; the report folder holds report.html, campaign.json and the
// figures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/cli_run.h"
#include "support/expect_close.h"

namespace spud {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string treeListing(const fs::path& dir) {
  std::string s;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    s += e.path().string() + ":" + (e.is_regular_file() ? std::to_string(fs::file_size(e.path())) : "dir") + "\n";
  return s;
}

const json& stepNamed(const json& doc, const std::string& name) {
  for (const auto& s : doc["steps"])
    if (s["name"] == name) return s;
  static const json none;
  ADD_FAILURE() << "no step " << name;
  return none;
}

TEST(CampaignCli, DemoRunsEveryStepWritesTheReportAndLeavesTheSessionAlone) {
  const fs::path demo = test::resourcePath("sessions/demo");
  const std::string before = treeListing(demo), manifest = test::slurp(demo / "session.json");
  const fs::path out = test::processTempDir("campaign") / "demo";
  const auto r = test::runCli("campaign " + demo.string() + " --report " + out.string() +
                              " --records F1,F2 --generations 4 --runs 1 --effects leg_hull_joint --folds 2 --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  const json doc = json::parse(r.out);
  for (const char* k : {"session", "software_version", "started_utc", "options", "steps", "ok", "summary", "figures", "elapsed_s"})
    EXPECT_TRUE(doc.contains(k)) << k;
  EXPECT_TRUE(doc["ok"].get<bool>());
  for (const char* name : {"springs", "legs", "impact", "model_calibration", "identification_time", "identification_frequency", "diagnosis"}) {
    const json& s = stepNamed(doc, name);
    EXPECT_EQ(s["status"], "ok") << name << ": " << s.dump();
    EXPECT_EQ(s["command"].get<std::string>().rfind("spudlab-cli ", 0), 0u) << name;
  }
  // The steps' own numbers come through: springs' support A, two identified records per domain.
  EXPECT_NEAR(stepNamed(doc, "springs")["result"]["supports"][0]["K_Nm_per_rad"].get<double>(), 550.0, 5.0);
  EXPECT_EQ(stepNamed(doc, "identification_time")["result"]["records"].size(), 2u);
  EXPECT_EQ(stepNamed(doc, "model_calibration")["result"]["written"], false);
  // The demo's unmodelled effect is the hull joint: the verdict names it.
  EXPECT_NE(doc["summary"]["sentence"].get<std::string>().find("leg_hull_joint"), std::string::npos) << doc["summary"];
  EXPECT_EQ(doc["session"]["content_hash"].get<std::string>().size(), 16u);

  // Nothing in the session changed (no revision written by the calibration's dry run).
  EXPECT_EQ(treeListing(demo), before);
  EXPECT_EQ(test::slurp(demo / "session.json"), manifest);

  const std::string html = test::slurp(out / "report.html");
  EXPECT_NE(html.find("<h2>Sim-to-real gap diagnosis</h2>"), std::string::npos);
  EXPECT_NE(html.find("leg_hull_joint"), std::string::npos);
  EXPECT_NE(html.find(doc["session"]["content_hash"].get<std::string>()), std::string::npos);
  EXPECT_EQ(json::parse(test::slurp(out / "campaign.json"))["steps"].size(), doc["steps"].size());
  ASSERT_GE(doc["figures"].size(), 6u);
  for (const auto& f : doc["figures"]) {
    const fs::path png = out / f["file"].get<std::string>();
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_GT(fs::file_size(png), 5000u) << png;  // a drawn plot, not an empty image
    EXPECT_NE(html.find("src=\"" + f["file"].get<std::string>() + "\""), std::string::npos);
  }
  // The same report as a PDF: complete, several pages, every figure embedded as an image.
  const std::string pdf = test::slurp(out / "report.pdf");
  ASSERT_GT(pdf.size(), 1000u);
  EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
  EXPECT_NE(pdf.find("%%EOF", pdf.size() - 16), std::string::npos);
  auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = pdf.find(what); at != std::string::npos; at = pdf.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_GE(count("/Type /Page\n") + count("/Type /Page\r") + count("/Type /Page "), 2u);
  EXPECT_GE(count("/Subtype /Image"), doc["figures"].size());
  // A second run into the same report folder replaces the earlier report. With one record
  // the diagnosis cannot hold any out: that step fails with the reason, the others still
  // run, the report says so and the exit code is non-zero.
  const auto again = test::runCli("campaign " + demo.string() + " --report " + out.string() +
                                  " --records F1 --generations 2 --runs 1 --effects leg_hull_joint --folds 2 --json");
  EXPECT_EQ(again.rc, 1);
  const json second = json::parse(again.out);
  EXPECT_FALSE(second["ok"].get<bool>());
  EXPECT_EQ(stepNamed(second, "diagnosis")["status"], "failed");
  EXPECT_NE(stepNamed(second, "diagnosis")["message"].get<std::string>().find("at least 2 shaker records"), std::string::npos);
  EXPECT_EQ(stepNamed(second, "identification_frequency")["status"], "ok");
  EXPECT_NE(test::slurp(out / "report.html").find("class=fail"), std::string::npos);
}

TEST(CampaignCli, StaticOnlySessionSkipsTheShakerStepsWithTheReason) {
  const fs::path out = test::processTempDir("campaign") / "static";
  const auto r = test::runCli("campaign " + test::resourcePath("sessions/thesis-static") + " --report " + out.string() + " --json");
  const json doc = json::parse(r.out);
  for (const char* name : {"identification_time", "identification_frequency"}) {
    EXPECT_EQ(stepNamed(doc, name)["status"], "skipped");
    EXPECT_FALSE(stepNamed(doc, name)["message"].get<std::string>().empty());
  }
  EXPECT_EQ(stepNamed(doc, "diagnosis")["status"], "ok") << stepNamed(doc, "diagnosis").dump();
  EXPECT_EQ(r.rc, doc["ok"].get<bool>() ? 0 : 1);
  EXPECT_TRUE(fs::exists(out / "report.html"));
}

TEST(CampaignCli, RefusesAForeignReportFolderAndMissingArguments) {
  const fs::path dir = test::processTempDir("campaign") / "foreign";
  fs::create_directories(dir);
  { std::ofstream(dir / "notes.txt") << "lab notes\n"; }
  const auto r = test::runCli("campaign " + test::resourcePath("sessions/demo") + " --report " + dir.string(), "&1");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find("not empty"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  EXPECT_EQ(test::runCli("campaign " + test::resourcePath("sessions/demo")).rc, 2);  // --report missing
  const auto bad = test::runCli("campaign /nonexistent/session --report " + (dir.string() + "-x"), "&1");
  EXPECT_NE(bad.rc, 0);
  EXPECT_NE(bad.out.find("/nonexistent/session"), std::string::npos) << bad.out;
}

}  // namespace
}  // namespace spud
