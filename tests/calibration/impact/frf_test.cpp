// H1/H2/coherence from an instrumented hammer: a half-sine force pulse through an
// analytic SDOF (discrete convolution with the sampled impulse response) must give
// H1 close to the analytic receptance near resonance and coherence near 1.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "calibration/impact/impact_analysis.h"
#include "core/util/rng.h"

using namespace spud;
using namespace spud::cal;

TEST(Frf, H1MatchesAnalyticReceptanceAndCoherenceIsHigh) {
  const double fs = 1000.0, fn = 8.78, zeta = 0.05, mass = 2.0;
  const double wn = 2.0 * std::numbers::pi * fn, wd = wn * std::sqrt(1.0 - zeta * zeta);
  const Eigen::Index n = 12000;
  ImpactRecord r;
  r.source = "hammer.csv";
  r.sampleRate = fs;
  r.force = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd h(4096);
  for (int i = 0; i < 4096; ++i) h[i] = std::exp(-zeta * wn * i / fs) * std::sin(wd * i / fs) / (mass * wd) / fs;
  Rng rng(4);
  for (double t0 : {0.5, 4.7, 8.9}) {
    const double amp = 50.0 * (1.0 + 0.3 * rng.uniform());
    for (int i = 0; i < 6; ++i)  // 5 ms half-sine
      (*r.force)[static_cast<Eigen::Index>(t0 * fs) + i] += amp * std::sin(std::numbers::pi * i / 5.0);
  }
  r.responses = Eigen::MatrixXd::Zero(n, 1);
  for (Eigen::Index i = 0; i < n; ++i)
    if ((*r.force)[i] != 0.0)
      for (Eigen::Index j = 0; j < h.size() && i + j < n; ++j) r.responses(i + j, 0) += (*r.force)[i] * h[j];
  const double peak = r.responses.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < n; ++i) r.responses(i, 0) += 0.005 * peak * rng.normal();
  ImpactOptions o;
  o.exponentialEnd = 1.0;  // zeta = 5% decays inside the segment: no window distortion
  const ImpactSummary s = analyseImpacts({r}, o);
  ASSERT_TRUE(s.frf.has_value());
  EXPECT_EQ(s.frf->averages, 3);
  EXPECT_NEAR(s.modes.front().frequency, fn, 0.02);
  EXPECT_NEAR(s.modes.front().dampingRatio, zeta, 0.1 * zeta);
  for (Eigen::Index k = 0; k < s.frequency.size(); ++k) {
    const double f = s.frequency[k];
    if (f < 8.3 || f > 9.3) continue;  // the resonance, where the signal dominates the noise
    const double w = 2.0 * std::numbers::pi * f;
    const std::complex<double> H = 1.0 / (mass * std::complex<double>(wn * wn - w * w, 2.0 * zeta * wn * w));
    EXPECT_LT(std::abs(s.frf->H1(k, 0) - H), 0.03 * std::abs(H)) << f << " Hz";
    EXPECT_LT(std::abs(s.frf->H2(k, 0) - H), 0.05 * std::abs(H)) << f << " Hz";
    EXPECT_GT(s.frf->coherence(k, 0), 0.98) << f << " Hz";
  }
}
