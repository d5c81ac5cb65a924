#include "calibration/diagnosis/effect_library.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include "calibration/diagnosis/diagnosis_internal.h"
#include "core/util/error.h"

namespace spud::diag {

const char* toString(Stage s) {
  switch (s) {
    case Stage::Static: return "static";
    case Stage::Impact: return "impact";
    case Stage::Dynamic: return "dynamic";
  }
  return "?";
}

bool Candidate::affects(Stage s) const { return std::find(stages.begin(), stages.end(), s) != stages.end(); }

std::vector<std::string> effectNames() {
  return {"leg_support_joint", "leg_hull_joint", "sensor_mass",   "sensor_dynamics", "channel_skew",
          "support_translation", "support_friction", "modal_damping", "hull_mass",       "sensor_position"};
}

namespace {

bool isSubstructureChannel(const Session& s, const ChannelSpec& c) {
  if (!s.identification || c.at.isHull()) return false;
  const SubstructureSpec& ss = s.identification->substructure;
  return c.at.leg == ss.leg && c.at.height <= ss.interfaceHeight + 1e-9 && c.quantity != "force";
}

}  // namespace

Library candidateLibrary(const Session& s, const std::string& wanted) {
  std::set<std::string> want;
  const std::vector<std::string> known = effectNames();
  if (wanted == "all") {
    want.insert(known.begin(), known.end());
  } else {
    std::stringstream in(wanted);
    for (std::string item; std::getline(in, item, ',');) {
      if (std::find(known.begin(), known.end(), item) == known.end()) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        throw InputError("--effects", "unknown effect '" + item + "' (known: all, " + list + ")");
      }
      want.insert(item);
    }
  }
  Library lib;
  using S = Stage;
  // Rig effects. Stiffness ranges span "nearly rigid" down to "softer than the leg".
  if (want.count("leg_support_joint"))
    lib.candidates.push_back({"leg_support_joint", "", "kr", "N m/rad", 3e4, 1e2, 1e7, true, {S::Static, S::Impact, S::Dynamic}, true, true});
  if (want.count("leg_hull_joint"))
    lib.candidates.push_back({"leg_hull_joint", "", "kr", "N m/rad", 3e4, 1e2, 1e7, true, {S::Static, S::Impact}, false, false});
  if (want.count("support_translation"))
    lib.candidates.push_back({"support_translation", "", "kx", "N/m", 1e7, 1e3, 1e9, true, {S::Static, S::Impact, S::Dynamic}, false, true});
  if (want.count("sensor_mass"))
    lib.candidates.push_back({"sensor_mass", "", "mass", "kg", 1e-3, 1e-5, 0.2, true, {S::Impact, S::Dynamic}, false, true});
  if (want.count("hull_mass"))
    lib.candidates.push_back({"hull_mass", "", "factor", "", 1.0, 0.5, 2.0, true, {S::Impact}, false, false});
  // Channel effects, one candidate per substructure channel they can act on.
  for (const ChannelSpec& c : s.channels) {
    if (!isSubstructureChannel(s, c)) continue;
    if (want.count("channel_skew"))
      lib.candidates.push_back({"channel_skew", c.channel, "delay", "s", 0.0, -1e-3, 1e-3, false, {S::Dynamic}, false, false});
    const bool gyro = c.quantity == "angular_velocity" || c.quantity == "angular_acceleration";
    if (want.count("sensor_dynamics") && gyro)
      lib.candidates.push_back({"sensor_dynamics", c.channel, "gyro_lowpass_hz", "Hz", 3000.0, 100.0, 20000.0, true, {S::Dynamic}, false, false, true});
    const double ifaceH = s.identification->substructure.interfaceHeight;
    if (want.count("sensor_position") && c.quantity == "acceleration_x" && c.at.height < ifaceH - 1e-9)
      lib.candidates.push_back({"sensor_position", c.channel, "offset", "m", 0.0, -0.03, 0.03, false, {S::Dynamic}, false, true});
  }
  if (want.count("modal_damping"))
    lib.notTested.push_back({"modal_damping", "one substructure mode lies in the identification band, and Rayleigh alpha, beta (identified with "
                                              "every candidate) give it any damping ratio: modal damping cannot be told from Rayleigh damping there. The "
                                              "impact stage compares each hammer-test mode's damping ratio with the session's damping law"});
  if (want.count("support_friction"))
    lib.notTested.push_back({"support_friction", "Coulomb friction is non-linear (amplitude dependent); the linear candidate models cannot "
                                                 "represent it. A test at two shaker levels would reveal it as an amplitude-dependent fixity"});
  return lib;
}

