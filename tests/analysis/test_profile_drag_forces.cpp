// Profile drag of CDCL strips in the coefficients (analysis/profile_drag_forces.hpp, through
// CoefficientModel), against sums evaluated here by hand from the model's own strip
// pressures and AVL's definitions (AVL 3.32 aero.f, SUBROUTINE SFFORC, the LVISC block):
// strip cl = sum_j dCp_j A_j / sum_j A_j, cd = cdcl.f's law (config::profile_cd, tested in
// tests/config/test_profile_drag.cpp), force q S_strip cd |v| v along the onset velocity v =
// w + (P - P_ref) x Omega/V at the strip's quarter-chord point P, acting there.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The polar of the AVL reference deck rect_a10_cdcl (tests/data/avl_reference): minimum
// drag 0.008 at cl 0.3, so the strips use both parabolas of cdcl.f at these angles.
config::ProfilePolar polar() {
  config::ProfilePolar p;
  p.v = {-0.5, 0.012, 0.3, 0.008, 1.2, 0.02};
  return p;
}

/// Rectangular wing A = 10 (chord 1, Sref 10), 8 x 20 panels per half, moments about x = 0.
config::AvlGeometry wing(bool with_polar) {
  auto g = support::rectangular_wing(10.0, 8, 20, 1.0, 1.0);
  if (with_polar)
    for (auto& s : g.surfaces[0].sections) s.cdcl = polar();
  return g;
}

struct Pair {
  config::AvlGeometry gp = wing(true), g0 = wing(false);
  geometry::PanelSet pp = geometry::build_panels(gp), p0 = geometry::build_panels(g0);
  analysis::RigidAerodynamics with{pp, config::reference_of(gp), 0.0};
  analysis::RigidAerodynamics without{p0, config::reference_of(g0), 0.0};
};

/// The hand sum: force (geometry axes, per q Sref) and moment about the reference point
/// (per q Sref, length units) of every strip's profile drag, from the model's pressures.
struct HandSum {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  double drag_coefficient_sum = 0;  ///< sum cd(cl) A / Sref
};
HandSum by_hand(const analysis::CoefficientModel& m, const analysis::FlightCondition& fc) {
  const auto& ps = m.panels();
  const auto& ref = m.reference();
  const Eigen::VectorXd dcp = m.pressures(fc);
  const Eigen::VectorXd c = m.combination(fc);
  const Eigen::Vector3d w = c.segment<3>(aero::UnitRhs::wind), om = c.segment<3>(aero::UnitRhs::rotation);
  HandSum h;
  for (const auto& st : ps.strips) {
    if (st.polar.empty()) continue;
    double load = 0, area = 0;
    for (int i = st.first_panel; i < st.first_panel + st.panel_count; ++i) {
      load += dcp[i] * ps.area[i];
      area += ps.area[i];
    }
    const double cd = config::profile_cd(st.polar, load / area);
    const Eigen::Vector3d arm = st.mid_le + Eigen::Vector3d(0.25 * st.chord, 0, 0) - ref.point;
    const Eigen::Vector3d v = w + arm.cross(om);  // aero.f: VEFF = VINF + RROT x WROT
    const Eigen::Vector3d f = cd * area / ref.sref * v.norm() * v;
    h.force += f;
    h.moment += arm.cross(f);
    h.drag_coefficient_sum += cd * area / ref.sref;
  }
  return h;
}

}  // namespace

// (a) At zero rates and sideslip the onset velocity is the unit wind, so CD gains exactly
// sum cd(cl_strip) A_strip / Sref; the force along the wind has no lift, and its moment about
// x = 0 is the quarter-chord arm times its vertical part: Cm = -(0.25) sin(alpha) sum / Cref.
TEST(ProfileDragForces, CdGainsTheSumOfStripProfileDragsFromTheStripPressures) {
  const Pair m;
  for (double al : {2.0, 6.0}) {
    analysis::FlightCondition fc;
    fc.alpha = al * kDeg;
    const auto cw = m.with.coefficients(fc), c0 = m.without.coefficients(fc);
    const HandSum h = by_hand(m.with, fc);
    ASSERT_GT(h.drag_coefficient_sum, 0.007) << "alpha " << al;
    EXPECT_NEAR(cw.CD - c0.CD, h.drag_coefficient_sum, 1e-10) << "alpha " << al;
    EXPECT_NEAR(cw.CDv, h.drag_coefficient_sum, 1e-10) << "alpha " << al;
    EXPECT_EQ(c0.CDv, 0.0);
    EXPECT_NEAR(cw.CDi, c0.CDi, 1e-12) << "the pressures and the induced drag are those without polar";
    EXPECT_NEAR(cw.CL, c0.CL, 1e-12) << "alpha " << al;
    EXPECT_NEAR(cw.Cm - c0.Cm, -0.25 * std::sin(fc.alpha) * h.drag_coefficient_sum, 1e-12) << "alpha " << al;
  }
}

