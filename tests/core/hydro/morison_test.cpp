// Linearised Morison loading (thesis eqs. 2.6-2.8): 5-point Gauss consistent nodal loads
// against the closed-form consistent loads of the Hermite element, the consistent damping
// matrix against the consistent-mass formula, Borgman's linearisation against Gaussian
// moments, and the resultant inertia force on the prototype against its closed form.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <iostream>
#include <numbers>

#include "core/hydro/morison.h"
#include "core/hydro/wave_kinematics.h"
#include "core/hydro/wave_loading.h"
#include "core/model/beam_element.h"
#include "core/model/builtin_rigs.h"
#include "core/util/error.h"
#include "core/util/rng.h"
#include "support/expect_close.h"

using namespace spud;
using namespace spud::hydro;

TEST(MorisonGauss, UniformLoadGivesTheClosedFormConsistentLoads) {
  const double q = 3.7e3, L = 12.0;
  const Eigen::Vector4d f = consistentLoad([&](double) { return q; }, L, 0.0, L);
  const Eigen::Vector4d ref(q * L / 2, q * L * L / 12, q * L / 2, -q * L * L / 12);
  EXPECT_LT((f - ref).norm(), 1e-13 * ref.norm());
}

TEST(MorisonGauss, LinearLoadGivesTheClosedFormConsistentLoads) {
  // q(s) = q s / L (zero at node 1): [3/20 qL, qL^2/30, 7/20 qL, -qL^2/20].
  const double q = 2.5e3, L = 12.0;
  const Eigen::Vector4d f = consistentLoad([&](double s) { return q * s / L; }, L, 0.0, L);
  const Eigen::Vector4d ref(3 * q * L / 20, q * L * L / 30, 7 * q * L / 20, -q * L * L / 20);
  EXPECT_LT((f - ref).norm(), 1e-13 * ref.norm());
}

TEST(MorisonGauss, UniformLoadOnAPartOfTheElementMatchesExactIntegrals) {
  // Load q on [0, a] (the wet part of the element piercing the water line): the exact
  // integrals of the Hermite cubics, e.g. int_0^a N1 = a - a^3/L^2 + a^4/(2L^3).
  const double q = 1.0, L = 12.0, a = 8.0, x = a / L;
  const Eigen::Vector4d f = consistentLoad([&](double) { return q; }, L, 0.0, a);
  const Eigen::Vector4d ref(L * (x - x * x * x + x * x * x * x / 2), L * L * (x * x / 2 - 2 * x * x * x / 3 + x * x * x * x / 4),
                            L * (x * x * x - x * x * x * x / 2), L * L * (x * x * x * x / 4 - x * x * x / 3));
  EXPECT_LT((f - ref).norm(), 1e-13 * ref.norm());
}

TEST(MorisonGauss, ConsistentDampingOfAUniformCoefficientIsTheConsistentMassPattern) {
  // int N^T c N over the element = c L / 420 [156 22L 54 -13L; ...], the transverse part
  // of the consistent mass (beam_element.h) for mass per length c.
  const double c = 8.0e3, L = 12.0;
  const ElementQuadrature e = elementQuadrature(L, 0.0, L);
  const Eigen::Matrix4d m = c * e.W * e.N.transpose();
  const Matrix6d ref6 = localTransverseMass(c, L);
  const int idx[4] = {1, 2, 4, 5};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(m(i, j), ref6(idx[i], idx[j]), 1e-10 * ref6.norm());
}

TEST(Borgman, LinearisationIsTheLeastSquaresFitOfAGaussianDragForce) {
  // Borgman (1967, "Spectral analysis of ocean wave forces on piling", J. Waterways Harbors
  // Div. ASCE 93(WW2)): for Gaussian u ~ N(0, s^2), |u|u ~ b u minimises E[(|u|u - b u)^2]
  // at b = E[|u|^3]/E[u^2] = 2 sqrt(2/pi) s^3 / s^2 = sqrt(8/pi) s. Since E[(|u|u)^2] =
  // E[u^4] = 3 s^4, the linear force carries E[(b u)^2] / E[(|u|u)^2] = (8/pi)/3 = 8/(3 pi)
  // of the quadratic force's mean square. Reference by quadrature of the Gaussian density.
  const double s = 1.3;
  const int n = 200000;
  const double lim = 14 * s, h = 2 * lim / n;
  double m2 = 0, m3 = 0, m4 = 0;
  for (int i = 0; i <= n; ++i) {
    const double u = -lim + i * h, wgt = (i == 0 || i == n ? 0.5 : 1.0) * h;
    const double p = std::exp(-0.5 * u * u / (s * s)) / (s * std::sqrt(2 * std::numbers::pi));
    m2 += wgt * p * u * u;
    m3 += wgt * p * std::abs(u) * u * u;
    m4 += wgt * p * u * u * u * u;
  }
  const double b = borgmanCoefficient(s);
  EXPECT_TRUE(test::relClose(b, m3 / m2, 1e-10));
  EXPECT_TRUE(test::relClose(b * b * m2 / m4, 8.0 / (3.0 * std::numbers::pi), 1e-10));
  // And on samples from spud::Rng (Monte Carlo, 1e6 draws: ~0.3% standard error).
  Rng rng(7);
  double s2 = 0, s3 = 0, s4 = 0;
  for (int i = 0; i < 1000000; ++i) {
    const double u = s * rng.normal();
    s2 += u * u, s3 += std::abs(u) * u * u, s4 += u * u * u * u;
  }
  std::cout << "[borgman] Monte Carlo E[f_lin^2]/E[f_drag^2] = " << b * b * s2 / s4 << " vs 8/(3 pi) = "
            << 8.0 / (3.0 * std::numbers::pi) << "\n";
  EXPECT_TRUE(test::relClose(s3 / s2, b, 0.01));
  EXPECT_TRUE(test::relClose(b * b * s2 / s4, 8.0 / (3.0 * std::numbers::pi), 0.015));
}

