// Issue 6: the GA operators' defining properties and reproducibility.
#include <gtest/gtest.h>

#include <cmath>

#include "core/identification/ga/igamas.h"
#include "core/util/error.h"

using namespace spud::ident;

TEST(GaOperators, RankingProbabilitiesSumToOneAndFavourTheBest) {
  for (int n : {2, 10, 30}) {
    const Eigen::VectorXd p = selectionProbabilities(n);
    EXPECT_NEAR(p.sum(), 1.0, 1e-12);
    EXPECT_NEAR(p[n - 1] / p[0], n, 1e-12);  // P proportional to the rank
    // Eq. 1.2 simplifies to 2R/(n^2+n): the same ranking law, applied to survival.
    const Eigen::VectorXd s = survivalProbabilities(n);
    EXPECT_NEAR(s.sum(), 1.0, 1e-12);
    EXPECT_LT((s - p).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(GaOperators, SsrmLimitsNeverLeaveTheOriginalBounds) {
  const Limits original{Eigen::Vector2d(0.0, 10.0), Eigen::Vector2d(1.0, 20.0)};
  const std::vector<Eigen::VectorXd> bests = {Eigen::Vector2d(0.05, 19.9), Eigen::Vector2d(0.2, 19.0), Eigen::Vector2d(0.0, 20.0)};
  const Limits L = ssrmLimits(bests, original, 4.0);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GE(L.lo[i], original.lo[i]);
    EXPECT_LE(L.hi[i], original.hi[i]);
    EXPECT_LT(L.lo[i], L.hi[i]);
  }
  // Identical bests still leave a window to search.
  const Limits tight = ssrmLimits({Eigen::Vector2d(0.5, 15), Eigen::Vector2d(0.5, 15)}, original, 4.0);
  EXPECT_GT(tight.hi[0] - tight.lo[0], 0.0);
}

TEST(GaSearch, SeededRunsReproduceAndFindASmoothOptimum) {
  // A smooth 3-parameter bowl with its optimum off-centre.
  const FitnessFn f = [](const Eigen::VectorXd& x) {
    const Eigen::Vector3d t(0.31, 0.77, 0.12);
    return 1.0 / (1e-9 + (x - t).squaredNorm());
  };
  GaOptions o;
  o.runs = 5;
  o.generations = 30;
  o.seed = 4;
  const Limits unit{Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(3)};
  const GaResult a = ssrmSearch(f, unit, o), b = ssrmSearch(f, unit, o);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_LT((a.best - Eigen::Vector3d(0.31, 0.77, 0.12)).norm(), 1e-3);
  // Population size is conserved: 3 species x 10 per generation, plus the initial ones
  // and the regenerations of species 2 and 3.
  const long perRun = 30 + 30 * o.generations + 20 * ((o.generations - 1) / o.reintroduction);
  EXPECT_EQ(a.evaluations, o.runs * perRun);
  o.threads = 2;
  const GaResult c = ssrmSearch(f, unit, o);
  EXPECT_EQ(a.best, c.best);  // thread count does not change the result
}

TEST(GaSearch, CancelStopsWithinOneGeneration) {
  const FitnessFn f = [](const Eigen::VectorXd& x) { return 1.0 / (1.0 + x.squaredNorm()); };
  GaOptions o;
  int calls = 0;
  const GaResult r = ssrmSearch(f, {Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2)}, o, [&](const GenerationReport&) {
    return ++calls < 3;
  });
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(calls, 3);
}

TEST(GaSearch, BadOptionsAreRefused) {
  GaOptions o;
  o.speciesSize = 1;
  EXPECT_FALSE(o.validate().empty());
  EXPECT_THROW(ssrmSearch([](const Eigen::VectorXd&) { return 1.0; }, {Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1)}, GaOptions{}),
               spud::InputError);
}
