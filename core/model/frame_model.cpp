#include "core/model/frame_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "core/model/beam_element.h"
#include "core/util/error.h"

namespace spud {

namespace {

constexpr double kStationTol = 1e-9;  // m: heights closer than this are one station

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Series combination of two rotational springs; nullopt is a rigid (infinite) spring.
std::optional<double> inSeries(std::optional<double> a, std::optional<double> b) {
  if (!a) return b;
  if (!b) return a;
  if (*a == 0.0 || *b == 0.0) return 0.0;
  return (*a * *b) / (*a + *b);
}

DofExpr minus(const DofExpr& a, const DofExpr& b) {
  DofExpr d = a;
  for (const DofTerm& t : b) d.push_back({t.dof, -t.coeff});
  return d;
}

}  // namespace

class FrameModelBuilder {
 public:
  FrameModelBuilder(const RigSpec& rig, const std::vector<Location>& stations) : rig_(rig), stations_(stations) {}

  FrameModel build() {
    m_.rig_ = rig_;
    makeHull();
    for (int i = 0; i < static_cast<int>(rig_.legs.size()); ++i) makeLeg(i);
    addLumpedMasses();
    assemble();
    return std::move(m_);
  }

 private:
  int newDof(const std::string& label) {
    m_.dofLabels_.push_back(label);
    return static_cast<int>(m_.dofLabels_.size()) - 1;
  }

  int addNode(FrameNode n) {
    m_.nodes_.push_back(std::move(n));
    return static_cast<int>(m_.nodes_.size()) - 1;
  }

  double hullCentreX() const {
    double sx = 0.0, sm = 0.0;
    for (const LegSpec& l : rig_.legs) {
      sx += l.x * l.multiplicity;
      sm += l.multiplicity;
    }
    return sx / sm;
  }
  double topY() const {
    double y = 0.0;
    for (const LegSpec& l : rig_.legs) y = std::max(y, l.length);
    return y;
  }

