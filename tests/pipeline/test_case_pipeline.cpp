// The case pipeline (pipeline/case_pipeline.hpp): each stage asked for alone gives what
// its room gives directly, and the whole sequence computes each stage once (one panel set
// and AIC per Mach number, however many conditions). On the shipped flexible transport
// (examples/transport/flexible.yaml), paneling halved, and, for the AIC stage alone, on an
// elliptic wing against lifting-line theory.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include <fmt/format.h>

#include "tests/support/scratch.hpp"
#include "flexstab/config/case_input.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/pipeline/case_pipeline.hpp"
#include "flexstab/structure/flexibility.hpp"
#include "flexstab/structure/mass_properties.hpp"
#include "tests/support/nastran_decks.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;
namespace fs = std::filesystem;

namespace {

config::CaseInput transport() {
  auto c = config::read_case(std::string(FLEXSTAB_SOURCE_DIR) + "/examples/transport/flexible.yaml");
  c.refine = 0.5;
  return c;
}

}  // namespace

TEST(PanelStage, IsTheGeometrysPanelingWithTheCasesRefinement) {
  const auto c = transport();
  const auto ps = pipeline::panel_stage(c, 0.7);
  geometry::PanelingOptions po;
  po.refine = c.refine;
  po.cp_chord_fraction = config::default_cp_fraction(0.7);
  const auto direct = geometry::build_panels(c.geometry, po);
  ASSERT_EQ(ps->size(), direct.size());
  for (std::size_t j = 0; j < direct.size(); ++j) {
    EXPECT_EQ(ps->xa[j], direct.xa[j]);
    EXPECT_EQ(ps->yb[j], direct.yb[j]);
  }
}

// GD + AIC alone, no structure and no mass: what `flexstab aero` runs. Closed forms of an
// elliptic load (Prandtl lifting line; Katz & Plotkin, Low-Speed Aerodynamics, 2nd ed.,
// sec. 8.1.2): Trefftz-plane induced drag CDi = CL^2 / (pi A) (span efficiency 1), and the
// span load c cl / (c_av CL) = (4/pi) sqrt(1 - eta^2), as the strip's mean. A = 8, 6 x 24
// panels per half: efficiency within 3% of 1 (measured 1.022; AVL 3.32 gives e = 1.0255 on
// the same paneling at alpha 4: a discrete wake's Trefftz drag), the load within 1.5% of
// elliptic inboard of eta = 0.8 (measured +1.0% at the root, -1.1% at 0.77). Outboard the
// constant-pressure panels' load falls below elliptic (-6% at eta 0.956, -11% at 0.995; 48
// strips the same curve), further than AVL 3.32's on the same paneling (-3% at 0.956): not
// asserted here.
TEST(AerodynamicsStage, AloneGivesTheRigidAirplaneOfABareGeometry) {
  const double aspect = 8.0;
  const auto g = support::elliptic_wing(aspect, 6, 24);
  const auto c = pipeline::geometry_case(g);
  ASSERT_FALSE(c.structure);
  ASSERT_FALSE(c.mass);
  const auto ps = pipeline::panel_stage(c, 0.0);
  const auto aero = pipeline::aerodynamics_stage(c, *ps, config::reference_of(g), 0.0, {});
  analysis::FlightCondition fc;
  fc.alpha = 4.0 * std::acos(-1.0) / 180.0;
  const auto r = aero->analyse(fc);
  const double CL = r.coefficients.CL;
  ASSERT_GT(CL, 0.2);
  ASSERT_TRUE(r.CDi_trefftz);
  EXPECT_NEAR(*r.CDi_trefftz / (CL * CL / (std::acos(-1.0) * aspect)), 1.0, 0.03);

  // Span load from the stage's pressures: sum of dCp * area over each strip of the right half.
  const Eigen::VectorXd dcp = aero->pressures(fc);
  ASSERT_EQ(static_cast<std::size_t>(dcp.size()), ps->size());
  std::map<int, std::array<double, 3>> strips;  // strip -> {force / q, y0, y1}
  for (std::size_t j = 0; j < ps->size(); ++j) {
    if (ps->ya[j] < 0.0 || ps->yb[j] < 0.0) continue;
    auto& st = strips[ps->strip[j]];
    st[0] += dcp(static_cast<Eigen::Index>(j)) * ps->area[j];
    st[1] = ps->ya[j], st[2] = ps->yb[j];
  }
  ASSERT_EQ(strips.size(), 24u);
  const double half = 0.5 * aspect, c_av = g.sref / aspect;
  for (const auto& [k, st] : strips) {
    // The strip's mean of sqrt(1 - eta^2): F(eta) = (eta sqrt(1 - eta^2) + asin(eta)) / 2.
    auto F = [](double e) { return 0.5 * (e * std::sqrt(std::max(1.0 - e * e, 0.0)) + std::asin(std::min(e, 1.0))); };
    const double e0 = st[1] / half, e1 = st[2] / half;
    const double load = st[0] / (st[2] - st[1]) / (c_av * CL);
    const double elliptic = 4.0 / std::acos(-1.0) * (F(e1) - F(e0)) / (e1 - e0);
    if (e1 <= 0.8) EXPECT_NEAR(load / elliptic, 1.0, 0.015) << "strip " << k << " eta " << e0 << ".." << e1;
  }
}

