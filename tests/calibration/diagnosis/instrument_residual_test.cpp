// The diagnosis's dynamic residual against the hull-force instrument: at the true
// parameters the residual is incoherent with the force (its gap sits at the noise floor
// estimated from the data, whatever the noise on the interface inputs); a wrong support
// fixity puts it well above. The whitened statistic that gives the diagnosis its z follows
// complex Hotelling moments at the truth, whatever the outputs' correlation.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "calibration/diagnosis/diagnosis_internal.h"
#include "calibration/diagnosis/instrument_residual.h"
#include "core/identification/ident_fixture.h"
#include "core/util/error.h"

namespace spud::diag {
namespace {

struct Sums {
  double num = 0, floor = 0, den = 0;
  int terms = 0;
  double z = 0;  // the whitened statistic's, as the diagnosis states a record's significance
};

Sums sums(const ResidualSpectra& r) {
  Sums s;
  detail::GapSums g;
  g.add(r, Eigen::MatrixXd::Zero(r.Srf.rows(), r.Srf.cols()));
  s.z = g.z();
  for (Eigen::Index j = 0; j < r.Srf.rows(); ++j)
    for (Eigen::Index i = 0; i < r.Srf.cols(); ++i) {
      s.num += std::norm(r.Srf(j, i));
      s.den += std::norm(r.Syf(j, i));
      s.floor += r.Srr(j, i) * r.Sff[i] / r.nEff;
      ++s.terms;
    }
  return s;
}

// Mean and sample variance.
std::pair<double, double> moments(const std::vector<double>& v) {
  double m = 0, q = 0;
  for (double x : v) m += x / v.size();
  for (double x : v) q += (x - m) * (x - m) / (v.size() - 1);
  return {m, q};
}

class InstrumentResidualTest : public ::testing::Test {
 protected:
  test::LowerLegCase c;
  ident::ReducedSubstructure model{c.model, 0, 0.428, c.internal};
  Sums at(const ident::SubstructureRecord& rec, const ident::SubstructureParameters& p) const {
    const InstrumentResidual ir(rec, ResidualOptions{});
    DynamicPrediction d;
    d.model = &model;
    d.parameters = p;
    d.crossSpectra = true;
    return sums(ir.spectra(d, 200.0, 500.0));
  }
};

TEST_F(InstrumentResidualTest, NoiseFreeRecordLeavesNoResidualAtTheTruth) {
  const Sums s = at(c.record(3), c.truth);
  // Only the reduced model's truncated modes and the band edges remain.
  EXPECT_LT(s.num / s.den, 1e-4) << "relative force-transfer residual " << s.num / s.den;
}

TEST_F(InstrumentResidualTest, NoisyRecordSitsAtTheNoiseFloorAtTheTruth) {
  // 10% noise on every channel, the interface inputs included (errors in variables).
  double ratio = 0.0;
  const int n = 4;
  for (int seed = 1; seed <= n; ++seed) {
    const Sums s = at(c.record(static_cast<std::uint64_t>(seed), 10.0), c.truth);
    ratio += s.num / s.floor / n;
  }
  EXPECT_GT(ratio, 0.7);
  EXPECT_LT(ratio, 1.4) << "mean gap / noise floor over " << n << " records";
}

TEST_F(InstrumentResidualTest, NoisyRecordsWhitenedZIsStandardAtTheTruth) {
  // The ratio of sums above is carried by the few lines at the resonance, where the inputs'
  // noise passes most; the whitened statistic counts every line once.
  std::vector<double> z;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) z.push_back(at(c.record(seed, 10.0), c.truth).z);
  const auto [mean, var] = moments(z);
  EXPECT_LT(std::abs(mean), 1.2) << "mean z over 8 records";
  EXPECT_LT(std::sqrt(var), 1.6) << "sd of z over 8 records";
  for (double v : z) EXPECT_LT(v, 3.5);
}

TEST_F(InstrumentResidualTest, NoiseWeightedGapSitsAtItsFloorAtTheTruthWithLessScatter) {
  // The diagnosis's stage gap (GapSums) weighs each term by its noise; unweighted, the
  // resonance lines carry the sums.
  std::vector<double> weighted, plain;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const InstrumentResidual ir(c.record(seed, 10.0), ResidualOptions{});
    DynamicPrediction d;
    d.model = &model;
    d.parameters = c.truth;
    d.crossSpectra = true;
    const ResidualSpectra r = ir.spectra(d, 200.0, 500.0);
    detail::GapSums g;
    g.add(r, Eigen::MatrixXd::Zero(r.Srf.rows(), r.Srf.cols()));
    weighted.push_back(g.gap() / g.noiseFloor());
    const Sums u = sums(r);
    plain.push_back(u.num / u.floor);
  }
  const auto [wm, wv] = moments(weighted);
  const auto [pm, pv] = moments(plain);
  const double ws = std::sqrt(wv), ps = std::sqrt(pv);
  // Both means are 1.14-1.15 here (no model-form floor is given; the diagnosis adds the
  // baseline's discretisation), the scatter 0.14 against 0.32.
  EXPECT_NEAR(wm, 1.0, 0.25) << "mean noise-weighted gap / floor over 8 records";
  EXPECT_NEAR(wm, pm, 0.1) << "weighted and unweighted means";
  EXPECT_LT(ws, ps) << "scatter weighted " << ws << ", unweighted " << ps;
}

