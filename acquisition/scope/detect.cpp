// Vendor detection from the first lines, and helpers shared by the header parsers.
// Detection looks only at structural signatures the real exports have (see
// ../shared/realdata/scope-csv/PROVENANCE.md), never at file names, except for the
// header-less Rohde & Schwarz "*.Wfm.csv" files whose content has no signature at all.
#include <algorithm>

#include <cmath>

#include "acquisition/scope/csv_fields.h"
#include "acquisition/scope/layout.h"
#include "core/util/error.h"

namespace spud::acq::detail {

std::string where(const Prefix& p, std::size_t line) { return p.source + " line " + std::to_string(line); }

char guessDelimiter(const std::string& line) {
  if (line.find(';') != std::string::npos) return ';';
  if (line.find(',') != std::string::npos) return ',';
  if (line.find('\t') != std::string::npos) return '\t';
  return ',';
}

std::vector<std::string> cells(const std::string& line, char delim) {
  std::vector<std::string_view> f;
  splitFields(line, delim, f, true);
  std::vector<std::string> out;
  out.reserve(f.size());
  for (auto v : f) out.emplace_back(trim(v));
  return out;
}

bool isNumericRow(const std::string& line, char delim, bool decimalComma) {
  std::vector<std::string_view> f;
  splitFields(line, delim, f);
  int numbers = 0;
  for (auto v : f) {
    double d;
    const NumberStatus s = parseNumber(v, decimalComma, d);
    if (s == NumberStatus::NotANumber) return false;
    if (s == NumberStatus::Ok) ++numbers;
  }
  return numbers > 0;
}

std::string unitInTitle(const std::string& title) {
  const auto open = title.find_last_of("([");
  if (open == std::string::npos) return "";
  const auto close = title.find_first_of(")]", open);
  if (close == std::string::npos) return "";
  return title.substr(open + 1, close - open - 1);
}

std::optional<std::size_t> headerCount(double v) {
  if (!(v >= 0.0 && v <= 9007199254740992.0) || v != std::floor(v)) return std::nullopt;
  return static_cast<std::size_t>(v);
}

ColumnSpec makeChannel(std::size_t column, const std::string& title, const std::string& fileUnit, Layout& L,
                       std::size_t line) {
  ColumnSpec c;
  c.column = column;
  c.label = title;
  c.name = canonicalChannelName(title);
  c.fileUnit = fileUnit;
  if (fileUnit.empty()) {
    c.unit = "V";  // every export here is volts unless it says otherwise
    return c;
  }
  std::string si;
  c.scale = unitScale(fileUnit, si);
  if (si == "V") {
    c.unit = "V";
  } else {
    c.unit = fileUnit;
    c.scale = 1.0;
    L.warnings.push_back({line, "channel " + c.name + " has unit '" + fileUnit +
                                    "', which is not a voltage; its values are kept as written"});
  }
  return c;
}

namespace {
std::string firstCell(const std::string& line) {
  return lower(cells(line, guessDelimiter(line)).front());
}
}  // namespace

ScopeFormat detectFormat(const Prefix& p) {
  const auto& L = p.lines;
  if (L.empty()) return ScopeFormat::Auto;
  const std::string l0 = lower(L[0]);
  const std::string c0 = firstCell(L[0]);
  const std::string c1 = L.size() > 1 ? firstCell(L[1]) : "";
  if (l0.rfind("lecroy", 0) == 0) return ScopeFormat::LeCroy;
  if (l0.rfind("record length,analog", 0) == 0) return ScopeFormat::Siglent;
  if (l0.rfind("record length,", 0) == 0) return ScopeFormat::Tektronix;  // TDS/TBS side by side
  if (c0 == "model") return ScopeFormat::Tektronix;                      // MSO/DPO/MDO
  if (c0 == "x-axis") return ScopeFormat::Keysight;
  if (c0 == "source" && c1 == "second") return ScopeFormat::Siglent;
  if ((c0 == "x" || c0.empty()) && (c1 == "sequence" || c1 == "second")) return ScopeFormat::Rigol;
  if (l0.find("start,increment") != std::string::npos) return ScopeFormat::Rigol;
  if (c0 == "time" && L.size() > 1 && !L[1].empty() && L[1][0] == '(') return ScopeFormat::PicoScope;
  if (l0.rfind("memory length,", 0) == 0 || l0.rfind("format,", 0) == 0) return ScopeFormat::GwInstek;
  for (std::size_t i = 0; i < std::min<std::size_t>(L.size(), 16); ++i)
    if (lower(L[i]).rfind("index,", 0) == 0 && L[0].find(":,") != std::string::npos) return ScopeFormat::Owon;
  const char d = guessDelimiter(L[0]);
  if (isNumericRow(L[0], d, d != ',' && L[0].find(',') != std::string::npos)) {
    const std::string s = lower(p.source);
    if (s.size() > 8 && s.compare(s.size() - 8, 8, ".wfm.csv") == 0) return ScopeFormat::RohdeSchwarz;
    return ScopeFormat::Plain;
  }
  static const char* kTimeTitles[] = {"time", "t", "time (s)", "time(s)", "time [s]", "time[s]", "seconds", "second",
                                      "x", "time (ms)", "time (us)", "sec"};
  for (const char* t : kTimeTitles)
    if (c0 == t) return ScopeFormat::Plain;
  return ScopeFormat::Auto;  // unknown
}

}  // namespace spud::acq::detail
