// The vortex (Kutta-Joukowski) force model of aero/vortex_forces.hpp and the induced
// velocity behind it (aero/induced_velocity.hpp): what must hold whatever the geometry
// (symmetry, the linear limit, the linear model's pressure forces), and the drag balances
// of linear theory (near field = Trefftz plane subsonic; no leading-edge suction on a
// supersonic leading edge).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flexstab/aero/force_point_velocity.hpp"
#include "flexstab/aero/induced_velocity.hpp"
#include "flexstab/aero/vortex_forces.hpp"
#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/config/avl_reader.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/parallel/communicator.hpp"
#include "kernels/panel_influence.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;
constexpr double kDeg = std::numbers::pi / 180.0;

namespace {

/// A wing with dihedral, a horizontal tail with dihedral whose root meets a centreline fin's
/// root edge (coincident trailing lines of two surfaces), the transport example's layout.
config::AvlGeometry wing_tail_fin(int refine_chord = 4) {
  auto g = support::header(30.0, 1.5, 12.0, 1.0);
  config::AvlSurface w;
  w.name = "wing";
  w.nchord = refine_chord;
  w.cspace = 1.0;
  w.yduplicate = true;
  w.sections = {support::section(0, 0, 0, 2.0, 8, 1.0), support::section(0.8, 6, 0.4, 1.0)};
  config::AvlSurface t;
  t.name = "tail";
  t.nchord = refine_chord;
  t.yduplicate = true;
  t.sections = {support::section(5.0, 0, 0.5, 1.0, 4), support::section(5.5, 2.0, 0.7, 0.6)};
  config::AvlSurface f;
  f.name = "fin";
  f.nchord = refine_chord;
  f.sections = {support::section(4.6, 0, 0.5, 1.4, 4), support::section(5.4, 0, 2.0, 0.7)};
  g.surfaces = {w, t, f};
  return g;
}

analysis::FlightCondition at(double alpha_deg, double beta_deg = 0.0) {
  analysis::FlightCondition fc;
  fc.alpha = alpha_deg * kDeg;
  fc.beta = beta_deg * kDeg;
  return fc;
}

}  // namespace

// The symmetric shortcut (half the points, mirrored pressures; a centreline panel's image
// carries -dCp) must give the velocity of the whole evaluation: on the wing-tail-fin, and on
// an elliptic wing, whose tip strips have side-edge segments ~1e-9 long, closer together
// than the mirror tolerance (each point must get its own image, not a neighbour's).
TEST(InducedVelocity, MirroredEvaluationEqualsTheWholeOne) {
  for (const auto& g : {wing_tail_fin(), support::elliptic_wing(10.0, 6, 20)}) {
    const auto ps = geometry::build_panels(g);
    ASSERT_TRUE(ps.symmetric());
    const auto el = aero::vortex_elements(ps, 0.4);
    ASSERT_FALSE(el.mirror.empty());
    for (std::size_t p = 0; p < el.point_count(); ++p) {
      const int q = el.mirror[p];
      ASSERT_EQ(el.mirror[static_cast<std::size_t>(q)], static_cast<int>(p)) << g.title << " point " << p;
      EXPECT_NEAR(el.py[static_cast<std::size_t>(q)], -el.py[p], 1e-12 * g.bref) << g.title << " point " << p;
      EXPECT_NEAR(el.px[static_cast<std::size_t>(q)], el.px[p], 1e-12 * g.bref) << g.title << " point " << p;
    }
    Eigen::MatrixXd dcp = Eigen::MatrixXd::Random(static_cast<Eigen::Index>(ps.size()), 3);
    const std::vector<int> none;
    const auto half = aero::induced_velocity(ps, {el.px, el.py, el.pz, el.mirror}, 0.4, dcp, nullptr);
    const auto whole = aero::induced_velocity(ps, {el.px, el.py, el.pz, none}, 0.4, dcp, nullptr);
    ASSERT_TRUE(half.allFinite()) << g.title;
    // Points 1e-4 strip widths beside a line see velocities of order 1/delta whose gradient
    // turns the rounding of the mirrored coordinates into ~1e-12 of the largest value.
    EXPECT_LT((half - whole).cwiseAbs().maxCoeff(), 1e-10 * whole.cwiseAbs().maxCoeff()) << g.title;
  }
}