// (b) The derivatives are those of the same sum: CD_alpha(with) - CD_alpha(without) against
// a central difference of the hand sum (h = 1e-5 rad: truncation ~1e-11).
TEST(ProfileDragForces, CdAlphaIncludesTheSlopeOfTheProfileDragSum) {
  const Pair m;
  constexpr double h = 1e-5;
  for (double al : {2.0, 6.0}) {
    analysis::FlightCondition fc, up, down;
    fc.alpha = al * kDeg;
    up.alpha = fc.alpha + h;
    down.alpha = fc.alpha - h;
    const double fd = (by_hand(m.with, up).drag_coefficient_sum - by_hand(m.with, down).drag_coefficient_sum) / (2 * h);
    const auto rw = m.with.analyse(fc), r0 = m.without.analyse(fc);
    const double ours = rw.derivatives.get("CD", "alpha") - r0.derivatives.get("CD", "alpha");
    ASSERT_GT(std::abs(fd), 1e-3) << "alpha " << al;
    EXPECT_NEAR(ours, fd, 1e-6) << "alpha " << al;
  }
}

// With rates and sideslip every strip sees its own onset velocity: all six coefficients
// change by the hand sum of the strip forces and moments, converted to stability axes as
// AVL prints them (Cl, Cn: Cl_body = -M_x/b, Cn_body = -M_z/b in geometry axes, x aft, z up,
// then rotated by alpha). A yaw rate speeds the left wing up: more drag there, nose to the
// left, Cn_r more negative (yaw damping from profile drag, Etkin & Reid, Dynamics of Flight,
// 3rd ed., sec. 5.8).
TEST(ProfileDragForces, RatesAndSideslipMoveEachStripsDragWithItsOwnOnsetVelocity) {
  const Pair m;
  analysis::FlightCondition fc;
  fc.alpha = 5 * kDeg;
  fc.beta = 3 * kDeg;
  fc.phat = 0.05;
  fc.qhat = 0.02;
  fc.rhat = -0.04;
  const auto cw = m.with.coefficients(fc), c0 = m.without.coefficients(fc);
  const HandSum hs = by_hand(m.with, fc);
  const double a = fc.alpha, b = m.with.reference().bref, cr = m.with.reference().cref;
  const Eigen::Vector3d f = hs.force, mo = hs.moment;
  const double clb = -mo.x() / b, cnb = -mo.z() / b;
  EXPECT_NEAR(cw.CD - c0.CD, f.x() * std::cos(a) + f.z() * std::sin(a), 1e-12);
  EXPECT_NEAR(cw.CDv, f.x() * std::cos(a) + f.z() * std::sin(a), 1e-12);
  EXPECT_NEAR(cw.CL - c0.CL, -f.x() * std::sin(a) + f.z() * std::cos(a), 1e-12);
  EXPECT_NEAR(cw.CY - c0.CY, f.y(), 1e-12);
  EXPECT_NEAR(cw.Cl - c0.Cl, clb * std::cos(a) + cnb * std::sin(a), 1e-12);
  EXPECT_NEAR(cw.Cm - c0.Cm, mo.y() / cr, 1e-12);
  EXPECT_NEAR(cw.Cn - c0.Cn, cnb * std::cos(a) - clb * std::sin(a), 1e-12);
  // Not trivially zero: sideslip and the rates give a side force and moments.
  EXPECT_GT(std::abs(f.y()), 1e-5);
  EXPECT_GT(std::abs(mo.z()), 1e-5);

  analysis::FlightCondition level;
  level.alpha = 5 * kDeg;
  const double dcnr = m.with.analyse(level).derivatives.get("Cn", "r") - m.without.analyse(level).derivatives.get("Cn", "r");
  EXPECT_LT(dcnr, 0.0);
}

// NOLOAD surfaces carry no force in AVL's totals (LFLOAD), profile drag included.
TEST(ProfileDragForces, NoloadSurfaceCarriesNoProfileDrag) {
  auto g = wing(true);
  g.surfaces[0].noload = true;
  const auto ps = geometry::build_panels(g);
  const analysis::RigidAerodynamics a(ps, config::reference_of(g), 0.0);
  analysis::FlightCondition fc;
  fc.alpha = 4 * kDeg;
  EXPECT_EQ(a.coefficients(fc).CDv, 0.0);
}
