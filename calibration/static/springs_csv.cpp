#include "calibration/static/springs_csv.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/util/error.h"

namespace spud::cal {

double halfUnitOfLastDigit(const std::string& cell) {
  const auto e = cell.find_first_of("eE");
  const std::string mant = cell.substr(0, e);
  // strtol saturates where atoi is undefined; the clamp keeps exp10 - decimals in range.
  const long exp10 = e == std::string::npos ? 0 : std::clamp(std::strtol(cell.c_str() + e + 1, nullptr, 10), -400L, 400L);
  const auto dot = mant.find('.');
  const long decimals = dot == std::string::npos ? 0 : static_cast<long>(mant.size() - dot - 1);
  return 0.5 * std::pow(10.0, static_cast<double>(exp10 - decimals));
}

namespace {
// The cell in SI; a reading that overflows on conversion (1e308 kN) is refused.
double si(const CsvTable& t, const CsvRow& row, int col, double scale, const char* unit) {
  const double v = t.number(row, col) * scale;
  if (!std::isfinite(v))
    throw InputError(t.where(row, col), "'" + row.cells[col] + "' " + unit + " is out of range");
  return v;
}
}  // namespace

std::vector<SupportTest> readSpringsCsv(const CsvTable& t) {
  const int cName = t.column("support"), cF = t.column("force_kN"), cD1 = t.column("d1_mm"),
            cD2 = t.column("d2_mm");
  std::vector<SupportTest> out;
  for (const CsvRow& row : t.rows()) {
    const std::string& name = t.text(row, cName);
    SpringStep s;
    s.force = si(t, row, cF, 1e3, "kN");
    s.d1 = si(t, row, cD1, 1e-3, "mm");
    s.d2 = si(t, row, cD2, 1e-3, "mm");
    if (!(s.force > 0.0))
      throw InputError(t.where(row, cF), "the force must be positive, got " + row.cells[cF] + " kN");
    if (!(s.d1 + s.d2 > 0.0))
      throw InputError(t.where(row, cD1), "the mean displacement must be positive, got d1 = " + row.cells[cD1] +
                                              " mm, d2 = " + row.cells[cD2] + " mm");
    auto it = std::find_if(out.begin(), out.end(), [&](const SupportTest& x) { return x.name == name; });
    if (it == out.end()) it = out.insert(out.end(), SupportTest{name, {}, {}, {}});
    it->steps.push_back(s);
    it->lines.push_back(row.line);
    it->rounding.push_back({halfUnitOfLastDigit(row.cells[cF]) * 1e3, halfUnitOfLastDigit(row.cells[cD1]) * 1e-3,
                            halfUnitOfLastDigit(row.cells[cD2]) * 1e-3});
  }
  if (out.empty()) throw InputError(t.name(), "no load steps below the header");
  return out;
}

std::vector<SupportTest> readSpringsCsv(const std::filesystem::path& path) {
  return readSpringsCsv(CsvTable::read(path));
}

}  // namespace spud::cal
