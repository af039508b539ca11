// Tests of the AVL geometry reader (src/flexstab/config/avl_reader.hpp) and of the
// camber lines it builds (camber.hpp).  Data files: tests/data/avl/.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "flexstab/config/avl_reader.hpp"
#include "flexstab/config/camber.hpp"
#include "flexstab/core/error.hpp"

namespace {

using flexstab::InputError;
using flexstab::config::AirfoilCoordinates;
using flexstab::config::AvlGeometry;
using flexstab::config::AvlReadOptions;
using flexstab::config::CamberLine;
using flexstab::config::naca4_camber;
using flexstab::config::parse_avl;
using flexstab::config::read_avl;

std::string data_path(const std::string& rel) {
  return std::string(FLEXSTAB_SOURCE_DIR) + "/tests/data/avl/" + rel;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

AvlGeometry parse_text(const std::string& text, const std::string& name = "inline.avl",
                       const AvlReadOptions& opt = {}) {
  std::istringstream in(text);
  return parse_avl(in, name, opt);
}

// Five header lines, so the first keyword of a body appended to it is on line 6.
const std::string kHeader =
    "Test\n"
    "0.0\n"
    "0 0 0.0\n"
    "1.0 1.0 1.0\n"
    "0.0 0.0 0.0\n";

// A minimal valid surface (lines +0 .. +6 relative to where it starts).
const std::string kWing =
    "SURFACE\n"
    "Wing\n"
    "4 1.0 8 1.0\n"
    "SECTION\n"
    "0 0 0 1 0\n"
    "SECTION\n"
    "0 5 0 1 0\n";

// NACA 4-digit mean line, Abbott & von Doenhoff sec. 6.4 (m = max camber, p = its position).
double naca_z(double m, double p, double x) {
  return x < p ? m / (p * p) * (2 * p * x - x * x)
               : m / ((1 - p) * (1 - p)) * ((1 - 2 * p) + 2 * p * x - x * x);
}
double naca_dzdx(double m, double p, double x) {
  return x < p ? 2 * m / (p * p) * (p - x) : 2 * m / ((1 - p) * (1 - p)) * (p - x);
}
// NACA 4-digit thickness (half thickness, chord fractions) for t = thickness ratio.
double naca_yt(double t, double x) {
  return t / 0.2 *
         (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
          0.1015 * x * x * x * x);
}

std::vector<double> cosine_stations(int n) {
  std::vector<double> x(n);
  for (int k = 0; k < n; ++k) x[k] = 0.5 * (1 - std::cos(M_PI * k / (n - 1)));
  return x;
}

/// AIRFOIL coordinate lines for NACA mptt with the thickness added normal to the chord
/// (so the mean of the surfaces at each x is the mean line exactly).
std::string airfoil_lines(double m, double p, double t, bool selig, int n = 31) {
  const auto xs = cosine_stations(n);
  std::ostringstream s;
  s.precision(9);
  auto pt = [&](double x, double sign) {
    s << x << " " << naca_z(m, p, x) + sign * naca_yt(t, x) << "\n";
  };
  if (selig) {
    for (int k = n - 1; k >= 0; --k) pt(xs[k], +1);
    for (int k = 1; k < n; ++k) pt(xs[k], -1);
  } else {
    for (int k = 0; k < n; ++k) pt(xs[k], +1);
    for (int k = 0; k < n; ++k) pt(xs[k], -1);
  }
  return s.str();
}

/// Runs `f`, which must throw InputError, and checks the error names the file, the line
/// and the field (both in the message and in the accessors).
void expect_input_error(const std::function<void()>& f, const std::string& file, int line,
                        const std::string& field, const std::string& also = "") {
  try {
    f();
    ADD_FAILURE() << "expected an InputError at " << file << ":" << line << " (" << field << ")";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.file(), file) << msg;
    EXPECT_EQ(e.line(), line) << msg;
    EXPECT_NE(e.field().find(field), std::string::npos) << "field '" << e.field() << "' in: " << msg;
    const std::string where = line > 0 ? file + ":" + std::to_string(line) + ":" : file + ":";
    EXPECT_NE(msg.find(where), std::string::npos) << msg;
    EXPECT_NE(msg.find(field), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected"), std::string::npos) << msg;
    if (!also.empty()) {
      EXPECT_NE(msg.find(also), std::string::npos) << msg;
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected an InputError, got another exception: " << e.what();
  }
}

bool has_warning(const AvlGeometry& g, const std::string& where, const std::string& what) {
  for (const auto& w : g.warnings)
    if (w.find(where) != std::string::npos && w.find(what) != std::string::npos) return true;
  return false;
}

// =====================================================================================
// A full file, field by field.

TEST(AvlReaderFullFile, HeaderIsReadBackFieldByField) {
  const auto g = read_avl(data_path("full.avl"));
  EXPECT_EQ(g.file, data_path("full.avl"));
  EXPECT_EQ(g.title, "Full Keyword Test Aircraft");
  EXPECT_DOUBLE_EQ(g.mach, 0.3);
  EXPECT_EQ(g.iysym, 0);
  EXPECT_EQ(g.izsym, 1);
  EXPECT_DOUBLE_EQ(g.zsym, -1.5);
  EXPECT_DOUBLE_EQ(g.sref, 12.0);
  EXPECT_DOUBLE_EQ(g.cref, 1.2);
  EXPECT_DOUBLE_EQ(g.bref, 10.0);
  EXPECT_DOUBLE_EQ(g.xyzref[0], 0.3);
  EXPECT_DOUBLE_EQ(g.xyzref[1], 0.0);
  EXPECT_DOUBLE_EQ(g.xyzref[2], 0.1);
  EXPECT_DOUBLE_EQ(g.cdp, 0.015);
  ASSERT_EQ(g.surfaces.size(), 3u);
}

TEST(AvlReaderFullFile, WingSurfaceKeywordsAndTransformedSectionsAreReadBack) {
  const auto g = read_avl(data_path("full.avl"));
  ASSERT_GE(g.surfaces.size(), 1u);
  const auto& w = g.surfaces[0];
  EXPECT_EQ(w.name, "Wing");
  EXPECT_EQ(w.line, 16);
  EXPECT_EQ(w.nchord, 8);
  EXPECT_DOUBLE_EQ(w.cspace, 1.0);
  EXPECT_EQ(w.nspan, 20);
  EXPECT_DOUBLE_EQ(w.sspace, -2.0);
  EXPECT_EQ(w.component, 1);
  EXPECT_TRUE(w.yduplicate);
  EXPECT_DOUBLE_EQ(w.ydup, 0.0);
  EXPECT_FALSE(w.nowake);
  EXPECT_FALSE(w.noalbe);
  EXPECT_FALSE(w.noload);
  ASSERT_EQ(w.sections.size(), 2u);

  // SCALE 2 1 0.5, TRANSLATE 1 0 0.2, ANGLE 2 applied.
  const auto& s0 = w.sections[0];
  EXPECT_EQ(s0.line, 31);
  EXPECT_DOUBLE_EQ(s0.xle[0], 1.0);
  EXPECT_DOUBLE_EQ(s0.xle[1], 0.0);
  EXPECT_DOUBLE_EQ(s0.xle[2], 0.2);
  EXPECT_DOUBLE_EQ(s0.chord, 2.0);
  EXPECT_DOUBLE_EQ(s0.ainc_deg, 3.5);
  EXPECT_EQ(s0.nspan, 10);
  EXPECT_DOUBLE_EQ(s0.sspace, 1.0);
  EXPECT_EQ(s0.camber.kind, CamberLine::Kind::naca4);
  EXPECT_EQ(s0.camber.naca, 2412);
  ASSERT_EQ(s0.controls.size(), 1u);
  EXPECT_EQ(s0.controls[0].name, "flap");
  EXPECT_DOUBLE_EQ(s0.controls[0].gain, 1.0);
  EXPECT_DOUBLE_EQ(s0.controls[0].xhinge, 0.75);
  EXPECT_DOUBLE_EQ(s0.controls[0].hinge_vector[0], 0.0);
  EXPECT_DOUBLE_EQ(s0.controls[0].hinge_vector[1], 1.0);
  EXPECT_DOUBLE_EQ(s0.controls[0].hinge_vector[2], 0.0);
  EXPECT_DOUBLE_EQ(s0.controls[0].sgn_dup, 1.0);
  EXPECT_EQ(s0.controls[0].line, 36);

  const auto& s1 = w.sections[1];
  EXPECT_EQ(s1.line, 44);
  EXPECT_DOUBLE_EQ(s1.xle[0], 1.4);
  EXPECT_DOUBLE_EQ(s1.xle[1], 5.0);
  EXPECT_DOUBLE_EQ(s1.xle[2], 0.4);
  EXPECT_DOUBLE_EQ(s1.chord, 1.2);
  EXPECT_DOUBLE_EQ(s1.ainc_deg, 1.0);
  EXPECT_EQ(s1.nspan, 0);
  EXPECT_EQ(s1.camber.kind, CamberLine::Kind::tabulated);
  EXPECT_NE(s1.camber.source.find("naca2412_selig.dat"), std::string::npos);
  ASSERT_EQ(s1.controls.size(), 2u);
  EXPECT_EQ(s1.controls[0].name, "aileron");
  EXPECT_DOUBLE_EQ(s1.controls[0].gain, -1.0);
  EXPECT_DOUBLE_EQ(s1.controls[0].xhinge, 0.8);
  EXPECT_DOUBLE_EQ(s1.controls[0].sgn_dup, -1.0);
  EXPECT_EQ(s1.controls[0].line, 48);
  EXPECT_EQ(s1.controls[1].name, "flap");
  EXPECT_EQ(s1.controls[1].line, 50);
}

TEST(AvlReaderFullFile, ShortLowercaseKeywordsAndInlineAirfoilAreReadBack) {
  const auto g = read_avl(data_path("full.avl"));
  ASSERT_GE(g.surfaces.size(), 2u);
  const auto& t = g.surfaces[1];
  EXPECT_EQ(t.name, "Horizontal Tail");
  EXPECT_EQ(t.line, 56);
  EXPECT_EQ(t.nchord, 6);
  EXPECT_DOUBLE_EQ(t.cspace, 0.0);
  EXPECT_EQ(t.nspan, 0);
  EXPECT_EQ(t.component, 2);  // via INDEX
  EXPECT_FALSE(t.yduplicate);
  ASSERT_EQ(t.sections.size(), 2u);
  EXPECT_EQ(t.sections[0].line, 61);
  EXPECT_EQ(t.sections[0].nspan, 4);
  EXPECT_DOUBLE_EQ(t.sections[0].xle[0], 3.0);  // no SCALE/TRANSLATE: as given
  EXPECT_DOUBLE_EQ(t.sections[0].chord, 0.8);
  EXPECT_EQ(t.sections[0].camber.kind, CamberLine::Kind::tabulated);
  EXPECT_NEAR(t.sections[0].camber.slope(0.5), 0.0, 1e-12);  // symmetric NACA 0012 points
  EXPECT_EQ(t.sections[1].line, 75);
  EXPECT_EQ(t.sections[1].camber.kind, CamberLine::Kind::flat);
}

TEST(AvlReaderFullFile, SurfaceFlagsNowakeNoalbeNoloadAreReadBack) {
  const auto g = read_avl(data_path("full.avl"));
  ASSERT_EQ(g.surfaces.size(), 3u);
  const auto& p = g.surfaces[2];
  EXPECT_EQ(p.name, "Ground Plane");
  EXPECT_TRUE(p.nowake);
  EXPECT_TRUE(p.noalbe);
  EXPECT_TRUE(p.noload);
  EXPECT_EQ(p.component, 0);
  EXPECT_EQ(p.nspan, 2);
}

TEST(AvlReaderFullFile, ClafCdclAndDesignAreStoredOnTheirSections) {
  const auto g = read_avl(data_path("full.avl"));
  const auto& s0 = g.surfaces[0].sections[0];
  const auto& s1 = g.surfaces[0].sections[1];
  EXPECT_DOUBLE_EQ(s0.claf, 1.09);
  EXPECT_DOUBLE_EQ(s1.claf, 1.0);  // AVL's default
  const std::array<double, 6> polar{-0.5, 0.012, 0.4, 0.008, 1.2, 0.020};
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(s0.cdcl.v[k], polar[k]);
  EXPECT_TRUE(s1.cdcl.empty());
  EXPECT_TRUE(s0.designs.empty());
  ASSERT_EQ(s1.designs.size(), 1u);
  EXPECT_EQ(s1.designs[0].name, "twist1");
  EXPECT_DOUBLE_EQ(s1.designs[0].weight, -0.5);
  EXPECT_EQ(s1.designs[0].line, 52);
}

// CLAF, CDCL, DESIGN, NOWAKE, NOALBE and COMPONENT/INDEX are honoured (COMPONENT by the
// geometry builder's junction checks): the full file, which uses them all, has no warning.
TEST(AvlReaderFullFile, HonouredKeywordsGiveNoWarning) {
  const auto g = read_avl(data_path("full.avl"));
  EXPECT_TRUE(g.warnings.empty()) << (g.warnings.empty() ? "" : g.warnings[0]);
  EXPECT_EQ(g.surfaces[0].component, 1);
}

TEST(AvlReaderFullFile, CrlfLineEndingsReadTheSame) {
  std::string text = slurp(data_path("full.avl"));
  std::string crlf;
  for (char c : text) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  const auto a = read_avl(data_path("full.avl"));
  const auto b = parse_text(crlf, data_path("full.avl"));
  ASSERT_EQ(b.surfaces.size(), a.surfaces.size());
  EXPECT_EQ(b.title, a.title);
  EXPECT_EQ(b.surfaces[1].name, a.surfaces[1].name);
  EXPECT_DOUBLE_EQ(b.surfaces[0].sections[1].chord, a.surfaces[0].sections[1].chord);
}

// =====================================================================================
// Header details.

TEST(AvlReaderHeader, AbsentCdpLineGivesZeroAndTheLineIsAKeyword) {
  const auto g = parse_text(kHeader + kWing);
  EXPECT_DOUBLE_EQ(g.cdp, 0.0);
  ASSERT_EQ(g.surfaces.size(), 1u);
  EXPECT_EQ(g.surfaces[0].line, 6);
}

TEST(AvlReaderHeader, FortranExponentsPlusSignsAndCommasAreNumbers) {
  const auto g = parse_text("T\n+0.5D0\n1, 0, 0.0\n2.0d1 1.0 1.0E1\n0 0 0\n" + kWing);
  EXPECT_DOUBLE_EQ(g.mach, 0.5);
  EXPECT_EQ(g.iysym, 1);
  EXPECT_DOUBLE_EQ(g.sref, 20.0);
  EXPECT_DOUBLE_EQ(g.bref, 10.0);
}

TEST(AvlReaderHeader, ExtraValuesOnADataLineAreIgnoredWithAWarning) {
  const auto g = parse_text("T\n0.2 0.3\n2 0 0\n1 1 1\n0 0 0\n" + kWing);
  EXPECT_DOUBLE_EQ(g.mach, 0.2);
  EXPECT_EQ(g.iysym, 1);  // AVL takes the sign of iYsym
  EXPECT_TRUE(has_warning(g, "inline.avl:2:", "extra values"));
  EXPECT_TRUE(has_warning(g, "inline.avl:3:", "iYsym"));
}

// =====================================================================================
// SCALE, TRANSLATE, ANGLE.

TEST(AvlReaderTransforms, ScaleThenTranslateAppliedToLeadingEdgesChordScaledByX) {
  const auto g = parse_text(kHeader +
                            "SURFACE\nFin\n4 1.0 6 1.0\n"
                            "SECTION\n1.0 0.0 0.0 2.0 1.0\n"
                            "SECTION\n3.0 0.5 4.0 1.0 -1.0\n"
                            // After the sections: AVL applies them to the whole surface.
                            "SCALE\n1.5 2.0 0.5\n"
                            "TRANSLATE\n10.0 -1.0 3.0\n");
  ASSERT_EQ(g.surfaces.size(), 1u);
  const auto& s = g.surfaces[0].sections;
  EXPECT_DOUBLE_EQ(s[0].xle[0], 1.0 * 1.5 + 10.0);
  EXPECT_DOUBLE_EQ(s[0].xle[1], 0.0 * 2.0 - 1.0);
  EXPECT_DOUBLE_EQ(s[0].xle[2], 0.0 * 0.5 + 3.0);
  EXPECT_DOUBLE_EQ(s[0].chord, 3.0);
  EXPECT_DOUBLE_EQ(s[1].xle[0], 3.0 * 1.5 + 10.0);
  EXPECT_DOUBLE_EQ(s[1].xle[1], 0.5 * 2.0 - 1.0);
  EXPECT_DOUBLE_EQ(s[1].xle[2], 4.0 * 0.5 + 3.0);
  EXPECT_DOUBLE_EQ(s[1].chord, 1.5);
  EXPECT_DOUBLE_EQ(s[0].ainc_deg, 1.0);  // no ANGLE: unchanged
}

TEST(AvlReaderTransforms, AngleIsAddedToEverySectionIncidence) {
  const auto g = parse_text(kHeader +
                            "SURFACE\nWing\n4 1.0 6 1.0\nANGLE\n-2.5\n"
                            "SECTION\n0 0 0 1 1.0\nSECTION\n0 2 0 1 0.0\nSECTION\n0 4 0 1 -3.0\n");
  const auto& s = g.surfaces.at(0).sections;
  ASSERT_EQ(s.size(), 3u);
  EXPECT_DOUBLE_EQ(s[0].ainc_deg, -1.5);
  EXPECT_DOUBLE_EQ(s[1].ainc_deg, -2.5);
  EXPECT_DOUBLE_EQ(s[2].ainc_deg, -5.5);
}

TEST(AvlReaderTransforms, TransformsAreResetForEachSurfaceAndRepeatsWarnLastWins) {
  const auto g = parse_text(kHeader +
                            "SURFACE\nA\n4 1.0 6 1.0\nTRANSLATE\n1 1 1\nTRANSLATE\n5 0 0\n"
                            "SECTION\n0 0 0 1 0\nSECTION\n0 1 0 1 0\n" +
                            kWing);
  ASSERT_EQ(g.surfaces.size(), 2u);
  EXPECT_DOUBLE_EQ(g.surfaces[0].sections[0].xle[0], 5.0);
  EXPECT_DOUBLE_EQ(g.surfaces[0].sections[0].xle[1], 0.0);
  EXPECT_DOUBLE_EQ(g.surfaces[1].sections[0].xle[0], 0.0);
  EXPECT_TRUE(has_warning(g, "inline.avl:11:", "TRANSLATE given again"));
}

TEST(AvlReaderTransforms, YduplicateWithYsymmetryWarns) {
  const auto g = parse_text("T\n0\n1 0 0\n1 1 1\n0 0 0\nSURFACE\nW\n4 1 4 1\nYDUPLICATE\n0.0\n"
                            "SECTION\n0 0 0 1 0\nSECTION\n0 1 0 1 0\n");
  EXPECT_TRUE(g.surfaces.at(0).yduplicate);
  EXPECT_TRUE(has_warning(g, "inline.avl:9:", "YDUPLICATE"));
}

// =====================================================================================
// NACA mean line against Abbott & von Doenhoff sec. 6.4.

TEST(Naca4Camber, Naca2412SlopeAndZMatchAnalyticMeanLine) {
  // m = 0.02, p = 0.4:  z = m/p^2 (2px - x^2) ahead of p, m/(1-p)^2 ((1-2p) + 2px - x^2) aft.
  const CamberLine c = naca4_camber(2412);
  struct Pt {
    double x, z, dzdx;
  };
  const Pt expected[] = {
      {0.0, 0.0, 0.1},
      {0.1, 0.125 * (0.08 - 0.01), 0.25 * 0.3},
      {0.2, 0.015, 0.05},
      {0.4, 0.02, 0.0},
      {0.6, 0.02 / 0.36 * 0.32, -0.04 / 0.36 * 0.2},
      {0.9, 0.02 / 0.36 * 0.11, -0.04 / 0.36 * 0.5},
      {1.0, 0.0, -0.04 / 0.36 * 0.6},
  };
  for (const Pt& p : expected) {
    EXPECT_NEAR(c.z(p.x), p.z, 1e-14) << "x/c = " << p.x;
    EXPECT_NEAR(c.slope(p.x), p.dzdx, 1e-14) << "x/c = " << p.x;
  }
}

TEST(Naca4Camber, SymmetricDesignationIsFlat) {
  const CamberLine c = naca4_camber(12);
  for (double x : {0.0, 0.3, 0.7, 1.0}) {
    EXPECT_EQ(c.z(x), 0.0);
    EXPECT_EQ(c.slope(x), 0.0);
  }
}

TEST(Naca4Camber, ChordRangeMapsSectionToPartOfTheSourceChord) {
  const CamberLine c = naca4_camber(4415, 0.8, 1.0);
  for (double x : {0.0, 0.5, 1.0}) {
    const double xs = 0.8 + 0.2 * x;
    EXPECT_NEAR(c.slope(x), naca_dzdx(0.04, 0.4, xs), 1e-14);
    EXPECT_NEAR(c.z(x), naca_z(0.04, 0.4, xs) / 0.2, 1e-14);
  }
}

TEST(Naca4Camber, InvalidDesignationsThrowInvalidArgument) {
  EXPECT_THROW(naca4_camber(2012), std::invalid_argument);  // camber at position 0
  EXPECT_THROW(naca4_camber(10000), std::invalid_argument);
  EXPECT_THROW(naca4_camber(2412, 0.5, 0.5), std::invalid_argument);
}

TEST(AvlReaderCamber, NacaKeywordGivesAnalyticMeanLineAndDataLineRange) {
  const auto g = parse_text(kHeader +
                            "SURFACE\nW\n4 1 4 1\n"
                            "SECTION\n0 0 0 1 0\nNACA\n2412\n"
                            "SECTION\n0 1 0 1 0\nNACA\n0012 0.5 1.0\n");
  const auto& s = g.surfaces.at(0).sections;
  EXPECT_EQ(s[0].camber.kind, CamberLine::Kind::naca4);
  EXPECT_EQ(s[0].camber.naca, 2412);
  EXPECT_EQ(s[0].camber.source, "NACA 2412");
  EXPECT_NEAR(s[0].camber.slope(0.2), 0.05, 1e-14);
  EXPECT_EQ(s[1].camber.naca, 12);
  EXPECT_DOUBLE_EQ(s[1].camber.x1, 0.5);
  EXPECT_DOUBLE_EQ(s[1].camber.x2, 1.0);
}

TEST(AvlReaderCamber, LastOfNacaAirfoilAfileWins) {
  const auto g = parse_text(kHeader + "SURFACE\nW\n4 1 4 1\nSECTION\n0 0 0 1 0\n"
                                      "AIRFOIL\n" +
                            airfoil_lines(0.0, 0.4, 0.12, true) +
                            "NACA\n4412\nSECTION\n0 1 0 1 0\n");
  EXPECT_EQ(g.surfaces.at(0).sections[0].camber.kind, CamberLine::Kind::naca4);
  EXPECT_EQ(g.surfaces.at(0).sections[0].camber.naca, 4412);
}

// =====================================================================================
// AIRFOIL inline coordinates.

TEST(AvlReaderCamber, InlineSymmetricAirfoilGivesZeroCamber) {
  const auto g = parse_text(kHeader + "SURFACE\nW\n4 1 4 1\nSECTION\n0 0 0 1 0\nAIRFOIL\n" +
                            airfoil_lines(0.0, 0.4, 0.12, true) + "SECTION\n0 1 0 1 0\n");
  const CamberLine& c = g.surfaces.at(0).sections[0].camber;
  ASSERT_EQ(c.kind, CamberLine::Kind::tabulated);
  EXPECT_EQ(c.source, "AIRFOIL (inline)");
  for (double x = 0.0; x <= 1.0; x += 0.05) {
    EXPECT_NEAR(c.z(x), 0.0, 1e-12) << x;
    EXPECT_NEAR(c.slope(x), 0.0, 1e-10) << x;
  }
}

TEST(AvlReaderCamber, InlineCamberedAirfoilSeligOrderGivesTheMeanLine) {
  const auto g = parse_text(kHeader + "SURFACE\nW\n4 1 4 1\nSECTION\n0 0 0 1 0\nAIRFOIL\n" +
                            airfoil_lines(0.02, 0.4, 0.12, true) + "SECTION\n0 1 0 1 0\n");
  const CamberLine& c = g.surfaces.at(0).sections[0].camber;
  ASSERT_EQ(c.kind, CamberLine::Kind::tabulated);
  for (double x : {0.02, 0.1, 0.25, 0.4, 0.55, 0.75, 0.95}) {
    EXPECT_NEAR(c.z(x), naca_z(0.02, 0.4, x), 1e-5) << x;
    EXPECT_NEAR(c.slope(x), naca_dzdx(0.02, 0.4, x), 1e-3) << x;
  }
}

TEST(AvlReaderCamber, InlineCamberedAirfoilLednicerOrderGivesTheMeanLine) {
  const auto g = parse_text(kHeader + "SURFACE\nW\n4 1 4 1\nSECTION\n0 0 0 1 0\nAIRFOIL\n" +
                            airfoil_lines(0.02, 0.4, 0.12, false) + "SECTION\n0 1 0 1 0\n");
  const CamberLine& c = g.surfaces.at(0).sections[0].camber;
  ASSERT_EQ(c.kind, CamberLine::Kind::tabulated);
  for (double x : {0.02, 0.1, 0.25, 0.4, 0.55, 0.75, 0.95}) {
    EXPECT_NEAR(c.z(x), naca_z(0.02, 0.4, x), 1e-5) << x;
    EXPECT_NEAR(c.slope(x), naca_dzdx(0.02, 0.4, x), 1e-3) << x;
  }
}

TEST(AvlReaderCamber, AirfoilCoordinatesAreNormalisedToUnitChord) {
  // The same NACA 2412 points scaled by 3 and shifted: the mean line in chord fractions is unchanged.
  const auto xs = cosine_stations(31);
  AirfoilCoordinates c;
  for (int k = 30; k >= 0; --k)
    c.xy.push_back({2.0 + 3.0 * xs[k], 1.0 + 3.0 * (naca_z(0.02, 0.4, xs[k]) + naca_yt(0.12, xs[k]))});
  for (int k = 1; k <= 30; ++k)
    c.xy.push_back({2.0 + 3.0 * xs[k], 1.0 + 3.0 * (naca_z(0.02, 0.4, xs[k]) - naca_yt(0.12, xs[k]))});
  const CamberLine m = flexstab::config::mean_line_from_coordinates(c);
  EXPECT_NEAR(m.z(0.4), 0.02, 1e-5);
  EXPECT_NEAR(m.slope(0.2), 0.05, 1e-3);
}

TEST(AvlReaderCamber, AirfoilChordRangeOnKeywordLine) {
  const auto g = parse_text(kHeader + "SURFACE\nW\n4 1 4 1\nSECTION\n0 0 0 1 0\nAIRFOIL 0.8 1.0\n" +
                            airfoil_lines(0.02, 0.4, 0.12, true) + "SECTION\n0 1 0 1 0\n");
  const CamberLine& c = g.surfaces.at(0).sections[0].camber;
  EXPECT_DOUBLE_EQ(c.x1, 0.8);
  EXPECT_NEAR(c.slope(0.5), naca_dzdx(0.02, 0.4, 0.9), 1e-3);
}

// =====================================================================================
// AFILE.

TEST(AvlReaderAfile, SeligFilePathIsRelativeToTheAvlFilesFolder) {
  const auto g = read_avl(data_path("full.avl"));
  const CamberLine& c = g.surfaces.at(0).sections.at(1).camber;
  ASSERT_EQ(c.kind, CamberLine::Kind::tabulated);
  for (double x : {0.05, 0.2, 0.4, 0.6, 0.9}) {
    EXPECT_NEAR(c.z(x), naca_z(0.02, 0.4, x), 1e-5) << x;
    EXPECT_NEAR(c.slope(x), naca_dzdx(0.02, 0.4, x), 1e-3) << x;
  }
}

TEST(AvlReaderAfile, LednicerFileWithCountsQuotedNameAndChordRange) {
  const auto g = read_avl(data_path("afile_lednicer.avl"));
  ASSERT_EQ(g.surfaces.size(), 1u);
  const CamberLine& a = g.surfaces[0].sections[0].camber;
  const CamberLine& b = g.surfaces[0].sections[1].camber;
  ASSERT_EQ(a.kind, CamberLine::Kind::tabulated);
  EXPECT_NEAR(a.z(0.4), 0.02, 1e-5);
  EXPECT_NEAR(a.slope(0.6), naca_dzdx(0.02, 0.4, 0.6), 1e-3);
  EXPECT_DOUBLE_EQ(b.x1, 0.5);
  EXPECT_DOUBLE_EQ(b.x2, 1.0);
  EXPECT_NEAR(b.slope(0.5), naca_dzdx(0.02, 0.4, 0.75), 1e-3);
}

TEST(AvlReaderAfile, MissingFileIsInputErrorAtTheAfileLine) {
  const std::string text =
      kHeader + "SURFACE\nW\n4 1 4 1\nSECTION\n0 0 0 1 0\nAFILE\nno_such_foil.dat\nSECTION\n0 1 0 1 0\n";
  expect_input_error([&] { parse_text(text, "dir/missing.avl"); }, "dir/missing.avl", 12,
                     "AFILE", "no_such_foil.dat");
}

TEST(AvlReaderAfile, RelativePathIsNotResolvedAgainstTheWorkingDirectory) {
  // Same text as full.avl, read under a name in another folder: the AFILE is not found.
  const std::string text = slurp(data_path("full.avl"));
  expect_input_error([&] { parse_text(text, "/nonexistent/full.avl"); }, "/nonexistent/full.avl",
                     47, "AFILE", "/nonexistent/airfoils/naca2412_selig.dat");
}

TEST(AvlReaderAfile, BadLineInAirfoilFileNamesTheAirfoilFileAndLine) {
  std::istringstream in("My foil\n1.0 0.0\n0.5 oops\n");
  expect_input_error([&] { flexstab::config::read_airfoil_coordinates(in, "foil.dat"); },
                     "foil.dat", 3, "airfoil coordinates");
}

// =====================================================================================
// Error paths: each gives an InputError naming file, line and field.

struct ErrorCase {
  const char* name;
  std::string text;
  int line;
  const char* field;
  const char* also;
};

class AvlReaderError : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(AvlReaderError, GivesInputErrorNamingFileLineAndField) {
  const ErrorCase& c = GetParam();
  expect_input_error([&] { parse_text(c.text, "case.avl"); }, "case.avl", c.line, c.field, c.also);
}

const std::string kSurf = "SURFACE\nW\n4 1.0 8 1.0\n";  // lines 6-8 after kHeader

INSTANTIATE_TEST_SUITE_P(
    AllErrorPaths, AvlReaderError,
    ::testing::Values(
        ErrorCase{"EmptyFile", "# only a comment\n\n", 0, "title", "empty"},
        ErrorCase{"BadMachNumber", "T\nabc\n0 0 0\n1 1 1\n0 0 0\n", 2, "Mach", "'abc'"},
        ErrorCase{"MalformedNumber", "T\n0.3.1\n0 0 0\n1 1 1\n0 0 0\n", 2, "Mach", "0.3.1"},
        ErrorCase{"OverflowingNumber", "T\n1e999\n0 0 0\n1 1 1\n0 0 0\n", 2, "Mach", "1e999"},
        ErrorCase{"NegativeMach", "T\n-0.1\n0 0 0\n1 1 1\n0 0 0\n", 2, "Mach", ">= 0"},
        ErrorCase{"MissingZsym", "T\n0\n0 0\n1 1 1\n0 0 0\n", 3, "Zsym", "3 numbers"},
        ErrorCase{"NonIntegerIYsym", "T\n0\n0.5 0 0\n1 1 1\n0 0 0\n", 3, "iYsym", "integer"},
        ErrorCase{"ZeroSref", "T\n0\n0 0 0\n0 1 1\n0 0 0\n", 4, "Sref", "> 0"},
        ErrorCase{"NegativeCref", "T\n0\n0 0 0\n1 -1 1\n0 0 0\n", 4, "Cref", "> 0"},
        ErrorCase{"ZeroBref", "T\n0\n0 0 0\n1 1 0\n0 0 0\n", 4, "Bref", "> 0"},
        ErrorCase{"MissingRefPoint", "T\n0\n0 0 0\n1 1 1\n", 4, "Xref", "end of file"},
        ErrorCase{"UnknownKeyword", kHeader + "WINGLET\n1\n", 6, "keyword", "expected one of SURFACE"},
        ErrorCase{"NchordZero", kHeader + "SURFACE\nW\n0 1.0\n", 8, "Nchord", ">= 1"},
        ErrorCase{"NchordNotInteger", kHeader + "SURFACE\nW\n4.5 1.0\n", 8, "Nchord", "integer"},
        ErrorCase{"NspanWithoutSspace", kHeader + "SURFACE\nW\n4 1.0 8\n", 8, "Sspace", "together"},
        ErrorCase{"CspaceOutOfRange", kHeader + "SURFACE\nW\n4 5.0\n", 8, "Cspace", "-3..3"},
        ErrorCase{"SurfaceMissingNameAndData", kHeader + "SURFACE\n", 6, "SURFACE name", "end of file"},
        ErrorCase{"ChordZeroOnBothSectionsOfAnInterval",
                  kHeader + kSurf + "SECTION\n0 0 0 1 0\nSECTION\n0 1 0 0 0\nSECTION\n0 2 0 0 0\n", 13,
                  "SECTION Chord", "two zero chords"},
        ErrorCase{"ChordNegative", kHeader + kSurf + "SECTION\n0 0 0 1 0\nSECTION\n0 1 0 -1 0\n", 12,
                  "Chord", ">= 0"},
        ErrorCase{"ClafOutOfAvlRange", kHeader + kSurf + "SECTION\n0 0 0 1 0\nCLAF\n2.0\n", 12, "CLaf",
                  "0 < CLaf < 2"},
        ErrorCase{"CdclRepeatedCl", kHeader + kSurf + "SECTION\n0 0 0 1 0\nCDCL\n-0.5 0.01 0.4 0.008 0.4 0.02\n",
                  12, "CDCL", "three different CL values"},
        ErrorCase{"DesignWithoutName", kHeader + kSurf + "SECTION\n0 0 0 1 0\nDESIGN\n0.5\n", 12,
                  "DESIGN DName", "name"},
        ErrorCase{"DesignBadWeight", kHeader + kSurf + "SECTION\n0 0 0 1 0\nDESIGN\ntwist x\n", 12,
                  "Wdes", "'x'"},
        ErrorCase{"SectionMissingAinc", kHeader + kSurf + "SECTION\n0 0 0 1\n", 10, "Ainc",
                  "5 numbers"},
        ErrorCase{"SectionNspanWithoutSspace", kHeader + kSurf + "SECTION\n0 0 0 1 0 5\n", 10,
                  "Sspace", "together"},
        ErrorCase{"SectionBadNumber", kHeader + kSurf + "SECTION\n0 0 zero 1 0\n", 10, "Zle", "'zero'"},
        ErrorCase{"SectionAtEndOfFile", kHeader + kSurf + "SECTION\n", 9, "SECTION Xle", "end of file"},
        ErrorCase{"SurfaceWithOneSection", kHeader + kSurf + "SECTION\n0 0 0 1 0\n", 6, "SURFACE",
                  "at least 2 SECTIONs"},
        ErrorCase{"SurfaceWithOneSectionBeforeNextSurface",
                  kHeader + kSurf + "SECTION\n0 0 0 1 0\n" + kWing, 6, "SURFACE", "found 1"},
        ErrorCase{"PerSectionNspanMissing",
                  kHeader + "SURFACE\nW\n4 1.0\nSECTION\n0 0 0 1 0\nSECTION\n0 1 0 1 0\n", 9,
                  "Nspan", "none"},
        ErrorCase{"SectionBeforeSurface", kHeader + "SECTION\n0 0 0 1 0\n", 6, "SECTION",
                  "follow a SURFACE"},
        ErrorCase{"NacaBeforeSection", kHeader + kSurf + "NACA\n2412\n", 9, "NACA", "follow a SECTION"},
        ErrorCase{"NacaNotDigits", kHeader + kSurf + "SECTION\n0 0 0 1 0\nNACA\n24x2\n", 12,
                  "NACA designation", "'24x2'"},
        ErrorCase{"NacaCamberWithoutPosition", kHeader + kSurf + "SECTION\n0 0 0 1 0\nNACA\n2012\n", 12,
                  "NACA", "position"},
        ErrorCase{"NacaBadChordRange", kHeader + kSurf + "SECTION\n0 0 0 1 0\nNACA\n2412 0.9 0.1\n", 12,
                  "NACA", "X1 < X2"},
        ErrorCase{"AirfoilTooFewPoints",
                  kHeader + kSurf + "SECTION\n0 0 0 1 0\nAIRFOIL\n1 0\n0 0\n1 0\nSECTION\n0 1 0 1 0\n", 11,
                  "AIRFOIL coordinates", "at least 5"},
        ErrorCase{"AirfoilThreeNumbers",
                  kHeader + kSurf + "SECTION\n0 0 0 1 0\nAIRFOIL\n1 0\n0.5 0.1 7\n", 13,
                  "AIRFOIL x/c y/c", "two numbers"},
        ErrorCase{"AirfoilOneSurface",
                  kHeader + kSurf + "SECTION\n0 0 0 1 0\nAIRFOIL\n0 0\n0.1 0.02\n0.3 0.03\n0.6 0.02\n1 0\n"
                                    "SECTION\n0 1 0 1 0\n",
                  11, "AIRFOIL coordinates", "only once"},
        ErrorCase{"ControlMissingSgnDup",
                  kHeader + kSurf + "SECTION\n0 0 0 1 0\nCONTROL\nflap 1.0 0.75 0 1 0\n", 12, "SgnDup",
                  "6 numbers"},
        ErrorCase{"ControlBadGain", kHeader + kSurf + "SECTION\n0 0 0 1 0\nCONTROL\nflap one 0.75 0 1 0 1\n",
                  12, "gain", "'one'"},
        ErrorCase{"ControlHingeOutOfRange",
                  kHeader + kSurf + "SECTION\n0 0 0 1 0\nCONTROL\nflap 1 1.5 0 1 0 1\n", 12, "Xhinge",
                  "<= 1"},
        ErrorCase{"ControlWithoutName", kHeader + kSurf + "SECTION\n0 0 0 1 0\nCONTROL\n1 0.75 0 1 0 1\n",
                  12, "CONTROL name", "name"},
        ErrorCase{"ScaleMissingZ", kHeader + kSurf + "SCALE\n1 1\n", 10, "Zscale", "3 numbers"},
        ErrorCase{"ScaleZeroX", kHeader + kSurf + "SCALE\n0 1 1\n", 10, "Xscale", "> 0"},
        ErrorCase{"TranslateBadNumber", kHeader + kSurf + "TRANSLATE\n1 y 0\n", 10, "dY", "'y'"},
        ErrorCase{"AngleMissing", kHeader + kSurf + "ANGLE\n", 9, "ANGLE dAinc", "end of file"},
        ErrorCase{"ComponentNotInteger", kHeader + kSurf + "COMPONENT\n1.5\n", 10, "Lcomp", "integer"},
        ErrorCase{"YduplicateBadNumber", kHeader + kSurf + "YDUPLICATE\nmirror\n", 10, "Ydupl", "'mirror'"},
        ErrorCase{"ClafBadNumber", kHeader + kSurf + "SECTION\n0 0 0 1 0\nCLAF\nx\n", 12, "CLaf", "'x'"},
        ErrorCase{"CdclMissingValues", kHeader + kSurf + "SECTION\n0 0 0 1 0\nCDCL\n-0.5 0.01 0.4 0.008\n",
                  12, "CL3", "6 numbers"},
        ErrorCase{"BodyIsNotSupported", kHeader + "BODY\nFuselage\n12 1.0\n", 6, "BODY",
                  "slender bodies are not supported yet; --skip-bodies"},
        ErrorCase{"BfileIsNotSupported", kHeader + kSurf + "BFILE\nfus.dat\n", 9, "BFILE",
                  "slender bodies are not supported yet"}),
    [](const ::testing::TestParamInfo<ErrorCase>& info) { return std::string(info.param.name); });

TEST(AvlReaderFile, NonexistentFileIsInputErrorNamingTheFile) {
  expect_input_error([] { read_avl(data_path("does_not_exist.avl")); },
                     data_path("does_not_exist.avl"), 0, "file", "cannot open");
}

TEST(AvlReaderFile, BodyFileIsRejectedAtTheBodyLineByDefault) {
  expect_input_error([] { read_avl(data_path("body.avl")); }, data_path("body.avl"), 7, "BODY",
                     "slender bodies are not supported yet");
}

TEST(AvlReaderFile, SkipBodiesSkipsTheBodyBlockWithAWarning) {
  AvlReadOptions opt;
  opt.skip_bodies = true;
  const auto g = read_avl(data_path("body.avl"), opt);
  ASSERT_EQ(g.surfaces.size(), 1u);
  EXPECT_EQ(g.surfaces[0].name, "Wing");
  EXPECT_TRUE(g.surfaces[0].yduplicate);
  ASSERT_EQ(g.warnings.size(), 1u);  // the file's one "not honoured" warning
  EXPECT_TRUE(has_warning(g, data_path("body.avl") + ": read but not honoured", "'Fuselage' (line 7)"));
  EXPECT_TRUE(has_warning(g, "BODY skipped", "slender bodies are not supported yet"));
  EXPECT_FALSE(has_warning(g, "", "COMPONENT"));  // no COMPONENT in the file: not named
}

TEST(AvlReaderFile, SkippedBodyWithUnknownKeywordIsStillAnError) {
  AvlReadOptions opt;
  opt.skip_bodies = true;
  expect_input_error([&] { parse_text(kHeader + "BODY\nF\n12 1\nNACA\n0012\n", "b.avl", opt); },
                     "b.avl", 9, "keyword");
}

// =====================================================================================
// Robustness: no input makes the reader throw anything but InputError.

TEST(AvlReaderRobustness, EveryTruncationAndEveryGarbledLineGivesResultOrInputError) {
  const std::string path = data_path("full.avl");
  const std::string text = slurp(path);
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  int errors = 0;
  auto try_parse = [&](const std::string& t) {
    try {
      parse_text(t, path);
    } catch (const InputError&) {
      ++errors;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "non-InputError exception: " << e.what() << "\n--- input ---\n" << t;
    }
  };
  for (std::size_t n = 0; n <= lines.size(); ++n) {
    std::string t;
    for (std::size_t i = 0; i < n; ++i) t += lines[i] + "\n";
    try_parse(t);
  }
  for (std::size_t k = 0; k < lines.size(); ++k) {
    for (const char* garbage : {"", "x", "1", "1 2", "1e400 nan", ",,,", "\"", "SECTION", "NACA"}) {
      std::string t;
      for (std::size_t i = 0; i < lines.size(); ++i) t += (i == k ? garbage : lines[i]) + "\n";
      try_parse(t);
    }
  }
  for (std::size_t n = 0; n <= text.size(); n += 7) try_parse(text.substr(0, n));
  EXPECT_GT(errors, 0);
}

// =====================================================================================
// Keywords honoured since the "Every AVL file" issue: zero chords, CLAF, CDCL, DESIGN.

TEST(AvlReaderSections, ZeroChordIsAPointedTipAndScalesToZero) {
  const auto g = parse_text(kHeader + "SURFACE\nW\n4 1.0 8 1.0\nSCALE\n2 1 1\nSECTION\n0 0 0 1 0\n"
                                      "SECTION\n1 2 0 0 0\n");
  ASSERT_EQ(g.surfaces[0].sections.size(), 2u);
  EXPECT_DOUBLE_EQ(g.surfaces[0].sections[1].chord, 0.0);
  EXPECT_DOUBLE_EQ(g.surfaces[0].sections[0].chord, 2.0);
  EXPECT_TRUE(g.warnings.empty());
}

// AVL ainput.f (CDCL): the three points are sorted by CL; a CDCL before the first SECTION is
// the default of every section of the surface (CLCDSRF), a section's own CDCL wins.
TEST(AvlReaderSections, CdclIsSortedByClAndASurfaceCdclIsEachSectionsDefault) {
  const auto g = parse_text(kHeader + "SURFACE\nW\n4 1.0 8 1.0\nCDCL\n1.2 0.02 -0.5 0.012 0.4 0.008\n"
                                      "SECTION\n0 0 0 1 0\nSECTION\n0 1 0 1 0\nCDCL\n0.1 0.01 -0.2 0.03 0.9 0.04\n"
                                      "SECTION\n0 2 0 1 0\n");
  const auto& secs = g.surfaces[0].sections;
  ASSERT_EQ(secs.size(), 3u);
  const std::array<double, 6> surface{-0.5, 0.012, 0.4, 0.008, 1.2, 0.02};
  const std::array<double, 6> own{-0.2, 0.03, 0.1, 0.01, 0.9, 0.04};
  for (int k = 0; k < 6; ++k) {
    EXPECT_DOUBLE_EQ(secs[0].cdcl.v[k], surface[k]);
    EXPECT_DOUBLE_EQ(secs[1].cdcl.v[k], own[k]);
    EXPECT_DOUBLE_EQ(secs[2].cdcl.v[k], surface[k]);
  }
  // The next surface starts without a default.
  const auto h = parse_text(kHeader + "SURFACE\nW\n4 1.0 8 1.0\nCDCL\n-0.5 0.012 0.4 0.008 1.2 0.02\n"
                                      "SECTION\n0 0 0 1 0\nSECTION\n0 1 0 1 0\n" + kWing);
  EXPECT_FALSE(h.surfaces[0].sections[1].cdcl.empty());
  EXPECT_TRUE(h.surfaces[1].sections[0].cdcl.empty());
}

TEST(AvlReaderSections, CdclWithZeroMinimumDragIsNamedInTheWarning) {
  const auto g = parse_text(kHeader + kWing + "CDCL\n-0.5 0.012 0.4 0.0 1.2 0.02\n");
  ASSERT_EQ(g.warnings.size(), 1u);
  EXPECT_TRUE(has_warning(g, "inline.avl: read but not honoured", "CDCL with CD = 0 at the minimum-drag point"));
  EXPECT_TRUE(has_warning(g, "", "(lines 13)"));
}

TEST(AvlReaderSections, DesignWeightDefaultsToOneAndEachDeclarationIsKept) {
  const auto g = parse_text(kHeader + kWing + "DESIGN\ntwist\nDESIGN\ncamb 0.25\n");
  const auto& d = g.surfaces[0].sections[1].designs;
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].name, "twist");
  EXPECT_DOUBLE_EQ(d[0].weight, 1.0);  // AVL: GAING = 1 when the line gives no weight
  EXPECT_EQ(d[0].line, 13);
  EXPECT_EQ(d[1].name, "camb");
  EXPECT_DOUBLE_EQ(d[1].weight, 0.25);
  EXPECT_TRUE(g.warnings.empty());
}

// COMPONENT is honoured (geometry/strip_matching.hpp): read, kept, and no "not honoured" warning.
TEST(AvlReaderSections, ComponentIsKeptWithoutWarning) {
  EXPECT_TRUE(parse_text(kHeader + kWing).warnings.empty());
  const auto g = parse_text(kHeader + "SURFACE\nW\n4 1.0 8 1.0\nCOMPONENT\n3\nSECTION\n0 0 0 1 0\nSECTION\n0 1 0 1 0\n");
  EXPECT_EQ(g.surfaces[0].component, 3);
  EXPECT_TRUE(g.warnings.empty());
}

}  // namespace
