// Issue 2, check 1: single-beam frequencies against the Euler-Bernoulli characteristic
// equations, solved numerically here (independent of the finite-element code).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <vector>

#include "core/analysis/modal.h"
#include "core/model/frame_model.h"
#include "rig_fixtures.h"
#include "support/expect_close.h"

using namespace spud;

namespace {

// Mode shape w(x) = A cos bx + B sin bx + C cosh bx + D sinh bx; each boundary condition
// is a row of coefficients of (A, B, C, D) for given b = beta.
using BcRow = std::function<Eigen::RowVector4d(double b, double L)>;

Eigen::RowVector4d w0(double b, double x) { return {std::cos(b * x), std::sin(b * x), std::cosh(b * x), std::sinh(b * x)}; }
Eigen::RowVector4d w1(double b, double x) { return b * Eigen::RowVector4d(-std::sin(b * x), std::cos(b * x), std::sinh(b * x), std::cosh(b * x)); }
Eigen::RowVector4d w2(double b, double x) { return b * b * Eigen::RowVector4d(-std::cos(b * x), -std::sin(b * x), std::cosh(b * x), std::sinh(b * x)); }
Eigen::RowVector4d w3(double b, double x) { return b * b * b * Eigen::RowVector4d(std::sin(b * x), -std::cos(b * x), std::sinh(b * x), std::cosh(b * x)); }

// First `count` roots beta*L of det(BC matrix) = 0 by scanning and bisection.
std::vector<double> characteristicRoots(const std::vector<BcRow>& bcs, double L, int count) {
  auto det = [&](double bl) {
    const double b = bl / L;
    Eigen::Matrix4d m;
    for (int i = 0; i < 4; ++i) {
      Eigen::RowVector4d r = bcs[i](b, L);
      m.row(i) = r / r.cwiseAbs().maxCoeff();  // scale rows: cosh grows fast
    }
    return m.determinant();
  };
  std::vector<double> roots;
  double prev = det(0.3);
  for (double bl = 0.31; roots.size() < static_cast<size_t>(count) && bl < 40.0; bl += 0.01) {
    const double cur = det(bl);
    if ((prev < 0) != (cur < 0)) {
      double lo = bl - 0.01, hi = bl;
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        ((det(lo) < 0) != (det(mid) < 0) ? hi : lo) = mid;
      }
      roots.push_back(0.5 * (lo + hi));
    }
    prev = cur;
  }
  return roots;
}

// Bending frequencies (rad/s) of the model: modes whose kinetic energy is mostly in
// horizontal motion of the beam's nodes (axial modes filtered out).
std::vector<double> bendingOmegas(const FrameModel& m, int count) {
  const ModalResult r = modalAnalysis(m);
  Eigen::VectorXd isU = Eigen::VectorXd::Zero(m.dofCount());
  for (const FrameNode& n : m.nodes())
    for (const DofTerm& t : n.dof[0]) isU[t.dof] = 1.0;
  std::vector<double> out;
  for (Eigen::Index k = 0; k < r.omega.size() && static_cast<int>(out.size()) < count; ++k) {
    const Eigen::VectorXd p = r.phi.col(k);
    const Eigen::VectorXd mp = m.M() * p;
    const double share = (p.cwiseProduct(isU)).dot(mp) / p.dot(mp);
    if (share > 0.5) out.push_back(r.omega[k]);
  }
  return out;
}

void expectFirstThree(const FrameModel& model, const std::vector<BcRow>& bcs) {
  const LegSpec& l = model.rig().legs[0];
  const double L = l.length, EI = l.E * l.I, mu = l.density * l.A;
  const std::vector<double> roots = characteristicRoots(bcs, L, 3);
  ASSERT_EQ(roots.size(), 3u);
  const std::vector<double> fe = bendingOmegas(model, 3);
  ASSERT_EQ(fe.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const double exact = roots[k] * roots[k] * std::sqrt(EI / (mu * std::pow(L, 4)));
    EXPECT_TRUE(test::relClose(fe[k], exact, 0.005)) << "mode " << k + 1 << " (beta L = " << roots[k] << ")";
  }
}

}  // namespace

