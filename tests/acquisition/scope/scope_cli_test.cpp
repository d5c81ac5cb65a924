// `spudlab-cli scope FILE [--session SESSION] --json` end to end.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "acquisition/scope/scope_writer.h"
#include "support/cli_run.h"
#include "support/expect_close.h"

using namespace spud;
namespace fs = std::filesystem;

namespace {
struct CliRun {
  int code;
  std::string out, err;
};
CliRun cli(const std::string& args) {
  // One folder per test process: CTest runs the tests of this file in parallel.
  const fs::path dir = spud::test::processTempDir("scope-cli");
  const std::string cmd = std::string(SPUDLAB_CLI) + " " + args + " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
  const int rc = std::system(cmd.c_str());
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  return {WEXITSTATUS(rc), slurp(dir / "out"), slurp(dir / "err")};
}
fs::path writeRecord(const std::string& name, int channels) {
  acq::ScopeRecord r;
  r.sampleInterval = 1e-3;
  for (int k = 0; k < channels; ++k) {
    acq::ScopeChannel c;
    c.name = "CH" + std::to_string(k + 1);
    c.values = {1.124, 0.5248, -1.124, 0.0};
    r.channels.push_back(c);
  }
  const fs::path dir = spud::test::processTempDir("scope-cli");
  const fs::path p = dir / name;
  std::ofstream(p) << acq::writeScopeCsv(r, acq::ScopeFormat::Plain);
  return p;
}
}  // namespace

TEST(ScopeCli, JsonSummaryOfARealExport) {
  const CliRun r = cli("scope " + test::sharedPath("realdata/scope-csv/picoscope-2ch-mixedunits-1.csv") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "picoscope");
  EXPECT_EQ(j["samples"], 1603);
  EXPECT_EQ(j["channels"].size(), 2u);
  EXPECT_EQ(j["channels"][0]["name"], "CH1");
  EXPECT_EQ(j["channels"][0]["unit"], "V");
  EXPECT_TRUE(test::relClose(j["sample_interval_s"].get<double>(), 3.334e-3, 1e-6));
  EXPECT_EQ(j["channels"][1]["clipped_samples"], 0);
}

TEST(ScopeCli, SessionChannelMapGivesPhysicalUnits) {
  const fs::path f = writeRecord("spudlab-scope-cli-7ch.csv", 7);
  const CliRun r = cli("scope " + f.string() + " --session " + test::resourcePath("sessions/default") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["physical"].size(), 7u);
  EXPECT_EQ(j["physical"][0]["quantity"], "force");
  EXPECT_EQ(j["physical"][0]["unit"], "N");
  EXPECT_TRUE(test::relClose(j["physical"][0]["max"].get<double>(), 100.0, 1e-12));
  EXPECT_EQ(j["physical"][1]["unit"], "m/s^2");
  EXPECT_EQ(j["physical"][3]["unit"], "rad/s");
}

TEST(ScopeCli, ChannelTheFileLacksIsAnErrorNamingTheField) {
  const fs::path f = writeRecord("spudlab-scope-cli-2ch.csv", 2);
  const CliRun r = cli("scope " + f.string() + " --session " + test::resourcePath("sessions/default") + " --json");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("channels[2]: channel CH3 is not in spudlab-scope-cli-2ch.csv (it has CH1, CH2)"), std::string::npos) << r.err;
}

TEST(ScopeCli, BadFileAndBadFormat) {
  const CliRun r = cli("scope /nonexistent.csv --json");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("cannot open"), std::string::npos);
  const CliRun b = cli("scope " + test::sharedPath("realdata/scope-csv/rigol-DS1054Z-4ch-3.csv") + " --format yokogawa");
  EXPECT_EQ(b.code, 1);
  EXPECT_NE(b.err.find("unknown oscilloscope format 'yokogawa'"), std::string::npos);
}
