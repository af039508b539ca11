// SD&SS static-elastic airplane against its defining limits and the strip-theory closed
// forms (Hodges & Pierce, Introduction to Structural
// Dynamics and Aeroelasticity, 2nd ed., sec. 4.1, eq. 4.55 for q_D and the lift
// effectiveness tan(lambda l) / (lambda l)).
//
// The wing: rectangular, chord 1 m, straight elastic axis at 40% chord (e = 0.15 c behind
// the quarter-chord aerodynamic centre), clamped (fixed-free) or free (free-free) at the
// root on y = 0, the left half the mirror image of the right.
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <fmt/format.h>
#include <numbers>

#include "flexstab/analysis/static_elastic.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/structure/flexibility.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;
using structure::Vec3;

namespace {

constexpr double kGJ = 2.0e5, kEI = 5.0e6, kXea = 0.40;

struct ElasticWing {
  config::AvlGeometry geometry;
  geometry::PanelSet panels;
  structure::BeamModel model;
  structure::AssembledModel assembled;
  structure::AeroStructureCoupling coupling;
  std::unique_ptr<analysis::RigidAerodynamics> rigid;
  std::unique_ptr<analysis::AeroelasticOperators> ops;
  int root = 0;
};

/// Semi-span l (m), `elements` beam elements per half, `nspan` strips per half.
/// With `polar`, every section carries that CDCL profile-drag polar.
std::unique_ptr<ElasticWing> elastic_wing(double l, int elements, int nspan, int nchord, double root_mass = 0.0,
                                          double mach = 0.0, const config::ProfilePolar& polar = {}) {
  auto w = std::make_unique<ElasticWing>();
  w->geometry = support::rectangular_wing(2.0 * l, nchord, nspan);
  for (auto& sec : w->geometry.surfaces[0].sections) sec.cdcl = polar;
  w->geometry.xyzref = {0.25, 0.0, 0.0};
  w->panels = geometry::build_panels(w->geometry);
  structure::BeamProperties p;
  p.EI1 = kEI, p.EI2 = 50 * kEI, p.GJ = kGJ;
  p.mass_per_length = 20.0, p.pitch_inertia = 2.0, p.cg_offset = Vec3(0.05, 0, 0);
  for (int side : {+1, -1}) {
    structure::ElasticAxis a;
    a.name = side > 0 ? "wing" : "wing (image)";
    for (int k = 0; k <= elements; ++k) a.nodes.emplace_back(kXea, side * l * k / elements, 0.0);
    a.elements.assign(elements, p);
    if (side < 0)
      for (auto& e : a.elements) e.cg_offset = Vec3(0.05, 0, 0);
    w->model.add_axis(a);
  }
  w->model.add_joint({0, 0}, {1, 0});
  if (root_mass > 0.0) w->model.add_mass({0, 0}, root_mass, Vec3::Zero(), root_mass * structure::Mat3::Identity());
  w->assembled = structure::assemble(w->model);
  w->root = w->model.global_node({0, 0});
  w->coupling = structure::couple(w->panels, 1.0, w->assembled, &w->model, {{{0, "wing", +1}, {1, "wing", -1}}, {}, {}});
  w->rigid = std::make_unique<analysis::RigidAerodynamics>(w->panels, config::reference_of(w->geometry), mach, 0.0);
  w->ops = std::make_unique<analysis::AeroelasticOperators>(*w->rigid, w->coupling, 1.0);
  return w;
}

double strip_divergence(double l) {
  const double a = 2.0 * std::numbers::pi, e = kXea - 0.25, c = 1.0;
  return std::numbers::pi * std::numbers::pi * kGJ / (4.0 * l * l * e * c * a);
}

double cl_alpha(const analysis::CoefficientModel& m) { return m.analyse({}).derivatives.get("CL", "alpha"); }

}  // namespace

