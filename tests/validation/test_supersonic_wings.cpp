// Supersonic lifting surfaces against exact linear theory:
// P1 Ackeret, P2 rectangular wings (Bonney 1947), P3/P4 delta wings (Puckett 1946; Stewart 1946,
// Brown NACA TN 1183), roll strips outside the tip cones. Each case is run at two panel
// densities to show the error shrinking.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/support/solve.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;

namespace {
double beta_of(double m) { return std::sqrt(m * m - 1.0); }

/// True when panel i lies outside the tip Mach cone (x = B d from the tip leading edge) by
/// more than three discretization steps (below). In exact theory any point outside the cone carries the 2-D
/// pressure. In the discrete solution the panels straddling the cone boundary carry an
/// average pressure, and since every panel that touches a control point's forward cone
/// influences it, that first-order error reaches inboard by about one strip per chordwise
/// row, decaying as it goes (measured at M = 2, 10 x 40 panels: 0.7% at 2.5 strip widths,
/// 0.5% at 2.7). The step per row is the larger of a strip width and a panel chord's Mach
/// spread c_panel / B, so three of those is the band in which panels are not yet 'interior'.
bool outside_tip_cone_domain(const geometry::PanelSet& ps, std::size_t i, double aspect, double B) {
  const double width = std::abs(ps.yb[i] - ps.ya[i]);
  const double d = 0.5 * aspect - std::max(std::abs(ps.ya[i]), std::abs(ps.yb[i]));
  const double step = std::max(width, 0.5 * (ps.ca[i] + ps.cb[i]) / B);
  return d > ps.cpx[i] / B + 3.0 * step;
}
}  // namespace

struct RectCase { double mach, aspect, cla, xac; };
class RectangularWing : public ::testing::TestWithParam<RectCase> {};

// P2: CL_alpha = (4/B)(1 - 1/(2 B A)), x_ac/c = (3BA - 2)/(6BA - 3) for B A >= 1.
// Constant-pressure panels converge at first order here: measured at 8 x 6A, 16 x 12A,
// 32 x 24A, 64 x 48A panels per half, the CL_alpha error is +0.37/+0.19/+0.097/+0.049% at
// M 1.414 A 2, +1.18/+0.60/+0.30/+0.15% at M 2 A 2, +0.36/+0.19/+0.093% at M 1.5 A 3,
// +1.51/+0.78/+0.39/+0.20% at M 3 A 2 (ratio 0.51 per halving); the Richardson value from
// 16 x 12A and 32 x 24A is within +0.002..+0.010% and its x_ac within -0.0001 c.
// Asserted: the error ratio of the two levels below 0.6, the finer level within 0.5%, the
// extrapolated value within 0.03% and its x_ac within 3e-4 c.
TEST_P(RectangularWing, LiftSlopeAndAerodynamicCentreConvergeToBonney) {
  const auto [mach, aspect, cla_table, xac_table] = GetParam();
  const double B = beta_of(mach), BA = B * aspect;
  const double cla_exact = 4.0 / B * (1.0 - 1.0 / (2.0 * BA)), xac_exact = (3.0 * BA - 2.0) / (6.0 * BA - 3.0);
  ASSERT_NEAR(cla_exact, cla_table, 1e-4);  // the parameters as Bonney's table rounds them
  ASSERT_NEAR(xac_exact, xac_table, 1e-4);
  double cla[2], xnp[2];
  for (int level : {1, 2}) {
    const int nc = 8 << level, ns = static_cast<int>(std::lround(6 * aspect)) << level;
    const auto s = support::solve(support::rectangular_wing(aspect, nc, ns), mach);
    cla[level - 1] = s.result.derivatives.get("CL", "alpha");
    ASSERT_TRUE(s.result.x_np);
    xnp[level - 1] = *s.result.x_np;
  }
  const double err1 = cla[0] / cla_exact - 1.0, err2 = cla[1] / cla_exact - 1.0;
  EXPECT_LT(std::abs(err2), 0.6 * std::abs(err1)) << "first-order convergence: " << err1 << " -> " << err2;
  EXPECT_LT(std::abs(err2), 0.005) << "CL_alpha " << cla[1];
  EXPECT_NEAR((2.0 * cla[1] - cla[0]) / cla_exact, 1.0, 3e-4);
  EXPECT_NEAR(2.0 * xnp[1] - xnp[0], xac_exact, 3e-4);
  EXPECT_NEAR(xnp[1], xac_exact, 5e-4);
}

