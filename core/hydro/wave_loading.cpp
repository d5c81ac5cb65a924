#include "core/hydro/wave_loading.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/analysis/frequency_response.h"
#include "core/analysis/modal.h"
#include "core/dsp/fft.h"
#include "core/hydro/wave_kinematics.h"
#include "core/model/beam_element.h"
#include "core/util/error.h"
#include "core/util/rng.h"

namespace spud::hydro {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kTransverse[4] = {1, 2, 4, 5};  // local v1, theta1, v2, theta2 in (u1 v1 t1 u2 v2 t2)

// Wet part {s in [0, L] : y1 + s sin(phi) <= d}; false if dry.
bool wetPart(double y1, double L, double sphi, double d, double& s0, double& s1) {
  if (std::abs(sphi) < 1e-12) {
    s0 = 0.0, s1 = L;
    return y1 < d;
  }
  const double sw = (d - y1) / sphi;  // where the axis crosses the water level
  if (sphi > 0) s0 = 0.0, s1 = std::min(L, sw);
  else s0 = std::max(0.0, sw), s1 = L;
  return s1 - s0 > 1e-12 * L;
}

}  // namespace

WaveLoading::WaveLoading(const FrameModel& model, const SeaState& sea, const WaveLoadingOptions& opt)
    : spectrum_(sea, opt.normalisation) {
  const RigSpec& rig = model.rig();
  if (!rig.water) throw InputError("rig.water", "wave loading needs the water depth and density of the rig");
  depth_ = rig.water->depth;
  rho_ = rig.water->density;
  g_ = opt.gravity;
  if (!(depth_ > 0)) throw InputError("rig.water.depth", "the water depth must be positive");
  if (!(rho_ > 0)) throw InputError("rig.water.density", "the water density must be positive");
  if (!(g_ > 0)) throw InputError("gravity", "gravity must be positive");
  const double wp = spectrum_.omegaPeak();
  wMin_ = opt.omegaMin > 0 ? opt.omegaMin : 0.5 * wp;
  wMax_ = opt.omegaMax > 0 ? opt.omegaMax : 6.0 * wp;
  if (!(wMax_ > wMin_)) throw InputError("omega_max", "the wave band is empty (omega_max <= omega_min)");
  if (opt.lines < 16) throw InputError("lines", "the sigma_U quadrature needs at least 16 lines");
  ndof_ = model.dofCount();

  // Trapezoidal quadrature over the band for sigma_U and the band variance.
  const int n = opt.lines;
  gridW_.resize(n), gridS_.resize(n), gridK_.resize(n), gridWeight_.resize(n);
  const double dw = (wMax_ - wMin_) / (n - 1);
  for (int i = 0; i < n; ++i) {
    gridW_[i] = wMin_ + i * dw;
    gridS_[i] = spectrum_(gridW_[i]);
    gridK_[i] = waveNumber(gridW_[i], depth_, g_);
    gridWeight_[i] = (i == 0 || i == n - 1) ? 0.5 * dw : dw;
  }
  m0Band_ = (gridS_.array() * gridWeight_.array()).sum();

  bool anyHydro = false;
  for (const LegSpec& l : rig.legs) anyHydro = anyHydro || l.hydro.has_value();
  if (!anyHydro) throw InputError("rig.legs[].hydro", "no leg has Morison data (De, Ae, Cd, Cm) for wave loading");

  Ch_ = Eigen::MatrixXd::Zero(ndof_, ndof_);
  std::vector<int> legCount(rig.legs.size(), 0);
  for (int ei = 0; ei < static_cast<int>(model.elements().size()); ++ei) {
    const FrameElement& e = model.elements()[ei];
    if (e.leg < 0) continue;
    const int legPos = ++legCount[e.leg];
    const LegSpec& leg = rig.legs[e.leg];
    if (!leg.hydro) continue;
    const FrameNode& a = model.nodes()[e.node1];
    const FrameNode& b = model.nodes()[e.node2];
    WetElement w;
    w.element = ei;
    w.leg = e.leg;
    w.legElement = legPos;
    w.multiplicity = leg.multiplicity;
    w.phi = std::atan2(b.y - a.y, b.x - a.x);
    w.L = std::hypot(b.x - a.x, b.y - a.y);
    const double sphi = std::sin(w.phi), cphi = std::cos(w.phi);
    if (!wetPart(a.y, w.L, sphi, depth_, w.s0, w.s1)) continue;
    w.inertia = rho_ * leg.hydro->Cm * leg.hydro->Ae;
    w.dragFactor = 0.5 * rho_ * leg.hydro->Cd * leg.hydro->De * std::sqrt(8.0 / kPi);
    w.quad = elementQuadrature(w.L, w.s0, w.s1);
    for (int p = 0; p < 5; ++p) {
      w.x[p] = a.x + w.quad.s[p] * cphi;
      w.y[p] = std::clamp(a.y + w.quad.s[p] * sphi, 0.0, depth_);
      // Only the velocity normal to the axis loads the member: u_n = -sin(phi) u.
      w.sigmaU[p] = sigmaU(w.y[p]);
      w.Kd[p] = w.dragFactor * std::abs(sphi) * w.sigmaU[p];
    }
    for (int c = 0; c < 3; ++c) w.dofs[c] = a.dof[c], w.dofs[3 + c] = b.dof[c];

    // Consistent damping matrix of the wet part, local transverse -> global.
    Eigen::Matrix4d c4 = Eigen::Matrix4d::Zero();
    for (int p = 0; p < 5; ++p) c4 += (w.multiplicity * w.Kd[p]) * w.quad.W.col(p) * w.quad.N.col(p).transpose();
    Matrix6d c6 = Matrix6d::Zero();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) c6(kTransverse[i], kTransverse[j]) = c4(i, j);
    const Matrix6d T = rotationToLocal(w.phi);
    const Matrix6d cg = T.transpose() * c6 * T;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) addOuter(Ch_, w.dofs[i], w.dofs[j], cg(i, j));
    wet_.push_back(std::move(w));
  }
  if (wet_.empty()) throw InputError("rig.water.depth", "no leg element with Morison data lies below the water level");
}

