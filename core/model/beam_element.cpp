#include "core/model/beam_element.h"

#include <cmath>

namespace spud {

Matrix6d localStiffness(double EA, double EI, double L) {
  const double a = EA / L, b = 12 * EI / (L * L * L), c = 6 * EI / (L * L), d = 4 * EI / L, e = 2 * EI / L;
  Matrix6d k;
  k << a, 0, 0, -a, 0, 0,  //
      0, b, c, 0, -b, c,   //
      0, c, d, 0, -c, e,   //
      -a, 0, 0, a, 0, 0,   //
      0, -b, -c, 0, b, -c, //
      0, c, e, 0, -c, d;
  return k;
}

Matrix6d localTransverseMass(double m, double L) {
  Matrix6d k;
  const double L2 = L * L;
  k << 0, 0, 0, 0, 0, 0,                    //
      0, 156, 22 * L, 0, 54, -13 * L,       //
      0, 22 * L, 4 * L2, 0, 13 * L, -3 * L2, //
      0, 0, 0, 0, 0, 0,                     //
      0, 54, 13 * L, 0, 156, -22 * L,       //
      0, -13 * L, -3 * L2, 0, -22 * L, 4 * L2;
  return k * (m * L / 420.0);
}

Matrix6d localConsistentMass(double m, double L) {
  Matrix6d k = localTransverseMass(m, L);
  const double f = m * L / 420.0;
  k(0, 0) = k(3, 3) = 140 * f;
  k(0, 3) = k(3, 0) = 70 * f;
  return k;
}

Matrix6d localGeometricStiffness(double P, double L) {
  Matrix6d k;
  const double L2 = L * L;
  k << 0, 0, 0, 0, 0, 0,                   //
      0, 36, 3 * L, 0, -36, 3 * L,         //
      0, 3 * L, 4 * L2, 0, -3 * L, -L2,    //
      0, 0, 0, 0, 0, 0,                    //
      0, -36, -3 * L, 0, 36, -3 * L,       //
      0, 3 * L, -L2, 0, -3 * L, 4 * L2;
  return k * (P / (30.0 * L));
}

Eigen::Matrix<double, 3, 6> localShapeFunctions(double xi, double L) {
  const double x2 = xi * xi, x3 = x2 * xi;
  // Hermite cubics for (w1, theta1, w2, theta2) and their derivatives in xi.
  const double n1 = 1 - 3 * x2 + 2 * x3, n2 = L * (xi - 2 * x2 + x3), n3 = 3 * x2 - 2 * x3, n4 = L * (x3 - x2);
  const double d1 = (6 * x2 - 6 * xi) / L, d2 = 1 - 4 * xi + 3 * x2, d3 = (6 * xi - 6 * x2) / L, d4 = 3 * x2 - 2 * xi;
  Eigen::Matrix<double, 3, 6> n;
  n << 1 - xi, 0, 0, xi, 0, 0,  //
      0, n1, n2, 0, n3, n4,     //
      0, d1, d2, 0, d3, d4;
  return n;
}

Matrix6d rotationToLocal(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  Matrix6d t = Matrix6d::Zero();
  for (int n = 0; n < 2; ++n) {
    const int o = 3 * n;
    t(o, o) = c;
    t(o, o + 1) = s;
    t(o + 1, o) = -s;
    t(o + 1, o + 1) = c;
    t(o + 2, o + 2) = 1.0;
  }
  return t;
}

}  // namespace spud
