// GD paneling: areas, normals, mirrors, spacing, controls. Expected values are exact
// geometry (areas of trapezoids, AVL spacing definitions), not the code's own output.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <sstream>
#include <string>

#include "flexstab/config/avl_reader.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/geometry/spacing.hpp"
#include "tests/support/solve.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;

TEST(Spacing, EqualCosineAndSineFollowAvlDefinitions) {
  const auto eq = geometry::spacing_nodes(4, 0.0);
  EXPECT_NEAR(eq[1], 0.25, 1e-15);
  const auto co = geometry::spacing_nodes(4, 1.0);
  EXPECT_NEAR(co[1], 0.5 * (1 - std::cos(std::numbers::pi / 4)), 1e-15);
  const auto si = geometry::spacing_nodes(4, 2.0);  // bunched at the start
  EXPECT_LT(si[1], 0.25 * 0.5);
  const auto ms = geometry::spacing_nodes(4, -2.0);  // bunched at the end
  EXPECT_GT(ms[3], 1.0 - 0.25 * 0.5);
  for (double p : {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, -1.5})
    for (int k = 0; k < 4; ++k) EXPECT_LT(geometry::spacing_nodes(4, p)[k], geometry::spacing_nodes(4, p)[k + 1]);
}

TEST(PanelSet, RectangularWingAreasSumToPlanformArea) {
  const auto ps = geometry::build_panels(support::rectangular_wing(4.0, 5, 7, 1.0, 1.0));
  ASSERT_EQ(ps.size(), 2u * 5 * 7);
  const double area = std::accumulate(ps.area.begin(), ps.area.end(), 0.0);
  EXPECT_NEAR(area, 4.0, 1e-12);  // span 4 x chord 1
  for (std::size_t i = 0; i < ps.size(); ++i) EXPECT_NEAR(ps.nz[i], 1.0, 1e-15);
  EXPECT_TRUE(ps.symmetric());
}

TEST(PanelSet, DuplicateHalfIsTheMirrorImage) {
  const auto ps = geometry::build_panels(support::delta_wing(2.0, 4, 6));
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const int m = ps.mirror[i];
    ASSERT_GE(m, 0);
    EXPECT_EQ(ps.mirror[m], static_cast<int>(i));
    EXPECT_NEAR(ps.cpy[m], -ps.cpy[i], 1e-12);
    EXPECT_NEAR(ps.cpx[m], ps.cpx[i], 1e-12);
    EXPECT_NEAR(ps.area[m], ps.area[i], 1e-15);
    EXPECT_NEAR(ps.ny[m], -ps.ny[i], 1e-15);
    EXPECT_NEAR(ps.nz[m], ps.nz[i], 1e-15);
  }
}

TEST(PanelSet, TrapezoidCentroidIsExact) {
  // One panel: chord 2 at y = 0, chord 1 at y = 1, leading edge x = y (45 deg sweep).
  auto g = support::header(1.5, 1.5, 2.0);
  config::AvlSurface s;
  s.name = "one";
  s.nchord = 1;
  s.sections = {support::section(0, 0, 0, 2.0, 1), support::section(1, 1, 0, 1.0)};
  g.surfaces.push_back(s);
  const auto ps = geometry::build_panels(g);
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_NEAR(ps.area[0], 1.5, 1e-15);
  // Centroid of the quadrilateral (0,0) (2,0) (2,1) (1,1) by the shoelace formula: (11/9, 4/9).
  EXPECT_NEAR(ps.gx[0], 11.0 / 9.0, 1e-14);
  EXPECT_NEAR(ps.gy[0], 4.0 / 9.0, 1e-14);
}

TEST(PanelSet, VerticalFinOnCentrelineIsItsOwnMirror) {
  auto g = support::header(1, 1, 1);
  config::AvlSurface s;
  s.name = "fin";
  s.nchord = 3;
  s.sections = {support::section(0, 0, 0, 1.0, 4), support::section(0.5, 0, 1.0, 0.6)};
  g.surfaces.push_back(s);
  const auto ps = geometry::build_panels(g);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    EXPECT_EQ(ps.mirror[i], static_cast<int>(i));
    EXPECT_NEAR(std::abs(ps.ny[i]), 1.0, 1e-15);
  }
}