TEST(StructureStage, ClampsAtTheGivenNodeElseTheNodeNearestTheCg) {
  const auto c = transport();
  ASSERT_TRUE(c.structure);
  const auto given = pipeline::structure_stage(*c.structure);
  EXPECT_EQ(given->clamp, c.structure->clamp_node);
  auto s = *c.structure;
  s.clamp_node = -1;
  const auto chosen = pipeline::structure_stage(s);
  // Nearest block node to the c.g., searched here independently.
  const Eigen::Vector3d cg = structure::mass_properties(chosen->assembled).cg;
  int nearest = -1;
  double best = 1e300;
  for (int b : chosen->assembled.block_node)
    if ((chosen->assembled.positions[b] - cg).norm() < best) best = (chosen->assembled.positions[b] - cg).norm(), nearest = b;
  EXPECT_EQ(chosen->clamp, nearest);
  EXPECT_NE(chosen->clamp, given->clamp);  // the transport is clamped at the wing root, not the c.g.
  // The free-free side does not depend on the clamp.
  EXPECT_LT((chosen->free_free - given->free_free).cwiseAbs().maxCoeff(), 1e-12 * given->free_free.cwiseAbs().maxCoeff());
  ASSERT_EQ(chosen->modes.omega.size(), given->modes.omega.size());
  for (Eigen::Index k = chosen->modes.rigid_count; k < chosen->modes.omega.size(); ++k)
    EXPECT_NEAR(chosen->modes.omega(k), given->modes.omega(k), 1e-9 * given->modes.omega(k)) << "mode " << k;
}

TEST(MassStage, TakesTheStructuresMassAndCgWhenTheCaseGivesNone) {
  const auto c = transport();
  ASSERT_FALSE(c.mass);
  const auto flex = pipeline::structure_stage(*c.structure);
  const auto m = pipeline::mass_stage(c, flex.get());
  const auto mp = structure::mass_properties(flex->assembled);
  ASSERT_TRUE(m.mass);
  EXPECT_EQ(m.mass->mass, mp.mass);
  EXPECT_NEAR((m.reference.point - mp.cg / c.units.length).norm(), 0.0, 1e-12);
  const auto rigid = pipeline::mass_stage(c, nullptr);
  EXPECT_FALSE(rigid.mass);
}

