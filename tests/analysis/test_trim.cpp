// SD&SS trim and static stability parameters on a wing-tail airplane, each checked by a
// route independent of the one under test: the trimmed state fed back as user-specified
// trim parameters (option 3) has zero residuals; elevator per g and speed stability (the
// linearized trim equations, seed Table 2) against finite differences of full nonlinear
// trims; the neutral point as the c.g. position where C_m_alpha vanishes; the manoeuvre
// margin formula h_m - h = -C_m_alpha/C_L_alpha - C_m_q/(2 mu) (Etkin & Reid, Dynamics of
// Flight, 3rd ed., sec. 2.6).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "flexstab/analysis/static_stability.hpp"
#include "flexstab/analysis/trim.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Wing (chord 1, span 6, 2 deg incidence) with ailerons, an all-moving tail (chord 0.5,
/// span 2, 4 chords aft), a fin with a rudder and a vertical plate ahead; metres. With
/// `wing_polar`, the wing's sections carry a CDCL profile-drag polar.
config::AvlGeometry wing_tail(double xcg, const config::ProfilePolar& wing_polar = {}) {
  auto g = support::header(6.0, 1.0, 6.0, xcg);
  config::AvlSurface wing;
  wing.name = "wing";
  wing.nchord = 6;
  wing.yduplicate = true;
  config::AvlControl ail{"aileron", 1.0, 0.75, {0, 0, 0}, -1.0, 0};
  wing.sections = {support::section(0, 0, 0, 1.0, 12, 0.0, 2.0), support::section(0, 3, 0, 1.0, 0, 0.0, 2.0)};
  wing.sections[0].controls = {ail};
  wing.sections[1].controls = {ail};
  for (auto& sec : wing.sections) sec.cdcl = wing_polar;
  config::AvlSurface tail;
  tail.name = "tail";
  tail.nchord = 4;
  tail.yduplicate = true;
  config::AvlControl elev{"elevator", 1.0, 0.0, {0, 1, 0}, 1.0, 0};
  tail.sections = {support::section(4, 0, 0, 0.5, 6), support::section(4, 1, 0, 0.5)};
  tail.sections[0].controls = {elev};
  tail.sections[1].controls = {elev};
  config::AvlSurface fin;
  fin.name = "fin";
  fin.nchord = 4;
  config::AvlControl rud{"rudder", 1.0, 0.6, {0, 0, 1}, 1.0, 0};
  fin.sections = {support::section(4, 0, 0, 0.6, 5), support::section(4.2, 0, 1.0, 0.4)};
  fin.sections[0].controls = {rud};
  fin.sections[1].controls = {rud};
  // A vertical plate ahead of the c.g. stands for the fuselage's side force: without it
  // sideslip and rudder would act through the fin alone, at one lever arm, and could not
  // be told apart by the side-force and yawing-moment equations. It hangs below the wing
  // plane so that no control point lies on its trailing-vortex lines.
  config::AvlSurface body;
  body.name = "body side";
  body.nchord = 4;
  body.sections = {support::section(-3.0, 0, -0.7, 1.2, 3), support::section(-3.0, 0, -0.1, 1.2)};
  g.surfaces = {wing, tail, fin, body};
  return g;
}

struct Airplane {
  config::AvlGeometry g;
  geometry::PanelSet ps;
  std::unique_ptr<analysis::RigidAerodynamics> aero;
  explicit Airplane(double xcg, const config::ProfilePolar& wing_polar = {}, double mach = 0.3, bool rates = true)
      : g(wing_tail(xcg, wing_polar)), ps(geometry::build_panels(g)) {
    aero::AicOptions opt;
    opt.rates = rates;
    aero = std::make_unique<analysis::RigidAerodynamics>(ps, config::reference_of(g), mach, 0.0, opt);
  }
};

// 300 kg at 50 m/s, sea level: C_W = m g / (q S) = 0.3203.
constexpr double kMass = 300.0, kRho = 1.225;

analysis::TrimTarget target(double V, double n = 1.0) {
  analysis::TrimTarget t;
  t.weight = kMass * 9.80665;
  t.speed = V;
  t.dynamic_pressure = 0.5 * kRho * V * V;
  t.load_factor = n;
  t.pitch_control = 1;  // elevator
  return t;
}

}  // namespace

