// A SOL 144 deck's aerodynamic cards as flexstab lifting surfaces (config/nastran_geometry)
// and its SPLINE1 cards as plate splines. References: the same airplane written as an AVL
// file (the panels coincide: rigid derivatives to 1e-10), the same structure with the
// splines written in the case (elastic derivatives to 1e-10), the deck's own division lists
// (panel edges at the AEFACT fractions, exactly), and the QRG's cross-references (one clear
// error each).
#include <gtest/gtest.h>

#include <cmath>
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

// The error of a case that reads but cannot be coupled (the splines meet the panels when
// the first condition is solved).
std::string expect_run_error(const std::string& name, const std::string& geometry, const std::string& rest) {
  try {
    const auto c = write_case(name, geometry, rest);
    pipeline::CasePipeline p(c, nullptr);
    p.analyse(c.conditions.front());
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no input error for " << name;
  return "";
}

}  // namespace

TEST(NastranGeometry, Caero1PanelsAreTheAvlFilesPanelsAndGiveItsDerivatives) {
  // Arrange
  std::ofstream(dir() / "aero.bdf") << "BEGIN BULK\n" << kAero << "MKAERO1,0.3\n,0.001\nENDDATA\n";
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
  EXPECT_NE(deck.geometry.warnings[0].find("aerodynamic cards not read (ignored): MKAERO1 (1)"), std::string::npos)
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
  // Part of a panel only: the other boxes' loads would reach nothing.
  std::ofstream(dir() / "part.bdf") << sol144_deck("SPLINE1,5001,1001,1001,1010,7001\nSET1,7001,111,112,211\n");
  m = expect_run_error("part.yaml", "{nastran: part.bdf}", "structure:\n  nastran: part.bdf\n  clamp: {grid: 3}\n" + cond);
  EXPECT_NE(m.find("splines of 'CAERO1 1001' (a plate spline (line "), std::string::npos) << m;
  EXPECT_NE(m.find("expected every box of the panel in a spline's BOX1..BOX2"),
            std::string::npos) << m;
  // BOX2 not the far corner of a rectangular array (strip 2 chord 0 before strip 0 chord 3).
  m = error_of("corner", sol144_deck("SPLINE1,5001,1001,1004,1009,7001\nSET1,7001,111,112,211\n"));
  EXPECT_NE(m.find("SPLINE1 5001 BOX1 BOX2: expected BOX1 the first and BOX2 the last box of a rectangular array"),
            std::string::npos) << m;
  // A CAERO1 without its PAERO1.
  std::ofstream(dir() / "no_paero.bdf") << "CAERO1,1001,7,,8,4,,,1\n,3.0,0.0,0.0,1.2,3.5,8.0,0.2,1.2\nAEROS,,,1.2,16.0,9.6,1\n";
  m = expect_input_error("no_paero.yaml", "{nastran: no_paero.bdf}", cond);
  EXPECT_NE(m.find("CAERO1 1001 PID: expected a PAERO1 with that id"), std::string::npos) << m;
  // No AEROS: no references.
  std::ofstream(dir() / "no_aeros.bdf") << "PAERO1,1\nCAERO1,1001,1,,8,4,,,1\n,3.0,0.0,0.0,1.2,3.5,8.0,0.2,1.2\n";
  m = expect_input_error("no_aeros.yaml", "{nastran: no_aeros.bdf}", cond);
  EXPECT_NE(m.find("AEROS"), std::string::npos) << m;
}

namespace {
// The stick airplane with the wing (SPLINE1) and a tail riding on the aft fuselage grid,
// an elevator on the tail, the trim variables (AESTAT), SUPORT 35 on the c.g. grid and
// the moment reference frame RCSID 100 at x = 1.5 with x forward and z down (as the MSC
// examples write it); accelerations in g (AUNITS = 1/g, SI deck).
std::string trim_deck(const std::string& trims, const std::string& rcsid = "100") {
  std::string d = sol144_deck(kSpline);
  const std::string aeros = "AEROS,,,1.2,16.0,9.6,1";
  d.replace(d.find(aeros), aeros.size(), "AEROS,," + rcsid + ",1.2,16.0,9.6,1");
  return d + R"(CAERO1,2001,1,,4,2,,,1
,9.0,0.0,0.5,0.9,9.3,2.5,0.5,0.6
CORD2R,10,,0.,0.,0.,0.,0.,1.
,1.,0.,0.
AESURF,2,ELEV,10,200
AELIST,200,2004,2006,2008
CORD2R,100,,1.5,0.,0.,1.5,0.,-1.
,0.,0.,0.
AESTAT,501,ANGLEA
AESTAT,502,PITCH
AESTAT,503,URDD3
AESTAT,504,URDD5
PARAM,AUNITS,0.10197162129779283
SUPORT,3,35
)" + trims;
}
}  // namespace

