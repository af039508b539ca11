// Aero-structure coupling of elastic axes: exactness on rigid-body motion and
// conservation of the transferred loads (the beam spline's defining properties, MSC
// Nastran Aeroelastic Analysis User's Guide sec. 2.3; virtual work for the transpose).
#include <gtest/gtest.h>

#include "flexstab/aero/boundary_conditions.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/structure/aero_coupling.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;
using structure::Vec3;

namespace {

/// A swept, dihedralled wing with a tail; the wing carried by a swept axis (and its image),
/// the tail (both halves) rigid on the wing root node. Lengths in feet (scale 0.3048) to
/// exercise the unit scaling.
struct Fixture {
  config::AvlGeometry g;
  geometry::PanelSet ps;
  structure::BeamModel model;
  structure::AssembledModel am;
  structure::AeroStructureCoupling c;
  static constexpr double scale = 0.3048;

  Fixture() {
    g = support::header(20.0, 2.0, 10.0);
    config::AvlSurface wing;
    wing.name = "wing";
    wing.nchord = 4;
    wing.yduplicate = true;
    wing.sections = {support::section(0, 0, 0, 2.5, 6), support::section(2.0, 5.0, 0.6, 1.2)};
    config::AvlSurface tail;
    tail.name = "tail";
    tail.nchord = 2;
    tail.yduplicate = true;
    tail.sections = {support::section(8, 0, 0.5, 1.0, 3), support::section(8.6, 2.0, 0.5, 0.6)};
    g.surfaces = {wing, tail};
    ps = geometry::build_panels(g);
    structure::BeamProperties p;
    p.EI1 = 1e6, p.EI2 = 1e7, p.GJ = 5e5, p.mass_per_length = 10, p.pitch_inertia = 1;
    for (int side : {+1, -1}) {
      structure::ElasticAxis a;
      a.name = side > 0 ? "wing" : "wing (image)";
      for (int k = 0; k <= 5; ++k)
        a.nodes.push_back(scale * Vec3(1.0 + 0.4 * k * 1.0, side * 1.0 * k, 0.12 * k));
      a.elements.assign(5, p);
      model.add_axis(a);
    }
    model.add_joint({0, 0}, {1, 0});
    am = structure::assemble(model);
    c = structure::couple(ps, scale, am, &model, loading());
  }
  structure::SurfaceLoading loading() const {
    return {{{0, "wing", +1, 0}, {1, "wing", -1, 0}}, {}, {{"tail", 0, model.global_node({0, 0}), 0}}};
  }
};

}  // namespace

TEST(AeroCoupling, RigidPitchOfTheStructureIsAnAngleOfAttack) {
  // Arrange: the rigid rotation about y, 1 rad, applied to every node.
  const Fixture f;
  const Eigen::VectorXd pitch = structure::rigid_body_modes(f.am).col(4);
  // Act
  const Eigen::VectorXd rhs = f.c.incidence(f.ps) * pitch;
  // Assert: on every panel (the wing on its axes, the tail on the root node) it is the
  // unit-alpha right-hand side (-e_z, the wind's z component), exactly.
  const Eigen::VectorXd alpha = aero::unit_right_hand_sides(f.ps, config::reference_of(f.g)).columns.col(2);
  for (std::size_t i = 0; i < f.ps.size(); ++i) EXPECT_NEAR(rhs(i), alpha(i), 1e-14) << "panel " << i;
  ASSERT_EQ(f.c.carried_by.size(), 4u);
  EXPECT_EQ(f.c.carried_by[2], "tail: node 0 (rigid)");
}

TEST(AeroCoupling, RigidBodyMotionMovesEveryCarriedCentroidRigidly) {
  const Fixture f;
  const Vec3 ref(0.3, -0.2, 0.1);
  const Eigen::MatrixXd R = structure::rigid_body_modes(f.am, ref);
  const Eigen::MatrixXd U = f.c.translation * R;
  double worst = 0.0;
  for (std::size_t i = 0; i < f.ps.size(); ++i) {
    const Vec3 P = f.ps.centroid(i) * Fixture::scale;
    for (int k = 0; k < 6; ++k) {
      const Vec3 expected = k < 3 ? Vec3(Vec3::Unit(k)) : Vec3(Vec3::Unit(k - 3).cross(P - ref));
      worst = std::max(worst, (U.block(3 * i, k, 3, 1) - expected).norm());
    }
  }
  EXPECT_LT(worst, 1e-14);
}