double WaveLoading::sigmaU(double y) const {
  y = std::clamp(y, 0.0, depth_);
  double var = 0.0;
  for (Eigen::Index i = 0; i < gridW_.size(); ++i) {
    const double u = gridW_[i] * depthAttenuation(gridK_[i], y, depth_);
    var += gridWeight_[i] * gridS_[i] * u * u;
  }
  return std::sqrt(var);
}

StructuralMatrices WaveLoading::withHydrodynamicDamping(StructuralMatrices s) const {
  if (s.C.rows() != ndof_) throw Error("wave loading: the structural matrices belong to another model");
  s.C += Ch_;
  return s;
}

Eigen::VectorXcd WaveLoading::forceTransfer(double omega) const {
  using cd = std::complex<double>;
  Eigen::VectorXcd h = Eigen::VectorXcd::Zero(ndof_);
  if (!(omega > 0)) return h;
  const double k = waveNumber(omega, depth_, g_);
  for (const WetElement& w : wet_) {
    const double sphi = std::sin(w.phi);
    Eigen::Matrix<cd, 5, 1> q;
    for (int p = 0; p < 5; ++p) {
      const double c = depthAttenuation(k, w.y[p], depth_);
      // Normal load per unit elevation: -sin(phi) m (i w^2 rho Cm Ae + w K_d) c e^{-ikx}.
      q[p] = -sphi * w.multiplicity * cd(omega * w.Kd[p], omega * omega * w.inertia) * c *
             std::exp(cd(0.0, -k * w.x[p]));
    }
    const Eigen::Matrix<cd, 4, 1> f4 = w.quad.W.cast<cd>() * q;
    Eigen::Matrix<cd, 6, 1> f6 = Eigen::Matrix<cd, 6, 1>::Zero();
    for (int i = 0; i < 4; ++i) f6[kTransverse[i]] = f4[i];
    const Eigen::Matrix<cd, 6, 1> g6 = rotationToLocal(w.phi).transpose().cast<cd>() * f6;
    for (int i = 0; i < 6; ++i)
      for (const DofTerm& t : w.dofs[i]) h[t.dof] += t.coeff * g6[i];
  }
  return h;
}

Eigen::MatrixXcd WaveLoading::forcePsd(double omega) const {
  if (omega < wMin_ || omega > wMax_) return Eigen::MatrixXcd::Zero(ndof_, ndof_);
  const Eigen::VectorXcd h = forceTransfer(omega);
  return spectrum_(omega) * (h * h.adjoint());
}

