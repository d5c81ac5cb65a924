// Issue 11: the secular-equation eigensolver of D + k z z^T against Eigen's dense
// symmetric eigensolver, on random, graded (the rig's spread of modal stiffness) and
// deflating problems.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "core/identification/rank_one_eigen.h"
#include "core/util/error.h"

using spud::ident::rankOneUpdateEigen;

namespace {

// Backward-stable accuracy, as any dense solver: eigenvalues to eps |A| of the dense
// solver's, residual |A V - V Lambda| and orthogonality to rounding, values ascending.
::testing::AssertionResult areEigenpairs(const Eigen::VectorXd& d, const Eigen::VectorXd& z, double k) {
  const Eigen::MatrixXd A = Eigen::MatrixXd(d.asDiagonal()) + k * z * z.transpose();
  const auto r = rankOneUpdateEigen(d, z, k);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ref(A);
  const double norm = A.norm();
  const Eigen::Index n = d.size();
  const double valueError = (r.values - ref.eigenvalues()).cwiseAbs().maxCoeff();
  const double residual = (A * r.vectors - r.vectors * r.values.asDiagonal()).norm();
  const double orthogonality = (r.vectors.transpose() * r.vectors - Eigen::MatrixXd::Identity(n, n)).norm();
  auto fail = [&](const char* what, double got, double limit) {
    return ::testing::AssertionFailure() << what << " " << got << " above " << limit << " (n " << n << ", k " << k << ")";
  };
  if (!(valueError < 1e-14 * norm)) return fail("eigenvalue error", valueError, 1e-14 * norm);
  if (!(residual < 1e-13 * norm)) return fail("residual", residual, 1e-13 * norm);
  if (!(orthogonality < 1e-13 * static_cast<double>(n))) return fail("orthogonality error", orthogonality, 1e-13 * static_cast<double>(n));
  for (Eigen::Index i = 1; i < n; ++i)
    if (r.values[i - 1] > r.values[i]) return ::testing::AssertionFailure() << "eigenvalues not ascending at " << i;
  return ::testing::AssertionSuccess();
}

}  // namespace

TEST(RankOneEigen, RandomProblemsMatchTheDenseSolver) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n : {1, 2, 5, 16, 40}) {
    Eigen::VectorXd d(n), z(n);
    double at = 0.0;
    for (int j = 0; j < n; ++j) d[j] = (at += 0.01 + std::abs(u(rng)));
    for (int j = 0; j < n; ++j) z[j] = u(rng);
    for (double k : {1e-6, 0.3, 1.0, 1e4}) EXPECT_TRUE(areEigenpairs(d, z, k));
  }
}

TEST(RankOneEigen, GradedLikeTheRigsModes) {
  // Modal stiffness (2 pi f)^2 from 100 Hz to 50 kHz, growing like a beam's (f ~ mode^2),
  // and a pivot spring from a fraction of the lowest mode to far above it. The lowest
  // eigenvalue must agree with its vector's Rayleigh quotient to 1e-10 of itself (measured
  // 2.5e-12 at k = 1e9, where rounding of |A| alone, eps |A| / lambda_0, is 6e-11).
  const int n = 16;
  Eigen::VectorXd d(n), z(n);
  for (int j = 0; j < n; ++j) d[j] = std::pow(2 * M_PI * 100.0 * (j + 1) * (j + 1), 2);
  for (int j = 0; j < n; ++j) z[j] = (j % 2 ? -1.0 : 1.0) * 30.0 / (j + 1);
  for (double k : {1e3, 1e5, 1e7, 1e9}) {
    EXPECT_TRUE(areEigenpairs(d, z, k));
    const auto r = rankOneUpdateEigen(d, z, k);
    const Eigen::MatrixXd A = Eigen::MatrixXd(d.asDiagonal()) + k * z * z.transpose();
    // Rayleigh quotient of each vector: relative accuracy of the lowest eigenvalue.
    const double rq = r.vectors.col(0).dot(A * r.vectors.col(0));
    EXPECT_NEAR(r.values[0], rq, 1e-10 * r.values[0]) << k;
  }
}

TEST(RankOneEigen, ComponentsAtRoundingLevelDeflate) {
  Eigen::VectorXd d(5), z(5);
  d << 1.0, 2.0, 3.0, 4.0, 5.0;
  z << 0.5, 0.0, -0.7, 1e-30, 0.2;
  EXPECT_TRUE(areEigenpairs(d, z, 2.0));
  const auto r = rankOneUpdateEigen(d, z, 2.0);
  // d_2 = 2 and d_4 = 4 stay eigenvalues with their unit vectors.
  int found = 0;
  for (Eigen::Index i = 0; i < 5; ++i)
    if (r.values[i] == 2.0 || r.values[i] == 4.0) {
      ++found;
      EXPECT_NEAR(r.vectors.col(i).cwiseAbs().maxCoeff(), 1.0, 1e-15);
    }
  EXPECT_EQ(found, 2);
}

TEST(RankOneEigen, RefusesWhatItCannotSolve) {
  Eigen::VectorXd d(3), z(3);
  d << 1.0, 2.0, 3.0;
  z << 1.0, 1.0, 1.0;
  EXPECT_THROW(rankOneUpdateEigen(d, z, 0.0), spud::NumericalError);
  EXPECT_THROW(rankOneUpdateEigen(d, z, -1.0), spud::NumericalError);
  EXPECT_THROW(rankOneUpdateEigen(d, z, std::numeric_limits<double>::infinity()), spud::NumericalError);
  d << 1.0, 1.0, 3.0;
  EXPECT_THROW(rankOneUpdateEigen(d, z, 1.0), spud::NumericalError);
}
