// Issue 6: the library optimisers (pagmo CMA-ES and DE) behind the same interface as SSRM:
// they find an optimum, stay inside the limits, reproduce with a seed, keep SSRM's
// progress stream and cancel, use the seed individuals, and identify a noise-free record.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "core/identification/ga/global_search.h"
#include "core/util/error.h"
#include "ident_fixture.h"

using namespace spud::ident;

namespace {

const Eigen::Vector3d kOptimum(0.31, 0.77, 0.12);
const Limits kUnit{Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(3)};

GaOptions smallBudget() {
  GaOptions o;
  o.runs = 2;
  o.generations = 50;  // 2 x 50 generations of 30: 3000 evaluations
  o.seed = 4;
  return o;
}

}  // namespace

TEST(LibraryOptimizers, FindASmoothOptimumInsideTheLimitsAndReproduce) {
  for (Optimizer which : {Optimizer::Cmaes, Optimizer::De}) {
    bool outside = false;
    const FitnessFn f = [&](const Eigen::VectorXd& x) {
      outside = outside || (x.array() < 0.0).any() || (x.array() > 1.0).any();
      return 1.0 / (1e-9 + (x - kOptimum).squaredNorm());
    };
    const GaOptions o = smallBudget();
    const GaResult a = globalSearch(which, f, kUnit, o), b = globalSearch(which, f, kUnit, o);
    std::cout << "[library] " << optimizerName(which) << ": " << a.evaluations << " evaluations, distance to the optimum "
              << (a.best - kOptimum).norm() << "\n";
    EXPECT_FALSE(outside) << optimizerName(which);
    EXPECT_EQ(a.best, b.best) << optimizerName(which);
    EXPECT_EQ(a.evaluations, b.evaluations);
    EXPECT_LE(a.evaluations, 3000);
    EXPECT_LT((a.best - kOptimum).norm(), 1e-3) << optimizerName(which);
    EXPECT_DOUBLE_EQ(a.bestFitness, f(a.best));
    GaOptions other = o;
    other.seed = 5;
    EXPECT_NE(globalSearch(which, f, kUnit, other).best, a.best) << "the seed must matter";
  }
}

TEST(LibraryOptimizers, ReportEveryGenerationAndCancelWithinOne) {
  const FitnessFn f = [](const Eigen::VectorXd& x) { return 1.0 / (1.0 + (x - kOptimum).squaredNorm()); };
  for (Optimizer which : {Optimizer::Cmaes, Optimizer::De}) {
    std::vector<GenerationReport> seen;
    const GaResult r = globalSearch(which, f, kUnit, smallBudget(), [&](const GenerationReport& g) {
      seen.push_back(g);
      return seen.size() < 5;
    });
    EXPECT_TRUE(r.cancelled);
    ASSERT_EQ(seen.size(), 5u);
    for (size_t i = 0; i < seen.size(); ++i) {
      EXPECT_EQ(seen[i].generation, static_cast<int>(i) + 1);
      EXPECT_EQ(seen[i].evaluations, 30L * (static_cast<long>(i) + 2));  // the initial population, then one per generation
      if (i > 0) {
        EXPECT_GE(seen[i].bestFitness, seen[i - 1].bestFitness);  // the best so far never worsens
      }
      EXPECT_LE(seen[i].meanFitness, seen[i].bestFitness);
    }
    EXPECT_EQ(r.evaluations, seen.back().evaluations);
    EXPECT_EQ(r.best, seen.back().best);
  }
}

TEST(LibraryOptimizers, StartFromTheSeedIndividualsAndSurviveUnevaluablePoints) {
  // The model refuses a third of the box (as it refuses a negative damping).
  const FitnessFn f = [](const Eigen::VectorXd& x) {
    if (x[0] < 0.3) throw spud::NumericalError("refused");
    return 1.0 / (1e-9 + (x - kOptimum).squaredNorm());
  };
  for (Optimizer which : {Optimizer::Cmaes, Optimizer::De}) {
    double firstBest = 0.0;
    globalSearch(which, f, kUnit, smallBudget(), [&](const GenerationReport& g) {
      firstBest = g.bestFitness;
      return false;
    }, {kOptimum});
    EXPECT_DOUBLE_EQ(firstBest, f(kOptimum)) << optimizerName(which) << ": the seed is in the initial population";
    const GaResult r = globalSearch(which, f, kUnit, smallBudget());
    EXPECT_LT((r.best - kOptimum).norm(), 1e-3) << optimizerName(which);
  }
}

TEST(LibraryOptimizers, NamesRoundTripAndAnUnknownNameIsRefused) {
  for (Optimizer o : {Optimizer::Ssrm, Optimizer::Cmaes, Optimizer::De}) EXPECT_EQ(optimizerFromName(optimizerName(o)), o);
  EXPECT_THROW(optimizerFromName("pso"), spud::InputError);
}

TEST(LibraryOptimizers, IdentifyANoiseFreeRecordInTheFrequencyDomain) {
  const auto& c = spud::test::lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord rec = c.record(7);
  const std::vector<Unknown> unk = {{"support_kr", 275.0, 1100.0}, {"alpha", 0.0, 20.0}, {"beta", 0.0, 2e-5}};
  IdentifyOptions o;
  o.domain = Domain::Frequency;
  o.objective.skipSeconds = 1.0;
  o.ga.runs = 2;
  o.ga.generations = 40;
  o.polish = false;  // the optimiser's own result
  for (Optimizer which : {Optimizer::Cmaes, Optimizer::De}) {
    o.optimizer = which;
    const RecordIdentification r = identifyRecord(model, rec, c.truth, unk, o);
    const double err = std::abs(r.parameters.supportKr - c.truth.supportKr) / c.truth.supportKr;
    std::cout << "[library] " << optimizerName(which) << " frequency domain: support_kr " << r.parameters.supportKr << " (error "
              << 100 * err << "%) after " << r.evaluations << " evaluations\n";
    EXPECT_LT(err, 0.005) << optimizerName(which);
  }
}
