// spudlab-cli excite and wavinfo, run as the technician runs them.
#include <gtest/gtest.h>

#include <sndfile.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "test_helpers.h"

using spud::acq::test::TempDir;

namespace {

struct CliRun {
  int code = -1;
  std::string out;
};

// Runs spudlab-cli with `args` (shell words), capturing stdout; stderr goes to stdout
// when `mergeErr`.
CliRun cli(const std::string& args, bool mergeErr = false) {
  const std::string cmd = std::string(SPUDLAB_CLI) + " " + args + (mergeErr ? " 2>&1" : " 2>/dev/null");
  CliRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace

TEST(ExciteCli, WritesTheLabsTenFilesAndReportsThemAsJson) {
  TempDir dir("cli");
  const CliRun r = cli("excite --type random --band 0,1000 --rate 2000 --samples 2048 --tail 4096 --count 10 --seed 1 "
                    "--format pcm24 --out " + dir.path.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["files"].size(), 10u);
  for (size_t i = 0; i < 10; ++i) {
    const auto& f = j["files"][i];
    for (const char* key : {"path", "seed", "samples", "rate_hz", "rms_fs", "peak_fs", "crest_factor"})
      EXPECT_TRUE(f.contains(key)) << key;
    EXPECT_EQ(f["seed"].get<int>(), static_cast<int>(i) + 1);
    EXPECT_EQ(f["samples"].get<int>(), 2048);
    EXPECT_EQ(f["rate_hz"].get<double>(), 2000.0);
    EXPECT_NEAR(f["rms_fs"].get<double>(), 0.2, 1e-6);
    EXPECT_LE(f["peak_fs"].get<double>(), 0.8912509);
    EXPECT_LE(f["crest_factor"].get<double>(), 3.0);
    SF_INFO info{};
    SNDFILE* sf = sf_open(f["path"].get<std::string>().c_str(), SFM_READ, &info);
    ASSERT_NE(sf, nullptr);
    sf_close(sf);
    EXPECT_EQ(info.frames, 6144);
    EXPECT_EQ(info.format, SF_FORMAT_WAV | SF_FORMAT_PCM_24);
  }
  EXPECT_TRUE(std::filesystem::exists(dir.path / "force10.json"));

  // wavinfo reads the same numbers back.
  const CliRun w = cli("wavinfo " + (dir.path / "force03.wav").string() + " --json");
  ASSERT_EQ(w.code, 0) << w.out;
  const auto info = nlohmann::json::parse(w.out);
  EXPECT_EQ(info["rate_hz"].get<int>(), 2000);
  EXPECT_EQ(info["channels"].get<int>(), 1);
  EXPECT_EQ(info["frames"].get<int>(), 6144);
  EXPECT_EQ(info["format"].get<std::string>(), "pcm24");
  EXPECT_EQ(info["rms_fs"].get<double>(), j["files"][2]["rms_fs"].get<double>());
  EXPECT_EQ(info["crest_factor"].get<double>(), j["files"][2]["crest_factor"].get<double>());
  EXPECT_EQ(info["sidecar"]["seed"].get<int>(), 3);
  EXPECT_GT(info["psd"]["frequency_hz"].size(), 10u);

  // A second run refuses to overwrite, names the file and says how to proceed.
  const CliRun again = cli("excite --count 10 --out " + dir.path.string(), true);
  EXPECT_EQ(again.code, 1);
  EXPECT_NE(again.out.find("force01.wav"), std::string::npos) << again.out;
  EXPECT_NE(again.out.find("--force"), std::string::npos) << again.out;
  EXPECT_EQ(cli("excite --count 10 --seed 50 --force --out " + dir.path.string()).code, 0);
}

TEST(ExciteCli, RefusalsAreClearAndExitNonZero) {
  TempDir dir("clirefuse");
  const std::string out = " --out " + dir.path.string();
  struct Case {
    std::string args, needle;
  } cases[] = {
      {"--band 0,1500", "Nyquist"},
      {"--band 300,300", "zero width"},
      {"--band 100,500 --samples 16 --ramp 0.001", "one period"},
      {"--peak 0.95", "-1 dBFS"},
      {"--rms 0.4", "crest-factor limit"},
      {"--type wobble", "unknown signal type"},
      {"--format pcm8", "unknown sample format"},
  };
  for (const auto& c : cases) {
    const CliRun r = cli("excite " + c.args + out, true);
    EXPECT_EQ(r.code, 1) << c.args << ": " << r.out;
    EXPECT_NE(r.out.find(c.needle), std::string::npos) << c.args << ": " << r.out;
  }
  EXPECT_EQ(cli("excite --band 1000" + out, true).code, 2);  // usage error
  EXPECT_EQ(cli("excite --type random", true).code, 2);      // --out missing
  EXPECT_TRUE(std::filesystem::is_empty(dir.path));           // nothing was written
  const CliRun w = cli("wavinfo " + (dir.path / "none.wav").string(), true);
  EXPECT_EQ(w.code, 1);
  EXPECT_NE(w.out.find("none.wav"), std::string::npos);
}
