// A SOL 144 deck's aerodynamic cards as flexstab lifting surfaces (config/nastran_geometry)
// and its SPLINE1 cards as plate splines. References: the same airplane written as an AVL
// file (the panels coincide: rigid derivatives to 1e-10), the same structure with the
// splines written in the case (elastic derivatives to 1e-10), the deck's own division lists
// (panel edges at the AEFACT fractions, exactly), and the QRG's cross-references (one clear
// error each).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/scratch.hpp"
#include "flexstab/config/case_input.hpp"
#include "flexstab/config/nastran_geometry.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/pipeline/case_pipeline.hpp"
#include "tests/support/nastran_decks.hpp"

using namespace flexstab;
namespace fs = std::filesystem;

namespace {

fs::path dir() {
  const fs::path d = flexstab::support::scratch_dir() / "flexstab-nastran-geometry";
  fs::create_directories(d);
  return d;
}

// A swept, dihedralled wing (CAERO1 1001, 8 x 4 boxes) and a tail (CAERO1 2001, 4 x 2),
// half model (SYMXZ 1): REFS the half area.
const char* kAero = R"(PAERO1,1
CAERO1,1001,1,,8,4,,,1
,3.0,0.0,0.0,1.2,3.5,8.0,0.2,1.2
CAERO1,2001,1,,4,2,,,1
,9.0,0.0,0.5,0.9,9.3,2.5,0.5,0.6
AEROS,,,1.2,16.0,9.6,1
)";

// The same airplane as an AVL file (Sref = 2 REFS, Bref = REFB).
const char* kAvl = R"(deck airplane
0.3
0 0 0
19.2 1.2 16.0
0 0 0
SURFACE
CAERO1 1001
4 0.0
YDUPLICATE
0.0
SECTION
3.0 0.0 0.0 1.2 0.0 8 0.0
SECTION
3.5 8.0 0.2 1.2 0.0
SURFACE
CAERO1 2001
2 0.0
YDUPLICATE
0.0
SECTION
9.0 0.0 0.5 0.9 0.0 4 0.0
SECTION
9.3 2.5 0.5 0.6 0.0
)";

config::CaseInput write_case(const std::string& name, const std::string& geometry, const std::string& rest) {
  const fs::path p = dir() / name;
  std::ofstream(p) << "title: deck\ngeometry: " << geometry << "\n" << rest;
  return config::read_case(p.string());
}

std::string expect_input_error(const std::string& name, const std::string& geometry, const std::string& rest) {
  try {
    write_case(name, geometry, rest);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no input error for " << name;
  return "";
}

}  // namespace

TEST(NastranGeometry, Caero1PanelsAreTheAvlFilesPanelsAndGiveItsDerivatives) {
  // Arrange
  std::ofstream(dir() / "aero.bdf") << "BEGIN BULK\n" << kAero << "TRIM,1,0.3,1000.,ANGLEA,0.05\nENDDATA\n";
  std::ofstream(dir() / "same.avl") << kAvl;
  const std::string cond = "conditions:\n  - {name: c, mach: 0.3, alpha: 3.0, altitude: 1000}\n";
  const auto deck = write_case("deck.yaml", "{nastran: aero.bdf}", cond);
  const auto avl = write_case("avl.yaml", "same.avl", cond);
  // Act
  pipeline::CasePipeline a(deck, nullptr), b(avl, nullptr);
  const auto ra = a.analyse(deck.conditions.front()), rb = b.analyse(avl.conditions.front());
  // Assert: 2 x (8 x 4 + 4 x 2) panels, the references, every derivative.
  EXPECT_EQ(a.mach_stage(0.3).panels->size(), 80u);
  EXPECT_DOUBLE_EQ(deck.geometry.sref, 19.2);
  EXPECT_DOUBLE_EQ(deck.geometry.bref, 16.0);
  const Eigen::MatrixXd& x = ra.columns.at(0).stability.derivatives.value;
  const Eigen::MatrixXd& y = rb.columns.at(0).stability.derivatives.value;
  EXPECT_LT((x - y).cwiseAbs().maxCoeff(), 1e-10 * y.cwiseAbs().maxCoeff());
  EXPECT_NEAR(ra.columns[0].stability.coefficients.CL, rb.columns[0].stability.coefficients.CL, 1e-12);
  // What the reader leaves out is said once.
  ASSERT_EQ(deck.geometry.warnings.size(), 1u);
  EXPECT_NE(deck.geometry.warnings[0].find("aerodynamic cards not read (ignored): TRIM (1)"), std::string::npos)
      << deck.geometry.warnings[0];
}

