// ESIC external models. References: the ISIC model itself (structure::assemble of a beam
// model, an independent path through the matrices): K and M exported to CSV, OP4 (written
// here, by the test, in the OUTPUT4 dense layout) and HDF5 with 17 significant digits, then
// imported, must give the same free-free frequencies to 1e-10 relative (round-off of the
// eigen-solution; the matrices themselves round-trip exactly). The fixed-free flexibility
// route inverts G, so it is compared to 1e-8.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <string>

#include "tests/support/scratch.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/core/units.hpp"
#include "flexstab/io/hdf5_file.hpp"
#include "flexstab/structure/external_model.hpp"
#include "tests/support/op4_text.hpp"
#include "flexstab/structure/flexibility.hpp"
#include "flexstab/structure/mass_properties.hpp"
#include "flexstab/structure/normal_modes.hpp"

using namespace flexstab;
using namespace flexstab::structure;

namespace {

// A swept, slightly dihedral free beam with a tip mass: 8 elements, 9 nodes, 54 DOFs.
BeamModel internal_beam() {
  BeamModel b;
  ElasticAxis a;
  a.name = "wing";
  BeamProperties p;
  p.EI1 = 2e6, p.EI2 = 9e6, p.GJ = 1.2e6, p.EA = 5e8, p.mass_per_length = 30.0, p.pitch_inertia = 4.0;
  p.cg_offset = Vec3(0.1, 0.0, 0.0);
  for (int i = 0; i <= 8; ++i) a.nodes.push_back(Vec3(0.3 * i, 1.0 * i, 0.05 * i));
  a.elements.assign(8, p);
  b.add_axis(a);
  Mat3 J = Mat3::Identity() * 2.0;
  b.add_mass({0, 8}, 40.0, Vec3(0.2, 0.0, -0.1), J);
  return b;
}
AssembledModel internal_model() { return assemble(internal_beam()); }

std::string tmp(const std::string& name) { return (flexstab::support::scratch_dir() / ("esic_" + name)).string(); }

void write_csv(const std::string& path, const Eigen::MatrixXd& A, const std::string& header = "") {
  std::ofstream f(path);
  if (!header.empty()) f << "# " << header << "\n";
  f << std::setprecision(17);
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    for (Eigen::Index j = 0; j < A.cols(); ++j) f << (j ? "," : "") << A(i, j);
    f << "\n";
  }
}

Eigen::MatrixXd node_table(const AssembledModel& a) {
  Eigen::MatrixXd t(a.positions.size(), 4);
  for (std::size_t k = 0; k < a.positions.size(); ++k) t.row(k) << double(101 + k), a.positions[k].transpose();
  return t;
}

double max_rel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return ((a - b).cwiseAbs().array() / b.cwiseAbs().array()).maxCoeff();
}

}  // namespace

