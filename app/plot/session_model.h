#pragma once
// The structural model of a session as the front ends draw and analyse it: the rig with
// a node at every sensor, lumped mass and the identification interface.
#include <vector>

#include "core/model/frame_model.h"
#include "core/session/session.h"

namespace spud::plot {

// Locations that must be mesh nodes: every channel's location and the interface.
std::vector<Location> sessionStations(const Session& s);

// buildFrameModel(s.rig, sessionStations(s)); throws what it throws (InputError naming
// the rig field).
FrameModel buildSessionModel(const Session& s);

}  // namespace spud::plot
