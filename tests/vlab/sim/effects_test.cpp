// Each unmodelled effect changes the data the way physics says.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "core/analysis/frequency_response.h"

#include "calibration/static/legs_csv.h"
#include "calibration/static/csv_table.h"
#include "support/expect_close.h"
#include "tools/virtual_lab/measurement_chain.h"
#include "tools/virtual_lab/modal_integrator.h"
#include "tools/virtual_lab/static_tables.h"
#include "tools/virtual_lab/virtual_lab.h"
#include "vlab_fixtures.h"

using spud::vlab::test::noPdelta;

namespace spud::vlab {
namespace {

using spud::test::relClose;
const double kEI = 68.67e9 * 5.271e-9, kL = 0.571;

TEST(VlabEffects, JointComplianceLowersLegsTableStiffnessByTheFormula) {
  VlabCase c = noPdelta();
  const double kj = 1e4;
  c.effects.legSupportJoint = JointEffect{kj, {}};
  c.effects.legHullJoint = JointEffect{kj, {}};
  const VirtualLab lab(c);
  Rng rng(5);
  const std::string csv = legsCsv(c.statics, lab.legsCompliance(), rng);
  const auto path = test::tempDir("legs") / "legs.csv";
  std::ofstream(path) << csv;
  double sxy = 0, sxx = 0;
  for (const cal::LegStep& s : cal::readLegsCsv(path)) {
    sxy += s.mass * 9.81 * s.displacement();
    sxx += s.displacement() * s.displacement();
  }
  const double perLeg = 12 * kEI / std::pow(kL, 3) / (1 + 6 * kEI / (kj * kL));
  EXPECT_TRUE(relClose(sxy / sxx, 3 * perLeg, 0.01));
}

TEST(VlabEffects, SensorMassLowersSubstructureFrequencies) {
  VlabCase c = defaultCase();
  c.effects.sensorMass = parseCase({{"effects", {{"sensor_mass", true}}}}, "test").effects.sensorMass;
  const Eigen::VectorXd nominal = substructureFrequencies(truthRig(defaultCase()), 0, 0.46);
  const Eigen::VectorXd truth = substructureFrequencies(truthRig(c), 0, 0.46);
  for (int k = 0; k < 2; ++k) EXPECT_LT(truth[k], nominal[k] * 0.995) << "mode " << k + 1;
  EXPECT_LE(truth[2], nominal[2]);
  std::cout << "substructure with sensor masses " << truth.transpose() << " Hz, without " << nominal.transpose() << " Hz\n";
  EXPECT_GT(truth[0], 200.0);
}

TEST(VlabEffects, HeavierHullLowersTheSwayFrequency) {
  VlabCase c = defaultCase();
  const double f0 = buildTruthModel(c).frequencyHz()[0];
  c.effects.hullMass = HullMassEffect{1.05};
  const double f1 = buildTruthModel(c).frequencyHz()[0];
  EXPECT_LT(f1 / f0, 1.0 / std::sqrt(1.05) + 0.004);  // P-delta softens a heavier hull further
  EXPECT_GT(f1 / f0, 0.97);
}

TEST(VlabEffects, SupportTranslationAddsASeriesSpring) {
  VlabCase c = noPdelta();
  c.effects.supportTranslation = SupportTranslationEffect{2e5, {}};
  const double k = 1.0 / (1.0 / (3 * 12 * kEI / std::pow(kL, 3)) + 1.0 / (3 * 2e5));
  EXPECT_TRUE(relClose(1.0 / staticSwayCompliance(truthRig(c)), k, 0.005));
}

TEST(VlabEffects, ModalDampingSetsTheRatiosPerMode) {
  VlabCase c = defaultCase();
  c.effects.modalDamping = ModalDampingEffect{{{1, 0.012}, {2, 0.004}}, 0.006};
  const TruthModel t = buildTruthModel(c);
  EXPECT_NEAR(t.dampingRatio()[0], 0.012, 1e-12);
  EXPECT_NEAR(t.dampingRatio()[1], 0.004, 1e-12);
  EXPECT_NEAR(t.dampingRatio()[5], 0.006, 1e-12);
}

TEST(VlabEffects, SensorPositionMovesTheSensorNotTheManifest) {
  VlabCase c = defaultCase();
  c.effects.sensorPosition = SensorPositionEffect{"CH5", 0.012};
  const VirtualLab lab(c), clean(defaultCase());
  EXPECT_NEAR(lab.truth().channelAt[4].height, 0.286 + 0.012, 1e-12);
  EXPECT_NEAR(sessionManifest(c)["channels"][4]["at"]["height"].get<double>(), 0.286, 1e-12);
  auto hammer = [](double s) { const double u = (s - 0.05) / 0.002; return (u >= 0 && u <= 1) ? 40 * std::sin(std::numbers::pi * u) : 0.0; };
  const Eigen::MatrixXd a = lab.simulate(hammer, 1000.0, 1000, {4}), b = clean.simulate(hammer, 1000.0, 1000, {4});
  EXPECT_GT(std::abs(a.norm() / b.norm() - 1.0), 0.01);
}

TEST(VlabEffects, FirstOrderSensorFiltersHaveTheAnalyticGainAndPhase) {
  const double h = 1.0 / 16000, f = 300.0, fc = 800.0;
  const int n = 64000;
  Eigen::VectorXd x(n), y;
  for (int i = 0; i < n; ++i) x[i] = std::sin(2 * std::numbers::pi * f * i * h);
  for (bool hp : {false, true}) {
    y = x;
    firstOrderFilter(y, h, fc, hp);
    // Amplitude and phase over the last half (transient gone).
    std::complex<double> X = 0, Y = 0;
    for (int i = n / 2; i < n; ++i) {
      const std::complex<double> e = std::exp(std::complex<double>(0, -2 * std::numbers::pi * f * i * h));
      X += x[i] * e;
      Y += y[i] * e;
    }
    const std::complex<double> H = Y / X, s(0, f / fc);
    const std::complex<double> ref = hp ? s / (1.0 + s) : 1.0 / (1.0 + s);
    EXPECT_NEAR(std::abs(H), std::abs(ref), 0.01 * std::abs(ref)) << (hp ? "high-pass" : "low-pass");
    EXPECT_NEAR(std::arg(H), std::arg(ref), 0.005) << (hp ? "high-pass" : "low-pass");
  }
}

TEST(VlabEffects, CoulombFrictionIsBoundedAndStickingClampsThePivot) {
  VlabCase c = defaultCase();
  const TruthModel t = buildTruthModel(c);
  const double rate = 1000.0, h = 1.0 / 8000;
  const int n = 16000;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  for (int i = 400; i < 416; ++i) f[i] = 40 * std::sin(std::numbers::pi * (i - 400) / 16.0);
  const Eigen::VectorXd load = forcePattern(t.model, Location::hull(), Component::U);
  const int pivot = t.model.nodeAt(Location::onLeg(0, 0.0));
  const Eigen::RowVectorXd prow = t.model.selector(pivot, Component::Theta);
  const OutputRow out{t.model.selector(Location::onLeg(0, 0.286), Component::U), Derivative::Acceleration};
  const Eigen::MatrixXd linear = ModalIntegrator(t, h, load).run(f, {out});
  const Eigen::MatrixXd zero = ModalIntegrator(t, h, load, {{prow, 0.0}}).run(f, {out});
  EXPECT_LT((zero - linear).norm(), 1e-12 * linear.norm());
  Eigen::MatrixXd moments;
  const Eigen::MatrixXd some = ModalIntegrator(t, h, load, {{prow, 0.005}}).run(f, {out}, &moments);
  EXPECT_LE(moments.cwiseAbs().maxCoeff(), 0.005 * (1 + 1e-12));
  EXPECT_GT((some - linear).norm(), 0.01 * linear.norm());
  (void)rate;
}

}  // namespace
}  // namespace spud::vlab
