#include "calibration/static/table_check.h"

#include <cmath>
#include <cstdio>

#include "calibration/static/csv_table.h"
#include "core/util/error.h"

namespace spud::cal {

std::vector<PrintedStepValue> readPrintedStepK(const std::filesystem::path& path) {
  const CsvTable t = CsvTable::read(path);
  const int cS = t.column("support"), cStep = t.column("step"), cK = t.column("K_Nm_per_rad");
  std::vector<PrintedStepValue> out;
  for (const CsvRow& row : t.rows()) {
    PrintedStepValue v;
    v.support = t.text(row, cS);
    const double step = t.number(row, cStep);
    if (step < 1 || step != std::floor(step)) throw InputError(t.where(row, cStep), "the step must be 1, 2, ...");
    v.step = static_cast<int>(step);
    v.value = t.number(row, cK);
    v.rounding = halfUnitOfLastDigit(row.cells[cK]);
    v.line = row.line;
    out.push_back(v);
  }
  return out;
}

std::vector<TableCheck> checkPrintedStepK(const std::vector<SupportCalibration>& computed,
                                          const std::vector<PrintedStepValue>& printed, const std::string& printedName) {
  std::vector<TableCheck> out;
  for (const PrintedStepValue& p : printed) {
    const SupportCalibration* sup = nullptr;
    for (const auto& c : computed)
      if (c.name == p.support) sup = &c;
    const std::string where = printedName + " line " + std::to_string(p.line);
    if (!sup) throw InputError(where, "support '" + p.support + "' is not in the static test file");
    if (p.step > static_cast<int>(sup->steps.size()))
      throw InputError(where, "support " + p.support + " has only " + std::to_string(sup->steps.size()) + " steps");
    const SpringStepResult& s = sup->steps[p.step - 1];
    TableCheck c;
    c.support = p.support;
    c.step = p.step;
    c.printed = p.value;
    c.computed = s.K;
    c.tolerance = p.rounding + s.roundingBound;
    c.contradicted = std::abs(p.value - s.K) > c.tolerance;
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "support %s step %d: the table prints K = %.2f N m/rad but its inputs give %.2f "
                  "(difference %.2f, rounding allows %.3f); the computed value is used",
                  p.support.c_str(), p.step, p.value, s.K, p.value - s.K, c.tolerance);
    if (c.contradicted) c.message = buf;
    out.push_back(c);
  }
  return out;
}

}  // namespace spud::cal
