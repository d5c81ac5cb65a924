// identify --undamaged FILE (issue 6, damage detection): the search starts from the mean
// of an earlier identification of the undamaged state, and each record's support_kr is
// compared with it by eq. 3.7. Bad files are refused before any computation, naming what
// is wrong. (The physics, a 20% loss found to within 2%, is DamageDetection.* in core.)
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

const std::string kDemo = test::resourcePath("sessions/demo");
const std::string kBudget = " --domain frequency --generations 3 --runs 1 --seed 4 --records F1,F2";

TEST(IdentifyDamage, DamageAgainstTheUndamagedMeanIsReportedPerRecord) {
  const fs::path dir = test::processTempDir("damage");
  const fs::path undamaged = dir / "undamaged.json";
  const auto first = test::runCli("identify " + kDemo + kBudget + " --json");
  ASSERT_EQ(first.rc, 0) << first.out;
  { std::ofstream(undamaged) << first.out; }
  const json u = json::parse(first.out);
  const double ku = 0.5 * (u["records"][0]["parameters"]["support_kr"].get<double>() +
                           u["records"][1]["parameters"]["support_kr"].get<double>());

  const auto second = test::runCli("identify " + kDemo + kBudget + " --undamaged " + undamaged.string() + " --json");
  ASSERT_EQ(second.rc, 0) << second.out;
  const json doc = json::parse(second.out);
  ASSERT_TRUE(doc.contains("damage")) << second.out;
  const json& d = doc["damage"];
  EXPECT_EQ(d["file"], undamaged.string());
  EXPECT_NEAR(d["undamaged"]["support_kr"].get<double>(), ku, 1e-9 * ku);
  double mean = 0.0;
  for (const json& r : doc["records"]) {
    const std::string label = r["label"];
    const double expected = (r["parameters"]["support_kr"].get<double>() - ku) / ku;
    ASSERT_TRUE(d["support_kr"]["per_record"].contains(label)) << d;
    EXPECT_NEAR(d["support_kr"]["per_record"][label].get<double>(), expected, 1e-12);
    mean += expected / 2.0;
  }
  EXPECT_NEAR(d["support_kr"]["mean"].get<double>(), mean, 1e-12);
  // Without --undamaged there is no damage section.
  EXPECT_FALSE(u.contains("damage"));
}

TEST(IdentifyDamage, AFileThatIsNotAnIdentificationIsRefusedNamingWhatIsMissing) {
  const fs::path dir = test::processTempDir("damage");
  auto refused = [&](const std::string& content, const std::string& expected) {
    const fs::path f = dir / "bad.json";
    { std::ofstream(f) << content; }
    const auto r = test::runCli("identify " + kDemo + kBudget + " --undamaged " + f.string() + " --json", "&1");
    EXPECT_EQ(r.rc, 1) << content;
    EXPECT_NE(r.out.find(f.string()), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(expected), std::string::npos) << r.out;
  };
  refused("{\"records\": [", "not valid JSON");
  refused("{\"domain\": \"time\"}", "no identified records");
  refused("{\"records\": []}", "no identified records");
  refused("{\"records\": [{\"parameters\": {\"support_kr\": 500, \"beta\": 1e-6}}]}", "records[0].parameters.alpha");
  refused("{\"records\": [{\"parameters\": {\"support_kr\": -5, \"alpha\": 1, \"beta\": 1e-6}}]}", "must be positive");
  const auto missing = test::runCli("identify " + kDemo + kBudget + " --undamaged " + (dir / "none.json").string(), "&1");
  EXPECT_EQ(missing.rc, 1);
  EXPECT_NE(missing.out.find("none.json"), std::string::npos) << missing.out;
}

}  // namespace
}  // namespace spud