TEST(CasePipeline, BuildsEachMachStageOnceForAllItsConditions) {
  const auto c = transport();
  int built = 0;
  pipeline::CasePipeline p(c, nullptr, [&](const geometry::PanelSet&) { ++built; });
  ASSERT_GE(c.conditions.size(), 2u);
  const auto* first = &p.mach_stage(c.conditions[0].mach);
  for (const auto& ci : c.conditions) {
    const auto ca = p.analyse(ci);
    EXPECT_EQ(ca.columns.size(), 3u) << ci.name;  // rigid, SE free-free, SE fixed-free
  }
  EXPECT_EQ(built, 1);  // every condition of the transport is at Mach 0.7
  EXPECT_EQ(&p.mach_stage(c.conditions[0].mach), first);
  ASSERT_NE(p.structure(), nullptr);
}

TEST(CasePipeline, ReleasedMachStageIsRebuiltAndTheStructureKept) {
  const auto c = transport();
  int built = 0;
  pipeline::CasePipeline p(c, nullptr, [&](const geometry::PanelSet&) { ++built; });
  const auto* flex = p.structure();
  const double cl = p.mach_stage(0.7).rigid->analyse({}).coefficients.CL;
  p.release(0.7);
  const double again = p.mach_stage(0.7).rigid->analyse({}).coefficients.CL;
  EXPECT_EQ(built, 2);
  EXPECT_EQ(p.structure(), flex);
  EXPECT_EQ(again, cl);
}

// structure.dynamics: the residual-elastic airplane comes with the condition, its
// quasi-static limit is the static-elastic free-free column (docs/theory.md), and a mode
// that does not exist or a band without modes is an input error naming the case's line.
TEST(CasePipeline, ResidualElasticDynamicsComeWithTheCondition) {
  auto c = transport();
  c.structure->dynamics->count = 2;
  c.structure->dynamics->truncation = true;
  pipeline::CasePipeline p(c, nullptr);
  const auto ca = p.analyse(c.conditions.front());
  ASSERT_TRUE(ca.residual_elastic);
  const auto& r = *ca.residual_elastic;
  EXPECT_EQ(r.modes, (std::vector<int>{1, 2}));
  // The study's k = 0 with residual flexibility is the quasi-static column's short period.
  const auto& se = ca.columns.at(1);
  ASSERT_EQ(se.name, "SE free-free");
  std::complex<double> qs, k0;
  for (const auto& m : se.dynamics->longitudinal->modes)
    if (m.name == "short period") qs = m.root;
  for (const auto& row : r.truncation)
    if (row.retained == 0 && row.residual)
      for (const auto& [name, l] : row.roots)
        if (name == "short period") k0 = l;
  EXPECT_LE(std::abs(qs - k0), 1e-8 * std::abs(qs));
}

