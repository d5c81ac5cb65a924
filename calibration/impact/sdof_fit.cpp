#include "calibration/impact/sdof_fit.h"

#include <ceres/ceres.h>

#include <cmath>
#include <numbers>

#include "core/util/error.h"

namespace spud::cal {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Parameters: p[0] = f_d (Hz), p[1] = sigma (1/s), p[2] = A / aScale, p[3..4] = C.
// A is real: a magnitude-only fit cannot see a common phase of A and C (it shows only
// through the small negative-frequency term); left free, that phase is a near-flat valley
// in which Levenberg-Marquardt crawled to its iteration limit.
struct SpectrumMagnitude {
  double omega, measured, fs, aScale;
  template <typename T>
  bool operator()(const T* const p, T* r) const {
    const T r0 = exp(-p[1] / fs);
    const T wd = kTwoPi * p[0];
    // 1 / (1 - r0 e^{i th}) = (1 - r0 cos th + i r0 sin th) / |1 - r0 e^{i th}|^2
    auto term = [&](const T& th, T& re, T& im) {
      const T c = r0 * cos(th), s = r0 * sin(th);
      const T den = (T(1.0) - c) * (T(1.0) - c) + s * s;
      re = (T(1.0) - c) / den;
      im = s / den;
    };
    T ur, ui, vr, vi;
    term((wd - omega) / fs, ur, ui);
    term((-wd - omega) / fs, vr, vi);
    const T ar = p[2] * aScale, ai = T(0.0);
    // A u + conj(A) v + C
    const T re = ar * ur - ai * ui + ar * vr + ai * vi + p[3];
    const T im = ar * ui + ai * ur + ar * vi - ai * vr + p[4];
    r[0] = sqrt(re * re + im * im + T(1e-30)) - measured;
    return true;
  }
};

}  // namespace

SdofFitSummary fitSdofSpectrum(const Eigen::Ref<const Eigen::VectorXcd>& X, const SdofFitOptions& o) {
  if (!(o.sampleRate > 0.0) || !(o.df > 0.0) || o.kLow < 0 || o.kHigh >= X.size() || o.kHigh - o.kLow + 1 < 7)
    throw InputError("SDOF fit", "needs a positive sample rate and line spacing and a band of at least 7 lines inside "
                                 "the spectrum; got lines " + std::to_string(o.kLow) + ".." + std::to_string(o.kHigh));
  const double scale = X.segment(o.kLow, o.kHigh - o.kLow + 1).cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) throw NumericalError("SDOF fit: the spectrum is zero in the band");

  const double sigma0 = std::max(o.zetaInit, 1e-4) * kTwoPi * o.fInit;
  const double aScale = sigma0 / o.sampleRate;  // |A| ~ peak x (1 - r0)
  double p[5] = {o.fInit, sigma0, 1.0, 0.0, 0.0};
  ceres::Problem problem;
  for (Eigen::Index k = o.kLow; k <= o.kHigh; ++k) {
    auto* cost = new ceres::AutoDiffCostFunction<SpectrumMagnitude, 1, 5>(
        new SpectrumMagnitude{kTwoPi * k * o.df, std::abs(X[k]) / scale, o.sampleRate, aScale});
    problem.AddResidualBlock(cost, nullptr, p);
  }
  problem.SetParameterLowerBound(p, 1, 1e-6);
  problem.SetParameterLowerBound(p, 0, o.kLow * o.df);
  problem.SetParameterUpperBound(p, 0, o.kHigh * o.df);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 100;
  so.function_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  ceres::Solver::Summary ss;
  ceres::Solve(so, &problem, &ss);

  SdofFitSummary s;
  s.converged = ss.IsSolutionUsable() && ss.termination_type == ceres::CONVERGENCE;
  s.message = ss.BriefReport();
  s.dampedFrequency = p[0];
  s.decayRate = p[1];
  const double wd = kTwoPi * p[0];
  const double wn = std::sqrt(wd * wd + p[1] * p[1]);
  s.naturalFrequency = wn / kTwoPi;
  s.dampingRatio = p[1] / wn;
  s.amplitude = std::abs(p[2]) * aScale * scale;
  s.rmsResidual = std::sqrt(2.0 * ss.final_cost / static_cast<double>(o.kHigh - o.kLow + 1));

  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = -1;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> blocks{{p, p}};
  if (s.converged && cov.Compute(blocks, &problem)) {
    double C[25];
    cov.GetCovarianceBlock(p, p, C);
    const int dof = static_cast<int>(o.kHigh - o.kLow + 1) - 5;
    const double s2 = dof > 0 ? 2.0 * ss.final_cost / dof : 0.0;
    s.frequencyStdError = std::sqrt(std::max(C[0] * s2 * std::max(1, o.zeroPadFactor), 0.0));
    s.dampingStdError = std::sqrt(std::max(C[6] * s2 * std::max(1, o.zeroPadFactor), 0.0)) / wn;  // zeta = sigma / wn
  }
  return s;
}

}  // namespace spud::cal
