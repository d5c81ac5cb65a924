// libFuzzer target: the session.json reader (core/session). The input is written as
// session.json into a scratch folder and read with readSession, as the CLI and the GUI
// do (JSON parsing, every field, path checks). An accepted manifest is written back and
// read again: the writer must produce a manifest the reader accepts.
#include <cstdint>

#include "core/session/session.h"
#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

int spud::fuzz::runSessionJson(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const fs::path dir = spud::fuzz::scratchDir() / "session";
  fs::create_directories(dir);
  spud::fuzz::writeInput("session/session.json", data, size);
  spud::Session s;
  try {
    s = spud::readSession(dir);
  } catch (const spud::Error&) {
    return 0;  // documented refusal
  }
  spud::fuzz::check(s.folder == dir, "the session folder is where session.json was read");
  const fs::path again = spud::fuzz::scratchDir() / "again";
  try {
    spud::writeSession(s, again);
    (void)spud::readSession(again);
  } catch (const spud::Error& e) {
    std::fprintf(stderr, "fuzz: an accepted session does not survive write + read: %s\n", e.what());
    std::abort();
  }
  return 0;
}

#ifdef SPUDLAB_FUZZ_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return spud::fuzz::runSessionJson(data, size);
}
#endif
