#include "core/analysis/substructure.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <set>

#include "core/analysis/newmark.h"
#include "core/util/error.h"

namespace spud {
namespace {

Eigen::MatrixXd pick(const Eigen::MatrixXd& A, const std::vector<int>& rows, const std::vector<int>& cols) {
  Eigen::MatrixXd out(rows.size(), cols.size());
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t k = 0; k < cols.size(); ++k) out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = A(rows[i], cols[k]);
  return out;
}

void collect(const DofExpr& e, std::set<int>& into) {
  for (const DofTerm& t : e) into.insert(t.dof);
}

bool allIn(const std::set<int>& dofs, const std::set<int>& inside) {
  return std::all_of(dofs.begin(), dofs.end(), [&](int d) { return inside.count(d) > 0; });
}

}  // namespace

Substructure Substructure::onLeg(const FrameModel& model, const StructuralMatrices& s, int leg, double bottom,
                                 double top) {
  constexpr double tol = 1e-9;
  const auto& nodes = model.nodes();
  std::set<int> inside;
  std::vector<bool> elementInside(model.elements().size(), false);
  for (size_t e = 0; e < model.elements().size(); ++e) {
    const FrameElement& el = model.elements()[e];
    const FrameNode &a = nodes[el.node1], &b = nodes[el.node2];
    if (el.leg != leg) continue;
    const double lo = std::min(a.height, b.height), hi = std::max(a.height, b.height);
    if (lo < bottom - tol || hi > top + tol) continue;
    elementInside[e] = true;
    for (int k = 0; k < 3; ++k) collect(a.dof[k], inside), collect(b.dof[k], inside);
  }
  if (inside.empty())
    throw InputError("substructure", "no element of leg " + std::to_string(leg) + " lies between heights " +
                                         std::to_string(bottom) + " and " + std::to_string(top) + " m");
  // A DOF is an interface DOF when something outside the substructure acts on it too.
  std::set<int> shared;
  auto outsideTouches = [&](const std::set<int>& dofs) {
    if (allIn(dofs, inside)) return;
    for (int d : dofs)
      if (inside.count(d)) shared.insert(d);
  };
  for (size_t e = 0; e < model.elements().size(); ++e) {
    if (elementInside[e]) continue;
    const FrameElement& el = model.elements()[e];
    std::set<int> dofs;
    for (int k = 0; k < 3; ++k) collect(nodes[el.node1].dof[k], dofs), collect(nodes[el.node2].dof[k], dofs);
    for (int d : dofs)
      if (inside.count(d)) shared.insert(d);
  }
  for (const FrameSpring& sp : model.springs()) {
    std::set<int> dofs;
    collect(sp.a, dofs);
    collect(sp.b, dofs);
    outsideTouches(dofs);
  }
  for (const FramePointMass& pm : model.pointMasses()) {
    std::set<int> dofs;
    for (int k = 0; k < 3; ++k) collect(nodes[pm.node].dof[k], dofs);
    outsideTouches(dofs);
  }
  Substructure sub;
  for (int d : inside) (shared.count(d) ? sub.j_ : sub.r_).push_back(d);
  if (sub.r_.empty()) throw InputError("substructure", "the substructure has no internal DOF");
  sub.Mrr = pick(s.M, sub.r_, sub.r_);
  sub.Mrj = pick(s.M, sub.r_, sub.j_);
  sub.Crr = pick(s.C, sub.r_, sub.r_);
  sub.Crj = pick(s.C, sub.r_, sub.j_);
  sub.Krr = pick(s.K, sub.r_, sub.r_);
  sub.Krj = pick(s.K, sub.r_, sub.j_);
  return sub;
}

void Substructure::split(const Eigen::RowVectorXd& g, Eigen::RowVectorXd& onR, Eigen::RowVectorXd& onJ) const {
  onR = Eigen::RowVectorXd::Zero(nr());
  onJ = Eigen::RowVectorXd::Zero(nj());
  Eigen::RowVectorXd rest = g;
  for (size_t i = 0; i < r_.size(); ++i) onR[static_cast<Eigen::Index>(i)] = g[r_[i]], rest[r_[i]] = 0.0;
  for (size_t i = 0; i < j_.size(); ++i) onJ[static_cast<Eigen::Index>(i)] = g[j_[i]], rest[j_[i]] = 0.0;
  if (rest.cwiseAbs().maxCoeff() > 0.0) throw InputError("outputs", "an output lies outside the substructure");
}

Eigen::MatrixXd Substructure::quasiStaticInfluence() const { return -Krr.llt().solve(Krj); }

