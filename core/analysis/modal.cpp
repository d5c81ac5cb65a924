#include "core/analysis/modal.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "core/model/frame_model.h"
#include "core/util/error.h"

namespace spud {

Eigen::VectorXd ModalResult::frequencyHz() const { return omega / (2.0 * std::numbers::pi); }

namespace {
std::string label(const std::function<std::string(int)>& f, Eigen::Index i) {
  return f ? f(static_cast<int>(i)) : "DOF " + std::to_string(i);
}
// True when K has a pivot below 1e-11 of its DOF's diagonal entry in a pivoted LDL^T: a
// mechanism's pivot is rounding (~eps times the diagonal), while a soft real mode of a fine
// mesh keeps pivots of order (h / L)^3 of the element stiffness.
bool singularStiffness(const Eigen::MatrixXd& K) {
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(K);
  if (ldlt.info() != Eigen::Success) return true;
  const Eigen::VectorXd diag = ldlt.transpositionsP() * K.diagonal();
  const Eigen::VectorXd& D = ldlt.vectorD();
  for (Eigen::Index i = 0; i < D.size(); ++i)
    if (!(D[i] > 1e-11 * std::abs(diag[i]))) return true;
  return false;
}

// The eigenvalues carry an absolute error of about eps * lambda_max, so a mode below
// 1e-12 lambda_max may be zero. A fine mesh puts a real soft mode there too (the highest
// element modes grow like 1/h^4: the 1:210 rig's 8.8 Hz sway mode sits at 6e-13 lambda_max
// with 4 mm elements), so such a mode is a mechanism only when K itself has a zero pivot.
// A zero or negative eigenvalue is a mechanism or a buckled structure.
bool mechanismOrBuckled(const Eigen::VectorXd& lambda, const Eigen::MatrixXd& K) {
  return lambda[0] <= 1e-12 * lambda.cwiseAbs().maxCoeff() && (lambda[0] <= 0.0 || singularStiffness(K));
}

// Solves (T - mu I) x = b in place for the symmetric tridiagonal T (diagonal d,
// subdiagonal e) by Gaussian elimination with partial pivoting (LAPACK's dgttrf and
// dgtts2). A zero pivot, which mu at an eigenvalue can give, is replaced by a tiny one:
// inverse iteration wants the near-singular solve.
void solveShiftedTridiagonal(const Eigen::VectorXd& d, const Eigen::VectorXd& e, double mu, Eigen::VectorXd& b) {
  const Eigen::Index n = d.size();
  Eigen::VectorXd dd = d.array() - mu, dl = e, du = e, du2 = Eigen::VectorXd::Zero(std::max<Eigen::Index>(n - 2, 0));
  std::vector<char> swapped(static_cast<size_t>(n), 0);
  const double tiny = std::numeric_limits<double>::epsilon() * std::max(1.0, d.cwiseAbs().maxCoeff() + 2.0 * e.cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    if (std::abs(dd[i]) >= std::abs(dl[i])) {
      if (dd[i] == 0.0) dd[i] = tiny;
      const double f = dl[i] / dd[i];
      dl[i] = f;
      dd[i + 1] -= f * du[i];
    } else {
      const double f = dd[i] / dl[i];
      dd[i] = dl[i];
      dl[i] = f;
      const double t = du[i];
      du[i] = dd[i + 1];
      dd[i + 1] = t - f * dd[i + 1];
      if (i + 2 < n) du2[i] = du[i + 1], du[i + 1] = -f * du[i + 1];
      swapped[static_cast<size_t>(i)] = 1;
    }
  }
  if (dd[n - 1] == 0.0) dd[n - 1] = tiny;
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    if (swapped[static_cast<size_t>(i)]) std::swap(b[i], b[i + 1]);
    b[i + 1] -= dl[i] * b[i];
  }
  b[n - 1] /= dd[n - 1];
  if (n > 1) b[n - 2] = (b[n - 2] - du[n - 2] * b[n - 1]) / dd[n - 2];
  for (Eigen::Index i = n - 3; i >= 0; --i) b[i] = (b[i] - du[i] * b[i + 1] - du2[i] * b[i + 2]) / dd[i];
}

}  // namespace

