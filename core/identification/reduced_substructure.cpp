#include "core/identification/reduced_substructure.h"

#include <algorithm>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <numbers>

#include "core/identification/rank_one_eigen.h"
#include "core/model/damping.h"
#include "core/util/error.h"

namespace spud::ident {
namespace {

Eigen::MatrixXd pick(const Eigen::MatrixXd& A, const std::vector<Eigen::Index>& rows, const std::vector<Eigen::Index>& cols) {
  Eigen::MatrixXd out(rows.size(), cols.size());
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t k = 0; k < cols.size(); ++k) out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = A(rows[i], cols[k]);
  return out;
}

Eigen::MatrixXd sym(const Eigen::MatrixXd& A) { return 0.5 * (A + A.transpose()); }

}  // namespace

ReducedSubstructure::ReducedSubstructure(const FrameModel& model, int leg, double interfaceHeight,
                                         const std::vector<OutputSpec>& outputs, int keptModes) {
  const LegSpec& legSpec = model.rig().legs.at(static_cast<size_t>(leg));
  supportJoint_ = legSpec.joints.supportKr;
  const StructuralMatrices s{model.M(), Eigen::MatrixXd::Zero(model.dofCount(), model.dofCount()), model.K()};
  const Substructure sub = Substructure::onLeg(model, s, leg, 0.0, interfaceHeight);

  // Interface: the three components of the interface node, in the order u, v, theta.
  const int node = model.nodeAt(Location::onLeg(leg, interfaceHeight), "identification.substructure.interface_height");
  std::vector<Eigen::Index> jOrder;
  for (int c = 0; c < 3; ++c) {
    const DofExpr& e = model.nodes()[node].dof[c];
    if (e.size() != 1) throw InputError("identification.substructure", "the interface node must have free u, v and theta");
    const auto it = std::find(sub.interfaceDofs().begin(), sub.interfaceDofs().end(), e[0].dof);
    if (it == sub.interfaceDofs().end()) throw InputError("identification.substructure", "the interface node is not the substructure's interface");
    jOrder.push_back(it - sub.interfaceDofs().begin());
  }
  if (sub.nj() != 3)
    throw InputError("identification.substructure", "the substructure must connect to the rest through its interface node only (found " +
                                                        std::to_string(sub.nj()) + " interface DOFs)");
  interfaceNames_ = {"acceleration_x", "acceleration_y", "angular_acceleration"};

  // The pivot rotation: the DOF of the support's rotational spring.
  const std::string label = "support " + legSpec.id + " kr";
  const FrameSpring* spring = nullptr;
  for (const FrameSpring& sp : model.springs())
    if (sp.label == label) spring = &sp;
  if (!spring)
    throw InputError("rig.legs[" + std::to_string(leg) + "].support.kr",
                     "the support must be a rotational spring (a number, not null or 0) to identify its stiffness");
  const auto& r = sub.internalDofs();
  const Eigen::Index b = std::find(r.begin(), r.end(), spring->a[0].dof) - r.begin();
  Eigen::MatrixXd K0 = sub.Krr;
  K0(b, b) -= spring->k;  // K_rr = K0 + kr e_b e_b^T
  std::vector<Eigen::Index> interior, all;
  for (Eigen::Index i = 0; i < sub.nr(); ++i) {
    all.push_back(i);
    if (i != b) interior.push_back(i);
  }
  // Ritz basis, fixed for every kr: the static responses to a pivot moment and to unit
  // interface motions at kr = 0, K0^-1 e and K0^-1 K_rj, span -K_rr(kr)^-1 K_rj for all kr
  // (Sherman-Morrison: K_rr^-1 = K0^-1 - kr K0^-1 e e^T K0^-1 / (1 + kr e^T K0^-1 e)), so
  // the quasi-static part is exact; the lowest modes of the pivot-fixed substructure add
  // the dynamics. Then K_red(kr) = V^T K0 V + kr (V^T e)(V^T e)^T exactly.
  const Eigen::LLT<Eigen::MatrixXd> k0(K0);
  if (k0.info() != Eigen::Success) throw NumericalError("reduced substructure: the substructure is unstable without its support spring");
  Eigen::MatrixXd statics(sub.nr(), 1 + sub.nj());
  statics.col(0) = k0.solve(Eigen::VectorXd::Unit(sub.nr(), b));
  statics.rightCols(sub.nj()) = k0.solve(sub.Krj);
  const Eigen::MatrixXd Kii = pick(K0, interior, interior), Mii = pick(sub.Mrr, interior, interior);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kii, Mii);
  if (es.info() != Eigen::Success) throw NumericalError("reduced substructure: fixed-interface modes did not converge");
  const Eigen::Index nf = keptModes < 0 ? static_cast<Eigen::Index>(interior.size())
                                        : std::min<Eigen::Index>(keptModes, static_cast<Eigen::Index>(interior.size()));
  // M-orthonormal basis by modified Gram-Schmidt (twice, for stability), modes first, then
  // the static shapes; a shape already spanned (all modes kept) is dropped. The columns
  // differ in scale by many orders (a pivot moment moves the leg ~1e-4 m, an interface
  // translation ~1 m), which an eigen-decomposition of their Gram matrix does not survive.
  std::vector<Eigen::VectorXd> cols;
  for (Eigen::Index m = 0; m < nf; ++m) {
    Eigen::VectorXd full = Eigen::VectorXd::Zero(sub.nr());
    for (size_t i = 0; i < interior.size(); ++i) full[interior[i]] = es.eigenvectors()(static_cast<Eigen::Index>(i), m);
    cols.push_back(full);
  }
  for (Eigen::Index c = 0; c < statics.cols(); ++c) cols.push_back(statics.col(c));
  std::vector<Eigen::VectorXd> basis;
  for (Eigen::VectorXd v : cols) {
    const double norm0 = std::sqrt(v.dot(sub.Mrr * v));
    for (int pass = 0; pass < 2; ++pass)
      for (const Eigen::VectorXd& q : basis) v -= q.dot(sub.Mrr * v) * q;
    const double norm = std::sqrt(v.dot(sub.Mrr * v));
    if (norm > 1e-8 * norm0) basis.push_back(v / norm);
  }
  Eigen::MatrixXd V(sub.nr(), static_cast<Eigen::Index>(basis.size()));
  for (size_t i = 0; i < basis.size(); ++i) V.col(static_cast<Eigen::Index>(i)) = basis[i];
  pivot_ = V.row(b).transpose();
  Kcb0_ = sym(V.transpose() * K0 * V);
  Mcb_ = sym(V.transpose() * sub.Mrr * V);
  const Eigen::MatrixXd Krj = pick(sub.Krj, all, jOrder), Mrj = pick(sub.Mrj, all, jOrder);
  KrjCb_ = V.transpose() * Krj;
  MrjCb_ = V.transpose() * Mrj;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> kr0(Kcb0_, Mcb_);
  if (kr0.info() != Eigen::Success) throw NumericalError("reduced substructure: the modes without the support spring did not converge");
  mu0_ = kr0.eigenvalues();
  Q0_ = kr0.eigenvectors();
  z0_ = Q0_.transpose() * pivot_;
  // The secular equation needs distinct kr = 0 eigenvalues; a rig with a repeated one
  // (not seen in a plane frame) keeps the dense solver.
  for (Eigen::Index i = 1; i < mu0_.size(); ++i)
    if (!(mu0_[i] > mu0_[i - 1])) secular_ = false;
  const Eigen::MatrixXd S = outputSelectors(model, outputs);
  outR_.resize(S.rows(), V.cols());
  outJ_.resize(S.rows(), 3);
  for (Eigen::Index i = 0; i < S.rows(); ++i) {
    if (outputs[static_cast<size_t>(i)].derivative != Derivative::Acceleration)
      throw InputError("identification", "internal responses must be accelerations");
    Eigen::RowVectorXd sr, sj;
    sub.split(S.row(i), sr, sj);
    outR_.row(i) = sr * V;
    for (int c = 0; c < 3; ++c) outJ_(i, c) = sj[jOrder[static_cast<size_t>(c)]];
  }
}

