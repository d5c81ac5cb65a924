#pragma once
// What a vendor header parser tells the data reader: where the data starts, which
// columns hold time and channels, and how to turn the text into seconds and volts.
// Internal to acquisition/scope.
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/scope/scope_record.h"

namespace spud::acq::detail {

struct ColumnSpec {
  std::size_t column = 0;  // 0-based field index in a data row
  std::string name;        // canonical name (CH1..)
  std::string label;       // title as written
  std::string fileUnit;    // unit as written
  std::string unit = "V";  // unit after scaling
  double scale = 1.0;      // file value * scale = value in `unit`
  double probe = std::numeric_limits<double>::quiet_NaN();
};

// How the time of a row is known.
enum class TimeMode {
  Column,       // an explicit time column (timeColumn, timeScale)
  IndexColumn,  // a sample-index column: t = start + index * increment (Rigol X, OWON index)
  RowIndex,     // t = start + row * increment (Rigol without X, GW Instek raw)
  None          // nothing in the file (R&S without time): ImportOptions::sampleInterval
};

struct Layout {
  ScopeFormat format = ScopeFormat::Plain;
  std::string model;
  char delim = ',';
  bool decimalComma = false;
  std::size_t dataStartLine = 1;  // 1-based first data line
  TimeMode timeMode = TimeMode::Column;
  std::size_t timeColumn = 0;
  double timeScale = 1.0;  // file time * scale = s
  double start = 0.0;      // s, for IndexColumn / RowIndex
  double increment = std::numeric_limits<double>::quiet_NaN();  // s
  std::vector<ColumnSpec> channels;
  std::optional<std::size_t> secondTimeColumn;  // Tek MDO: block 2's own TIME, must match
  std::optional<std::size_t> declaredLength;    // Record/Memory Length of the header
  std::size_t declaredSegments = 1, declaredSegmentSize = 0;  // LeCroy sequence mode
  bool rawCodes = false;                        // GW Instek raw ADC codes (no volts)
  std::map<std::string, std::string> metadata;
  std::vector<ImportWarning> warnings;
};

// The first lines of a file, copied (the reader's views do not survive the next call).
struct Prefix {
  std::vector<std::string> lines;  // lines[0] is line 1
  std::string source;              // file name for messages
  bool reachedEnd = false;         // the whole file fits in `lines`
};

// Detection and header parsers (one per vendor family).
ScopeFormat detectFormat(const Prefix& p);
Layout parseTektronixHeader(const Prefix& p);
Layout parseRigolHeader(const Prefix& p);
Layout parseKeysightHeader(const Prefix& p);
Layout parseSiglentHeader(const Prefix& p);
Layout parsePicoScopeHeader(const Prefix& p);
Layout parseLeCroyHeader(const Prefix& p);
Layout parseOwonHeader(const Prefix& p);
Layout parseGwInstekHeader(const Prefix& p);
Layout parseHeaderlessOrPlain(const Prefix& p, ScopeFormat asFormat);

// Helpers shared by the parsers.
char guessDelimiter(const std::string& line);
std::string where(const Prefix& p, std::size_t line);  // "file.csv line 7"
std::vector<std::string> cells(const std::string& line, char delim);  // trimmed, quotes stripped
// Parses the unit of a column title such as "CH1 (mV)", "time[s]", "CH1_Voltage(mV)".
std::string unitInTitle(const std::string& title);
// Builds a ColumnSpec with unit scaling, warning on an unknown unit.
ColumnSpec makeChannel(std::size_t column, const std::string& title, const std::string& fileUnit, Layout& L,
                       std::size_t line);
bool isNumericRow(const std::string& line, char delim, bool decimalComma);
// A sample or segment count written as a number in a header ("Record Length,1.0E+04"):
// nullopt unless it is a whole number in [0, 2^53] (a cast of anything else to size_t
// is undefined behaviour).
std::optional<std::size_t> headerCount(double v);

}  // namespace spud::acq::detail