TEST(Trim, TrimmedStateFedBackAsGivenTrimHasZeroResiduals) {
  const Airplane a(0.30);
  const auto t = target(50.0);
  const analysis::TrimResult r = analysis::trim_symmetric(*a.aero, t, {});
  const analysis::TrimResult back = analysis::trim_residuals(*a.aero, t, r.condition);
  EXPECT_NEAR(r.coefficients.CL, kMass * 9.80665 / (t.dynamic_pressure * 6.0), 1e-12);
  EXPECT_LT(std::abs(back.lift_residual), 1e-12);
  EXPECT_LT(std::abs(back.moment_residual), 1e-12);
  EXPECT_GT(r.condition.alpha, 0.0);
  EXPECT_NEAR(back.thrust, back.coefficients.CD * t.dynamic_pressure * 6.0, 1e-9);
}

// Option 1 by hand (seed paper, "Trim Solution"; Etkin & Reid, 3rd ed., sec. 2.4 for the
// pull-up rate): to first order in the state, steady symmetric flight is the 2 x 2 system
//   CL_a alpha + CL_de de = n W / (q S) - CL_0 - CL_q qhat,
//   Cm_a alpha + Cm_de de =            - Cm_0 - Cm_q qhat,   qhat = (n - 1) g c / (2 V^2),
// with the derivatives stated as the linear-force model's table at the zero state, solved
// here by Cramer's rule. The model is not exactly linear in alpha (the body-axis force is
// rotated to stability axes and the induced drag is quadratic), so the two differ at
// second order: measured 0.2% of alpha at 2 deg, 1.2% at 6 deg. Asserted at light loads
// (|alpha| under 1 deg, elevator under 1.3 deg), where the hand and the full trims differ
// by 1.2-2.0e-4 deg (alpha) and 0.8-0.9e-4 deg (elevator): 2e-3 deg on each. A pull-up rate
// 10% off fails it by 0.004-0.08 deg; a wrong lift requirement by far more.
TEST(Trim, LightLoadTrimEqualsTheHandSolvedTwoByTwoSystem) {
  const auto g = wing_tail(0.30);
  const auto ps = geometry::build_panels(g);
  const analysis::RigidAerodynamics aero(ps, config::reference_of(g), 0.3, 0.0, {}, {}, aero::ForceModel::linear);
  analysis::FlightCondition zero;
  zero.delta.assign(ps.control_names.size(), 0.0);
  const auto z = aero.analyse(zero);
  const auto& d = z.derivatives;
  for (const auto& [mass, n] : {std::pair{100.0, 1.0}, {80.0, 1.4}, {60.0, 2.0}}) {
    auto t = target(50.0, n);
    t.weight = mass * t.g;
    const double qhat = (n - 1.0) * t.g * 1.0 / (2.0 * t.speed * t.speed);  // cref 1 m
    const double b1 = t.load_factor * t.weight / (t.dynamic_pressure * 6.0) - z.at_zero.CL - d.get("CL", "q") * qhat;
    const double b2 = -z.at_zero.Cm - d.get("Cm", "q") * qhat;
    const double a11 = d.get("CL", "alpha"), a12 = d.get("CL", "elevator");
    const double a21 = d.get("Cm", "alpha"), a22 = d.get("Cm", "elevator");
    const double det = a11 * a22 - a12 * a21;
    const double alpha = (b1 * a22 - a12 * b2) / det, de = (a11 * b2 - a21 * b1) / det;
    const auto r = analysis::trim_symmetric(aero, t, zero);
    std::printf("m %.0f n %.1f: hand alpha %.6f deg, elevator %.6f deg; trim %.6f, %.6f\n", mass, n, alpha / kDeg,
                de / kDeg, r.condition.alpha / kDeg, r.condition.delta[1] / kDeg);
    EXPECT_NEAR(r.condition.alpha / kDeg, alpha / kDeg, 2e-3) << "n " << n;
    EXPECT_NEAR(r.condition.delta[1] / kDeg, de / kDeg, 2e-3) << "n " << n;
    EXPECT_NEAR(r.condition.qhat, qhat, 1e-12) << "n " << n;
  }
}