TEST(StaticElastic, AtZeroDynamicPressureEqualsRigidAndDepartsLinearlyInQ) {
  // Arrange
  const auto w = elastic_wing(4.0, 8, 8, 4);
  const Eigen::MatrixXd G = structure::fixed_free_flexibility(w->assembled, w->root);
  const double qD = analysis::divergence_pressure(*w->ops, G);
  // Act
  const analysis::StaticElastic at0(*w->ops, G, 0.0);
  const analysis::StaticElastic small(*w->ops, G, 1e-4 * qD), half(*w->ops, G, 0.5e-4 * qD);
  // Assert: q = 0 is the rigid airplane (round-off), and the elastic increment is linear
  // in q as q -> 0 (halving q halves it, to O(q / q_D) = 1e-4).
  const auto r = w->rigid->analyse({}).derivatives.value;
  EXPECT_LT((at0.analyse({}).derivatives.value - r).norm(), 1e-13 * r.norm());
  const double d1 = cl_alpha(small) - cl_alpha(*w->rigid), d2 = cl_alpha(half) - cl_alpha(*w->rigid);
  EXPECT_GT(d1, 0.0);  // wash-in: the a.c. ahead of the elastic axis twists the wing up
  EXPECT_NEAR(d1 / d2, 2.0, 2e-3);
}

// Table 4 of the elastic airplane: the rate pressures load the structure like any other
// (quasi-static response, docs/theory.md "Static-elastic airplane"), so at q = 0 the rate
// derivatives are the rigid ones (round-off), their elastic increment is linear in q as
// q -> 0 (halving q halves it, to O(q / q_D)), and a stiffer structure (G / 1e4) at the same q
// gives the rigid table to 1e-4 of its scale (the residual-elastic limit, here for
// the quasi-static column).
TEST(StaticElastic, RateDerivativesAreRigidAtZeroQAndDepartLinearly) {
  const auto w = elastic_wing(4.0, 8, 8, 4);
  const Eigen::MatrixXd G = structure::fixed_free_flexibility(w->assembled, w->root);
  const double qD = analysis::divergence_pressure(*w->ops, G);
  const auto rigid = *w->rigid->analyse({}).rate_derivatives;
  const auto at0 = *analysis::StaticElastic(*w->ops, G, 0.0).analyse({}).rate_derivatives;
  const double scale = rigid.value.cwiseAbs().maxCoeff();
  EXPECT_LT((at0.value - rigid.value).cwiseAbs().maxCoeff(), 1e-13 * scale);
  const auto small = *analysis::StaticElastic(*w->ops, G, 0.2 * qD).analyse({}).rate_derivatives;
  const double d1 = small.get("CL", "alpha_dot") - rigid.get("CL", "alpha_dot");
  EXPECT_GT(std::abs(d1), 1e-3 * std::abs(rigid.get("CL", "alpha_dot")));  // an elastic increment exists
  const auto tiny = *analysis::StaticElastic(*w->ops, G, 2e-5 * qD).analyse({}).rate_derivatives;
  const auto tinier = *analysis::StaticElastic(*w->ops, G, 1e-5 * qD).analyse({}).rate_derivatives;
  const double t1 = tiny.get("CL", "alpha_dot") - rigid.get("CL", "alpha_dot");
  const double t2 = tinier.get("CL", "alpha_dot") - rigid.get("CL", "alpha_dot");
  EXPECT_NEAR(t1 / t2, 2.0, 2e-3);
  const auto stiff = *analysis::StaticElastic(*w->ops, G / 1e4, 0.2 * qD).analyse({}).rate_derivatives;
  EXPECT_LT((stiff.value - rigid.value).cwiseAbs().maxCoeff(), 1e-4 * scale);
}

TEST(StaticElastic, FreeFreeEqualsFixedFreeWhenTheRootCarriesAVeryLargeMass) {
  // Arrange: a root mass 1e6 times the wing's; the mean axes then sit at the root and the
  // inertia relief is carried there, which is the clamp of the fixed-free airplane.
  const auto w = elastic_wing(4.0, 8, 8, 4, 1.6e8);
  const Eigen::MatrixXd Gff = structure::free_free_flexibility(w->assembled);
  const Eigen::MatrixXd Gfx = structure::fixed_free_flexibility(w->assembled, w->root);
  const double q = 0.4 * analysis::divergence_pressure(*w->ops, Gfx);
  // Act
  const auto ff = analysis::StaticElastic(*w->ops, Gff, q).analyse({}).derivatives;
  const auto fx = analysis::StaticElastic(*w->ops, Gfx, q).analyse({}).derivatives;
  // Assert: every derivative to 1e-5 of the table's scale (the mass ratio is 1e-6).
  const double scale = fx.value.cwiseAbs().maxCoeff();
  EXPECT_LT((ff.value - fx.value).cwiseAbs().maxCoeff(), 1e-5 * scale);
  EXPECT_GT(fx.get("CL", "alpha"), 1.2 * w->rigid->analyse({}).derivatives.get("CL", "alpha"));
}

