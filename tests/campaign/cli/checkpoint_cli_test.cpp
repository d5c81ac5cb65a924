// Per-record checkpoints of `identify --checkpoint FILE` (issue 10): an identification of
// the ten records killed after k of them keeps its finished records and the same command
// resumes after them with the same results; a checkpoint of other settings or a broken one is refused, untouched.
// And identify's check of the records' quantisation floor near the substructure mode.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/cli_run.h"
#include "support/expect_close.h"

namespace spud {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kDemo = test::resourcePath("sessions/demo");
const std::string kBudget = " --domain frequency --generations 3 --runs 1 --seed 4";

size_t recordsIn(const fs::path& f) {
  if (!fs::exists(f)) return 0;
  try {
    return json::parse(test::slurp(f))["records"].size();
  } catch (...) {
    ADD_FAILURE() << "a checkpoint that does not parse: " << f;
    return 0;
  }
}

const char* const kTenRecords = "F1,F2,F3,F4,F5,F6,F7,F8,F9,F10";

TEST(IdentifyCheckpoint, AKilledRunResumesAfterItsFinishedRecordsWithTheSameResults) {
  const fs::path dir = test::processTempDir("checkpoint");
  const fs::path ckpt = dir / "kill.json", ref = dir / "reference.json";
  fs::remove(ckpt);
  fs::remove(ref);
  // Reference: the ten records in one go.
  const auto full =
      test::runCli("identify " + kDemo + " --records " + kTenRecords + kBudget + " --checkpoint " + ref.string() + " --json");
  ASSERT_EQ(full.rc, 0) << full.out;
  EXPECT_EQ(recordsIn(ref), 10u);

  // Kill -9 once k = 3 or more records are in the checkpoint.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The CLI itself (no shell between), its output discarded.
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    const std::string cli = SPUDLAB_CLI, ck = ckpt.string();
    ::execl(cli.c_str(), cli.c_str(), "identify", kDemo.c_str(), "--records", kTenRecords, "--domain", "frequency", "--generations", "3",
            "--runs", "1", "--seed", "4", "--checkpoint", ck.c_str(), "--json", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (recordsIn(ckpt) < 3 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  const size_t kept = recordsIn(ckpt);
  ASSERT_GE(kept, 3u);
  ASSERT_LT(kept, 10u) << "the run finished before it was killed: the test did not test a kill";
  std::cout << "killed after " << kept << " of 10 records\n";

  const auto again =
      test::runCli("identify " + kDemo + " --records " + kTenRecords + kBudget + " --checkpoint " + ckpt.string() + " --json");
  ASSERT_EQ(again.rc, 0) << again.out;
  const json a = json::parse(again.out), b = json::parse(full.out);
  EXPECT_EQ(a["checkpoint"]["resumed"].size(), kept);
  ASSERT_EQ(a["records"].size(), 10u);
  for (size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(a["records"][i]["label"], b["records"][i]["label"]);
    // Each record's search is seeded alone: resumed or not, the same numbers.
    EXPECT_EQ(a["records"][i]["parameters"], b["records"][i]["parameters"]) << a["records"][i]["label"];
  }
  EXPECT_DOUBLE_EQ(a["summary"]["support_kr"]["mean"].get<double>(), b["summary"]["support_kr"]["mean"].get<double>());
}

TEST(IdentifyQuantisation, TheDemoInterfaceChannelsNearTheSubstructureModeAreFlagged) {
  // The demo's 8-bit traces are scaled by the sway and leg modes: around the substructure's
  // 448 Hz mode the interface channels stand ~14-18 dB above their quantisation floor
  // (measured independently from the CSV with a plain DFT: CH2 13-22 dB at 440-451 Hz).
  const auto r = test::runCli("identify " + kDemo + " --records F1" + kBudget + " --json");
  ASSERT_EQ(r.rc, 0);
  const json doc = json::parse(r.out);
  const json& q = doc["records"][0]["quantisation_snr_db"];
  for (const char* ch : {"CH2", "CH3", "CH4", "CH5", "CH6"}) {
    ASSERT_TRUE(q.contains(ch)) << q;
    EXPECT_GT(q[ch].get<double>(), 5.0) << ch;
    EXPECT_LT(q[ch].get<double>(), 35.0) << ch;
  }
  bool warned = false;
  for (const auto& w : doc["warnings"]) warned |= w.get<std::string>().find("quantisation floor") != std::string::npos;
  EXPECT_TRUE(warned) << doc["warnings"];
}

TEST(IdentifyCheckpoint, OtherSettingsOrABrokenFileAreRefusedAndLeftAsTheyWere) {
  const fs::path dir = test::processTempDir("checkpoint");
  const fs::path ckpt = dir / "settings.json";
  fs::remove(ckpt);
  ASSERT_EQ(test::runCli("identify " + kDemo + " --records F1" + kBudget + " --checkpoint " + ckpt.string() + " --json").rc, 0);
  const std::string before = test::slurp(ckpt);
  const auto other = test::runCli("identify " + kDemo + " --records F1 --domain frequency --generations 4 --runs 1 --seed 4 --checkpoint " +
                                      ckpt.string(),
                                  "&1");
  EXPECT_EQ(other.rc, 1);
  EXPECT_NE(other.out.find(ckpt.string()), std::string::npos) << other.out;
  EXPECT_NE(other.out.find("other settings"), std::string::npos) << other.out;
  EXPECT_EQ(test::slurp(ckpt), before);

  { std::ofstream(ckpt) << "{\"settings\": {"; }
  const auto broken = test::runCli("identify " + kDemo + " --records F1" + kBudget + " --checkpoint " + ckpt.string(), "&1");
  EXPECT_EQ(broken.rc, 1);
  EXPECT_NE(broken.out.find("not valid JSON"), std::string::npos) << broken.out;
  EXPECT_EQ(test::slurp(ckpt), "{\"settings\": {");
}

// --jobs 2 identifies two records at a time: the document, the checkpoint and the progress
// stream's lines per record are those of the serial run (each record's search does not
// depend on its thread count, and the records are put back in the chosen order).
TEST(IdentifyJobs, RecordsIdentifiedInParallelGiveTheSerialDocumentAndCheckpoint) {
  const fs::path dir = test::processTempDir("checkpoint");
  std::map<int, json> docs, ckpts;
  std::map<int, std::map<std::string, int>> lines;
  for (const int jobs : {1, 2}) {
    const fs::path ckpt = dir / ("jobs" + std::to_string(jobs) + ".json"), progress = dir / ("jobs" + std::to_string(jobs) + ".progress");
    fs::remove(ckpt);
    const auto r = test::runCli("identify " + kDemo + " --records F1,F2,F3,F4,F5" + kBudget + " --jobs " + std::to_string(jobs) +
                                    " --progress --checkpoint " + ckpt.string() + " --json",
                                progress.string());
    ASSERT_EQ(r.rc, 0) << r.out;
    docs[jobs] = json::parse(r.out);
    docs[jobs].erase("elapsed_s");
    docs[jobs].erase("checkpoint");
    ckpts[jobs] = json::parse(test::slurp(ckpt))["records"];
    std::ifstream in(progress);
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line.front() == '{') ++lines[jobs][json::parse(line)["record"].get<std::string>()];
  }
  EXPECT_EQ(docs[1], docs[2]);
  EXPECT_EQ(ckpts[1], ckpts[2]);
  EXPECT_EQ(lines[1], lines[2]);
  EXPECT_EQ(lines[2].size(), 5u);
}

}  // namespace
}  // namespace spud
