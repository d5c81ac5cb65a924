#pragma once
// Reader of static/legs.csv (../shared/spec/session-v1.md): one row per dead-weight
// step and repeat,
//   test,mass_kg,d1_mm,d2_mm
// `test` is a label: the repeat number ("1", "2") or "mean" for a row that already
// averages the repeats (what a thesis table prints when the raw readings are lost).
// Converts to SI on reading (mass in kg, displacements in m).
#include <filesystem>
#include <string>
#include <vector>

#include "calibration/static/csv_table.h"

namespace spud::cal {

struct LegStep {
  std::string test;    // repeat label
  double mass = 0.0;   // kg
  double d1 = 0.0;     // m, hull corner 1
  double d2 = 0.0;     // m, hull corner 2
  int line = 0;        // file line, for messages
  double displacement() const { return 0.5 * (d1 + d2); }  // m
};

// Throws spud::InputError naming file, line and column for a missing column, an empty or
// non-numeric cell, a mass <= 0 or a mean displacement <= 0.
std::vector<LegStep> readLegsCsv(const CsvTable& table);
std::vector<LegStep> readLegsCsv(const std::filesystem::path& path);

}  // namespace spud::cal
