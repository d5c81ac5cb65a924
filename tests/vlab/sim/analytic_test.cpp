// The truth model against analytic beam references (uniform Euler-Bernoulli tube of the
// lab legs, EI = 361.96 N m^2, m = 0.26368 kg/m): cantilever, fixed-pinned and
// fixed-fixed frequencies, 12EI/L^3 sway with and without joint springs, and the sway
// frequency with the hull mass; plus the default rig's documented numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>

#include "support/expect_close.h"
#include "tools/virtual_lab/modal_integrator.h"
#include "tools/virtual_lab/truth_model.h"
#include "vlab_fixtures.h"

using spud::vlab::test::noPdelta;

namespace spud::vlab {
namespace {

using spud::test::relClose;
constexpr double kE = 68.67e9, kI = 5.271e-9, kA = 9.766e-5, kRho = 2700.0, kL = 0.571;
const double kEI = kE * kI, kM = kRho * kA;

double beamHz(double betaL, double L) { return betaL * betaL / (2 * std::numbers::pi * L * L) * std::sqrt(kEI / kM); }

TEST(VlabAnalytic, CantileverLegWithMasslessTop) {
  VlabCase c = noPdelta();
  RigSpec& r = c.session.rig;
  r.legs.resize(1);
  r.legs[0].support.kr.reset();  // clamped
  r.hull.mass = 1e-6;
  r.hull.rotaryInertia = 1e-9;
  r.lumpedMasses.clear();
  c.session.channels = {c.session.channels[0], c.session.channels[4]};
  const TruthModel t = buildTruthModel(c);
  EXPECT_TRUE(relClose(t.frequencyHz()[0], beamHz(1.875104, kL), 0.005));
  EXPECT_TRUE(relClose(t.frequencyHz()[1], beamHz(4.694091, kL), 0.005));
}

TEST(VlabAnalytic, SubstructureFixedPinnedAndFixedFixed) {
  VlabCase c = noPdelta();
  const double h = 0.46;
  RigSpec r = truthRig(c);
  r.lumpedMasses.clear();
  r.legs[0].support.kr = 0.0;  // pinned pivot, clamped at the interface
  EXPECT_TRUE(relClose(substructureFrequencies(r, 0, h)[0], beamHz(3.926602, h), 0.005));
  r.legs[0].support.kr.reset();  // fixed-fixed
  EXPECT_TRUE(relClose(substructureFrequencies(r, 0, h)[0], beamHz(4.730041, h), 0.005));
  EXPECT_TRUE(relClose(substructureFrequencies(r, 0, h)[1], beamHz(7.853205, h), 0.005));
}

TEST(VlabAnalytic, StaticSwayIs12EIOverL3PerLeg) {
  const VlabCase c = noPdelta();
  const double k = 12 * kEI / std::pow(kL, 3) * 3;  // three physical legs
  EXPECT_TRUE(relClose(1.0 / staticSwayCompliance(truthRig(c)), k, 0.005));
}

TEST(VlabAnalytic, StaticSwayWithJointSpringsAtBothEnds) {
  for (double kj : {3e3, 1e4, 1e5}) {
    VlabCase c = noPdelta();
    c.effects.legSupportJoint = JointEffect{kj, {}};
    c.effects.legHullJoint = JointEffect{kj, {}};
    const double k = 12 * kEI / std::pow(kL, 3) * 3 / (1 + 6 * kEI / (kj * kL));
    EXPECT_TRUE(relClose(1.0 / staticSwayCompliance(truthRig(c)), k, 0.005)) << "kj " << kj;
  }
  // ~1e4 N m/rad at both ends gives the ~70% of theory the built legs showed.
  const double ratio = 1.0 / (1 + 6 * kEI / (1e4 * kL));
  EXPECT_NEAR(ratio, 0.72, 0.01);
}

TEST(VlabAnalytic, SwayFrequencyWithHullMass) {
  VlabCase c = noPdelta();
  RigSpec& r = c.session.rig;
  for (LegSpec& l : r.legs) l.support.kr.reset();
  const TruthModel t = buildTruthModel(c);
  const double k = 12 * kEI / std::pow(kL, 3) * 3;
  // Rayleigh: hull + 13/35 of the legs + the triax at its sway-shape ordinate squared.
  const double xi = 0.46 / kL, shape = 3 * xi * xi - 2 * xi * xi * xi;
  const double m = r.hull.mass + 13.0 / 35.0 * 3 * kM * kL + 0.040 * shape * shape;
  EXPECT_TRUE(relClose(t.frequencyHz()[0], std::sqrt(k / m) / (2 * std::numbers::pi), 0.005));
}

TEST(VlabAnalytic, DefaultRigDocumentedNumbers) {
  const VlabCase c = defaultCase();
  const TruthModel t = buildTruthModel(c);
  EXPECT_NEAR(t.frequencyHz()[0], 8.78, 0.01);  // hull mass 8.471 kg chosen for this
  const Eigen::VectorXd sub = substructureFrequencies(c.session.rig, 0, 0.46);
  EXPECT_GT(sub[0], 200.0);
  EXPECT_LT(sub[0], 500.0);
  std::cout << "default rig: sway " << t.frequencyHz()[0] << " Hz, complete modes " << t.frequencyHz().head(5).transpose()
            << " Hz; substructure (0-0.46 m) " << sub.transpose() << " Hz\n";
}

// The modal integrator on one mode, q'' + c q' + w^2 q = f(t), against the closed form
// for a triangular pulse (0 -> 1 N over 10 steps, back to 0 over 10 more): the pulse is
// piecewise linear on the step grid, which the first-order-hold discretisation
// represents exactly, so displacement, velocity and acceleration must agree to rounding,
// during the pulse and in the free decay after it. Two modes: one in the band (300 Hz,
// zeta 0.2%; measured 3e-13 of the peak after 450 periods (1.2e-8 before the balanced
// discretisation); a step-size error would be of order (w h)^2 / 12 = 1e-3) and one of
// the stiff, overdamped modes that a fine mesh with Rayleigh damping has (w = 1.55e8
// rad/s, c = alpha + beta w^2 = 4.8e10 /s, at the impact records' step; measured 8e-9;
// before, its Phi came out ~1e16 and the records NaN).
TEST(VlabAnalytic, ModalIntegratorIsExactForAPiecewiseLinearForce) {
  using cd = std::complex<double>;
  struct Mode {
    double w, c, h, tol;
  };
  const double w300 = 2 * std::numbers::pi * 300.0;
  for (const Mode& md : {Mode{w300, 2 * 0.002 * w300, 1.0 / 16000.0, 1e-11},
                         Mode{1.5543e8, 4.8318e10, 1.0 / 8000.0, 1e-7}}) {
    const double w = md.w, c = md.c, h = md.h, t1 = 10 * h;
    TruthModel t;
    t.omega = Eigen::VectorXd::Constant(1, w);
    t.modalC = Eigen::VectorXd::Constant(1, c);
    t.phi = Eigen::MatrixXd::Identity(1, 1);
    const ModalIntegrator integ(t, h, Eigen::VectorXd::Ones(1));
    // Response from rest to the ramp f = tau (tau >= 0): t/w^2 - c/w^4 + C1 e^(l1 t) +
    // C2 e^(l2 t), the roots l1, l2 of l^2 + c l + w^2 (complex or real), x(0) = x'(0) = 0.
    const cd disc = std::sqrt(cd(c * c / 4 - w * w)), l2 = -c / 2 - disc, l1 = w * w / l2;
    const cd C1 = (-1 / (w * w) - l2 * c / (w * w * w * w)) / (l1 - l2), C2 = c / (w * w * w * w) - C1;
    auto ramp = [&](double tau, int d) {
      if (tau < 0) return 0.0;
      const cd e1 = std::exp(l1 * tau), e2 = std::exp(l2 * tau);
      const double x = tau / (w * w) - c / (w * w * w * w) + (C1 * e1 + C2 * e2).real();
      const double v = 1 / (w * w) + (l1 * C1 * e1 + l2 * C2 * e2).real();
      const double a = (l1 * l1 * C1 * e1 + l2 * l2 * C2 * e2).real();
      return d == 0 ? x : d == 1 ? v : a;
    };
    auto exact = [&](double tau, int d) { return (ramp(tau, d) - 2 * ramp(tau - t1, d) + ramp(tau - 2 * t1, d)) / t1; };
    auto pulse = [&](double tau) { return std::max(0.0, 1.0 - std::abs(tau - t1) / t1); };
    const int n = 4000;
    Eigen::VectorXd f(n);
    for (int i = 0; i < n; ++i) f[i] = pulse(i * h);
    const Eigen::RowVectorXd one = Eigen::RowVectorXd::Ones(1);
    const Eigen::MatrixXd y =
        integ.run(f, {{one, Derivative::Displacement}, {one, Derivative::Velocity}, {one, Derivative::Acceleration}});
    for (int d = 0; d < 3; ++d) {
      double worst = 0.0, peak = 0.0;
      for (int i = 0; i < n; ++i) {
        worst = std::max(worst, std::abs(y(d, i) - exact(i * h, d)));
        peak = std::max(peak, std::abs(exact(i * h, d)));
      }
      // The acceleration, f - c q' - w^2 q, is measured against the force (unit modal
      // mass): the stiff mode's is ~1e-14 N of a 1 N pulse, all cancellation.
      if (d == 2) peak = std::max(peak, f.cwiseAbs().maxCoeff());
      EXPECT_LT(worst, md.tol * peak) << "w " << w << " derivative " << d;
      std::cout << "single mode w = " << w << " rad/s, c = " << c << " /s: derivative " << d << " error " << worst / peak
                << " of the peak\n";
    }
  }
}

}  // namespace
}  // namespace spud::vlab