ModalResult modalAnalysis(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M,
                          const std::function<std::string(int)>& dofLabel) {
  const Eigen::Index n = K.rows();
  if (n == 0) throw NumericalError("the model has no free degree of freedom (every DOF is restrained)");
  if (!K.allFinite() || !M.allFinite()) throw NumericalError("the model's matrices contain NaN or infinite entries");
  Eigen::LLT<Eigen::MatrixXd> mllt(M);
  if (mllt.info() != Eigen::Success) {
    Eigen::Index worst = 0;
    M.diagonal().minCoeff(&worst);
    throw NumericalError("the mass matrix is not positive definite: " + label(dofLabel, worst) +
                         " has no mass or inertia (add a lumped mass or restrain it)");
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (es.info() != Eigen::Success) throw NumericalError("the eigenvalue solver did not converge");
  const Eigen::VectorXd lambda = es.eigenvalues();
  const double scale = lambda.cwiseAbs().maxCoeff();
  // Report the DOF that moves most in the zero or negative mode.
  if (mechanismOrBuckled(lambda, K)) {
    Eigen::Index worst = 0;
    es.eigenvectors().col(0).cwiseAbs().maxCoeff(&worst);
    std::ostringstream m;
    if (lambda[0] < -1e-12 * scale)
      m << "the stiffness matrix is not positive definite (omega^2 = " << lambda[0]
        << "): the axial load exceeds the buckling load or a spring is negative; the instability moves "
        << label(dofLabel, worst);
    else
      m << "the structure is a mechanism (a zero-frequency mode moves " << label(dofLabel, worst)
        << "): check rig.legs[].support and rig.legs[].joints; a free structure cannot be analysed";
    throw NumericalError(m.str());
  }
  ModalResult r;
  r.omega = lambda.cwiseSqrt();
  r.phi = es.eigenvectors();
  return r;
}

ModalResult modalAnalysis(const FrameModel& model) {
  const auto label = [&](int i) { return model.dofLabel(i); };
  try {
    return modalAnalysis(model.K(), model.M(), label);
  } catch (const NumericalError&) {
    // Tell a mechanism (singular without the P-delta terms) from buckling (the axial
    // load alone makes K indefinite): both fail above, for different reasons.
    if (model.Kg().cwiseAbs().maxCoeff() == 0.0) throw;
    modalAnalysis(model.K() - model.Kg(), model.M(), label);  // throws the mechanism message
    throw;
  }
}

Eigen::VectorXd naturalFrequencies(const FrameModel& model) {
  return selectedModes(model, [](const Eigen::VectorXd&) { return std::vector<Eigen::Index>{}; }).omega;
}

SelectedModes selectedModes(const FrameModel& model, const std::function<std::vector<Eigen::Index>(const Eigen::VectorXd& omega)>& pick) {
  const Eigen::MatrixXd &K = model.K(), &M = model.M();
  const Eigen::Index n = K.rows();
  // modalAnalysis says what is wrong with a model this solve cannot take.
  const auto fail = [&] {
    modalAnalysis(model);
    throw NumericalError("the eigenvalue solver did not converge");
  };
  if (n == 0 || !K.allFinite() || !M.allFinite()) fail();
  // GeneralizedSelfAdjointEigenSolver's steps without its vectors, so that the eigenvalues
  // are modalAnalysis's bit for bit (the tridiagonal QR steps act on them alike with or
  // without the vectors' rotations): C = L^-1 K L^-T with M = L L^T, scaled to [-1, 1],
  // reduced to tridiagonal T = Q^T C Q, and T's eigenvalues.
  const Eigen::LLT<Eigen::MatrixXd> cholM(M);
  if (cholM.info() != Eigen::Success) fail();
  Eigen::MatrixXd C = K.selfadjointView<Eigen::Lower>();
  cholM.matrixL().solveInPlace<Eigen::OnTheLeft>(C);
  cholM.matrixU().solveInPlace<Eigen::OnTheRight>(C);
  Eigen::MatrixXd lower = C.triangularView<Eigen::Lower>();
  double scale = lower.cwiseAbs().maxCoeff();
  if (scale == 0.0) scale = 1.0;
  lower.triangularView<Eigen::Lower>() /= scale;
  const Eigen::Tridiagonalization<Eigen::MatrixXd> tri(lower);
  const Eigen::VectorXd d = tri.diagonal(), e = tri.subDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
  es.computeFromTridiagonal(d, e, Eigen::EigenvaluesOnly);
  if (es.info() != Eigen::Success) fail();
  const Eigen::VectorXd lambda = es.eigenvalues() * scale;
  if (mechanismOrBuckled(lambda, K)) fail();

  SelectedModes out;
  out.omega = lambda.cwiseSqrt();
  out.selected = pick(out.omega);
  std::sort(out.selected.begin(), out.selected.end());
  out.selected.erase(std::unique(out.selected.begin(), out.selected.end()), out.selected.end());
  if (!out.selected.empty() && (out.selected.front() < 0 || out.selected.back() >= n)) throw std::out_of_range("selectedModes: a mode index beyond the model's modes");
  out.phi.resize(n, static_cast<Eigen::Index>(out.selected.size()));
  for (size_t j = 0; j < out.selected.size(); ++j) {
    // Two steps of inverse iteration at the eigenvalue: the first already leaves only the
    // mode and its nearest neighbours' rounding, the second removes that.
    const double mu = lambda[out.selected[j]] / scale;
    Eigen::VectorXd z = Eigen::VectorXd::Ones(n);
    for (int step = 0; step < 2; ++step) {
      solveShiftedTridiagonal(d, e, mu, z);
      z.normalize();
    }
    Eigen::VectorXd y = tri.matrixQ() * z;
    cholM.matrixU().solveInPlace(y);  // phi = L^-T y: unit y gives phi^T M phi = 1
    out.phi.col(static_cast<Eigen::Index>(j)) = y;
  }
  return out;
}

}  // namespace spud