// Against the reference kernel summed point by point.
TEST(InducedVelocity, EqualsTheReferenceKernelSummedOverPanels) {
  const auto g = support::rectangular_wing(4.0, 3, 4);
  const auto ps = geometry::build_panels(g);
  const std::vector<double> x = {0.3, 1.7, 0.9}, y = {0.2, -0.8, 2.5}, z = {0.05, -0.3, 0.0};
  const std::vector<int> none;
  Eigen::MatrixXd dcp = Eigen::MatrixXd::Random(static_cast<Eigen::Index>(ps.size()), 2);
  for (double mach : {0.3, 1.8}) {
    const auto v = aero::induced_velocity(ps, {x, y, z, none}, mach, dcp, nullptr);
    const kernels::Points pts{3, x.data(), y.data(), z.data()};
    std::vector<double> u(3 * ps.size()), vv(u.size()), w(u.size());
    const kernels::VelocityTile tile{u.data(), vv.data(), w.data(), 3};
    if (mach < 1) kernels::velocity_tile_subsonic_reference(ps.kernel_panels(), pts, mach, {0, 3, 0, ps.size()}, tile);
    else kernels::velocity_tile_supersonic_reference(ps.kernel_panels(), pts, mach, {0, 3, 0, ps.size()}, tile);
    for (int c = 0; c < 2; ++c)
      for (int p = 0; p < 3; ++p) {
        double su = 0, sv = 0, sw = 0;
        for (std::size_t j = 0; j < ps.size(); ++j) {
          su += u[p + 3 * j] * dcp(static_cast<Eigen::Index>(j), c);
          sv += vv[p + 3 * j] * dcp(static_cast<Eigen::Index>(j), c);
          sw += w[p + 3 * j] * dcp(static_cast<Eigen::Index>(j), c);
        }
        const double scale = std::abs(su) + std::abs(sv) + std::abs(sw) + 1e-3;
        EXPECT_NEAR(v(3 * p, c), su, 1e-8 * scale);
        EXPECT_NEAR(v(3 * p + 1, c), sv, 1e-8 * scale);
        EXPECT_NEAR(v(3 * p + 2, c), sw, 1e-8 * scale);
      }
  }
}

// The mean-normalwash coefficients shared among the ranks (each computes every size-th
// list, then all are broadcast) are the serial ones bit for bit (run at 1 and 2 ranks).
TEST(VortexElements, CoefficientsSharedAmongRanksEqualTheSerialOnes) {
  const auto ps = geometry::build_panels(wing_tail_fin(3));
  const auto world = parallel::Communicator::world();
  const auto shared = aero::vortex_elements(ps, 0.4, &world), serial = aero::vortex_elements(ps, 0.4);
  ASSERT_EQ(shared.mean_coefficients.size(), serial.mean_coefficients.size());
  std::size_t count = 0;
  for (std::size_t j = 0; j < serial.mean_coefficients.size(); ++j) {
    EXPECT_EQ(shared.mean_coefficients[j], serial.mean_coefficients[j]) << "panel " << j;
    count += serial.mean_coefficients[j].size();
  }
  ASSERT_EQ(shared.segments.size(), serial.segments.size());
  for (std::size_t g = 0; g < serial.segments.size(); ++g)
    EXPECT_EQ(shared.segments[g].mean_coefficients, serial.segments[g].mean_coefficients) << "segment " << g;
  EXPECT_GT(count, ps.size());  // there is something to share
}

// The force points lie in their panels' planes, where induced_velocity takes the
// normalwash path (w_n n, the in-plane components being zero there): it must equal the
// velocity kernel's full path summed point by point (that kernel is tested against the
// reference off the sheet, tests/kernels), on a wing with dihedral, a tail with dihedral and
// a fin (panels of other planes take the full path), subsonic and supersonic.
TEST(InducedVelocity, CoplanarPathEqualsTheFullVelocityKernelAtTheForcePoints) {
  const auto g = wing_tail_fin(2);
  const auto ps = geometry::build_panels(g);
  const auto el = aero::vortex_elements(ps, 0.4);
  const std::vector<int> none;
  Eigen::MatrixXd dcp = Eigen::MatrixXd::Random(static_cast<Eigen::Index>(ps.size()), 2);
  const std::size_t np = el.point_count();
  for (double mach : {0.4, 1.6}) {
    const auto v = aero::induced_velocity(ps, {el.px, el.py, el.pz, none}, mach, dcp, nullptr);
    const kernels::Points pts{np, el.px.data(), el.py.data(), el.pz.data()};
    std::vector<double> u(np * ps.size()), vv(u.size()), w(u.size());
    kernels::velocity_tile(ps.kernel_panels(), pts, mach, {0, np, 0, ps.size()}, {u.data(), vv.data(), w.data(), np});
    double worst = 0.0;
    for (int c = 0; c < 2; ++c)
      for (std::size_t p = 0; p < np; ++p) {
        Eigen::Vector3d ref = Eigen::Vector3d::Zero();
        double scale = 0.0;
        for (std::size_t j = 0; j < ps.size(); ++j) {
          const double s = dcp(static_cast<Eigen::Index>(j), c);
          const std::size_t at = p + np * j;
          ref += s * Eigen::Vector3d(u[at], vv[at], w[at]);
          scale += std::abs(s) * (std::abs(u[at]) + std::abs(vv[at]) + std::abs(w[at]));
        }
        const Eigen::Vector3d got = v.block(3 * static_cast<Eigen::Index>(p), c, 3, 1);
        worst = std::max(worst, (got - ref).cwiseAbs().maxCoeff() / scale);
      }
    EXPECT_LT(worst, 1e-11) << "M " << mach;  // measured 1.2e-12 (cancellation beside the edge lines)
  }
}

