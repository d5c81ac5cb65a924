#include "tools/virtual_lab/truth_model.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/util/error.h"

namespace spud::vlab {
namespace {

bool applies(const std::vector<int>& legs, int i) {
  return legs.empty() || std::find(legs.begin(), legs.end(), i) != legs.end();
}

}  // namespace

Eigen::VectorXd TruthModel::frequencyHz() const { return omega / (2.0 * std::numbers::pi); }
Eigen::VectorXd TruthModel::dampingRatio() const { return (modalC.array() / (2.0 * omega.array())).matrix(); }

RigSpec truthRig(const VlabCase& c) {
  RigSpec r = c.session.rig;
  const Effects& e = c.effects;
  r.maxElementLength = c.session.rig.maxElementLength / c.meshRefinement;
  for (int i = 0; i < static_cast<int>(r.legs.size()); ++i) {
    LegSpec& leg = r.legs[i];
    const double m = leg.multiplicity;
    if (e.legSupportJoint && applies(e.legSupportJoint->legs, i)) leg.joints.supportKr = m * e.legSupportJoint->kr;
    if (e.legHullJoint && applies(e.legHullJoint->legs, i)) leg.joints.hullKr = m * e.legHullJoint->kr;
    if (e.supportTranslation && applies(e.supportTranslation->legs, i)) leg.support.kx = m * e.supportTranslation->kx;
  }
  if (e.sensorMass)
    for (const LumpedMass& lm : e.sensorMass->masses) r.lumpedMasses.push_back(lm);
  if (e.hullMass) r.hull.mass *= e.hullMass->factor;
  return r;
}

std::vector<Location> truthChannelLocations(const VlabCase& c) {
  std::vector<Location> at;
  for (const ChannelSpec& ch : c.session.channels) {
    Location l = ch.at;
    if (c.effects.sensorPosition && c.effects.sensorPosition->channel == ch.channel && !l.isHull())
      l.height += c.effects.sensorPosition->offset;
    at.push_back(l);
  }
  return at;
}

void solveModes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M, Eigen::VectorXd& omega, Eigen::MatrixXd& phi) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (es.info() != Eigen::Success) throw NumericalError("virtual lab: the truth model's mass matrix is not positive definite");
  const Eigen::VectorXd lambda = es.eigenvalues();
  if (!(lambda[0] > 0.0))
    throw NumericalError("virtual lab: the truth model is a mechanism or buckled (lowest eigenvalue " +
                         std::to_string(lambda[0]) + ")");
  omega = lambda.array().sqrt();
  phi = es.eigenvectors();  // M-orthonormal
}

TruthModel buildTruthModel(const VlabCase& c) {
  TruthModel t;
  t.rig = truthRig(c);
  t.channelAt = truthChannelLocations(c);
  std::vector<Location> stations = t.channelAt;
  for (const ChannelSpec& ch : c.session.channels) stations.push_back(ch.at);
  if (c.session.identification)
    stations.push_back(Location::onLeg(c.session.identification->substructure.leg,
                                       c.session.identification->substructure.interfaceHeight));
  std::vector<Location> onLegs;
  for (const Location& l : stations)
    if (!l.isHull()) onLegs.push_back(l);
  t.model = buildFrameModel(t.rig, onLegs);
  solveModes(t.model.K(), t.model.M(), t.omega, t.phi);
  const Eigen::Index n = t.omega.size();
  t.modalC = Eigen::VectorXd::Zero(n);
  const DampingSpec& d = t.rig.damping;
  if (c.effects.modalDamping) {
    for (Eigen::Index k = 0; k < n; ++k) {
      double zeta = c.effects.modalDamping->zetaOther;
      for (const ModalRatio& r : c.effects.modalDamping->ratios)
        if (r.mode == k + 1) zeta = r.zeta;
      t.modalC[k] = 2.0 * zeta * t.omega[k];
    }
  } else if (d.type == DampingSpec::Type::Rayleigh) {
    t.modalC = (d.alpha + d.beta * t.omega.array().square()).matrix();
  } else if (d.type == DampingSpec::Type::Modal) {
    for (const ModalRatio& r : d.ratios)
      if (r.mode >= 1 && r.mode <= n) t.modalC[r.mode - 1] = 2.0 * r.zeta * t.omega[r.mode - 1];
  }
  return t;
}

Eigen::VectorXd substructureFrequencies(const RigSpec& rig, int leg, double interface, int count) {
  const FrameModel m = buildFrameModel(rig, {Location::onLeg(leg, interface)});
  // Internal DOFs: those of nodes of `leg` strictly below the interface (the pivot's free
  // DOFs included); everything else is held.
  std::vector<int> dofs;
  for (const FrameNode& nd : m.nodes())
    if (nd.leg == leg && nd.height < interface - 1e-9)
      for (const DofExpr& e : nd.dof)
        if (e.size() == 1 && std::abs(e[0].coeff - 1.0) < 1e-15) dofs.push_back(e[0].dof);
  std::sort(dofs.begin(), dofs.end());
  dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
  const int nr = static_cast<int>(dofs.size());
  Eigen::MatrixXd K(nr, nr), M(nr, nr);
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nr; ++j) {
      K(i, j) = m.K()(dofs[i], dofs[j]);
      M(i, j) = m.M()(dofs[i], dofs[j]);
    }
  Eigen::VectorXd w;
  Eigen::MatrixXd phi;
  solveModes(K, M, w, phi);
  return w.head(std::min<Eigen::Index>(count, w.size())) / (2.0 * std::numbers::pi);
}

double staticSwayCompliance(const RigSpec& rig) {
  RigSpec r = rig;
  for (LegSpec& l : r.legs) l.support.kr.reset();  // supports blocked for the legs test
  const FrameModel m = buildFrameModel(r);
  const Eigen::RowVectorXd sel = m.selector(Location::hull(), Component::U);
  const Eigen::VectorXd u = m.K().ldlt().solve(sel.transpose());
  return sel.dot(u);
}

ChannelOutput channelOutput(const FrameModel& m, const std::string& quantity, const Location& at,
                            const std::string& field) {
  ChannelOutput o;
  if (quantity == "force") {
    o.isForce = true;
    return o;
  }
  o.spec = outputForQuantity(quantity, at, field);
  o.row = m.selector(o.spec.at, o.spec.component);
  return o;
}

}  // namespace spud::vlab