TEST(Trim, ElevatorPerGEqualsTheSlopeOfPullUpTrims) {
  const Airplane a(0.30);
  const auto t1 = target(50.0, 1.0), t2 = target(50.0, 1.1);
  const auto r1 = analysis::trim_symmetric(*a.aero, t1, {});
  const auto r2 = analysis::trim_symmetric(*a.aero, t2, {});
  const auto s = analysis::static_stability(*a.aero, t1, r1, kMass, kRho);
  // Finite difference of two full trims (pull-up rate included): agreement to the
  // curvature of the trim curve in n, under 0.5% for dn = 0.1.
  const double fd = (r2.condition.delta[1] - r1.condition.delta[1]) / 0.1;
  ASSERT_TRUE(s.elevator_per_g);
  EXPECT_LT(*s.elevator_per_g, 0.0);  // more trailing-edge-up elevator per g
  EXPECT_NEAR(*s.elevator_per_g, fd, 5e-3 * std::abs(fd));
  EXPECT_NEAR(*s.alpha_per_g, (r2.condition.alpha - r1.condition.alpha) / 0.1,
              5e-3 * std::abs(*s.alpha_per_g));
}

// At a fixed Mach number (no speed derivatives: the model is built without them), the
// slope of trims in speed at one model.
TEST(Trim, SpeedStabilityAtFixedMachEqualsTheSlopeOfTrimsInSpeed) {
  const Airplane a(0.30, {}, 0.3, false);
  const auto t0 = target(49.5), t1 = target(50.0), t2 = target(50.5);
  const auto r0 = analysis::trim_symmetric(*a.aero, t0, {}), r2 = analysis::trim_symmetric(*a.aero, t2, {});
  const auto r1 = analysis::trim_symmetric(*a.aero, t1, {});
  const auto s = analysis::static_stability(*a.aero, t1, r1, kMass, kRho);
  // Central difference over +/- 1% of the speed: second-order error ~1e-4.
  const double fd = (r2.condition.delta[1] - r0.condition.delta[1]) / 1.0;
  ASSERT_TRUE(s.elevator_per_speed);
  EXPECT_GT(*s.elevator_per_speed, 0.0);  // a stable airplane needs down elevator to go faster
  EXPECT_NEAR(*s.elevator_per_speed, fd, 2e-3 * std::abs(fd));
}

// With compressibility: the speed derivatives C_L_u, C_m_u (M dC/dM) move the trim with
// speed as the Mach number moves with it (M = 0.3 V / 50 m/s here). Reference: trims at
// V = 50 -+ 0.5 m/s, each with its own airplane built at its own Mach number (new AIC),
// central difference (second-order error ~1e-4); the fixed-Mach figure differs by more
// than ten times the tolerance, so the test sees the speed derivatives' part.
TEST(Trim, SpeedStabilityWithCompressibilityEqualsTheSlopeOfTrimsAtTheirMachNumbers) {
  const Airplane a0(0.30, {}, 0.3 * 49.5 / 50.0), a1(0.30), a2(0.30, {}, 0.3 * 50.5 / 50.0);
  const Airplane fixed(0.30, {}, 0.3, false);
  const auto t0 = target(49.5), t1 = target(50.0), t2 = target(50.5);
  const auto r0 = analysis::trim_symmetric(*a0.aero, t0, {}), r2 = analysis::trim_symmetric(*a2.aero, t2, {});
  const auto r1 = analysis::trim_symmetric(*a1.aero, t1, {});
  const auto s = analysis::static_stability(*a1.aero, t1, r1, kMass, kRho);
  const auto sf = analysis::static_stability(*fixed.aero, t1, analysis::trim_symmetric(*fixed.aero, t1, {}), kMass, kRho);
  const double fd = (r2.condition.delta[1] - r0.condition.delta[1]) / 1.0;
  ASSERT_TRUE(s.elevator_per_speed && sf.elevator_per_speed);
  EXPECT_NEAR(*s.elevator_per_speed, fd, 2e-3 * std::abs(fd));
  EXPECT_GT(std::abs(*s.elevator_per_speed - *sf.elevator_per_speed), 10 * 2e-3 * std::abs(fd));
  EXPECT_NEAR(*s.alpha_per_speed, (r2.condition.alpha - r0.condition.alpha) / 1.0, 2e-3 * std::abs(*s.alpha_per_speed));
}

