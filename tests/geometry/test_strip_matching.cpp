// GD strip matching (geometry/strip_matching.hpp): where the strip edges go, that the rest
// of the paneling follows split strips, mirror symmetry, COMPONENT junctions and the
// trailing-line warning. Expected edges are worked out by hand from the rules in
// docs/theory.md ("Trailing lines near other surfaces"); the aerodynamic checks are
// invariances (the same geometry written another way gives the same numbers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

#include "flexstab/geometry/panel_set.hpp"
#include "tests/support/airplanes.hpp"
#include "tests/support/solve.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

geometry::PanelSet panels(const config::AvlGeometry& g, bool matching = true) {
  geometry::PanelingOptions opt;
  opt.strip_matching = matching;
  return geometry::build_panels(g, opt);
}

int surface_index(const geometry::PanelSet& ps, const std::string& name) {
  for (std::size_t s = 0; s < ps.surfaces.size(); ++s)
    if (ps.surfaces[s].name == name) return static_cast<int>(s);
  ADD_FAILURE() << "no surface " << name;
  return 0;
}

/// Strip edges of a surface as (y, z) points, sorted along its span (by y, then z).
std::vector<std::array<double, 2>> edges(const geometry::PanelSet& ps, const std::string& name) {
  const auto& s = ps.surfaces[surface_index(ps, name)];
  std::vector<std::array<double, 2>> out;
  for (int k = s.first_strip; k < s.first_strip + s.strip_count; ++k) {
    const int p = ps.strips[k].first_panel;
    out.push_back({ps.ya[p], ps.za[p]});
    out.push_back({ps.yb[p], ps.zb[p]});
  }
  std::sort(out.begin(), out.end());
  std::vector<std::array<double, 2>> u;
  for (const auto& e : out)
    if (u.empty() || std::hypot(e[0] - u.back()[0], e[1] - u.back()[1]) > 1e-12) u.push_back(e);
  return u;
}

std::vector<double> edge_y(const geometry::PanelSet& ps, const std::string& name) {
  std::vector<double> y;
  for (const auto& e : edges(ps, name)) y.push_back(e[0]);
  return y;
}
std::vector<double> edge_z(const geometry::PanelSet& ps, const std::string& name) {
  std::vector<double> z;
  for (const auto& e : edges(ps, name)) z.push_back(e[1]);
  std::sort(z.begin(), z.end());
  return z;
}

config::AvlSurface plate(const std::string& name, double x, double chord, config::AvlSection a, config::AvlSection b,
                         int nspan, int nchord = 2) {
  config::AvlSurface s;
  s.name = name;
  s.nchord = nchord;
  s.nspan = nspan;
  a.xle[0] = b.xle[0] = x;
  a.chord = b.chord = chord;
  s.sections = {a, b};
  return s;
}

void expect_same_panels(const geometry::PanelSet& a, const geometry::PanelSet& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  const std::vector<const std::vector<double>*> fa{&a.xa, &a.ya, &a.za, &a.ca, &a.xb, &a.yb, &a.zb, &a.cb,
                                                   &a.cpx, &a.cpy, &a.cpz, &a.ex, &a.ey, &a.ez, &a.area};
  const std::vector<const std::vector<double>*> fb{&b.xa, &b.ya, &b.za, &b.ca, &b.xb, &b.yb, &b.zb, &b.cb,
                                                   &b.cpx, &b.cpy, &b.cpz, &b.ex, &b.ey, &b.ez, &b.area};
  for (std::size_t f = 0; f < fa.size(); ++f)
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_NEAR((*fa[f])[i], (*fb[f])[i], tol) << "array " << f << " panel " << i;
  ASSERT_EQ(a.control_names, b.control_names);
  for (std::size_t c = 0; c < a.controls.size(); ++c) {
    ASSERT_EQ(a.controls[c].size(), b.controls[c].size()) << a.control_names[c];
    for (std::size_t l = 0; l < a.controls[c].size(); ++l) {
      EXPECT_EQ(a.controls[c][l].panel, b.controls[c][l].panel);
      EXPECT_NEAR(a.controls[c][l].gain, b.controls[c][l].gain, tol);
      EXPECT_NEAR((a.controls[c][l].hinge - b.controls[c][l].hinge).norm(), 0.0, tol);
    }
  }
}

