// Issue 2, check 2: static sway stiffness of the 1:210 rig with the supports blocked,
// against 3 x 12EI/L^3 (clamped-guided legs) and its joint-compliant form
// 12EI/L^3 / (1 + 6EI/(kj L)) per leg.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "core/analysis/frequency_response.h"
#include "core/model/builtin_rigs.h"
#include "core/model/frame_model.h"
#include "support/expect_close.h"

using namespace spud;

namespace {

// Rig with supports blocked, no P-delta and practically inextensible legs (A x 1e4), so
// that the rigid hull cannot rotate and each leg is clamped-guided.
RigSpec blockedRig() {
  RigSpec r = labRig1to210();
  r.geometricStiffness = false;
  for (LegSpec& l : r.legs) {
    l.support = {std::nullopt, std::nullopt, std::nullopt, "blocked"};
    l.A *= 1e4;
    l.density /= 1e4;  // keep the mass (irrelevant to statics, kept for realism)
  }
  return r;
}

double swayStiffness(const RigSpec& r) {
  const FrameModel m = buildFrameModel(r);
  const Eigen::VectorXd f = forcePattern(m, Location::hull());
  const Eigen::VectorXd u = m.K().llt().solve(f);
  return 1.0 / m.selector(Location::hull(), Component::U).dot(u);
}

}  // namespace

TEST(StaticSway, BlockedSupportsGiveThreeClampedGuidedLegs) {
  const RigSpec r = blockedRig();
  const double EI = r.legs[0].E * r.legs[0].I, L = r.legs[0].length;
  const double expected = 3.0 * 12.0 * EI / (L * L * L);
  EXPECT_NEAR(expected, 69.99e3, 10.0);  // the figure, N/m
  EXPECT_TRUE(test::relClose(swayStiffness(r), expected, 0.01));
}

TEST(StaticSway, JointSpringsAtBothEndsSoftenEachLegByTheFormula) {
  RigSpec r = blockedRig();
  const double kj = 1.0e3;  // N m/rad per physical leg, both ends
  for (LegSpec& l : r.legs) l.joints = {kj * l.multiplicity, kj * l.multiplicity};
  const double EI = r.legs[0].E * r.legs[0].I, L = r.legs[0].length;
  const double perLeg = 12.0 * EI / (L * L * L) / (1.0 + 6.0 * EI / (kj * L));
  const double k = swayStiffness(r);
  EXPECT_TRUE(test::relClose(k, 3.0 * perLeg, 0.01));
  EXPECT_LT(k, 0.5 * 69.99e3);  // these joints halve the stiffness at least
}