void integrateTrapezoid(const Eigen::MatrixXd& a, double dt, Eigen::MatrixXd& v, Eigen::MatrixXd& u,
                        const Eigen::VectorXd* v0, const Eigen::VectorXd* u0) {
  const Eigen::Index n = a.rows(), steps = a.cols();
  v.resize(n, steps);
  u.resize(n, steps);
  v.col(0) = v0 ? *v0 : Eigen::VectorXd::Zero(n);
  u.col(0) = u0 ? *u0 : Eigen::VectorXd::Zero(n);
  for (Eigen::Index k = 0; k + 1 < steps; ++k) {
    v.col(k + 1) = v.col(k) + 0.5 * dt * (a.col(k) + a.col(k + 1));
    u.col(k + 1) = u.col(k) + 0.5 * dt * (v.col(k) + v.col(k + 1));
  }
}

SubstructureRun runSubstructure(const Substructure& sub, const Eigen::MatrixXd& aj, double dt, SubstructureMethod method,
                                const Eigen::MatrixXd* Pr) {
  if (aj.rows() != sub.nj())
    throw InputError("interface accelerations", "expected " + std::to_string(sub.nj()) + " interface signals, got " +
                                                    std::to_string(aj.rows()));
  if (!aj.allFinite()) throw NumericalError("the interface accelerations contain NaN or infinite samples");
  SubstructureRun run;
  run.interfaceMotion.dt = dt;
  run.interfaceMotion.a = aj;
  integrateTrapezoid(aj, dt, run.interfaceMotion.v, run.interfaceMotion.u);
  const Eigen::MatrixXd& vj = run.interfaceMotion.v;
  const Eigen::MatrixXd& uj = run.interfaceMotion.u;
  StructuralMatrices rr{sub.Mrr, sub.Crr, sub.Krr};
  const NewmarkOptions opt{dt};
  if (method == SubstructureMethod::Direct) {
    Eigen::MatrixXd P = -(sub.Mrj * aj + sub.Crj * vj + sub.Krj * uj);
    if (Pr) P += *Pr;
    run.internal = newmark(rr, P, opt);
    return run;
  }
  // Quasi-static decomposition: the stiffness coupling vanishes by construction of R.
  const Eigen::MatrixXd R = sub.quasiStaticInfluence();
  Eigen::MatrixXd P = -((sub.Mrr * R + sub.Mrj) * aj + (sub.Crr * R + sub.Crj) * vj);
  if (Pr) P += *Pr;
  TimeResponse d = newmark(rr, P, opt);
  d.u += R * uj;
  d.v += R * vj;
  d.a += R * aj;
  run.internal = std::move(d);
  return run;
}

Eigen::MatrixXd evaluateOutputs(const FrameModel& model, const Substructure& sub, const std::vector<OutputSpec>& outputs,
                                const SubstructureRun& run) {
  const Eigen::MatrixXd S = outputSelectors(model, outputs);
  Eigen::MatrixXd y(S.rows(), run.internal.a.cols());
  for (Eigen::Index i = 0; i < S.rows(); ++i) {
    Eigen::RowVectorXd sr, sj;
    sub.split(S.row(i), sr, sj);
    const Derivative d = outputs[static_cast<size_t>(i)].derivative;
    y.row(i) = sr * run.internal.of(d) + sj * run.interfaceMotion.of(d);
  }
  return y;
}

Eigen::MatrixXcd substructureTransfer(const FrameModel& model, const Substructure& sub,
                                      const std::vector<OutputSpec>& outputs, double w) {
  using C = std::complex<double>;
  const C iw(0.0, w);
  const Eigen::MatrixXcd Zrr = sub.Krr.cast<C>() + iw * sub.Crr.cast<C>() - (w * w) * sub.Mrr.cast<C>();
  const Eigen::MatrixXcd Zrj = sub.Krj.cast<C>() + iw * sub.Crj.cast<C>() - (w * w) * sub.Mrj.cast<C>();
  const Eigen::MatrixXcd T = -Zrr.partialPivLu().solve(Zrj);
  const Eigen::MatrixXd S = outputSelectors(model, outputs);
  Eigen::MatrixXcd out(S.rows(), sub.nj());
  for (Eigen::Index i = 0; i < S.rows(); ++i) {
    Eigen::RowVectorXd sr, sj;
    sub.split(S.row(i), sr, sj);
    const int d = static_cast<int>(outputs[static_cast<size_t>(i)].derivative);
    const C factor = std::pow(iw, d - 2);  // acceleration -> velocity / displacement
    out.row(i) = factor * (sr.cast<C>() * T + sj.cast<C>());
  }
  return out;
}

}  // namespace spud
