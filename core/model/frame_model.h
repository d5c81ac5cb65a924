#pragma once
// The finite-element model of a rig: mesh, degrees of freedom and the assembled mass
// and stiffness matrices (damping lives in damping.h because modal damping needs the
// modes of these matrices).
//
// Degrees of freedom. Every node carries three displacement components (u, v, theta),
// each expressed as a linear combination of the model's free DOFs (a DofExpr). This one
// mechanism handles restraints (an empty expression), rigid-hull slaving of the leg tops
// (u_top = u_c - theta_c (y_top - y_c), v_top = v_c + theta_c (x_top - x_c)) and joints
// (coincident nodes sharing translations, own rotations, a spring between them).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/model/rig.h"

namespace spud {

struct DofTerm {
  int dof = 0;
  double coeff = 1.0;
};
using DofExpr = std::vector<DofTerm>;  // empty: the component is restrained (always 0)

enum class Component { U = 0, V = 1, Theta = 2 };

struct FrameNode {
  double x = 0.0, y = 0.0;  // m
  int leg = -1;             // leg index, -1 for a hull node
  double height = 0.0;      // m above the leg's pivot (leg nodes)
  DofExpr dof[3];           // u, v, theta
};

struct FrameElement {
  int node1 = 0, node2 = 0;
  int leg = -1;                       // -1 for a hull element
  double E = 0, I = 0, A = 0;         // of the in-plane beam (multiplicity included)
  double massPerLength = 0;           // kg/m, structural (all directions)
  double addedMassPerLength = 0;      // kg/m, hydrodynamic (transverse only)
  double axialCompression = 0;        // N, for the P-delta stiffness
};

// A spring k between two DOF expressions (b empty: to ground). Energy k (a-b)^2 / 2.
struct FrameSpring {
  DofExpr a, b;
  double k = 0.0;
  int leg = -1;          // leg it belongs to (-1: hull)
  double height = 0.0;   // where on the leg
  std::string label;     // "support FW kr", "joint FW hull kr"
};

struct FramePointMass {
  int node = 0;
  double mass = 0.0, rotaryInertia = 0.0;
  std::string label;
};

class FrameModel {
 public:
  int dofCount() const { return static_cast<int>(M_.rows()); }
  const Eigen::MatrixXd& M() const { return M_; }
  const Eigen::MatrixXd& K() const { return K_; }
  // The P-delta part of K (zero without geometric stiffness): K = K_elastic + Kg.
  const Eigen::MatrixXd& Kg() const { return Kg_; }
  const RigSpec& rig() const { return rig_; }
  const std::vector<FrameNode>& nodes() const { return nodes_; }
  const std::vector<FrameElement>& elements() const { return elements_; }
  const std::vector<FrameSpring>& springs() const { return springs_; }
  const std::vector<FramePointMass>& pointMasses() const { return masses_; }
  int hullNode() const { return hullNode_; }

  // Node at a location (a mesh station); throws InputError naming `field` otherwise.
  int nodeAt(const Location& loc, const std::string& field = "location") const;
  // Row vector r with component = r * q for the model DOFs q. A leg location between
  // nodes reads the element's interpolation (localShapeFunctions); the hull, a node.
  Eigen::RowVectorXd selector(const Location& loc, Component c) const;
  Eigen::RowVectorXd selector(int node, Component c) const;
  // Human-readable description of a DOF ("leg FW h=0.143 m u").
  std::string dofLabel(int dof) const;

 private:
  friend class FrameModelBuilder;
  RigSpec rig_;
  std::vector<FrameNode> nodes_;
  std::vector<FrameElement> elements_;
  std::vector<FrameSpring> springs_;
  std::vector<FramePointMass> masses_;
  std::vector<std::string> dofLabels_;
  int hullNode_ = -1;
  Eigen::MatrixXd M_, K_, Kg_;
};

// Builds the model. `stations` are locations that must be nodes (sensors, interface,
// load points) besides the lumped masses' locations. Validates the rig first.
FrameModel buildFrameModel(const RigSpec& rig, const std::vector<Location>& stations = {});

// Length (m) of an element.
double elementLength(const FrameModel& m, const FrameElement& e);

// Element matrices in global axes (6x6) for the element's current data.
Eigen::Matrix<double, 6, 6> elementStiffnessGlobal(const FrameModel& m, const FrameElement& e);
Eigen::Matrix<double, 6, 6> elementGeometricStiffnessGlobal(const FrameModel& m, const FrameElement& e);
Eigen::Matrix<double, 6, 6> elementMassGlobal(const FrameModel& m, const FrameElement& e);

// Adds s * a b^T (a, b DOF expressions) into the square matrix `target`.
void addOuter(Eigen::MatrixXd& target, const DofExpr& a, const DofExpr& b, double s);

}  // namespace spud