  void makeHull() {
    const double xc = hullCentreX(), yc = topY();
    if (rig_.hull.rigid) {
      FrameNode c;
      c.x = xc;
      c.y = yc;
      c.leg = -1;
      for (int k = 0; k < 3; ++k) c.dof[k] = {{newDof(std::string("hull ") + "uvt"[k])}};
      m_.hullNode_ = addNode(c);
      if (rig_.hull.mass > 0 || rig_.hull.rotaryInertia > 0)
        m_.masses_.push_back({m_.hullNode_, rig_.hull.mass, rig_.hull.rotaryInertia, "hull"});
      return;
    }
    // Beam hull between the outer leg tops, nodes at every leg top and the centre.
    std::vector<double> xs;
    double xmin = std::numeric_limits<double>::max(), xmax = -xmin;
    for (const LegSpec& l : rig_.legs) {
      xs.push_back(l.x);
      xmin = std::min(xmin, l.x);
      xmax = std::max(xmax, l.x);
    }
    const int ne = std::max(1, rig_.hull.elements);
    for (int k = 0; k <= ne; ++k) xs.push_back(xmin + (xmax - xmin) * k / ne);
    xs.push_back(xc);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end(), [](double a, double b) { return std::abs(a - b) < kStationTol; }),
             xs.end());
    const double span = xmax - xmin;
    int prev = -1;
    for (double x : xs) {
      FrameNode n;
      n.x = x;
      n.y = yc;
      n.leg = -1;
      for (int k = 0; k < 3; ++k) n.dof[k] = {{newDof("hull x=" + fmt(x) + " m " + "uvt"[k])}};
      const int id = addNode(n);
      if (std::abs(x - xc) < kStationTol) m_.hullNode_ = id;
      if (prev >= 0) {
        FrameElement e;
        e.node1 = prev;
        e.node2 = id;
        e.leg = -1;
        e.E = rig_.hull.E;
        e.I = rig_.hull.I;
        e.A = rig_.hull.A;
        e.massPerLength = rig_.hull.mass / span;
        m_.elements_.push_back(e);
      }
      prev = id;
    }
    if (rig_.hull.rotaryInertia > 0) m_.masses_.push_back({m_.hullNode_, 0.0, rig_.hull.rotaryInertia, "hull"});
  }

  // Node of the hull a leg top attaches to; for a rigid hull, the slaved expressions.
  void attachTop(FrameNode& top, const LegSpec& leg, int legIndex) {
    const FrameNode& hc = m_.nodes_[m_.hullNode_];
    DofExpr hullTheta;
    if (rig_.hull.rigid) {
      const int uc = hc.dof[0][0].dof, vc = hc.dof[1][0].dof, tc = hc.dof[2][0].dof;
      top.dof[0] = {{uc, 1.0}, {tc, -(top.y - hc.y)}};
      top.dof[1] = {{vc, 1.0}, {tc, (top.x - hc.x)}};
      hullTheta = {{tc, 1.0}};
    } else {
      const FrameNode* hn = nullptr;
      for (const FrameNode& n : m_.nodes_)
        if (n.leg < 0 && std::abs(n.x - top.x) < kStationTol) hn = &n;
      top.dof[0] = hn->dof[0];
      top.dof[1] = hn->dof[1];
      hullTheta = hn->dof[2];
    }
    if (!leg.joints.hullKr) {
      top.dof[2] = hullTheta;
    } else {
      top.dof[2] = {{newDof("leg " + leg.id + " top theta")}};
      FrameSpring s;
      s.a = top.dof[2];
      s.b = hullTheta;
      s.k = *leg.joints.hullKr;
      s.leg = legIndex;
      s.height = leg.length;
      s.label = "joint " + leg.id + " hull kr";
      m_.springs_.push_back(s);
    }
  }

  void makePivot(FrameNode& n, const LegSpec& leg, int legIndex) {
    const std::optional<double> ks[3] = {leg.support.kx, leg.support.ky,
                                         inSeries(leg.support.kr, leg.joints.supportKr)};
    const char* names[3] = {"kx", "ky", "kr"};
    for (int k = 0; k < 3; ++k) {
      if (!ks[k]) continue;  // rigid: restrained, no DOF
      n.dof[k] = {{newDof("leg " + leg.id + " pivot " + "uvt"[k])}};
      if (*ks[k] > 0.0) {
        FrameSpring s;
        s.a = n.dof[k];
        s.k = *ks[k];
        s.leg = legIndex;
        s.label = "support " + leg.id + " " + names[k];
        m_.springs_.push_back(s);
      }
    }
  }

  std::vector<double> legStations(int legIndex) const {
    const LegSpec& leg = rig_.legs[legIndex];
    std::vector<double> h = {0.0, leg.length};
    for (const Location& s : stations_)
      if (s.leg == legIndex) h.push_back(s.height);
    for (const LumpedMass& lm : rig_.lumpedMasses)
      if (lm.at.leg == legIndex) h.push_back(lm.at.height);
    std::sort(h.begin(), h.end());
    h.erase(std::unique(h.begin(), h.end(), [](double a, double b) { return std::abs(a - b) < kStationTol; }),
            h.end());
    // Subdivide each interval into equal elements no longer than max_element_length.
    std::vector<double> mesh = {h.front()};
    for (size_t i = 1; i < h.size(); ++i) {
      const double len = h[i] - h[i - 1];
      const int n = std::max(1, static_cast<int>(std::ceil(len / rig_.maxElementLength - 1e-9)));
      for (int k = 1; k <= n; ++k) mesh.push_back(k == n ? h[i] : h[i - 1] + len * k / n);
    }
    return mesh;
  }

  double legAxialCompression(const LegSpec& leg) const {
    if (!rig_.geometricStiffness) return 0.0;
    double total = 0.0;
    for (const LegSpec& l : rig_.legs) total += l.multiplicity;
    return rig_.hull.mass * rig_.gravity * leg.multiplicity / total;
  }

  void makeLeg(int legIndex) {
    const LegSpec& leg = rig_.legs[legIndex];
    const std::vector<double> mesh = legStations(legIndex);
    const double m = leg.multiplicity;
    double added = 0.0;
    if (rig_.water && leg.hydro) added = m * (leg.hydro->Cm - 1.0) * rig_.water->density * leg.hydro->Ae;
    int prev = -1;
    for (size_t i = 0; i < mesh.size(); ++i) {
      FrameNode n;
      n.x = leg.x;
      n.y = mesh[i];
      n.leg = legIndex;
      n.height = mesh[i];
      if (i == 0) {
        makePivot(n, leg, legIndex);
      } else if (i + 1 == mesh.size()) {
        attachTop(n, leg, legIndex);
      } else {
        for (int k = 0; k < 3; ++k) n.dof[k] = {{newDof("leg " + leg.id + " h=" + fmt(mesh[i]) + " m " + "uvt"[k])}};
      }
      const int id = addNode(n);
      if (prev >= 0) {
        FrameElement e;
        e.node1 = prev;
        e.node2 = id;
        e.leg = legIndex;
        e.E = leg.E;
        e.I = m * leg.I;
        e.A = m * leg.A;
        e.massPerLength = m * leg.density * leg.A;
        const double mid = 0.5 * (mesh[i - 1] + mesh[i]);
        if (rig_.water && mid < rig_.water->depth) e.addedMassPerLength = added;
        e.axialCompression = legAxialCompression(leg);
        m_.elements_.push_back(e);
      }
      prev = id;
    }
  }

  void addLumpedMasses() {
    for (size_t i = 0; i < rig_.lumpedMasses.size(); ++i) {
      const LumpedMass& lm = rig_.lumpedMasses[i];
      const int node = m_.nodeAt(lm.at, "rig.lumped_masses[" + std::to_string(i) + "].at");
      m_.masses_.push_back({node, lm.mass, lm.rotaryInertia, lm.label});
    }
  }

  void assemble() {
    const int n = static_cast<int>(m_.dofLabels_.size());
    m_.M_ = Eigen::MatrixXd::Zero(n, n);
    m_.K_ = Eigen::MatrixXd::Zero(n, n);
    m_.Kg_ = Eigen::MatrixXd::Zero(n, n);
    for (const FrameElement& e : m_.elements_) {
      const Matrix6d ke = elementStiffnessGlobal(m_, e), me = elementMassGlobal(m_, e);
      const Matrix6d kg = elementGeometricStiffnessGlobal(m_, e);
      const FrameNode& a = m_.nodes_[e.node1];
      const FrameNode& b = m_.nodes_[e.node2];
      const DofExpr* ex[6] = {&a.dof[0], &a.dof[1], &a.dof[2], &b.dof[0], &b.dof[1], &b.dof[2]};
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) {
          addOuter(m_.K_, *ex[r], *ex[c], ke(r, c));
          addOuter(m_.M_, *ex[r], *ex[c], me(r, c));
          addOuter(m_.Kg_, *ex[r], *ex[c], kg(r, c));
        }
    }
    for (const FrameSpring& s : m_.springs_) {
      const DofExpr d = minus(s.a, s.b);
      addOuter(m_.K_, d, d, s.k);
    }
    for (const FramePointMass& pm : m_.masses_) {
      const FrameNode& nd = m_.nodes_[pm.node];
      addOuter(m_.M_, nd.dof[0], nd.dof[0], pm.mass);
      addOuter(m_.M_, nd.dof[1], nd.dof[1], pm.mass);
      addOuter(m_.M_, nd.dof[2], nd.dof[2], pm.rotaryInertia);
    }
    // Symmetrise exactly (assembly sums in different orders).
    m_.K_ = 0.5 * (m_.K_ + m_.K_.transpose()).eval();
    m_.M_ = 0.5 * (m_.M_ + m_.M_.transpose()).eval();
    m_.Kg_ = 0.5 * (m_.Kg_ + m_.Kg_.transpose()).eval();
  }

  const RigSpec& rig_;
  const std::vector<Location>& stations_;
  FrameModel m_;
};