INSTANTIATE_TEST_SUITE_P(Bonney1947, RectangularWing,
                         ::testing::Values(RectCase{std::sqrt(2.0), 2, 3.0000, 0.4444},
                                           RectCase{2.0, 2, 1.9761, 0.4719},
                                           RectCase{1.5, 3, 3.0444, 0.4708},
                                           RectCase{3.0, 2, 1.2892, 0.4838}));

// P1: every panel outside the tip Mach cones carries dCp = 4 alpha / B.
TEST(Ackeret, PanelsOutsideTipConesCarryTwoDimensionalPressure) {
  const double mach = 2.0, B = beta_of(mach), aspect = 4.0;
  const auto s = support::solve(support::rectangular_wing(aspect, 10, 40), mach);
  analysis::FlightCondition fc;
  fc.alpha = 1.0 * std::numbers::pi / 180;
  const Eigen::VectorXd dcp = s.aero->pressures(fc);
  int checked = 0;
  for (std::size_t i = 0; i < s.panels.size(); ++i) {
    // Panel entirely outside the tip cone: the cone from the tip leading edge reaches
    // d = x / B inboard at the panel's trailing edge.
    if (!outside_tip_cone_domain(s.panels, i, aspect, B)) continue;
    EXPECT_NEAR(dcp[i] / (4 * fc.alpha / B), 1.0, 0.005) << "panel " << i;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// Strip theory is exact outside the tip cones in steady roll too: dCp = (4/B) p y / V.
TEST(Ackeret, RollingWingStripsOutsideTipConesFollowStripTheory) {
  const double mach = 2.0, B = beta_of(mach), aspect = 4.0;
  const auto s = support::solve(support::rectangular_wing(aspect, 6, 40), mach);
  analysis::FlightCondition fc;
  fc.phat = 0.01;  // p b / 2V
  const Eigen::VectorXd dcp = s.aero->pressures(fc);
  const double p_over_v = 2.0 * fc.phat / aspect;
  int checked = 0;
  for (std::size_t i = 0; i < s.panels.size(); ++i) {
    if (!outside_tip_cone_domain(s.panels, i, aspect, B)) continue;
    // Positive roll (right wing down): the right wing sees upwash, local incidence p y / V.
    const double expect = 4.0 / B * p_over_v * s.panels.cpy[i];
    if (std::abs(s.panels.cpy[i]) < 0.2) continue;  // strip-centre value is near zero there
    EXPECT_NEAR(dcp[i] / expect, 1.0, 0.01) << "panel " << i;
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

// P3: supersonic leading edge (m = B tan(eps) > 1): CL_alpha = 4/B, x_ac = 2/3 c_root.
// Pointed tip (tip chord 0). Richardson-extrapolated (first order) from 20 x 20 and 40 x 40
// panels per half. Measured: 2.32639, 2.31793 -> 2.30947 (exact 2.30940, +0.003%); x_np
// 0.66602, 0.66632 -> 0.66663 (levels +0.73/+0.37%, ratio 0.50). Asserted: the error
// ratio below 0.6, the finest level within 0.5%, the extrapolated value within 0.03% and
// x_np within 3e-4 c_root of 2/3.
TEST(DeltaWing, SupersonicLeadingEdgeMatchesPuckett) {
  const double mach = 2.0, aspect = 4.0;  // tan(eps) = 1, m = 1.732
  const double cla_exact = 4.0 / beta_of(mach);
  double cla[2], xnp[2];
  for (int level : {1, 2}) {
    const int nc = 10 << level, ns = 10 << level;
    const auto s = support::solve(support::delta_wing(aspect, nc, ns), mach);
    cla[level - 1] = s.result.derivatives.get("CL", "alpha");
    ASSERT_TRUE(s.result.x_np);
    xnp[level - 1] = *s.result.x_np;
  }
  const double cla_x = 2.0 * cla[1] - cla[0], xnp_x = 2.0 * xnp[1] - xnp[0];
  const double err1 = cla[0] / cla_exact - 1.0, err2 = cla[1] / cla_exact - 1.0;
  std::printf("supersonic-edge delta: CL_alpha errors %+.3f%% %+.3f%%, extrapolated %+.4f%%, x_np %.5f\n",
              100 * err1, 100 * err2, 100 * (cla_x / cla_exact - 1.0), xnp_x);
  EXPECT_LT(std::abs(err2), 0.6 * std::abs(err1));
  EXPECT_NEAR(cla[1] / cla_exact, 1.0, 0.005);
  EXPECT_NEAR(cla_x / cla_exact, 1.0, 3e-4);
  EXPECT_NEAR(xnp_x, 2.0 / 3.0, 3e-4);
}

struct DeltaCase { double aspect, mach; };
class SubsonicEdgeDelta : public ::testing::TestWithParam<DeltaCase> {};

// P4: subsonic leading edge: CL_alpha = 2 pi tan(eps) / E(k), k = sqrt(1 - m^2). The
// square-root leading-edge singularity is resolved only as the paneling is refined:
// Richardson-extrapolated (first order) from 20 x 20 and 40 x 40 panels per half. Measured
// (extrapolated / exact - 1): A 2 M 1.414 -0.19%, A 2 M 2 -0.22%, A 1 M 2 -0.18% (the levels
// +4.0/+1.9%, +3.2/+1.5%, +4.3/+2.1%). Asserted: the extrapolated value within 0.35% (the
// measured -0.2%, a residual of the first-order extrapolation of the square-root edge, plus
// margin), the error ratio of the levels below 0.6 (measured 0.47-0.49).
TEST_P(SubsonicEdgeDelta, LiftSlopeConvergesToStewartBrown) {
  const auto [aspect, mach] = GetParam();
  const double t = aspect / 4.0, m = beta_of(mach) * t;
  const double cla_exact = 2.0 * std::numbers::pi * t / std::comp_ellint_2(std::sqrt(1.0 - m * m));
  double cla[2];
  for (int level : {1, 2}) {
    const int nc = 10 << level, ns = 10 << level;
    const auto s = support::solve(support::delta_wing(aspect, nc, ns), mach);
    cla[level - 1] = s.result.derivatives.get("CL", "alpha");
  }
  const double cla_x = 2.0 * cla[1] - cla[0];
  std::printf("subsonic-edge delta A %g M %.3f: CL_alpha errors %+.3f%% %+.3f%%, extrapolated %+.3f%%\n", aspect, mach,
              100 * (cla[0] / cla_exact - 1.0), 100 * (cla[1] / cla_exact - 1.0), 100 * (cla_x / cla_exact - 1.0));
  EXPECT_NEAR(cla_x / cla_exact, 1.0, 0.0035) << "A " << aspect << " M " << mach;
  EXPECT_LT(std::abs(cla[1] / cla_exact - 1.0), 0.6 * std::abs(cla[0] / cla_exact - 1.0));
}

INSTANTIATE_TEST_SUITE_P(Stewart1946, SubsonicEdgeDelta,
                         ::testing::Values(DeltaCase{2, std::sqrt(2.0)}, DeltaCase{2, 2.0},
                                           DeltaCase{1, 2.0}));

TEST(EllipticIntegral, TableValuesOfAeroValidationAreReproduced) {
  // The closed form used above against the reference table (A = 2, M = 1.2: 2.8230).
  const double t = 0.5, m = beta_of(1.2) * t;
  EXPECT_NEAR(2 * std::numbers::pi * t / std::comp_ellint_2(std::sqrt(1 - m * m)), 2.8230, 1e-4);
}