bool any_contains(const std::vector<std::string>& v, const std::string& what) {
  return std::any_of(v.begin(), v.end(), [&](const std::string& s) { return s.find(what) != std::string::npos; });
}

}  // namespace

// Source: the rules applied by hand. Plate A (x = -3, 5 strips of 0.3 from y = 0 to 1.5) is
// ahead of wing B (x = 0, 18 strips of 5/18 from 0 to 5), both in z = 0, no images. First B
// is matched to A's lines (the surface in the wake to the one ahead): 0.3 lies 0.022 (8% of
// the strip) from B's edge 5/18: snap; 0.6 is 0.044 (16%) from 10/18: snap; 0.9 is 0.067 (24%)
// from 15/18: snap; 1.2 lies 0.089 and 0.189 (32%, 68%) from the ends of [20/18, 25/18]:
// split; 1.5 lies 0.111 and 0.167 (40%, 60%) from those of [25/18, 30/18]: split. Then A is
// matched to the lines B kept of its own inside A's span: 20/18 lies 0.211 and 0.089 (70%,
// 30%) from the ends of [0.9, 1.2]: split; 25/18 lies 0.189 and 0.111 (63%, 37%) from those
// of [1.2, 1.5]: split.
TEST(StripMatching, SnapsAFreeEdgeWithinAQuarterStripElseSplits) {
  auto g = support::header(10, 1, 10);
  g.surfaces = {plate("A", -3.0, 0.6, support::section(0, 0, 0, 1), support::section(0, 1.5, 0, 1), 5),
                plate("B", 0.0, 1.0, support::section(0, 0, 0, 1), support::section(0, 5.0, 0, 1), 18)};
  const auto ps = panels(g);
  const std::vector<double> common{0.0, 0.3, 0.6, 0.9, 20 / 18.0, 1.2, 25 / 18.0, 1.5};
  const auto a = edge_y(ps, "A");
  ASSERT_EQ(a.size(), common.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], common[k], 1e-14) << k;
  std::vector<double> b_expected = common;
  for (int k = 6; k <= 18; ++k) b_expected.push_back(5.0 * k / 18.0);
  const auto b = edge_y(ps, "B");
  ASSERT_EQ(b.size(), b_expected.size());
  for (std::size_t k = 0; k < b.size(); ++k) EXPECT_NEAR(b[k], b_expected[k], 1e-14) << k;
  ASSERT_EQ(ps.paneling_notes.size(), 2u);
  EXPECT_EQ(ps.paneling_notes[0], "A: 2 strips split at B trailing lines");
  EXPECT_EQ(ps.paneling_notes[1], "B: 3 strip edges snapped and 2 strips split at A trailing lines");
  EXPECT_TRUE(ps.paneling_warnings.empty()) << ps.paneling_warnings[0];
  // Without matching: the edges as Nspan gives them, and A's tip line through B's strip
  // [25/18, 30/18], in its plane, is warned about, naming both surfaces and both stations.
  const auto off = panels(g, false);
  EXPECT_EQ(edge_y(off, "A").size(), 6u);
  EXPECT_EQ(edge_y(off, "B").size(), 19u);
  EXPECT_TRUE(off.paneling_notes.empty());
  EXPECT_TRUE(any_contains(off.paneling_warnings, "test-geometry:0: surface 'B': a trailing line of surface 'A' at "
                                                  "(y, z) = (1.5, 0) passes 0.0278 from its control points at "
                                                  "(y, z) = (1.52778, 0) (10% of the strip width 0.278)"))
      << (off.paneling_warnings.empty() ? "none" : off.paneling_warnings[0]);
  EXPECT_TRUE(any_contains(off.paneling_warnings, "strip matching is off"));
}

