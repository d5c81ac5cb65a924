#pragma once
// The few probability distributions the fit diagnostics need (lack-of-fit p-values,
// confidence intervals). Self-contained so that the calibration library does not pull
// in a statistics package for three functions.
namespace spud::cal {

// Regularized incomplete beta I_x(a, b) for a, b > 0 and 0 <= x <= 1 (continued
// fraction, Lentz's method; relative accuracy ~1e-14). Throws spud::NumericalError
// for arguments outside the domain.
double incompleteBeta(double a, double b, double x);

// P(F > f) for an F(d1, d2) variable: the p-value of an F test. f <= 0 gives 1.
double fSurvival(double f, double d1, double d2);

// P(|T| > t) for a Student t variable with `dof` degrees of freedom (two-sided p).
double tTwoSidedP(double t, double dof);

// The two-sided quantile: the t > 0 with P(|T| > t) = alpha (e.g. alpha = 0.05 gives
// the 95% half-width multiplier; 12.706 for dof = 1, ~1.96 for large dof).
double tQuantileTwoSided(double alpha, double dof);

}  // namespace spud::cal