TEST(CasePipeline, ResidualElasticModeThatDoesNotExistOrEmptyBandIsAnInputError) {
  // The shipped case with its `dynamics:` line replaced (a copy beside its geometry).
  const fs::path src = fs::path(FLEXSTAB_SOURCE_DIR) / "examples/transport";
  const fs::path dir = flexstab::support::scratch_dir() / "flexstab-pipeline-dynamics";
  fs::create_directories(dir);
  fs::copy_file(src / "transport.avl", dir / "transport.avl", fs::copy_options::overwrite_existing);
  std::ifstream in(src / "flexible.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string line = "dynamics: {modes: 6, damping: 0.02}";
  const auto at = text.find(line);
  ASSERT_NE(at, std::string::npos);
  const int line_no = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  const std::pair<const char*, const char*> variants[] = {
      {"dynamics: {modes: [1, 9999], damping: 0.02}", "does not exist"},
      {"dynamics: {band: [0.1, 3.0], damping: 0.02}", "no mode"}};  // below the first elastic mode (3.7 Hz)
  for (const auto& [dyn, says] : variants) {
    std::string t = text;
    t.replace(at, line.size(), dyn);
    std::ofstream(dir / "case.yaml") << t;
    auto c = config::read_case((dir / "case.yaml").string());
    c.refine = 0.5;
    pipeline::CasePipeline p(c, nullptr);
    try {
      p.analyse(c.conditions.front());
      FAIL() << "no error for " << dyn;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(e.line(), line_no) << m;
      EXPECT_NE(m.find(std::string("case.structure.dynamics.") + (says[0] == 'd' ? "modes" : "band")), std::string::npos) << m;
      EXPECT_NE(m.find(says), std::string::npos) << m;
    }
  }
}

// Units: the same airplane written in feet and slugs trims and flies as in SI (the
// reference's dimensional uses, q S, mu = 2 m / (rho S c), q c/2V and the dynamics, take
// the geometry's length unit: the fix of a trim that used ft^2 with Pa).
TEST(CasePipeline, SameAirplaneInFeetAndSlugsTrimsAndFliesAsInSi) {
  const fs::path dir = flexstab::support::scratch_dir() / "flexstab-pipeline-units";
  fs::create_directories(dir);
  auto write = [&](bool feet) {
    const double L = feet ? 0.3048 : 1.0, M = feet ? 14.593902937206364 : 1.0;
    auto l = [&](double x) { return fmt::format("{:.17g}", x / L); };
    std::string t = "title: units\nunits: " + std::string(feet ? "ft-slug" : "SI") + "\n";
    t += "geometry:\n  sref: " + fmt::format("{:.17g}", 10.0 / (L * L)) + "\n  cref: " + l(1.0) + "\n  bref: " + l(10.0) +
         "\n  ref: [" + l(0.25) + ", 0, 0]\n  surfaces:\n";
    t += "    - {name: wing, nchord: 4, yduplicate: 0.0, sections: [{xle: [0, 0, 0], chord: " + l(1.0) +
         ", nspan: 8}, {xle: [0, " + l(5.0) + ", 0], chord: " + l(1.0) + "}]}\n";
    t += "    - {name: tail, nchord: 4, yduplicate: 0.0, sections: [{xle: [" + l(4.0) + ", 0, 0], chord: " + l(0.8) +
         ", nspan: 4, controls: [{name: elevator, xhinge: 0.7}]}, {xle: [" + l(4.0) + ", " + l(1.5) + ", 0], chord: " +
         l(0.8) + ", controls: [{name: elevator, xhinge: 0.7}]}]}\n";
    t += "mass: {mass: " + fmt::format("{:.17g}", 600.0 / M) + ", cg: [" + l(0.3) + ", 0, 0], inertia: {Ixx: " +
         fmt::format("{:.17g}", 2000.0 / (M * L * L)) + ", Iyy: " + fmt::format("{:.17g}", 1500.0 / (M * L * L)) +
         ", Izz: " + fmt::format("{:.17g}", 3300.0 / (M * L * L)) + ", Ixz: 0}}\n";
    t += "conditions:\n  - {name: c, mach: 0.2, altitude: " + l(1000.0) + ", trim: {pitch_control: elevator, load_factor: 1.5}}\n";
    const fs::path p = dir / (feet ? "ft.yaml" : "si.yaml");
    std::ofstream(p) << t;
    return config::read_case(p.string());
  };
  const auto si = write(false), ft = write(true);
  pipeline::CasePipeline a(si, nullptr), b(ft, nullptr);
  const auto ra = a.analyse(si.conditions.front()), rb = b.analyse(ft.conditions.front());
  const auto& ca = ra.columns.at(0);
  const auto& cb = rb.columns.at(0);
  EXPECT_NEAR(cb.stability.condition.alpha, ca.stability.condition.alpha, 1e-9);
  EXPECT_NEAR(cb.stability.coefficients.CL, ca.stability.coefficients.CL, 1e-9);
  EXPECT_GT(ca.stability.coefficients.CL, 0.3);  // 1.5 g: C_L = n W / (q S)
  EXPECT_NEAR(*cb.statics.maneuver_margin, *ca.statics.maneuver_margin, 1e-9);
  EXPECT_NEAR(*cb.statics.elevator_per_g, *ca.statics.elevator_per_g, 1e-9);
  EXPECT_NEAR(*cb.statics.elevator_per_speed, *ca.statics.elevator_per_speed, 1e-9);
  // Roots to 1e-5 (the phugoid's, 0.075/s, moves by 2e-6 of itself between the two inputs:
  // the trims converge to 1e-10 and the phugoid amplifies it; the bug was a factor 10.8).
  ASSERT_TRUE(ca.dynamics && cb.dynamics);
  for (std::size_t k = 0; k < ca.dynamics->longitudinal->roots.size(); ++k)
    EXPECT_LE(std::abs(cb.dynamics->longitudinal->roots[k] - ca.dynamics->longitudinal->roots[k]),
              1e-5 * std::abs(ca.dynamics->longitudinal->roots[k]));
}

// moment_reference: the derivatives of a trimmed airplane (c.g. at x = 0.3) reported about
// the geometry's point (x = 0.25) are those of the same airplane analysed with no mass
// model, whose moments and rates are about that point, at the trimmed state: an independent
// path (fresh unit solutions about the point instead of the c.g. model recombined by
// CoefficientModel::moved), to 1e-10. Transfer check (moments about P = about the c.g. +
// (r_cg - r_P) x F): Cm_alpha moves by about -(x_cg - x_P)/c CL_alpha (small alpha, 2%).
TEST(CasePipeline, DerivativesAboutAGivenMomentReferenceAreTheAirplanesAboutThatPoint) {
  const fs::path dir = flexstab::support::scratch_dir() / "flexstab-pipeline-moments";
  fs::create_directories(dir);
  const std::string geometry = R"(geometry:
  sref: 10
  cref: 1
  bref: 10
  ref: [0.25, 0, 0]
  surfaces:
    - {name: wing, nchord: 4, yduplicate: 0.0, sections: [{xle: [0, 0, 0], chord: 1, nspan: 8}, {xle: [0.2, 5, 0.3], chord: 1}]}
    - {name: tail, nchord: 4, yduplicate: 0.0, sections: [{xle: [4, 0, 0], chord: 0.8, nspan: 4, controls: [{name: elevator, xhinge: 0.7}]}, {xle: [4, 1.5, 0], chord: 0.8, controls: [{name: elevator, xhinge: 0.7}]}]}
)";
  auto write = [&](const std::string& name, const std::string& rest) {
    const fs::path p = dir / name;
    std::ofstream(p) << "title: moments\n" << geometry << rest;
    return config::read_case(p.string());
  };
  const auto about = write("about.yaml", R"(moment_reference: geometry
mass: {mass: 600, cg: [0.3, 0, 0], inertia: {Ixx: 2000, Iyy: 1500, Izz: 3300, Ixz: 0}}
conditions:
  - {name: c, mach: 0.2, altitude: 1000, trim: {pitch_control: elevator}}
)");
  pipeline::CasePipeline a(about, nullptr);
  const auto ra = a.analyse(about.conditions.front());
  const auto& col = ra.columns.at(0);
  ASSERT_TRUE(col.about_moment_point);
  const auto& st = col.stability.condition;
  const auto plain = write("plain.yaml", fmt::format(R"(conditions:
  - {{name: c, mach: 0.2, altitude: 1000, alpha: {:.17g}, controls: {{elevator: {:.17g}}}}}
)", st.alpha * 180.0 / M_PI, st.delta.at(0) * 180.0 / M_PI));
  pipeline::CasePipeline b(plain, nullptr);
  const auto rb = b.analyse(plain.conditions.front());
  // Act
  const auto& got = col.reported();
  const auto& want = rb.columns.at(0).stability;
  // Assert
  EXPECT_EQ(ra.header.moment_reference, (std::array<double, 3>{0.25, 0, 0}));
  EXPECT_EQ(ra.header.cg_reference, (std::array<double, 3>{0.3, 0, 0}));
  const double scale = want.derivatives.value.cwiseAbs().maxCoeff();
  EXPECT_LT((got.derivatives.value - want.derivatives.value).cwiseAbs().maxCoeff(), 1e-10 * scale);
  EXPECT_NEAR(got.at_zero.Cm, want.at_zero.Cm, 1e-10);
  EXPECT_NEAR(got.coefficients.Cm, want.coefficients.Cm, 1e-10);
  ASSERT_TRUE(got.rate_derivatives && want.rate_derivatives);
  EXPECT_LT((got.rate_derivatives->value - want.rate_derivatives->value).cwiseAbs().maxCoeff(),
            1e-10 * want.rate_derivatives->value.cwiseAbs().maxCoeff());
  // The trim is about the c.g.: Cm 0 there, not about the point.
  EXPECT_LT(std::abs(col.stability.coefficients.Cm), 1e-9);
  EXPECT_GT(std::abs(got.coefficients.Cm), 1e-3);
  const double dcm = got.derivatives.get("Cm", "alpha") - col.stability.derivatives.get("Cm", "alpha");
  const double expect = -(0.3 - 0.25) / 1.0 * col.stability.derivatives.get("CL", "alpha");
  EXPECT_NEAR(dcm, expect, 0.02 * std::abs(expect));
}

// A half NASTRAN model (nastran: {half: true}, one plate spline through the right wing's
// RBAR-tied chord grids) and the full airplane written out (both splines) give the same
// static-elastic airplane: every free-free and fixed-free derivative to 1e-9 of the
// largest (tests/support/nastran_decks.hpp's stick airplane).
TEST(CasePipeline, AHalfNastranModelFliesAsTheFullOne) {
  const fs::path dir = flexstab::support::scratch_dir() / "flexstab-pipeline-half";
  fs::create_directories(dir);
  std::ofstream(dir / "half.bdf") << support::stick_airplane_deck(true);
  std::ofstream(dir / "full.bdf") << support::stick_airplane_deck(false);
  const std::string right = "[111, 112, 113, 114, 115, 211, 212, 213, 214, 215]";
  const std::string left = "[121, 122, 123, 124, 125, 221, 222, 223, 224, 225]";
  auto write = [&](const std::string& name, const std::string& structure) {
    const fs::path p = dir / name;
    std::ofstream(p) << R"(title: half
geometry:
  sref: 19.2
  cref: 1.2
  bref: 16
  ref: [3.4, 0, 0]
  surfaces:
    - {name: wing, nchord: 4, yduplicate: 0.0, sections: [{xle: [3.0, 0, 0], chord: 1.2, nspan: 8}, {xle: [3.5, 8, 0.2], chord: 1.2}]}
structure:
)" << structure << R"(conditions:
  - {name: c, mach: 0.3, alpha: 2.0, altitude: 3000}
)";
    return config::read_case(p.string());
  };
  const auto half = write("half.yaml", "  nastran: {file: half.bdf, half: true}\n  clamp: {grid: 3}\n  splines:\n    - {surface: wing, grids: " +
                                           right + "}\n");
  const auto full = write("full.yaml", "  nastran: full.bdf\n  clamp: {grid: 3}\n  splines:\n    - {surface: wing, grids: " + right +
                                           "}\n    - {surface: wing, image: true, grids: " + left + "}\n");
  // Act
  pipeline::CasePipeline a(half, nullptr), b(full, nullptr);
  const auto ra = a.analyse(half.conditions.front()), rb = b.analyse(full.conditions.front());
  // Assert
  ASSERT_EQ(ra.columns.size(), 3u);
  ASSERT_EQ(rb.columns.size(), 3u);
  for (std::size_t k = 1; k < 3; ++k) {
    const Eigen::MatrixXd& x = ra.columns[k].stability.derivatives.value;
    const Eigen::MatrixXd& y = rb.columns[k].stability.derivatives.value;
    EXPECT_LT((x - y).cwiseAbs().maxCoeff(), 1e-9 * y.cwiseAbs().maxCoeff()) << ra.columns[k].name;
  }
  // The elastic airplane differs from the rigid one (the check has something to compare).
  EXPECT_GT(std::abs(rb.columns[1].stability.derivatives.get("CL", "alpha") /
                         rb.columns[0].stability.derivatives.get("CL", "alpha") - 1.0), 1e-3);
}
