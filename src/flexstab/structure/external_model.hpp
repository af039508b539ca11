// ESIC: an external structural model (FLEXSTAB's "External Structural Influence
// Coefficients": the stiffness or flexibility and mass come from another program, e.g. a
// NASTRAN run, instead of ISIC's elastic axes). Node ids and coordinates, the DOFs the
// matrices act on (6 per node by default, or an explicit list), a stiffness OR a fixed-free
// flexibility, a mass matrix, optionally mode shapes and frequencies.
//
// Accepted idealizations (docs/input-structure.md, "External models"):
//  * stiffness K + mass M, free (K singular on the rigid-body motions) or restrained;
//  * fixed-free flexibility G + M: G restrained at one node (`clamped_node_id`) whose 6 rows
//    and columns are zero, the layout fixed_free_flexibility() returns. A clamp at one node
//    is a statically determinate support (six constraints, none redundant), so the
//    free-free stiffness follows exactly: the strain energy depends only on the motion
//    relative to the clamped node's rigid motion, e = u_r - R u_c, and is 1/2 e^T G_rr^-1 e,
//    hence K = T^T G_rr^-1 T with T = [I, -R] (R: the rigid-body motion of the other DOFs
//    for a unit motion of the clamped node).
// A free-free (mean-axis) flexibility alone is refused: it does not fix the support and the
// stiffness is not determined by it without the mass-weighted projector's convention.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "flexstab/core/units.hpp"
#include "flexstab/structure/beam_assembly.hpp"

namespace flexstab::structure {

/// One matrix row/column: a node (index into ExternalModel::node_ids) and a component
/// 0..5 (x, y, z translations, then rotations about x, y, z; basic axes).
struct ExternalDof {
  int node = 0;
  int component = 0;
};

struct ExternalModel {
  std::string source;                 ///< file (or files) it came from, for messages
  std::vector<int> node_ids;          ///< unique
  std::vector<Vec3> positions;        ///< m, global axes, one per node
  std::vector<ExternalDof> dofs;      ///< matrix order; empty: 6 per node, node by node
  Eigen::MatrixXd stiffness;          ///< N/m, N, N m per unit DOF; empty if not given
  Eigen::MatrixXd flexibility;        ///< inverse units; empty if not given
  int clamped_node_id = 0;            ///< node id the flexibility is restrained at
  Eigen::MatrixXd mass;               ///< kg, kg m, kg m^2
  Eigen::MatrixXd mode_shapes;        ///< DOFs x modes; optional
  Eigen::VectorXd frequencies_hz;     ///< one per mode; optional (given with the shapes)

  int dof_count() const { return dofs.empty() ? 6 * static_cast<int>(node_ids.size()) : static_cast<int>(dofs.size()); }
  /// The DOF list, expanded when implicit.
  std::vector<ExternalDof> dof_list() const;
  /// Index of a node id; InputError if absent.
  int node_index(int id) const;
  /// InputError (file = source, field, expected, found) on: duplicate node ids, positions
  /// count, a DOF outside the nodes or components 0..5 or listed twice, not exactly one of
  /// stiffness / flexibility, no mass, a matrix not square or not of order dof_count(), a
  /// NaN/Inf entry, asymmetry above 1e-8 of the largest entry, a negative diagonal term of
  /// the mass (or stiffness, flexibility), a flexibility whose clamped node is absent or
  /// whose clamped rows are not zero, mode shapes/frequencies of the wrong size.
  void validate() const;
};

/// The model in the ISIC assembled form (model DOFs = 6 per node, node by node; node_map
/// identity; no beam elements, so strain_energy() is 0 and free_free_modes reports the rigid
/// frequencies as 0). Validates first. Needs all 6 DOFs of every node (InputError otherwise);
/// a flexibility model is converted to its free-free stiffness (see the header comment):
/// AnalysisError if the restrained flexibility is not positive definite.
AssembledModel to_assembled(const ExternalModel& m);

/// The model converted from a consistent unit system (`units`: lengths, masses, forces;
/// masses already in that system's mass unit) to SI. With D = diag(L for a translation DOF,
/// 1 for a rotation), u_SI = D u: the stiffness becomes F L D^-1 K D^-1 and the mass
/// m L^2 D^-1 M D^-1 (the strain and kinetic energies, F L and m L^2 / s^2 per unit, are
/// unchanged), the flexibility D G D / (F L), the mode shapes D Phi; positions scale by L and
/// frequencies do not change.
ExternalModel to_si(const ExternalModel& model, const core::UnitSystem& units);

/// A matrix from a CSV file: one matrix per file, rows on lines, values separated by commas;
/// blank lines and lines starting with '#' are skipped. InputError (file, line) on a value
/// that is not a finite number or rows of different lengths.
Eigen::MatrixXd read_csv_matrix(const std::string& path);

/// Files of a CSV model. nodes: 4 columns id, x, y, z. dofs (optional): 2 columns node id,
/// component 1..6 (NASTRAN numbering). Matrices one per file; leave unused paths empty.
struct ExternalCsvFiles {
  std::string nodes, dofs, stiffness, flexibility, mass, mode_shapes, frequencies_hz;
  int clamped_node_id = 0;  ///< with flexibility
};
ExternalModel load_external_csv(const ExternalCsvFiles& files);

/// Matrices by name from formatted OP4 files (searched in order), nodes from a CSV file
/// (as above) or from an OP4 matrix of n rows [id x y z]. Unused names empty.
struct ExternalOp4Files {
  std::vector<std::string> op4;
  std::string nodes_csv, nodes_matrix;
  std::string dofs_csv;
  std::string stiffness, flexibility, mass, mode_shapes, frequencies_hz;  ///< matrix names
  int clamped_node_id = 0;
};
ExternalModel load_external_op4(const ExternalOp4Files& files);

/// HDF5 layout (datasets; matrices rows x cols, row major, as io::H5Group::write stores
/// them): /nodes/id (int, n), /nodes/xyz (n x 3), optional /dofs/node_id and
/// /dofs/component (int, 1..6), /stiffness or /flexibility (+ /clamped_node_id, int, 1),
/// /mass, optional /modes/shapes (DOFs x modes) and /modes/frequency_hz (modes).
ExternalModel load_external_hdf5(const std::string& path);

}  // namespace flexstab::structure
