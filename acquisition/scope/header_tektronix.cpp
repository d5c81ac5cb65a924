// Tektronix layouts.
//  * TDS/TBS "side by side": every row is `key,value,,time,volts,`; the metadata sits
//    in columns 0-1 of the first 18 rows and the data in columns 3-4 of EVERY row, so
//    data starts at line 1.
//  * MSO/DPO/MDO 3000/4/5/6: `Model,...`, key/value lines (one value per channel or one
//    for all), then `TIME,CH1,CH2[,,TIME,MATH...]`; a second block has its own TIME.
#include "acquisition/scope/csv_fields.h"
#include "acquisition/scope/layout.h"
#include "core/util/error.h"

namespace spud::acq::detail {
namespace {

Layout parseTds(const Prefix& p) {
  Layout L;
  L.format = ScopeFormat::Tektronix;
  L.dataStartLine = 1;
  L.timeMode = TimeMode::Column;
  L.timeColumn = 3;
  std::string source = "CH1", units;
  double probe = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < p.lines.size() && i < 40; ++i) {
    const auto c = cells(p.lines[i], ',');
    if (c.size() < 5) throw InputError(where(p, i + 1), "Tektronix TDS/TBS row has " + std::to_string(c.size()) +
                                                            " fields, expected key,value,,time,volts");
    if (c[0].empty()) continue;
    L.metadata[c[0]] = c[1];
    double v = 0;
    if (c[0] == "Source") source = c[1];
    if (c[0] == "Vertical Units") units = c[1];
    if (c[0] == "Model Number") L.model = c[1];
    if (c[0] == "Probe Atten" && tryNumber(c[1], v)) probe = v;
    if (c[0] == "Sample Interval" && tryNumber(c[1], v)) L.increment = v;
    if (c[0] == "Record Length" && tryNumber(c[1], v)) L.declaredLength = headerCount(v);
  }
  ColumnSpec ch = makeChannel(4, source, units, L, 8);
  ch.probe = probe;
  L.channels.push_back(ch);
  return L;
}

Layout parseMso(const Prefix& p) {
  Layout L;
  L.format = ScopeFormat::Tektronix;
  std::size_t title = 0;
  std::map<std::string, std::vector<std::string>> perKey;
  for (std::size_t i = 0; i < p.lines.size(); ++i) {
    const auto c = cells(p.lines[i], ',');
    if (!c.empty() && lower(c[0]) == "time") {
      title = i + 1;
      break;
    }
    if (c.size() >= 2 && !c[0].empty()) {
      L.metadata[c[0]] = c[1];
      // Values of block 1 run until the first empty cell.
      std::vector<std::string> vals;
      for (std::size_t k = 1; k < c.size() && !c[k].empty(); ++k) vals.push_back(c[k]);
      perKey[c[0]] = vals;
    }
  }
  if (title == 0) throw InputError(p.source, "Tektronix MSO/DPO layout without a TIME,CH1,... title row in the first " +
                                                 std::to_string(p.lines.size()) + " lines");
  L.dataStartLine = title + 1;
  L.model = L.metadata.count("Model") ? L.metadata["Model"] : "";
  double v = 0;
  if (L.metadata.count("Sample Interval") && tryNumber(L.metadata["Sample Interval"], v)) L.increment = v;
  if (L.metadata.count("Record Length") && tryNumber(L.metadata["Record Length"], v))
    L.declaredLength = headerCount(v);
  auto perChannel = [&](const std::string& key, std::size_t k) -> std::string {
    const auto it = perKey.find(key);
    if (it == perKey.end() || it->second.empty()) return "";
    return k < it->second.size() ? it->second[k] : it->second.front();  // one value for all
  };
  const auto t = cells(p.lines[title - 1], ',');
  L.timeColumn = 0;
  std::size_t k = 0;
  // Block 2 (after an empty column) repeats its metadata after the same empty gap.
  std::size_t block2 = 0;
  for (std::size_t col = 1; col < t.size(); ++col) {
    if (t[col].empty()) continue;
    if (lower(t[col]) == "time") {
      if (!L.secondTimeColumn) L.secondTimeColumn = col;
      block2 = col;
      continue;
    }
    std::string unit, probe;
    if (block2 == 0) {
      unit = perChannel("Vertical Units", k);
      probe = perChannel("Probe Attenuation", k);
    } else {
      // Block 2 metadata: key in the column of block 2's TIME, value right of it.
      for (std::size_t i = 0; i + 1 < title; ++i) {
        const auto c = cells(p.lines[i], ',');
        if (c.size() > block2 + 1 && c[block2] == "Vertical Units") unit = c[block2 + 1];
        if (c.size() > block2 + 1 && c[block2] == "Probe Attenuation") probe = c[block2 + 1];
      }
    }
    ColumnSpec ch = makeChannel(col, t[col], unit, L, title);
    if (tryNumber(probe, v)) ch.probe = v;
    L.channels.push_back(ch);
    ++k;
  }
  if (L.channels.empty()) throw InputError(where(p, title), "title row names no channel");
  return L;
}

}  // namespace

Layout parseTektronixHeader(const Prefix& p) {
  if (p.lines.empty()) throw InputError(p.source, "the file is empty");
  if (lower(p.lines[0]).rfind("record length,", 0) == 0) return parseTds(p);
  return parseMso(p);
}

}  // namespace spud::acq::detail