TEST(BeamModes, CantileverMatchesEulerBernoulli) {
  // Clamped base, free tip (the "hull" has no mass).
  const FrameModel m = buildFrameModel(test::singleBeam(0.0, 0.0, {std::nullopt, std::nullopt, std::nullopt, ""}));
  expectFirstThree(m, {[](double b, double) { return w0(b, 0); }, [](double b, double) { return w1(b, 0); },
                       [](double b, double L) { return w2(b, L); }, [](double b, double L) { return w3(b, L); }});
  // Sanity of the root finder itself: beta L = 1.8751 for the cantilever.
  const auto r = characteristicRoots({[](double b, double) { return w0(b, 0); }, [](double b, double) { return w1(b, 0); },
                                      [](double b, double L) { return w2(b, L); }, [](double b, double L) { return w3(b, L); }},
                                     1.0, 1);
  EXPECT_NEAR(r[0], 1.8751, 1e-4);
}

TEST(BeamModes, FixedPinnedMatchesEulerBernoulli) {
  // Clamped base; the tip's translations are restrained by deleting them from the
  // assembled matrices (the massless "hull" node is the tip), its rotation stays free.
  const FrameModel m = buildFrameModel(test::singleBeam(0.0, 0.0, {std::nullopt, std::nullopt, std::nullopt, ""}));
  const int tipU = m.nodes()[m.hullNode()].dof[0][0].dof, tipV = m.nodes()[m.hullNode()].dof[1][0].dof;
  std::vector<int> keep;
  for (int d = 0; d < m.dofCount(); ++d)
    if (d != tipU && d != tipV) keep.push_back(d);
  const Eigen::MatrixXd K = m.K()(keep, keep), M = m.M()(keep, keep);
  const ModalResult r = modalAnalysis(K, M);
  // Bending modes: those with most kinetic energy in horizontal nodal motion.
  Eigen::VectorXd isU = Eigen::VectorXd::Zero(m.dofCount());
  for (const FrameNode& n : m.nodes())
    for (const DofTerm& t : n.dof[0]) isU[t.dof] = 1.0;
  const Eigen::VectorXd isUkept = isU(keep);
  std::vector<double> fe;
  for (Eigen::Index k = 0; k < r.omega.size() && fe.size() < 3; ++k) {
    const Eigen::VectorXd p = r.phi.col(k), mp = M * p;
    if (p.cwiseProduct(isUkept).dot(mp) / p.dot(mp) > 0.5) fe.push_back(r.omega[k]);
  }
  const std::vector<double> roots =
      characteristicRoots({[](double b, double) { return w0(b, 0); }, [](double b, double) { return w1(b, 0); },
                           [](double b, double L) { return w0(b, L); }, [](double b, double L) { return w2(b, L); }},
                          0.571, 3);
  ASSERT_EQ(roots.size(), 3u);
  ASSERT_EQ(fe.size(), 3u);
  EXPECT_NEAR(roots[0], 3.9266, 1e-3);  // beta L of the fixed-pinned beam
  const double EI = 68.67e9 * 5.271e-9, mu = 2700.0 * 9.766e-5, L = 0.571;
  for (int k = 0; k < 3; ++k)
    EXPECT_TRUE(test::relClose(fe[k], roots[k] * roots[k] * std::sqrt(EI / (mu * std::pow(L, 4))), 0.005)) << "mode " << k + 1;
}

TEST(BeamModes, RotationalSpringBaseMatchesEulerBernoulli) {
  // Base rotational spring kr (translations restrained), free tip: EI w''(0) = kr w'(0).
  const double kr = 550.0;
  const FrameModel m = buildFrameModel(test::singleBeam(0.0, 0.0, {std::nullopt, std::nullopt, kr, ""}));
  const double EI = 68.67e9 * 5.271e-9;
  expectFirstThree(m, {[](double b, double) { return w0(b, 0); },
                       [&](double b, double) { return Eigen::RowVector4d(EI * w2(b, 0) - kr * w1(b, 0)); },
                       [](double b, double L) { return w2(b, L); }, [](double b, double L) { return w3(b, L); }});
}