TEST(PanelSet, ControlPanelsLieAftOfTheHinge) {
  auto g = support::rectangular_wing(4.0, 10, 4);
  config::AvlControl c;
  c.name = "flap";
  c.gain = 1.0;
  c.xhinge = 0.7;
  c.sgn_dup = -1.0;
  for (auto& sec : g.surfaces[0].sections) sec.controls.push_back(c);
  const auto ps = geometry::build_panels(g);
  ASSERT_EQ(ps.control_names.size(), 1u);
  const auto& links = ps.controls[0];
  EXPECT_EQ(links.size(), 2u * 3 * 4);  // chord fractions 0.7-0.8, 0.8-0.9, 0.9-1.0, both halves
  for (const auto& l : links) {
    EXPECT_GT(ps.cpx[l.panel], 0.7);
    // SgnDup = -1 with the mirrored hinge: an antisymmetric (aileron) deflection.
    const Eigen::Vector3d de = l.gain * l.hinge.cross(ps.effective_normal(l.panel));
    EXPECT_NEAR(de.x(), ps.cpy[l.panel] > 0 ? 1.0 : -1.0, 1e-12);
  }
}

// The hinge is a panel edge whatever the chordwise paneling: the deflected panels cover
// exactly the control's chord (30% here), so C_m_delta does not jump with Nchord/Cspace.
TEST(PanelSet, DeflectedChordIsTheControlsChordForAnyChordwisePaneling) {
  for (double cspace : {0.0, 1.0, 2.0}) {
    for (int nchord = 2; nchord <= 13; ++nchord) {
      auto g = support::rectangular_wing(4.0, nchord, 4, cspace);
      config::AvlControl c;
      c.name = "flap";
      c.gain = 1.0;
      c.xhinge = 0.7;
      c.sgn_dup = 1.0;
      for (auto& sec : g.surfaces[0].sections) sec.controls.push_back(c);
      const auto ps = geometry::build_panels(g);
      double deflected = 0.0, total = 0.0;
      for (const auto& l : ps.controls[0]) deflected += ps.area[l.panel];
      for (double a : ps.area) total += a;
      EXPECT_NEAR(deflected / total, 0.3, 1e-12) << "Nchord " << nchord << " Cspace " << cspace;
    }
  }
}

TEST(PanelSet, CoincidentSectionsAreAnInputError) {
  auto g = support::header(1, 1, 1);
  config::AvlSurface s;
  s.name = "bad";
  s.nchord = 2;
  s.sections = {support::section(0, 0.5, 0, 1.0, 2), support::section(0.1, 0.5, 0, 1.0)};
  g.surfaces.push_back(s);
  EXPECT_THROW(geometry::build_panels(g), InputError);
}

// =====================================================================================
// AVL keywords honoured by the paneling: zero chords, lofting, CLAF, CDCL, DESIGN, flags.

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

config::AvlGeometry avl(const std::string& text) {
  std::istringstream in(text);
  return config::parse_avl(in, "inline.avl");
}

const std::string kHead = "T\n0.0\n0 0 0.0\n4.0 1.0 8.0\n0.0 0.0 0.0\n";

// Two panel sets are the same geometry: every kernel and normal array equal to `tol`.
void expect_same_panels(const geometry::PanelSet& a, const geometry::PanelSet& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  const std::vector<const std::vector<double>*> fa{&a.xa, &a.ya, &a.za, &a.ca, &a.xb, &a.yb, &a.zb, &a.cb,
                                                   &a.cpx, &a.cpy, &a.cpz, &a.ex, &a.ey, &a.ez, &a.area};
  const std::vector<const std::vector<double>*> fb{&b.xa, &b.ya, &b.za, &b.ca, &b.xb, &b.yb, &b.zb, &b.cb,
                                                   &b.cpx, &b.cpy, &b.cpz, &b.ex, &b.ey, &b.ez, &b.area};
  for (std::size_t f = 0; f < fa.size(); ++f)
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR((*fa[f])[i], (*fb[f])[i], tol) << "array " << f << " panel " << i;
}

}  // namespace

