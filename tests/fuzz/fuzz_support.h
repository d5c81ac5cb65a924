#pragma once
// Shared by the libFuzzer targets in this folder: a per-process scratch folder for the
// readers that take a path, and the rule for what counts as a finding.
//
// Scratch files go to $SPUDLAB_FUZZ_SCRATCH, else /dev/shm, else the temp folder.
//
// A reader may refuse its input with a spud::Error (InputError, NumericalError): that is
// its documented contract. Anything else is a finding and ends the run: a sanitizer
// report, an abort, a hang (libFuzzer -timeout), an allocation beyond -malloc_limit_mb,
// an uncaught exception of another type (std::terminate aborts), or a result that breaks
// the reader's own invariants (check() aborts with a message).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace spud::fuzz {

inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    // libFuzzer ends a timed run with _Exit (no atexit): SPUDLAB_FUZZ_SCRATCH lets the
    // caller put the scratch folders where it cleans up (scripts/reliability.sh does).
    std::error_code ec;
    const char* env = std::getenv("SPUDLAB_FUZZ_SCRATCH");
    const fs::path base = env && *env                        ? fs::path(env)
                          : fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm")
                                                              : fs::temp_directory_path();
    fs::path d = base / ("spudlab-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::atexit([] {
      std::error_code e;
      std::filesystem::remove_all(scratchDir(), e);
    });
    return d;
  }();
  return dir;
}

// Writes the input bytes to scratchDir()/name and returns the path.
inline std::filesystem::path writeInput(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = scratchDir() / name;
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  f.close();
  if (!f) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", p.c_str());
    std::abort();
  }
  return p;
}

// An invariant of a reader's result: a broken one is a finding.
inline void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz: invariant broken: %s\n", what);
    std::abort();
  }
}

// The bodies of the five targets (fuzz_*.cpp). Built with SPUDLAB_FUZZ_ENTRY each file
// also defines libFuzzer's LLVMFuzzerTestOneInput; without it the regression test
// (tests/reliability/regressions) replays corpora and crash inputs through them.
int runScopeCsv(const std::uint8_t* data, std::size_t size);
int runSessionJson(const std::uint8_t* data, std::size_t size);
int runStaticTables(const std::uint8_t* data, std::size_t size);
int runWav(const std::uint8_t* data, std::size_t size);
int runVlabCase(const std::uint8_t* data, std::size_t size);

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace spud::fuzz
