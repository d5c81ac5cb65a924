#pragma once
// Eigenpairs of a diagonal matrix plus a positive rank-one term, D + k z z^T (k > 0): the
// reduced substructure's stiffness in the basis of its kr = 0 modes, where only the pivot
// spring k varies. The eigenvalues are the roots of the secular equation
//   f(lambda) = 1 + k sum_j z_j^2 / (d_j - lambda) = 0,
// one in each gap (d_i, d_i+1) and the last in (d_n, d_n + k |z|^2); the eigenvector of
// lambda_i is (D - lambda_i)^-1 z, normalised (Golub 1973; Bunch, Nielsen & Sorensen 1978).
// Each root is found relative to its nearer pole, so that d_j - lambda_i is formed without
// cancellation, and z is recomputed from the roots (Gu & Eisenstat 1994) so that the
// eigenvectors are orthogonal to rounding. O(n^2) per solve instead of the O(n^3) of a
// dense eigensolver (compared with Eigen's in rank_one_eigen_test).
#include <Eigen/Core>

namespace spud::ident {

struct RankOneEigen {
  Eigen::VectorXd values;   // ascending
  Eigen::MatrixXd vectors;  // orthonormal columns, in the order of `values`
};

// `d` strictly ascending (distinct), k > 0 and finite. Components of z at rounding level
// relative to |z| deflate: that d_j is an eigenvalue with eigenvector e_j.
RankOneEigen rankOneUpdateEigen(const Eigen::VectorXd& d, const Eigen::VectorXd& z, double k);

}  // namespace spud::ident
