#pragma once
// One load step of a spring-support static test (thesis section 5.2.1, eq. 5.1).
namespace spud::cal {

struct SpringStep {
  double force = 0.0;  // N, applied at the plate edge
  double d1 = 0.0;     // m, transducer 1
  double d2 = 0.0;     // m, transducer 2
};

// Plate rotation theta = mean(d1, d2) / halfLength (rad).
double plateRotation(const SpringStep& s, double halfLength);
// Moment F * halfLength (N m).
double plateMoment(const SpringStep& s, double halfLength);
// Secant stiffness K = moment / theta (N m/rad) of one step.
double stepStiffness(const SpringStep& s, double halfLength);

}  // namespace spud::cal
