// Hit detection: triggers at the hits, pre-trigger, hold-off, and a clear error when a
// record holds no hit.
#include <gtest/gtest.h>

#include "calibration/impact/hit_detection.h"
#include "calibration/impact/impact_analysis.h"
#include "core/util/error.h"
#include "synthetic_decay.h"

using namespace spud;
using namespace spud::cal;

TEST(HitDetection, FindsEachHitWithItsPreTrigger) {
  const auto r = test::decayRecord(10000, 1000.0, {0.5, 5.2}, {{8.78, 0.02}}, Eigen::MatrixXd::Constant(2, 1, 1.0),
                                   Eigen::MatrixXd::Constant(2, 1, 0.3), 0.05, 1);
  HitDetectionOptions o;
  const HitDetection d = detectHits(r.responses, 1000.0, 4096, o, "synthetic.csv");
  ASSERT_EQ(d.hits.size(), 2u);
  EXPECT_NEAR(d.hits[0].trigger, 500, 25);  // within a quarter period of the onset
  EXPECT_NEAR(d.hits[1].trigger, 5200, 25);
  EXPECT_EQ(d.hits[0].start, d.hits[0].trigger - 10);
  EXPECT_GT(d.noiseRms, 0.03);
  EXPECT_LT(d.noiseRms, 0.08);
}

TEST(HitDetection, RecordWithoutHitIsAClearError) {
  // Noise only: 5% of a unit decay that never happens.
  test::SynthMode none{8.78, 0.02};
  auto r = test::decayRecord(10000, 1000.0, {}, {none}, Eigen::MatrixXd::Constant(2, 1, 1.0),
                             Eigen::MatrixXd::Zero(2, 1), 0.0, 2);
  Rng rng(3);
  for (Eigen::Index i = 0; i < r.responses.size(); ++i) r.responses.data()[i] = 0.05 * rng.normal();
  try {
    analyseImpacts({r}, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "synthetic.csv");
    EXPECT_NE(std::string(e.what()).find("no hit found"), std::string::npos) << e.what();
  }
  // An all-zero channel (unplugged sensor) too.
  r.responses.setZero();
  EXPECT_THROW(analyseImpacts({r}, {}), InputError);
}
