#include "acquisition/excitation/psd_profile.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace spud::acq {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

bool parseDouble(const std::string& s, double& out) {
  const std::string t = trim(s);
  if (t.empty()) return false;
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  return end != t.c_str() && *end == '\0' && std::isfinite(out);
}

// Integral of the power law L1 (f/f1)^b from a to c (f1 <= a < c <= f2 of one segment).
double segmentIntegral(const PsdBreakpoint& p1, const PsdBreakpoint& p2, double a, double c) {
  const double b = std::log(p2.level / p1.level) / std::log(p2.frequencyHz / p1.frequencyHz);
  const double f1 = p1.frequencyHz;
  if (std::abs(b + 1.0) < 1e-12) return p1.level * f1 * std::log(c / a);
  return p1.level * f1 / (b + 1.0) * (std::pow(c / f1, b + 1.0) - std::pow(a / f1, b + 1.0));
}

}  // namespace

PsdUnit parsePsdUnit(const std::string& text, const std::string& field) {
  std::string t;
  for (char ch : text)
    if (ch != ' ') t += ch;
  if (t == "N^2/Hz" || t == "N2/Hz" || t == "n^2/hz" || t == "n2/hz") return PsdUnit::NewtonSquaredPerHz;
  if (t == "g^2/Hz" || t == "g2/Hz" || t == "g^2/hz" || t == "g2/hz") return PsdUnit::GSquaredPerHz;
  throw InputError(field, "unknown PSD unit '" + text + "'; use N^2/Hz or g^2/Hz");
}

std::string psdUnitName(PsdUnit u) { return u == PsdUnit::NewtonSquaredPerHz ? "N^2/Hz" : "g^2/Hz"; }

PsdProfile::PsdProfile(std::vector<PsdBreakpoint> points, PsdUnit unit, const std::string& field)
    : points_(std::move(points)), unit_(unit) {
  if (points_.size() < 2)
    throw InputError(field, "a PSD profile needs at least 2 breakpoints (frequency_hz:level), got " +
                                std::to_string(points_.size()));
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const auto& p = points_[i];
    std::ostringstream where;
    where << field << " breakpoint " << i + 1;
    if (!(p.frequencyHz > 0.0) || !std::isfinite(p.frequencyHz))
      throw InputError(where.str(), "frequency must be > 0 Hz (log-log interpolation), got " + num(p.frequencyHz));
    if (!(p.level > 0.0) || !std::isfinite(p.level))
      throw InputError(where.str(), "level must be > 0 " + psdUnitName(unit) + " (log-log interpolation), got " +
                                        num(p.level));
    if (i > 0 && !(p.frequencyHz > points_[i - 1].frequencyHz))
      throw InputError(where.str(), "frequencies must increase strictly (" + num(p.frequencyHz) +
                                        " Hz follows " + num(points_[i - 1].frequencyHz) + " Hz)");
  }
}

PsdProfile PsdProfile::parse(const std::string& text, PsdUnit unit, const std::string& field) {
  std::vector<PsdBreakpoint> pts;
  std::error_code ec;
  if (std::filesystem::is_regular_file(text, ec)) {
    const std::string content = readFile(text);
    std::istringstream in(content);
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
      ++lineNo;
      const std::string t = trim(line);
      if (t.empty() || t[0] == '#') continue;
      std::string a, b;
      const auto sep = t.find_first_of(",;\t ");
      const auto next = sep == std::string::npos ? sep : t.find_first_not_of(",;\t ", sep);
      if (next != std::string::npos) {
        a = t.substr(0, sep);
        b = t.substr(next);
      }
      PsdBreakpoint p;
      if (!parseDouble(a, p.frequencyHz) || !parseDouble(b, p.level)) {
        if (pts.empty() && lineNo == 1) continue;  // a header line such as "frequency_hz,N^2/Hz"
        throw InputError(text + " line " + std::to_string(lineNo),
                         "expected 'frequency_hz,level' (two numbers), got '" + t + "'");
      }
      pts.push_back(p);
    }
    return PsdProfile(std::move(pts), unit, text);
  }
  std::istringstream in(text);
  std::string item;
  int index = 0;
  while (std::getline(in, item, ',')) {
    ++index;
    const auto colon = item.find(':');
    PsdBreakpoint p;
    if (colon == std::string::npos || !parseDouble(item.substr(0, colon), p.frequencyHz) ||
        !parseDouble(item.substr(colon + 1), p.level))
      throw InputError(field + " breakpoint " + std::to_string(index),
                       "expected 'frequency_hz:level' (e.g. 20:0.01,1000:0.01) or the name of a CSV file, got '" +
                           trim(item) + "'");
    pts.push_back(p);
  }
  return PsdProfile(std::move(pts), unit, field);
}

double PsdProfile::level(double f) const {
  if (points_.empty() || f < lowHz() || f > highHz()) return 0.0;
  const auto it = std::upper_bound(points_.begin(), points_.end(), f,
                                   [](double v, const PsdBreakpoint& p) { return v < p.frequencyHz; });
  if (it == points_.end()) return points_.back().level;  // f == highHz
  const PsdBreakpoint& p2 = *it;
  const PsdBreakpoint& p1 = *(it - 1);
  const double t = std::log(f / p1.frequencyHz) / std::log(p2.frequencyHz / p1.frequencyHz);
  return std::exp(std::log(p1.level) + t * std::log(p2.level / p1.level));
}

double PsdProfile::rms(double loHz, double hiHz) const {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const double a = std::max(loHz, points_[i].frequencyHz);
    const double c = std::min(hiHz, points_[i + 1].frequencyHz);
    if (c > a) sum += segmentIntegral(points_[i], points_[i + 1], a, c);
  }
  return std::sqrt(sum);
}

}  // namespace spud::acq
