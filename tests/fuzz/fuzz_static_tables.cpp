// libFuzzer target: the static-table readers (calibration/static): the CSV table, then
// springs.csv and legs.csv readers on the same table.
#include <cmath>
#include <cstdint>

#include "calibration/static/legs_csv.h"
#include "calibration/static/springs_csv.h"
#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

int spud::fuzz::runStaticTables(const std::uint8_t* data, std::size_t size) {
  using namespace spud::cal;
  using spud::fuzz::check;
  const std::string_view text = spud::fuzz::asText(data, size);
  CsvTable table;
  try {
    table = CsvTable::parse(text, "springs.csv");
  } catch (const spud::Error&) {
    return 0;
  }
  try {
    for (const SupportTest& s : readSpringsCsv(table)) {
      check(!s.steps.empty(), "a support has load steps");
      check(s.steps.size() == s.lines.size() && s.steps.size() == s.rounding.size(), "one line and rounding per step");
      for (const SpringStep& st : s.steps)
        check(std::isfinite(st.force) && st.force > 0 && std::isfinite(st.d1) && std::isfinite(st.d2),
              "accepted steps are finite with a positive force");
    }
  } catch (const spud::Error&) {
  }
  try {
    for (const LegStep& st : readLegsCsv(table))
      check(std::isfinite(st.mass) && st.mass > 0 && std::isfinite(st.displacement()) && st.displacement() > 0,
            "accepted leg steps are finite and positive");
  } catch (const spud::Error&) {
  }
  for (const CsvRow& r : table.rows())
    for (const std::string& c : r.cells) (void)halfUnitOfLastDigit(c);
  return 0;
}

#ifdef SPUDLAB_FUZZ_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return spud::fuzz::runStaticTables(data, size);
}
#endif
