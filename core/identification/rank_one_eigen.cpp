#include "core/identification/rank_one_eigen.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "core/util/error.h"

namespace spud::ident {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The root of f in the gap above pole `i` (of m), as an offset tau from its nearer pole
// `origin`: lambda = d[origin] + tau. With delta_j = d_j - d[origin], f(tau) = 1 + k sum_j
// z_j^2 / (delta_j - tau) is increasing between poles; F(tau) = tau f(tau) = tau - k z_o^2
// + k sum_{j != o} z_j^2 tau / (delta_j - tau) has no pole inside the half gap, so Newton on
// F converges quadratically, safeguarded by bisection on the bracket that f's sign keeps.
struct Root {
  Eigen::Index origin;
  double tau;
};

Root secularRoot(const std::vector<double>& d, const std::vector<double>& z2, double k, double zNorm2, Eigen::Index i) {
  const Eigen::Index m = static_cast<Eigen::Index>(d.size());
  auto f = [&](double lambda) {
    double s = 0.0;
    for (Eigen::Index j = 0; j < m; ++j) s += z2[static_cast<size_t>(j)] / (d[static_cast<size_t>(j)] - lambda);
    return 1.0 + k * s;
  };
  Eigen::Index origin = i;
  double a = 0.0, b = 0.0;  // bracket of tau, open at the pole's end
  if (i + 1 < m) {
    const double lo = d[static_cast<size_t>(i)], hi = d[static_cast<size_t>(i + 1)], half = 0.5 * (hi - lo);
    if (f(lo + half) >= 0.0) {
      b = half;
    } else {
      origin = i + 1;
      a = -half;
    }
  } else {
    b = k * zNorm2;  // the last root lies below d_m + k |z|^2
  }
  const double dOrigin = d[static_cast<size_t>(origin)], zo2 = z2[static_cast<size_t>(origin)];
  double tau = 0.5 * (a + b), lastStep = std::numeric_limits<double>::infinity();
  for (int iter = 0; iter < 100; ++iter) {
    double s0 = 0.0, s1 = 0.0;
    for (Eigen::Index j = 0; j < m; ++j) {
      if (j == origin) continue;
      const double delta = d[static_cast<size_t>(j)] - dOrigin, inv = 1.0 / (delta - tau);
      s0 += z2[static_cast<size_t>(j)] * tau * inv;
      s1 += z2[static_cast<size_t>(j)] * delta * inv * inv;
    }
    const double F = tau - k * zo2 + k * s0, dF = 1.0 + k * s1;
    if (F / tau < 0.0) a = tau; else b = tau;  // f = F / tau < 0: the root lies above tau
    // Converged: a Newton step at rounding level of tau (checked before the safeguard, which
    // would take a step that rounds onto the bracket's end for a bisection), or Newton no
    // longer halving its step once close (F's own rounding, ~eps k z_o^2, then sets it).
    const double newton = F / dF;
    if (std::abs(newton) <= 4.0 * kEps * std::abs(tau) || (std::abs(newton) < 1e-9 * std::abs(tau) && std::abs(newton) > 0.5 * lastStep)) {
      tau -= newton;
      break;
    }
    double next = tau - newton;
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    lastStep = std::abs(next - tau);
    tau = next;
    if (b - a <= 4.0 * kEps * std::max(std::abs(a), std::abs(b))) break;
  }
  return {origin, tau};
}

}  // namespace

