#include "tools/virtual_lab/modal_integrator.h"

#include <unsupported/Eigen/MatrixFunctions>
#include <cmath>

#include "core/util/error.h"

namespace spud::vlab {

ModalIntegrator::ModalIntegrator(const TruthModel& t, double h, const Eigen::VectorXd& load,
                                 std::vector<FrictionPivot> friction)
    : h_(h), phi_(t.phi), friction_(std::move(friction)) {
  if (!(h > 0)) throw Error("virtual lab: the internal step must be positive");
  const Eigen::Index n = t.omega.size();
  w2_ = t.omega.array().square();
  c_ = t.modalC.array();
  p11_.resize(n), p12_.resize(n), p21_.resize(n), p22_.resize(n);
  g1u_.resize(n), g1v_.resize(n), g2u_.resize(n), g2v_.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    // In the balanced state (omega q, q'): A = [[0, omega], [-omega, -c]] is nearly normal.
    // In (q, q') its off-diagonal entries h and omega^2 h differ by up to 1e20 on the fine
    // mesh, and the exponential's scaling and squaring then loses everything for the stiff
    // overdamped modes (mesh_refinement 8: |Phi| ~ 1e46, NaN records; the default mesh:
    // entries of the highest modes 75% wrong, the in-band modes' 5e-11).
    const double s = std::sqrt(w2_[k]);
    Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
    a(0, 1) = s * h;
    a(1, 0) = -s * h;
    a(1, 1) = -c_[k] * h;
    a(1, 2) = h;  // b h with b = [0, 1]
    a(2, 3) = 1.0;
    const Eigen::Matrix4d e = a.exp();
    // Back to (q, q'): Phi = D^-1 Phi~ D, G = D^-1 G~ with D = diag(omega, 1).
    p11_[k] = e(0, 0), p12_[k] = e(0, 1) / s, p21_[k] = e(1, 0) * s, p22_[k] = e(1, 1);
    g1u_[k] = e(0, 2) / s, g1v_[k] = e(1, 2), g2u_[k] = e(0, 3) / s, g2v_[k] = e(1, 3);
    // A damped mode decays: both eigenvalues of Phi~ inside the unit circle.
    const double tr = e(0, 0) + e(1, 1), det = e(0, 0) * e(1, 1) - e(0, 1) * e(1, 0);
    if (!e.allFinite() || !(std::abs(det) <= 1.0 + 1e-9 && std::abs(tr) <= 1.0 + det + 1e-9))
      throw NumericalError("virtual lab: mode " + std::to_string(k + 1) + " (" + std::to_string(s) +
                           " rad/s) cannot be discretised at the step " + std::to_string(h) + " s");
  }
  load_ = (t.phi.transpose() * load).array();
  for (const FrictionPivot& p : friction_) {
    Eigen::ArrayXd s = (t.phi.transpose() * p.row.transpose()).array();
    frictionGain_.push_back((s.square() * g2v_).sum());
    frictionModal_.push_back(std::move(s));
  }
}

Eigen::MatrixXd ModalIntegrator::run(const Eigen::VectorXd& f, const std::vector<OutputRow>& outputs,
                                     Eigen::MatrixXd* frictionMoments) const {
  const Eigen::Index n = w2_.size(), N = f.size(), nout = static_cast<Eigen::Index>(outputs.size());
  // Outputs in modal coordinates, one matrix per derivative.
  Eigen::MatrixXd L[3];
  bool used[3] = {false, false, false};
  for (auto& l : L) l = Eigen::MatrixXd::Zero(nout, n);
  for (Eigen::Index i = 0; i < nout; ++i) {
    const int d = static_cast<int>(outputs[i].derivative);
    L[d].row(i) = outputs[i].row * phi_;
    used[d] = true;
  }
  const std::size_t nf = friction_.size();
  Eigen::MatrixXd y(nout, N);
  if (frictionMoments) frictionMoments->setZero(static_cast<Eigen::Index>(nf), N);
  Eigen::ArrayXd q = Eigen::ArrayXd::Zero(n), v = Eigen::ArrayXd::Zero(n), qn(n), vn(n), modalForce(n);
  std::vector<double> moment(nf, 0.0);
  for (Eigen::Index s = 0; s < N; ++s) {
    // Modal force at this instant (external + friction), then the outputs.
    modalForce = load_ * f[s];
    for (std::size_t p = 0; p < nf; ++p) modalForce += frictionModal_[p] * moment[p];
    if (used[0]) y.col(s) = L[0] * q.matrix();
    else y.col(s).setZero();
    if (used[1]) y.col(s) += L[1] * v.matrix();
    if (used[2]) y.col(s) += L[2] * (modalForce - c_ * v - w2_ * q).matrix();
    if (frictionMoments)
      for (std::size_t p = 0; p < nf; ++p) (*frictionMoments)(static_cast<Eigen::Index>(p), s) = moment[p];
    if (s + 1 == N) break;
    // Step: external force piecewise linear, friction moment held, then its increment.
    const double f0 = f[s], df = f[s + 1] - f[s];
    Eigen::ArrayXd in0 = load_ * f0, din = load_ * df;
    for (std::size_t p = 0; p < nf; ++p) in0 += frictionModal_[p] * moment[p];
    qn = p11_ * q + p12_ * v + g1u_ * in0 + g2u_ * din;
    vn = p21_ * q + p22_ * v + g1v_ * in0 + g2v_ * din;
    for (std::size_t p = 0; p < nf; ++p) {
      const double mc = friction_[p].moment, g = frictionGain_[p];
      const double v0 = (frictionModal_[p] * vn).sum();
      const double mk = moment[p];
      double m1;
      if (v0 + g * (-mc - mk) > 0.0) m1 = -mc;       // slipping forward
      else if (v0 + g * (mc - mk) < 0.0) m1 = mc;    // slipping backward
      else m1 = mk - v0 / g;                         // sticking
      const double dm = m1 - mk;
      qn += g2u_ * frictionModal_[p] * dm;
      vn += g2v_ * frictionModal_[p] * dm;
      moment[p] = m1;
    }
    q.swap(qn);
    v.swap(vn);
  }
  return y;
}

}  // namespace spud::vlab