// Source: exact triangle and trapezoid areas and the shoelace centroid of the triangle
// (0,0) (1,0) (1,1) of a panel with chord 1 at y = 0 and chord 0 at y = 1 (LE x = y).
TEST(PanelSet, ZeroChordTipGivesTrianglesWithExactAreaAndCentroid) {
  auto g = support::header(0.5, 1.0, 2.0);
  config::AvlSurface s;
  s.name = "tri";
  s.nchord = 1;
  s.sections = {support::section(0, 0, 0, 1.0, 1), support::section(1, 1, 0, 0.0)};
  g.surfaces.push_back(s);
  const auto ps = geometry::build_panels(g);
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_EQ(ps.cb[0], 0.0);
  EXPECT_NEAR(ps.area[0], 0.5, 1e-15);
  EXPECT_NEAR(ps.gx[0], 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(ps.gy[0], 1.0 / 3.0, 1e-15);
  // Control point at midspan, f of the midspan chord 1/2: never on an edge line.
  EXPECT_NEAR(ps.cpx[0], 0.5 + 0.85 * 0.5, 1e-15);
  EXPECT_NEAR(ps.cpy[0], 0.5, 1e-15);
  // The delta wing helper (tip chord 0): the planform area b c_r / 2 = A/4 exactly.
  const auto d = geometry::build_panels(support::delta_wing(2.0, 4, 6));
  EXPECT_NEAR(std::accumulate(d.area.begin(), d.area.end(), 0.0), 0.5, 1e-14);
  for (double a : d.area) EXPECT_GT(a, 0.0);
}

// Source: AVL lofts the leading- and trailing-edge points linearly between sections
// (amake.f, MAKESURF). Here the LE and TE points are built in 3-D (TE = LE + c (cos a, 0,
// -sin a), nose up positive), interpolated at each strip's midspan, and the chord line's
// angle taken: the strip incidence and the flat panel's effective normal (sin a, 0, cos a)
// must follow it, and the strip chord is the interpolated chord (AVL's CHORD).
TEST(PanelSet, StripIncidenceIsTheChordLineThroughTheLoftedLeadingAndTrailingEdges) {
  auto g = support::header(4, 1, 8);
  config::AvlSurface s;
  s.name = "twisted";
  s.nchord = 3;
  s.sections = {support::section(0, 0, 0, 1.0, 8, 0.0, 3.0), support::section(0.5, 4, 0.3, 0.4, 0, 0.0, -2.0)};
  g.surfaces.push_back(s);
  const auto ps = geometry::build_panels(g);
  const Eigen::Vector3d leA(0, 0, 0), leB(0.5, 4, 0.3);
  const Eigen::Vector3d teA = leA + 1.0 * Eigen::Vector3d(std::cos(3 * kDeg), 0, -std::sin(3 * kDeg));
  const Eigen::Vector3d teB = leB + 0.4 * Eigen::Vector3d(std::cos(-2 * kDeg), 0, -std::sin(-2 * kDeg));
  double max_linear_gap = 0;
  for (const auto& st : ps.strips) {
    const double t = st.mid_le.y() / 4.0;
    const Eigen::Vector3d le = (1 - t) * leA + t * leB, te = (1 - t) * teA + t * teB;
    const double a = std::atan2(-(te - le).z(), (te - le).x());
    EXPECT_NEAR(st.incidence, a, 1e-15);
    EXPECT_NEAR(st.chord, 1.0 + t * (0.4 - 1.0), 1e-15);
    max_linear_gap = std::max(max_linear_gap, std::abs(a - (3.0 + t * (-5.0)) * kDeg));
  }
  // The mean-plane normal here is (0, -sin g, cos g) with dihedral g; rotated nose up by a
  // about the span axis (0, cos g, sin g): e = (sin a, -sin g cos a, cos g cos a).
  const double gam = std::atan2(0.3, 4.0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double a = ps.strips[ps.strip[i]].incidence;
    EXPECT_NEAR(ps.ex[i], std::sin(a), 1e-15);
    EXPECT_NEAR(ps.ey[i], -std::sin(gam) * std::cos(a), 1e-15);
    EXPECT_NEAR(ps.ez[i], std::cos(gam) * std::cos(a), 1e-15);
  }
  // Linear Ainc interpolation would be up to ~1 deg off on this 0.4 taper, 5 deg twist.
  EXPECT_GT(max_linear_gap, 0.9 * kDeg);
}

// Source: the lofted camber surface z(x, y) = (1 - t) cA zA(xi) + t cB zB(xi) at x = xle +
// xi c (AVL amake.f, SLOPEC: the section slopes chord-weighted), zA the NACA 4412 mean line
// (Abbott & von Doenhoff sec. 6.4), zB flat; dz/dx by a central difference in xi (h = 1e-6).
TEST(PanelSet, CamberSlopeIsThatOfTheLoftedCamberSurface) {
  const auto g = avl(kHead + "SURFACE\nW\n4 0.0 4 0.0\nSECTION\n0 0 0 1.0 0\nNACA\n4412\nSECTION\n0 2 0 0.5 0\n");
  const auto ps = geometry::build_panels(g);
  auto zA = [](double x) {  // NACA 4412 mean line, m = 0.04, p = 0.4
    const double m = 0.04, p = 0.4;
    return x < p ? m / (p * p) * (2 * p * x - x * x) : m / ((1 - p) * (1 - p)) * ((1 - 2 * p) + 2 * p * x - x * x);
  };
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto& st = ps.strips[ps.strip[i]];
    const double t = st.mid_le.y() / 2.0, c = 1.0 - 0.5 * t;
    const double xi = (ps.cpx[i] - st.mid_le.x()) / c, h = 1e-6;
    const double slope = (1 - t) * 1.0 * (zA(xi + h) - zA(xi - h)) / (2 * h) / c;
    EXPECT_NEAR(ps.ex[i], -slope / std::sqrt(1 + slope * slope), 1e-9) << i;  // e = (sin th, 0, cos th), th = -atan(slope)
  }
}

