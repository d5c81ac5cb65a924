// Keysight/Agilent, Siglent, PicoScope, LeCroy, OWON and GW Instek header parsers.
// Each reads only the prefix lines and states where the data begins and what each
// column is; the shared data reader does the rest.
#include "acquisition/scope/csv_fields.h"
#include "acquisition/scope/layout.h"
#include "core/util/error.h"

namespace spud::acq::detail {
namespace {

// Title row at line `title` (1-based), units row below it, time in column 0.
void titleAndUnits(const Prefix& p, std::size_t title, char delim, Layout& L) {
  if (p.lines.size() < title + 1) throw InputError(where(p, title), "title row without a units row below it");
  const auto t = cells(p.lines[title - 1], delim);
  const auto u = cells(p.lines[title], delim);
  std::string si;
  L.timeMode = TimeMode::Column;
  L.timeColumn = 0;
  L.timeScale = u.empty() ? 1.0 : unitScale(u[0], si);
  if (!u.empty() && si != "s")
    L.warnings.push_back({title + 1, "time unit '" + u[0] + "' is not a time unit; seconds assumed"});
  for (std::size_t c = 1; c < t.size(); ++c) {
    if (t[c].empty()) continue;
    L.channels.push_back(makeChannel(c, t[c], c < u.size() ? u[c] : "", L, title + 1));
  }
  if (L.channels.empty()) throw InputError(where(p, title), "title row names no channel");
  L.dataStartLine = title + 2;
}

// "CH1:0.0000020000000" -> "0.0000020000000" (Siglent prefixes values with the channel).
std::string afterColon(const std::string& v) {
  const auto c = v.find(':');
  return c == std::string::npos ? v : v.substr(c + 1);
}

}  // namespace

Layout parseKeysightHeader(const Prefix& p) {
  Layout L;
  L.format = ScopeFormat::Keysight;
  titleAndUnits(p, 1, ',', L);
  return L;
}

Layout parseSiglentHeader(const Prefix& p) {
  Layout L;
  L.format = ScopeFormat::Siglent;
  for (std::size_t i = 0; i + 1 < p.lines.size(); ++i) {
    const auto c = cells(p.lines[i], ',');
    if (c.empty()) continue;
    if (c[0] == "Source" && lower(cells(p.lines[i + 1], ',').front()) == "second") {
      titleAndUnits(p, i + 1, ',', L);
      return L;
    }
    if (c.size() < 2) continue;
    L.metadata[c[0]] = c[1];
    double v = 0;
    if (c[0] == "Model Number") L.model = c[1];
    if (c[0] == "Sample Interval" && tryNumber(afterColon(c[1]), v)) L.increment = v;
    if (c[0] == "Record Length" && tryNumber(afterColon(c[1]), v)) L.declaredLength = headerCount(v);
  }
  throw InputError(p.source, "Siglent layout without the Source,CH.../Second,Volt... rows");
}

Layout parsePicoScopeHeader(const Prefix& p) {
  Layout L;
  L.format = ScopeFormat::PicoScope;
  L.delim = guessDelimiter(p.lines[0]);
  L.decimalComma = L.delim == ';';
  titleAndUnits(p, 1, L.delim, L);
  return L;
}

Layout parseLeCroyHeader(const Prefix& p) {
  Layout L;
  L.format = ScopeFormat::LeCroy;
  const auto l0 = cells(p.lines[0], ',');
  if (lower(l0[0]).rfind("lecroy", 0) == 0) L.model = l0[0].substr(6);  // "LECROYWS4054HD"
  if (l0.size() > 1) L.metadata["Serial"] = l0[1];
  for (std::size_t i = 1; i < p.lines.size(); ++i) {
    const auto c = cells(p.lines[i], ',');
    if (c.size() >= 4 && c[0] == "Segments") {
      double n = 0, s = 0;
      std::size_t total = 0;
      if (tryNumber(c[1], n) && tryNumber(c[3], s) && headerCount(n) && headerCount(s) && *headerCount(n) > 0 &&
          !__builtin_mul_overflow(*headerCount(n), *headerCount(s), &total)) {
        L.declaredSegments = *headerCount(n);
        L.declaredSegmentSize = *headerCount(s);
        L.declaredLength = total;
      }
    }
    if (c.size() >= 2 && c[0] == "Time") {
      L.timeMode = TimeMode::Column;
      for (std::size_t k = 1; k < c.size(); ++k)
        if (!c[k].empty()) L.channels.push_back(makeChannel(k, c[k], "", L, i + 1));
      L.dataStartLine = i + 2;
      return L;
    }
  }
  throw InputError(p.source, "LeCroy layout without a Time,Ampl title row");
}

Layout parseOwonHeader(const Prefix& p) {
  Layout L;
  L.format = ScopeFormat::Owon;
  L.timeMode = TimeMode::IndexColumn;
  L.timeColumn = 0;
  std::string channel = "CH1";
  double probe = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < p.lines.size(); ++i) {
    const std::string& line = p.lines[i];
    const auto sep = line.find(":,");
    if (sep != std::string::npos) {
      const std::string key(trim(line.substr(0, sep)));  // keys are padded with TABs
      const std::string value(trim(line.substr(sep + 2)));
      L.metadata[key] = value;
      double v = 0;
      std::string si;
      if (key == "Channel") channel = value;
      if (key == "Time interval" && parseValueWithUnit(value, v, si)) L.increment = v;
      if (key == "Probe attenuation" && parseValueWithUnit(value, v, si)) probe = v;
      continue;
    }
    if (lower(line).rfind("index,", 0) == 0) {
      const auto t = cells(line, ',');
      for (std::size_t c = 1; c < t.size(); ++c) {
        if (t[c].empty()) continue;
        ColumnSpec ch = makeChannel(c, t[c], unitInTitle(t[c]), L, i + 1);
        ch.probe = probe;
        L.channels.push_back(ch);
      }
      L.dataStartLine = i + 2;
      if (!(L.increment > 0)) throw InputError(p.source, "OWON header has no usable 'Time interval' value");
      return L;
    }
  }
  throw InputError(p.source, "OWON layout without an index,CH... title row");
}