double ReducedSubstructure::effectivePivotStiffness(double kr) const {
  if (!supportJoint_) return kr;
  return kr * *supportJoint_ / (kr + *supportJoint_);
}

ReducedSubstructure::ModalSet ReducedSubstructure::modes(double keff) const {
  if (!(keff > 0.0) || !std::isfinite(keff)) throw NumericalError("support kr must be positive and finite, got " + std::to_string(keff));
  if (!secular_) return modesByDenseSolver(keff);
  // In the kr = 0 modes Q (Q^T M Q = I), K(kr) becomes diag(mu) + kr z z^T: a secular
  // equation per mode instead of a dense generalised eigenproblem.
  const RankOneEigen r = rankOneUpdateEigen(mu0_, z0_, keff);
  if (!(r.values[0] > 0.0)) throw NumericalError("reduced substructure eigenproblem failed for kr = " + std::to_string(keff));
  return {r.values, Q0_ * r.vectors};
}

ReducedSubstructure::ModalSet ReducedSubstructure::modesByDenseSolver(double keff) const {
  const Eigen::MatrixXd K = Kcb0_ + keff * pivot_ * pivot_.transpose();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, Mcb_);
  if (es.info() != Eigen::Success || es.eigenvalues()[0] <= 0.0)
    throw NumericalError("reduced substructure eigenproblem failed for kr = " + std::to_string(keff));
  return {es.eigenvalues(), es.eigenvectors()};
}