TEST(StaticElastic, FreeFreeDiffersFromFixedFreeForADistributedMass) {
  // The free wing's inertia relief spreads over its span: its elastic increments are
  // smaller than the cantilever's (the relieving inertia loads oppose the air loads).
  const auto w = elastic_wing(4.0, 8, 8, 4);
  const Eigen::MatrixXd Gff = structure::free_free_flexibility(w->assembled);
  const Eigen::MatrixXd Gfx = structure::fixed_free_flexibility(w->assembled, w->root);
  const double q = 0.4 * analysis::divergence_pressure(*w->ops, Gfx);
  const double rigid = cl_alpha(*w->rigid);
  const double ff = cl_alpha(analysis::StaticElastic(*w->ops, Gff, q));
  const double fx = cl_alpha(analysis::StaticElastic(*w->ops, Gfx, q));
  EXPECT_GT(ff, rigid);
  EXPECT_LT(ff - rigid, 0.9 * (fx - rigid));
}

TEST(StaticElastic, DivergenceApproachesStripTheoryAsAspectRatioGrows) {
  // Arrange / Act: q_D of the cantilever for semi-spans 4, 8, 16 chords against
  // pi^2 GJ / (4 l^2 e c a) (Hodges & Pierce eq. 4.55), twice: with the 2-D section
  // (a = 2 pi, e = 0.15 c) and with the lifting surface's own lift slope and aerodynamic
  // centre (a = CL_alpha, e = x_ea - x_np of the rigid wing), which takes the finite span
  // and the paneling's a.c. out and leaves the spanwise (tip) effect, O(c / l).
  std::vector<double> two_d, own;
  for (double l : {4.0, 8.0, 16.0}) {
    const int n = static_cast<int>(2 * l);
    const auto w = elastic_wing(l, n, n, 16);
    const Eigen::MatrixXd G = structure::fixed_free_flexibility(w->assembled, w->root);
    const double qD = analysis::divergence_pressure(*w->ops, G);
    const auto rigid = w->rigid->analyse({});
    const double a = rigid.derivatives.get("CL", "alpha"), e = kXea - *rigid.x_np;
    two_d.push_back(qD / strip_divergence(l));
    own.push_back(qD / (std::numbers::pi * std::numbers::pi * kGJ / (4.0 * l * l * e * a)));
    std::printf("semi-span %4.0f c: q_D / strip (2-D section) = %.4f, / strip (own a = %.4f, x_ac = %.4f) = %.4f\n",
                l, two_d.back(), a, *rigid.x_np, own.back());
  }
  // Assert: both ratios fall toward 1 from above as the span grows.
  for (const auto* r : {&two_d, &own}) {
    EXPECT_GT((*r)[0], (*r)[1]);
    EXPECT_GT((*r)[1], (*r)[2]);
    EXPECT_GT((*r)[2], 1.0);
  }
  EXPECT_LT(own[2], 1.08);
  // The excess shrinks by a factor 0.65-0.75 per doubling of the span (measured 0.130, 0.094,
  // 0.061 at 16 x 2l panels per half).
  EXPECT_LT((own[2] - 1.0) / (own[1] - 1.0), 0.8);
  EXPECT_LT((own[1] - 1.0) / (own[0] - 1.0), 0.8);
}