WaveRecord WaveLoading::simulate(double dt, Eigen::Index steps, std::uint64_t seed) const {
  if (!(dt > 0)) throw InputError("dt", "the time step must be positive");
  if (steps < 4) throw InputError("steps", "a wave record needs at least 4 samples");
  const double dw = 2.0 * kPi / (steps * dt);
  const Eigen::Index nyq = steps / 2;
  const Eigen::Index nLo = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::ceil(wMin_ / dw)));
  const Eigen::Index nHi = std::min<Eigen::Index>(nyq - 1, static_cast<Eigen::Index>(std::floor(wMax_ / dw)));
  if (nHi < nLo)
    throw InputError("dt", "the wave band " + std::to_string(wMin_) + "-" + std::to_string(wMax_) +
                               " rad/s holds no harmonic of a " + std::to_string(steps * dt) + " s record at this step");
  if (wMax_ > kPi / dt)
    throw InputError("dt", "the time step leaves part of the wave band above the Nyquist frequency");
  const Eigen::Index lines = nHi - nLo + 1;
  WaveRecord r;
  r.dt = dt;
  r.omega.resize(lines), r.amplitude.resize(lines), r.phase.resize(lines);
  Rng rng(seed);
  Eigen::MatrixXcd H(ndof_, lines);  // h(w_n) a_n e^{i phi_n}
  Eigen::VectorXcd X = Eigen::VectorXcd::Zero(nyq + 1);
  const double half = 0.5 * static_cast<double>(steps);
  for (Eigen::Index i = 0; i < lines; ++i) {
    const double w = (nLo + i) * dw;
    r.omega[i] = w;
    r.amplitude[i] = std::sqrt(2.0 * spectrum_(w) * dw);
    r.phase[i] = 2.0 * kPi * rng.uniform();
    const std::complex<double> c = std::polar(r.amplitude[i], r.phase[i]);
    H.col(i) = forceTransfer(w) * c;
    X[nLo + i] = half * c;
  }
  r.eta = dsp::irfft(X, steps, true);
  r.P.resize(ndof_, steps);
  for (int d = 0; d < ndof_; ++d) {
    if (H.row(d).squaredNorm() == 0.0) {
      r.P.row(d).setZero();
      continue;
    }
    X.setZero();
    X.segment(nLo, lines) = half * H.row(d).transpose();
    r.P.row(d) = dsp::irfft(X, steps, true).transpose();
  }
  return r;
}

Eigen::VectorXcd waveOutputTransfer(const FrameModel& model, const StructuralMatrices& s, const WaveLoading& w,
                                    const std::vector<OutputSpec>& outputs, double omega) {
  const Eigen::VectorXcd h = w.forceTransfer(omega);
  Eigen::MatrixXd B(h.size(), 2);
  B.col(0) = h.real();
  B.col(1) = h.imag();
  const Eigen::MatrixXcd H = outputTransfer(model, s, outputs, B, omega);
  return H.col(0) + std::complex<double>(0.0, 1.0) * H.col(1);
}

DampedModes dampedModes(const StructuralMatrices& s) {
  const Eigen::Index n = s.M.rows();
  const Eigen::LLT<Eigen::MatrixXd> llt(s.M);
  if (llt.info() != Eigen::Success) throw NumericalError("damped modes: the mass matrix is not positive definite");
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -llt.solve(s.K);
  A.bottomRightCorner(n, n) = -llt.solve(s.C);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  if (es.info() != Eigen::Success) throw NumericalError("damped modes: the state-space eigenproblem did not converge");
  std::vector<std::pair<double, double>> modes;  // (omega_n, zeta)
  for (Eigen::Index i = 0; i < 2 * n; ++i) {
    const std::complex<double> l = es.eigenvalues()[i];
    if (l.imag() <= 0.0) continue;  // one of each conjugate pair; overdamped roots skipped
    modes.emplace_back(std::abs(l), -l.real() / std::abs(l));
  }
  std::sort(modes.begin(), modes.end());
  DampedModes d;
  d.omegaN.resize(static_cast<Eigen::Index>(modes.size()));
  d.zeta.resize(d.omegaN.size());
  for (size_t i = 0; i < modes.size(); ++i) d.omegaN[i] = modes[i].first, d.zeta[i] = modes[i].second;
  return d;
}

double oneModeDampingIncrease(const StructuralMatrices& s, const Eigen::MatrixXd& Ch, int mode) {
  const ModalResult m = modalAnalysis(s.K, s.M);
  if (mode < 0 || mode >= m.omega.size()) throw Error("one-mode damping: no mode " + std::to_string(mode + 1));
  const Eigen::VectorXd phi = m.phi.col(mode);
  return phi.dot(Ch * phi) / (2.0 * m.omega[mode]);
}

}  // namespace spud::hydro