void addOuter(Eigen::MatrixXd& target, const DofExpr& a, const DofExpr& b, double s) {
  if (s == 0.0) return;
  for (const DofTerm& ta : a)
    for (const DofTerm& tb : b) target(ta.dof, tb.dof) += s * ta.coeff * tb.coeff;
}

namespace {
double elementGeometry(const FrameModel& m, const FrameElement& e, double* phi) {
  const FrameNode& a = m.nodes()[e.node1];
  const FrameNode& b = m.nodes()[e.node2];
  if (phi) *phi = std::atan2(b.y - a.y, b.x - a.x);
  return std::hypot(b.x - a.x, b.y - a.y);
}
}  // namespace

double elementLength(const FrameModel& m, const FrameElement& e) { return elementGeometry(m, e, nullptr); }

Matrix6d elementStiffnessGlobal(const FrameModel& m, const FrameElement& e) {
  double phi = 0.0;
  const double L = elementGeometry(m, e, &phi);
  Matrix6d k = localStiffness(e.E * e.A, e.E * e.I, L);
  if (e.axialCompression != 0.0) k += localGeometricStiffness(-e.axialCompression, L);
  const Matrix6d t = rotationToLocal(phi);
  return t.transpose() * k * t;
}

Matrix6d elementGeometricStiffnessGlobal(const FrameModel& m, const FrameElement& e) {
  double phi = 0.0;
  const double L = elementGeometry(m, e, &phi);
  const Matrix6d t = rotationToLocal(phi);
  return t.transpose() * localGeometricStiffness(-e.axialCompression, L) * t;
}

