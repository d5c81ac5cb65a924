// The Ceres static fit against closed-form least squares, the robust loss on an outlier,
// and the lack-of-fit test on linear and hardening springs.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/static/lack_of_fit.h"
#include "calibration/static/static_fit.h"
#include "core/util/error.h"
#include "core/util/rng.h"
#include "support/expect_close.h"

using namespace spud;
using namespace spud::cal;

namespace {
Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(v.size());
  int i = 0;
  for (double d : v) x[i++] = d;
  return x;
}
}  // namespace

TEST(StaticFit, ThroughOriginMatchesClosedFormWithStandardError) {
  const Eigen::VectorXd x = vec({0.05, 0.08, 0.11, 0.14}), y = vec({27.0, 44.1, 60.2, 77.9});
  const StaticFitSummary s = fitStatic(x, y, {}, "test");
  const double k = x.dot(y) / x.squaredNorm();
  const double s2 = (y - k * x).squaredNorm() / 3.0;
  EXPECT_TRUE(test::relClose(s.slope.value, k, 1e-10));
  EXPECT_TRUE(test::relClose(s.slope.stdError, std::sqrt(s2 / x.squaredNorm()), 1e-8));
  EXPECT_TRUE(test::relClose(s.slope.halfWidth, 3.1824463 * s.slope.stdError, 1e-6));  // t_{0.975,3}
  EXPECT_EQ(s.dof, 3);
  EXPECT_NEAR(s.residuals.sum(), (y - k * x).sum(), 1e-9);
}

TEST(StaticFit, OffsetMatchesOrdinaryRegression) {
  const Eigen::VectorXd x = vec({1e-3, 2e-3, 3e-3, 4e-3, 5e-3}), y = vec({52.0, 101.0, 149.0, 202.0, 248.0});
  StaticFitOptions o;
  o.offset = true;
  const StaticFitSummary s = fitStatic(x, y, o, "test");
  const double mx = x.mean(), my = y.mean();
  const double sxx = (x.array() - mx).square().sum();
  const double k = ((x.array() - mx) * (y.array() - my)).sum() / sxx;
  const double b = my - k * mx;
  const double s2 = (y.array() - k * x.array() - b).square().sum() / 3.0;
  EXPECT_TRUE(test::relClose(s.slope.value, k, 1e-9));
  EXPECT_NEAR(s.offset.value, b, 1e-7);
  EXPECT_TRUE(test::relClose(s.slope.stdError, std::sqrt(s2 / sxx), 1e-7));
  EXPECT_TRUE(test::relClose(s.offset.stdError, std::sqrt(s2 * (1.0 / 5 + mx * mx / sxx)), 1e-7));
}

TEST(StaticFit, CubicHardeningTermIsRecovered) {
  Eigen::VectorXd x(8), y(8);
  for (int i = 0; i < 8; ++i) {
    x[i] = 0.02 * (i + 1);
    y[i] = 550.0 * x[i] + 2.0e4 * std::pow(x[i], 3) + 0.05 * ((i % 3) - 1);
  }
  StaticFitOptions o;
  o.cubic = true;
  const StaticFitSummary s = fitStatic(x, y, o, "test");
  EXPECT_NEAR(s.slope.value, 550.0, 3 * s.slope.stdError + 1e-9);
  EXPECT_NEAR(s.cubic.value, 2.0e4, 3 * s.cubic.stdError + 1e-9);
}

TEST(StaticFit, HuberLossDownWeightsAnOutlierStep) {
  Eigen::VectorXd x(8), y(8);
  Rng rng(5);
  for (int i = 0; i < 8; ++i) {
    x[i] = 0.01 * (i + 1);
    y[i] = 500.0 * x[i] * (1.0 + 0.002 * rng.normal());
  }
  y[5] *= 1.10;  // a misread transducer
  StaticFitOptions o;
  const double ols = fitStatic(x, y, o, "t").slope.value;
  o.loss = RobustLoss::Huber;
  const StaticFitSummary r = fitStatic(x, y, o, "t");
  EXPECT_LT(std::abs(r.slope.value - 500.0), 0.3 * std::abs(ols - 500.0));
  EXPECT_LT(r.weights[5], 0.5);  // Huber weight = scale / |r|
  EXPECT_GT(r.weights[0], 0.99);
  o.loss = RobustLoss::Cauchy;
  EXPECT_LT(std::abs(fitStatic(x, y, o, "t").slope.value - 500.0), 0.3 * std::abs(ols - 500.0));
}

TEST(StaticFit, RejectsTooFewPointsAndDegenerateData) {
  StaticFitOptions o;
  o.offset = true;
  o.cubic = true;
  EXPECT_THROW(fitStatic(vec({1, 2, 3}), vec({1, 2, 3}), o, "t"), InputError);
  EXPECT_THROW(fitStatic(vec({0, 0, 0}), vec({1, 2, 3}), {}, "t"), NumericalError);
  o = {};
  o.confidence = 1.5;
  EXPECT_THROW(fitStatic(vec({1, 2, 3}), vec({1, 2, 3}), o, "t"), InputError);
}

TEST(LackOfFit, LinearSpringPassesAndHardeningSpringFails) {
  Eigen::VectorXd x(8), lin(8), hard(8);
  Rng rng(9);
  for (int i = 0; i < 8; ++i) {
    x[i] = 0.02 * (i + 1);
    const double noise = 0.3 * rng.normal();
    lin[i] = 550.0 * x[i] + noise;
    hard[i] = 550.0 * x[i] + 1.0e4 * std::pow(x[i], 3) + noise;
  }
  LackOfFitOptions lo;
  lo.curvaturePower = 3;
  const LackOfFit a = lackOfFit(x, lin, {}, lo);
  EXPECT_EQ(a.test, "curvature");
  EXPECT_FALSE(a.significant) << a.verdict;
  const LackOfFit b = lackOfFit(x, hard, {}, lo);
  EXPECT_TRUE(b.significant) << b.verdict;
  EXPECT_LT(b.p, 1e-4);
  EXPECT_GT(b.curvature, 0.0);  // hardening
}

TEST(LackOfFit, RepeatedLoadsUsePureError) {
  Eigen::VectorXd x(8), y(8);
  for (int i = 0; i < 8; ++i) {
    x[i] = 0.001 * (i / 2 + 1);
    y[i] = 5e4 * x[i] + ((i % 2) ? 0.5 : -0.5);
  }
  const LackOfFit a = lackOfFit(x, y, {});
  EXPECT_EQ(a.test, "pure-error");
  EXPECT_EQ(a.dfNumerator, 3);
  EXPECT_EQ(a.dfDenominator, 4);
  EXPECT_GT(a.p, 0.5);
  y[6] += 20.0, y[7] += 20.0;  // the last load level off the line, repeats agree
  EXPECT_TRUE(lackOfFit(x, y, {}).significant);
}