// The elastic motion's normalwash (translation_incidence, the residual-elastic modes'
// velocity columns) on a rigid-body velocity is the flight mechanics' own: a rigid rotation
// rate Omega about the reference point gives the unit rotation right-hand side (per Omega/V,
// geometry lengths: the structure's metres divided by the scale), a translation velocity
// along k the opposite of the wind component k. Exact on the carried panels (the beam
// spline moves them rigidly) and on the tail riding on the root node.
TEST(AeroCoupling, NormalwashOfARigidVelocityIsTheRotationAndWindColumns) {
  // Arrange
  const Fixture f;
  aero::Reference ref = config::reference_of(f.g);
  ref.point = Eigen::Vector3d(0.7, 0.0, 0.2);
  const Eigen::MatrixXd R = structure::rigid_body_modes(f.am, ref.point * Fixture::scale);
  // Act
  const Eigen::MatrixXd rhs = f.c.translation_incidence(f.ps) * R;
  // Assert
  const Eigen::MatrixXd unit = aero::unit_right_hand_sides(f.ps, ref).columns;
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < f.ps.size(); ++i)
    for (int k = 0; k < 6; ++k) {
      const Eigen::Index r = static_cast<Eigen::Index>(i);
      const double expected =
          k < 3 ? -unit(r, aero::UnitRhs::wind + k) : Fixture::scale * unit(r, aero::UnitRhs::rotation + k - 3);
      worst = std::max(worst, std::abs(rhs(r, k) - expected));
      scale = std::max(scale, std::abs(expected));
    }
  EXPECT_GT(scale, 0.5);
  EXPECT_LT(worst, 1e-13 * scale);
}

TEST(AeroCoupling, LoadTransferConservesTotalForceAndMoment) {
  // Arrange: an arbitrary pressure distribution.
  const Fixture f;
  const Eigen::VectorXd dcp = Eigen::VectorXd::Random(static_cast<Eigen::Index>(f.ps.size()));
  const Vec3 ref(1.0, 0.5, -0.3);
  // Act: nodal loads; their resultant about ref through the rigid modes (virtual work).
  const Eigen::VectorXd F = f.c.load(f.ps, Fixture::scale) * dcp;
  const Eigen::VectorXd resultant = structure::rigid_body_modes(f.am, ref).transpose() * F;
  // Assert: equal to the panel forces' own resultant over every panel (the rigid tail's
  // loads go into its node: nothing is lost).
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (std::size_t i = 0; i < f.ps.size(); ++i) {
    const Vec3 fi = f.ps.normal(i) * f.ps.area[i] * Fixture::scale * Fixture::scale * dcp(i);
    force += fi;
    moment += (f.ps.centroid(i) * Fixture::scale - ref).cross(fi);
  }
  EXPECT_LT((resultant.head<3>() - force).norm(), 1e-12 * force.norm());
  EXPECT_LT((resultant.tail<3>() - moment).norm(), 1e-12 * moment.norm());
}

TEST(AeroCoupling, AnAxisNamingAMissingSurfaceIsRefused) {
  const Fixture f;
  auto with_axes = [&](std::vector<structure::AxisLoading> axes) {
    auto l = f.loading();
    l.axes = std::move(axes);
    return structure::couple(f.ps, Fixture::scale, f.am, &f.model, l);
  };
  EXPECT_THROW(with_axes({{0, "wing", +1}, {1, "fin", -1}}), InputError);
  EXPECT_THROW(with_axes({{0, "wing", +1}, {1, "wing", +1}}), InputError);
}

TEST(AeroCoupling, ASurfaceCarriedByNothingIsRefusedWithItsName) {
  // Arrange: the tail's attachment left out.
  const Fixture f;
  auto l = f.loading();
  l.rigid.clear();
  // Act / Assert: refused, naming both halves of the tail.
  try {
    structure::couple(f.ps, Fixture::scale, f.am, &f.model, l);
    FAIL() << "an uncarried surface was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'tail', 'tail (YDUP)' carried by nothing"), std::string::npos) << e.what();
  }
}

