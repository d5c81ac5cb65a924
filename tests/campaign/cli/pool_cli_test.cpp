// identify --pool (issue 6, "average over records"): the chosen records are fitted together,
// one parameter set, reported as one record whose label joins theirs and whose "record"
// lists their files; the summary is that one value. And the noise-compensation options'
// bad values, refused before any computation.
#include <gtest/gtest.h>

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