namespace {

// DOFs of a rigid horizontal translation of the whole frame (u = 1, v = theta = 0 at
// every node), by least squares on the node selectors (a consistent system).
Eigen::VectorXd rigidTranslation(const FrameModel& m) {
  const int nn = static_cast<int>(m.nodes().size());
  Eigen::MatrixXd A(3 * nn, m.dofCount());
  Eigen::VectorXd b = Eigen::VectorXd::Zero(3 * nn);
  for (int i = 0; i < nn; ++i)
    for (int c = 0; c < 3; ++c) A.row(3 * i + c) = m.selector(i, static_cast<Component>(c)), b[3 * i + c] = c == 0 ? 1.0 : 0.0;
  const Eigen::VectorXd q = A.colPivHouseholderQr().solve(b);
  EXPECT_LT((A * q - b).norm(), 1e-9);
  return q;
}

}  // namespace

TEST(MorisonPrototype, ResultantInertiaForceEqualsTheClosedForm) {
  // Inertia only (Cd = 0): the horizontal resultant of the nodal loads is
  // sum_legs m rho Cm Ae i w^2 int_0^d cosh(k y)/sinh(k d) dy e^{-i k x} = i w^2 rho Cm Ae / k sum m e^{-ikx}.
  RigSpec rig = prototypeRig(PrototypeFoundation::Franklin);
  for (LegSpec& l : rig.legs) l.hydro->Cd = 0.0;
  const FrameModel model = buildFrameModel(rig);
  const WaveLoading w(model, franklinSea());
  EXPECT_EQ(w.hydrodynamicDamping().norm(), 0.0);
  const Eigen::VectorXd r = rigidTranslation(model);
  const HydroSpec& hy = *rig.legs[0].hydro;
  for (double om : {0.3, 0.5647, 1.0, 2.5}) {
    const double k = waveNumber(om, 92.0);
    std::complex<double> ref = 0;
    for (const LegSpec& l : rig.legs) ref += double(l.multiplicity) * std::exp(std::complex<double>(0, -k * l.x));
    ref *= std::complex<double>(0, om * om * 1025.0 * hy.Cm * hy.Ae / k);
    const std::complex<double> got = r.cast<std::complex<double>>().dot(w.forceTransfer(om));
    // 5-point Gauss on cosh(k y) over 12 m: exact to ~1e-12 at the peak (k ~ 0.03), 2.5e-6
    // at 2.5 rad/s where k ~ 0.64 /m makes the integrand grow e^7.6-fold over an element.
    EXPECT_LT(std::abs(got - ref), (om < 1.5 ? 1e-9 : 1e-5) * std::abs(ref)) << om << " rad/s";
  }
  // Eight wet elements per leg: K1-K7 and the wet 8 m of K8 (84-92 m).
  int perLeg[2] = {0, 0};
  for (const WetElement& e : w.wetElements()) ++perLeg[e.leg];
  EXPECT_EQ(perLeg[0], 8);
  EXPECT_EQ(perLeg[1], 8);
  EXPECT_NEAR(w.wetElements().back().wetLength(), 8.0, 1e-9);
}

TEST(MorisonPrototype, HydrodynamicDampingResultantMatchesTheIntegralOfKd) {
  // A rigid translation at unit speed meets the drag resistance sum_legs m int K_d dy.
  const FrameModel model = buildFrameModel(prototypeRig(PrototypeFoundation::Franklin));
  const WaveLoading w(model, franklinSea());
  const Eigen::VectorXd r = rigidTranslation(model);
  const HydroSpec& hy = *model.rig().legs[0].hydro;
  // Reference: Simpson over 0..92 m on 920 intervals of K_d(y) = 1/2 rho Cd De sqrt(8/pi) sigma_U(y).
  const int n = 920;
  double integ = 0;
  for (int i = 0; i <= n; ++i) {
    const double y = 92.0 * i / n;
    integ += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * w.sigmaU(y);
  }
  integ *= 92.0 / n / 3.0 * 0.5 * 1025.0 * hy.Cd * hy.De * std::sqrt(8 / std::numbers::pi);
  const double ref = 3.0 * integ;  // windward (1) + leeward (2) legs
  const double got = r.dot(w.hydrodynamicDamping() * r);
  std::cout << "[hydro damping] rigid-translation resistance " << got << " N s/m (quadrature " << ref << ")\n";
  EXPECT_TRUE(test::relClose(got, ref, 1e-5));
  // sigma_U at the surface of the Franklin sea is about Hs/4 * wp (narrow-band estimate).
  const double sigmaSurface = w.sigmaU(92.0);
  EXPECT_GT(sigmaSurface, 0.8 * 7.59 / 4 * 2 * std::numbers::pi / 11.13);
  EXPECT_LT(sigmaSurface, 1.6 * 7.59 / 4 * 2 * std::numbers::pi / 11.13);
}

TEST(MorisonPrototype, RigWithoutWaterIsRefusedNamingTheField) {
  RigSpec rig = prototypeRig(PrototypeFoundation::Franklin);
  rig.water.reset();
  const FrameModel model = buildFrameModel(rig);
  try {
    WaveLoading w(model, franklinSea());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "rig.water");
  }
}