TEST(ExternalModel, CsvStiffnessAndMassGiveTheInternalFrequencies) {
  // Arrange
  const AssembledModel a = internal_model();
  write_csv(tmp("nodes.csv"), node_table(a), "id, x, y, z");
  write_csv(tmp("K.csv"), a.K, "stiffness, N/m");
  write_csv(tmp("M.csv"), a.M);
  ExternalCsvFiles files;
  files.nodes = tmp("nodes.csv"), files.stiffness = tmp("K.csv"), files.mass = tmp("M.csv");
  // Act
  const ExternalModel m = load_external_csv(files);
  const AssembledModel b = to_assembled(m);
  // Assert
  EXPECT_EQ((b.K - a.K).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::VectorXd wa = free_free_modes(a).elastic_omega(), wb = free_free_modes(b).elastic_omega();
  ASSERT_EQ(wa.size(), wb.size());
  EXPECT_LT(max_rel(wb, wa), 1e-10);
  const MassProperties pa = mass_properties(a), pb = mass_properties(b);
  EXPECT_NEAR(pb.mass, pa.mass, 1e-12 * pa.mass);
  EXPECT_LT((pb.cg - pa.cg).norm(), 1e-12);
}

// Units: the same beam written in inch-lbf-s (every property divided by its unit: NIST SP
// 811 constants, 1 in = 0.0254 m, 1 lbf = 4.4482216152605 N, mass in lbf s^2/in) and
// assembled there, gives K and M in those units; to_si of that external model must be the
// SI model: the same free-free frequencies (1e-10) and the same fixed-free flexibility
// (1e-10 of its largest entry), entry by entry the SI matrices.
TEST(ExternalModel, AModelInInchesConvertsToTheSiModel) {
  // Arrange: the beam in inches (a path independent of to_si: the element matrices are
  // formed in the deck's units).
  const core::UnitSystem in = core::unit_system("in-lbf");
  const BeamModel si = internal_beam();
  BeamModel deck;
  {
    ElasticAxis a = si.axis(0);
    for (auto& x : a.nodes) x /= in.length;
    for (auto& p : a.elements) {
      p.EI1 /= in.stiffness(), p.EI2 /= in.stiffness(), p.GJ /= in.stiffness(), p.EA /= in.force;
      p.mass_per_length /= in.mass_per_length(), p.pitch_inertia /= in.inertia_per_length(), p.cg_offset /= in.length;
    }
    deck.add_axis(a);
    const auto& m = si.masses()[0];
    deck.add_mass({0, 8}, m.mass / in.mass, m.offset / in.length, m.inertia / in.inertia());
  }
  const AssembledModel a = assemble(si), d = assemble(deck);
  ExternalModel ext;
  ext.source = "inch deck";
  for (std::size_t k = 0; k < d.positions.size(); ++k) ext.node_ids.push_back(101 + static_cast<int>(k)), ext.positions.push_back(d.positions[k]);
  ext.stiffness = d.K, ext.mass = d.M;
  // Act
  const AssembledModel b = to_assembled(to_si(ext, in));
  // Assert
  EXPECT_LT((b.K - a.K).cwiseAbs().maxCoeff(), 1e-10 * a.K.cwiseAbs().maxCoeff());
  EXPECT_LT((b.M - a.M).cwiseAbs().maxCoeff(), 1e-10 * a.M.cwiseAbs().maxCoeff());
  EXPECT_LT(max_rel(free_free_modes(b).elastic_omega(), free_free_modes(a).elastic_omega()), 1e-10);
  const Eigen::MatrixXd Ga = fixed_free_flexibility(a, 0), Gb = fixed_free_flexibility(b, 0);
  EXPECT_LT((Gb - Ga).cwiseAbs().maxCoeff(), 1e-10 * Ga.cwiseAbs().maxCoeff());
  EXPECT_NEAR(b.positions[8].y(), 8.0, 1e-12);
}

TEST(ExternalModel, Op4StiffnessAndMassGiveTheInternalFrequencies) {
  // Arrange: K and M in one OP4 file (K as form 6), nodes from CSV.
  const AssembledModel a = internal_model();
  std::ofstream(tmp("km.op4")) << flexstab::support::op4_text("KGG", a.K, 6) << flexstab::support::op4_text("MGG", a.M, 6);
  write_csv(tmp("nodes_op4.csv"), node_table(a));
  ExternalOp4Files files;
  files.op4 = {tmp("km.op4")}, files.nodes_csv = tmp("nodes_op4.csv"), files.stiffness = "KGG", files.mass = "mgg";
  // Act
  const AssembledModel b = to_assembled(load_external_op4(files));
  // Assert
  EXPECT_EQ((b.M - a.M).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT(max_rel(free_free_modes(b).elastic_omega(), free_free_modes(a).elastic_omega()), 1e-10);
}

TEST(ExternalModel, Hdf5RoundTripWithModesAndDofList) {
  // Arrange: the DOFs listed in reverse order (node id, component 1..6), matrices permuted
  // to match, plus the internal modes.
  const AssembledModel a = internal_model();
  const int n = a.dof_count();
  Eigen::VectorXi perm(n);  // file row r is model DOF perm(r)
  for (int r = 0; r < n; ++r) perm(r) = n - 1 - r;
  Eigen::MatrixXd Kf(n, n), Mf(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) Kf(i, j) = a.K(perm(i), perm(j)), Mf(i, j) = a.M(perm(i), perm(j));
  const NormalModes modes = free_free_modes(a, 4);
  Eigen::MatrixXd shapes(n, modes.shapes.cols());
  for (int i = 0; i < n; ++i) shapes.row(i) = modes.shapes.row(perm(i));
  std::vector<int> ids, dn, dc;
  for (std::size_t k = 0; k < a.positions.size(); ++k) ids.push_back(int(101 + k));
  for (int r = 0; r < n; ++r) dn.push_back(101 + perm(r) / 6), dc.push_back(perm(r) % 6 + 1);
  {
    io::H5File f = io::H5File::create(tmp("model.h5"));
    auto nodes = f.group("nodes");
    nodes.write("id", ids);
    nodes.write("xyz", Eigen::MatrixXd(node_table(a).rightCols(3)));
    auto dofs = f.group("dofs");
    dofs.write("node_id", dn);
    dofs.write("component", dc);
    f.write("stiffness", Kf);
    f.write("mass", Mf);
    auto g = f.group("modes");
    g.write("shapes", shapes);
    const Eigen::VectorXd hz = modes.hertz();
    g.write("frequency_hz", std::vector<double>(hz.data(), hz.data() + hz.size()));
  }
  // Act
  const ExternalModel m = load_external_hdf5(tmp("model.h5"));
  const AssembledModel b = to_assembled(m);
  // Assert
  EXPECT_EQ((b.K - a.K).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((m.mode_shapes - shapes).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(m.frequencies_hz.size(), 10);
  EXPECT_LT(max_rel(free_free_modes(b).elastic_omega(), free_free_modes(a).elastic_omega()), 1e-10);
}

TEST(ExternalModel, FixedFreeFlexibilityGivesTheFreeFreeStiffness) {
  // Arrange: G clamped at the root node (id 101), rows and columns of the root zero.
  const AssembledModel a = internal_model();
  ExternalModel m;
  m.source = "in-memory flexibility";
  for (std::size_t k = 0; k < a.positions.size(); ++k) m.node_ids.push_back(int(101 + k)), m.positions.push_back(a.positions[k]);
  m.flexibility = fixed_free_flexibility(a, 0);
  m.clamped_node_id = 101;
  m.mass = a.M;
  // Act
  const AssembledModel b = to_assembled(m);
  // Assert: same stiffness to the inversion's round-off, same free-free and cantilever modes.
  EXPECT_LT((b.K - a.K).cwiseAbs().maxCoeff(), 1e-8 * a.K.cwiseAbs().maxCoeff());
  EXPECT_LT(max_rel(free_free_modes(b).elastic_omega(), free_free_modes(a).elastic_omega()), 1e-8);
  EXPECT_LT(max_rel(cantilever_modes(b, 0, 6).omega, cantilever_modes(a, 0, 6).omega), 1e-8);
}

TEST(ExternalModel, RefusesNonSymmetricWrongSizeNanAndNegativeMass) {
  const AssembledModel a = internal_model();
  write_csv(tmp("n2.csv"), node_table(a));
  ExternalCsvFiles files;
  files.nodes = tmp("n2.csv"), files.mass = tmp("M2.csv");
  write_csv(tmp("M2.csv"), a.M);
  // Non-symmetric stiffness: one entry perturbed by 1e-6 of the largest.
  Eigen::MatrixXd K = a.K;
  K(3, 10) += 1e-6 * a.K.cwiseAbs().maxCoeff();
  write_csv(tmp("Kns.csv"), K);
  files.stiffness = tmp("Kns.csv");
  try {
    load_external_csv(files);
    FAIL() << "expected InputError (non-symmetric)";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("symmetric"), std::string::npos) << e.what();
  }
  // Wrong size: 48 x 48 for 9 nodes (54 DOFs): the message names the matrix file.
  write_csv(tmp("Ksmall.csv"), a.K.topLeftCorner(48, 48));
  files.stiffness = tmp("Ksmall.csv");
  try {
    load_external_csv(files);
    FAIL() << "expected InputError (size)";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), tmp("Ksmall.csv"));
  }
  // NaN in a CSV file: refused at its line (header line 1, data from line 2).
  {
    std::ofstream f(tmp("Knan.csv"));
    f << "# K\n1,2\nnan,4\n";
  }
  try {
    read_csv_matrix(tmp("Knan.csv"));
    FAIL() << "expected InputError (NaN)";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
  }
  // Ragged (non-square / non-rectangular) rows.
  {
    std::ofstream f(tmp("ragged.csv"));
    f << "1,2\n3\n";
  }
  EXPECT_THROW(read_csv_matrix(tmp("ragged.csv")), InputError);
  // Negative mass on the diagonal.
  Eigen::MatrixXd M = a.M;
  M(7, 7) = -1.0;
  write_csv(tmp("Mneg.csv"), M);
  write_csv(tmp("Kok.csv"), a.K);
  files.stiffness = tmp("Kok.csv"), files.mass = tmp("Mneg.csv");
  try {
    load_external_csv(files);
    FAIL() << "expected InputError (mass)";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.field()).find("mass diagonal (8)"), std::string::npos) << e.what();
  }
  // Both stiffness and flexibility, and a flexibility whose clamped node is not restrained.
  ExternalModel m;
  m.source = "in-memory";
  for (std::size_t k = 0; k < a.positions.size(); ++k) m.node_ids.push_back(int(101 + k)), m.positions.push_back(a.positions[k]);
  m.mass = a.M, m.stiffness = a.K, m.flexibility = fixed_free_flexibility(a, 0), m.clamped_node_id = 101;
  EXPECT_THROW(m.validate(), InputError);
  m.stiffness.resize(0, 0);
  m.clamped_node_id = 102;
  EXPECT_THROW(m.validate(), InputError);
}

