#include "calibration/static/springs_csv.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/util/error.h"

namespace spud::cal {

double halfUnitOfLastDigit(const std::string& cell) {
  const auto e = cell.find_first_of("eE");
  const std::string mant = cell.substr(0, e);
  const int exp10 = e == std::string::npos ? 0 : std::atoi(cell.c_str() + e + 1);
  const auto dot = mant.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mant.size() - dot - 1);
  return 0.5 * std::pow(10.0, exp10 - decimals);
}

std::vector<SupportTest> readSpringsCsv(const CsvTable& t) {
  const int cName = t.column("support"), cF = t.column("force_kN"), cD1 = t.column("d1_mm"),
            cD2 = t.column("d2_mm");
  std::vector<SupportTest> out;
  for (const CsvRow& row : t.rows()) {
    const std::string& name = t.text(row, cName);
    SpringStep s;
    s.force = t.number(row, cF) * 1e3;
    s.d1 = t.number(row, cD1) * 1e-3;
    s.d2 = t.number(row, cD2) * 1e-3;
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
