#pragma once
// The structural model of a session as every front end and analysis builds it: the rig
// with a mesh node at every sensor and at the identification interface.
#include <vector>

#include "core/model/frame_model.h"
#include "core/session/session.h"

namespace spud {

// Locations that must be mesh nodes: every channel's location and the interface.
std::vector<Location> modelStations(const Session& s);

// buildFrameModel(s.rig, modelStations(s)); throws what it throws (InputError naming the
// rig field).
FrameModel buildSessionModel(const Session& s);

}  // namespace spud