namespace {

int instrumentedLeg(const Session& s) { return s.identification ? s.identification->substructure.leg : 0; }

// The sensor locations on the instrumented leg, each height once (a triax and a gyro in
// one block are one location).
std::vector<Location> sensorLocations(const Session& s) {
  std::vector<Location> at;
  for (const ChannelSpec& ch : s.channels)
    if (!ch.at.isHull() && ch.at.leg == instrumentedLeg(s) &&
        std::none_of(at.begin(), at.end(), [&](const Location& l) { return std::abs(l.height - ch.at.height) < 1e-9; }))
      at.push_back(ch.at);
  return at;
}

}  // namespace

RigSpec applyToRig(const RigSpec& rig, const Candidate& c, double value, const Session& s) {
  RigSpec r = rig;
  for (int i = 0; i < static_cast<int>(r.legs.size()); ++i) {
    LegSpec& leg = r.legs[i];
    const double m = leg.multiplicity;  // per physical leg, as the virtual lab states it
    if (c.effect == "leg_support_joint") leg.joints.supportKr = m * value;
    if (c.effect == "leg_hull_joint") leg.joints.hullKr = m * value;
    if (c.effect == "support_translation") leg.support.kx = m * value;
  }
  if (c.effect == "hull_mass") r.hull.mass *= value;
  if (c.effect == "sensor_mass")
    for (const Location& l : sensorLocations(s)) r.lumpedMasses.push_back({l, value, 0.0, "sensor mass (diagnosis)"});
  return r;
}

std::vector<ChannelSpec> applyToChannels(const std::vector<ChannelSpec>& channels, const Candidate& c, double value) {
  std::vector<ChannelSpec> out = channels;
  if (c.effect == "sensor_position")
    for (ChannelSpec& ch : out)
      if (ch.channel == c.channel) ch.at.height += value;
  return out;
}

std::string whereItActs(const Candidate& c, const Session& s) {
  const int leg = instrumentedLeg(s);
  const std::string legName = leg < static_cast<int>(s.rig.legs.size()) ? "leg " + s.rig.legs[static_cast<size_t>(leg)].id : "the instrumented leg";
  if (c.effect == "leg_support_joint") return "the joints between the legs and their supports (the bottom of " + legName + "'s substructure)";
  if (c.effect == "leg_hull_joint") return "the joints between the legs and the hull (above the instrumented substructure)";
  if (c.effect == "support_translation") return "the support pivots (the bottom of every leg)";
  if (c.effect == "hull_mass") return "the hull";
  if (c.effect == "sensor_mass") {
    std::string at;
    for (const Location& l : sensorLocations(s)) at += (at.empty() ? "" : ", ") + detail::fmt(l.height);
    return "the sensors on " + legName + " (at " + at + " m)";
  }
  for (const ChannelSpec& ch : s.channels)
    if (ch.channel == c.channel) {
      const std::string h = ch.at.isHull() ? "on the hull" : "at " + detail::fmt(ch.at.height) + " m on " + legName;
      if (c.effect == "sensor_position") return "the position of " + ch.channel + "'s sensor (" + h + ")";
      return ch.channel + "'s own sensor and acquisition (" + ch.quantity + ", " + h + ")";
    }
  return c.name();
}

std::complex<double> channelGain(const Candidate& c, double value, const ChannelSpec& channel, double omega) {
  using C = std::complex<double>;
  if (channel.channel != c.channel) return 1.0;
  // A channel sampled `value` seconds late reads x(t - value) = e^{-i w value} x.
  if (c.effect == "channel_skew") return std::exp(C(0.0, -omega * value));
  if (c.effect == "sensor_dynamics") return 1.0 / C(1.0, omega / (2.0 * std::numbers::pi * value));
  return 1.0;
}

}  // namespace spud::diag
