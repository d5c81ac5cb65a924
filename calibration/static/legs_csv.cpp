#include "calibration/static/legs_csv.h"

#include "core/util/error.h"

namespace spud::cal {

std::vector<LegStep> readLegsCsv(const CsvTable& t) {
  const int cTest = t.column("test"), cM = t.column("mass_kg"), cD1 = t.column("d1_mm"), cD2 = t.column("d2_mm");
  std::vector<LegStep> out;
  for (const CsvRow& row : t.rows()) {
    LegStep s;
    s.test = t.text(row, cTest);
    s.mass = t.number(row, cM);
    s.d1 = t.number(row, cD1) * 1e-3;
    s.d2 = t.number(row, cD2) * 1e-3;
    s.line = row.line;
    if (!(s.mass > 0.0)) throw InputError(t.where(row, cM), "the mass must be positive, got " + row.cells[cM] + " kg");
    if (!(s.d1 + s.d2 > 0.0))
      throw InputError(t.where(row, cD1), "the mean displacement must be positive, got d1 = " + row.cells[cD1] +
                                              " mm, d2 = " + row.cells[cD2] + " mm");
    out.push_back(s);
  }
  if (out.empty()) throw InputError(t.name(), "no load steps below the header");
  return out;
}

std::vector<LegStep> readLegsCsv(const std::filesystem::path& path) { return readLegsCsv(CsvTable::read(path)); }

}  // namespace spud::cal
