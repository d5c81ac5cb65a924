#include "core/model/rig.h"

#include <cmath>
#include <sstream>

#include "core/util/error.h"

namespace spud {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void requirePositive(double v, const std::string& field, const char* what) {
  if (!std::isfinite(v) || v <= 0.0)
    throw InputError(field, std::string(what) + " must be a positive finite number, got " + num(v));
}
void requireNonNegative(double v, const std::string& field, const char* what) {
  if (!std::isfinite(v) || v < 0.0)
    throw InputError(field, std::string(what) + " must be zero or positive, got " + num(v));
}
void requireSpring(const std::optional<double>& k, const std::string& field) {
  if (k) requireNonNegative(*k, field, "a spring stiffness (null for rigid)");
}

}  // namespace

void validateLocation(const RigSpec& rig, const Location& loc, const std::string& field) {
  if (loc.isHull()) return;
  if (loc.leg >= static_cast<int>(rig.legs.size()))
    throw InputError(field, "leg " + std::to_string(loc.leg) + " does not exist (the rig has " +
                                std::to_string(rig.legs.size()) + " legs, numbered from 0)");
  const double L = rig.legs[loc.leg].length;
  if (!std::isfinite(loc.height) || loc.height < -1e-12 || loc.height > L * (1.0 + 1e-12))
    throw InputError(field, "height " + num(loc.height) + " m is not on leg " + std::to_string(loc.leg) +
                                " (0 to " + num(L) + " m above its pivot)");
}

void validateRig(const RigSpec& rig) {
  if (rig.legs.empty()) throw InputError("rig.legs", "the rig needs at least one leg");
  for (size_t i = 0; i < rig.legs.size(); ++i) {
    const LegSpec& l = rig.legs[i];
    const std::string f = "rig.legs[" + std::to_string(i) + "]";
    if (!std::isfinite(l.x)) throw InputError(f + ".x", "must be a finite number");
    requirePositive(l.length, f + ".length", "leg length");
    requirePositive(l.E, f + ".E", "Young's modulus");
    requirePositive(l.I, f + ".I", "second moment of area");
    requirePositive(l.A, f + ".A", "cross-section area");
    requirePositive(l.density, f + ".density", "density");
    if (l.multiplicity < 1) throw InputError(f + ".multiplicity", "must be 1 or more, got " + std::to_string(l.multiplicity));
    requireSpring(l.support.kx, f + ".support.kx");
    requireSpring(l.support.ky, f + ".support.ky");
    requireSpring(l.support.kr, f + ".support.kr");
    requireSpring(l.joints.hullKr, f + ".joints.hull_kr");
    requireSpring(l.joints.supportKr, f + ".joints.support_kr");
    if (l.hydro) {
      requireNonNegative(l.hydro->De, f + ".hydro.De", "drag diameter");
      requireNonNegative(l.hydro->Ae, f + ".hydro.Ae", "inertia area");
      requireNonNegative(l.hydro->Cd, f + ".hydro.Cd", "drag coefficient");
      if (!std::isfinite(l.hydro->Cm) || l.hydro->Cm < 1.0)
        throw InputError(f + ".hydro.Cm", "inertia coefficient must be >= 1, got " + num(l.hydro->Cm));
    }
  }
  requireNonNegative(rig.hull.mass, "rig.hull.mass", "hull mass");
  requireNonNegative(rig.hull.rotaryInertia, "rig.hull.rotary_inertia", "hull rotary inertia");
  if (!rig.hull.rigid) {
    requirePositive(rig.hull.E, "rig.hull.E", "a beam hull's Young's modulus");
    requirePositive(rig.hull.I, "rig.hull.I", "a beam hull's second moment of area");
    requirePositive(rig.hull.A, "rig.hull.A", "a beam hull's area");
    if (rig.hull.elements < 1) throw InputError("rig.hull.elements", "must be 1 or more");
    bool spans = false;
    for (const LegSpec& l : rig.legs) spans |= std::abs(l.x - rig.legs[0].x) > 1e-9;
    if (!spans) throw InputError("rig.hull.rigid", "a beam hull needs legs at two or more x positions");
  }
  requirePositive(rig.maxElementLength, "rig.max_element_length", "maximum element length");
  requirePositive(rig.gravity, "rig.gravity", "gravity");
  for (size_t i = 0; i < rig.lumpedMasses.size(); ++i) {
    const std::string f = "rig.lumped_masses[" + std::to_string(i) + "]";
    validateLocation(rig, rig.lumpedMasses[i].at, f + ".at");
    requireNonNegative(rig.lumpedMasses[i].mass, f + ".mass", "mass");
    requireNonNegative(rig.lumpedMasses[i].rotaryInertia, f + ".rotary_inertia", "rotary inertia");
  }
  const DampingSpec& d = rig.damping;
  if (d.type == DampingSpec::Type::Rayleigh) {
    requireNonNegative(d.alpha, "rig.damping.alpha", "Rayleigh alpha");
    requireNonNegative(d.beta, "rig.damping.beta", "Rayleigh beta");
  }
  for (size_t i = 0; i < d.ratios.size(); ++i) {
    const std::string f = "rig.damping.ratios[" + std::to_string(i) + "]";
    if (d.ratios[i].mode < 1) throw InputError(f + ".mode", "modes are numbered from 1");
    if (!std::isfinite(d.ratios[i].zeta) || d.ratios[i].zeta < 0.0 || d.ratios[i].zeta >= 1.0)
      throw InputError(f + ".zeta", "damping ratio must be in [0, 1), got " + num(d.ratios[i].zeta));
  }
  if (rig.water) {
    requirePositive(rig.water->depth, "rig.water.depth", "water depth");
    requirePositive(rig.water->density, "rig.water.density", "water density");
  }
}

}  // namespace spud