TEST(StaticElastic, LiftEffectivenessFollowsTheStripTheoryCurveInQOverQD) {
  // tan(lambda l)/(lambda l) with (lambda l)^2 = (pi^2/4) q/q_D: 1.0913, 1.3511, 1.8168 at
  // q/q_D = 0.1, 0.3, 0.5 (reference). With q/q_D taken from flexstab's own q_D, the
  // lifting-surface curve of a slender wing (semi-span 16 c) stays within 1.5% of it
  // (measured 1.0923, 1.3552, 1.8265).
  const auto w = elastic_wing(16.0, 32, 32, 4);
  const Eigen::MatrixXd G = structure::fixed_free_flexibility(w->assembled, w->root);
  const double qD = analysis::divergence_pressure(*w->ops, G), rigid = cl_alpha(*w->rigid);
  for (const auto& [f, expected] : std::vector<std::pair<double, double>>{{0.1, 1.0913}, {0.3, 1.3511}, {0.5, 1.8168}}) {
    const double ratio = cl_alpha(analysis::StaticElastic(*w->ops, G, f * qD)) / rigid;
    std::printf("q/q_D = %.1f: lift effectiveness %.4f (strip theory %.4f)\n", f, ratio, expected);
    EXPECT_NEAR(ratio, expected, 0.015 * expected);
  }
}

// The same against the independent lifting-line model (tests/reference/
// divergence_lifting_line.py, fixture reference_divergence_lifting_line): the lift
// effectiveness CL_alpha(q) / CL_alpha(0) of the 16 c semi-span wing at the absolute dynamic
// pressures 0.1, 0.3, 0.5 of the lifting line's q_D, flexstab Aitken-extrapolated over
// Nchord 8, 16, 32. Lifting line: 1.0930, 1.3580, 1.8333. Measured (flexstab / lifting
// line - 1): +0.06%, +0.32%, +1.15%, growing toward divergence as flexstab's q_D (0.5%
// below the lifting line's) puts the same q nearer its own q_D, times d(effectiveness) /
// d(q/q_D) ~ 2.3 at 0.5. Asserted two-sided: 0.5%, 1%, 2%.
TEST(StaticElastic, LiftEffectivenessEqualsLiftingLineAtTheSameDynamicPressure) {
  const char* dir = std::getenv("FLEXSTAB_REFERENCE_DIR");
  if (!dir) GTEST_SKIP() << "FLEXSTAB_REFERENCE_DIR not set (run through ctest)";
  std::ifstream in(std::string(dir) + "/divergence_lifting_line.json");
  ASSERT_TRUE(in) << "run the reference_divergence_lifting_line test first (ctest does)";
  const auto ref = nlohmann::json::parse(in);
  ASSERT_EQ(ref["lift_effectiveness"].size(), 3u);
  double e[3][3];  // [Nchord level][case]
  for (int k = 0; k < 3; ++k) {
    const auto w = elastic_wing(16.0, 32, 32, 8 << k);
    const Eigen::MatrixXd G = structure::fixed_free_flexibility(w->assembled, w->root);
    const double rigid = cl_alpha(*w->rigid);
    for (int c = 0; c < 3; ++c)
      e[k][c] = cl_alpha(analysis::StaticElastic(*w->ops, G, ref["lift_effectiveness"][c]["q_Pa"].get<double>())) / rigid;
  }
  for (int c = 0; c < 3; ++c) {
    const double d1 = e[1][c] - e[0][c], d2 = e[2][c] - e[1][c];
    const double x = std::abs(d2 - d1) > 1e-12 ? e[2][c] - d2 * d2 / (d2 - d1) : e[2][c];
    const double ll = ref["lift_effectiveness"][c]["ratio"].get<double>();
    std::printf("q/q_D(LL) %.1f: effectiveness %.4f %.4f %.4f -> %.4f, lifting line %.4f (%+.2f%%)\n",
                ref["lift_effectiveness"][c]["q_over_q_D"].get<double>(), e[0][c], e[1][c], e[2][c], x, ll,
                100 * (x / ll - 1));
    EXPECT_NEAR(x / ll, 1.0, c == 0 ? 0.005 : c == 1 ? 0.01 : 0.02) << "case " << c;
  }
}

TEST(StaticElastic, ConditionAtOrBeyondDivergenceIsRefusedWithQD) {
  const auto w = elastic_wing(4.0, 8, 8, 4);
  const Eigen::MatrixXd G = structure::fixed_free_flexibility(w->assembled, w->root);
  const double qD = analysis::divergence_pressure(*w->ops, G);
  try {
    analysis::StaticElastic(*w->ops, G, 1.01 * qD);
    FAIL() << "expected an AnalysisError";
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find("divergence dynamic pressure"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fmt::format("{:.6g}", qD)), std::string::npos) << e.what();
  }
}

