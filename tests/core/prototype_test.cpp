// Issue 2, check 3: thesis Table 2.3, fundamental frequency (rad/s) of the Magellan
// jack-up: Franklin 1.0487, Elgin 0.8795 (within 1%), pinned 0.8431 (within 3%).
#include <gtest/gtest.h>

#include <iostream>

#include "core/analysis/modal.h"
#include "core/model/builtin_rigs.h"
#include "core/model/frame_model.h"
#include "support/expect_close.h"

using namespace spud;

namespace {
double fundamental(const RigSpec& r) { return modalAnalysis(buildFrameModel(r)).omega[0]; }
}  // namespace

TEST(PrototypeJackup, FranklinFixityMatchesTable23) {
  EXPECT_TRUE(test::relClose(fundamental(prototypeRig(PrototypeFoundation::Franklin)), 1.0487, 0.01));
}

TEST(PrototypeJackup, ElginFixityMatchesTable23) {
  EXPECT_TRUE(test::relClose(fundamental(prototypeRig(PrototypeFoundation::Elgin)), 0.8795, 0.01));
}

TEST(PrototypeJackup, PinnedFootingsMatchTable23) {
  EXPECT_TRUE(test::relClose(fundamental(prototypeRig(PrototypeFoundation::Pinned)), 0.8431, 0.03));
}

TEST(PrototypeJackup, FixedFootingsAreReportedNotMatched) {
  // Table 2.3 gives 1.4902 rad/s for "fixed"; the published data do not say which
  // restraint that is. Two readings are computed and printed; neither is asserted
  // against the thesis (see docs/ARCHITECTURE.md, "Reference checks").
  const double allRigid = fundamental(prototypeRig(PrototypeFoundation::Fixed));
  RigSpec stiffRotation = prototypeRig(PrototypeFoundation::Franklin);
  for (LegSpec& l : stiffRotation.legs) l.support.kr.reset();
  const double franklinTranslations = fundamental(stiffRotation);
  std::cout << "[fixed footings] all DOFs restrained: " << allRigid
            << " rad/s; Franklin translational springs with rigid rotation: " << franklinTranslations
            << " rad/s; thesis: 1.4902 rad/s\n";
  EXPECT_GT(allRigid, franklinTranslations);
  EXPECT_GT(franklinTranslations, fundamental(prototypeRig(PrototypeFoundation::Franklin)));
}

TEST(PrototypeJackup, RayleighDampingGivesTheStatedRatiosOnTheFirstTwoModes) {
  const RigSpec r = prototypeRig(PrototypeFoundation::Elgin);
  const ModalResult m = modalAnalysis(buildFrameModel(r));
  for (int k = 0; k < 2; ++k)
    EXPECT_NEAR(r.damping.alpha / (2 * m.omega[k]) + r.damping.beta * m.omega[k] / 2, 0.035, 1e-12);
}
