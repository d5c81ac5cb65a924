#include "core/session/session_model.h"

namespace spud {

std::vector<Location> modelStations(const Session& s) {
  std::vector<Location> st;
  for (const ChannelSpec& c : s.channels) st.push_back(c.at);
  if (s.identification)
    st.push_back(Location::onLeg(s.identification->substructure.leg, s.identification->substructure.interfaceHeight));
  return st;
}

FrameModel buildSessionModel(const Session& s) { return buildFrameModel(s.rig, modelStations(s)); }

}  // namespace spud