// Source: perpendicular projection in the y-z plane, by hand. A flat plate's edge line at
// y = 0.3, z = 0 and a wing with 10 deg dihedral: the foot on the wing's span line
// (cos g, sin g) lies at arc length 0.3 cos g, i.e. y = 0.3 cos^2 g, z = 0.3 cos g sin g,
// 0.3 sin g = 0.052 off the wing's plane (< half its strip width 0.3 / cos g... = 0.305).
TEST(StripMatching, ProjectsPerpendicularToTheSpanLineOfADihedralSurface) {
  auto g = support::header(10, 1, 10);
  const double gam = 10 * kDeg;
  const double span = 3.0 / std::cos(gam);  // 10 strips of arc 0.3 / cos g... end at y = 3
  g.surfaces = {plate("flat", -3.0, 0.6, support::section(0, 0, 0, 1), support::section(0, 0.6, 0, 1), 2),
                plate("dihedral", 0.0, 1.0, support::section(0, 0, 0, 1),
                      support::section(0, span * std::cos(gam), span * std::sin(gam), 1), 10)};
  const auto ps = panels(g);
  const auto e = edges(ps, "dihedral");
  bool found = false;
  for (const auto& p : e)
    found = found || (std::abs(p[0] - 0.3 * std::cos(gam) * std::cos(gam)) < 1e-13 &&
                      std::abs(p[1] - 0.3 * std::cos(gam) * std::sin(gam)) < 1e-13);
  EXPECT_TRUE(found) << "no edge at the foot of the line y = 0.3";
  // A vertical fin through the plane z = 0 (from z = -0.4 to 1.6, 10 strips of 0.2 but
  // offset: Nspan 9): the wing's root line (0, 0) makes a fin edge at z = 0.
  auto t = support::header(10, 1, 10);
  config::AvlSurface w = plate("wing", 0.0, 1.0, support::section(0, 0, 0, 1), support::section(0, 5, 0, 1), 10);
  w.yduplicate = true;
  t.surfaces = {w, plate("fin", 4.5, 1.0, support::section(0, 0, -0.4, 1), support::section(0, 0, 1.6, 1), 9),
                // a cruciform tail through the fin at z = 0.77 (its root line makes a fin edge there)
                plate("cross", 4.8, 0.8, support::section(0, 0, 0.77, 1), support::section(0, 1.5, 0.77, 1), 5)};
  t.surfaces[2].yduplicate = true;
  const auto fin = edge_z(panels(t), "fin");
  for (double z : {0.0, 0.77})
    EXPECT_TRUE(std::any_of(fin.begin(), fin.end(), [&](double v) { return std::abs(v - z) < 1e-13; })) << z;
}

// Matching adds nothing where nothing needs it: one surface, surfaces whose strips already
// line up (the aligned airplanes), and surfaces farther off each other's planes than half a
// strip (a tail 2 chords above the wing).
TEST(StripMatching, AddsNothingToOneSurfaceAlignedStripsOrSurfacesFarApart) {
  const auto one = support::rectangular_wing(6.0, 4, 9, 1.0, 1.0);
  auto aligned = support::canard_wing(support::Spanwise::aligned);
  auto ttail = support::wing_ttail_fin(support::Spanwise::aligned);
  auto apart = support::header(10, 1, 10);
  apart.surfaces = {plate("wing", 0.0, 1.0, support::section(0, 0, 0, 1), support::section(0, 5, 0, 1), 13),
                    plate("tail", 5.0, 0.8, support::section(0, 0, 2.0, 1), support::section(0, 1.5, 2.0, 1), 4)};
  for (const config::AvlGeometry* g : std::vector<const config::AvlGeometry*>{&one, &aligned, &ttail, &apart}) {
    const auto on = panels(*g), off = panels(*g, false);
    EXPECT_TRUE(on.paneling_notes.empty()) << g->title << ": " << on.paneling_notes[0];
    EXPECT_TRUE(on.paneling_warnings.empty()) << g->title << ": " << on.paneling_warnings[0];
    expect_same_panels(on, off, 0.0);
  }
}

