#pragma once
// Does a static test follow the fitted model? x should be the controlled variable (the
// load) when loads are repeated, so that repeats share an x. Two classical F tests on the ordinary
// least-squares fit of the same model (robust weights would hide the very departures
// this test is meant to reveal):
//
//  - pure error: when some loads are repeated (the two leg-test repeats), the scatter of
//    repeats estimates the noise independently of the model, and
//    F = (SS_lack / (groups - p)) / (SS_pure / (n - groups));
//  - curvature: without repeats, the model is extended by one term x^power (power 2 by
//    default; the next free power if the model already has it) and the extra-sum-of-
//    squares F = (RSS_model - RSS_extended) / (RSS_extended / (n - p - 1)) tests it.
//
// A small p (< alpha, 0.05 by default) says "the support/leg is not linear over the
// tested range"; a large p says the data cannot tell, which with 4 points is weak
// evidence of linearity, and the report says so.
#include <Eigen/Core>
#include <string>

#include "calibration/static/static_fit.h"

namespace spud::cal {

struct LackOfFitOptions {
  int curvaturePower = 2;   // the added term of the curvature test, >= 2
  double alpha = 0.05;      // significance level of the verdict
  double repeatTolerance = 1e-9;  // relative: x values closer than this are repeats
};

struct LackOfFit {
  bool available = false;   // false: too few points or degrees of freedom to test
  std::string test;         // "pure-error", "curvature" or "none"
  double F = 0.0;
  int dfNumerator = 0, dfDenominator = 0;
  double p = 1.0;           // P(F > observed) if the model were right
  bool significant = false; // p < alpha: the model does not describe the data
  double curvature = 0.0;   // coefficient of the added term (curvature test), units y/x^power
  int curvaturePower = 0;
  std::string verdict;      // one sentence for the technician
};

LackOfFit lackOfFit(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y,
                    const StaticFitOptions& model, const LackOfFitOptions& options = {});

}  // namespace spud::cal
