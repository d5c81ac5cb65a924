#pragma once
// Running spudlab-cli from a test, as a technician's shell would.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace spud::test {

struct CliRun {
  int rc = -1;      // exit code (-1 if the process did not exit normally)
  std::string out;  // everything written to stdout
};

// Runs `spudlab-cli args`; stderr goes to `stderrTo`: a file path, "/dev/null", or "&1" to
// merge it into `out`.
inline CliRun runCli(const std::string& args, const std::string& stderrTo = "/dev/null") {
  CliRun r;
  const std::string cmd = std::string(SPUDLAB_CLI) + " " + args + " 2>" + stderrTo;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) r.out.append(buf, n);
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// The scratch folders this process made, removed when it exits so that test runs leave
// nothing behind; set SPUDLAB_KEEP_TEST_FILES to keep them for a post-mortem.
struct ScratchFolders {
  std::vector<std::filesystem::path> made;
  ~ScratchFolders() {
    if (std::getenv("SPUDLAB_KEEP_TEST_FILES")) return;
    for (const auto& d : made) {
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    }
  }
};

// A scratch folder of this test process (CTest runs a file's tests in parallel processes).
inline std::filesystem::path processTempDir(const std::string& tag) {
  static ScratchFolders folders;
  const auto d = std::filesystem::temp_directory_path() / ("spudlab-" + tag + "-" + std::to_string(::getpid()));
  if (std::find(folders.made.begin(), folders.made.end(), d) == folders.made.end()) folders.made.push_back(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace spud::test
