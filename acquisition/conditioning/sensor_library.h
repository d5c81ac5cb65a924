#pragma once
// The sensor library the GUI offers when mapping channels (resources/sensors/*.json,
// format "spudlab-sensors/1"), and the checks that a signal stays within a sensor's
// measuring range and frequency band.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace spud::acq {

struct SensorSpec {
  std::string id, model, axis, quantity;
  std::optional<double> sensitivity;  // in `unit`; nullopt when the library does not know it
  std::string unit;                   // sensitivity unit, as in session channels[].unit
  std::optional<double> rangeSi;      // +- measuring range in SI (g converted to m/s^2)
  std::optional<double> bandLowHz, bandHighHz;
  bool nominal = false;               // values are datasheet nominals, not calibration
  std::string note;
};

// Reads a library file; errors name the file and the field ("sensors[3].unit").
std::vector<SensorSpec> loadSensorLibrary(const std::filesystem::path& path);

// Warnings (complete sentences) for a signal in SI units sampled at fs: peak beyond the
// range, or more than `outOfBandFraction` of its variance outside the band.
std::vector<std::string> checkAgainstSensor(const std::vector<double>& values, double fs, const SensorSpec& s,
                                            const std::string& what, double outOfBandFraction = 0.1);

}  // namespace spud::acq
