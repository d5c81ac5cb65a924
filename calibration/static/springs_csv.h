#pragma once
// Reader of static/springs.csv (../shared/spec/session-v1.md): one row per load step,
//   support,force_kN,d1_mm,d2_mm
// Converts to SI on reading (force in N, displacements in m).
#include <filesystem>
#include <string>
#include <vector>

#include "calibration/spring_step.h"
#include "calibration/static/csv_table.h"

namespace spud::cal {

// The load steps of one support, in file order.
struct SupportTest {
  std::string name;
  std::vector<SpringStep> steps;  // SI units
  std::vector<int> lines;         // the file line of each step, for messages
  // Half a unit of the last digit written for each reading (SI): the rounding the
  // file's numbers may carry, so that a check of a printed table can tell rounding
  // from a contradiction.
  std::vector<SpringStep> rounding;
};

// Half a unit in the last written digit of a decimal number ("7.234" -> 0.0005).
double halfUnitOfLastDigit(const std::string& cell);

// Supports in order of first appearance. Throws spud::InputError naming file, line and
// column for a missing column, an empty or non-numeric cell, a force <= 0 or a mean
// displacement <= 0 (the test pushes the plate down; zero or negative readings mean a
// sign or unit mistake, and K = M/theta would be meaningless).
std::vector<SupportTest> readSpringsCsv(const CsvTable& table);
std::vector<SupportTest> readSpringsCsv(const std::filesystem::path& path);

}  // namespace spud::cal
