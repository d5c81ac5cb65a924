// Issue 2, check 4 (thesis Figs. 2.7-2.8): driving a substructure with the complete
// model's interface accelerations reproduces the complete model's internal responses,
// in the time domain (both the direct eq. 2.15 and the quasi-static decomposition) and
// in the frequency domain, for prototype substructures S1 (nodes 6-11) and S2 (nodes
// 1-6, with the spudcan springs) and for the 1:210 rig's lower leg.
#include <gtest/gtest.h>

#include <numbers>

#include "core/analysis/frequency_response.h"
#include "core/analysis/newmark.h"
#include "core/analysis/substructure.h"
#include "core/dsp/random_signal.h"
#include "core/model/builtin_rigs.h"
#include "support/expect_close.h"

using namespace spud;

namespace {

struct Case {
  RigSpec rig;
  int leg;
  double bottom, top;
  std::vector<double> outputHeights;  // internal nodes where responses are compared
  double dt;
  Location internalLoad;  // a second force inside the substructure (leg < 0: none)
};

std::vector<OutputSpec> outputsOf(const Case& c) {
  std::vector<OutputSpec> o;
  for (double h : c.outputHeights) {
    o.push_back(outputForQuantity("acceleration_x", Location::onLeg(c.leg, h), "test"));
    o.push_back(outputForQuantity("angular_velocity", Location::onLeg(c.leg, h), "test"));
    o.push_back(outputForQuantity("displacement_x", Location::onLeg(c.leg, h), "test"));
  }
  return o;
}

double rmsRelDiff(const Eigen::RowVectorXd& a, const Eigen::RowVectorXd& b) { return (a - b).norm() / b.norm(); }

void checkTimeDomain(const Case& c) {
  std::vector<Location> stations;
  for (double h : c.outputHeights) stations.push_back(Location::onLeg(c.leg, h));
  stations.push_back(Location::onLeg(c.leg, c.top));
  if (!c.internalLoad.isHull()) stations.push_back(c.internalLoad);
  const FrameModel model = buildFrameModel(c.rig, stations);
  const StructuralMatrices s = structuralMatrices(model);
  const Eigen::Index steps = 4096;
  const double fs = 1.0 / c.dt;
  Eigen::MatrixXd P = forcePattern(model, Location::hull()) * dsp::bandLimitedNoise(steps, fs, 0.0, fs / 4, 1).transpose();
  if (!c.internalLoad.isHull())
    P += forcePattern(model, c.internalLoad) * dsp::bandLimitedNoise(steps, fs, 0.0, fs / 4, 2).transpose();
  const TimeResponse full = newmark(s, P, {c.dt});

  const Substructure sub = Substructure::onLeg(model, s, c.leg, c.bottom, c.top);
  Eigen::MatrixXd aj(sub.nj(), steps), Pr(sub.nr(), steps);
  for (Eigen::Index i = 0; i < sub.nj(); ++i) aj.row(i) = full.a.row(sub.interfaceDofs()[i]);
  for (Eigen::Index i = 0; i < sub.nr(); ++i) Pr.row(i) = P.row(sub.internalDofs()[i]);
  const std::vector<OutputSpec> outs = outputsOf(c);
  const Eigen::MatrixXd yFull = evaluateOutputs(model, outs, full);
  for (SubstructureMethod m : {SubstructureMethod::Direct, SubstructureMethod::QuasiStatic}) {
    const SubstructureRun run = runSubstructure(sub, aj, c.dt, m, &Pr);
    const Eigen::MatrixXd ySub = evaluateOutputs(model, sub, outs, run);
    for (Eigen::Index i = 0; i < ySub.rows(); ++i)
      if (yFull.row(i).norm() == 0.0)  // a restrained component (pivot translation)
        EXPECT_EQ(ySub.row(i).norm(), 0.0);
      else
        EXPECT_LT(rmsRelDiff(ySub.row(i), yFull.row(i)), 1e-3)
          << outs[i].label << " at h=" << outs[i].at.height << (m == SubstructureMethod::Direct ? " direct" : " quasi-static");
  }
}

void checkFrequencyDomain(const Case& c, double fMax) {
  std::vector<Location> stations;
  for (double h : c.outputHeights) stations.push_back(Location::onLeg(c.leg, h));
  stations.push_back(Location::onLeg(c.leg, c.top));
  const FrameModel model = buildFrameModel(c.rig, stations);
  const StructuralMatrices s = structuralMatrices(model);
  const Substructure sub = Substructure::onLeg(model, s, c.leg, c.bottom, c.top);
  const std::vector<OutputSpec> outs = outputsOf(c);
  const Eigen::VectorXd b = forcePattern(model, Location::hull());
  // Interface accelerations as outputs of the complete model.
  Eigen::MatrixXd Sj = Eigen::MatrixXd::Zero(sub.nj(), model.dofCount());
  for (Eigen::Index i = 0; i < sub.nj(); ++i) Sj(i, sub.interfaceDofs()[i]) = 1.0;
  const Eigen::MatrixXcd Sp = Eigen::MatrixXcd::Identity(1, 1);  // unit force PSD
  for (int k = 1; k <= 200; ++k) {
    const double w = 2 * std::numbers::pi * fMax * k / 200.0;
    const Eigen::MatrixXcd Hr = outputTransfer(model, s, outs, b, w);
    const Eigen::MatrixXcd Hj = -(w * w) * (Sj.cast<std::complex<double>>() * receptanceTimes(s, w, b));
    const Eigen::MatrixXcd Saj = propagatePsd(Hj, Sp);
    const Eigen::MatrixXcd predicted = propagatePsd(substructureTransfer(model, sub, outs, w), Saj);
    const Eigen::MatrixXcd reference = propagatePsd(Hr, Sp);
    for (Eigen::Index i = 0; i < reference.rows(); ++i)
      if (reference(i, i) == 0.0)
        EXPECT_EQ(std::abs(predicted(i, i)), 0.0);
      else
        EXPECT_LT(std::abs(predicted(i, i) - reference(i, i)), 1e-3 * std::abs(reference(i, i)))
          << outs[i].label << " at " << w << " rad/s";
  }
}

Case prototypeS1() {
  return {prototypeRig(PrototypeFoundation::Franklin), 0, 60.0, 120.0, {72.0, 84.0, 96.0, 108.0}, 0.05, Location::onLeg(0, 96.0)};
}
Case prototypeS2() {
  return {prototypeRig(PrototypeFoundation::Franklin), 0, 0.0, 60.0, {0.0, 12.0, 24.0, 36.0, 48.0}, 0.05, Location::onLeg(0, 24.0)};
}
Case labLowerLeg() {
  return {labRig1to210(), 0, 0.0, 0.428, {0.0, 0.143, 0.286}, 0.0005, Location::hull()};
}

}  // namespace

