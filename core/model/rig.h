#pragma once
// The rig: the input of the structural model, as described by the `rig` block of a
// v1 session (../shared/spec/session-v1.md), plus the v1.x additions the prototype
// jack-up needs (hull beam mesh, water and Morison data). SI units throughout.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace spud {

// A point of the 2-D frame: on leg `leg` at `height` above its support pivot, or the
// hull's centre when leg < 0.
struct Location {
  int leg = -1;
  double height = 0.0;
  bool isHull() const { return leg < 0; }
  static Location hull() { return {}; }
  static Location onLeg(int leg, double height) { return {leg, height}; }
};

// Springs at a support pivot. nullopt = rigid (restrained), 0 = free.
struct SupportSpec {
  std::optional<double> kx;  // N/m
  std::optional<double> ky;  // N/m
  std::optional<double> kr;  // N m/rad
  std::string name;
};

// Rotational springs between the leg and what it is bonded to. nullopt = rigid.
struct JointSpec {
  std::optional<double> hullKr;     // N m/rad, leg top to hull
  std::optional<double> supportKr;  // N m/rad, leg base to support plate
};

// Morison data of a leg for wave loading and added mass (v1.x addition).
struct HydroSpec {
  double De = 0.0;  // equivalent drag diameter, m
  double Ae = 0.0;  // equivalent area for inertia, m^2
  double Cd = 0.0;  // drag coefficient
  double Cm = 0.0;  // inertia coefficient (added mass coefficient Cm - 1)
};

struct LegSpec {
  std::string id;
  double x = 0.0;        // m, horizontal position of the pivot
  double length = 0.0;   // m, pivot to hull connection
  int multiplicity = 1;  // physical legs combined into this in-plane beam
  double E = 0.0;        // Pa
  double I = 0.0;        // m^4, of one physical leg
  double A = 0.0;        // m^2, of one physical leg
  double density = 0.0;  // kg/m^3
  SupportSpec support;   // springs of the combined support (sum over physical legs)
  JointSpec joints;
  std::optional<HydroSpec> hydro;
};

struct HullSpec {
  double mass = 0.0;           // kg
  double rotaryInertia = 0.0;  // kg m^2 about the centre
  bool rigid = true;           // rigid body joining the leg tops, or a beam
  double E = 0.0, I = 0.0, A = 0.0;  // beam hull only
  int elements = 4;                  // beam hull only: elements between the outer legs (v1.x)
};

struct LumpedMass {
  Location at;
  double mass = 0.0;           // kg, on both translations
  double rotaryInertia = 0.0;  // kg m^2
  std::string label;
};

struct ModalRatio {
  int mode = 1;  // 1-based
  double zeta = 0.0;
};

struct DampingSpec {
  enum class Type { None, Rayleigh, Modal };
  Type type = Type::None;
  double alpha = 0.0;  // 1/s (Rayleigh, mass-proportional)
  double beta = 0.0;   // s   (Rayleigh, stiffness-proportional)
  std::vector<ModalRatio> ratios;  // modal; modes not listed are undamped
};

// Still water around the legs (v1.x addition for the prototype).
struct WaterSpec {
  double depth = 0.0;       // m, sea bed (y = 0) to still water level
  double density = 1025.0;  // kg/m^3
};

struct RigSpec {
  std::string name;
  std::vector<LegSpec> legs;
  HullSpec hull;
  std::vector<LumpedMass> lumpedMasses;
  DampingSpec damping;
  bool geometricStiffness = false;  // P-delta from the hull weight, shared by physical legs
  double maxElementLength = 0.02;   // m
  double gravity = 9.81;            // m/s^2, for the P-delta axial load
  std::optional<WaterSpec> water;
};

// Throws spud::InputError naming the field ("rig.legs[1].E") for any value the model
// cannot use (non-positive length, stiffness, bad multiplicity, location off the leg).
void validateRig(const RigSpec& rig);

// Throws spud::InputError naming `field` if `loc` is not on the rig.
void validateLocation(const RigSpec& rig, const Location& loc, const std::string& field);

}  // namespace spud