// The image of a YDUPLICATE surface is built from the same edges, so the surface is matched
// to the lines near its image too: a one-sided store plate ahead of the left wing (lines at
// y = -2.5 ... -2.0) gives the left half (the image of the right) edges on every store line,
// and every wing panel keeps an exact partner. On the symmetric canard-wing with strips that
// do not line up, the symmetric + antisymmetric solve equals the full-span solve to 1e-10.
TEST(StripMatching, KeepsMirrorPairsExact) {
  auto g = support::header(10, 1, 10);
  config::AvlSurface w = plate("wing", 0.0, 1.0, support::section(0, 0, 0, 1), support::section(0, 5, 0, 1), 18);
  w.yduplicate = true;
  g.surfaces = {w, plate("store", -2.0, 0.5, support::section(0, -2.5, 0, 1), support::section(0, -2.0, 0, 1), 5)};
  const auto ps = panels(g);
  ASSERT_FALSE(ps.paneling_notes.empty());
  const auto right = edge_y(ps, "wing"), left = edge_y(ps, "wing (YDUP)");
  ASSERT_EQ(right.size(), left.size());
  for (std::size_t k = 0; k < right.size(); ++k) EXPECT_EQ(left[left.size() - 1 - k], -right[k]) << k;
  for (double y : edge_y(ps, "store"))
    EXPECT_TRUE(std::any_of(left.begin(), left.end(), [&](double v) { return std::abs(v - y) < 1e-13; })) << y;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.surfaces[ps.strips[ps.strip[i]].surface].name == "store") continue;
    ASSERT_GE(ps.mirror[i], 0) << i;
    EXPECT_EQ(ps.cpy[ps.mirror[i]], -ps.cpy[i]);
    EXPECT_EQ(ps.cpx[ps.mirror[i]], ps.cpx[i]);
  }

  const auto cw = support::canard_wing(support::Spanwise::mismatched, 1, 18);
  const auto half = support::solve(cw, 0.3, 2 * kDeg, aero::SymmetryMode::Automatic);
  const auto full = support::solve(cw, 0.3, 2 * kDeg, aero::SymmetryMode::Full);
  ASSERT_FALSE(half.panels.paneling_notes.empty());
  ASSERT_TRUE(half.panels.symmetric());
  ASSERT_TRUE(half.aero->aic().uses_symmetry());
  analysis::FlightCondition fc{2 * kDeg, 0.03, 0.02, 0.01, -0.015, {0.02, -0.01}};
  const auto a = half.aero->analyse(fc), b = full.aero->analyse(fc);
  const double scale = b.derivatives.value.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < a.derivatives.value.size(); ++i)
    EXPECT_NEAR(a.derivatives.value(i), b.derivatives.value(i), 1e-10 * scale) << "entry " << i;
}