TEST(NastranGeometry, AefactDivisionListsPlaceThePanelEdges) {
  // Arrange: the wing divided by AEFACT lists (LSPAN 10, LCHORD 20) instead of NSPAN/NCHORD.
  std::ofstream(dir() / "lists.bdf") << R"(PAERO1,1
CAERO1,1001,1,,0,0,10,20,1
,3.0,0.0,0.0,1.2,3.5,8.0,0.2,1.2
AEFACT,10,0.0,0.3,0.6,0.8,1.0
AEFACT,20,0.0,0.1,0.5,1.0
AEROS,,,1.2,16.0,9.6,0
)";
  const auto c = write_case("lists.yaml", "{nastran: lists.bdf}", "conditions:\n  - {name: c, mach: 0.3, alpha: 1.0}\n");
  // Act
  const geometry::PanelSet ps = geometry::build_panels(c.geometry);
  // Assert: 4 strips x 3 chordwise panels, the first strip's panels starting at x/c 0, 0.1
  // and 0.5 of the 1.2 chord from x = 3 (the root edge of strip 0 is y = 0).
  ASSERT_EQ(ps.size(), 12u);
  EXPECT_NEAR(ps.xa[0], 3.0, 1e-14);
  EXPECT_NEAR(ps.xa[1], 3.0 + 0.1 * 1.2, 1e-14);
  EXPECT_NEAR(ps.xa[2], 3.0 + 0.5 * 1.2, 1e-14);
  EXPECT_NEAR(ps.yb[0], 0.3 * 8.0, 1e-14);  // strip 0's outer edge at 30% of the span
  // Refined and coarsened like every paneling (refine 2: each interval halved; 0.5: every
  // other node), so an error estimate's coarser levels are coarser here too.
  geometry::PanelingOptions fine, coarse;
  fine.refine = 2.0, coarse.refine = 0.5;
  EXPECT_EQ(geometry::build_panels(c.geometry, fine).size(), 48u);   // 8 strips x 6
  EXPECT_EQ(geometry::build_panels(c.geometry, coarse).size(), 4u);  // 2 strips x 2
  // A list that does not end at 1 is refused, naming its AEFACT.
  std::ofstream(dir() / "bad_list.bdf") << R"(PAERO1,1
CAERO1,1001,1,,0,4,10,,1
,3.0,0.0,0.0,1.2,3.5,8.0,0.2,1.2
AEFACT,10,0.0,0.3,0.6
AEROS,,,1.2,16.0,9.6,0
)";
  const std::string m = expect_input_error("bad_list.yaml", "{nastran: bad_list.bdf}", "conditions:\n  - {name: c, mach: 0.3}\n");
  EXPECT_NE(m.find("AEFACT 10"), std::string::npos) << m;
  EXPECT_NE(m.find("from 0.0 to 1.0"), std::string::npos) << m;
}

// AESURF/AELIST: a flap on the wing's aft box row over its four inner strips (hinge at 75%)
// and an elevator on the tail's aft half over its three outer strips (hinge at 50%), about
// CID 10 (basic axes: hinge vector y). The same airplane in AVL has sections at the
// controls' span ends and CONTROL lines there: every derivative, the control columns
// included, to 1e-10.
TEST(NastranGeometry, AesurfBoxListsAreTheAvlFilesControls) {
  // Arrange
  std::ofstream(dir() / "controls.bdf") << kAero << R"(CORD2R,10,,0.,0.,0.,0.,0.,1.
,1.,0.,0.
AESURF,1,FLAP,10,100
AELIST,100,1004,1008,1012,1016
AESURF,2,ELEV,10,200
AELIST,200,2004,2006,2008
)";
  std::ofstream(dir() / "controls.avl") << R"(deck airplane