TEST(Trim, NeutralPointIsWhereCmAlphaVanishesAndMarginsFollowTheirFormulas) {
  const Airplane a(0.30);
  const auto t = target(50.0);
  const auto r = analysis::trim_residuals(*a.aero, t, {});  // at alpha = 0, elevator 0
  const auto s = analysis::static_stability(*a.aero, t, r, kMass, kRho);
  ASSERT_TRUE(s.neutral_point && s.static_margin && s.maneuver_margin);
  EXPECT_GT(*s.static_margin, 0.05);
  // The c.g. moved to the neutral point: C_m_alpha = 0 there, up to the drag's share of
  // the force normal to the body x axis that the moment transfer carries (the neutral
  // point is defined with C_L_alpha, as FLEXSTAB and AVL do): SM * C_D = O(1e-4) of C_L_alpha.
  const Airplane at_np(*s.neutral_point);
  const auto d = at_np.aero->analyse({}).derivatives;
  EXPECT_LT(std::abs(d.get("Cm", "alpha")), 2e-4 * std::abs(d.get("CL", "alpha")));
  // Manoeuvre margin by hand from the derivatives: mu = 2 m / (rho S c).
  const auto d0 = a.aero->analyse({}).derivatives;
  const double mu = 2.0 * kMass / (kRho * 6.0 * 1.0);
  EXPECT_NEAR(*s.maneuver_margin, -d0.get("Cm", "alpha") / d0.get("CL", "alpha") - d0.get("Cm", "q") / (2 * mu), 1e-12);
  EXPECT_GT(*s.maneuver_margin, *s.static_margin);  // pitch damping adds to the manoeuvre margin
}

TEST(Trim, UntrimmableConditionsSayWhichEquationCannotBeMet) {
  const Airplane a(0.30);
  auto t = target(50.0);
  t.pitch_control = 0;  // the aileron: antisymmetric, no lift and no pitching moment
  try {
    analysis::trim_symmetric(*a.aero, t, {});
    FAIL();
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find("lift and pitching-moment equations cannot be met"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'aileron'"), std::string::npos) << e.what();
  }
  auto heavy = target(10.0);  // C_W = 8: far beyond any linear-theory angle of attack
  try {
    analysis::trim_symmetric(*a.aero, heavy, {});
    FAIL();
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find("lift equation needs alpha beyond"), std::string::npos) << e.what();
  }
}

TEST(Trim, EngineOutAndBankedTrimsMeetEveryEquationAndReproduceThemselves) {
  // Arrange: a thrust yawing moment of 200 N m nose right (left engine out), then a 5 deg
  // bank with no thrust moment (a steady sideslip).
  const Airplane a(0.30);
  auto t = target(50.0);
  t.roll_control = 0;  // aileron
  t.yaw_control = 2;   // rudder
  t.yawing_moment = 200.0;
  // Act
  const auto r = analysis::trim_symmetric(*a.aero, t, {});
  const auto back = analysis::trim_residuals(*a.aero, t, r.condition);
  // Assert: all five equations, and the state fed back as given trim parameters.
  EXPECT_TRUE(r.lateral);
  for (double res : {back.lift_residual, back.moment_residual, back.side_residual, back.roll_residual, back.yaw_residual})
    EXPECT_LT(std::abs(res), 1e-12);
  EXPECT_NEAR(r.coefficients.Cn, -200.0 / (t.dynamic_pressure * 6.0 * 6.0), 1e-12);
  EXPECT_GT(std::abs(r.condition.delta[2]), 1e-3);  // the rudder holds the moment
  auto banked = target(50.0);
  banked.roll_control = 0, banked.yaw_control = 2, banked.bank = 5.0 * kDeg;
  const auto b = analysis::trim_symmetric(*a.aero, banked, {});
  EXPECT_NEAR(b.coefficients.CY, -kMass * 9.80665 * std::sin(5.0 * kDeg) / (banked.dynamic_pressure * 6.0), 1e-12);
  EXPECT_NEAR(b.coefficients.CL, kMass * 9.80665 * std::cos(5.0 * kDeg) / (banked.dynamic_pressure * 6.0), 1e-12);
  EXPECT_LT(std::abs(b.coefficients.Cl) + std::abs(b.coefficients.Cn), 1e-12);
  EXPECT_GT(std::abs(b.condition.beta), 1e-4);
}

