// The fuzz targets' findings stay fixed. Each crash input found by a libFuzzer run is kept
// in inputs/<target>/ and replayed here through the target's own body (a finding aborts
// or throws something other than spud::Error), together with the seed corpus of every
// target; the inputs whose fix is a clear refusal also have their exact message checked.
// To add a finding: copy the crash-<sha> file from the run's -artifact_prefix folder into
// inputs/<target>/ under a name that says what it is, fix the reader, add its message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "acquisition/scope/scope_import.h"
#include "calibration/static/springs_csv.h"
#include "core/session/session.h"
#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"
#include "tools/virtual_lab/vlab_case.h"

using namespace spud;
namespace fs = std::filesystem;

namespace {

using Body = int (*)(const std::uint8_t*, std::size_t);

std::string bytesOf(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

// What a replay ran and how many inputs escaped with an exception that is not a
// spud::Error (a broken result invariant aborts the test process inside the body).
struct Replay {
  int seeds = 0, findings = 0, escaped = 0;
};

// Runs every file of `dir` (if it exists) through `body`; counts them and the escapes.
void replay(const fs::path& dir, Body body, int& count, int& escaped) {
  if (!fs::is_directory(dir)) return;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string b = bytesOf(e.path());
    try {
      body(reinterpret_cast<const std::uint8_t*>(b.data()), b.size());
    } catch (const std::exception& x) {
      ADD_FAILURE() << e.path().string() << ": " << x.what();
      ++escaped;
    }
    ++count;
  }
}

// The seed corpus, the kept findings and the empty input (libFuzzer tries it first).
Replay replayTarget(const std::string& target, Body body) {
  Replay r;
  replay(fs::path(SPUDLAB_FUZZ_CORPUS_DIR) / target, body, r.seeds, r.escaped);
  replay(fs::path(SPUDLAB_FUZZ_REGRESSION_DIR) / target, body, r.findings, r.escaped);
  try {
    body(nullptr, 0);
  } catch (const std::exception& x) {
    ADD_FAILURE() << "empty input: " << x.what();
    ++r.escaped;
  }
  return r;
}

std::string input(const std::string& rel) { return (fs::path(SPUDLAB_FUZZ_REGRESSION_DIR) / rel).string(); }

template <class F>
std::string messageOf(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// Every target: there is a seed corpus to replay, and no input (seeds, kept findings, the
// empty input) escapes with anything but a SpudLab error.
struct Target {
  const char* name;
  Body body;
};

class FuzzReplay : public ::testing::TestWithParam<Target> {};

TEST_P(FuzzReplay, SeedsAndFindingsReplayWithoutEscapes) {
  const Replay r = replayTarget(GetParam().name, GetParam().body);
  EXPECT_GT(r.seeds, 0) << "no seed corpus for " << GetParam().name;
  EXPECT_EQ(r.escaped, 0) << GetParam().name << ": " << r.escaped << " of " << r.seeds + r.findings + 1 << " inputs escaped";
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplay,
                         ::testing::Values(Target{"scope_csv", fuzz::runScopeCsv}, Target{"session_json", fuzz::runSessionJson},
                                           Target{"static_tables", fuzz::runStaticTables}, Target{"wav", fuzz::runWav},
                                           Target{"vlab_case", fuzz::runVlabCase}),
                         [](const ::testing::TestParamInfo<Target>& i) { return std::string(i.param.name); });

// fuzz_session_json: a number beyond the double range made nlohmann::json throw
// out_of_range (not parse_error), which escaped readSession as a non-SpudLab exception.
TEST(FuzzFindings, SessionNumberOverflowIsInvalidJson) {
  const std::string p = input("session_json/number-overflow.json");
  EXPECT_EQ(messageOf([&] { readSession(p); }),
            p + ": not valid JSON: [json.exception.out_of_range.406] number overflow parsing "
                "'0.4444444444444444444444444444444444444444444444444444444444444444e44444444444'");
}

// fuzz_vlab_case: the same escape in readCase.
TEST(FuzzFindings, VlabCaseNumberOverflowIsInvalidJson) {
  const std::string p = input("vlab_case/number-overflow.json");
  EXPECT_EQ(messageOf([&] { vlab::readCase(p); }),
            p + ": not valid JSON: [json.exception.out_of_range.406] number overflow parsing '" + std::string(400, '5') +
                "'");
}

// fuzz_static_tables: 1e308 kN is a finite number in the file but infinite in N; the
// reader accepted an infinite force.
TEST(FuzzFindings, SpringForceThatOverflowsInSiIsRefused) {
  EXPECT_EQ(messageOf([] { cal::readSpringsCsv(input("static_tables/force-1e308.csv")); }),
            "force-1e308.csv line 3 column 2 (force_kN): '1e308' kN is out of range");
}

// fuzz_scope_csv (second 10-minute run, ASan heap-use-after-free): a Rigol title row with
// "Increment" before "Start" and a units row that ends between them; only the Increment
// column was checked against the units row, so the Start cell was read past its end.
// rigol-increment-before-start.csv is the fuzzer's input, the other one its essence.
TEST(FuzzFindings, RigolStartCellBeyondTheUnitsRowIsRefused) {
  const std::string p = input("scope_csv/rigol-start-title-beyond-units-row.csv");
  acq::ImportOptions rigol;
  rigol.format = acq::ScopeFormat::Rigol;
  EXPECT_EQ(messageOf([&] { acq::importScopeCsv(p, rigol); }),
            "rigol-start-title-beyond-units-row.csv line 2 column 4: the Start/Increment values under the title row "
            "are missing or not numbers");
}