// Source: AVL amake.f: CLAF chord-weighted (CLAFC), the CDCL numbers interpolated plainly
// (CLCD), each at the strip's control-point station (midspan here); hand formulas.
TEST(PanelSet, ClafAndProfilePolarAreInterpolatedToStripsAsAvlDoes) {
  const auto g = avl(kHead + "SURFACE\nW\n2 0.0\nSECTION\n0 0 0 1.0 0 4 0\nCLAF\n0.8\n"
                             "CDCL\n-0.5 0.012 0.4 0.008 1.2 0.020\nSECTION\n0 2 0 0.5 0 4 0\nCLAF\n1.2\n"
                             "SECTION\n0 3 0 0.5 0\n");
  const auto ps = geometry::build_panels(g);
  ASSERT_EQ(ps.strips.size(), 8u);
  const std::array<double, 6> root{-0.5, 0.012, 0.4, 0.008, 1.2, 0.020};
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& st = ps.strips[k];
    const double t = (k + 0.5) / 4.0, c = 1.0 - 0.5 * t;
    EXPECT_NEAR(st.claf, ((1 - t) * 1.0 * 0.8 + t * 0.5 * 1.2) / c, 1e-15);
    for (int q = 0; q < 6; ++q) EXPECT_NEAR(st.polar.v[q], (1 - t) * root[q], 1e-16);  // tip section: no polar
    EXPECT_FALSE(st.polar.empty());
  }
  for (std::size_t k = 4; k < 8; ++k) {
    const double t = (k - 4 + 0.5) / 4.0;  // equal chords: the plain interpolation
    EXPECT_NEAR(ps.strips[k].claf, (1 - t) * 1.2 + t * 1.0, 1e-15);
    EXPECT_TRUE(ps.strips[k].polar.empty());
  }
}