TEST(Trim, LateralTrimWithTwoControlsOfTheSameEffectIsUntrimmable) {
  const Airplane a(0.30);
  auto t = target(50.0);
  t.roll_control = 2, t.yaw_control = 2;  // the rudder twice
  t.yawing_moment = 100.0;
  try {
    analysis::trim_symmetric(*a.aero, t, {});
    FAIL();
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find("side-force, rolling- and yawing-moment equations cannot be met"),
              std::string::npos) << e.what();
  }
}

TEST(Trim, MovingTheMomentReferenceEqualsRebuildingTheAirplaneThere) {
  // The c.g. moved 0.2 m aft and 0.1 m up by recombining the unit solutions, against a
  // new AIC solve with the reference there (every coefficient and derivative, rates too).
  const Airplane a(0.30), b(0.50);
  auto gb = wing_tail(0.50);
  gb.xyzref = {0.50, 0.0, 0.1};
  const auto psb = geometry::build_panels(gb);
  const analysis::RigidAerodynamics rebuilt(psb, config::reference_of(gb), 0.3, 0.0);
  const analysis::CoefficientModel moved = a.aero->moved(Eigen::Vector3d(0.50, 0.0, 0.1));
  const analysis::FlightCondition fc{0.05, 0.02, 0.01, 0.02, -0.01, {0.01, -0.02, 0.03}};
  const auto x = moved.analyse(fc), y = rebuilt.analyse(fc);
  EXPECT_LT((x.derivatives.value - y.derivatives.value).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(x.coefficients.Cm, y.coefficients.Cm, 1e-13);
  EXPECT_NEAR(x.coefficients.Cn, y.coefficients.Cn, 1e-13);
  EXPECT_NEAR(x.coefficients.CD, y.coefficients.CD, 1e-13);
}

TEST(Trim, NonlinearTableTrimMeetsTheTableComposedWithLinearIncrements) {
  // Arrange: a "wind-tunnel" table whose lift bends over (CL_table = CL_lin - 2 alpha^2)
  // and whose moment has a break (Cm_table = Cm_lin + 0.3 alpha^2), tabulated every 1 deg.
  const Airplane a(0.30);
  analysis::NonlinearTable table;
  for (int k = -4; k <= 16; ++k) {
    const double al = k * kDeg;
    const auto lin = a.aero->coefficients({al, 0, 0, 0, 0, {}});
    table.alpha.push_back(al);
    table.CL.push_back(lin.CL - 2.0 * al * al);
    table.Cm.push_back(lin.Cm + 0.3 * al * al);
  }
  const auto t = target(40.0);
  // Act
  const auto r = analysis::trim_with_table(*a.aero, *a.aero, table, t, {});
  // Assert, by composing independently: C = interp(table, alpha) + C_lin(state) - C_lin(alpha).
  const auto& fc = r.trim.condition;
  auto interp = [&](const std::vector<double>& v) {
    std::size_t k = 0;
    while (k + 2 < table.alpha.size() && fc.alpha > table.alpha[k + 1]) ++k;
    const double w = (fc.alpha - table.alpha[k]) / (table.alpha[k + 1] - table.alpha[k]);
    return v[k] + w * (v[k + 1] - v[k]);
  };
  const auto lin = a.aero->coefficients(fc), lin0 = a.aero->coefficients({fc.alpha, 0, 0, 0, 0, {}});
  const double CL = interp(table.CL) + lin.CL - lin0.CL, Cm = interp(table.Cm) + lin.Cm - lin0.Cm;
  EXPECT_NEAR(CL, t.weight / (t.dynamic_pressure * 6.0), 1e-10);
  EXPECT_NEAR(Cm, 0.0, 1e-10);
  // The bent lift curve needs more alpha than linear theory.
  const auto linear = analysis::trim_symmetric(*a.aero, t, {});
  EXPECT_GT(fc.alpha, linear.condition.alpha + 1e-3);
  EXPECT_GT(r.passes, 1);
  // A weight the table cannot lift is refused as untrimmable (the linearized step already
  // needs an alpha beyond linear theory's range, or beyond the table's).
  try {
    analysis::trim_with_table(*a.aero, *a.aero, table, target(15.0), {});
    FAIL();
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find("untrimmable"), std::string::npos) << e.what();
  }
}

