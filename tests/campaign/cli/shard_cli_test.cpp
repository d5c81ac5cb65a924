// identify --shard K/N and merge (issue 6: a batch fans out over a scheduler's job array and
// is joined by a merge step): the merged document equals the unsharded one record for
// record; documents that do not make one whole batch are refused naming the file; and
// --optimizer's library choices run through the same command.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "support/cli_run.h"
#include "support/expect_close.h"

namespace spud {
namespace {

using nlohmann::json;

const std::string kBatch = " --domain frequency --generations 3 --runs 1 --seed 4 --records F1,F2,F3 --json";

std::string writeShard(const std::filesystem::path& dir, const std::string& name, const std::string& options) {
  const auto r = test::runCli("identify " + test::resourcePath("sessions/demo") + options);
  EXPECT_EQ(r.rc, 0) << options << ": " << r.out;
  const std::string file = (dir / name).string();
  std::ofstream(file) << r.out;
  return file;
}

TEST(IdentifyShard, MergedShardsEqualTheUnshardedBatch) {
  const auto dir = test::processTempDir("shard");
  for (const std::string optimizer : {"ssrm", "cmaes"}) {
    const std::string options = kBatch + " --optimizer " + optimizer;
    const auto whole = test::runCli("identify " + test::resourcePath("sessions/demo") + options);
    ASSERT_EQ(whole.rc, 0) << whole.out;
    const json expected = json::parse(whole.out);
    const std::string a = writeShard(dir, optimizer + "1.json", options + " --shard 1/2");
    const std::string b = writeShard(dir, optimizer + "2.json", options + " --shard 2/2");
    const json first = json::parse(std::ifstream(a));
    EXPECT_EQ(first["shard"]["of"], json({"F1", "F2", "F3"}));
    ASSERT_EQ(first["records"].size(), 2u);  // positions 0 and 2 of the batch
    EXPECT_EQ(first["records"][1]["label"], "F3");
    // Given in any order, the shards merge into the batch's order.
    const auto merged = test::runCli("merge " + b + " " + a + " --json");
    ASSERT_EQ(merged.rc, 0) << merged.out;
    const json doc = json::parse(merged.out);
    EXPECT_EQ(doc["optimizer"], optimizer);
    EXPECT_FALSE(doc.contains("shard"));
    ASSERT_EQ(doc["records"].size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(doc["records"][i]["label"], expected["records"][i]["label"]);
      EXPECT_EQ(doc["records"][i]["parameters"], expected["records"][i]["parameters"]) << optimizer << " record " << i;
    }
    for (const char* key : {"mean", "std", "mean_error_pct", "error_of_mean_pct"})
      EXPECT_TRUE(test::relClose(doc["summary"]["support_kr"][key].get<double>(), expected["summary"]["support_kr"][key].get<double>(),
                                 1e-12))
          << key;
  }
}

TEST(IdentifyShard, MergeRefusesWhatIsNotOneWholeBatch) {
  const auto dir = test::processTempDir("shard-bad");
  const std::string a = writeShard(dir, "a.json", kBatch + " --shard 1/2");
  const std::string b = writeShard(dir, "b.json", kBatch + " --shard 2/2");
  const std::string other = writeShard(dir, "other.json", kBatch + " --shard 2/2 --seed 5");
  const std::string whole = writeShard(dir, "whole.json", kBatch);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {a, "shard(s) 2 of 2 missing"},
      {a + " " + a, "given twice"},
      {a + " " + other, "other settings"},
      {a + " " + whole, "not a shard"},
      {a + " " + dir.string() + "/absent.json", "absent.json"},
  };
  for (const auto& [files, message] : cases) {
    const auto r = test::runCli("merge " + files + " --json", "&1");
    EXPECT_NE(r.rc, 0) << files;
    EXPECT_NE(r.out.find(message), std::string::npos) << files << ": " << r.out;
  }
  EXPECT_EQ(test::runCli("merge " + a + " " + b + " --json").rc, 0);
}

TEST(IdentifyShard, BadShardsAndOptimizersAreRefusedBeforeAnyComputation) {
  const std::string demo = test::resourcePath("sessions/demo");
  for (const std::string bad : {"--shard 0/2", "--shard 3/2", "--shard a/b", "--shard 2", "--shard 4/4", "--shard 1/2 --pool",
                                 "--optimizer pso", "--polish maybe"}) {
    const auto r = test::runCli("identify " + demo + " --domain frequency --records F1,F2,F3 " + bad + " --json", "&1");
    EXPECT_NE(r.rc, 0) << bad;
    EXPECT_NE(r.out.find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << ": " << r.out;
  }
}

}  // namespace
}  // namespace spud
