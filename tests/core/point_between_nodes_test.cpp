// A sensor between two mesh nodes reads the beam element's own interpolation
// (FrameModel::selector): checked against the analytic cantilever under a tip load, whose
// deflection is the element's cubic exactly, and against a model that has a node there.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "core/analysis/frequency_response.h"
#include "core/model/frame_model.h"
#include "core/util/error.h"
#include "rig_fixtures.h"

using namespace spud;

namespace {

// The single beam clamped at its base, no P-delta: under a horizontal tip force P it is the
// textbook cantilever, u(x) = P x^2 (3L - x) / (6 EI), slope P x (2L - x) / (2 EI); P = 1 N.
RigSpec cantilever() {
  RigSpec r = test::singleBeam(0.0, 0.0, SupportSpec{std::nullopt, std::nullopt, std::nullopt, "clamped"});
  r.geometricStiffness = false;
  return r;
}

Eigen::VectorXd tipLoaded(const FrameModel& m) { return m.K().llt().solve(forcePattern(m, Location::hull())); }

}  // namespace

TEST(PointBetweenNodes, ReadsTheCantileversAnalyticDeflectionAndSlope) {
  const RigSpec r = cantilever();
  const FrameModel m = buildFrameModel(r);
  const Eigen::VectorXd q = tipLoaded(m);
  const double EI = r.legs[0].E * r.legs[0].I, L = r.legs[0].length;
  for (const double x : {0.0013, 0.2913, 0.3001, 0.5555}) {
    const Location at = Location::onLeg(0, x);
    ASSERT_THROW(m.nodeAt(at), InputError) << x << " m is meant to lie between nodes";
    const double u = x * x * (3 * L - x) / (6 * EI), slope = x * (2 * L - x) / (2 * EI);
    EXPECT_NEAR(m.selector(at, Component::U).dot(q), u, 1e-9 * std::abs(u) + 1e-18) << x;
    // theta is counter-clockwise: a leg leaning towards +x turns clockwise.
    EXPECT_NEAR(m.selector(at, Component::Theta).dot(q), -slope, 1e-9 * std::abs(slope) + 1e-18) << x;
  }
}

TEST(PointBetweenNodes, AgreesWithANodePlacedThereAndWithTheNodesAtItsEnds) {
  const RigSpec r = cantilever();
  const FrameModel coarse = buildFrameModel(r);
  const Location at = Location::onLeg(0, 0.2913);
  const FrameModel withNode = buildFrameModel(r, {at});
  const Eigen::VectorXd qc = tipLoaded(coarse), qn = tipLoaded(withNode);
  for (const Component c : {Component::U, Component::V, Component::Theta}) {
    const double node = withNode.selector(at, c).dot(qn);
    EXPECT_NEAR(coarse.selector(at, c).dot(qc), node, 1e-9 * std::abs(node) + 1e-18);
  }
  // At an element's end the interpolation is the node itself, to the last bit.
  const FrameElement& e = coarse.elements().front();
  const Location end = Location::onLeg(0, coarse.nodes()[e.node2].height);
  EXPECT_EQ(coarse.selector(end, Component::U), coarse.selector(e.node2, Component::U));
}

TEST(PointBetweenNodes, MovesSmoothlyAcrossANode) {
  // The reading is smooth in the sensor's height: a hair either side of a node it changes
  // by the slope times the hair, where a node of its own would have made a hair-long element.
  const FrameModel m = buildFrameModel(cantilever());
  const Eigen::VectorXd q = tipLoaded(m);
  const double h = m.nodes()[m.elements()[5].node2].height;
  const double u = m.selector(Location::onLeg(0, h), Component::U).dot(q);
  const double dudh = -m.selector(Location::onLeg(0, h), Component::Theta).dot(q);
  for (const double d : {-1e-7, 1e-7}) {
    const double moved = m.selector(Location::onLeg(0, h + d), Component::U).dot(q);
    EXPECT_NEAR((moved - u) / d, dudh, 1e-4 * std::abs(dudh)) << d;
  }
  EXPECT_THROW(m.selector(Location::onLeg(0, 0.7), Component::U), InputError);
}