// Same geometry two ways: DESIGN twist 1.0 set to 2 deg equals Ainc + 2 deg at that section;
// weight -0.5 at 4 deg equals Ainc - 2 deg; no value leaves the geometry as written.
TEST(PanelSet, DesignValueEqualsTheSameIncidenceWrittenIntoTheSection) {
  const std::string a = kHead + "SURFACE\nW\n3 1.0 6 0.0\nYDUPLICATE\n0\nSECTION\n0 0 0 1.0 1.5\nSECTION\n"
                                "0.3 4 0.2 0.6 -1.0\n";
  const auto base = geometry::build_panels(avl(a));
  const auto with_design = avl(a + "DESIGN\ntwist 1.0\n");
  geometry::PanelingOptions opt;
  expect_same_panels(geometry::build_panels(with_design, opt), base, 0.0);
  opt.design_deg["twist"] = 2.0;
  const auto plus2 = geometry::build_panels(avl(kHead + "SURFACE\nW\n3 1.0 6 0.0\nYDUPLICATE\n0\nSECTION\n"
                                                        "0 0 0 1.0 1.5\nSECTION\n0.3 4 0.2 0.6 1.0\n"));
  expect_same_panels(geometry::build_panels(with_design, opt), plus2, 0.0);
  geometry::PanelingOptions half;
  half.design_deg["twist"] = 4.0;
  const auto minus2 = geometry::build_panels(avl(kHead + "SURFACE\nW\n3 1.0 6 0.0\nYDUPLICATE\n0\nSECTION\n"
                                                         "0 0 0 1.0 1.5\nSECTION\n0.3 4 0.2 0.6 -3.0\n"));
  expect_same_panels(geometry::build_panels(avl(a + "DESIGN\ntwist -0.5\n"), half), minus2, 1e-15);
  geometry::PanelingOptions unknown;
  unknown.design_deg["camber"] = 1.0;
  EXPECT_THROW(geometry::build_panels(with_design, unknown), InputError);
}

TEST(PanelSet, SurfaceFlagsAndZeroChordSurviveYduplicateAndScale) {
  // A pointed tip and the NOWAKE / NOALBE flags, with YDUPLICATE and SCALE, against the same
  // geometry written out by hand (both halves, scaled coordinates).
  const auto a = geometry::build_panels(avl(kHead + "SURFACE\nW\n3 1.0 4 0.0\nNOWAKE\nNOALBE\nYDUPLICATE\n0\n"
                                                    "SCALE\n2 1 1\nSECTION\n0 0 0 1.0 0\nSECTION\n0.5 2 0 0 0\n"));
  const auto b = geometry::build_panels(avl(kHead + "SURFACE\nW\n3 1.0 4 0.0\nNOWAKE\nNOALBE\nSECTION\n0 0 0 2.0 0\n"
                                                    "SECTION\n1.0 2 0 0 0\nSURFACE\nW (YDUP)\n3 1.0 4 0.0\nNOWAKE\n"
                                                    "NOALBE\nSECTION\n1.0 -2 0 0 0\nSECTION\n0 0 0 2.0 0\n"));
  // Same panels, up to the order and sense of the hand-written mirror half's strips.
  ASSERT_EQ(a.size(), b.size());
  double area_a = 0, area_b = 0;
  for (std::size_t i = 0; i < a.size(); ++i) area_a += a.area[i], area_b += b.area[i];
  EXPECT_NEAR(area_a, area_b, 1e-14);
  EXPECT_NEAR(area_a, 2 * 0.5 * 2.0 * 2.0, 1e-14);
  for (const auto& s : a.surfaces) EXPECT_TRUE(s.nowake && s.noalbe) << s.name;
  for (const auto& s : b.surfaces) EXPECT_TRUE(s.nowake && s.noalbe) << s.name;
  EXPECT_TRUE(a.symmetric());
  EXPECT_TRUE(b.symmetric());
}

