#include "tools/virtual_lab/static_tables.h"

#include <cstdio>

namespace spud::vlab {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

std::string springsCsv(const StaticSettings& s, Rng& rng) {
  std::string out = "support,force_kN,d1_mm,d2_mm\n";
  const double a = s.halfPlateLength;
  for (const auto& [name, kr] : s.supports) {
    const double tilt = rng.uniform(-0.02, 0.02);  // the plate twists a little under load
    for (double fkN : s.springForcesKn) {
      const double F = fkN * 1e3 * (1.0 + 0.002 * rng.normal());  // load cell reading scatter
      const double theta = F * a / kr;
      const double d = theta * a * 1e3;  // mm
      const double d1 = d * (1.0 + tilt) + s.transducerNoiseMm * rng.normal();
      const double d2 = d * (1.0 - tilt) + s.transducerNoiseMm * rng.normal();
      out += name + "," + fmt("%.4f", F * 1e-3) + "," + fmt("%.3f", d1) + "," + fmt("%.3f", d2) + "\n";
    }
  }
  return out;
}

std::string legsCsv(const StaticSettings& s, double compliance, Rng& rng) {
  std::string out = "test,mass_kg,d1_mm,d2_mm\n";
  for (int r = 1; r <= s.legRepeats; ++r)
    for (double m : s.legMassesKg) {
      const double d = m * s.gravity * compliance * 1e3;  // mm
      const double d1 = d + s.transducerNoiseMm * rng.normal();
      const double d2 = d + s.transducerNoiseMm * rng.normal();
      out += std::to_string(r) + "," + fmt("%g", m) + "," + fmt("%.3f", d1) + "," + fmt("%.3f", d2) + "\n";
    }
  return out;
}

}  // namespace spud::vlab
