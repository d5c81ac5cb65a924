#include "calibration/static/csv_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace spud::cal {
namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

std::vector<std::string> split(std::string_view line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

CsvTable CsvTable::parse(std::string_view text, std::string name) {
  CsvTable t;
  t.name_ = std::move(name);
  int lineNo = 0;
  std::size_t pos = 0;
  // A UTF-8 byte-order mark (spreadsheet exports) is not part of the first header cell.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;
  while (pos <= text.size()) {
    const auto nl = text.find('\n', pos);
    const std::string_view raw = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++lineNo;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    if (t.header_.empty()) {
      t.header_ = split(line);
      t.headerLine_ = lineNo;
    } else {
      CsvRow row{lineNo, split(line)};
      // Empty trailing cells (a spreadsheet's trailing commas) are harmless; anything
      // else beyond the header's columns would be silently dropped, so it is refused.
      while (row.cells.size() > t.header_.size() && row.cells.back().empty()) row.cells.pop_back();
      if (row.cells.size() > t.header_.size())
        throw InputError(t.name_ + " line " + std::to_string(lineNo),
                         "the line has " + std::to_string(row.cells.size()) + " cells but the header has " +
                             std::to_string(t.header_.size()) + " (a decimal comma? write 1.55, not 1,55)");
      t.rows_.push_back(std::move(row));
    }
  }
  if (t.header_.empty()) throw InputError(t.name_, "the file is empty (no header line)");
  return t;
}

CsvTable CsvTable::read(const std::filesystem::path& path) {
  return parse(readFile(path), path.filename().string());
}

int CsvTable::column(const std::string& column) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == column) return static_cast<int>(i);
  std::string have;
  for (const auto& h : header_) have += (have.empty() ? "" : ",") + h;
  throw InputError(name_ + " line " + std::to_string(headerLine_),
                   "missing column '" + column + "' (the header is: " + have + ")");
}

std::string CsvTable::where(const CsvRow& row, int col) const {
  std::string w = name_ + " line " + std::to_string(row.line) + " column " + std::to_string(col + 1);
  if (col >= 0 && col < static_cast<int>(header_.size())) w += " (" + header_[col] + ")";
  return w;
}

const std::string& CsvTable::text(const CsvRow& row, int col) const {
  if (col >= static_cast<int>(row.cells.size()))
    throw InputError(where(row, col), "the line has only " + std::to_string(row.cells.size()) + " cells");
  const std::string& s = row.cells[col];
  if (s.empty()) throw InputError(where(row, col), "the cell is empty");
  return s;
}

double CsvTable::number(const CsvRow& row, int col) const {
  const std::string& s = text(row, col);
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw InputError(where(row, col), "'" + s + "' is not a number");
  return v;
}

}  // namespace spud::cal