TEST(Substructure, PrototypeS1TimeDomainMatchesCompleteModel) { checkTimeDomain(prototypeS1()); }
TEST(Substructure, PrototypeS2TimeDomainMatchesCompleteModel) { checkTimeDomain(prototypeS2()); }
TEST(Substructure, LabLowerLegTimeDomainMatchesCompleteModel) { checkTimeDomain(labLowerLeg()); }
TEST(Substructure, PrototypeS1FrequencyDomainMatchesCompleteModel) { checkFrequencyDomain(prototypeS1(), 5.0); }
TEST(Substructure, PrototypeS2FrequencyDomainMatchesCompleteModel) { checkFrequencyDomain(prototypeS2(), 5.0); }
TEST(Substructure, LabLowerLegFrequencyDomainMatchesCompleteModel) { checkFrequencyDomain(labLowerLeg(), 1000.0); }

TEST(Substructure, InterfaceOfThePrototypeTopHalfIncludesTheHullConnection) {
  const FrameModel model = buildFrameModel(prototypeRig(PrototypeFoundation::Franklin));
  const Substructure s1 = Substructure::onLeg(model, structuralMatrices(model), 0, 60.0, 120.0);
  EXPECT_EQ(s1.nj(), 6);      // node 6 and node 11 (shared with the hull beam)
  EXPECT_EQ(s1.nr(), 4 * 3);  // nodes 7-10
  const Substructure s2 = Substructure::onLeg(model, structuralMatrices(model), 0, 0.0, 60.0);
  EXPECT_EQ(s2.nj(), 3);              // node 6
  EXPECT_EQ(s2.nr(), 3 + 4 * 3);      // spudcan node on its springs + nodes 2-5
}

#include "core/analysis/modal_substructure.h"

TEST(Substructure, ModalFastPathEqualsDenseNewmarkForRayleighDamping) {
  const RigSpec rig = labRig1to210();
  const std::vector<Location> st = {Location::onLeg(0, 0.143), Location::onLeg(0, 0.286), Location::onLeg(0, 0.428)};
  const FrameModel model = buildFrameModel(rig, st);
  const StructuralMatrices s = structuralMatrices(model);
  const Substructure sub = Substructure::onLeg(model, s, 0, 0.0, 0.428);
  const std::vector<OutputSpec> outs = {outputForQuantity("acceleration_x", st[0], "CH6"),
                                        outputForQuantity("acceleration_x", st[1], "CH5"),
                                        outputForQuantity("angular_velocity", st[2], "CH4"),
                                        outputForQuantity("angular_velocity", Location::onLeg(0, 0.0), "pivot")};
  Eigen::MatrixXd aj(sub.nj(), 4096);
  for (Eigen::Index i = 0; i < aj.rows(); ++i) aj.row(i) = dsp::bandLimitedNoise(4096, 2000.0, 0.0, 1000.0, 20 + i).transpose();
  const Eigen::MatrixXd dense = evaluateOutputs(model, sub, outs, runSubstructure(sub, aj, 0.0005));
  const ModalSubstructure fast(model, sub, outs, rig.damping.alpha, rig.damping.beta);
  const Eigen::MatrixXd modal = fast.run(aj, 0.0005);
  for (Eigen::Index i = 0; i < dense.rows(); ++i) EXPECT_LT(rmsRelDiff(modal.row(i), dense.row(i)), 1e-8) << outs[i].label;
}
