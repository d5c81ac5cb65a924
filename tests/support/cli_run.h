#pragma once
// Running spudlab-cli from a test, as a technician's shell would.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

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

// A scratch folder of this test process (CTest runs a file's tests in parallel processes).
inline std::filesystem::path processTempDir(const std::string& tag) {
  const auto d = std::filesystem::temp_directory_path() / ("spudlab-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace spud::test