// Split strips are built from fractions of their section interval like every other strip:
// a tapered, cambered wing with an aileron, split by a plate's lines inside the aileron
// interval, equals the same wing written with a SECTION at every strip edge (interpolated
// leading edge and chord, the same camber and incidence, the aileron on each section).
// Camber (uniform NACA 2412) and incidence (constant 2 deg) are the same on every section so
// that AVL's lofting gives the same chord line and slope either way.
TEST(StripMatching, SplitStripsCarryControlsCamberAndIncidenceLikeSectionsWrittenThere) {
  const auto naca = config::naca4_camber(2412);
  const config::AvlControl ail{"aileron", 1.0, 0.75, {0, 0, 0}, -1.0, 0};
  auto sec = [&](double y) {
    const double t = y / 4.0;
    auto s = support::section(0.3 * t, y, 0.2 * t, 1.2 - 0.6 * t, 0, 0.0, 2.0);
    s.camber = naca;
    if (y >= 2.0 - 1e-12) s.controls = {ail};
    return s;
  };
  auto wing_matched = support::header(10, 1, 8);
  config::AvlSurface w;
  w.name = "wing";
  w.nchord = 4;
  w.yduplicate = true;
  w.sections = {sec(0.0), sec(2.0), sec(4.0)};
  w.sections[0].nspan = 4;  // edges 0, 0.5, 1, 1.5, 2
  w.sections[1].nspan = 4;  // edges 2, 2.5, 3, 3.5, 4
  // Plate lines at y = 2.7 (0.2 = 40% of [2.5, 3]: split) and 3.1 (0.1 = 20% of [3, 3.5]: snap 3 -> 3.1).
  auto p = plate("plate", -3.0, 0.5, support::section(0, 2.7, 0.135, 1), support::section(0, 3.1, 0.155, 1), 1);
  wing_matched.surfaces = {w, p};
  const auto matched = panels(wing_matched);
  const auto y = edge_y(matched, "wing");
  const std::vector<double> expected{0, 0.5, 1, 1.5, 2, 2.5, 2.7, 3.1, 3.5, 4};
  ASSERT_EQ(y.size(), expected.size());
  for (std::size_t k = 0; k < y.size(); ++k) EXPECT_NEAR(y[k], expected[k], 1e-12) << k;
  auto by_hand = support::header(10, 1, 8);
  config::AvlSurface h = w;
  h.sections.clear();
  for (double e : expected) {
    h.sections.push_back(sec(e));
    h.sections.back().nspan = 1;
  }
  by_hand.surfaces = {h, p};
  expect_same_panels(matched, panels(by_hand, false), 1e-12);
}