TEST_F(InstrumentResidualTest, WrongFixityIsFarAboveTheFloor) {
  // The floor is the data's (the truth's residual); a wrong model's own S_rr would
  // inflate it, which is why the diagnosis measures every model against one floor.
  ident::SubstructureParameters p = c.truth;
  p.supportKr *= 1.5;
  const ident::SubstructureRecord rec = c.record(1, 5.0);
  const Sums truth = at(rec, c.truth), wrong = at(rec, p);
  EXPECT_GT(wrong.num / truth.floor, 2.0) << "gap / floor over " << truth.terms << " terms";
  EXPECT_LT(wrong.floor / truth.floor, wrong.num / truth.floor);
  // Against its own floor, as the diagnosis measures each model: part of a wrong model's
  // error is incoherent with the force within a Welch line (the resonance moves inside one
  // 7.8 Hz line) and raises that floor, so the whitened z here is 3.8 where the truth's
  // floor would give 13.
  EXPECT_GT(wrong.z, 3.0) << "whitened z (truth " << truth.z << ")";
}

// Synthetic Welch sums: `segments` independent segments of J residuals correlated at
// `rho` (the shared interface noise) against one force, for `lines` lines.
std::vector<double> syntheticT2(Eigen::Index J, int segments, double rho, int lines, std::vector<double>* naive) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, std::sqrt(0.5));
  Eigen::MatrixXd cov = Eigen::MatrixXd::Constant(J, J, rho);
  cov.diagonal().setOnes();
  const Eigen::VectorXd level = Eigen::VectorXd::LinSpaced(J, 1.0, 3.0);  // unequal levels
  cov = level.asDiagonal() * cov * level.asDiagonal();
  const Eigen::MatrixXd L = cov.llt().matrixL();
  std::vector<double> out;
  for (int l = 0; l < lines; ++l) {
    ResidualSpectra s;
    s.Srf = Eigen::MatrixXcd::Zero(J, 1);
    s.Srr = Eigen::MatrixXd::Zero(J, 1);
    s.Sff = Eigen::VectorXd::Zero(1);
    s.Crr.assign(1, Eigen::MatrixXcd::Zero(J, J));
    for (int k = 0; k < segments; ++k) {
      Eigen::VectorXcd w(J);
      for (Eigen::Index j = 0; j < J; ++j) w[j] = {g(rng), g(rng)};
      const Eigen::VectorXcd r = L.cast<std::complex<double>>() * w;
      const std::complex<double> f(g(rng), g(rng));
      s.Srf.col(0) += r * std::conj(f) / double(segments);
      s.Crr[0] += r * r.adjoint() / double(segments);
      s.Srr.col(0) += r.cwiseAbs2() / double(segments);
      s.Sff[0] += std::norm(f) / segments;
    }
    s.nEff = segments;
    out.push_back(whitenedLine(s, 0, {}));
    if (naive) {
      double t = 0;
      for (Eigen::Index j = 0; j < J; ++j) t += std::norm(s.Srf(j, 0)) / residualNoise(s, j, 0);
      naive->push_back(t);
    }
  }
  return out;
}