// FLEXSTAB's linear model: force q A dCp n at the centroid, summed independently here.
TEST(LinearForces, ArePressureTimesNormalAtTheCentroids) {
  const auto g = wing_tail_fin();
  const auto ps = geometry::build_panels(g);
  const auto ref = config::reference_of(g);
  const analysis::RigidAerodynamics a(ps, ref, 0.5, 0.0, {}, {}, aero::ForceModel::linear);
  const auto fc = at(3.0, 2.0);
  const Eigen::VectorXd dcp = a.pressures(fc);
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < ps.size(); ++j) {
    const Eigen::Vector3d f = ps.area[j] * dcp(static_cast<Eigen::Index>(j)) * ps.normal(j) / ref.sref;
    F += f;
    M += (ps.centroid(j) - ref.point).cross(f);
  }
  const auto c = a.coefficients(fc);
  EXPECT_NEAR(c.CL, -F.x() * std::sin(fc.alpha) + F.z() * std::cos(fc.alpha), 1e-12);
  EXPECT_NEAR(c.CY, F.y(), 1e-12);
  EXPECT_NEAR(c.Cm, M.y() / ref.cref, 1e-12);
}

// At zero lift the second-order terms vanish: a flat planar wing's lift slope at alpha = 0
// is the same for both force models (the in-plane induced velocity of a planar sheet is 0).
TEST(VortexForces, LiftSlopeAtZeroLiftIsTheLinearOne) {
  const auto g = support::rectangular_wing(6.0, 6, 10, 1.0, 0.0);
  const auto ps = geometry::build_panels(g);
  const auto ref = config::reference_of(g);
  const analysis::RigidAerodynamics v(ps, ref, 0.3), l(ps, ref, 0.3, 0.0, {}, {}, aero::ForceModel::linear);
  const double clv = v.analyse({}).derivatives.get("CL", "alpha"), cll = l.analyse({}).derivatives.get("CL", "alpha");
  EXPECT_NEAR(clv, cll, 1e-12 * cll);
}

// At lift the Kutta-Joukowski force is perpendicular to the stream: in 2-D the lift is
// rho V Gamma = 2 pi sin(a) q c where the pressure force along the normal gives N cos(a),
// so the ratio tends to 1/cos(a) as the aspect ratio grows (induced effects vanish).
TEST(VortexForces, LiftOverPressureLiftTendsToOneOverCosAlphaIn2D) {
  double prev = 1.0;
  for (double aspect : {20.0, 60.0}) {
    const auto g = support::rectangular_wing(aspect, 6, static_cast<int>(aspect / 2), 1.0, 0.0);
    const auto ps = geometry::build_panels(g);
    const auto ref = config::reference_of(g);
    const analysis::RigidAerodynamics v(ps, ref, 0.3), l(ps, ref, 0.3, 0.0, {}, {}, aero::ForceModel::linear);
    const double gap = std::abs(v.coefficients(at(8.0)).CL / l.coefficients(at(8.0)).CL - 1.0 / std::cos(8.0 * kDeg));
    EXPECT_LT(gap, 0.7 * prev) << "A = " << aspect;
    prev = gap;
  }
  EXPECT_LT(prev, 0.001);
}

