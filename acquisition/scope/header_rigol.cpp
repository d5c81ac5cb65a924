// Rigol layouts: a title row and a units row, data from line 3.
//  * DS1000Z/DS2000/DS4000: `X,CH1,..,Start,Increment,` / `Sequence,Volt,..,t0,dt`; X is a
//    sample index that need not start at 0 (DS4024), so t = t0 + X * dt.
//  * DS1000Z without X: `CH1,CH2,Start,Increment,` / `Volt,Volt,t0,dt`; t = t0 + row * dt.
//  * DS1000E/B: `X,CH1,..` or `,CH1,..` / `Second,Volt,..`; an explicit time column.
#include <algorithm>
#include <cmath>

#include "acquisition/scope/csv_fields.h"
#include "acquisition/scope/layout.h"
#include "core/util/error.h"

namespace spud::acq::detail {

Layout parseRigolHeader(const Prefix& p) {
  if (p.lines.size() < 2) throw InputError(p.source, "Rigol layout needs a title row and a units row");
  Layout L;
  L.format = ScopeFormat::Rigol;
  L.dataStartLine = 3;
  const auto t = cells(p.lines[0], ',');
  const auto u = cells(p.lines[1], ',');
  std::size_t startCol = 0, incCol = 0;
  for (std::size_t c = 0; c < t.size(); ++c) {
    if (t[c] == "Start") startCol = c;
    if (t[c] == "Increment") incCol = c;
  }
  const bool hasStartInc = startCol > 0 && incCol > 0;
  if (hasStartInc) {
    double t0 = 0, dt = 0;
    // Either title may come first: both cells must exist under their titles (fuzz_scope_csv
    // found "Increment" before "Start" reading past the end of the units row).
    const std::size_t lastCol = std::max(startCol, incCol);
    if (u.size() <= lastCol || !tryNumber(u[startCol], t0) || !tryNumber(u[incCol], dt))
      throw InputError(where(p, 2) + " column " + std::to_string((u.size() <= lastCol ? lastCol : incCol) + 1),
                       "the Start/Increment values under the title row are missing or not numbers");
    if (!(dt > 0.0) || !std::isfinite(dt))
      throw InputError(where(p, 2) + " column " + std::to_string(incCol + 1),
                       "the Increment (sample interval) must be a positive number, got " + u[incCol]);
    L.start = t0;
    L.increment = dt;
  }
  const std::string first = lower(t.empty() ? "" : t[0]);
  const std::string unit0 = lower(u.empty() ? "" : u[0]);
  std::size_t firstChannel = 1;
  if (unit0 == "sequence") {
    L.timeMode = TimeMode::IndexColumn;
    L.timeColumn = 0;
  } else if (unit0 == "second" || first.empty() || first == "x") {
    L.timeMode = TimeMode::Column;
    L.timeColumn = 0;
    std::string si;
    L.timeScale = u.empty() ? 1.0 : unitScale(u[0], si);  // "Second" -> 1
  } else if (hasStartInc) {
    L.timeMode = TimeMode::RowIndex;
    firstChannel = 0;
  } else {
    throw InputError(where(p, 1), "Rigol layout with neither a time column nor Start/Increment");
  }
  const std::size_t lastChannel = hasStartInc ? startCol : t.size();
  for (std::size_t c = firstChannel; c < lastChannel; ++c) {
    if (t[c].empty()) continue;
    L.channels.push_back(makeChannel(c, t[c], c < u.size() ? u[c] : "", L, 2));
  }
  if (L.channels.empty()) throw InputError(where(p, 1), "title row names no channel");
  return L;
}

}  // namespace spud::acq::detail