// TRIM -> condition (config/nastran_trim.hpp): URDD3 in the RCSID frame, relative to free
// fall, in g with AUNITS = 1/g. The sign rule is the one NX Nastran's own output shows
// (pyNastran models/aero/aerobeam.f06: RCSID z down, URDD3 -6.0 "LOAD FACTOR" is the 6 g
// pull-out with ANGLEA +0.0242 rad; models/bwb/bwb_saero_trim.f06: RCSID basic, URDD3 +2.5,
// ANGLEA +0.105 rad): here z down and URDD3 = -2.0 is n = 2, to 1e-12.
TEST(NastranTrim, TrimEntriesBecomeTrimmedConditions) {
  // Arrange: a 2 g pull-up at Mach 0.3, q = 5000 Pa, PITCH 0.01 given; ELEV free.
  std::ofstream(dir() / "trim.bdf") << trim_deck("TRIM,7,0.3,5000.,PITCH,0.01,URDD3,-2.0\n,URDD5,0.0\n");
  // Act
  const auto c = write_case("trim.yaml", "{nastran: trim.bdf}",
                            "structure:\n  nastran: trim.bdf\n  attach: [{surface: CAERO1 2001, grid: 5}]\n"
                            "conditions:\n  - {nastran_trim: 7}\n");
  // Assert: the condition as mapped.
  ASSERT_EQ(c.conditions.size(), 1u);
  const config::ConditionInput& ci = c.conditions[0];
  EXPECT_EQ(ci.name, "TRIM 7");
  EXPECT_DOUBLE_EQ(ci.mach, 0.3);
  EXPECT_DOUBLE_EQ(*ci.dynamic_pressure, 5000.0);
  ASSERT_TRUE(ci.trim.has_value());
  EXPECT_NEAR(ci.trim->load_factor, 2.0, 1e-12);
  EXPECT_EQ(ci.trim->pitch_control, "ELEV");
  EXPECT_DOUBLE_EQ(*ci.trim->qhat, 0.01);
  // The moment reference is RCSID's origin.
  EXPECT_DOUBLE_EQ(c.geometry.xyzref[0], 1.5);
  // Act: the trim solved, rigid and elastic, with no airspeed (PITCH is given).
  pipeline::CasePipeline p(c, nullptr);
  const auto r = p.analyse(ci);
  // Assert: lift = n W in every column, the moment trimmed, q-hat the TRIM's.
  ASSERT_TRUE(r.header.mass.has_value());
  const double W = *r.header.mass * 9.80665, S = c.geometry.sref;
  for (const auto& col : r.columns) {
    ASSERT_TRUE(col.trimmed) << col.name;
    EXPECT_NEAR(col.trim->coefficients.CL * 5000.0 * S, 2.0 * W, 1e-8 * W) << col.name;
    EXPECT_NEAR(col.trim->moment_residual, 0.0, 1e-9) << col.name;
    EXPECT_DOUBLE_EQ(col.trim->condition.qhat, 0.01) << col.name;
  }
  // A basic RCSID (z up): URDD3 = +2.0 is the same 2 g (bwb_saero_trim.f06's sense).
  std::ofstream(dir() / "trim_up.bdf") << trim_deck("TRIM,7,0.3,5000.,URDD3,2.0,URDD5,0.0\n,PITCH,0.0\n", "");
  const auto cu = write_case("trim_up.yaml", "{nastran: trim_up.bdf}",
                             "structure:\n  nastran: trim_up.bdf\n  attach: [{surface: CAERO1 2001, grid: 5}]\n"
                             "conditions:\n  - {name: up, nastran_trim: 7}\n");
  EXPECT_NEAR(cu.conditions.at(0).trim->load_factor, 2.0, 1e-12);
  EXPECT_EQ(cu.conditions.at(0).name, "up");
}