// A DOF list naming a node id beyond int's range (1e30; a careless export) is refused at its
// line, not converted (that conversion is undefined behaviour: the sanitizers would stop).
TEST(ExternalModel, RefusesADofNodeIdBeyondTheIntegerRange) {
  // Arrange
  const AssembledModel a = internal_model();
  write_csv(tmp("n3.csv"), node_table(a));
  write_csv(tmp("K3.csv"), a.K);
  write_csv(tmp("M3.csv"), a.M);
  Eigen::MatrixXd dofs(a.dof_count(), 2);
  for (int r = 0; r < a.dof_count(); ++r) dofs.row(r) << double(101 + r / 6), double(r % 6 + 1);
  dofs(4, 0) = 1e30;
  write_csv(tmp("d3.csv"), dofs);
  ExternalCsvFiles files;
  files.nodes = tmp("n3.csv"), files.stiffness = tmp("K3.csv"), files.mass = tmp("M3.csv"), files.dofs = tmp("d3.csv");
  // Act, Assert
  try {
    load_external_csv(files);
    FAIL() << "expected InputError (node id 1e30)";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), tmp("d3.csv"));
    EXPECT_EQ(e.line(), 5) << e.what();
    EXPECT_EQ(e.field(), "dof node id") << e.what();
  }
}
