#pragma once
// Sensor sensitivity units of the session's channel map (session-v1 `channels[].unit`).
#include <string>

namespace spud::acq {

// A parsed sensitivity unit: volts per SI unit of the measured quantity equals
// `sensitivity * voltsPerSi`, and `siUnit` names that SI unit ("m/s^2", "N", "rad/s").
struct SensitivityUnit {
  double voltsPerSi = 1.0;
  std::string siUnit;
};

// Parses "mV/g", "V/N", "mV/(rad/s)", ... (g = 9.80665 m/s^2). Throws spud::InputError
// naming `field` and listing the accepted units for anything else.
SensitivityUnit parseSensitivityUnit(const std::string& unit, const std::string& field);

}  // namespace spud::acq