// A flap modelled as its own SURFACE of the wing's COMPONENT (AVL primer, rule 3: "the two
// surfaces must be given the same COMPONENT and the same spanwise point spacing") with its
// own spacing: matching gives both the union of their strip edges, and the airplane then is
// the one-surface wing with the flap as a CONTROL, paneled on those edges (the flap panels
// are that wing's last chordwise row): the same panels, the same lifting pressures of every
// unit solution, and with linear forces the same derivatives, to 1e-10. (The vortex force
// model, the default, treats the wing's trailing edge and the flap's leading edge as two
// surfaces' lines and differs in the lateral derivatives even with the strips lined up by
// hand, which is the force model's business, not the paneling's.)
TEST(StripMatching, SeparateFlapOfOneComponentEqualsTheOneSurfaceWingOnTheUnionOfEdges) {
  auto g = support::header(8, 1, 8);
  // Wing edges 4k/9; the flap's 0, 1, 2, 3, 4 become the same by snapping and splitting.
  config::AvlSurface w = plate("wing", 0.0, 0.75, support::section(0, 0, 0, 1), support::section(0, 4, 0, 1), 9, 3);
  config::AvlSurface f = plate("flap", 0.75, 0.25, support::section(0, 0, 0, 1), support::section(0, 4, 0, 1), 4, 1);
  w.component = f.component = 1;
  w.yduplicate = f.yduplicate = true;
  const config::AvlControl flap{"flap", 1.0, 0.0, {0, 1, 0}, 1.0, 0};
  for (auto& s : f.sections) s.controls = {flap};
  g.surfaces = {w, f};
  const auto two = panels(g);
  const auto wy = edge_y(two, "wing"), fy = edge_y(two, "flap");
  for (double e : fy)  // every flap edge is a wing edge, and every wing edge over the flap a flap edge
    EXPECT_TRUE(std::any_of(wy.begin(), wy.end(), [&](double v) { return std::abs(v - e) < 1e-13; })) << e;
  EXPECT_EQ(wy.size(), fy.size());
  EXPECT_EQ(two.paneling_notes,
            std::vector<std::string>{"flap: 3 strip edges snapped and 5 strips split at wing trailing lines (its mirror image alike)"});
  EXPECT_TRUE(two.paneling_warnings.empty()) << two.paneling_warnings[0];

  auto one_g = support::header(8, 1, 8);
  config::AvlSurface o;
  o.name = "wing";
  o.nchord = 4;
  o.yduplicate = true;
  const config::AvlControl te{"flap", 1.0, 0.75, {0, 1, 0}, 1.0, 0};
  for (double e : wy) {
    auto s = support::section(0, e, 0, 1.0, 1);
    s.controls = {te};
    o.sections.push_back(s);
  }
  one_g.surfaces = {o};
  const auto one = panels(one_g);
  ASSERT_EQ(one.size(), two.size());
  const double mach = 0.3;
  const analysis::RigidAerodynamics a2(two, config::reference_of(g), mach, 0.0, {}, {}, aero::ForceModel::linear);
  const analysis::RigidAerodynamics a1(one, config::reference_of(one_g), mach, 0.0, {}, {}, aero::ForceModel::linear);
  // Panel i of the two-surface set is the panel of the one-surface set with its control point.
  const Eigen::MatrixXd& u2 = a2.unit_dcp();
  const Eigen::MatrixXd& u1 = a1.unit_dcp();
  ASSERT_EQ(u1.cols(), u2.cols());
  const double scale = u1.cwiseAbs().maxCoeff();
  for (std::size_t i = 0; i < two.size(); ++i) {
    std::size_t j = 0;
    while (j < one.size() && std::hypot(std::hypot(one.cpx[j] - two.cpx[i], one.cpy[j] - two.cpy[i]), one.cpz[j] - two.cpz[i]) > 1e-12) ++j;
    ASSERT_LT(j, one.size()) << "no panel at the control point of panel " << i;
    EXPECT_NEAR(one.area[j], two.area[i], 1e-14);
    for (Eigen::Index c = 0; c < u1.cols(); ++c) EXPECT_NEAR(u2(i, c), u1(j, c), 1e-10 * scale) << i << " " << c;
  }
  analysis::FlightCondition fc{2 * kDeg, 0.02, 0.01, 0.01, -0.01, {0.03}};
  const auto r2 = a2.analyse(fc), r1 = a1.analyse(fc);
  const double ds = r1.derivatives.value.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < r1.derivatives.value.size(); ++i)
    EXPECT_NEAR(r2.derivatives.value(i), r1.derivatives.value(i), 1e-10 * ds) << "entry " << i;
  EXPECT_NEAR(r2.coefficients.CL, r1.coefficients.CL, 1e-10);
  EXPECT_NEAR(r2.coefficients.CD, r1.coefficients.CD, 1e-10);
}