TEST(NastranTrim, TrimsFlexstabCannotSolveAreOneClearErrorEach) {
  auto error_of = [&](const std::string& name, const std::string& trims) {
    std::ofstream(dir() / (name + ".bdf")) << trim_deck(trims);
    return expect_input_error(name + ".yaml", "{nastran: " + name + ".bdf}",
                              "structure:\n  nastran: " + name + ".bdf\n  attach: [{surface: CAERO1 2001, grid: 5}]\n"
                              "conditions:\n  - {nastran_trim: 1}\n");
  };
  // More free variables than equations: PITCH left free beside ANGLEA and ELEV.
  std::string m = error_of("too_free", "TRIM,1,0.3,5000.,URDD3,-1.0,URDD5,0.0\n");
  EXPECT_NE(m.find("TRIM 1 trim variables: expected as many free trim variables as equations, 2 (the SUPORT degrees "
                   "of freedom"), std::string::npos) << m;
  EXPECT_NE(m.find("3 free: ANGLEA, PITCH, ELEV"), std::string::npos) << m;
  // A label no AESTAT or AESURF defines.
  m = error_of("unknown", "TRIM,1,0.3,5000.,URDD3,-1.0,URDD5,0.0\n,PITCH,0.0,RUDDER,0.0\n");
  EXPECT_NE(m.find("TRIM 1 LABEL RUDDER: expected a trim variable of an AESTAT or AESURF entry"), std::string::npos) << m;
  // ANGLEA fixed and the load factor left to find: not the trim flexstab solves.
  m = error_of("alpha_fixed", "TRIM,1,0.3,5000.,ANGLEA,0.05,URDD5,0.0\n,PITCH,0.0\n");
  EXPECT_NE(m.find("TRIM 1 free URDD3: expected ANGLEA and at most one control free"), std::string::npos) << m;
  // A TRIM id the deck does not have.
  m = error_of("no_trim", "TRIM,2,0.3,5000.,URDD3,-1.0,URDD5,0.0\n,PITCH,0.0\n");
  EXPECT_NE(m.find("TRIM 1: expected a TRIM entry with that id (the deck has: 2)"), std::string::npos) << m;
  // A pitch acceleration: not a steady trim.
  m = error_of("accelerating", "TRIM,1,0.3,5000.,URDD3,-1.0,URDD5,0.5\n,PITCH,0.0\n");
  EXPECT_NE(m.find("TRIM 1 URDD5: expected 0 (flexstab maps symmetric, steady TRIMs"), std::string::npos) << m;
}

// A SPLINE2 deck runs as it is: the wing's boxes on a linear spline along the swept wing
// axis (CID 20's y axis) through the chord grids (DTHX, DTHY -1: the RBAR-tied fore and aft
// grids give the twist), imaged for the half model; the elastic airplane differs from the
// rigid one, and a spline over part of the panel, or on a panel that is not there, is one
// clear error each. (The kinematics are checked against their closed forms in
// test_spline and against the elastic axis' own in test_aero_coupling.)
TEST(NastranGeometry, Spline2CardsCarryTheWingOnALinearSpline) {
  // Arrange: CID 20 at the wing root, y along the wing axis (0.1 aft per 1.6 out).
  const std::string spline2 = R"(CORD2R,20,,3.5,0.,0.,3.5,0.,1.
,4.5,-0.0625,0.
SPLINE2,5001,1001,1001,1032,7001,0.,1.,20
,-1.,-1.
SET1,7001,111,112,113,114,115,211
,212,213,214,215
)";
  std::ofstream(dir() / "s2.bdf") << sol144_deck(spline2);
  const std::string cond = "conditions:\n  - {name: c, mach: 0.3, alpha: 2.0, altitude: 3000}\n";
  const auto c = write_case("s2.yaml", "{nastran: s2.bdf}", "structure:\n  nastran: s2.bdf\n  clamp: {grid: 3}\n" + cond);
  // Act
  pipeline::CasePipeline p(c, nullptr);
  const auto r = p.analyse(c.conditions.front());
  // Assert
  ASSERT_EQ(c.structure->loading.lines.size(), 2u);  // the wing and its image
  EXPECT_EQ(c.structure->loading.lines[1].side, -1);
  ASSERT_EQ(r.columns.size(), 3u);
  const double rigid = r.columns[0].stability.derivatives.get("CL", "alpha");
  for (std::size_t k = 1; k < 3; ++k) {
    const double e = r.columns[k].stability.derivatives.get("CL", "alpha");
    EXPECT_TRUE(std::isfinite(e));
    EXPECT_GT(std::abs(e / rigid - 1.0), 1e-3) << r.columns[k].name;
    EXPECT_LT(std::abs(e / rigid - 1.0), 0.5) << r.columns[k].name;
  }
  // Part of the panel, and a panel that is not there.
  std::string part = spline2;
  part.replace(part.find("1001,1032"), 9, "1001,1010");
  std::ofstream(dir() / "s2_part.bdf") << sol144_deck(part);
  std::string m = expect_run_error("s2_part.yaml", "{nastran: s2_part.bdf}",
                                   "structure:\n  nastran: s2_part.bdf\n  clamp: {grid: 3}\n" + cond);
  EXPECT_NE(m.find("expected every box of the panel in a spline's BOX1..BOX2"), std::string::npos) << m;
  std::string none = spline2;
  none.replace(none.find("5001,1001,1001"), 14, "5001,1009,1009");
  std::ofstream(dir() / "s2_none.bdf") << sol144_deck(none);
  m = expect_input_error("s2_none.yaml", "{nastran: s2_none.bdf}",
                         "structure:\n  nastran: s2_none.bdf\n  clamp: {grid: 3}\n" + cond);
  EXPECT_NE(m.find("SPLINE2 5001 CAERO: expected a CAERO1 id, found 1009"), std::string::npos) << m;
}