// Profile drag (CDCL) of the static-elastic airplane (analysis/static_elastic.hpp): the
// coefficient model evaluates it on the elastic pressures, so each strip's cl carries its
// elastic increment. Against the hand sum over the strips of the elastic airplane's own
// pressures, cd(cl) A / Sref with cl = sum dCp A / sum A (AVL 3.32 aero.f SFFORC; cdcl.f's
// law, config::profile_cd), and different from the rigid wing's (wash-in raises the cl).
TEST(StaticElastic, ProfileDragIsEvaluatedOnTheElasticPressures) {
  config::ProfilePolar polar;
  polar.v = {-0.5, 0.012, 0.3, 0.008, 1.2, 0.02};
  const auto w = elastic_wing(4.0, 8, 8, 4, 0.0, 0.0, polar);
  const Eigen::MatrixXd G = structure::fixed_free_flexibility(w->assembled, w->root);
  const analysis::StaticElastic se(*w->ops, G, 0.4 * analysis::divergence_pressure(*w->ops, G));
  analysis::FlightCondition fc;
  fc.alpha = 6.0 * std::numbers::pi / 180.0;
  const Eigen::VectorXd dcp = se.pressures(fc);
  double hand = 0;
  for (const auto& st : w->panels.strips) {
    double load = 0, area = 0;
    for (int i = st.first_panel; i < st.first_panel + st.panel_count; ++i) load += dcp[i] * w->panels.area[i], area += w->panels.area[i];
    hand += config::profile_cd(st.polar, load / area) * area / w->geometry.sref;
  }
  const auto c = se.coefficients(fc);
  EXPECT_NEAR(c.CDv, hand, 1e-12);
  EXPECT_NEAR(c.CD, c.CDi + hand, 1e-12);
  EXPECT_GT(c.CDv - w->rigid->coefficients(fc).CDv, 1e-4);
}

// Against an independent code: q_D of the cantilever from Prandtl's lifting line with the
// same torsion beam (tests/reference/divergence_lifting_line.py, run by ctest first, fixture
// reference_divergence_lifting_line). flexstab's q_D converges in the chordwise paneling
// (the a.c. of constant-pressure panels lies O(c / Nchord) aft): Aitken-extrapolated from
// Nchord 8, 16, 32 (2l strips per half). Measured (flexstab / lifting line - 1): semi-span
// 4 c -5.1%, 8 c -2.0%, 16 c -0.5%: the lifting surface's own finite-span effects, which
// lifting line lacks, shrinking as the span grows. Asserted: 8 c within 3% and 16 c within
// 1.5% (two-sided), and the 16 c difference smaller than the 8 c one.
TEST(StaticElastic, DivergenceEqualsLiftingLineAtLargeAspectRatio) {
  const char* dir = std::getenv("FLEXSTAB_REFERENCE_DIR");
  if (!dir) GTEST_SKIP() << "FLEXSTAB_REFERENCE_DIR not set (run through ctest)";
  std::ifstream in(std::string(dir) + "/divergence_lifting_line.json");
  ASSERT_TRUE(in) << "run the reference_divergence_lifting_line test first (ctest does)";
  const auto ref = nlohmann::json::parse(in);
  std::map<double, double> diff;
  for (double l : {8.0, 16.0}) {
    double ll = 0;
    for (const auto& r : ref["divergence"])
      if (r["semi_span_m"].get<double>() == l) ll = r["q_D_Pa"].get<double>();
    ASSERT_GT(ll, 0.0) << "semi-span " << l;
    double q[3];
    for (int k = 0; k < 3; ++k) {
      const int n = static_cast<int>(2 * l);
      const auto w = elastic_wing(l, n, n, 8 << k);
      q[k] = analysis::divergence_pressure(*w->ops, structure::fixed_free_flexibility(w->assembled, w->root));
    }
    const double d1 = q[1] - q[0], d2 = q[2] - q[1];
    ASSERT_LT(d2 / d1, 0.8) << "not converging: " << q[0] << " " << q[1] << " " << q[2];
    const double aitken = q[2] - d2 * d2 / (d2 - d1);
    diff[l] = aitken / ll - 1.0;
    std::printf("semi-span %2.0f c: q_D %.1f %.1f %.1f -> %.1f Pa, lifting line %.1f Pa (%+.2f%%)\n", l, q[0], q[1],
                q[2], aitken, ll, 100 * diff[l]);
  }
  EXPECT_NEAR(diff[8.0], 0.0, 0.03);
  EXPECT_NEAR(diff[16.0], 0.0, 0.015);
  EXPECT_LT(std::abs(diff[16.0]), std::abs(diff[8.0]));
}