0.3
0 0 0
19.2 1.2 16.0
0 0 0
SURFACE
CAERO1 1001
4 0.0
YDUPLICATE
0.0
SECTION
3.0 0.0 0.0 1.2 0.0 4 0.0
CONTROL
FLAP 1.0 0.75 0 1 0 1
SECTION
3.25 4.0 0.1 1.2 0.0 4 0.0
CONTROL
FLAP 1.0 0.75 0 1 0 1
SECTION
3.5 8.0 0.2 1.2 0.0
SURFACE
CAERO1 2001
2 0.0
YDUPLICATE
0.0
SECTION
9.0 0.0 0.5 0.9 0.0 1 0.0
SECTION
9.075 0.625 0.5 0.825 0.0 3 0.0
CONTROL
ELEV 1.0 0.5 0 1 0 1
SECTION
9.3 2.5 0.5 0.6 0.0
CONTROL
ELEV 1.0 0.5 0 1 0 1
)";
  const std::string cond = "conditions:\n  - {name: c, mach: 0.3, alpha: 3.0, altitude: 1000}\n";
  const auto deck = write_case("controls.yaml", "{nastran: controls.bdf}", cond);
  const auto avl = write_case("controls_avl.yaml", "controls.avl", cond);
  // Act
  pipeline::CasePipeline a(deck, nullptr), b(avl, nullptr);
  const auto ra = a.analyse(deck.conditions.front()), rb = b.analyse(avl.conditions.front());
  // Assert
  const auto& da = ra.columns.at(0).stability.derivatives;
  const auto& db = rb.columns.at(0).stability.derivatives;
  ASSERT_EQ(da.inputs, db.inputs);
  EXPECT_EQ(da.inputs.back(), "ELEV");
  EXPECT_LT((da.value - db.value).cwiseAbs().maxCoeff(), 1e-10 * db.value.cwiseAbs().maxCoeff());
  EXPECT_GT(std::abs(da.get("Cm", "ELEV")), 0.1);
  // A box list that is not a trailing-edge strip run is refused, naming its AELIST.
  std::ofstream(dir() / "bad_controls.bdf") << kAero << "AESURF,1,FLAP,0,100\nAELIST,100,1004,1007\n";
  const std::string m = expect_input_error("bad_controls.yaml", "{nastran: bad_controls.bdf}", cond);
  EXPECT_NE(m.find("AELIST 100 (AESURF FLAP)"), std::string::npos) << m;
  // An AESURF without its AELIST.
  std::ofstream(dir() / "no_list.bdf") << kAero << "AESURF,1,FLAP,0,100\n";
  const std::string m2 = expect_input_error("no_list.yaml", "{nastran: no_list.bdf}", cond);
  EXPECT_NE(m2.find("AESURF 1 ALID1: expected an AELIST with that id"), std::string::npos) << m2;
}

namespace {
// The stick airplane's half deck with the wing panel, its SPLINE1 over the chord grids and
// AEROS SYMXZ = 1 (so the deck is a half model).
std::string sol144_deck(const std::string& spline) {
  return support::stick_airplane_deck(true) + R"(PAERO1,1
CAERO1,1001,1,,8,4,,,1
,3.0,0.0,0.0,1.2,3.5,8.0,0.2,1.2
AEROS,,,1.2,16.0,9.6,1
)" + spline;
}
const char* kSpline = "SPLINE1,5001,1001,1001,1032,7001\nSET1,7001,111,112,113,114,115,211\n,212,213,214,215\n";
}  // namespace