void ReducedSubstructure::transfer(const SubstructureParameters& p, const Eigen::VectorXd& omega,
                                   std::vector<Eigen::MatrixXcd>& out) const {
  using C = std::complex<double>;
  if (!(p.alpha >= 0.0) || !(p.beta >= 0.0)) throw NumericalError("Rayleigh alpha and beta must be >= 0");
  const ModalSet m = modes(effectivePivotStiffness(p.supportKr));
  const Eigen::MatrixXd A = outR_ * m.phi;                   // outputs x modes
  const Eigen::MatrixXd BK = m.phi.transpose() * KrjCb_;     // modes x 3
  const Eigen::MatrixXd BM = m.phi.transpose() * MrjCb_;
  const Eigen::VectorXd c = p.alpha + p.beta * m.lambda.array();
  const Eigen::Index nm = m.lambda.size(), no = A.rows();
  // T_jc(w) = S_j,jc - sum_q A_jq h_q(w) [(1 + i w beta) BK_qc + (-w^2 + i w alpha) BM_qc],
  // h_q = 1 / (lambda_q - w^2 + i w c_q). The products A_jq BK_qc, A_jq BM_qc do not depend
  // on w: precomputed, each line is then nm complex reciprocals and 2 nm no 3 real-complex
  // multiply-adds, in explicit real arithmetic (a small dynamic complex GEMM per line and
  // the library's complex division cost several times more; results agree to rounding).
  std::vector<double> PK(static_cast<size_t>(nm * no * 3)), PM(PK.size());
  for (Eigen::Index q = 0; q < nm; ++q)
    for (Eigen::Index j = 0; j < no; ++j)
      for (int cc = 0; cc < 3; ++cc) {
        const size_t i = static_cast<size_t>((q * no + j) * 3 + cc);
        PK[i] = A(j, q) * BK(q, cc);
        PM[i] = A(j, q) * BM(q, cc);
      }
  out.resize(static_cast<size_t>(omega.size()));
  std::vector<double> acc(static_cast<size_t>(no * 3 * 2));
  for (Eigen::Index k = 0; k < omega.size(); ++k) {
    const double w = omega[k], w2 = w * w;
    std::fill(acc.begin(), acc.end(), 0.0);
    for (Eigen::Index q = 0; q < nm; ++q) {
      const double re = m.lambda[q] - w2, im = w * c[q], d = 1.0 / (re * re + im * im);
      const double hr = re * d, hi = -im * d;                      // h_q
      const double kr = hr - hi * w * p.beta, ki = hi + hr * w * p.beta;  // h_q (1 + i w beta)
      const double mr = -hr * w2 - hi * w * p.alpha, mi = -hi * w2 + hr * w * p.alpha;  // h_q (-w^2 + i w alpha)
      const double* pk = &PK[static_cast<size_t>(q * no * 3)];
      const double* pm = &PM[static_cast<size_t>(q * no * 3)];
      for (Eigen::Index i = 0; i < no * 3; ++i) {
        acc[static_cast<size_t>(2 * i)] += kr * pk[i] + mr * pm[i];
        acc[static_cast<size_t>(2 * i + 1)] += ki * pk[i] + mi * pm[i];
      }
    }
    Eigen::MatrixXcd& T = out[static_cast<size_t>(k)];
    T.resize(no, 3);
    for (Eigen::Index j = 0; j < no; ++j)
      for (int cc = 0; cc < 3; ++cc) {
        const size_t i = static_cast<size_t>(j * 3 + cc);
        T(j, cc) = C(outJ_(j, cc) - acc[2 * i], -acc[2 * i + 1]);
      }
  }
}