TEST(Trim, GivenThrustSolvesThePathAngleThatAGivenPathAngleNeeds) {
  // Round trip: the thrust a 3 deg climb needs, given back as the thrust, gives 3 deg.
  const Airplane a(0.30);
  auto climb = target(50.0);
  climb.flight_path = 3.0 * kDeg;
  const auto r = analysis::trim_symmetric(*a.aero, climb, {});
  auto powered = target(50.0);
  powered.thrust = r.thrust;
  const auto p = analysis::trim_symmetric(*a.aero, powered, {});
  EXPECT_NEAR(p.flight_path, 3.0 * kDeg, 1e-10);
  EXPECT_NEAR(p.condition.alpha, r.condition.alpha, 1e-10);
  EXPECT_NEAR(p.thrust, r.thrust, 1e-8 * r.thrust);
  auto weak = target(50.0);
  weak.thrust = 1e6;  // far more than the weight: no steady path
  EXPECT_THROW(analysis::trim_symmetric(*a.aero, weak, {}), AnalysisError);
}

// Profile drag (CDCL) is in the trimmed drag and so in the thrust: at the trimmed state the
// drag is CDi + sum cd(cl_strip) A_strip / Sref over the wing's strips, evaluated here from
// the trimmed pressures (strip cl = sum dCp A / sum A, AVL 3.32 aero.f SFFORC; cdcl.f's law,
// config::profile_cd; level flight: no rates, no sideslip, so each strip's drag is along the
// wind).
TEST(Trim, TrimmedDragAndThrustIncludeTheWingsProfileDrag) {
  config::ProfilePolar polar;
  polar.v = {-0.5, 0.012, 0.3, 0.008, 1.2, 0.02};
  const Airplane a(0.30, polar), plain(0.30);
  const auto t = target(50.0);
  const auto r = analysis::trim_symmetric(*a.aero, t, {});
  const auto r0 = analysis::trim_symmetric(*plain.aero, t, {});
  const Eigen::VectorXd dcp = a.aero->pressures(r.condition);
  double cdv = 0;
  int strips = 0;
  for (const auto& st : a.ps.strips) {
    if (st.polar.empty()) continue;
    double load = 0, area = 0;
    for (int i = st.first_panel; i < st.first_panel + st.panel_count; ++i) load += dcp[i] * a.ps.area[i], area += a.ps.area[i];
    cdv += config::profile_cd(st.polar, load / area) * area / 6.0;
    EXPECT_EQ(a.ps.surfaces[st.surface].avl_index, 0);  // the wing or its image
    ++strips;
  }
  int wing_strips = 0;  // both halves, as strip matching cut them
  for (const auto& sf : a.ps.surfaces)
    if (sf.avl_index == 0) wing_strips += sf.strip_count;
  ASSERT_EQ(strips, wing_strips);
  EXPECT_GT(cdv, 0.008);
  EXPECT_NEAR(r.coefficients.CDv, cdv, 1e-12);
  EXPECT_NEAR(r.coefficients.CD, r.coefficients.CDi + cdv, 1e-12);
  EXPECT_NEAR(r.thrust, (r.coefficients.CDi + cdv) * t.dynamic_pressure * 6.0, 1e-9);
  EXPECT_LT(std::abs(r.lift_residual), 1e-12);
  EXPECT_LT(std::abs(r.moment_residual), 1e-12);
  // Against the plain airplane's trim: the same lift, so nearly the same induced drag.
  EXPECT_NEAR(r.thrust - r0.thrust, cdv * t.dynamic_pressure * 6.0, 0.01 * cdv * t.dynamic_pressure * 6.0);
}