TEST(AeroCoupling, ARigidSurfaceRidesOnItsNodeAndLoadsOnlyIt) {
  // Arrange: a motion of the root node alone (pitch 0.01 rad and heave 0.02 m), the other
  // nodes still; the tail on the root node at N.
  const Fixture f;
  const int node = f.model.global_node({0, 0});
  const Vec3 N = f.am.positions[node];
  Eigen::VectorXd full = Eigen::VectorXd::Zero(6 * static_cast<Eigen::Index>(f.am.positions.size()));
  // The image axis' root is tied to the root (the same point): it moves with it.
  for (const int n : {node, f.model.global_node({1, 0})}) full(6 * n + 2) = 0.02, full(6 * n + 4) = 0.01;
  // The model DOFs of that nodal motion: least squares through the expansion (exact: the
  // root node is independent, its slave moves as it does).
  const Eigen::MatrixXd T = f.am.expansion();
  const Eigen::VectorXd q = T.colPivHouseholderQr().solve(full);
  ASSERT_LT((T * q - full).norm(), 1e-12);
  // Act
  const Eigen::MatrixXd U = f.c.translation * q;
  // Assert: every tail centroid moves as u(N) + theta(N) x (P - N).
  double worst = 0.0;
  int tail = 0;
  for (std::size_t i = 0; i < f.ps.size(); ++i) {
    if (f.ps.surfaces[f.ps.strips[f.ps.strip[i]].surface].name.rfind("tail", 0) != 0) continue;
    ++tail;
    const Vec3 P = f.ps.centroid(i) * Fixture::scale;
    const Vec3 expected = Vec3(0, 0, 0.02) + Vec3(0, 0.01, 0).cross(P - N);
    worst = std::max(worst, (U.block(3 * static_cast<Eigen::Index>(i), 0, 3, 1) - expected).norm());
  }
  EXPECT_GT(tail, 0);
  EXPECT_LT(worst, 1e-15);
}

namespace {
/// A flat swept wing (no dihedral) carried by an infinite plate spline through the nodes
/// of a front and a rear spar (two beams of an external-style model), both halves.
struct PlateFixture {
  config::AvlGeometry g;
  geometry::PanelSet ps;
  structure::BeamModel model;
  structure::AssembledModel am;
  structure::AeroStructureCoupling c;
  PlateFixture() {
    g = support::header(20.0, 2.0, 10.0);
    config::AvlSurface wing;
    wing.name = "wing";
    wing.nchord = 4;
    wing.yduplicate = true;
    wing.sections = {support::section(0, 0, 0, 2.5, 6), support::section(2.0, 5.0, 0.0, 1.2)};
    g.surfaces = {wing};
    ps = geometry::build_panels(g);
    structure::BeamProperties p;
    p.EI1 = 1e6, p.EI2 = 1e7, p.GJ = 5e5, p.mass_per_length = 10, p.pitch_inertia = 1;
    for (double side : {1.0, -1.0})
      for (double x0 : {0.6, 1.9}) {
        structure::ElasticAxis a;
        a.name = "spar";
        for (int k = 0; k <= 5; ++k) a.nodes.push_back(Vec3(x0 + 0.35 * k, side * 1.0 * k + side * 1e-3, 0.0));
        a.elements.assign(5, p);
        model.add_axis(a);
      }
    am = structure::assemble(model);
    std::vector<int> right, left;
    for (int n = 0; n < model.node_count(); ++n) (model.position(n).y() > 0 ? right : left).push_back(n);
    c = structure::couple(ps, 1.0, am, nullptr, {{}, {{"wing", +1, right, {}, 0.0, 0}, {"wing", -1, left, {}, 0.0, 0}}, {}});
  }
};
}  // namespace

