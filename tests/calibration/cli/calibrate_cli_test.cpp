// spudlab-cli calibrate springs|legs and impact: the JSON keys the issue fixes, and bad
// input turning into a non-zero exit with the file/line message on stderr.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/util/rng.h"
#include "support/cli_run.h"
#include "support/expect_close.h"

namespace {
namespace fs = std::filesystem;

using spud::test::CliRun;
using spud::test::slurp;
CliRun cli(const std::string& args, const std::string& errFile = "/dev/null") { return spud::test::runCli(args, errFile); }
fs::path tempDir() { return spud::test::processTempDir("cal-cli"); }

}  // namespace

TEST(CalibrateCli, SpringsJsonHasTheIssueKeysAndFlagsTable53) {
  const CliRun r = cli("calibrate springs " + spud::test::resourcePath("static/thesis-table-5.3-springs.csv") +
                    " --half-length 0.065 --printed " + spud::test::resourcePath("static/thesis-table-5.3-printed-K.csv") +
                    " --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["supports"].size(), 3u);
  const auto& a = j["supports"][0];
  EXPECT_EQ(a["name"], "A");
  EXPECT_NEAR(a["K_Nm_per_rad"].get<double>(), 548.3, 0.05);
  EXPECT_GT(a["std_error"].get<double>(), 0.0);
  EXPECT_EQ(a["per_step"].size(), 4u);
  EXPECT_TRUE(a["lack_of_fit_p"].is_number());
  EXPECT_NEAR(j["supports"][1]["per_step"][1].get<double>(), 585.27, 0.005);
  bool flagged = false;
  for (const auto& w : j["warnings"]) flagged |= w.get<std::string>().find("587.62") != std::string::npos;
  EXPECT_TRUE(flagged);
}

TEST(CalibrateCli, LegsJsonHasEstimatesChosenAndWarnings) {
  const CliRun r = cli("calibrate legs " + spud::test::resourcePath("static/thesis-table-5.4-legs-means.csv") + " --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["estimates"].size(), 3u);
  EXPECT_EQ(j["estimates"][0]["method"], "origin");
  EXPECT_NEAR(j["estimates"][0]["stiffness_N_per_m"].get<double>(), 50.9e3, 0.1e3);
  EXPECT_GT(j["estimates"][0]["std_error"].get<double>(), 0.0);
  EXPECT_TRUE(j["chosen"].is_string());
  EXPECT_FALSE(j["warnings"].empty());
}

TEST(CalibrateCli, BadStaticFileExitsWithFileLineColumn) {
  const fs::path d = tempDir();
  std::ofstream(d / "springs.csv") << "support,force_kN,d1_mm,d2_mm\nA,1.0,7.0,7.1\nA,0.9,abc,6.0\n";
  const CliRun r = cli("calibrate springs " + (d / "springs.csv").string() + " --json", (d / "err.txt").string());
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(slurp(d / "err.txt").find("springs.csv line 3 column 3 (d1_mm): 'abc' is not a number"), std::string::npos)
      << slurp(d / "err.txt");
  EXPECT_EQ(cli("calibrate model x").rc, 1);  // a session folder that does not exist: bad input
}

TEST(ImpactCli, PlainCsvGivesModesAndHits) {
  const fs::path d = tempDir();
  {
    std::ofstream f(d / "hit.csv");
    f << "time,CH1,CH2\n";
    spud::Rng rng(21);
    const double fn = 8.78, zeta = 0.02, wn = 2 * std::numbers::pi * fn, wd = wn * std::sqrt(1 - zeta * zeta);
    for (int i = 0; i < 10000; ++i) {
      const double t = i / 1000.0;
      double x = 0.0;
      for (double th : {0.5, 5.2})
        if (t >= th) x += std::exp(-zeta * wn * (t - th)) * std::sin(wd * (t - th) + 0.3);
      f << t << "," << x + 0.05 * rng.normal() << "," << 0.6 * x + 0.03 * rng.normal() << "\n";
    }
  }
  const CliRun r = cli("impact " + (d / "hit.csv").string() + " --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["hits"], 2);
  ASSERT_GE(j["modes"].size(), 1u);
  EXPECT_NEAR(j["modes"][0]["frequency_hz"].get<double>(), 8.78, 0.02);
  EXPECT_TRUE(j["modes"][0]["uncertainty_hz"].is_number());
  EXPECT_NEAR(j["modes"][0]["damping_ratio"].get<double>(), 0.02, 0.004);
}
