// The impact stage compares a measured peak with the model mode it was paired with at the
// session's rig, followed by shape, not with whichever mode comes nearest in frequency.
// Case: the 1:210 rig on translational support springs (fore leg kx, the aft legs' combined
// support twice that). With 200 kN/m the fore leg's first bending mode lies at 241.25 Hz;
// with 182.8 kN/m it drops to 237.7 Hz and the aft legs' mode sits at 241.25 Hz instead.
#include <gtest/gtest.h>

#include <string>

#include "calibration/diagnosis/diagnosis_internal.h"
#include "core/session/session.h"
#include "support/expect_close.h"

namespace spud::diag::detail {
namespace {

RigSpec onTranslationSprings(RigSpec rig, double kxFore) {
  rig.legs.at(0).support.kx = kxFore;
  rig.legs.at(1).support.kx = 2.0 * kxFore;
  return rig;
}

TEST(ModePairing, AMeasuredPeakFollowsItsModesShapeNotTheNearestFrequency) {
  const Session s = readSession(test::resourcePath("sessions/demo"));
  StageData d;
  d.frequencies.push_back({});
  d.frequencies.back().frequency = 241.252;  // the fore leg's mode at kx = 200 kN/m
  d.frequencies.back().stdError = 0.0011;
  pairPeaksWithModes(d, s.rig);  // the session's rig: pivots restrained, the leg mode at 284 Hz
  ASSERT_EQ(d.peakShapes.size(), 1u);

  // The mode nearest the peak is the aft legs' (241.25 Hz) at 182.8 kN/m: a frequency
  // match would read no gap at all there.
  const RigSpec soft = onTranslationSprings(s.rig, 182813.0);
  const SampledModes at = sampledModes(soft, d.shapeStations, {241.252});
  Eigen::Index nearest = 0;
  (at.frequencyHz.array() - 241.252).abs().minCoeff(&nearest);
  EXPECT_NEAR(at.frequencyHz[nearest], 241.25, 0.01);
  const Eigen::Index paired = pairedMode(at, d.peakShapes[0], 241.252);
  EXPECT_NE(paired, nearest);
  EXPECT_NEAR(at.frequencyHz[paired], 237.7, 0.1);
  const StageResiduals r = impactResiduals(soft, d);
  ASSERT_EQ(r.r.size(), 1u);  // no damping measured
  EXPECT_LT(r.r[0], -1000.0) << r.details[0];

  // At 200 kN/m the paired mode is on the peak (to the session mesh's discretisation).
  const StageResiduals right = impactResiduals(onTranslationSprings(s.rig, 2e5), d);
  EXPECT_LT(std::abs(right.r[0]), 10.0) << right.details[0];
}

}  // namespace
}  // namespace spud::diag::detail
