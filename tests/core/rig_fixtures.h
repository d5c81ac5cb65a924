#pragma once
// Small rigs for the structural tests.
#include "core/model/rig.h"

namespace spud::test {

// One vertical beam (the lab's aluminium tube) on a support, topped by a rigid "hull"
// of the given mass and rotary inertia; base springs null = restrained.
inline RigSpec singleBeam(double hullMass, double hullRotary, SupportSpec support, double maxElement = 0.02) {
  RigSpec r;
  LegSpec l;
  l.id = "beam";
  l.x = 0.0;
  l.length = 0.571;
  l.E = 68.67e9;
  l.I = 5.271e-9;
  l.A = 9.766e-5;
  l.density = 2700.0;
  l.support = support;
  r.legs = {l};
  r.hull.mass = hullMass;
  r.hull.rotaryInertia = hullRotary;
  r.maxElementLength = maxElement;
  return r;
}

}  // namespace spud::test