// Mirror symmetry with vortex forces: the symmetric + antisymmetric solution equals the
// full-span one, with sideslip, on a configuration whose tail root lies on the fin's root
// edge (the trailing lines of two surfaces coincide) and whose wing has dihedral.
TEST(VortexForces, HalfModelEqualsFullSpanWithSideslipOnAWingTailFin) {
  const auto g = wing_tail_fin();
  const auto ps = geometry::build_panels(g);
  const auto ref = config::reference_of(g);
  aero::AicOptions full;
  full.symmetry = aero::SymmetryMode::Full;
  const analysis::RigidAerodynamics half(ps, ref, 0.5), whole(ps, ref, 0.5, 0.0, full);
  const auto a = half.analyse(at(4.0, 3.0)), b = whole.analyse(at(4.0, 3.0));
  EXPECT_LT((a.derivatives.value - b.derivatives.value).cwiseAbs().maxCoeff(),
            1e-9 * b.derivatives.value.cwiseAbs().maxCoeff());
  EXPECT_NEAR(a.coefficients.CY, b.coefficients.CY, 1e-10);
  // Sideslip of 3 deg: the vortex model's side force is close to the linear one (the
  // second-order part is a few percent), not the 1/delta of an edge line seen from 1e-4 of
  // a strip width (what the coincident lines gave before their near fields were removed).
  const analysis::RigidAerodynamics lin(ps, ref, 0.5, 0.0, {}, {}, aero::ForceModel::linear);
  const double cy_lin = lin.coefficients(at(4.0, 3.0)).CY;
  EXPECT_NEAR(a.coefficients.CY, cy_lin, 0.15 * std::abs(cy_lin));
}

// A tilted (dihedral) wing: the vortex lift stays within the second-order difference of the
// linear one (the side-edge lines of tilted panels are evaluated either side, not on the
// line, where rounding would put the point off it).
TEST(VortexForces, DihedralWingLiftIsTheLinearOneToSecondOrder) {
  auto g = support::rectangular_wing(10.0, 4, 10);
  g.surfaces[0].sections[1].xle = {0.0, 5.0, 0.4};
  const auto ps = geometry::build_panels(g);
  const auto ref = config::reference_of(g);
  const analysis::RigidAerodynamics v(ps, ref, 0.0), l(ps, ref, 0.0, 0.0, {}, {}, aero::ForceModel::linear);
  EXPECT_NEAR(v.coefficients(at(4.0)).CL, l.coefficients(at(4.0)).CL, 0.005 * l.coefficients(at(4.0)).CL);
  EXPECT_NEAR(v.coefficients(at(4.0)).CY, 0.0, 1e-12);
}

// Subsonic, planar wings: the near-field drag with leading-edge suction equals the
// Trefftz-plane drag (Munk; linear theory), both Richardson-extrapolated (first order), 1%.
// Measured (docs/theory.md): rectangular A 10 cosine chord 0.07% / 0.2% / 0.3% at 80, 320,
// 1280 panels; tapered 1.3 / 0.9 / 0.6%; elliptic (pointed tip) 1.4 / 0.8 / 0.3%.
TEST(VortexForces, NearFieldDragEqualsTrefftzPlaneDragOnPlanarWings) {
  struct Case { const char* name; config::AvlGeometry g; double refine; };
  auto taper = support::rectangular_wing(7.0, 6, 10);
  taper.surfaces[0].sections[0].chord = 1.0;
  taper.surfaces[0].sections[1] = support::section(0.15, 3.5, 0.0, 0.4);
  taper.sref = 0.5 * (1.0 + 0.4) * 7.0;
  // The elliptic planform's pointed tip needs a finer start to be in the asymptotic range.
  for (const auto& c : {Case{"rectangular A 10, cosine chordwise", support::rectangular_wing(10.0, 4, 10, 1.0, 0.0), 1.0},
                        Case{"tapered 0.4", taper, 1.0}, Case{"elliptic A 10", support::elliptic_wing(10.0, 4, 10), 2.0}}) {
    double near[2], far[2];
    for (int level : {0, 1}) {
      geometry::PanelingOptions po;
      po.refine = c.refine * (level + 1.0);
      const auto ps = geometry::build_panels(c.g, po);
      const analysis::RigidAerodynamics a(ps, config::reference_of(c.g), 0.3);
      const auto r = a.analyse(at(4.0));
      near[level] = r.coefficients.CDi;
      far[level] = *r.CDi_trefftz;
    }
    const double near_x = 2 * near[1] - near[0], far_x = 2 * far[1] - far[0];
    EXPECT_NEAR(near_x, far_x, 0.01 * far_x) << c.name << ": near " << near[0] << ", " << near[1]
                                              << "; Trefftz " << far[0] << ", " << far[1];
  }
}