// The symmetric split needs the halves' AIC rows to match: a CLAF on one half only (two
// surfaces written by hand) must not be paired.
TEST(PanelSet, HalvesWithDifferentClafAreNotPaired) {
  const std::string right = "SURFACE\nR\n2 0.0 2 0.0\nSECTION\n0 0 0 1 0\nSECTION\n0 2 0 1 0\n";
  const std::string left = "SURFACE\nL\n2 0.0 2 0.0\nSECTION\n0 -2 0 1 0\nSECTION\n0 0 0 1 0\n";
  EXPECT_TRUE(geometry::build_panels(avl(kHead + right + left)).symmetric());
  EXPECT_FALSE(geometry::build_panels(avl(kHead + right + "CLAF\n0.9\n" + left)).symmetric());
}

// =====================================================================================
// Lofting, measured on the aerodynamics: a twisted, tapered two-section wing against the
// same wing written with a section at every strip edge placed at AVL's values there
// (interpolated chord, lofted chord-line incidence). Under AVL's rules these two are the
// same geometry up to the lofting of each short interval: the strip's chord-line vector is
// the mean of its edge sections' c (cos a, sin a), which equals the two-section lofted
// vector only to second order in the strip width (the edge vectors carry the interpolated
// chord, not the lofted chord-line length). So the CL0, Cm0 difference must be small and fall
// as the square of the strip width, while linear Ainc interpolation (the old flexstab rule)
// differs by what strip theory says the incidence difference is worth.
namespace {

struct Loft {
  double cA = 1.0, aA = 3.0, cB = 0.4, aB = -2.0, span = 4.0, sweep = 0.5;
  double chord(double t) const { return cA + t * (cB - cA); }
  double lofted(double t) const {  // degrees
    const double y = (1 - t) * cA * std::sin(aA * kDeg) + t * cB * std::sin(aB * kDeg);
    const double x = (1 - t) * cA * std::cos(aA * kDeg) + t * cB * std::cos(aB * kDeg);
    return std::atan2(y, x) / kDeg;
  }
  double linear(double t) const { return aA + t * (aB - aA); }
};

config::AvlGeometry loft_wing(const Loft& w, int nstrips, int mode) {  // 0 two sections, 1 lofted, 2 linear
  auto g = support::header(w.span * (w.cA + w.cB), 0.5 * (w.cA + w.cB), 2 * w.span, 0.25);
  config::AvlSurface s;
  s.name = "loft";
  s.nchord = 6;
  s.yduplicate = true;
  if (mode == 0) {
    s.sections = {support::section(0, 0, 0, w.cA, nstrips, 0.0, w.aA),
                  support::section(w.sweep, w.span, 0, w.cB, 0, 0.0, w.aB)};
  } else {
    for (int k = 0; k <= nstrips; ++k) {
      const double t = double(k) / nstrips;
      s.sections.push_back(support::section(t * w.sweep, t * w.span, 0, w.chord(t), 1, 0.0,
                                            mode == 1 ? w.lofted(t) : w.linear(t)));
    }
  }
  g.surfaces.push_back(s);
  return g;
}

std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4e", x);
  return buf;
}

std::array<double, 2> cl0_cm0(const config::AvlGeometry& g) {
  const auto r = support::solve(g, 0.0, 0.0).result.coefficients;
  return {r.CL, r.Cm};
}

}  // namespace

