// Kill -9 a child process that saves a file over and over, at random moments, hundreds of
// times, for each kind of file SpudLab writes through its own writers (the session
// manifest, a drive WAV through libsndfile, a results/checkpoint JSON): the file on disk
// must always be the previous or the new version, complete and readable, and the
// temporaries of killed writers must not pile up in the folder.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <random>
#include <thread>

#include <nlohmann/json.hpp>

#include "acquisition/excitation/wav_file.h"
#include "core/model/builtin_rigs.h"
#include "core/session/session.h"
#include "core/util/atomic_file.h"
#include "support/cli_run.h"

namespace spud {
namespace {

namespace fs = std::filesystem;

struct Writer {
  std::string name;
  // Writes version 0 or 1 of the file into `dir`.
  std::function<void(int version, const fs::path& dir)> write;
  // Reads the file back; returns 0 or 1 for a complete version, fails the test otherwise.
  std::function<int(const fs::path& dir)> readVersion;
};

// Two session versions that differ in the rig and in size (the hull mass and a long name).
Session sessionVersion(int v) {
  Session s = builtinSession("lab-1to210");
  s.name = v == 0 ? "version A" : "version B " + std::string(20000, 'b');
  s.rig.hull.mass = v == 0 ? 8.0 : 9.0;
  return s;
}

// Two drive files of different length and level, so a torn write cannot pass as either.
Eigen::VectorXd wavVersion(int v) {
  const Eigen::Index n = v == 0 ? 6144 : 40000;
  const double level = v == 0 ? 0.25 : 0.5;
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = level * std::sin(0.01 * static_cast<double>(i));
  return x;
}

std::string jsonVersion(int v) {
  nlohmann::json j;
  j["version"] = v;
  j["records"] = nlohmann::json::array();
  for (int i = 0; i < (v == 0 ? 3 : 300); ++i) j["records"].push_back({{"label", "F" + std::to_string(i)}, {"support_kr", 550.0 + i}});
  return j.dump(1);
}

std::vector<Writer> writers() {
  return {
      {"session_manifest", [](int v, const fs::path& dir) { writeSession(sessionVersion(v), dir); },
       [](const fs::path& dir) {
         const Session s = readSession(dir);
         if (s.name == "version A" && s.rig.hull.mass == 8.0) return 0;
         if (s.name.rfind("version B ", 0) == 0 && s.name.size() == 10 + 20000 && s.rig.hull.mass == 9.0) return 1;
         ADD_FAILURE() << "a mixed session: " << s.name.substr(0, 20) << ", hull mass " << s.rig.hull.mass;
         return -1;
       }},
      {"drive_wav", [](int v, const fs::path& dir) { acq::writeWav(dir / "F01.wav", wavVersion(v), 2000, acq::SampleFormat::Pcm16, true); },
       [](const fs::path& dir) {
         const acq::WavData w = acq::readWav(dir / "F01.wav");
         for (int v : {0, 1}) {
           const Eigen::VectorXd x = wavVersion(v);
           if (w.frames == x.size() && w.warnings.empty() && (w.samples.col(0) - x).cwiseAbs().maxCoeff() < 1.0 / 32768)
             return v;
         }
         ADD_FAILURE() << "a torn WAV: " << w.frames << " frames, " << w.warnings.size() << " warnings";
         return -1;
       }},
      {"results_json", [](int v, const fs::path& dir) { writeFileAtomically(dir / "checkpoint.json", jsonVersion(v)); },
       [](const fs::path& dir) {
         const std::string text = readFile(dir / "checkpoint.json");
         for (int v : {0, 1})
           if (text == jsonVersion(v)) return v;
         ADD_FAILURE() << "a torn results file of " << text.size() << " bytes";
         return -1;
       }},
  };
}

// gtest names the case by the writer instead of dumping its bytes.
void PrintTo(const Writer& w, std::ostream* os) { *os << w.name; }

int hiddenFiles(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().rfind(".", 0) == 0;
  return n;
}

class KillDuringSave : public ::testing::TestWithParam<Writer> {};

// Seconds one save of `w` takes here, the median of a few: the kill delays scale with it, so
// the kills land inside and between saves on a fast desktop and on a loaded CI machine alike.
double secondsPerSave(const Writer& w, const fs::path& dir) {
  std::vector<double> t;
  for (int i = 0; i < 7; ++i) {
    const auto start = std::chrono::steady_clock::now();
    w.write(i % 2, dir);
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(t.begin(), t.begin() + 3, t.end());
  return t[3];
}

TEST_P(KillDuringSave, TheFileOnDiskIsAlwaysOneCompleteVersion) {
  const Writer& w = GetParam();
  const fs::path dir = test::processTempDir("killsave") / w.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const double save = secondsPerSave(w, dir);
  w.write(0, dir);
  std::mt19937 rng(20261214);
  // Up to three saves' time after the child's first save: kills land in the first, second
  // or third save that follows, or between two.
  std::uniform_real_distribution<double> delay(0.0, 3.0 * save);
  const int rounds = 250;
  int killedMidWrite = 0, seen[2] = {0, 0};
  for (int round = 0; round < rounds; ++round) {
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      // Child: save the two versions alternately until killed, saying once that the first
      // save is done, so the parent's delay counts from a running writer: on a loaded
      // machine a new process can wait longer for a core than a whole save takes.
      ::close(ready[0]);
      for (long i = 0;; ++i) {
        w.write(static_cast<int>(i % 2), dir);
        if (i == 0) {
          const char c = 'r';
          (void)!::write(ready[1], &c, 1);
          ::close(ready[1]);
        }
      }
    }
    ::close(ready[1]);
    char c = 0;
    ASSERT_EQ(::read(ready[0], &c, 1), 1) << "the writer died before its first save";
    ::close(ready[0]);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay(rng)));
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status));
    killedMidWrite += hiddenFiles(dir) > 0;
    int v = -1;
    ASSERT_NO_THROW(v = w.readVersion(dir)) << "round " << round;
    ASSERT_GE(v, 0) << "round " << round;
    ++seen[v];
  }
  // The kills did land inside writes (a temporary was left), and both versions were seen
  // on disk, so the test is not vacuous.
  EXPECT_GT(killedMidWrite, rounds / 10) << killedMidWrite;
  EXPECT_GT(seen[0], 0);
  EXPECT_GT(seen[1], 0);
  std::cout << w.name << ": " << killedMidWrite << " of " << rounds << " kills left a temporary file behind (killed mid-write); "
            << seen[0] << " times the old version A, " << seen[1] << " times B\n";
  // The next save removes the temporaries of the killed writers.
  w.write(0, dir);
  EXPECT_EQ(hiddenFiles(dir), 0);
}

INSTANTIATE_TEST_SUITE_P(EveryWriter, KillDuringSave, ::testing::ValuesIn(writers()),
                         [](const ::testing::TestParamInfo<Writer>& i) { return i.param.name; });

}  // namespace
}  // namespace spud
