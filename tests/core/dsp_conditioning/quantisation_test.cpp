// Quantisation step and the SNR above the quantisation floor, against records quantised
// here with a known step: white noise of known variance gives SNR = 10 log10(sigma^2 /
// (q^2 / 12)) up to the Welch estimate's scatter; an unquantised record has no step.
#include <gtest/gtest.h>

#include <cmath>

#include "core/dsp/quantisation.h"
#include "core/util/rng.h"

namespace spud::dsp {
namespace {

Eigen::VectorXd quantised(Eigen::Index n, double sigma, double step, double offset, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = step * std::round(sigma * rng.normal() / step) + offset;
  return x;
}

TEST(Quantisation, StepOfAGridRecordEvenShiftedAndCoarse) {
  EXPECT_NEAR(quantisationStep(quantised(10000, 1.0, 0.04, 0.0, 1)), 0.04, 1e-12);
  EXPECT_NEAR(quantisationStep(quantised(10000, 1.0, 0.04, -0.0123, 2)), 0.04, 1e-9);  // DC removed after quantising
  EXPECT_NEAR(quantisationStep(quantised(10000, 0.2, 0.04, 0.0, 3)), 0.04, 1e-12);     // a few levels only
  Rng rng(4);
  Eigen::VectorXd smooth(10000);
  for (Eigen::Index i = 0; i < smooth.size(); ++i) smooth[i] = rng.normal();
  EXPECT_EQ(quantisationStep(smooth), 0.0);  // not on a grid: no step, no claim
}

TEST(Quantisation, WhiteRecordSnrIsItsVarianceOverTheStepFloor) {
  const double sigma = 1.0, step = 0.1, fs = 2000.0;
  const Eigen::VectorXd x = quantised(40000, sigma, step, 0.0, 5);
  // The recorded signal is the clean one plus the error: its PSD is (sigma^2 + q^2/12) 2 / fs.
  const double expected = 10.0 * std::log10((sigma * sigma + step * step / 12.0) / (step * step / 12.0));
  EXPECT_NEAR(snrAboveQuantisationDb(x, fs, quantisationStep(x), 200.0, 500.0), expected, 0.3);
  EXPECT_TRUE(std::isnan(snrAboveQuantisationDb(x, fs, 0.0, 200.0, 500.0)));
  EXPECT_TRUE(std::isnan(snrAboveQuantisationDb(x, fs, step, 1200.0, 1300.0)));  // above Nyquist: no line
}

}  // namespace
}  // namespace spud::dsp
