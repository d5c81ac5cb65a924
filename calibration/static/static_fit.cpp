#include "calibration/static/static_fit.h"

#include <ceres/ceres.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "calibration/stats/distributions.h"
#include "core/util/error.h"

namespace spud::cal {
namespace {

// One residual r = y - (k x + b + c x^3) on scaled data; the parameter blocks are
// [k], [k, b], [k, c] or [k, b, c] (size 1 each) in that order.
class LineResidual : public ceres::CostFunction {
 public:
  LineResidual(double x, double y, bool offset, bool cubic) : x_(x), y_(y), offset_(offset), cubic_(cubic) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign(1 + offset + cubic, 1);
  }
  bool Evaluate(double const* const* p, double* r, double** J) const override {
    int i = 0;
    const double k = p[i++][0];
    const double b = offset_ ? p[i++][0] : 0.0;
    const double c = cubic_ ? p[i++][0] : 0.0;
    const double x3 = x_ * x_ * x_;
    r[0] = y_ - (k * x_ + b + c * x3);
    if (J) {
      i = 0;
      if (J[i]) J[i][0] = -x_;
      ++i;
      if (offset_) {
        if (J[i]) J[i][0] = -1.0;
        ++i;
      }
      if (cubic_ && J[i]) J[i][0] = -x3;
    }
    return true;
  }

 private:
  double x_, y_;
  bool offset_, cubic_;
};

Eigen::MatrixXd design(const Eigen::VectorXd& x, const StaticFitOptions& o) {
  Eigen::MatrixXd A(x.size(), o.parameters());
  int j = 0;
  A.col(j++) = x;
  if (o.offset) A.col(j++).setOnes();
  if (o.cubic) A.col(j++) = x.array().cube().matrix();
  return A;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

const char* toString(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::Huber: return "huber";
    case RobustLoss::Cauchy: return "cauchy";
    default: return "none";
  }
}

RobustLoss robustLossFromString(const std::string& name, const std::string& where) {
  if (name == "none") return RobustLoss::None;
  if (name == "huber") return RobustLoss::Huber;
  if (name == "cauchy") return RobustLoss::Cauchy;
  throw InputError(where, "unknown robust loss '" + name + "' (expected none, huber or cauchy)");
}

bool StaticFitOptions::IsValid(std::string* error) const {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    if (error) *error = "StaticFitOptions::confidence = " + std::to_string(confidence) + " must be in (0, 1)";
    return false;
  }
  if (!std::isfinite(lossScale)) {
    if (error) *error = "StaticFitOptions::lossScale must be finite (<= 0 for automatic)";
    return false;
  }
  return true;
}