Matrix6d elementMassGlobal(const FrameModel& m, const FrameElement& e) {
  double phi = 0.0;
  const double L = elementGeometry(m, e, &phi);
  Matrix6d mm = localConsistentMass(e.massPerLength, L);
  if (e.addedMassPerLength != 0.0) mm += localTransverseMass(e.addedMassPerLength, L);
  const Matrix6d t = rotationToLocal(phi);
  return t.transpose() * mm * t;
}

namespace {
// The node of a leg location, or -1 when the location lies between nodes.
int legNodeAt(const std::vector<FrameNode>& nodes, const Location& loc) {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].leg == loc.leg && std::abs(nodes[i].height - loc.height) < kStationTol) return static_cast<int>(i);
  return -1;
}
}  // namespace

int FrameModel::nodeAt(const Location& loc, const std::string& field) const {
  if (loc.isHull()) return hullNode_;
  if (const int n = legNodeAt(nodes_, loc); n >= 0) return n;
  throw InputError(field, "no model node at leg " + std::to_string(loc.leg) + " height " + fmt(loc.height) +
                              " m (add it to the model's stations)");
}

Eigen::RowVectorXd FrameModel::selector(int node, Component c) const {
  Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(dofCount());
  for (const DofTerm& t : nodes_[node].dof[static_cast<int>(c)]) r[t.dof] += t.coeff;
  return r;
}

Eigen::RowVectorXd FrameModel::selector(const Location& loc, Component c) const {
  if (loc.isHull()) return selector(hullNode_, c);
  if (const int n = legNodeAt(nodes_, loc); n >= 0) return selector(n, c);
  // Between two nodes: the element's own interpolation, so that a sensor can sit anywhere
  // on a leg without a node of its own (a node would change the mesh, and a node a hair's
  // breadth from another one a tiny, ill-conditioned element).
  for (const FrameElement& e : elements_) {
    const FrameNode &a = nodes_[e.node1], &b = nodes_[e.node2];
    if (e.leg != loc.leg || a.leg != loc.leg || b.leg != loc.leg) continue;
    const double lo = std::min(a.height, b.height), hi = std::max(a.height, b.height);
    if (loc.height < lo || loc.height > hi) continue;
    double phi = 0.0;
    const double L = elementGeometry(*this, e, &phi);
    const Matrix6d t = rotationToLocal(phi);
    // Global (u, v, theta) of the point from the element's six global DOFs.
    const Eigen::Matrix<double, 3, 6> n = t.topLeftCorner<3, 3>().transpose() *
                                          localShapeFunctions((loc.height - a.height) / (b.height - a.height), L) * t;
    Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(dofCount());
    for (int k = 0; k < 3; ++k) {
      r += n(static_cast<int>(c), k) * selector(e.node1, static_cast<Component>(k));
      r += n(static_cast<int>(c), 3 + k) * selector(e.node2, static_cast<Component>(k));
    }
    return r;
  }
  return selector(nodeAt(loc), c);  // throws, naming the location
}

std::string FrameModel::dofLabel(int dof) const { return dofLabels_.at(static_cast<size_t>(dof)); }

FrameModel buildFrameModel(const RigSpec& rig, const std::vector<Location>& stations) {
  validateRig(rig);
  for (size_t i = 0; i < stations.size(); ++i) validateLocation(rig, stations[i], "station " + std::to_string(i));
  return FrameModelBuilder(rig, stations).build();
}

}  // namespace spud