RankOneEigen rankOneUpdateEigen(const Eigen::VectorXd& dIn, const Eigen::VectorXd& zIn, double k) {
  const Eigen::Index n = dIn.size();
  if (zIn.size() != n) throw NumericalError("rank-one eigen update: d and z differ in length");
  if (!(k > 0.0) || !std::isfinite(k)) throw NumericalError("rank-one eigen update: k must be positive and finite, got " + std::to_string(k));
  for (Eigen::Index j = 1; j < n; ++j)
    if (!(dIn[j] > dIn[j - 1])) throw NumericalError("rank-one eigen update: the diagonal must be strictly ascending");
  RankOneEigen out;
  out.values.resize(n);
  out.vectors = Eigen::MatrixXd::Zero(n, n);
  if (n == 0) return out;
  // Deflation (as LAPACK's dlaed2): a component with k |z_j| |z| below rounding of the
  // matrix's norm leaves d_j an eigenvalue to working accuracy.
  const double zNorm = zIn.norm(), scale = std::max(dIn.cwiseAbs().maxCoeff(), k * zNorm * zNorm);
  const double tol = 8.0 * kEps * scale;
  std::vector<Eigen::Index> live;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (k * std::abs(zIn[j]) * zNorm <= tol) {
      out.values[j] = dIn[j];
      out.vectors(j, j) = 1.0;
    } else {
      live.push_back(j);
    }
  }
  const Eigen::Index m = static_cast<Eigen::Index>(live.size());
  std::vector<double> d(static_cast<size_t>(m)), z2(static_cast<size_t>(m));
  double liveNorm2 = 0.0;
  for (Eigen::Index j = 0; j < m; ++j) {
    d[static_cast<size_t>(j)] = dIn[live[static_cast<size_t>(j)]];
    z2[static_cast<size_t>(j)] = zIn[live[static_cast<size_t>(j)]] * zIn[live[static_cast<size_t>(j)]];
    liveNorm2 += z2[static_cast<size_t>(j)];
  }
  std::vector<Root> roots;
  for (Eigen::Index i = 0; i < m; ++i) roots.push_back(secularRoot(d, z2, k, liveNorm2, i));
  // diff(i, j) = d_j - lambda_i, formed from the root's own origin without cancellation.
  auto diff = [&](Eigen::Index i, Eigen::Index j) {
    const Root& r = roots[static_cast<size_t>(i)];
    return (d[static_cast<size_t>(j)] - d[static_cast<size_t>(r.origin)]) - r.tau;
  };
  // z recomputed from the roots (Gu & Eisenstat): the computed lambda are then the exact
  // eigenvalues of D + k zhat zhat^T, and the vectors below are orthogonal to rounding.
  //   zhat_j^2 = (lambda_j - d_j) / k * prod_{i != j} (lambda_i - d_j) / (d_i - d_j)
  std::vector<double> zhat(static_cast<size_t>(m));
  for (Eigen::Index j = 0; j < m; ++j) {
    double p = -diff(j, j) / k;
    for (Eigen::Index i = 0; i < m; ++i)
      if (i != j) p *= diff(i, j) / (d[static_cast<size_t>(j)] - d[static_cast<size_t>(i)]);
    zhat[static_cast<size_t>(j)] = std::copysign(std::sqrt(std::max(p, 0.0)), zIn[live[static_cast<size_t>(j)]]);
  }
  for (Eigen::Index i = 0; i < m; ++i) {
    const Root& r = roots[static_cast<size_t>(i)];
    const Eigen::Index col = live[static_cast<size_t>(i)];  // any free column; sorted below
    out.values[col] = d[static_cast<size_t>(r.origin)] + r.tau;
    double norm2 = 0.0;
    for (Eigen::Index j = 0; j < m; ++j) {
      const double y = zhat[static_cast<size_t>(j)] / diff(i, j);
      out.vectors(live[static_cast<size_t>(j)], col) = y;
      norm2 += y * y;
    }
    out.vectors.col(col) /= std::sqrt(norm2);
  }
  // Ascending order (deflated values interleave with the roots).
  std::vector<Eigen::Index> idx(static_cast<size_t>(n));
  std::iota(idx.begin(), idx.end(), Eigen::Index{0});
  std::sort(idx.begin(), idx.end(), [&](Eigen::Index x, Eigen::Index y) { return out.values[x] < out.values[y]; });
  RankOneEigen sorted;
  sorted.values.resize(n);
  sorted.vectors.resize(n, n);
  for (Eigen::Index c = 0; c < n; ++c) {
    sorted.values[c] = out.values[idx[static_cast<size_t>(c)]];
    sorted.vectors.col(c) = out.vectors.col(idx[static_cast<size_t>(c)]);
  }
  return sorted;
}

}  // namespace spud::ident
