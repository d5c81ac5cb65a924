#include "acquisition/conditioning/sensor_library.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "acquisition/sensor_units.h"
#include "core/dsp/fft.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace spud::acq {
namespace {
constexpr double kG = 9.80665;

std::optional<double> optNumber(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  if (!j[key].is_number()) throw InputError(where + "." + key, "must be a number or null");
  return j[key].get<double>();
}
std::string str(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}
std::string fmt(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}
}  // namespace

std::vector<SensorSpec> loadSensorLibrary(const std::filesystem::path& path) {
  const std::string text = readFile(path);
  const std::string name = path.filename().string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, out_of_range (1e400)
    throw InputError(name, std::string("not valid JSON: ") + e.what());
  }
  if (str(j, "format") != "spudlab-sensors/1") throw InputError(name + ": format", "expected \"spudlab-sensors/1\"");
  if (!j.contains("sensors") || !j["sensors"].is_array()) throw InputError(name + ": sensors", "must be an array");
  std::vector<SensorSpec> out;
  for (std::size_t i = 0; i < j["sensors"].size(); ++i) {
    const auto& e = j["sensors"][i];
    const std::string where = name + ": sensors[" + std::to_string(i) + "]";
    SensorSpec s;
    s.id = str(e, "id");
    if (s.id.empty()) throw InputError(where + ".id", "missing");
    s.model = str(e, "model");
    s.axis = str(e, "axis");
    s.quantity = str(e, "quantity");
    s.unit = str(e, "unit");
    s.note = str(e, "note");
    s.nominal = e.value("nominal", false);
    s.sensitivity = optNumber(e, "sensitivity", where);
    parseSensitivityUnit(s.unit, where + ".unit");  // validates
    if (const auto r = optNumber(e, "range", where)) s.rangeSi = str(e, "range_unit") == "g" ? *r * kG : *r;
    if (e.contains("band_hz") && e["band_hz"].is_array() && e["band_hz"].size() == 2) {
      s.bandLowHz = e["band_hz"][0].get<double>();
      s.bandHighHz = e["band_hz"][1].get<double>();
    }
    out.push_back(s);
  }
  return out;
}

std::vector<std::string> checkAgainstSensor(const std::vector<double>& values, double fs, const SensorSpec& s,
                                            const std::string& what, double outOfBandFraction) {
  std::vector<std::string> w;
  if (values.empty()) return w;
  if (s.rangeSi) {
    double peak = 0;
    for (double v : values)
      if (std::isfinite(v)) peak = std::max(peak, std::abs(v));
    if (peak > *s.rangeSi)
      w.push_back(what + ": peak " + fmt(peak) + " exceeds the " + s.model + " range of +-" + fmt(*s.rangeSi) + " (SI)");
  }
  if (s.bandLowHz && s.bandHighHz && fs > 0 && values.size() >= 16) {
    Eigen::VectorXd x(static_cast<Eigen::Index>(values.size()));
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = std::isfinite(values[i]) ? values[i] : 0.0;
    x.array() -= x.mean();
    const Eigen::VectorXcd X = dsp::rfft(x);
    double total = 0, outside = 0;
    for (Eigen::Index k = 1; k < X.size(); ++k) {
      const double f = k * fs / static_cast<double>(x.size()), p = std::norm(X[k]);
      total += p;
      if (f < *s.bandLowHz || f > *s.bandHighHz) outside += p;
    }
    if (total > 0 && outside / total > outOfBandFraction)
      w.push_back(what + ": " + fmt(100 * outside / total) + "% of the signal's power lies outside the " + s.model +
                  " band " + fmt(*s.bandLowHz) + "-" + fmt(*s.bandHighHz) + " Hz");
  }
  return w;
}

}  // namespace spud::acq