// Seed Table 4's speed derivatives of the elastic airplane: C_X_u = d C_X / d(u/U0) at
// constant density, where the Mach number goes as M (1 + u/U0) and the dynamic pressure as
// q (1 + u/U0)^2 (static_elastic.hpp), against central differences of full solutions
// (a new AIC and static-elastic airplane at M (1 +- e), q (1 +- e)^2, e = 1e-4). Linear forces
// at lift: exact to the difference's O(e^2); vortex forces at zero lift, where the
// linearized vortex loads are the pressure loads: exact too; vortex forces at lift: the
// pressure-load tangent leaves out the lift-squared part of the load's own change
// (measured: CL_u 0.39257 against 0.39202, 0.14%; held to 0.3% of the largest derivative).
TEST(StaticElastic, SpeedDerivativesAreTheMachAndDynamicPressureTangentOfFullSolutions) {
  const double M = 0.5, e = 1e-4;
  const auto w = elastic_wing(4.0, 8, 8, 4, 0.0, M);
  const Eigen::MatrixXd G = structure::fixed_free_flexibility(w->assembled, w->root);
  const auto ref = config::reference_of(w->geometry);
  struct Case {
    aero::ForceModel forces;
    double alpha, tol;
  };
  for (const Case k : {Case{aero::ForceModel::linear, 0.05, 1e-6}, Case{aero::ForceModel::vortex, 0.0, 1e-6},
                       Case{aero::ForceModel::vortex, 0.05, 3e-3}}) {
    auto airplane = [&](double m) { return std::make_unique<analysis::RigidAerodynamics>(w->panels, ref, m, 0.0, aero::AicOptions{}, aero::AeroCorrections{}, k.forces); };
    const auto r0 = airplane(M), rp = airplane(M * (1 + e)), rm = airplane(M * (1 - e));
    const analysis::AeroelasticOperators o0(*r0, w->coupling, 1.0), op(*rp, w->coupling, 1.0), om(*rm, w->coupling, 1.0);
    const double qD = analysis::divergence_pressure(o0, G), q = 0.3 * qD;
    analysis::FlightCondition fc;
    fc.alpha = k.alpha;
    const analysis::ElasticReference at{fc, std::nullopt};
    const auto s0 = analysis::StaticElastic(o0, G, q, std::nullopt, at).analyse(fc);
    const auto cp = analysis::StaticElastic(op, G, q * (1 + e) * (1 + e), std::nullopt, at).coefficients(fc);
    const auto cm = analysis::StaticElastic(om, G, q * (1 - e) * (1 - e), std::nullopt, at).coefficients(fc);
    ASSERT_TRUE(s0.speed_derivatives);
    const double fd[3] = {(cp.CL - cm.CL) / (2 * e), (cp.CD - cm.CD) / (2 * e), (cp.Cm - cm.Cm) / (2 * e)};
    const double got[3] = {s0.speed_derivatives->get("CL", "u"), s0.speed_derivatives->get("CD", "u"),
                           s0.speed_derivatives->get("Cm", "u")};
    const double scale = std::max({std::abs(fd[0]), std::abs(fd[1]), std::abs(fd[2])});
    for (int i = 0; i < 3; ++i)
      EXPECT_LE(std::abs(got[i] - fd[i]), k.tol * scale)
          << "forces " << static_cast<int>(k.forces) << " alpha " << k.alpha << " output " << i << ": " << got[i] << " vs " << fd[i];
    // The elastic part is there: the rigid airplane's M dC/dM alone is well off.
    if (k.alpha > 0) EXPECT_GT(std::abs(got[0] - r0->analyse(fc).speed_derivatives->get("CL", "u")), 0.05 * std::abs(got[0]));
  }
}

