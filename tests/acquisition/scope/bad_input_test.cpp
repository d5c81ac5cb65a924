// Each kind of bad input gives an InputError that names the file, line and column.
#include <gtest/gtest.h>

#include "acquisition/scope/scope_import.h"
#include "core/util/error.h"

using namespace spud;

namespace {
// The message of the InputError the import throws ("" if none).
std::string errorOf(const std::string& text, const std::string& name = "bad.csv", acq::ImportOptions o = {}) {
  try {
    acq::importScopeCsvText(text, name, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ScopeBadInput, EmptyFile) {
  EXPECT_EQ(errorOf(""), "bad.csv: the file is empty");
  EXPECT_EQ(errorOf("\n\r\n  \n"), "bad.csv: the file is empty");
}

TEST(ScopeBadInput, HeaderOnly) {
  EXPECT_EQ(errorOf("time,CH1,CH2\n"), "bad.csv line 1: header but no data rows");
  EXPECT_EQ(errorOf("x-axis,1,2\nsecond,Volt,Volt\n"), "bad.csv line 2: header but no data rows");
}

TEST(ScopeBadInput, RaggedRowNamesItsLine) {
  EXPECT_EQ(errorOf("time,CH1,CH2\n0,1,2\n1,2\n"),
            "bad.csv line 3: row has 2 fields but the header describes 3 columns (ragged row)");
}

TEST(ScopeBadInput, TextCellInsideDataNamesLineAndColumn) {
  std::string text = "time,CH1,CH2\n";
  for (int i = 0; i < 900; ++i) text += std::to_string(i) + ",1,2\n";
  text += "900,1,oops\n";
  EXPECT_EQ(errorOf(text), "bad.csv line 902 column 3: 'oops' is not a number");
}

TEST(ScopeBadInput, EmptyTimeCell) {
  EXPECT_EQ(errorOf("time,CH1\n0,1\n,2\n"), "bad.csv line 3 column 1: the time value is empty");
}

TEST(ScopeBadInput, UnknownLayout) {
  const std::string e = errorOf("hello world\nthis is not a scope file\n");
  EXPECT_EQ(e.rfind("bad.csv: unrecognised oscilloscope layout (first line 'hello world')", 0), 0u) << e;
}

TEST(ScopeBadInput, ForcedFormatThatDoesNotFit) {
  acq::ImportOptions o;
  o.format = acq::ScopeFormat::LeCroy;
  EXPECT_EQ(errorOf("time,CH1\n0,1\n", "bad.csv", o), "bad.csv: LeCroy layout without a Time,Ampl title row");
  o.format = acq::ScopeFormat::Rigol;
  EXPECT_EQ(errorOf("X,CH1,Start,Increment,\nSequence,Volt,abc,1e-3\n0,1,\n", "bad.csv", o),
            "bad.csv line 2 column 4: the Start/Increment values under the title row are missing or not numbers");
}

TEST(ScopeBadInput, MissingFile) {
  try {
    acq::importScopeCsv("/nonexistent/F01.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/F01.csv: cannot open the file for reading");
  }
}

TEST(ScopeBadInput, UnknownFormatName) {
  EXPECT_THROW(acq::parseFormatName("yokogawa", "--format"), InputError);
}
