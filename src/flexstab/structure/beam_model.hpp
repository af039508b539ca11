// ISIC data model: the structure as elastic axes (FLEXSTAB, NASA CR-2361 / seed paper
// "FLEXSTAB STRUCTURAL MODELING": "the user supplies FLEXSTAB with the elastic axis
// geometry, and stiffness (EI, GJ) and mass information"). An axis is a chain of nodes
// joined by straight beam elements; axes are tied together by rigid joints; lumped
// masses (engines, stores, fuel) hang at nodes with offsets. SI units throughout.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "flexstab/core/units.hpp"

namespace flexstab::structure {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Stiffness and mass of one element (constant along it).
///
/// Local element axes: e1 along the element (node a -> node b); e3 the axis' plane normal
/// with its e1 component removed (out of the axis plane: "up" for a wing); e2 = e3 x e1
/// (in plane, chordwise for a wing). EI1 resists deflection along e3 (out-of-plane
/// bending), EI2 deflection along e2 (in-plane, chordwise bending).
///
/// Mass is the FLEXSTAB dumbbell section: mass per length at the c.g. offset, and a pitch
/// inertia per length about the elastic axis carried by masses on the line through the
/// axis and the c.g. (so it resists twist and the rotation normal to that line in the
/// section, not the rotation about the line itself).
struct BeamProperties {
  double EI1 = 0.0;  ///< N m^2, bending out of the axis plane (deflection along e3)
  double EI2 = 0.0;  ///< N m^2, bending in the axis plane (deflection along e2)
  double GJ = 0.0;   ///< N m^2, torsion
  /// N, axial; 0 means "not given": the axis is made nearly inextensible with
  /// EA = 1e3 max(EI1, EI2) / L^2 (axial compliance 1e-3 of one element's bending one).
  double EA = 0.0;
  double mass_per_length = 0.0;   ///< kg/m
  double pitch_inertia = 0.0;     ///< kg m (per length) about the elastic axis
  /// Global vector from the axis to the section c.g.; its component along the element
  /// is ignored. Must satisfy pitch_inertia >= mass_per_length |offset|^2.
  Vec3 cg_offset = Vec3::Zero();
};

/// Two masses per length fore and aft on the chord (FLEXSTAB's wing-panel dumbbell);
/// positions are signed distances from the elastic axis along the chord direction.
struct Dumbbell {
  double mass_fore = 0.0, position_fore = 0.0;  ///< kg/m, m
  double mass_aft = 0.0, position_aft = 0.0;    ///< kg/m, m
};

/// Mass, c.g. offset (along `chord`, a unit vector) and pitch inertia about the axis of a
/// dumbbell: m = m_f + m_a, e = (m_f x_f + m_a x_a) / m, I = m_f x_f^2 + m_a x_a^2.
void set_dumbbell(BeamProperties& p, const Dumbbell& d, const Vec3& chord);
/// The symmetric dumbbell (equal masses at e -/+ r, r = sqrt(I/m - e^2)) for a section.
Dumbbell dumbbell_of(double mass_per_length, double cg_offset, double pitch_inertia);

/// One elastic axis: n + 1 nodes, n elements.
struct ElasticAxis {
  std::string name;
  std::vector<Vec3> nodes;
  std::vector<BeamProperties> elements;
  /// Normal of the axis plane (the wing's plane; for a fuselage the plane of symmetry's
  /// normal or z). Must not be parallel to any element.
  Vec3 plane_normal = Vec3::UnitZ();
};

/// A node named by axis index and node index along it.
struct NodeRef {
  int axis = 0;
  int node = 0;
};

/// Rigid point mass with an offset from its node and its own inertia about its c.g.
struct ConcentratedMass {
  int node = 0;  ///< global node index
  double mass = 0.0;
  Vec3 offset = Vec3::Zero();        ///< global, node -> mass c.g.
  Mat3 inertia = Mat3::Zero();       ///< kg m^2, about its own c.g., global axes
};

/// Rigid link: the slave node moves with the master node (u_s = u_m + theta_m x d).
struct Joint {
  int master = 0;  ///< global node index
  int slave = 0;
};

/// The whole structural idealization. Nodes are numbered globally axis by axis.
class BeamModel {
 public:
  /// Validates the axis (>= 2 nodes, element count, positive stiffness and lengths,
  /// plane normal not along an element) and returns its index.
  int add_axis(ElasticAxis axis);
  void add_mass(NodeRef at, double mass, const Vec3& offset = Vec3::Zero(),
                const Mat3& inertia = Mat3::Zero());
  void add_joint(NodeRef master, NodeRef slave);

  int global_node(NodeRef r) const;
  int node_count() const { return static_cast<int>(positions_.size()); }
  int axis_count() const { return static_cast<int>(axes_.size()); }
  const Vec3& position(int node) const { return positions_.at(node); }
  const std::vector<Vec3>& positions() const { return positions_; }
  const ElasticAxis& axis(int i) const { return axes_.at(i); }
  const std::vector<ConcentratedMass>& masses() const { return masses_; }
  const std::vector<Joint>& joints() const { return joints_; }

 private:
  std::vector<ElasticAxis> axes_;
  std::vector<int> first_node_;
  std::vector<Vec3> positions_;
  std::vector<ConcentratedMass> masses_;
  std::vector<Joint> joints_;
};

/// The model converted from a consistent unit system (a NASTRAN deck's: lengths, masses
/// and forces in `units`, WTMASS already applied to every mass) to SI: positions and
/// offsets by the length factor L, EI and GJ by F L^2, EA by F, mass per length by m / L,
/// pitch inertia per length by m L, concentrated masses by m and their inertias by m L^2.
BeamModel to_si(const BeamModel& model, const core::UnitSystem& units);

}  // namespace flexstab::structure