// A canard on a flexible fuselage, checked by hand (issue 14): an all-moving canard rides
// rigidly on the forward end N of a fuselage beam clamped at the wing (fixed-free; the wing
// rigid on the clamp node). The canard's normal force per radian of canard incidence,
// P = q sum(dCp_i A_i n_z,i) (the rigid solution, wing interference included), acting at
// its centre of pressure a distance d aft of N, loads the cantilever of length L with P and
// the couple -P d at N: the end rotation, nose up, is theta = P L (L - 2 d) / (2 EI) per
// radian (Euler-Bernoulli, Timoshenko & Gere: P L^2 / 2EI for the force, M L / EI for the
// couple; the Hermite elements are exact for end loads). The canard's incidence is then
// delta + theta_e with theta_e = k (delta + theta_e), k = P L (L - 2 d) / (2 EI), so every
// canard derivative of the elastic airplane is the rigid one over (1 - k); measured 1e-9.
TEST(StaticElastic, CanardOnAFlexibleFuselageGainsOneOverOneMinusK) {
  // Arrange: wing x 4..5 (span 10), canard x 0.5..1.1 (span 3) with an all-moving control,
  // fuselage from the clamp at x = 4.5 forward to N at x = 1.1 (L = 3.4 m).
  config::AvlGeometry g = support::header(10.0, 1.0, 10.0, 4.25);
  config::AvlSurface wing, canard;
  wing.name = "wing", wing.nchord = 4, wing.yduplicate = true;
  wing.sections = {support::section(4.0, 0, 0, 1.0, 8), support::section(4.0, 5.0, 0, 1.0)};
  canard.name = "canard", canard.nchord = 4, canard.yduplicate = true;
  canard.sections = {support::section(0.5, 0, 0, 0.6, 4), support::section(0.5, 1.5, 0, 0.6)};
  for (auto& s : canard.sections) {
    config::AvlControl c;
    c.name = "canard", c.gain = 1.0, c.xhinge = 0.0, c.hinge_vector = {0, 1, 0}, c.sgn_dup = 1.0;
    s.controls.push_back(c);
  }
  g.surfaces = {wing, canard};
  const geometry::PanelSet ps = geometry::build_panels(g);
  constexpr double EI = 1.2e6, q = 6000.0;
  structure::BeamModel model;
  structure::ElasticAxis fus;
  fus.name = "fuselage";
  fus.plane_normal = Vec3::UnitY();
  for (int k = 0; k <= 4; ++k) fus.nodes.emplace_back(4.5 - 3.4 * k / 4.0, 0.0, 0.0);
  structure::BeamProperties p;
  p.EI1 = p.EI2 = EI, p.GJ = 1e6;
  fus.elements.assign(4, p);
  model.add_axis(fus);
  const structure::AssembledModel am = structure::assemble(model);
  const int clamp = 0, nose = 4;
  const analysis::RigidAerodynamics rigid(ps, config::reference_of(g), 0.3, 0.0, aero::AicOptions{}, aero::AeroCorrections{},
                                          aero::ForceModel::linear);
  // The hand calculation's aerodynamic input: the canard's force and centre per radian.
  analysis::FlightCondition zero, unit;
  unit.delta = {1.0};
  zero.delta = {0.0};
  const Eigen::VectorXd dcp = rigid.pressures(unit) - rigid.pressures(zero);
  double P = 0.0, Px = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.surfaces[ps.strips[ps.strip[i]].surface].name.rfind("canard", 0) != 0) continue;
    const double f = q * dcp(static_cast<Eigen::Index>(i)) * ps.area[i] * ps.normal(i).z();
    P += f, Px += f * ps.centroid(i).x();
  }
  const double d = Px / P - 1.1, L = 3.4;
  const double k = P * L * (L - 2.0 * d) / (2.0 * EI);
  ASSERT_GT(k, 0.05);
  ASSERT_LT(k, 0.5);
  // Act: the canard rigid on N, or carried by the fuselage axis' beam spline (its points
  // all lie ahead of N, so they ride on N too: the same attachment).
  const auto r = rigid.analyse(zero).derivatives;
  const structure::SurfaceLoading rigid_on_n{{}, {}, {{"wing", 0, clamp, 0}, {"canard", 0, nose, 0}}};
  const structure::SurfaceLoading on_axis{{{0, "canard", 0, 0}}, {}, {{"wing", 0, clamp, 0}}};
  for (const auto* loading : {&rigid_on_n, &on_axis}) {
    const auto coupling = structure::couple(ps, 1.0, am, &model, *loading);
    const analysis::AeroelasticOperators ops(rigid, coupling, 1.0);
    const auto e = analysis::StaticElastic(ops, structure::fixed_free_flexibility(am, clamp), q).analyse(zero).derivatives;
    // Assert: every output's canard derivative.
    for (const char* out : {"CL", "Cm"}) {
      const double want = r.get(out, "canard") / (1.0 - k);
      EXPECT_NEAR(e.get(out, "canard"), want, 1e-9 * std::abs(r.get("CL", "canard"))) << out;
    }
    EXPECT_GT(e.get("CL", "canard"), 1.05 * r.get("CL", "canard"));
  }
}