PoleResidueTransfer ReducedSubstructure::poleResidue(const SubstructureParameters& p) const {
  if (!(p.alpha >= 0.0) || !(p.beta >= 0.0)) throw NumericalError("Rayleigh alpha and beta must be >= 0");
  const ModalSet m = modes(effectivePivotStiffness(p.supportKr));
  // Psi = -K_red^-1 K_rj from the mass-normalised modes: K_red^-1 = phi Lambda^-1 phi^T.
  const Eigen::MatrixXd psi = -m.phi * (m.lambda.cwiseInverse().asDiagonal() * (m.phi.transpose() * KrjCb_));
  PoleResidueTransfer t;
  const Eigen::MatrixXd D = outJ_ + outR_ * psi;  // outputs x 3
  t.direct = D.transpose().reshaped();             // row by row: entry output * 3 + input
  t.lambda = m.lambda;
  t.damping = (p.alpha + p.beta * m.lambda.array()).matrix();
  t.alpha = p.alpha;
  t.beta = p.beta;
  const Eigen::MatrixXd a = outR_ * m.phi;                          // outputs x modes
  const Eigen::MatrixXd b = m.phi.transpose() * (Mcb_ * psi + MrjCb_);  // modes x 3
  const Eigen::Index no = a.rows(), nm = a.cols();
  t.residues.resize(no * 3, nm);
  for (Eigen::Index j = 0; j < no; ++j)
    for (int c = 0; c < 3; ++c) t.residues.row(j * 3 + c) = a.row(j).cwiseProduct(b.col(c).transpose());
  return t;
}

