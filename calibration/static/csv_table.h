#pragma once
// A small comma-separated table with a header line, for the lab's hand-typed static
// test files (static/springs.csv, static/legs.csv). Every cell remembers its line and
// column so that errors can point the technician at the exact cell.
//
// Format: first non-blank, non-comment line is the header; '#' starts a comment line;
// blank lines are skipped; cells are trimmed; CRLF line ends and a UTF-8 byte-order mark
// are accepted. No quoting (the static files hold names and numbers only). A row with
// more non-empty cells than the header is refused (a decimal comma splits a number).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace spud::cal {

struct CsvRow {
  int line = 0;                     // 1-based line number in the file
  std::vector<std::string> cells;   // trimmed
};

class CsvTable {
 public:
  // `name` is what errors call the file ("springs.csv").
  static CsvTable parse(std::string_view text, std::string name);
  // Reads `path`; errors name the file by its file name.
  static CsvTable read(const std::filesystem::path& path);

  const std::string& name() const { return name_; }
  const std::vector<std::string>& header() const { return header_; }
  const std::vector<CsvRow>& rows() const { return rows_; }

  // 0-based index of the column called `column`; throws spud::InputError
  // ("springs.csv line 1: missing column 'd2_mm' (header is: ...)") when absent.
  int column(const std::string& column) const;

  // The cell of `row` in column `col` (0-based); throws InputError naming line and
  // 1-based column when the row is too short or the cell is empty.
  const std::string& text(const CsvRow& row, int col) const;
  // The cell as a finite number; throws InputError ("springs.csv line 4 column 3
  // (d1_mm): 'abc' is not a number") otherwise.
  double number(const CsvRow& row, int col) const;
  // "springs.csv line 4 column 3 (d1_mm)": the `where` of an error about one cell.
  std::string where(const CsvRow& row, int col) const;

 private:
  std::string name_;
  int headerLine_ = 0;
  std::vector<std::string> header_;
  std::vector<CsvRow> rows_;
};

}  // namespace spud::cal