StaticFitSummary fitStatic(const Eigen::Ref<const Eigen::VectorXd>& xIn, const Eigen::Ref<const Eigen::VectorXd>& yIn,
                           const StaticFitOptions& o, const std::string& where) {
  std::string why;
  if (!o.IsValid(&why)) throw InputError(where, why);
  const int n = static_cast<int>(xIn.size()), p = o.parameters();
  if (yIn.size() != n) throw InputError(where, "x and y differ in length");
  if (!xIn.allFinite() || !yIn.allFinite()) throw InputError(where, "the data hold a non-finite value");
  if (n <= p)
    throw InputError(where, std::to_string(n) + " point" + (n == 1 ? "" : "s") + " cannot fit " + std::to_string(p) +
                                " parameter" + (p == 1 ? "" : "s") + " with a standard error: need at least " +
                                std::to_string(p + 1));

  // Scale both axes to O(1) so that Ceres' tolerances and the covariance's condition
  // test mean the same thing for N m/rad and N/m.
  const double sx = xIn.cwiseAbs().maxCoeff(), sy = yIn.cwiseAbs().maxCoeff();
  if (!(sx > 0.0) || !(sy > 0.0)) throw NumericalError(where + ": all x or all y are zero; no slope can be fitted");
  const Eigen::VectorXd x = xIn / sx, y = yIn / sy;

  // Ordinary least squares: the starting point, and the residuals that set the
  // automatic robust scale.
  const Eigen::MatrixXd A = design(x, o);
  Eigen::VectorXd theta = A.colPivHouseholderQr().solve(y);
  if (A.colPivHouseholderQr().rank() < p)
    throw NumericalError(where + ": the x values cannot separate the " + std::to_string(p) + " parameters (rank " +
                         std::to_string(A.colPivHouseholderQr().rank()) + ")");

  double scale = 0.0;
  if (o.loss != RobustLoss::None) {
    if (o.lossScale > 0.0) {
      scale = o.lossScale / sy;
    } else {
      const Eigen::VectorXd r0 = y - A * theta;
      std::vector<double> ab(r0.size());
      for (int i = 0; i < n; ++i) ab[i] = std::abs(r0[i]);
      double sigma = 1.4826 * median(ab);
      if (!(sigma > 1e-12)) sigma = std::max(std::sqrt(r0.squaredNorm() / (n - p)), 1e-12);
      scale = (o.loss == RobustLoss::Huber ? 1.345 : 2.385) * sigma;
    }
  }

  std::vector<double> params(theta.data(), theta.data() + p);
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  std::vector<double*> blocks;
  for (int j = 0; j < p; ++j) blocks.push_back(&params[j]);
  // One loss object per residual: Ceres takes ownership of each.
  for (int i = 0; i < n; ++i) {
    ceres::LossFunction* loss = nullptr;
    if (o.loss == RobustLoss::Huber) loss = new ceres::HuberLoss(scale);
    if (o.loss == RobustLoss::Cauchy) loss = new ceres::CauchyLoss(scale);
    problem.AddResidualBlock(new LineResidual(x[i], y[i], o.offset, o.cubic), loss, blocks);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.function_tolerance = 1e-14;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-14;
  so.max_num_iterations = 200;
  ceres::Solver::Summary ss;
  ceres::Solve(so, &problem, &ss);
  if (!ss.IsSolutionUsable()) throw NumericalError(where + ": the fit failed: " + ss.message);
  // A straight line (or cubic) that is still moving after 200 iterations is not a result.
  if (ss.termination_type == ceres::NO_CONVERGENCE)
    throw NumericalError(where + ": the fit did not converge in " + std::to_string(so.max_num_iterations) + " iterations (" + ss.message + ")");

  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (int a = 0; a < p; ++a)
    for (int b = a; b < p; ++b) pairs.emplace_back(blocks[a], blocks[b]);
  if (!cov.Compute(pairs, &problem))
    throw NumericalError(where + ": the parameter covariance cannot be computed (the fit is rank deficient)");
  Eigen::MatrixXd C(p, p);
  for (int a = 0; a < p; ++a)
    for (int b = a; b < p; ++b) {
      cov.GetCovarianceBlock(blocks[a], blocks[b], &C(a, b));
      C(b, a) = C(a, b);
    }

  StaticFitSummary s;
  s.n = n;
  s.parameters = p;
  s.dof = n - p;
  // ss.final_cost = 1/2 sum rho(r^2) in scaled units.
  const double s2 = 2.0 * ss.final_cost / s.dof;
  C *= s2;
  const double t = tQuantileTwoSided(1.0 - o.confidence, s.dof);
  // Undo the scaling: k = k' sy/sx, b = b' sy, c = c' sy/sx^3.
  const double unscale[3] = {sy / sx, sy, sy / (sx * sx * sx)};
  int j = 0;
  auto take = [&](FitParameter& f, double u) {
    f.value = params[j] * u;
    f.stdError = std::sqrt(std::max(C(j, j), 0.0)) * u;
    f.halfWidth = t * f.stdError;
    ++j;
  };
  take(s.slope, unscale[0]);
  if (o.offset) take(s.offset, unscale[1]);
  if (o.cubic) take(s.cubic, unscale[2]);

  s.fitted = s.slope.value * xIn.array() + s.offset.value + s.cubic.value * xIn.array().cube();
  s.residuals = yIn - s.fitted;
  s.weights = Eigen::VectorXd::Ones(n);
  if (scale > 0.0) {
    for (int i = 0; i < n; ++i) {
      double rho[3];
      const double r = s.residuals[i] / sy;
      if (o.loss == RobustLoss::Huber) ceres::HuberLoss(scale).Evaluate(r * r, rho);
      else ceres::CauchyLoss(scale).Evaluate(r * r, rho);
      s.weights[i] = rho[1];
    }
  }
  s.residualSigma = std::sqrt(s2) * sy;
  s.lossScale = scale * sy;
  s.model = std::string("y = k x") + (o.offset ? " + b" : "") + (o.cubic ? " + c x^3" : "");
  s.ceresReport = ss.BriefReport();
  return s;
}

}  // namespace spud::cal