// NASTRAN's SPLINE2 through the elastic axis' nodes with its rotations rigidly attached
// (DTHX = DTHY = 0), along the axis of an unswept wing, means the flexstab axis' own
// attachment (structure/spline.hpp: the free beam between stations is the element's cubic
// Hermite deflection, its twist linear; test_aero_coupling checks the coupling matrices to
// 1e-12). Here the consequence the issue asks for: every static-elastic derivative, rates
// included, of the two airplanes within 1e-6 relative (fixed-free at the root, q half of q_D).
TEST(StaticElastic, ALinearSplineThroughTheAxisNodesGivesTheAxisDerivatives) {
  // Arrange
  const auto w = elastic_wing(4.0, 8, 8, 4);
  structure::SurfaceLoading by_spline;
  for (int side : {+1, -1}) {
    structure::LinearSplineLoading l;
    l.surface = "wing";
    l.side = side;
    for (int k = 0; k <= 8; ++k) l.nodes.push_back(w->model.global_node({side > 0 ? 0 : 1, k}));
    l.axis_origin = Vec3(kXea, 0.0, 0.0);
    l.axis_y = Vec3(0.0, side, 0.0);
    by_spline.lines.push_back(l);
  }
  const auto coupling = structure::couple(w->panels, 1.0, w->assembled, &w->model, by_spline);
  const analysis::AeroelasticOperators ops(*w->rigid, coupling, 1.0);
  const Eigen::MatrixXd G = structure::fixed_free_flexibility(w->assembled, w->root);
  const double q = 0.5 * analysis::divergence_pressure(*w->ops, G);
  // Act
  const auto a = analysis::StaticElastic(*w->ops, G, q).analyse({});
  const auto b = analysis::StaticElastic(ops, G, q).analyse({});
  // Assert
  const Eigen::MatrixXd& x = a.derivatives.value;
  const Eigen::MatrixXd& y = b.derivatives.value;
  EXPECT_LT((x - y).cwiseAbs().maxCoeff(), 1e-6 * y.cwiseAbs().maxCoeff());
  EXPECT_GT(std::abs(a.derivatives.get("CL", "alpha") / cl_alpha(*w->rigid) - 1.0), 0.1);  // elastic indeed
  ASSERT_TRUE(a.rate_derivatives && b.rate_derivatives);
  const Eigen::MatrixXd& xr = a.rate_derivatives->value;
  const Eigen::MatrixXd& yr = b.rate_derivatives->value;
  EXPECT_LT((xr - yr).cwiseAbs().maxCoeff(), 1e-6 * yr.cwiseAbs().maxCoeff());
  std::printf("  linear spline vs axis: derivatives %.2e, rate derivatives %.2e (max abs difference / max abs)\n",
              (x - y).cwiseAbs().maxCoeff() / y.cwiseAbs().maxCoeff(),
              (xr - yr).cwiseAbs().maxCoeff() / yr.cwiseAbs().maxCoeff());
}