namespace {

// The modes far above the lines, q >= s, enter as one power series instead of a division
// per mode and line. With u = w^2 - i w alpha and den = 1 + i w beta,
//   1 / (lambda_q - w^2 + i w c_q) = 1 / (lambda_q den - u) = sum_n inv v^n / lambda_q^(n+1),
// inv = 1 / den, v = u inv, |v| <= w sqrt(w^2 + alpha^2) < lambda_q. Scaled by L = lambda_s,
//   sum_{q>=s} R_q h_q = sum_n (inv (v / L)^n) Mom_n,  Mom_n = sum_{q>=s} R_q (L / lambda_q)^n / lambda_q,
// so every factor is O(1). Truncated after N terms, the relative error of each mode's term
// is at most rho^N (1 + rho) / (1 - rho), rho = max_w |v| / L (tested against the modal sum).
struct HighModeSeries {
  Eigen::Index exact = 0;  // modes 0..exact-1 divided exactly on every line
  int terms = 0;           // N (0: no series)
  double scale = 1.0;      // L
  const double* moments = nullptr;  // N x NE, term-major
};

constexpr double kSeriesTolerance = 1e-13;
constexpr int kMaxSeriesTerms = 16;

// The split minimises the per-line work: an exact mode costs a division (~4 multiply-add
// slots at AVX2's vdivpd throughput) and NE multiply-adds, a series term NE + 1.
// `storage` holds the moments (reused: no allocation per evaluation once it has grown).
HighModeSeries highModeSeries(const PoleResidueTransfer& t, double wMax, std::vector<double>& storage) {
  const Eigen::Index nm = t.lambda.size(), ne = t.residues.rows();
  const double vMax = wMax * std::sqrt(wMax * wMax + t.alpha * t.alpha);
  HighModeSeries best;
  best.exact = nm;
  double bestCost = static_cast<double>(nm * (ne + 4));
  for (Eigen::Index s = 0; s < nm; ++s) {
    const double rho = vMax / t.lambda[s];
    if (!(rho < 0.5)) continue;
    const int terms = static_cast<int>(std::ceil(std::log(kSeriesTolerance * (1.0 - rho) / (1.0 + rho)) / std::log(rho)));
    if (terms > kMaxSeriesTerms) continue;
    const double cost = static_cast<double>(s * (ne + 4) + terms * (ne + 1));
    if (cost < bestCost) bestCost = cost, best.exact = s, best.terms = std::max(terms, 1);
  }
  if (best.terms == 0) return best;
  best.scale = t.lambda[best.exact];
  storage.assign(static_cast<size_t>(best.terms * ne), 0.0);
  for (Eigen::Index q = best.exact; q < nm; ++q) {
    const double ratio = best.scale / t.lambda[q];
    double f = 1.0 / t.lambda[q];
    for (int n = 0; n < best.terms; ++n, f *= ratio)
      for (Eigen::Index e = 0; e < ne; ++e) storage[static_cast<size_t>(n * ne + e)] += t.residues(e, q) * f;
  }
  best.moments = storage.data();
  return best;
}

// T on n lines for ne = outputs * 3 entries: the modal factors h_q(w_k) of the exact modes
// and the series of the high ones accumulated into G_e(w_k) = sum_q R_eq h_q(w_k), then
// T = D + (w^2 - i w alpha) G. Blocks of 4 lines with NE accumulators each stay in
// registers over the mode loop; the division and the multiply-adds are the whole cost.
// Cloned for AVX2+FMA where the CPU has it; the default clone is plain SSE2.
struct LineInputs {
  const double *lambda, *damping, *residues, *direct;
  double alpha, beta;
  const HighModeSeries* series;
};

// Four lines as one vector (GCC vector extension): AVX2 registers in the x86-64-v3 clone,
// pairs of SSE2 registers in the default one. Written out because the auto-vectoriser
// left this kernel scalar once the series loop joined the mode loop.
// (Loads and stores by memcpy: the arrays need no 32-byte alignment; no helper returns a
// vector, which would change the default clone's ABI.)
typedef double Lanes __attribute__((vector_size(32)));

template <int NE>
__attribute__((always_inline)) inline void transferBlock(const LineInputs& in, const double* wp, Eigen::Index stride, double* re,
                                                         double* im) {
  Lanes w;
  __builtin_memcpy(&w, wp, sizeof w);
  const Lanes w2 = w * w, one = w2 * 0.0 + 1.0;
  Lanes ar[NE], ai[NE];
  for (int e = 0; e < NE; ++e) ar[e] = ai[e] = w * 0.0;
  for (Eigen::Index q = 0; q < in.series->exact; ++q) {
    const Lanes a = in.lambda[q] - w2, b = w * in.damping[q], d = one / (a * a + b * b);
    const Lanes zr = a * d, zi = -b * d;
    for (int e = 0; e < NE; ++e) {
      const double r = in.residues[q * NE + e];
      ar[e] += r * zr;
      ai[e] += r * zi;
    }
  }
  const HighModeSeries& s = *in.series;
  if (s.terms > 0) {
    const Lanes b = w * in.beta, d = one / (one + b * b);  // inv = (1 - i b) d
    const Lanes ur = w2 / s.scale, ui = -w * (in.alpha / s.scale);
    const Lanes vr = (ur + ui * b) * d, vi = (ui - ur * b) * d;  // (u / L) inv
    // Even and odd powers as two chains stepping by v^2: half the latency of one chain.
    const Lanes v2r = vr * vr - vi * vi, v2i = 2.0 * vr * vi;
    Lanes er = d, ei = -b * d;                               // inv v^n, n even
    Lanes orr = er * vr - ei * vi, oi = er * vi + ei * vr;  // n odd
    for (int n = 0; n < s.terms; n += 2) {
      const double* even = s.moments + n * NE;
      for (int e = 0; e < NE; ++e) {
        ar[e] += even[e] * er;
        ai[e] += even[e] * ei;
      }
      if (n + 1 < s.terms)
        for (int e = 0; e < NE; ++e) {
          ar[e] += even[NE + e] * orr;
          ai[e] += even[NE + e] * oi;
        }
      const Lanes r1 = er * v2r - ei * v2i, r2 = orr * v2r - oi * v2i;
      ei = er * v2i + ei * v2r;
      oi = orr * v2i + oi * v2r;
      er = r1;
      orr = r2;
    }
  }
  const Lanes wa = w * in.alpha;
  for (int e = 0; e < NE; ++e) {  // (w^2 - i w alpha)(ar + i ai) + D
    const Lanes r = in.direct[e] + w2 * ar[e] + wa * ai[e], i = w2 * ai[e] - wa * ar[e];
    __builtin_memcpy(re + e * stride, &r, sizeof r);
    __builtin_memcpy(im + e * stride, &i, sizeof i);
  }
}

// All blocks of a grid for the entry counts with a fixed-size kernel (3, 6, 9); returns
// false for any other count. One cloned entry point (clang cannot clone a template).
__attribute__((target_clones("arch=x86-64-v3", "default"))) bool transferBlocks(const LineInputs& in, Eigen::Index ne,
                                                                              const double* w, Eigen::Index blocks,
                                                                              Eigen::Index stride, double* re, double* im) {
  for (Eigen::Index b = 0; b < blocks; ++b) {
    if (ne == 6) transferBlock<6>(in, w + 4 * b, stride, re + 4 * b, im + 4 * b);
    else if (ne == 3) transferBlock<3>(in, w + 4 * b, stride, re + 4 * b, im + 4 * b);
    else if (ne == 9) transferBlock<9>(in, w + 4 * b, stride, re + 4 * b, im + 4 * b);
    else return false;
  }
  return true;
}

// Any entry count, one line at a time (the tail of the grid and unusual output counts).
void transferLine(const LineInputs& in, Eigen::Index ne, double w, Eigen::Index stride, double* re, double* im) {
  using C = std::complex<double>;
  const HighModeSeries& s = *in.series;
  const C inv = 1.0 / C(1.0, w * in.beta), v = C(w * w, -w * in.alpha) / s.scale * inv;
  for (Eigen::Index e = 0; e < ne; ++e) {
    C g = 0.0;
    for (Eigen::Index q = 0; q < in.series->exact; ++q) g += in.residues[q * ne + e] / C(in.lambda[q] - w * w, w * in.damping[q]);
    C p = inv;
    for (int n = 0; n < s.terms; ++n, p *= v) g += s.moments[n * ne + e] * p;
    re[e * stride] = in.direct[e] + w * w * g.real() + w * in.alpha * g.imag();
    im[e * stride] = w * w * g.imag() - w * in.alpha * g.real();
  }
}

}  // namespace