// Several splines on one CAERO1 (QRG SPLINE1: BOX1..BOX2 a rectangular array of its boxes):
// the wing's inner four strips and its outer four on two SPLINE1s through the same grids
// are the one spline over the whole panel (the plate through the same grids, evaluated on
// two sets of points): every derivative of every column to 1e-10. Overlapping arrays are
// refused.
TEST(NastranGeometry, SplinesOverPartsOfAPanelShareIt) {
  // Arrange: CAERO1 1001 has 8 strips of 4 boxes: strips 0-3 are boxes 1001-1016.
  const char* grids = "SET1,7001,111,112,113,114,115,211\n,212,213,214,215\n";
  std::ofstream(dir() / "parts.bdf") << sol144_deck(std::string("SPLINE1,5001,1001,1001,1016,7001\n"
                                                                "SPLINE1,5002,1001,1017,1032,7001\n") + grids);
  std::ofstream(dir() / "whole.bdf") << sol144_deck(kSpline);
  const std::string cond = "conditions:\n  - {name: c, mach: 0.3, alpha: 2.0, altitude: 3000}\n";
  const auto a = write_case("parts.yaml", "{nastran: parts.bdf}", "structure:\n  nastran: parts.bdf\n  clamp: {grid: 3}\n" + cond);
  const auto b = write_case("whole.yaml", "{nastran: whole.bdf}", "structure:\n  nastran: whole.bdf\n  clamp: {grid: 3}\n" + cond);
  // Act
  pipeline::CasePipeline pa(a, nullptr), pb(b, nullptr);
  const auto ra = pa.analyse(a.conditions.front()), rb = pb.analyse(b.conditions.front());
  // Assert
  ASSERT_EQ(a.structure->loading.plates.size(), 4u);  // two splines and their images
  ASSERT_EQ(ra.columns.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const Eigen::MatrixXd& x = ra.columns[k].stability.derivatives.value;
    const Eigen::MatrixXd& y = rb.columns[k].stability.derivatives.value;
    EXPECT_LT((x - y).cwiseAbs().maxCoeff(), 1e-10 * y.cwiseAbs().maxCoeff()) << ra.columns[k].name;
  }
  ASSERT_TRUE(ra.elastic.has_value());
  EXPECT_NE(ra.elastic->carried_by.at(0).find(" + "), std::string::npos) << ra.elastic->carried_by.at(0);
  // Overlapping arrays: strips 0-3 and 2-7.
  std::ofstream(dir() / "overlap.bdf") << sol144_deck(std::string("SPLINE1,5001,1001,1001,1016,7001\n"
                                                                  "SPLINE1,5002,1001,1009,1032,7001\n") + grids);
  const std::string m = expect_run_error("overlap.yaml", "{nastran: overlap.bdf}",
                                         "structure:\n  nastran: overlap.bdf\n  clamp: {grid: 3}\n" + cond);
  EXPECT_NE(m.find("expected box arrays that do not overlap"), std::string::npos) << m;
}
