// Every file of tests/data/bad/ (make_corpus.py there writes them, one quirk per file)
// fed to its reader: a refused file gives exactly the expected message (file, line and
// column where there is one, what was expected); a file the reader accepts legitimately
// (BOM + CRLF, an 8-channel or 384 kHz WAV, a non-monotonic time column with its
// warning) is checked for what it holds. The same refused files through spudlab-cli
// must exit non-zero and print the message on stderr.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "acquisition/excitation/wav_file.h"
#include "acquisition/scope/scope_import.h"
#include "calibration/static/legs_csv.h"
#include "calibration/static/springs_csv.h"
#include "core/session/session.h"
#include "core/util/error.h"
#include "tests/support/cli_run.h"
#include "tests/support/expect_close.h"
#include "tools/virtual_lab/vlab_case.h"

using namespace spud;

namespace {

std::string bad(const std::string& name) { return test::testDataPath("bad/" + name); }

enum class Reader { Scope, Session, Springs, Legs, Wav, VlabCase };

// Runs the reader on the file; "" when it accepts it, else the message of the
// spud::Error it throws. Any other exception escapes and fails the test.
std::string messageOf(Reader r, const std::string& path) {
  try {
    switch (r) {
      case Reader::Scope: acq::importScopeCsv(path); break;
      case Reader::Session: readSession(path); break;
      case Reader::Springs: cal::readSpringsCsv(path); break;
      case Reader::Legs: cal::readLegsCsv(path); break;
      case Reader::Wav: acq::readWav(path); break;
      case Reader::VlabCase: vlab::readCase(path); break;
    }
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// The command a technician would run on the file.
std::string cliFor(Reader r, const std::string& path, const std::filesystem::path& scratch) {
  switch (r) {
    case Reader::Scope: return "scope " + path;
    case Reader::Session: return "modes " + path;
    case Reader::Springs: return "calibrate springs " + path + " --half-length 0.065";
    case Reader::Legs: return "calibrate legs " + path;
    case Reader::Wav: return "wavinfo " + path;
    case Reader::VlabCase:
      return "vlab " + path + " --out " + (scratch / "out").string() + " --truth " + (scratch / "truth.json").string();
  }
  return "";
}

struct Refused {
  const char* file;
  Reader reader;
  const char* message;  // after "<path>: " when `withPath`, else the whole message
  bool withPath = false;  // the reader names the file by its full path (session, WAV, case)
};

std::ostream& operator<<(std::ostream& os, const Refused& c) { return os << c.file; }

const std::vector<Refused>& refusedFiles() {
  static const std::vector<Refused> v = {
      // --- oscilloscope CSV: messages name the file as the technician sees it
      {"scope-empty.csv", Reader::Scope, "scope-empty.csv: the file is empty"},
      {"scope-header-only.csv", Reader::Scope, "scope-header-only.csv line 1: header but no data rows"},
      {"scope-ragged-rows.csv", Reader::Scope,
       "scope-ragged-rows.csv line 5: row has 2 fields but the header describes 3 columns (ragged row)"},
      {"scope-decimal-comma.csv", Reader::Scope,
       "scope-decimal-comma.csv line 2 column 3: row has a value beyond the 2 columns the header describes (a "
       "decimal comma in a comma-separated file?)"},
      {"scope-nan-time.csv", Reader::Scope,
       "scope-nan-time.csv line 5 column 1: the time value 'nan' is not a finite number"},
      {"scope-duplicate-channels.csv", Reader::Scope,
       "scope-duplicate-channels.csv: columns 2 and 3 are both named 'CH1'; channel names must be unique"},
      {"scope-negative-interval.csv", Reader::Scope,
       "scope-negative-interval.csv line 2 column 4: the Increment (sample interval) must be a positive number, got "
       "-1.000000e-03"},
      // --- session.json: the reader names the manifest by the path it was given
      {"session-empty.json", Reader::Session, "the file is empty", true},
      {"session-truncated.json", Reader::Session,
       "not valid JSON: [json.exception.parse_error.101] parse error at line 17, column 21: syntax error while "
       "parsing object - unexpected end of input; expected '}'",
       true},
      {"session-wrong-type.json", Reader::Session, "channels[1].sensitivity: expected a number, got a string", true},
      {"session-missing-field.json", Reader::Session, "rig.legs[0].length: required field is missing", true},
      {"session-unknown-version.json", Reader::Session,
       "format: unsupported session format 'spudlab-session/2' (this SpudLab reads spudlab-session/1)", true},
      // --- static tables
      {"springs-empty.csv", Reader::Springs, "springs-empty.csv: the file is empty (no header line)"},
      {"springs-header-only.csv", Reader::Springs, "springs-header-only.csv: no load steps below the header"},
      {"springs-ragged-rows.csv", Reader::Springs,
       "springs-ragged-rows.csv line 3 column 4 (d2_mm): the line has only 3 cells"},
      {"springs-decimal-comma.csv", Reader::Springs,
       "springs-decimal-comma.csv line 2: the line has 7 cells but the header has 4 (a decimal comma? write 1.55, "
       "not 1,55)"},
      {"springs-nan.csv", Reader::Springs, "springs-nan.csv line 3 column 3 (d1_mm): 'nan' is not a number"},
      {"springs-inf.csv", Reader::Springs, "springs-inf.csv line 3 column 2 (force_kN): 'inf' is not a number"},
      {"springs-1e308.csv", Reader::Springs, "springs-1e308.csv line 3 column 2 (force_kN): '1e308' kN is out of range"},
      {"legs-missing-column.csv", Reader::Legs,
       "legs-missing-column.csv line 1: missing column 'd2_mm' (the header is: test,mass_kg,d1_mm)"},
      // --- WAV (libsndfile's reason where it refuses the file itself)
      {"wav-empty.wav", Reader::Wav, "cannot read the sound file: Format not recognised.", true},
      {"wav-truncated-header.wav", Reader::Wav,
       "cannot read the sound file: Error in WAV file. No 'data' chunk marker.", true},
      {"wav-0-frames.wav", Reader::Wav, "the sound file holds no samples (0 frames)", true},
      // --- virtual-lab case file
      {"vlab-case-wrong-type.json", Reader::VlabCase, "noise_percent: expected a number, got a string", true},
      {"vlab-case-negative-records.json", Reader::VlabCase, "shaker.records: expected 0 to 1000, got -3", true},
  };
  return v;
}

std::string expected(const Refused& c) { return c.withPath ? bad(c.file) + ": " + c.message : c.message; }

class BadInputRefused : public ::testing::TestWithParam<Refused> {};

TEST_P(BadInputRefused, ReaderGivesTheExactMessage) {
  const Refused& c = GetParam();
  EXPECT_EQ(messageOf(c.reader, bad(c.file)), expected(c));
}

TEST_P(BadInputRefused, CliExitsNonZeroWithTheMessage) {
  const Refused& c = GetParam();
  const auto scratch = test::processTempDir("bad-input");
  const auto err = scratch / "stderr.txt";
  const test::CliRun r = test::runCli(cliFor(c.reader, bad(c.file), scratch), err.string());
  EXPECT_NE(r.rc, 0) << r.out;
  EXPECT_NE(test::slurp(err).find(expected(c)), std::string::npos) << "stderr: " << test::slurp(err);
  std::filesystem::remove_all(scratch);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputRefused, ::testing::ValuesIn(refusedFiles()),
                         [](const ::testing::TestParamInfo<Refused>& i) {
                           std::string n = i.param.file;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

// Every file in the folder is in one of the tables (a new quirk file needs its case).
TEST(BadInputCorpus, EveryFileHasACase) {
  std::vector<std::string> known;
  for (const Refused& c : refusedFiles()) known.push_back(c.file);
  for (const char* f : {"scope-bom-crlf.csv", "scope-nan.csv", "scope-inf.csv", "scope-1e308.csv",
                        "scope-nonmonotonic-time.csv", "scope-2gb-record-length.csv", "springs-bom-crlf.csv",
                        "wav-8-channels.wav", "wav-8bit.wav", "wav-384khz.wav", "wav-2gb-claimed-length.wav"})
    known.push_back(f);
  for (const auto& e : std::filesystem::directory_iterator(test::testDataPath("bad"))) {
    const std::string n = e.path().filename().string();
    if (n == "make_corpus.py" || n == "README.md") continue;
    EXPECT_NE(std::find(known.begin(), known.end(), n), known.end()) << n << " has no test case";
  }
}

// --- Files the readers accept: what they hold, and the warnings that go with them.

bool hasWarning(const acq::ScopeRecord& r, std::size_t line, const std::string& message) {
  for (const auto& w : r.warnings)
    if (w.line == line && w.message == message) return true;
  return false;
}

std::string warningsOf(const acq::ScopeRecord& r) {
  std::string s;
  for (const auto& w : r.warnings) s += "  line " + std::to_string(w.line) + ": " + w.message + "\n";
  return s;
}

TEST(BadInputAccepted, ScopeBomCrlfImportsLikeAPlainFile) {
  const acq::ScopeRecord r = acq::importScopeCsv(bad("scope-bom-crlf.csv"));
  ASSERT_EQ(r.channels.size(), 2u);
  EXPECT_EQ(r.channels[0].name, "CH1");  // not "\xEF\xBB\xBFtime" shifting the columns
  EXPECT_EQ(r.samples(), 5u);
  EXPECT_DOUBLE_EQ(r.sampleInterval, 1e-3);
  EXPECT_DOUBLE_EQ(r.channels[0].values[4], 0.4);
  EXPECT_DOUBLE_EQ(r.channels[1].values[4], -0.2);
  EXPECT_TRUE(r.uniformTime);
  EXPECT_TRUE(r.warnings.empty()) << warningsOf(r);
}

TEST(BadInputAccepted, ScopeNanSampleIsStoredAsNanWithAWarning) {
  const acq::ScopeRecord r = acq::importScopeCsv(bad("scope-nan.csv"));
  ASSERT_EQ(r.samples(), 6u);
  EXPECT_TRUE(std::isnan(r.channels[0].values[3]));
  EXPECT_EQ(r.channels[0].invalidSamples, 1u);
  EXPECT_TRUE(hasWarning(r, 5, "CH1: 1 sample(s) empty or NaN, stored as NaN; first at this line")) << warningsOf(r);
}

TEST(BadInputAccepted, ScopeInfinityAndHugeValuesAreClipped) {
  for (const char* f : {"scope-inf.csv", "scope-1e308.csv"}) {
    const acq::ScopeRecord r = acq::importScopeCsv(bad(f));
    ASSERT_EQ(r.samples(), 6u) << f;
    EXPECT_TRUE(std::isinf(r.channels[0].values[3])) << f;
    EXPECT_EQ(r.channels[0].clippedSamples, 1u) << f;
    EXPECT_TRUE(hasWarning(r, 5,
                           "CH1: 1 clipped sample(s) (overflow marker, infinity or rail); first at this line"))
        << f << "\n" << warningsOf(r);
  }
}

TEST(BadInputAccepted, ScopeNonMonotonicTimeIsKeptAndReported) {
  const acq::ScopeRecord r = acq::importScopeCsv(bad("scope-nonmonotonic-time.csv"));
  EXPECT_EQ(r.samples(), 6u);
  EXPECT_FALSE(r.uniformTime);
  EXPECT_FALSE(r.time.empty());  // the column as read, not a made-up grid
  EXPECT_TRUE(hasWarning(r, 5, "time does not increase (1 steps back or repeated); first at this line")) << warningsOf(r);
}

TEST(BadInputAccepted, ScopeClaimed2GbRecordIsATruncatedExportNotAnAllocation) {
  const acq::ScopeRecord r = acq::importScopeCsv(bad("scope-2gb-record-length.csv"));
  EXPECT_EQ(r.format, acq::ScopeFormat::Tektronix);
  EXPECT_EQ(r.samples(), 5u);
  EXPECT_LT(r.channels[0].values.capacity(), 1000u);
  EXPECT_TRUE(hasWarning(r, 0, "header states 2147483648 samples but the file holds 5 (truncated export?)"))
      << warningsOf(r);
}

TEST(BadInputAccepted, SpringsBomCrlfReadsEveryStep) {
  const auto s = cal::readSpringsCsv(bad("springs-bom-crlf.csv"));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].name, "A");
  ASSERT_EQ(s[0].steps.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0].steps[1].force, 400.0);
  EXPECT_DOUBLE_EQ(s[0].steps[1].d2, 3.12e-3);
  EXPECT_EQ(s[1].name, "B");
  EXPECT_EQ(s[1].lines[0], 4);
}

// make_corpus.py's sample pattern: ((i * 7 + c * 13) % 64 - 32) / 64 FS.
double patternSample(int i, int c) { return ((i * 7 + c * 13) % 64 - 32) / 64.0; }

TEST(BadInputAccepted, WavEightChannels) {
  const acq::WavData d = acq::readWav(bad("wav-8-channels.wav"));
  EXPECT_EQ(d.channels, 8);
  EXPECT_EQ(d.frames, 64);
  EXPECT_EQ(d.rateHz, 48000);
  EXPECT_EQ(d.sampleFormat, "pcm16");
  for (int c = 0; c < 8; ++c)
    for (int i = 0; i < 64; ++i) EXPECT_DOUBLE_EQ(d.samples(i, c), patternSample(i, c)) << i << "," << c;
}

TEST(BadInputAccepted, WavEightBit) {
  const acq::WavData d = acq::readWav(bad("wav-8bit.wav"));
  EXPECT_EQ(d.channels, 1);
  EXPECT_EQ(d.frames, 64);
  EXPECT_EQ(d.rateHz, 8000);
  EXPECT_EQ(d.sampleFormat, "pcm8");
  // 8-bit WAV is offset binary: code 128 + v * 128, v = k/64 exact in 8 bits.
  for (int i = 0; i < 64; ++i) EXPECT_DOUBLE_EQ(d.samples(i, 0), patternSample(i, 0)) << i;
}

TEST(BadInputAccepted, WavClaiming2GbReadsTheFramesPresentWithAWarning) {
  const acq::WavData d = acq::readWav(bad("wav-2gb-claimed-length.wav"));
  EXPECT_EQ(d.frames, 64);  // read in blocks: no allocation from the claimed 2^30 frames
  for (int i = 0; i < 64; ++i) EXPECT_DOUBLE_EQ(d.samples(i, 0), patternSample(i, 0)) << i;
  ASSERT_EQ(d.warnings.size(), 2u);
  EXPECT_EQ(d.warnings[0], "the RIFF chunk states 2147483428 bytes but the file holds 164 (a truncated copy?); the 64 "
                           "frames present were read");
  EXPECT_EQ(d.warnings[1], "the data chunk states 2147483392 bytes but the file holds 128 (a truncated copy?); the 64 "
                           "frames present were read");
}

TEST(BadInputAccepted, Wav384kHz) {
  const acq::WavData d = acq::readWav(bad("wav-384khz.wav"));
  EXPECT_EQ(d.rateHz, 384000);
  EXPECT_EQ(d.frames, 64);
  for (int i = 0; i < 64; ++i) EXPECT_DOUBLE_EQ(d.samples(i, 0), patternSample(i, 0)) << i;
}

}  // namespace

// Too large to keep in the corpus: a "CSV" whose second line never ends (a binary file,
// a file without line ends) is refused at 64 MiB instead of growing a line buffer to the
// size of the file.
TEST(BadInputGenerated, ScopeLineLongerThan64MiBIsRefused) {
  const auto dir = test::processTempDir("bad-input-long-line");
  const auto path = dir / "no-line-ends.csv";
  {
    std::ofstream f(path, std::ios::binary);
    f << "time,CH1\n";
    const std::string block(1 << 20, '7');
    for (int i = 0; i < 65; ++i) f << block;
  }
  EXPECT_EQ(messageOf(Reader::Scope, path.string()),
            "no-line-ends.csv line 2: line longer than 64 MiB; this is not a text export");
  std::filesystem::remove_all(dir);
}

// Memory limits (issue 10). A session.json, table or case file larger than the 64 MiB a
// text file may hold is refused before it is read: a sparse 65 MiB file, so the test
// writes nothing to disk. The same limit applies to every reader through readFile.
TEST(BadInputGenerated, ATextFileAboveTheSizeLimitIsRefusedBeforeItIsRead) {
  const auto dir = test::processTempDir("bad-input-huge-manifest") / "session";
  std::filesystem::create_directories(dir);
  const auto manifest = dir / "session.json";
  { std::ofstream(manifest) << "{"; }
  std::filesystem::resize_file(manifest, (std::uintmax_t{65} << 20));
  EXPECT_EQ(messageOf(Reader::Session, dir.string()),
            manifest.string() + ": the file is 68157440 bytes, more than the 67108864 bytes a text file SpudLab reads may hold; "
                                "this is not a session, table or case file");
  std::filesystem::remove_all(dir.parent_path());
}

// A scope record larger than the import's value limit is refused at the row that crosses
// it, naming the line, instead of exhausting memory (the default limit is 2^28 values, a
// file of gigabytes: the test lowers it).
TEST(BadInputGenerated, AScopeRecordAboveTheValueLimitIsRefusedAtItsLine) {
  std::string csv = "time,CH1,CH2\n";
  for (int i = 0; i < 100; ++i) csv += std::to_string(i * 1e-3) + ",0.1,0.2\n";
  acq::ImportOptions o;
  o.maxSamples = 150;  // 50 rows of time + 2 channels
  try {
    acq::importScopeCsvText(csv, "big.csv", o);
    FAIL() << "a record above the limit must be refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "big.csv line 52: the record is larger than the 150 values SpudLab imports at once "
                                     "(50 rows of 3 columns read so far); export a shorter record or fewer channels");
  }
  o.maxSamples = 300;
  EXPECT_EQ(acq::importScopeCsvText(csv, "big.csv", o).samples(), 100u);
}