TransferSplit transferSplit(const PoleResidueTransfer& t, double maxOmega) {
  std::vector<double> moments;
  const HighModeSeries s = highModeSeries(t, maxOmega, moments);
  return {s.exact, s.terms};
}

void transferOnLines(const PoleResidueTransfer& t, const Eigen::VectorXd& omega, Eigen::MatrixXd& re, Eigen::MatrixXd& im) {
  const Eigen::Index ne = t.residues.rows(), L = omega.size();
  re.resize(L, ne);
  im.resize(L, ne);
  if (L == 0) return;
  thread_local std::vector<double> moments;
  const HighModeSeries series = highModeSeries(t, omega.cwiseAbs().maxCoeff(), moments);
  // Column-major residues: column q holds the mode's ne residues contiguously.
  const LineInputs in{t.lambda.data(), t.damping.data(), t.residues.data(), t.direct.data(), t.alpha, t.beta, &series};
  const Eigen::Index blocks = L / 4;
  double *pr = re.data(), *pi = im.data();
  const Eigen::Index done = transferBlocks(in, ne, omega.data(), blocks, L, pr, pi) ? 4 * blocks : 0;
  for (Eigen::Index k = done; k < L; ++k) transferLine(in, ne, omega[k], L, pr + k, pi + k);
}

Eigen::VectorXd ReducedSubstructure::frequenciesHz(const SubstructureParameters& p) const {
  return modes(effectivePivotStiffness(p.supportKr)).lambda.cwiseSqrt() / (2 * std::numbers::pi);
}

}  // namespace spud::ident