// Supersonic leading edges carry no suction: CD = CL tan(alpha) (the pressure force normal
// to the flat wing), here Bonney's rectangular wing at M 2 (every edge supersonic), the
// Richardson-extrapolated value within 0.3%. A subsonic leading edge (delta, m = 0.56)
// does carry suction: the drag falls well below CL tan(alpha).
TEST(VortexForces, SupersonicLeadingEdgesKeepThePressureDragSubsonicOnesGetSuction) {
  const auto rect = support::rectangular_wing(2.0, 8, 8);
  double cd[2], cl[2];
  for (int level : {0, 1}) {
    geometry::PanelingOptions po;
    po.cp_chord_fraction = 0.95;
    po.refine = level + 1.0;
    const auto ps = geometry::build_panels(rect, po);
    const analysis::RigidAerodynamics a(ps, config::reference_of(rect), 2.0);
    const auto c = a.coefficients(at(4.0));
    cd[level] = c.CDi, cl[level] = c.CL;
  }
  const double cdx = 2 * cd[1] - cd[0], clx = 2 * cl[1] - cl[0];
  EXPECT_NEAR(cdx, clx * std::tan(4.0 * kDeg), 0.003 * cdx);
  EXPECT_LT(std::abs(cd[1] - cl[1] * std::tan(4.0 * kDeg)), 0.7 * std::abs(cd[0] - cl[0] * std::tan(4.0 * kDeg)));

  const auto delta = support::delta_wing(2.0, 8, 12);
  geometry::PanelingOptions po;
  po.cp_chord_fraction = 0.95;
  const auto ps = geometry::build_panels(delta, po);
  const analysis::RigidAerodynamics a(ps, config::reference_of(delta), 1.5);
  const auto c = a.coefficients(at(4.0));
  EXPECT_LT(c.CDi, 0.8 * c.CL * std::tan(4.0 * kDeg));
  EXPECT_GT(c.CDi, 0.0);
}

// Where the edge suction is under-resolved the result says so: a pointed delta wing (A 2;
// near-field drag 17% below the Trefftz plane at 4 x 6 panels, docs/theory.md "Forces")
// warns, a rectangular wing (0.1%) does not, and neither does the linear model.
TEST(VortexForces, NearFieldDragFarFromTrefftzWarns) {
  const auto delta = support::delta_wing(2.0, 4, 6);
  const auto ps = geometry::build_panels(delta);
  const auto r = analysis::RigidAerodynamics(ps, config::reference_of(delta), 0.3).analyse(at(4.0));
  ASSERT_EQ(r.warnings.size(), 1u) << r.coefficients.CDi << " " << *r.CDi_trefftz;
  EXPECT_NE(r.warnings[0].find("Trefftz"), std::string::npos) << r.warnings[0];
  const auto lin = analysis::RigidAerodynamics(ps, config::reference_of(delta), 0.3, 0.0, {}, {}, aero::ForceModel::linear);
  EXPECT_TRUE(lin.analyse(at(4.0)).warnings.empty());

  const auto rect = support::rectangular_wing(10.0, 4, 10, 1.0, 0.0);
  const auto pr = geometry::build_panels(rect);
  EXPECT_TRUE(analysis::RigidAerodynamics(pr, config::reference_of(rect), 0.3).analyse(at(4.0)).warnings.empty());
}

