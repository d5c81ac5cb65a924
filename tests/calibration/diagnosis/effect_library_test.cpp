// The candidate effects: their channel dynamics, rig changes and the library's contents.
#include <gtest/gtest.h>

#include <numbers>

#include "calibration/diagnosis/effect_library.h"
#include "core/model/builtin_rigs.h"
#include "core/util/error.h"
#include "support/expect_close.h"

namespace spud::diag {
namespace {

Session demo() { return readSession(test::resourcePath("sessions/demo")); }

const Candidate& find(const Library& l, const std::string& name) {
  for (const Candidate& c : l.candidates)
    if (c.name() == name) return c;
  throw std::runtime_error("no candidate " + name);
}

TEST(EffectLibrary, ChannelSkewIsAPureDelayOnItsChannelOnly) {
  const Session s = demo();
  const Library l = candidateLibrary(s, "channel_skew");
  const Candidate& c = find(l, "channel_skew(CH5)");
  const double w = 2 * std::numbers::pi * 400.0, tau = 1.3e-4;
  ChannelSpec ch5, ch6;
  ch5.channel = "CH5";
  ch6.channel = "CH6";
  const auto g = channelGain(c, tau, ch5, w);
  EXPECT_NEAR(std::abs(g), 1.0, 1e-15);
  EXPECT_NEAR(std::arg(g), -w * tau, 1e-12);  // sampled late: a lag
  EXPECT_EQ(channelGain(c, tau, ch6, w), std::complex<double>(1.0));
}

TEST(EffectLibrary, GyroLowPassHasHalfPowerAndMinus45DegreesAtItsCutoff) {
  const Session s = demo();
  const Library l = candidateLibrary(s, "sensor_dynamics");
  const Candidate& c = find(l, "sensor_dynamics(CH4)");
  ChannelSpec ch4;
  ch4.channel = "CH4";
  const auto g = channelGain(c, 800.0, ch4, 2 * std::numbers::pi * 800.0);
  EXPECT_NEAR(std::abs(g), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(std::arg(g), -std::numbers::pi / 4, 1e-12);
}

TEST(EffectLibrary, RigEffectsChangeTheRigAsTheVirtualLabDoes) {
  const Session s = demo();
  const Library l = candidateLibrary(s, "leg_hull_joint,sensor_mass,hull_mass");
  const RigSpec joint = applyToRig(s.rig, find(l, "leg_hull_joint"), 1e4, s);
  for (const LegSpec& leg : joint.legs) EXPECT_DOUBLE_EQ(*leg.joints.hullKr, leg.multiplicity * 1e4);  // per physical leg
  const RigSpec mass = applyToRig(s.rig, find(l, "sensor_mass"), 0.012, s);
  // One mass at each distinct sensor height on the instrumented leg: 0.46, 0.286, 0.143 m.
  EXPECT_EQ(mass.lumpedMasses.size(), s.rig.lumpedMasses.size() + 3);
  EXPECT_DOUBLE_EQ(applyToRig(s.rig, find(l, "hull_mass"), 1.05, s).hull.mass, 1.05 * s.rig.hull.mass);
}

TEST(EffectLibrary, LibraryNamesWhatItCannotTestAndRefusesUnknownEffects) {
  const Session s = demo();
  const Library all = candidateLibrary(s, "all");
  int skews = 0;
  for (const Candidate& c : all.candidates) skews += c.effect == "channel_skew";
  EXPECT_EQ(skews, 5);  // CH2..CH6: every substructure channel
  ASSERT_EQ(all.notTested.size(), 2u);
  EXPECT_EQ(all.notTested[0].effect, "modal_damping");
  EXPECT_EQ(all.notTested[1].effect, "support_friction");
  try {
    candidateLibrary(s, "leg_hull_joint,hull_joint");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown effect 'hull_joint'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--effects"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spud::diag
