#include "core/model/builtin_rigs.h"

#include "core/analysis/modal.h"
#include "core/model/damping.h"
#include "core/model/frame_model.h"
#include "core/util/error.h"

namespace spud {

RigSpec labRig1to210() {
  RigSpec r;
  r.name = "1:210 jack-up laboratory model";
  // Aluminium tube Do = 22.225 mm, t = 1.5 mm (thesis Tables 5.1-5.2).
  LegSpec fore{"FW", 0.0, 0.571, 1, 68.67e9, 5.271e-9, 9.766e-5, 2700.0, {}, {}, {}};
  fore.support = {std::nullopt, std::nullopt, 550.0, "A"};
  LegSpec aft = fore;
  aft.id = "AF";
  aft.x = 0.2;
  aft.multiplicity = 2;
  aft.support = {std::nullopt, std::nullopt, 584.0 + 574.0, "B+C"};
  r.legs = {fore, aft};
  r.hull = {8.4, 0.03, true, 0, 0, 0, 4};
  r.lumpedMasses = {{Location::onLeg(0, 0.428), 0.040, 0.0, "triax + gyro"}};
  r.damping.type = DampingSpec::Type::Rayleigh;
  r.damping.alpha = 0.5;
  r.damping.beta = 2.0e-6;
  r.geometricStiffness = true;
  r.maxElementLength = 0.02;
  return r;
}

RigSpec prototypeRig(PrototypeFoundation f) {
  RigSpec r;
  const double legMass = 1200e3, L = 120.0, A = 0.6;
  LegSpec w{"windward", 0.0, L, 1, 200e9, 15.0, A, legMass / (A * L), {}, {}, HydroSpec{8.50, 3.66, 1.1, 2.0}};
  // Foundation springs per leg (thesis Table 2.1).
  double kx = 0, ky = 0, kr = 0, zeta = 0.03;
  switch (f) {
    case PrototypeFoundation::Franklin:
      kx = 3.24e8, ky = 6.97e8, kr = 2.87e10, zeta = 0.03;
      r.name = "Magellan jack-up, Franklin foundation";
      break;
    case PrototypeFoundation::Elgin:
      kx = 2.21e8, ky = 2.99e8, kr = 1.78e10, zeta = 0.035;
      r.name = "Magellan jack-up, Elgin foundation";
      break;
    case PrototypeFoundation::Pinned:
      r.name = "Magellan jack-up, pinned footings (translations restrained, no fixity)";
      break;
    case PrototypeFoundation::Fixed:
      r.name = "Magellan jack-up, fixed footings";
      break;
  }
  if (f == PrototypeFoundation::Fixed) {
    w.support = {std::nullopt, std::nullopt, std::nullopt, "fixed"};
  } else if (f == PrototypeFoundation::Pinned) {
    w.support = {std::nullopt, std::nullopt, 0.0, "pinned"};
  } else {
    w.support = {kx, ky, kr, "spudcan"};
  }
  LegSpec lw = w;
  lw.id = "leeward";
  lw.x = 42.0;
  lw.multiplicity = 2;
  if (f == PrototypeFoundation::Franklin || f == PrototypeFoundation::Elgin)
    lw.support = {2 * kx, 2 * ky, 2 * kr, "2 spudcans"};
  r.legs = {w, lw};
  r.hull.rigid = false;
  r.hull.mass = 13650e3;
  r.hull.E = 200e9;
  r.hull.I = 150.0;
  r.hull.A = 6.0;
  r.hull.elements = 4;
  r.lumpedMasses = {{Location::onLeg(0, 0.0), 600e3, 0.0, "spudcan"}, {Location::onLeg(1, 0.0), 1200e3, 0.0, "2 spudcans"}};
  r.geometricStiffness = true;
  r.maxElementLength = 12.0;  // 10 elements per leg, node 1 at the spudcan
  r.water = WaterSpec{92.0, 1025.0};
  // Rayleigh damping with `zeta` on the first two modes of this very model.
  const ModalResult modes = modalAnalysis(buildFrameModel(r));
  const auto [alpha, beta] = rayleighFromRatios(modes.omega[0], zeta, modes.omega[1], zeta);
  r.damping.type = DampingSpec::Type::Rayleigh;
  r.damping.alpha = alpha;
  r.damping.beta = beta;
  return r;
}

std::vector<std::string> builtinRigNames() {
  return {"lab-1to210", "prototype-franklin", "prototype-elgin", "prototype-pinned", "prototype-fixed"};
}

namespace {

ChannelSpec channel(const char* ch, const char* q, Location at, double s, const char* unit) {
  ChannelSpec c;
  c.channel = ch;
  c.quantity = q;
  c.at = at;
  c.sensitivity = s;
  c.unit = unit;
  return c;
}

Session labSession() {
  Session s;
  s.name = "1:210 jack-up, support A fixity (built-in)";
  s.rig = labRig1to210();
  // Sensor set of thesis Table 5.5, positions as in session-v1.md.
  s.channels = {channel("CH1", "force", Location::hull(), 11.24, "mV/N"),
                channel("CH2", "acceleration_x", Location::onLeg(0, 0.428), 524.8, "mV/g"),
                channel("CH3", "acceleration_y", Location::onLeg(0, 0.428), 529.3, "mV/g"),
                channel("CH4", "angular_velocity", Location::onLeg(0, 0.428), 1342.9, "mV/(rad/s)"),
                channel("CH5", "acceleration_x", Location::onLeg(0, 0.286), 494.0, "mV/g"),
                channel("CH6", "acceleration_x", Location::onLeg(0, 0.143), 505.5, "mV/g"),
                channel("CH7", "acceleration_x", Location::hull(), 10.2, "mV/g")};
  IdentificationSpec id;
  id.substructure = {0, 0.428};
  id.unknowns = {{"support_kr", 275.0, 1100.0}, {"alpha", 0.0, 20.0}, {"beta", 0.0, 2.0e-5}};
  id.bandLowHz = 200.0;
  id.bandHighHz = 500.0;
  id.samples = 4096;
  id.skipSeconds = 0.4;
  s.identification = id;
  return s;
}

}  // namespace

Session builtinSession(const std::string& name) {
  if (name == "lab-1to210") return labSession();
  Session s;
  if (name == "prototype-franklin") s.rig = prototypeRig(PrototypeFoundation::Franklin);
  else if (name == "prototype-elgin") s.rig = prototypeRig(PrototypeFoundation::Elgin);
  else if (name == "prototype-pinned") s.rig = prototypeRig(PrototypeFoundation::Pinned);
  else if (name == "prototype-fixed") s.rig = prototypeRig(PrototypeFoundation::Fixed);
  else {
    std::string list;
    for (const std::string& n : builtinRigNames()) list += (list.empty() ? "" : ", ") + n;
    throw InputError("--rig", "unknown built-in rig '" + name + "' (known: " + list + ")");
  }
  s.name = s.rig.name;
  return s;
}

}  // namespace spud
