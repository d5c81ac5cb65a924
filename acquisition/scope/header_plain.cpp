// Plain `time,name1,name2,...` CSV (units in the titles, "CH1 (mV)", or an optional
// units row), and header-less numeric files (Rohde & Schwarz "*.Wfm.csv" exports, whose
// metadata lives in a separate XML file). Comma, semicolon or tab delimited; a ';' or
// TAB delimiter with commas inside numbers means decimal comma.
#include <algorithm>

#include "acquisition/scope/csv_fields.h"
#include "acquisition/scope/layout.h"
#include "core/util/error.h"

namespace spud::acq::detail {
namespace {

bool decimalCommaFor(const Prefix& p, char delim, std::size_t from) {
  if (delim == ',') return false;
  for (std::size_t i = from; i < p.lines.size(); ++i)
    if (p.lines[i].find(',') != std::string::npos) return true;
  return false;
}

// The first column is a time column when it increases strictly over the prefix rows.
bool firstColumnIsTime(const Prefix& p, const Layout& L) {
  double prev = 0;
  std::vector<std::string_view> f;
  std::size_t n = 0;
  for (std::size_t i = L.dataStartLine - 1; i < p.lines.size(); ++i) {
    splitFields(p.lines[i], L.delim, f);
    double v = 0;
    if (parseNumber(f[0], L.decimalComma, v) != NumberStatus::Ok) return false;
    if (n > 0 && !(v > prev)) return false;
    prev = v;
    ++n;
  }
  return n >= 3;
}

}  // namespace

Layout parseHeaderlessOrPlain(const Prefix& p, ScopeFormat asFormat) {
  Layout L;
  L.format = asFormat;
  L.delim = guessDelimiter(p.lines[0]);
  const bool headerless = isNumericRow(p.lines[0], L.delim, decimalCommaFor(p, L.delim, 0));
  if (headerless) {
    L.decimalComma = decimalCommaFor(p, L.delim, 0);
    L.dataStartLine = 1;
    std::vector<std::string_view> f;
    splitFields(p.lines[0], L.delim, f);
    std::size_t cols = f.size();
    while (cols > 0 && trim(f[cols - 1]).empty()) --cols;  // trailing delimiter
    const bool timeCol = cols >= 2 && firstColumnIsTime(p, L);
    L.timeMode = timeCol ? TimeMode::Column : TimeMode::None;
    for (std::size_t c = timeCol ? 1 : 0, k = 1; c < cols; ++c, ++k)
      L.channels.push_back(makeChannel(c, "CH" + std::to_string(k), "", L, 1));
    L.warnings.push_back({1, std::string("the file has no header; ") +
                                 (timeCol ? "the first column increases steadily and is taken as time in s"
                                          : "no column increases steadily, so there is no time axis") +
                                 " and the other columns as CH1.. in V"});
    return L;
  }
  const auto t = cells(p.lines[0], L.delim);
  L.decimalComma = decimalCommaFor(p, L.delim, 1);
  std::size_t unitsRow = 0;
  if (p.lines.size() > 1 && !isNumericRow(p.lines[1], L.delim, L.decimalComma) && !trim(p.lines[1]).empty())
    unitsRow = 2;
  const auto u = unitsRow ? cells(p.lines[1], L.delim) : std::vector<std::string>{};
  L.dataStartLine = unitsRow ? 3 : 2;
  L.timeMode = TimeMode::Column;
  L.timeColumn = 0;
  std::string si;
  const std::string tUnit = !u.empty() ? u[0] : unitInTitle(t[0]);
  L.timeScale = tUnit.empty() ? 1.0 : unitScale(tUnit, si);
  if (!tUnit.empty() && si != "s") {
    L.warnings.push_back({unitsRow ? 2u : 1u, "time unit '" + tUnit + "' is not a time unit; seconds assumed"});
    L.timeScale = 1.0;
  }
  for (std::size_t c = 1; c < t.size(); ++c) {
    if (t[c].empty()) continue;
    std::string title = t[c];
    std::string unit = c < u.size() ? u[c] : unitInTitle(title);
    const auto open = title.find_last_of("([");
    if (u.empty() && open != std::string::npos && open > 0) title = std::string(trim(title.substr(0, open)));
    L.channels.push_back(makeChannel(c, title, unit, L, unitsRow ? 2 : 1));
  }
  if (L.channels.empty()) throw InputError(where(p, 1), "the title row names a time column but no channel");
  return L;
}

}  // namespace spud::acq::detail
