// Coverage of the reported uncertainty: on 200 seeded synthetic linear tests with known
// slope and Gaussian noise, the true slope must lie within the reported 95% interval
// (t quantile x standard error) in at least 90% of trials. The one-standard-error
// coverage is also checked to be near its nominal 68%, so that an inflated standard
// error cannot pass.
#include <gtest/gtest.h>

#include <iostream>

#include "calibration/static/static_fit.h"
#include "core/util/rng.h"

using namespace spud::cal;

namespace {
struct Coverage {
  int within95 = 0, within1se = 0;
};
Coverage run(const StaticFitOptions& o) {
  const double k = 5.0e4, b = 3.0, sigma = 4.0;  // N/m, N, N
  Coverage c;
  for (int trial = 0; trial < 200; ++trial) {
    spud::Rng rng(1000 + trial);
    Eigen::VectorXd x(8), y(8);
    for (int i = 0; i < 8; ++i) {
      x[i] = 1.0e-3 * (i + 1);
      y[i] = k * x[i] + (o.offset ? b : 0.0) + sigma * rng.normal();
    }
    const StaticFitSummary s = fitStatic(x, y, o, "synthetic");
    if (std::abs(s.slope.value - k) <= s.slope.halfWidth) ++c.within95;
    if (std::abs(s.slope.value - k) <= s.slope.stdError) ++c.within1se;
  }
  return c;
}
}  // namespace

TEST(Coverage, ThroughOriginSlopeWithinItsIntervalInAtLeast90Percent) {
  const Coverage c = run({});
  std::cout << "coverage origin: 95% interval " << c.within95 / 2.0 << "%, 1 SE " << c.within1se / 2.0 << "%\n";
  EXPECT_GE(c.within95, 180);
  EXPECT_GE(c.within1se, 110);  // nominal 136 of 200 (t with 7 dof: 65%)
  EXPECT_LE(c.within1se, 160);
}

TEST(Coverage, OffsetSlopeWithinItsIntervalInAtLeast90Percent) {
  StaticFitOptions o;
  o.offset = true;
  const Coverage c = run(o);
  std::cout << "coverage offset: 95% interval " << c.within95 / 2.0 << "%, 1 SE " << c.within1se / 2.0 << "%\n";
  EXPECT_GE(c.within95, 180);
  EXPECT_GE(c.within1se, 110);
  EXPECT_LE(c.within1se, 160);
}
