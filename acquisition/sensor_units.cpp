#include "acquisition/sensor_units.h"

#include <array>
#include <utility>

#include "core/util/error.h"

namespace spud::acq {
namespace {
constexpr double kStandardGravity = 9.80665;  // m/s^2 per g

struct Entry {
  const char* unit;
  double voltsPerSi;
  const char* siUnit;
};

// The units of session-v1.md, each as volts per SI unit for a sensitivity of 1.
constexpr std::array<Entry, 11> kUnits{{
    {"V/N", 1.0, "N"},
    {"mV/N", 1e-3, "N"},
    {"mV/g", 1e-3 / kStandardGravity, "m/s^2"},
    {"V/(m/s^2)", 1.0, "m/s^2"},
    {"mV/(rad/s)", 1e-3, "rad/s"},
    {"V/(rad/s)", 1.0, "rad/s"},
    {"mV/(rad/s^2)", 1e-3, "rad/s^2"},
    {"V/m", 1.0, "m"},
    {"mV/mm", 1.0, "m"},  // 1 mV/mm = 1 V/m
    {"V/V", 1.0, "V"},
    {"V/g", 1.0 / kStandardGravity, "m/s^2"},
}};
}  // namespace

SensitivityUnit parseSensitivityUnit(const std::string& unit, const std::string& field) {
  for (const Entry& e : kUnits)
    if (unit == e.unit) return {e.voltsPerSi, e.siUnit};
  std::string list;
  for (const Entry& e : kUnits) list += std::string(list.empty() ? "" : ", ") + e.unit;
  throw InputError(field, "unknown sensitivity unit '" + unit + "' (expected one of " + list + ")");
}

}  // namespace spud::acq