// force_point_velocity (aero/force_point_velocity.hpp) evaluates a side-edge segment's far
// panels once, at its points' midpoint: the mean it gives must equal the mean of the two
// points' full evaluation to (delta / r)^2 ~ 1e-10 (tolerance 1e-9 of the largest mean
// velocity, every component, every segment; measured <= 4e-12, and 5e-9 when only the two
// strips a line bounds count as near, kNearOverOffset = 10), and the centroids' velocities unchanged; on the
// wing-tail-fin (dihedral breaks, a fin root on the tail root: sides not opposite), an
// elliptic wing (tiny tip segments) and a delta wing, with and without the mirrored
// evaluation, at 1 and 2 ranks. Supersonic: the two points' full evaluation itself.
TEST(ForcePointVelocity, SegmentMeansEqualTheTwoPointsFullEvaluation) {
  const auto world = parallel::Communicator::world();
  for (const auto& g : {wing_tail_fin(), support::elliptic_wing(10.0, 6, 20), support::delta_wing(2.0, 8, 12)}) {
    const auto ps = geometry::build_panels(g);
    for (double mach : {0.0, 0.6, 2.0}) {
      const auto el = aero::vortex_elements(ps, mach);
      Eigen::MatrixXd dcp(static_cast<Eigen::Index>(ps.size()), 2);
      for (Eigen::Index j = 0; j < dcp.rows(); ++j) dcp(j, 0) = 1.0 + 0.3 * std::sin(0.1 * j), dcp(j, 1) = std::cos(0.37 * j);
      const std::vector<int> none;
      for (bool mirrored : {true, false}) {
        const aero::FieldPoints pts{el.px, el.py, el.pz, mirrored ? el.mirror : none};
        const Eigen::MatrixXd exact = aero::induced_velocity(ps, pts, mach, dcp, &world);
        aero::VortexElements e2 = el;
        if (!mirrored) e2.mirror.clear();
        const Eigen::MatrixXd got = aero::force_point_velocity(ps, e2, mach, dcp, &world);
        ASSERT_EQ(got.rows(), exact.rows());
        const Eigen::Index n3 = 3 * static_cast<Eigen::Index>(ps.size());
        EXPECT_LT((got.topRows(n3) - exact.topRows(n3)).cwiseAbs().maxCoeff(), 1e-12 * exact.topRows(n3).cwiseAbs().maxCoeff())
            << g.title << " M " << mach;
        double worst = 0.0, largest = 0.0;
        for (const auto& s : el.segments) {
          const Eigen::MatrixXd m = 0.5 * (exact.middleRows(3 * s.points[0], 3) + exact.middleRows(3 * s.points[1], 3));
          largest = std::max(largest, m.cwiseAbs().maxCoeff());
          for (int side = 0; side < 2; ++side)
            worst = std::max(worst, (got.middleRows(3 * s.points[side], 3) - m).cwiseAbs().maxCoeff());
        }
        EXPECT_LT(worst, 1e-9 * largest) << g.title << " M " << mach << (mirrored ? " mirrored" : "");
        EXPECT_GT(largest, 0.0);
      }
    }
  }
}

// Panel visibility groups of induced_velocity: for any panel ranges (here ranges that cross
// surfaces and planes, overlap, and leave some points ungrouped), the velocity seen through
// the ranges alone plus the velocity seen through every panel but them is the whole
// velocity, point by point (1e-12 of the largest), mirrored or not.
TEST(InducedVelocity, OnlyAndAllButAGroupsRangesAddUpToEveryPanel) {
  const auto world = parallel::Communicator::world();
  const auto ps = geometry::build_panels(wing_tail_fin());
  const auto el = aero::vortex_elements(ps, 0.5);
  const int n = static_cast<int>(ps.size());
  Eigen::MatrixXd dcp(n, 2);
  for (int j = 0; j < n; ++j) dcp(j, 0) = 1.0 + 0.5 * std::sin(0.3 * j), dcp(j, 1) = std::cos(0.11 * j);
  // Groups by the point's x (mirror images share it): -1, 0, 1, 2.
  std::vector<int> group(el.point_count());
  for (std::size_t p = 0; p < group.size(); ++p) group[p] = static_cast<int>(std::floor(el.px[p])) % 4 - 1;
  const std::vector<std::vector<std::pair<int, int>>> ranges = {
      {{0, n / 3}, {n / 4, n / 2}}, {{n / 2 - 7, n - 3}}, {{5, 6}, {n - 10, n}}};
  const std::vector<int> none;
  for (bool mirrored : {true, false}) {
    const auto& mirror = mirrored ? el.mirror : none;
    const aero::FieldPoints every{el.px, el.py, el.pz, mirror};
    const aero::FieldPoints only{el.px, el.py, el.pz, mirror, &group, &ranges, true};
    const aero::FieldPoints rest{el.px, el.py, el.pz, mirror, &group, &ranges, false};
    const Eigen::MatrixXd all = aero::induced_velocity(ps, every, 0.5, dcp, &world);
    const Eigen::MatrixXd sum = aero::induced_velocity(ps, only, 0.5, dcp, &world) + aero::induced_velocity(ps, rest, 0.5, dcp, &world);
    // Ungrouped points (group -1) see every panel in both: twice the whole.
    Eigen::MatrixXd expect = all;
    for (std::size_t p = 0; p < group.size(); ++p)
      if (group[p] < 0) expect.middleRows(3 * static_cast<Eigen::Index>(p), 3) *= 2.0;
    EXPECT_LT((sum - expect).cwiseAbs().maxCoeff(), 1e-12 * all.cwiseAbs().maxCoeff()) << (mirrored ? "mirrored" : "whole");
  }
}
