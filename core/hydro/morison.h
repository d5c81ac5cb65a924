#pragma once
// Linearised Morison loading of a frame element (thesis eqs. 2.6-2.8). Per unit length of
// a leg, with the relative-motion form of the Morison equation,
//   f = rho Cm Ae u_w' - (Cm - 1) rho Ae x'' + 1/2 rho Cd De |u_w - x'| (u_w - x'),
// and Borgman's linearisation |u| u ~ sqrt(8/pi) sigma_U u of the drag term,
//   f ~ rho Cm Ae u_w' + K_d (u_w - x') - (Cm - 1) rho Ae x'',
//   K_d = 1/2 rho Cd De sqrt(8/pi) sigma_U(y).
// The x'' term is the added mass already in the FrameModel; the -K_d x' term is the
// hydrodynamic damping; what remains, rho Cm Ae u_w' + K_d u_w, is the wave excitation.
// Distributed loads become consistent nodal loads with the Hermite shape functions of
// the frame element, integrated by 5-point Gauss-Legendre quadrature (exact for load
// polynomials up to degree 6).
#include <Eigen/Core>
#include <array>

namespace spud::hydro {

// Borgman's (1967) linear drag coefficient: the least-squares fit of |u| u by b u for a
// zero-mean Gaussian u of standard deviation sigma, b = E[|u|^3] / E[u^2] = sqrt(8/pi) sigma.
double borgmanCoefficient(double sigma);

// 5-point Gauss-Legendre rule on [-1, 1].
struct GaussLegendre5 {
  static const std::array<double, 5>& points();
  static const std::array<double, 5>& weights();
};

// Hermite cubics of a 2-D frame element of length L at s in [0, L] (local transverse
// DOFs v1, theta1, v2, theta2): N1 = 1 - 3x^2 + 2x^3, N2 = L (x - 2x^2 + x^3),
// N3 = 3x^2 - 2x^3, N4 = L (x^3 - x^2), x = s / L.
Eigen::Vector4d hermiteShape(double s, double L);

// Quadrature of a transverse load on the part [s0, s1] of an element of length L:
// the stations s_p (5 Gauss points mapped onto [s0, s1]) and the 4x5 matrix W with
// W(:, p) = N(s_p) w_p (s1 - s0) / 2, so that the consistent nodal load (v1, theta1, v2,
// theta2) of a load q per unit length is W q(s_p), and the consistent matrix of a
// distributed viscous coefficient c(s) is sum_p c(s_p) W(:, p) N(s_p)^T.
struct ElementQuadrature {
  Eigen::Matrix<double, 5, 1> s;
  Eigen::Matrix<double, 4, 5> W;
  Eigen::Matrix<double, 4, 5> N;  // N(s_p) as columns
};
ElementQuadrature elementQuadrature(double L, double s0, double s1);

// Consistent nodal load of q(s) on [s0, s1] by the rule above (helper for tests and callers).
template <class F>
Eigen::Vector4d consistentLoad(F q, double L, double s0, double s1) {
  const ElementQuadrature e = elementQuadrature(L, s0, s1);
  Eigen::Matrix<double, 5, 1> qs;
  for (int p = 0; p < 5; ++p) qs[p] = q(e.s[p]);
  return e.W * qs;
}

}  // namespace spud::hydro