TEST(AeroCoupling, PlateSplineTurnsARigidPitchIntoAnAngleOfAttack) {
  // The IPS reproduces linear fields exactly (Harder & Desmarais 1972), so the slope of a
  // rigidly pitched set of grids is the pitch angle at every control point.
  const PlateFixture f;
  const Eigen::VectorXd pitch = structure::rigid_body_modes(f.am).col(4);
  const Eigen::VectorXd rhs = f.c.incidence(f.ps) * pitch;
  const Eigen::VectorXd alpha = aero::unit_right_hand_sides(f.ps, config::reference_of(f.g)).columns.col(2);
  EXPECT_LT((rhs - alpha).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(AeroCoupling, PlateSplineThroughRigidlyTiedGridsUsesTheirOwnPositions) {
  // Arrange: one straight spar per side (its nodes collinear: a plate spline through them
  // alone is not determined), each node carrying two grids 0.5 m fore and aft by rigid
  // links (RBAR-style). The spline goes through the grids' own positions and a grid moves
  // as u(N) + theta(N) x (G - N).
  PlateFixture f;
  structure::SurfaceLoading l;
  for (int side : {+1, -1}) {
    structure::PlateSplineLoading p{"wing", side, {}, {}, 0.0, 0};
    for (int n = 0; n < f.model.node_count(); ++n) {
      const Vec3 X = f.model.position(n);
      if (X.y() * side < 0 || std::abs(X.x() - (0.6 + 0.35 * std::abs(X.y()))) > 1e-2) continue;  // front spar only
      for (double dx : {-0.5, 0.5}) {
        p.nodes.push_back(n);
        p.points.push_back(X + Vec3(dx, 0, 0));
      }
    }
    l.plates.push_back(p);
  }
  // Act: a rigid pitch.
  const auto c = structure::couple(f.ps, 1.0, f.am, nullptr, l);
  const Eigen::VectorXd pitch = structure::rigid_body_modes(f.am).col(4);
  const Eigen::VectorXd rhs = c.incidence(f.ps) * pitch;
  // Assert: the pitch is the angle of attack (the tied grids' w is linear: exact).
  const Eigen::VectorXd alpha = aero::unit_right_hand_sides(f.ps, config::reference_of(f.g)).columns.col(2);
  EXPECT_LT((rhs - alpha).cwiseAbs().maxCoeff(), 1e-10);
  // Collapsed onto their nodes (the grids at the spar), the same spline is not determined.
  for (auto& p : l.plates) p.points.clear();
  EXPECT_THROW(structure::couple(f.ps, 1.0, f.am, nullptr, l), InputError);
}

TEST(AeroCoupling, PlateSplineNormalwashOfARigidPitchRateIsThePitchRateColumn) {
  // The plate spline carries the normal deflection, linear for a rigid pitch (exact), and
  // the flat wing's effective normal is the plate's: the pitch-rate column, exactly.
  const PlateFixture f;
  const Eigen::VectorXd pitch = structure::rigid_body_modes(f.am).col(4);
  const Eigen::VectorXd rhs = f.c.translation_incidence(f.ps) * pitch;
  aero::Reference ref = config::reference_of(f.g);
  ref.point.setZero();
  const Eigen::VectorXd q = aero::unit_right_hand_sides(f.ps, ref).columns.col(aero::UnitRhs::rotation + 1);
  EXPECT_GT(q.cwiseAbs().maxCoeff(), 0.5);
  EXPECT_LT((rhs - q).cwiseAbs().maxCoeff(), 1e-10 * q.cwiseAbs().maxCoeff());
}

TEST(AeroCoupling, PlateSplineLoadsConserveLiftAndItsMoments) {
  const PlateFixture f;
  const Eigen::VectorXd dcp = Eigen::VectorXd::Random(static_cast<Eigen::Index>(f.ps.size()));
  const Vec3 ref(1.0, 0.5, 0.0);
  const Eigen::VectorXd resultant = structure::rigid_body_modes(f.am, ref).transpose() * (f.c.load(f.ps, 1.0) * dcp);
  double Fz = 0, Mx = 0, My = 0;
  for (std::size_t i = 0; i < f.ps.size(); ++i) {
    const Vec3 fi = f.ps.normal(i) * f.ps.area[i] * dcp(i);
    const Vec3 m = (f.ps.centroid(i) - ref).cross(fi);
    Fz += fi.z(), Mx += m.x(), My += m.y();
  }
  // The plate spline carries the normal force (z here) and its moments about in-plane axes.
  EXPECT_NEAR(resultant(2), Fz, 1e-10 * std::abs(Fz) + 1e-12);
  EXPECT_NEAR(resultant(3), Mx, 1e-10 * (std::abs(Mx) + std::abs(Fz)));
  EXPECT_NEAR(resultant(4), My, 1e-10 * (std::abs(My) + std::abs(Fz)));
  EXPECT_NEAR(resultant(0), 0.0, 1e-12);
}

// AVL asetup.f (GDCALC): on a NOALBE surface the free stream does not enter the tangency, so
// a rotation of its normals adds no incidence; the other rows are -(e x w) . theta, w = x.
TEST(AeroCoupling, NoalbeSurfaceGetsNoElasticIncidence) {
  auto g = support::rectangular_wing(4.0, 2, 2);
  config::AvlSurface wall = g.surfaces[0];
  wall.name = "wall";
  wall.noalbe = true;
  for (auto& s : wall.sections) s.xle[0] += 5.0;
  g.surfaces.push_back(wall);
  const auto ps = geometry::build_panels(g);
  structure::AeroStructureCoupling c;
  const Eigen::Index n = static_cast<Eigen::Index>(ps.size());
  c.rotation = Eigen::MatrixXd::Zero(3 * n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    c.rotation(3 * i + 1, 0) = 1.0;  // dof 0: rotation about y (pitch) everywhere
    c.rotation(3 * i + 0, 1) = 0.5;  // dof 1: about x
  }
  const Eigen::MatrixXd B = c.incidence(ps);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (ps.surfaces[ps.strips[ps.strip[i]].surface].noalbe) {
      EXPECT_EQ(B.row(i).norm(), 0.0);
    } else {
      // e = +z: e x w = (0, 0, 1) x (1, 0, 0) = (0, 1, 0); a unit pitch gives -1, roll 0.
      EXPECT_NEAR(B(i, 0), -1.0, 1e-15);
      EXPECT_NEAR(B(i, 1), 0.0, 1e-15);
    }
  }
}

// A NASTRAN SPLINE2 through the nodes of an elastic axis, its rotations rigidly attached
// (DTHX = DTHY = 0), the spline axis along the elastic axis: the free beam through the
// nodes' deflections and slopes is the element's own cubic Hermite deflection and its twist
// is linear (structure/spline.hpp), so on an unswept wing the two mean the same attachment.
// Everything the static-elastic and the rate solutions take from the coupling (the elastic
// incidence, the load transfer and the normalwash of the structure's velocity) agrees to
// round-off (1e-12 of the largest entry): the elastic derivatives are the same numbers.
// (On a swept axis they differ by design: the spline's box slopes are the derivative of its
// cubic, the axis' the linear interpolation of the nodal rotations.)
TEST(AeroCoupling, LinearSplineThroughTheAxisNodesIsTheAxisAttachment) {
  // Arrange: an unswept wing (x 0 .. 2 at every station), the axis at x = 0.8 from the root
  // to the tip with unequal elements, and its image.
  config::AvlGeometry g = support::header(20.0, 2.0, 10.0);
  config::AvlSurface wing;
  wing.name = "wing";
  wing.nchord = 4;
  wing.yduplicate = true;
  wing.sections = {support::section(0, 0, 0, 2.0, 7), support::section(0, 5.0, 0, 2.0)};
  g.surfaces = {wing};
  const geometry::PanelSet ps = geometry::build_panels(g);
  structure::BeamModel model;
  structure::BeamProperties p;
  p.EI1 = 1e6, p.EI2 = 1e7, p.GJ = 5e5, p.mass_per_length = 10, p.pitch_inertia = 1;
  const double ys[5] = {0.0, 1.0, 2.5, 3.5, 5.0};
  for (int side : {+1, -1}) {
    structure::ElasticAxis a;
    a.name = side > 0 ? "wing" : "wing (image)";
    for (double y : ys) a.nodes.push_back(Vec3(0.8, side * y, 0.0));
    a.elements.assign(4, p);
    model.add_axis(a);
  }
  model.add_joint({0, 0}, {1, 0});
  const structure::AssembledModel am = structure::assemble(model);
  structure::SurfaceLoading by_axis{{{0, "wing", +1, 0}, {1, "wing", -1, 0}}, {}, {}, {}};
  structure::SurfaceLoading by_spline;
  for (int side : {+1, -1}) {
    structure::LinearSplineLoading l;
    l.surface = "wing";
    l.side = side;
    for (int k = 0; k < 5; ++k) l.nodes.push_back(model.global_node({side > 0 ? 0 : 1, k}));
    l.axis_origin = Vec3(0.8, 0.0, 0.0);
    l.axis_y = Vec3(0.0, side, 0.0);
    by_spline.lines.push_back(l);
  }
  // Act
  const auto a = structure::couple(ps, 1.0, am, &model, by_axis);
  const auto b = structure::couple(ps, 1.0, am, &model, by_spline);
  // Assert
  auto same = [](const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, const char* what) {
    ASSERT_EQ(x.rows(), y.rows()) << what;
    ASSERT_EQ(x.cols(), y.cols()) << what;
    const double big = y.cwiseAbs().maxCoeff();
    EXPECT_GT(big, 0.0) << what;
    EXPECT_LT((x - y).cwiseAbs().maxCoeff(), 1e-12 * big) << what;
  };
  same(a.incidence(ps), b.incidence(ps), "elastic incidence");
  same(a.load(ps, 1.0), b.load(ps, 1.0), "load transfer");
  same(a.translation_incidence(ps), b.translation_incidence(ps), "normalwash of the structure's velocity");
}