Layout parseGwInstekHeader(const Prefix& p) {
  Layout L;
  L.format = ScopeFormat::GwInstek;
  std::string channel = "CH1", units;
  for (std::size_t i = 0; i < p.lines.size(); ++i) {
    const auto c = cells(p.lines[i], ',');
    if (c.empty()) continue;
    if (c[0] == "Waveform Data") {
      L.dataStartLine = i + 2;
      if (i + 1 >= p.lines.size()) throw InputError(where(p, i + 1), "header but no data rows");
      const auto d = cells(p.lines[i + 1], ',');
      double a = 0, b = 0;
      const bool pairs = d.size() >= 2 && tryNumber(d[0], a) && tryNumber(d[1], b);
      if (pairs) {
        L.timeMode = TimeMode::Column;
        L.channels.push_back(makeChannel(1, channel, units, L, i + 1));
      } else {
        // Raw ADC codes: the file gives no code-to-volt factor, so we do not invent one.
        L.timeMode = TimeMode::RowIndex;
        L.rawCodes = true;
        ColumnSpec ch = makeChannel(0, channel, "", L, i + 1);
        ch.unit = "ADC code";
        L.channels.push_back(ch);
        L.warnings.push_back({i + 2, "values are raw ADC codes; the file states no conversion to volts, so they are kept as codes"});
      }
      return L;
    }
    if (c.size() < 2) continue;
    L.metadata[c[0]] = c[1];
    double v = 0;
    if (c[0] == "Source") channel = c[1];
    if (c[0] == "Vertical Units") units = c[1];
    if (c[0] == "Sampling Period" && tryNumber(c[1], v)) L.increment = v;
    if (c[0] == "Memory Length" && tryNumber(c[1], v)) L.declaredLength = headerCount(v);
  }
  throw InputError(p.source, "GW Instek layout without a 'Waveform Data' line");
}

}  // namespace spud::acq::detail