TEST(WhitenedLine, FollowsComplexHotellingWhateverTheOutputsCorrelation) {
  for (const double rho : {0.0, 0.98}) {
    std::vector<double> naive;
    const auto [mean, var] = moments(syntheticT2(3, 22, rho, 20000, &naive));
    const LineMoments lm = hotellingMoments(3, 22);
    EXPECT_NEAR(mean, lm.mean, 0.03 * lm.mean) << "rho " << rho;
    EXPECT_NEAR(var, lm.variance / kHannLineVarianceFactor, 0.08 * lm.variance / kHannLineVarianceFactor) << "rho " << rho;
    // Summed per output, correlated outputs count their shared noise three times: the
    // variance is far above what three independent terms would have.
    const double independent = 3.0 * hotellingMoments(1, 22).variance / kHannLineVarianceFactor;
    const auto [nm, nv] = moments(naive);
    if (rho > 0.5) {
      EXPECT_GT(nv, 2.0 * independent) << "per-output sum's variance";
    } else {
      EXPECT_NEAR(nv, independent, 0.1 * independent) << "per-output sum's variance";
    }
  }
}

TEST(WhitenedLine, ModelErrorCoherentWithTheForceRaisesIt) {
  // A residual part proportional to the force: the statistic grows with its square.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, std::sqrt(0.5));
  ResidualSpectra s;
  const int segments = 22;
  s.Srf = Eigen::MatrixXcd::Zero(2, 1);
  s.Srr = Eigen::MatrixXd::Zero(2, 1);
  s.Sff = Eigen::VectorXd::Zero(1);
  s.Crr.assign(1, Eigen::MatrixXcd::Zero(2, 2));
  for (int k = 0; k < segments; ++k) {
    const std::complex<double> f(g(rng), g(rng));
    Eigen::VectorXcd r(2);
    r << std::complex<double>(g(rng), g(rng)) + 0.5 * f, std::complex<double>(g(rng), g(rng));
    s.Srf.col(0) += r * std::conj(f) / double(segments);
    s.Crr[0] += r * r.adjoint() / double(segments);
    s.Srr.col(0) += r.cwiseAbs2() / double(segments);
    s.Sff[0] += std::norm(f) / segments;
  }
  s.nEff = segments;
  // |0.5 S_ff|^2 / (S_rr S_ff / n) ~ 0.25 n = 5.5, well above the mean of 2.2.
  EXPECT_GT(whitenedLine(s, 0, {}), hotellingMoments(2, segments).mean + 2.0);
}

TEST_F(InstrumentResidualTest, RecordWithoutForceIsRefused) {
  ident::SubstructureRecord r = c.record(1);
  r.force.resize(0);
  try {
    InstrumentResidual ir(r, ResidualOptions{});
    FAIL() << "accepted a record without force";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("force"), std::string::npos) << e.what();
  }
}

TEST_F(InstrumentResidualTest, TooShortRecordIsRefused) {
  ident::SubstructureRecord r = c.record(1);
  const Eigen::Index n = 1000;  // 0.5 s: 0.4 s skipped, too few Welch segments left
  r.interface = r.interface.leftCols(n).eval();
  r.internal = r.internal.leftCols(n).eval();
  r.force = r.force.head(n).eval();
  EXPECT_THROW(InstrumentResidual(r, ResidualOptions{}), InputError);
}

}  // namespace
}  // namespace spud::diag
