// The diagnosis's dynamic residual against the hull-force instrument: at the true
// parameters the residual is incoherent with the force (its gap sits at the noise floor
// estimated from the data, whatever the noise on the interface inputs); a wrong support
// fixity puts it well above.
#include <gtest/gtest.h>

#include "calibration/diagnosis/instrument_residual.h"
#include "core/identification/ident_fixture.h"
#include "core/util/error.h"

namespace spud::diag {
namespace {

struct Sums {
  double num = 0, floor = 0, den = 0;
  int terms = 0;
};

Sums sums(const ResidualSpectra& r) {
  Sums s;
  for (Eigen::Index j = 0; j < r.Srf.rows(); ++j)
    for (Eigen::Index i = 0; i < r.Srf.cols(); ++i) {
      s.num += std::norm(r.Srf(j, i));
      s.den += std::norm(r.Syf(j, i));
      s.floor += r.Srr(j, i) * r.Sff[i] / r.nEff;
      ++s.terms;
    }
  return s;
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

TEST_F(InstrumentResidualTest, WrongFixityIsFarAboveTheFloor) {
  // The floor is the data's (the truth's residual); a wrong model's own S_rr would
  // inflate it, which is why the diagnosis measures every model against one floor.
  ident::SubstructureParameters p = c.truth;
  p.supportKr *= 1.5;
  const ident::SubstructureRecord rec = c.record(1, 5.0);
  const Sums truth = at(rec, c.truth), wrong = at(rec, p);
  // Significance as the diagnosis states it: z = (gap / floor - 1) sqrt(m / 2).
  const double z = (wrong.num / truth.floor - 1.0) * std::sqrt(0.5 * truth.terms);
  EXPECT_GT(z, 5.0) << "gap / floor " << wrong.num / truth.floor << " over " << truth.terms << " terms";
  EXPECT_LT(wrong.floor / truth.floor, wrong.num / truth.floor);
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
