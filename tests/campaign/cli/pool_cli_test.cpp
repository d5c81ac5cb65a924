// identify --pool (issue 6, "average over records"): the chosen records are fitted together,
// one parameter set, reported as one record whose label joins theirs and whose "record"
// lists their files; the summary is that one value. And the noise compensation: what it
// does to the pooled fit, and its options' bad values, refused before any computation.
#include <gtest/gtest.h>

#include <map>
#include <numbers>
#include <nlohmann/json.hpp>

#include "support/cli_run.h"
#include "support/expect_close.h"

namespace spud {
namespace {

using nlohmann::json;

TEST(IdentifyPool, TheChosenRecordsAreFittedTogetherAsOne) {
  const std::string demo = test::resourcePath("sessions/demo");
  const auto r = test::runCli("identify " + demo + " --domain frequency --generations 3 --runs 1 --seed 4 --records F1,F3 --pool --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  const json doc = json::parse(r.out);
  ASSERT_EQ(doc["records"].size(), 1u) << r.out;
  const json& one = doc["records"][0];
  EXPECT_EQ(one["label"], "F1+F3");
  EXPECT_EQ(one["record"], json({"dynamic/F01.csv", "dynamic/F03.csv"}));
  const double kr = one["parameters"]["support_kr"].get<double>();
  EXPECT_GT(kr, 275.0);
  EXPECT_LT(kr, 1100.0);
  EXPECT_DOUBLE_EQ(doc["summary"]["support_kr"]["mean"].get<double>(), kr);
  EXPECT_DOUBLE_EQ(doc["summary"]["support_kr"]["std"].get<double>(), 0.0);
  EXPECT_EQ(doc["pooled"], true);
  // The demo session names its records' quiet end; the frequency domain uses it.
  EXPECT_EQ(doc["noise_compensation"]["on"], true);
  EXPECT_EQ(doc["noise_compensation"]["window_s"], json({2.624, 5.0}));
}

TEST(IdentifyNoiseOptions, CompensationTakesTheNoiseBiasOffThePooledFrequencyDomainFit) {
  // Issue 6, trap 3: the demo's ten records (5% noise, 8-bit scope, the drive's first 1 s
  // of each 2 s window) pooled. Without compensation the input noise that the resonance
  // amplifies is read as misfit: damping on its bound, support_kr low. Taken off the spectra
  // and weighted out of the terms, both come near the truth (550 N m/rad, alpha 0.5 1/s,
  // beta 2e-6 s: zeta 0.29% at 448 Hz). Measured: off 541.6 and 3.17%, on 547.0 and 0.15%.
  const std::string demo = test::resourcePath("sessions/demo");
  std::map<std::string, json> fit;
  for (const std::string onOff : {"on", "off"}) {
    const auto r = test::runCli("identify " + demo + " --domain frequency --pool --jobs 2 --noise-compensation " + onOff + " --json");
    ASSERT_EQ(r.rc, 0) << r.out;
    fit[onOff] = json::parse(r.out)["records"][0]["parameters"];
  }
  const double w = 2 * std::numbers::pi * 448.0, truthKr = 550.0, truthZeta = 0.5 / (2 * w) + 2e-6 * w / 2;
  auto zeta = [&](const json& p) { return p["alpha"].get<double>() / (2 * w) + p["beta"].get<double>() * w / 2; };
  auto krError = [&](const json& p) { return std::abs(p["support_kr"].get<double>() / truthKr - 1); };
  EXPECT_GT(zeta(fit["off"]), 5 * truthZeta);
  EXPECT_LT(zeta(fit["on"]), 3 * truthZeta);
  EXPECT_LT(krError(fit["on"]), 0.01);
  EXPECT_LT(krError(fit["on"]), 0.5 * krError(fit["off"]));
}

TEST(IdentifyNoiseOptions, BadValuesAreRefusedNamingTheOption) {
  const std::string demo = test::resourcePath("sessions/demo");
  for (const std::string& bad : {"--noise-window 4,2", "--noise-window 2.5", "--noise-window a,b", "--noise-compensation maybe"}) {
    const auto r = test::runCli("identify " + demo + " --domain frequency --records F1 " + bad + " --json", "&1");
    EXPECT_NE(r.rc, 0) << bad;
    EXPECT_NE(r.out.find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << ": " << r.out;
  }
  // A window without a whole spectral segment in the records is refused naming the record.
  const auto r = test::runCli("identify " + demo + " --domain frequency --records F1 --noise-window 4.5,5 --generations 1 --runs 1 --json", "&1");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.out.find("F1 noise window"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace spud
