#pragma once
// Euler-Bernoulli 2-D frame element (3 DOF per node: u, v, theta), thesis section 2.1.
// Local DOF order: (u1, v1, theta1, u2, v2, theta2) with u along the element axis.
#include <Eigen/Core>

namespace spud {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Elastic stiffness (thesis eq. 2.3) in local axes. EA in N, EI in N m^2, L in m.
Matrix6d localStiffness(double EA, double EI, double L);

// Consistent mass (thesis eq. 2.1) in local axes for mass per length m (kg/m):
// mL/420 [140 0 0 70 0 0; 0 156 22L 0 54 -13L; ...].
Matrix6d localConsistentMass(double m, double L);

// Consistent mass of a load that moves only transversely to the axis (hydrodynamic
// added mass): the axial rows and columns of localConsistentMass are zero.
Matrix6d localTransverseMass(double m, double L);

// Geometric (P-delta) stiffness for an axial TENSION P (N), thesis eq. 2.3a:
// P/(30L) [0 ...; 0 36 3L 0 -36 3L; 0 3L 4L^2 0 -3L -L^2; ...]. Compression N is P = -N.
Matrix6d localGeometricStiffness(double P, double L);

// Displacement (u along the axis, w across it, theta) at xi = x / L in [0, 1] of the element,
// as the element's own interpolation gives it from its six local DOFs: linear in u, the
// cubic Hermite polynomials in w and their slope in theta (thesis section 2.1). A beam
// loaded only at its nodes deflects exactly this way, so a point between nodes reads what a
// node there would read in a static field.
Eigen::Matrix<double, 3, 6> localShapeFunctions(double xi, double L);

// Rotation from local to global axes for an element whose axis makes angle `phi`
// (rad, counter-clockwise from global x): K_global = T^T K_local T.
Matrix6d rotationToLocal(double phi);

}  // namespace spud