TEST(NastranGeometry, Spline1CardsCarryTheWingAsTheCasesSplinesDo) {
  // Arrange: one deck, its SPLINE1 used, or the same grids written in the case.
  std::ofstream(dir() / "sol144.bdf") << sol144_deck(kSpline);
  std::ofstream(dir() / "nospline.bdf") << sol144_deck("");
  const std::string cond = "conditions:\n  - {name: c, mach: 0.3, alpha: 2.0, altitude: 3000}\n";
  const auto deck = write_case("sol144.yaml", "{nastran: sol144.bdf}", "structure:\n  nastran: sol144.bdf\n  clamp: {grid: 3}\n" + cond);
  const auto own = write_case("own.yaml", "{nastran: nospline.bdf}",
                              "structure:\n  nastran: nospline.bdf\n  clamp: {grid: 3}\n  splines:\n    - {surface: CAERO1 1001, grids: "
                              "[111, 112, 113, 114, 115, 211, 212, 213, 214, 215]}\n" + cond);
  // Act
  pipeline::CasePipeline a(deck, nullptr), b(own, nullptr);
  const auto ra = a.analyse(deck.conditions.front()), rb = b.analyse(own.conditions.front());
  // Assert: SYMXZ made both half models (the image spline built), the same airplane.
  ASSERT_EQ(deck.structure->loading.plates.size(), 2u);
  ASSERT_EQ(ra.columns.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const Eigen::MatrixXd& x = ra.columns[k].stability.derivatives.value;
    const Eigen::MatrixXd& y = rb.columns[k].stability.derivatives.value;
    EXPECT_LT((x - y).cwiseAbs().maxCoeff(), 1e-10 * y.cwiseAbs().maxCoeff()) << ra.columns[k].name;
  }
  EXPECT_GT(std::abs(ra.columns[1].stability.derivatives.get("CL", "alpha") /
                         ra.columns[0].stability.derivatives.get("CL", "alpha") - 1.0), 1e-3);
}

TEST(NastranGeometry, BadCrossReferencesAreOneClearErrorEach) {
  const std::string cond = "conditions:\n  - {name: c, mach: 0.3, alpha: 2.0, altitude: 3000}\n";
  auto error_of = [&](const std::string& name, const std::string& deck) {
    std::ofstream(dir() / (name + ".bdf")) << deck;
    return expect_input_error(name + ".yaml", "{nastran: " + name + ".bdf}",
                              "structure:\n  nastran: " + name + ".bdf\n  clamp: {grid: 3}\n" + cond);
  };
  // A SPLINE1 on a panel that is not there.
  std::string m = error_of("no_caero", sol144_deck("SPLINE1,5001,1009,1009,1010,7001\nSET1,7001,111,112,211\n"));
  EXPECT_NE(m.find("SPLINE1 5001 CAERO: expected a CAERO1 id, found 1009"), std::string::npos) << m;
  // A SET1 grid not in the model.
  m = error_of("set_grid", sol144_deck("SPLINE1,5001,1001,1001,1032,7001\nSET1,7001,111,112,999\n"));
  EXPECT_NE(m.find("SET1 7001 G"), std::string::npos) << m;
  EXPECT_NE(m.find("999"), std::string::npos) << m;
  // Part of a panel only.
  m = error_of("part", sol144_deck("SPLINE1,5001,1001,1001,1010,7001\nSET1,7001,111,112,211\n"));
  EXPECT_NE(m.find("a spline over part of a panel is not read"), std::string::npos) << m;
  // A CAERO1 without its PAERO1.
  std::ofstream(dir() / "no_paero.bdf") << "CAERO1,1001,7,,8,4,,,1\n,3.0,0.0,0.0,1.2,3.5,8.0,0.2,1.2\nAEROS,,,1.2,16.0,9.6,1\n";
  m = expect_input_error("no_paero.yaml", "{nastran: no_paero.bdf}", cond);
  EXPECT_NE(m.find("CAERO1 1001 PID: expected a PAERO1 with that id"), std::string::npos) << m;
  // No AEROS: no references.
  std::ofstream(dir() / "no_aeros.bdf") << "PAERO1,1\nCAERO1,1001,1,,8,4,,,1\n,3.0,0.0,0.0,1.2,3.5,8.0,0.2,1.2\n";
  m = expect_input_error("no_aeros.yaml", "{nastran: no_aeros.bdf}", cond);
  EXPECT_NE(m.find("AEROS"), std::string::npos) << m;
}
