// Issue 2, check 6: Newmark average acceleration is second-order accurate (halving dt
// divides the error by ~4) and conserves the energy of undamped free vibration; a scheme
// that would diverge is refused (issue 10).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iostream>

#include "core/analysis/modal.h"
#include "core/analysis/newmark.h"
#include "core/model/builtin_rigs.h"
#include "core/util/error.h"
#include "core/util/rng.h"
#include "support/expect_close.h"

using namespace spud;

namespace {

struct Undamped {
  FrameModel model;
  StructuralMatrices s;
  ModalResult modes;
};

Undamped undampedLabRig() {
  RigSpec r = labRig1to210();
  r.maxElementLength = 0.1;
  r.damping = {};
  FrameModel m = buildFrameModel(r);
  StructuralMatrices s = structuralMatrices(m);
  ModalResult md = modalAnalysis(m);
  return {std::move(m), std::move(s), std::move(md)};
}

// Error at t = T of a free vibration in mode 1 against the exact phi cos(omega t).
double freeVibrationError(const Undamped& u, double dt, double T) {
  const Eigen::Index steps = static_cast<Eigen::Index>(std::llround(T / dt)) + 1;
  const Eigen::VectorXd phi = u.modes.phi.col(0);
  NewmarkState init{phi, Eigen::VectorXd::Zero(phi.size())};
  const TimeResponse r = newmark(u.s, Eigen::MatrixXd::Zero(phi.size(), steps), {dt}, &init);
  const Eigen::VectorXd exact = phi * std::cos(u.modes.omega[0] * T);
  return (r.u.col(steps - 1) - exact).norm() / phi.norm();
}

}  // namespace

TEST(Newmark, HalvingTheStepQuartersTheError) {
  const Undamped u = undampedLabRig();
  const double period = 2 * M_PI / u.modes.omega[0];
  // End between zero crossings of sin(omega T): at whole periods the phase error
  // enters only to second order and the ratio would read 16.
  const double dt = period / 40, T = 2.25 * period;
  const double e1 = freeVibrationError(u, dt, T), e2 = freeVibrationError(u, dt / 2, T), e3 = freeVibrationError(u, dt / 4, T);
  std::cout << "[Newmark convergence] errors " << e1 << ", " << e2 << ", " << e3 << "; ratios " << e1 / e2 << ", " << e2 / e3 << "\n";
  EXPECT_NEAR(e1 / e2, 4.0, 0.3);
  EXPECT_NEAR(e2 / e3, 4.0, 0.2);
}

TEST(Newmark, ConservesEnergyOfUndampedFreeVibration) {
  const Undamped u = undampedLabRig();
  const Eigen::Index n = u.model.dofCount(), steps = 10001;
  Rng rng(3);
  // A mix of the first five modes, so several frequencies take part.
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < 5; ++k) u0 += rng.normal() * u.modes.phi.col(k);
  NewmarkState init{u0, Eigen::VectorXd::Zero(n)};
  const TimeResponse r = newmark(u.s, Eigen::MatrixXd::Zero(n, steps), {1e-4}, &init);
  const Eigen::VectorXd e = mechanicalEnergy(u.s, r);
  const double drift = (e.array() - e[0]).abs().maxCoeff() / e[0];
  std::cout << "[Newmark energy] max relative drift over 1e4 steps: " << drift << "\n";
  EXPECT_LT(drift, 1e-6);
}

TEST(Newmark, DampedResponseDecaysAtTheModalRate) {
  // Independent check of the damping matrix: a free vibration in mode 1 decays like
  // exp(-zeta omega t), with zeta from eq. 2.5a.
  RigSpec r = labRig1to210();
  r.maxElementLength = 0.1;
  const FrameModel m = buildFrameModel(r);
  const StructuralMatrices s = structuralMatrices(m);
  const ModalResult md = modalAnalysis(m);
  const double w = md.omega[0], zeta = r.damping.alpha / (2 * w) + r.damping.beta * w / 2;
  const double dt = 2 * M_PI / w / 200;
  const Eigen::Index steps = 4001;
  NewmarkState init{md.phi.col(0), Eigen::VectorXd::Zero(m.dofCount())};
  const TimeResponse tr = newmark(s, Eigen::MatrixXd::Zero(m.dofCount(), steps), {dt}, &init);
  const Eigen::VectorXd e = mechanicalEnergy(s, tr);
  const double T = dt * (steps - 1);
  // Energy decays like exp(-2 zeta omega t); compare over many cycles.
  EXPECT_TRUE(test::relClose(std::log(e[0] / e[steps - 1]) / T, 2 * zeta * w, 0.01));
}

namespace {

// Spectral radius of the undamped SDOF Newmark recurrence (u, dt v) -> (u', dt v') at
// Omega = omega dt, written out from the scheme's three equations (an independent check
// of the stability limit that newmark() enforces).
double amplificationRadius(double omegaDt, double gamma, double beta) {
  const double W2 = omegaDt * omegaDt, D = 1.0 + beta * W2;
  Eigen::Matrix2d A;
  // u' = ((1 - (1/2 - beta) W2) u + w) / D;  w' = w - W2 ((1 - gamma) u + gamma u')
  A(0, 0) = (1.0 - (0.5 - beta) * W2) / D;
  A(0, 1) = 1.0 / D;
  A(1, 0) = -W2 * (1.0 - gamma) - W2 * gamma * A(0, 0);
  A(1, 1) = 1.0 - W2 * gamma * A(0, 1);
  return A.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace

// Issue 10: a scheme that would diverge is refused before it runs, with the step, the limit
// and the frequency that sets it; just inside the limit it runs and stays bounded.
TEST(Newmark, AConditionallyStableSchemeAboveItsStepLimitIsRefused) {
  const Undamped u = undampedLabRig();
  const double gamma = 0.5, beta = 1.0 / 6.0;  // linear acceleration: omega dt <= sqrt(12)
  const double omegaMax = u.modes.omega.maxCoeff(), dtCritical = std::sqrt(12.0) / omegaMax;
  // The limit itself, from the recurrence: just above it a mode grows, just below it none does.
  EXPECT_GT(amplificationRadius(1.02 * std::sqrt(12.0), gamma, beta), 1.0 + 1e-3);
  EXPECT_LE(amplificationRadius(0.98 * std::sqrt(12.0), gamma, beta), 1.0 + 1e-12);
  const Eigen::Index n = u.model.dofCount();
  NewmarkState init{u.modes.phi.rowwise().sum(), Eigen::VectorXd::Zero(n)};  // every mode excited
  try {
    newmark(u.s, Eigen::MatrixXd::Zero(n, 2000), {1.02 * dtCritical, gamma, beta}, &init);
    FAIL() << "a step above the stability limit must be refused";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("would diverge"), std::string::npos) << m;
    EXPECT_NE(m.find("highest natural frequency"), std::string::npos) << m;
  }
  const TimeResponse r = newmark(u.s, Eigen::MatrixXd::Zero(n, 2000), {0.98 * dtCritical, gamma, beta}, &init);
  const Eigen::VectorXd e = mechanicalEnergy(u.s, r);
  EXPECT_LT(e.maxCoeff(), 1.01 * e[0]) << "bounded just inside the limit";
  EXPECT_THROW(newmark(u.s, Eigen::MatrixXd::Zero(n, 10), {1e-4, 0.4, 0.25}, &init), Error);  // gamma < 1/2
}