// COMPONENT: the end sections of two surfaces of one component that meet must coincide. A
// wing written as two SURFACEs of one component equals the one-surface wing (no edge added,
// no warning); a gap or a chord step at the junction is warned about, naming both surfaces,
// their SECTION lines and the station; surfaces of different components are not checked.
TEST(StripMatching, ComponentJunctionsMustCloseAndThenActAsOneSurface) {
  auto piece = [](const std::string& name, double y0, double y1, double c0, double c1, int line0) {
    config::AvlSurface s;
    s.name = name;
    s.nchord = 3;
    s.yduplicate = true;
    s.component = 2;
    s.sections = {support::section(0.1 * y0, y0, 0.05 * y0, c0, 4), support::section(0.1 * y1, y1, 0.05 * y1, c1)};
    s.sections[0].line = line0;
    s.sections[1].line = line0 + 2;
    return s;
  };
  auto two = support::header(8, 1, 8);
  two.surfaces = {piece("inner", 0, 2, 1.2, 0.9, 10), piece("outer", 2, 4, 0.9, 0.6, 20)};
  auto one = support::header(8, 1, 8);
  config::AvlSurface s = two.surfaces[0];
  s.sections.push_back(two.surfaces[1].sections[1]);
  s.sections[1].nspan = 4;
  one.surfaces = {s};
  const auto ps2 = panels(two);
  EXPECT_TRUE(ps2.paneling_notes.empty());
  EXPECT_TRUE(ps2.paneling_warnings.empty()) << ps2.paneling_warnings[0];
  const auto ps1 = panels(one);
  ASSERT_EQ(ps1.size(), ps2.size());
  // Same panels up to the order of the surfaces (inner, inner image, outer, outer image vs
  // wing, image): compare the sorted control points.
  auto cps = [](const geometry::PanelSet& ps) {
    std::vector<std::array<double, 3>> v;
    for (std::size_t i = 0; i < ps.size(); ++i) v.push_back({ps.cpy[i], ps.cpx[i], ps.cpz[i]});
    std::sort(v.begin(), v.end());
    return v;
  };
  const auto c1 = cps(ps1), c2 = cps(ps2);
  for (std::size_t i = 0; i < c1.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c1[i][k], c2[i][k], 1e-14) << i;

  auto gap = two;
  gap.surfaces[1].sections[0].xle[1] = 2.01;  // leading edges 0.01 apart
  const auto wg = panels(gap).paneling_warnings;
  ASSERT_EQ(wg.size(), 1u);
  EXPECT_NE(wg[0].find("test-geometry:12: COMPONENT 2: surfaces 'inner' (SECTION line 12) and 'outer' (SECTION line 20) "
                       "meet at (y, z) = (2, 0.1)"), std::string::npos) << wg[0];
  EXPECT_NE(wg[0].find("leading edges 0.01 apart"), std::string::npos) << wg[0];
  auto step = two;
  step.surfaces[1].sections[0].chord = 0.8;
  const auto ws = panels(step).paneling_warnings;
  ASSERT_EQ(ws.size(), 1u);
  EXPECT_NE(ws[0].find("chords 0.9 and 0.8"), std::string::npos) << ws[0];
  auto separate = step;
  separate.surfaces[1].component = 3;
  EXPECT_TRUE(panels(separate).paneling_warnings.empty());
}

// The known bad case: a fin in y = 0 behind a vertical plate in the same plane whose strip
// edges fall exactly on the fin's control points (plate 8 strips, fin 4 over the same
// height). Without matching the influence is singular there and it is warned about; with
// matching the fin gets the plate's edges and equals the fin written with 8 strips.
TEST(StripMatching, FinBehindACoplanarPlateIsMatchedOrWarned) {
  auto g = support::header(2, 1, 2);
  g.surfaces = {plate("plate", -2.0, 1.0, support::section(0, 0, 0, 1), support::section(0, 0, 1.0, 1), 8, 4),
                plate("fin", 0.0, 1.0, support::section(0, 0, 0, 1), support::section(0, 0, 1.0, 1), 4, 4)};
  auto aligned = g;
  aligned.surfaces[1].nspan = 8;
  const auto off = panels(g, false);
  ASSERT_FALSE(off.paneling_warnings.empty());
  EXPECT_TRUE(any_contains(off.paneling_warnings, "surface 'fin': a trailing line of surface 'plate' at (y, z) = (0, 0.125) "
                                                  "passes 0 from its control points at (y, z) = (0, 0.125)"))
      << off.paneling_warnings[0];
  EXPECT_TRUE(any_contains(off.paneling_warnings, "(4 strips of 'fin' have such a line)")) << off.paneling_warnings[0];
  const auto on = panels(g);
  EXPECT_TRUE(on.paneling_warnings.empty()) << on.paneling_warnings[0];
  EXPECT_EQ(on.paneling_notes, std::vector<std::string>{"fin: 4 strips split at plate trailing lines"});
  expect_same_panels(on, panels(aligned), 1e-15);
}