TEST(PanelSetLofting, TwoSectionsEqualSectionsAtTheLoftedValuesToSecondOrderAndDifferFromLinearAinc) {
  const Loft w;
  std::array<double, 2> gap{};
  for (int level = 0; level < 2; ++level) {
    const int n = 12 << level;
    const auto two = cl0_cm0(loft_wing(w, n, 0));
    const auto many = cl0_cm0(loft_wing(w, n, 1));
    gap[level] = std::max(std::abs(two[0] - many[0]), std::abs(two[1] - many[1]));
    RecordProperty("gap_" + std::to_string(n), sci(gap[level]));
    RecordProperty("CL0_Cm0_" + std::to_string(n), sci(two[0]) + " " + sci(two[1]));
    EXPECT_LT(gap[level], 2e-5 / (1 << (2 * level))) << n << " strips";
  }
  EXPECT_GT(gap[0] / gap[1], 3.0);  // second order in the strip width
  // Linear Ainc: the strips' incidence differs by d(t) = lofted(t) - linear(t) (up to 1.1 deg
  // here); strip theory puts the CL0 difference at CL_alpha (2/S) sum c w d, CL_alpha the
  // wing's own (the flat wing's, measured); the spanwise shape of d moves the induced
  // angles a little, so 10%.
  const int n = 24;
  const double lin = cl0_cm0(loft_wing(w, n, 2))[0], lof = cl0_cm0(loft_wing(w, n, 0))[0];
  Loft flat = w;
  flat.aA = flat.aB = 0.0;
  const double cla = support::solve(loft_wing(flat, n, 0), 0.0).result.derivatives.get("CL", "alpha");
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    const double t = (k + 0.5) / n;
    sum += w.chord(t) * (w.span / n) * (w.lofted(t) - w.linear(t)) * kDeg;
  }
  const double expected = cla * 2.0 * sum / (w.span * (w.cA + w.cB));
  RecordProperty("dCL0_linear", sci(lof - lin));
  RecordProperty("dCL0_strip_theory", sci(expected));
  EXPECT_GT(expected, 0.02);
  EXPECT_NEAR((lof - lin) / expected, 1.0, 0.10);
}

TEST(PanelSet, EstimatedCountIsTheBuiltCountWithoutStripMatching) {
  // Arrange: the transport (wing, tail and fin; YDUPLICATE; surface-wide and per-section
  // Nspan) at three refinements, strip matching off (matching only adds strips).
  const auto g = config::read_avl(std::string(FLEXSTAB_SOURCE_DIR) + "/examples/transport/transport.avl");
  for (double refine : {1.0, 1.5, 2.0}) {
    geometry::PanelingOptions off;
    off.refine = refine;
    off.strip_matching = false;
    geometry::PanelingOptions on = off;
    on.strip_matching = true;
    // Act
    const double estimate = geometry::estimated_panel_count(g, refine);
    const auto plain = geometry::build_panels(g, off).size();
    const auto matched = geometry::build_panels(g, on).size();
    // Assert: exact, and a lower bound with matching (within 10%).
    EXPECT_EQ(estimate, static_cast<double>(plain)) << refine;
    EXPECT_LE(estimate, static_cast<double>(matched)) << refine;
    EXPECT_GT(estimate, 0.9 * static_cast<double>(matched)) << refine;
  }
}

TEST(PanelSet, APanelingThatCannotFitIsRefusedBeforeItIsBuilt) {
  // refine 10^5 on the transport: 6.5e12 panels, about 2 PiB, beyond any machine (issue 11:
  // refine 1000 was std::bad_alloc after a minute). Refused at once, naming the count, the
  // size and what to change.
  const auto g = config::read_avl(std::string(FLEXSTAB_SOURCE_DIR) + "/examples/transport/transport.avl");
  geometry::PanelingOptions opt;
  opt.refine = 1e5;
  try {
    geometry::build_panels(g, opt);
    FAIL() << "no refusal";
  } catch (const AnalysisError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("6.48e+12 panels at refine 100000"), std::string::npos) << m;
    EXPECT_NE(m.find(" needs "), std::string::npos) << m;
    EXPECT_NE(m.find("is available"), std::string::npos) << m;
    EXPECT_NE(m.find("lower paneling.refine"), std::string::npos) << m;
  }
}
