#pragma once
// Checks values that a printed table states against the values its own printed inputs
// give, so that the tool computes from the inputs and flags a contradiction instead of
// copying a number (Table 5.3 of the thesis prints 587.62 N m/rad for support B's
// second step; its inputs give 585.27).
//
// A printed value is contradicted when |printed - computed| exceeds the rounding the
// numbers can carry: half a unit of the printed value's last digit plus the worst-case
// effect of the inputs' own rounding (SpringStepResult::roundingBound).
#include <filesystem>
#include <string>
#include <vector>

#include "calibration/static/spring_calibration.h"

namespace spud::cal {

struct PrintedStepValue {
  std::string support;
  int step = 0;          // 1-based, in file order of that support's steps
  double value = 0.0;    // N m/rad
  double rounding = 0.0; // half a unit of the printed last digit
  int line = 0;
};

// Reads `support,step,K_Nm_per_rad` rows (InputError naming file/line/column otherwise).
std::vector<PrintedStepValue> readPrintedStepK(const std::filesystem::path& path);

struct TableCheck {
  std::string support;
  int step = 0;
  double printed = 0.0, computed = 0.0;
  double tolerance = 0.0;   // the rounding allowance
  bool contradicted = false;
  std::string message;      // for a warning list
};

// One entry per printed value; throws InputError naming the printed file's line when it
// names a support or step the calibration does not have.
std::vector<TableCheck> checkPrintedStepK(const std::vector<SupportCalibration>& computed,
                                          const std::vector<PrintedStepValue>& printed, const std::string& printedName);

}  // namespace spud::cal
