// Kill -9 a child process that saves a session over and over, at random moments, many
// times: session.json must always be the previous or the new version, complete and
// readable; the temporaries of killed writers must not pile up in the folder.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "core/model/builtin_rigs.h"
#include "core/session/session.h"
#include "support/cli_run.h"

namespace spud {
namespace {

namespace fs = std::filesystem;

// Two versions that differ in the rig and in size (the hull mass and a long name).
Session version(int v) {
  Session s = builtinSession("lab-1to210");
  s.name = v == 0 ? "version A" : "version B " + std::string(20000, 'b');
  s.rig.hull.mass = v == 0 ? 8.0 : 9.0;
  return s;
}

int hiddenFiles(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().rfind(".", 0) == 0;
  return n;
}

TEST(KillDuringSave, TheSessionOnDiskAlwaysParsesAsOneCompleteVersion) {
  const fs::path dir = test::processTempDir("killsave") / "session";
  fs::remove_all(dir);
  fs::create_directories(dir);
  writeSession(version(0), dir);
  std::mt19937 rng(20261214);
  std::uniform_int_distribution<int> delayUs(0, 20000);
  int killedMidWrite = 0;
  const int rounds = 150;
  for (int round = 0; round < rounds; ++round) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      // Child: save the two versions alternately until killed.
      for (long i = 0;; ++i) writeSession(version(static_cast<int>(i % 2)), dir);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(delayUs(rng)));
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status));
    killedMidWrite += hiddenFiles(dir) > 0;
    // The manifest is one complete version.
    Session s;
    ASSERT_NO_THROW(s = readSession(dir)) << "round " << round;
    EXPECT_TRUE((s.name == "version A" && s.rig.hull.mass == 8.0) || (s.name.rfind("version B ", 0) == 0 && s.rig.hull.mass == 9.0))
        << "round " << round << ": " << s.name.substr(0, 20) << ", hull mass " << s.rig.hull.mass;
  }
  // The kills did land inside writes (a temporary was left), so the test is not vacuous.
  EXPECT_GT(killedMidWrite, rounds / 10) << killedMidWrite;
  std::cout << killedMidWrite << " of " << rounds << " kills left a temporary file behind (killed mid-write)\n";
  // The next save removes the temporaries of the killed writers.
  writeSession(version(0), dir);
  EXPECT_EQ(hiddenFiles(dir), 0);
}

}  // namespace
}  // namespace spud
